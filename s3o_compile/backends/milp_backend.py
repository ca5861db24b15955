"""The `milp` backend: collect-only tasks as an exact open-path MILP (scipy's HiGHS).

A collect-only plan is determined by its visit order (legs at shortest-path closure cost,
`s3o_compile.travel`), so the task is an open travelling-salesman path from the start.
`s3o_compile.backends.relaxation` solves it as a MILP (every location left once, every goal location
entered once) with subtour cuts added lazily until the integer solution is one path (measured
faster than separating the relaxation's cuts first):
`solved-optimal` is HiGHS's proof of optimality for the visit order, nothing more. At the
deadline the best plan known (the local-search path, or a MILP path if one is better) comes
back as `timeout`, never labelled optimal unless its cost meets the proven lower bound.
Tasks with place goals or a capacity are not visit orders and are refused (exit 2), as
`exhaustive` refuses them. `plans(n)` by Lawler partitioning (`backends.topk`).
"""

from __future__ import annotations

import time

from s3o_compile import travel
from s3o_compile.backends import PlanStatus, SymbolicPlan, TaskLike, check_timeout, localsearch, relaxation
from s3o_compile.backends.taskfiles import TaskFiles, steps_for_order, task_files
from s3o_compile.backends.topk import lawler_plans
from s3o_compile.errors import InputError
from s3o_compile.task import plan_cost


def make(kind: str, arg: str) -> MilpBackend:
    return MilpBackend()


class MilpBackend:
    """Exact for collect-only tasks; needs only scipy (a core dependency)."""

    name = "milp"

    def available(self) -> bool:
        return True

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan:
        check_timeout(timeout_s)
        with task_files(task) as tf:
            return solve_files(tf, timeout_s)

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]:
        check_timeout(timeout_s)
        with task_files(task) as tf:
            if n <= 1:
                return [solve_files(tf, timeout_s)]
            return lawler_plans(tf, n, timeout_s, self.solve, self.name, True)


def solve_files(tf: TaskFiles, timeout_s: float) -> SymbolicPlan:
    t0 = time.perf_counter()
    task = tf.task
    if not task.collect_only:
        raise InputError(
            f"--backend milp: {tf.dir}: a task with place goals or a capacity is not a visit-order task; "
            "use clingo or fd"
        )
    dist, _ = travel.closure(task.travel)
    index = {l: i for i, l in enumerate(task.locations)}
    start = index[task.start]
    nodes = [start] + sorted({index[l] for _, l in task.placement} - {start})
    # what a timeout returns; its kicks stop at a quarter of the budget so the MILP gets the rest
    best = localsearch.heuristic_path(dist, nodes, start, deadline=t0 + 0.25 * timeout_s)
    # HiGHS checks its time limit between phases and overruns it under load: keep a margin so
    # the timeout stays a wall-clock promise for the whole call
    left = timeout_s - (time.perf_counter() - t0) - max(0.2, 0.05 * timeout_s)
    path, proven, lb = (None, False, 0) if left <= 0 else relaxation.exact_path(dist, nodes, start, left)
    stats = {"path_lower_bound": lb}
    if path is not None and relaxation.path_cost(dist, path) <= relaxation.path_cost(dist, best):
        best = path
    length = relaxation.path_cost(dist, best)
    proven = proven or length <= stats["path_lower_bound"]
    steps = steps_for_order(tf, [task.locations[i] for i in best[1:]])
    status = PlanStatus.SOLVED_OPTIMAL if proven else PlanStatus.TIMEOUT
    return SymbolicPlan(status, steps, plan_cost(task, steps), time.perf_counter() - t0, "milp", stats)
