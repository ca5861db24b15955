"""The `exhaustive` backend: every visit order of the goal locations, cheapest first.

Exact for this domain family: a plan is determined by the order of its first pickups at the
goal locations, and between two of them the cheapest walk costs the shortest-path closure of
the travel matrix (see `s3o_compile.travel`), so ranking all orders by closure cost ranks
all plans that matter. It needs no solver package and answers in well under a second up to
`MAX_LOCATIONS` goal locations (9! = 362,880 orders, vectorised with numpy); larger tasks are
refused (bad input, exit 2). Ties go to the lexicographically first order of the goal
locations in `task.json`'s order, and pickups at a location follow `task.json`'s placement
order, as the TAMP loop's built-in planner did before this became an ordinary backend.
"""

from __future__ import annotations

import itertools
import time

import numpy as np

from s3o_compile import travel
from s3o_compile.backends import PlanStatus, SymbolicPlan, TaskLike, check_timeout
from s3o_compile.backends.taskfiles import TaskFiles, steps_for_order, task_files
from s3o_compile.errors import InputError
from s3o_compile.task import plan_cost

MAX_LOCATIONS = 9  # 9! = 362,880 orders: still well under a second


def make(kind: str, arg: str) -> ExhaustiveBackend:
    return ExhaustiveBackend()


class ExhaustiveBackend:
    """Enumerates visit orders; `timeout_s` is checked but never needed (bounded work)."""

    name = "exhaustive"

    def available(self) -> bool:
        return True

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan:
        return self.plans(task, 1, timeout_s)[0]

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]:
        check_timeout(timeout_s)
        with task_files(task) as tf:
            return cheapest_plans(tf, max(1, n))


def goal_locations(tf: TaskFiles) -> tuple[str, ...]:
    """The locations holding goal objects, in `task.json`'s location order."""
    wanted = {l for _, l in tf.task.placement}
    return tuple(l for l in tf.task.locations if l in wanted)


def cheapest_plans(tf: TaskFiles, n: int) -> list[SymbolicPlan]:
    """The n cheapest plans (by visit order), cheapest first."""
    t0 = time.perf_counter()
    task = tf.task
    if not task.collect_only:
        raise InputError(
            f"--backend exhaustive: {tf.dir}: a task with place goals or a capacity is not a "
            "visit-order task; use clingo or fd"
        )
    locs = goal_locations(tf)
    if len(locs) > MAX_LOCATIONS:
        raise InputError(
            f"--backend exhaustive: {tf.dir}: {len(locs)} goal locations is too many "
            f"(at most {MAX_LOCATIONS}; use clingo or fd)"
        )
    dist, _ = travel.closure(task.travel)
    index = {l: i for i, l in enumerate(task.locations)}
    perms = np.array(list(itertools.permutations([index[l] for l in locs])), dtype=np.int64).reshape(-1, len(locs))
    chain = np.concatenate([np.full((len(perms), 1), index[task.start], dtype=np.int64), perms], axis=1)
    costs = dist[chain[:, :-1], chain[:, 1:]].sum(axis=1)
    best = np.lexsort((np.arange(len(perms)), costs))[:n]
    placed = {o: i for i, (o, _) in enumerate(task.placement)}
    out: list[SymbolicPlan] = []
    for b in best:
        steps = steps_for_order(tf, [task.locations[i] for i in perms[b]], pickup_key=placed.__getitem__)
        cost = plan_cost(task, steps)
        status = PlanStatus.SOLVED_OPTIMAL if costs[b] == costs[best[0]] else PlanStatus.SOLVED
        out.append(SymbolicPlan(status, steps, cost, time.perf_counter() - t0, "exhaustive", {"orders": len(perms)}))
    return out
