"""A machine-independent upper bound for a suite instance: deterministic local search.

A plan of this family is a visit order of the goal locations (an open path from the start,
legs at closure cost, plus one pickup per object), so a good tour heuristic gives a best
known cost where no solver proves the optimum within the budget. Nearest neighbour, then
2-opt and or-opt (segments of 1-3 moved anywhere, reversed or not) to a local optimum:
integer arithmetic and a fixed move order, so the same instance gives the same bound on
every machine (unlike an incumbent found under a time limit).
"""

from __future__ import annotations

from s3o_compile import travel
from s3o_compile.backends import localsearch, relaxation
from s3o_compile.task import Task


def order_cost(task: Task, order: list[str]) -> int:
    """The cost of the canonical plan visiting `order` (closure legs + every pickup)."""
    dist, _ = travel.closure(task.travel)
    index = {l: i for i, l in enumerate(task.locations)}
    path = [index[task.start]] + [index[l] for l in order]
    return relaxation.path_cost(dist, path) + task.pickup_cost * len(task.placement)


def local_search_order(task: Task) -> list[str]:
    """A visit order at a 2-opt / or-opt local optimum (deterministic): the open-path search
    of `backends.localsearch`, first improvement on every matrix (the committed bounds came from it)."""
    dist, _ = travel.closure(task.travel)
    index = {l: i for i, l in enumerate(task.locations)}
    start = index[task.start]
    goals = sorted(index[l] for l in {l for _, l in task.placement} - {task.start})
    path = localsearch.first_improvement_search(dist, localsearch.greedy_path(dist, [start] + goals, start))
    return [task.locations[i] for i in path[1:]]
