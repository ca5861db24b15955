"""Solve-time preprocessing of a collect-only task for the visit-order encodings: an upper
bound, a lower bound, and the legs no plan within the upper bound can use.

`backends.relaxation` gives the subtour relaxation's rigorous per-leg bound (reduced-cost
fixing), `backends.localsearch` a local-search path. A leg whose bound exceeds the path's cost
is in no plan at most that dear, so forbidding it keeps every optimal plan (and every plan up
to the upper bound): exact for `solve`, not for enumerating plans beyond the upper bound
(callers use it for one plan only).
Only where the closure equals the travel matrix (one goto per leg) and the task is large
enough to need it (`MIN_TARGETS`); below that the solvers prove optimality in well under a
second unaided.
"""

from __future__ import annotations

from s3o_compile.backends.taskfiles import TaskFiles
from s3o_compile.record import Record

MIN_TARGETS = 14  # goal locations; clingo proves 13 in about 0.1 s without help
REDUCED_SCALE = 10  # reduced costs (tenths of a second) as integers of a hundredth


class Pruning(Record):
    """Bounds on the whole plan cost (pickups included) and the legs as location ids."""

    lower_bound: int
    upper_bound: int
    order: tuple[str, ...]  # the upper bound's visit order (start excluded)
    beyond: tuple[tuple[str, str | None], ...]  # (from, to) legs to forbid; to=None: ending at from
    legs: int  # legs (end legs included) before pruning
    # (from, to, weight) of the kept legs with a positive reduced cost, in 1/REDUCED_SCALE units
    # rounded down, and `slack`: no plan within the upper bound has weights summing above it
    reduced: tuple[tuple[str, str | None, int], ...] = ()
    slack: int = -1  # -1: no such constraint


def applies(tf: TaskFiles) -> bool:
    task = tf.task
    return task.collect_only and len({l for _, l in task.placement} - {task.start}) >= MIN_TARGETS


def prune(
    tf: TaskFiles, budget_s: float = float("inf"), wall_s: float | None = None, deadline: float = float("inf")
) -> Pruning | None:
    """The bounds and the forbidden legs, or None where pruning does not apply; the
    relaxation stops adding cuts after `budget_s` CPU seconds or `wall_s` (default twice
    that) in wall time (weaker bounds, still valid), and the local search stops its kicks at
    `deadline` (a `time.perf_counter` instant: a caller's wall-clock promise on a loaded
    machine; the path is then a worse local optimum, still a valid upper bound)."""
    if not applies(tf):
        return None
    import numpy as np

    from s3o_compile import travel
    from s3o_compile.backends import localsearch, relaxation

    task = tf.task
    dist, _ = travel.closure(task.travel)
    if not (dist == np.array(task.travel)).all():
        return None
    index = {l: i for i, l in enumerate(task.locations)}
    start = index[task.start]
    nodes = [start] + sorted({index[l] for _, l in task.placement} - {start})
    wall = 2 * budget_s if wall_s is None else wall_s
    lp = relaxation.subtour_lp(dist, nodes, start, budget_s=budget_s, wall_s=wall)
    path = localsearch.heuristic_path(dist, nodes, start, lp, deadline=deadline)
    ub = relaxation.path_cost(dist, path)
    picks = task.pickup_cost * len(task.placement)
    loc = task.locations
    beyond = tuple(
        (loc[a], None if b == relaxation.END else loc[b]) for (a, b), f in sorted(lp.forced.items()) if f > ub + 1e-6
    )
    # every path x costs >= exact + sum over its legs of (forced - exact) (the reduced costs
    # clipped at 0), so a plan within ub keeps that sum <= ub - exact: a knapsack constraint
    # that generalises the fixing above (rounded down: still valid for every such plan)
    reduced = tuple(
        (loc[a], None if b == relaxation.END else loc[b], int((f - lp.exact) * REDUCED_SCALE - 1e-6))
        for (a, b), f in sorted(lp.forced.items())
        if f <= ub + 1e-6 and int((f - lp.exact) * REDUCED_SCALE - 1e-6) > 0
    )
    slack = int((ub - lp.exact) * REDUCED_SCALE + 1e-6)
    order = tuple(loc[i] for i in path[1:])
    return Pruning(lp.bound + picks, ub + picks, order, beyond, len(lp.forced), reduced, slack)
