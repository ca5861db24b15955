"""s3o_compile: scene model, maps, perception, state-space optimisation, emitters, backends."""

__version__ = "0.1.0"
