"""Optimal solvers on collect tasks: clingo (this project's encoding) vs Fast Downward
seq-opt-lmcut, both must prove optimality and agree on the cost.

Instances: the synthetic family of domains/bench up to 20 locations (3 per size; random
points in a 10 m room, the compiler's cost formula), 60 s of CPU per run, through the suite
runner (`benchmarks.solver_runs`). The fd backend's per-call overhead: its median wall time
of the solve call on the 3-location instances, where the search itself is instantaneous.
"""

from __future__ import annotations

import statistics
from typing import Any

from benchmarks import solver_runs as S

COMPARISON = S.Comparison((S.Pass(("clingo", "fd:seq-opt-lmcut"), 60.0),), families="synthetic", max_locations=20)
QUICK = {"max_locations": 5, "per_size": 1, "timeout": 10.0}


def fd_overhead(rows: list[dict[str, Any]]) -> dict[str, Any]:
    tiny = [r["wall_time_s"] for r in rows if r["backend"] == "fd:seq-opt-lmcut" and r["locations"] == 3]
    return {"fd_overhead_s": statistics.median(tiny) if tiny else None}


options, run = S.benchmark("solvers", COMPARISON, summary=fd_overhead)
