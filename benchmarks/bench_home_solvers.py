"""Solvers on homes (issue 14 item 3): who proves optimality within 60 s, and how close
clingo gets to the best known cost within 10 s.

Instances: domains/bench homes p13-p18 (26-46 locations, best known costs in its
instances.json); passes: clingo 10 s, clingo and milp 60 s, FD seq-opt-lmcut 60 s up to 35
locations (CPU seconds), through the suite runner (`benchmarks.solver_runs`). Larger homes:
`--generate` makes synthetic suites only; generate a homes suite with `s3o bench generate
--families homes --sizes 80` and pass it as `--suite`.
"""

from __future__ import annotations

from benchmarks import solver_runs as S

COMPARISON = S.Comparison(
    (
        S.Pass(("clingo",), 10.0),
        S.Pass(("clingo", "milp"), 60.0),
        S.Pass(("fd:seq-opt-lmcut",), 60.0, max_locations=35),
    ),
    instances=",".join(f"homes/p{i}" for i in range(13, 19)),
)
QUICK = {"instances": "homes/p01", "timeout": 5.0}


options, run = S.benchmark("home_solvers", COMPARISON)
