"""Solvers at scale on collect-only tasks (issue 14 item 3): who proves optimality for 10-60
locations within 60 s, and how close each gets to the best known cost within 10 s.

Instances: a synthetic suite generated for the run (`--generate` sizes, 2 per size,
`s3o bench generate`'s synthetic family: N locations, start included, the compiler's cost
formula); passes: clingo, FD seq-opt-lmcut and milp at 60 s, and from 40 locations clingo,
FD lama-first and milp at 10 s (CPU seconds), through the suite runner
(`benchmarks.solver_runs`). The gap is to the best cost any run found or the generator's
local-search bound. Homes of this size: `python -m benchmarks home_solvers`.
"""

from __future__ import annotations

from benchmarks import solver_runs as S

COMPARISON = S.Comparison(
    (
        S.Pass(("clingo", "fd:seq-opt-lmcut", "milp"), 60.0),
        S.Pass(("clingo", "fd:lama-first", "milp"), 10.0, min_locations=40),
    ),
    generate="10,16,20,24,30,40,60",
    per_size=2,
)
QUICK = {"generate": "10", "per_size": 1, "timeout": 5.0}


options, run = S.benchmark("scale", COMPARISON)
