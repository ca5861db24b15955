"""s3o_exec: DART robot and world, executor, trials, evaluation, the umbrella `s3o` command.

Importing it hands the DART Monte-Carlo feasibility model down to the compiler's registry
as `montecarlo` (s3o_compile never imports this package; the factory imports DART only when
the model is built), so every command and worker process of this layer can compile with it.
"""

from __future__ import annotations

from s3o_compile.feasibility import FeasibilityModel, register_feasibility


def _montecarlo() -> FeasibilityModel:
    from s3o_exec.trials import MonteCarloFeasibility

    return MonteCarloFeasibility()


register_feasibility("montecarlo", _montecarlo)
