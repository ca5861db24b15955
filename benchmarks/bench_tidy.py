"""Tidy tasks (place goals, capacity, drop-off) beside collect-only ones: clingo vs Fast
Downward seq-opt-lmcut; the proven costs must agree.

Instances: domains/bench's synthetic, tidy-place, tidy-capacity and tidy-both families up to
12 locations (2 per size), 60 s of CPU per run, through the suite runner
(`benchmarks.solver_runs`).
"""

from __future__ import annotations

from benchmarks import solver_runs as S

COMPARISON = S.Comparison(
    (S.Pass(("clingo", "fd:seq-opt-lmcut"), 60.0),),
    families="synthetic,tidy-place,tidy-capacity,tidy-both",
    max_locations=12,
    per_size=2,
)
QUICK = {"max_locations": 4, "per_size": 1, "timeout": 10.0}


options, run = S.benchmark("tidy", COMPARISON)
