"""S3O proper: Voronoi cells, candidate merges, Eq. 1 scoring and the top-K state spaces."""

from s3o_compile.statespace.optimiser import (  # re-exported: the package is the obvious place to import from
    MODES,
    PARTITION_FORMAT,
    Location,
    Partition,
    StateSpaces,
    optimise,
)

__all__ = [
    "MODES",
    "PARTITION_FORMAT",
    "Location",
    "Partition",
    "StateSpaces",
    "optimise",
]
