"""Solve-time preprocessing of a collect-only task for the visit-order encodings: an upper
bound, a lower bound, and the legs no plan within the upper bound can use.

`emit.pathlp` gives the subtour relaxation's rigorous per-leg bound (reduced-cost fixing) and a
local-search path. A leg whose bound exceeds the path's cost is in no plan at most that dear,
so forbidding it keeps every optimal plan (and every plan up to the upper bound): exact for
`solve`, not for enumerating plans beyond the upper bound (callers use it for one plan only).
Only where the closure equals the travel matrix (one goto per leg) and the task is large
enough to need it (`MIN_TARGETS`); below that the solvers prove optimality in well under a
second unaided.
"""

from __future__ import annotations

from dataclasses import dataclass

from s3o_compile.backends.taskfiles import TaskFiles

MIN_TARGETS = 14  # goal locations; clingo proves 13 in about 0.1 s without help


@dataclass(frozen=True)
class Pruning:
    """Bounds on the whole plan cost (pickups included) and the legs as location ids."""

    lower_bound: int
    upper_bound: int
    order: tuple[str, ...]  # the upper bound's visit order (start excluded)
    beyond: tuple[tuple[str, str | None], ...]  # (from, to) legs to forbid; to=None: ending at from
    legs: int  # legs (end legs included) before pruning


def applies(tf: TaskFiles) -> bool:
    task = tf.task
    return task.tidy is None and len({l for _, l in task.placement} - {task.start}) >= MIN_TARGETS


def prune(tf: TaskFiles, budget_s: float = float("inf")) -> Pruning | None:
    """The bounds and the forbidden legs, or None where pruning does not apply; the
    relaxation stops adding cuts after `budget_s` CPU seconds or twice that in wall time
    (weaker bounds, still valid)."""
    if not applies(tf):
        return None
    import numpy as np

    from s3o_compile.emit import metric, pathlp

    task = tf.task
    dist, _ = metric.closure(task.travel)
    if not (dist == np.array(task.travel)).all():
        return None
    index = {l: i for i, l in enumerate(task.locations)}
    start = index[task.start]
    nodes = [start] + sorted({index[l] for _, l in task.placement} - {start})
    lp = pathlp.subtour_lp(dist, nodes, start, budget_s=budget_s, wall_s=2 * budget_s)
    path = pathlp.heuristic_path(dist, nodes, start, lp)
    ub = pathlp.path_cost(dist, path)
    picks = task.pickup_cost * len(task.placement)
    loc = task.locations
    beyond = tuple(
        (loc[a], None if b == pathlp.END else loc[b]) for (a, b), f in sorted(lp.forced.items()) if f > ub + 1e-6
    )
    return Pruning(lp.bound + picks, ub + picks, tuple(loc[i] for i in path[1:]), beyond, len(lp.forced))
