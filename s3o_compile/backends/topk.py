"""Top-n plans for one-shot planners by Lawler's partitioning of the plan space.

A plan of this domain family is determined by its visit order (the order of first pickups
at the goal locations; any other walk between them costs at least the shortest-path closure,
see `s3o_compile.travel`). After the best plan v1..vk, the remaining plans split into
the subspaces "prefix v1..v(i-1) fixed, next visit not vi (nor any visit excluded
before)"; each subspace is itself a task of this family — start at v(i-1), the unvisited
goal locations only, closure costs, forbidden first legs priced above every plan that
avoids them — so the same planner solves it on compiled PDDL. This is the documented
domain-aware plan-forbidding compilation; with an optimal planner the plans come out in
non-decreasing cost and are distinct by construction.
"""

from __future__ import annotations

import heapq
import logging
import time
from collections.abc import Callable, Sequence

from s3o_compile.backends import PlanStatus, SymbolicPlan
from s3o_compile.backends.taskfiles import TaskFiles, steps_for_order
from s3o_compile.task import START, Task, plan_cost

Solver = Callable[[Task, float], SymbolicPlan]
_log = logging.getLogger(__name__)


def subtask(tf: TaskFiles, prefix: Sequence[str], forbidden: set[str]) -> tuple[Task, list[str]]:
    """The subspace task and its location ids (index 0 = where the prefix ends)."""
    from s3o_compile.travel import closure  # numpy, only for top-n: `fd` solve's start-up stays without it

    task = tf.task
    dist, _ = closure(task.travel)
    index = {l: i for i, l in enumerate(task.locations)}
    here = prefix[-1] if prefix else task.start
    left = sorted({l for _, l in task.placement} - set(prefix) - {task.start})
    ids = [here] + left
    n_obj = sum(1 for _, l in task.placement if l in left)
    big = 1 + len(left) * int(dist.max(initial=0)) + task.pickup_cost * n_obj
    travel = tuple(
        tuple(
            big if (a == 0 and ids[b] in forbidden) else int(dist[index[ids[a]], index[ids[b]]])
            for b in range(len(ids))
        )
        for a in range(len(ids))
    )
    locs = (START,) + tuple(f"v{i}" for i in range(1, len(ids)))
    rename = dict(zip(ids, locs))
    sub = Task(
        domain_name=task.domain_name,
        scene_name=task.scene_name,
        scene_sha256=task.scene_sha256,
        rank=task.rank,
        locations=locs,
        placement=tuple((o, rename[l]) for o, l in task.placement if l in left),
        travel=travel,
        pickup_cost=task.pickup_cost,
        representatives=tuple(task.representatives[index[l]] for l in ids),
        params=task.params,
    )
    return sub, ids


def lawler_plans(
    tf: TaskFiles, n: int, timeout_s: float, solve: Solver, name: str, optimal: bool
) -> list[SymbolicPlan]:
    """Up to n distinct plans, cheapest first when `solve` is optimal.

    Tasks with place goals or a capacity are not visit-order tasks, so this partitioning does
    not apply to them: they get the one best plan (clingo enumerates their cost levels)."""
    if not tf.task.collect_only:
        _log.info("%s: top-n by visit-order partitioning needs a collect-only task; one plan", name)
        return [solve(tf.task, timeout_s)]
    t0 = time.perf_counter()
    deadline = t0 + timeout_s
    calls = 0

    def best_in(prefix: list[str], forbidden: set[str]) -> tuple[int, list[str]] | SymbolicPlan | None:
        nonlocal calls
        sub, ids = subtask(tf, prefix, forbidden)
        if not sub.placement:
            order = list(prefix)
        else:
            calls += 1
            plan = solve(sub, max(0.01, deadline - time.perf_counter()))
            if not plan.steps:
                return plan
            back = {f"v{i}": ids[i] for i in range(1, len(ids))}
            order = list(prefix) + [back[l] for l in _arrival_order(plan, {l for _, l in sub.placement})]
            if not plan.ok:  # a timeout's best plan of the subtask, in the task's own location names
                steps = steps_for_order(tf, order)
                cost = plan_cost(tf.task, steps)
                return SymbolicPlan(plan.status, steps, cost, plan.wall_time_s, name, plan.stats, plan.log)
        first = order[len(prefix)] if len(order) > len(prefix) else None
        if first in forbidden:
            return None  # every plan of the subspace uses a forbidden leg: it is empty
        return plan_cost(tf.task, steps_for_order(tf, order)), order

    root = best_in([], set())
    if isinstance(root, SymbolicPlan) or root is None:
        return [root] if isinstance(root, SymbolicPlan) else []
    heap: list[tuple[int, list[str], int, tuple[str, ...]]] = [(root[0], root[1], 0, ())]
    out: list[SymbolicPlan] = []
    while heap and len(out) < n:
        cost, order, fixed, excl = heapq.heappop(heap)
        status = PlanStatus.SOLVED_OPTIMAL if optimal and cost == root[0] else PlanStatus.SOLVED
        out.append(
            SymbolicPlan(
                status, steps_for_order(tf, order), cost, time.perf_counter() - t0, name, {"planner_calls": calls}
            )
        )
        if len(out) == n:
            break
        for i in range(fixed, len(order)):
            forbidden = set(excl if i == fixed else ()) | {order[i]}
            child = best_in(order[:i], forbidden)
            if isinstance(child, SymbolicPlan):
                return out  # a sub-solve failed or ran out of time: stop with what is proven
            if child is not None:
                heapq.heappush(heap, (child[0], child[1], i, tuple(sorted(forbidden))))
    return out


def _arrival_order(plan: SymbolicPlan, targets: set[str]) -> list[str]:
    """Goal locations in the order the plan first arrives at them. A plan that passes a
    location before picking there costs at least the canonical plan of this order."""
    seen: list[str] = []
    for s in plan.steps:
        if s.action == "goto" and s.args[1] in targets and s.args[1] not in seen:
            seen.append(s.args[1])
    return seen
