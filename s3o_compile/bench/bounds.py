"""A machine-independent upper bound for a suite instance: one deterministic local search.

A collect-only plan is a visit order of the goal locations (an open path from the start,
legs at closure cost, plus one pickup per object). A plan with place goals or a capacity is
a sequence of events (`Task.events`: pick up an object, or deliver one: pick, carry, place)
with unloads at the drop-off in between; the bound fixes the unload policy (unload only when
the bin is full and the next event picks up) and searches the event order. Either sequence
is searched alike (`backends.localsearch`: nearest neighbour by the cost of appending, then
2-opt and or-opt to a local optimum), in integer arithmetic and a fixed move order, so the
same instance gives the same bound on every machine (unlike an incumbent found under a time
limit). An event order's plan is replayed by `plan_cost`, so the bound is a valid plan's cost.
"""

from __future__ import annotations

from s3o_compile import travel
from s3o_compile.backends import localsearch, relaxation
from s3o_compile.task import PICKUP, Event, Task, plan_cost


def upper_bound(task: Task) -> int:
    """The cost of the local-search plan of any task."""
    if task.collect_only:
        return order_cost(task, local_search_order(task))
    order = event_local_search(task)
    cost = plan_cost(task, task.event_steps(order, _unloads(task, order)))
    expected = _event_cost(task, _legs(task), _index(task), order)
    if cost != expected:
        raise RuntimeError(f"{task.scene_name}: bound {expected} but its plan replays at {cost}")
    return cost


def order_cost(task: Task, order: list[str]) -> int:
    """The cost of the canonical plan visiting `order` (closure legs + every pickup)."""
    dist, _ = travel.closure(task.travel)
    index = _index(task)
    path = [index[task.start]] + [index[l] for l in order]
    return relaxation.path_cost(dist, path) + task.pickup_cost * len(task.placement)


def local_search_order(task: Task) -> list[str]:
    """A collect-only task's visit order (start excluded) at a local optimum."""
    dist, _ = travel.closure(task.travel)
    index = _index(task)
    start = index[task.start]
    goals = sorted(index[l] for l in {l for _, l in task.placement} - {task.start})

    def cost(seq: list[int]) -> int:
        return relaxation.path_cost(dist, [start] + seq)

    return [task.locations[i] for i in localsearch.improve(localsearch.nearest_neighbour(goals, cost), cost)]


def event_local_search(task: Task) -> list[Event]:
    """The event order at a local optimum of a task with place goals or a capacity."""
    if task.collect_only:
        raise ValueError("a collect-only task is a visit order (local_search_order)")
    dist, index = _legs(task), _index(task)

    def cost(seq: list[Event]) -> int:
        return _event_cost(task, dist, index, seq)

    return localsearch.improve(localsearch.nearest_neighbour(task.events, cost), cost)


def _index(task: Task) -> dict[str, int]:
    return {l: i for i, l in enumerate(task.locations)}


def _legs(task: Task) -> list[list[int]]:
    return travel.closure(task.travel)[0].tolist()


def _event_cost(task: Task, dist: list[list[int]], index: dict[str, int], order: list[Event]) -> int:
    """The cost of `order` with the unloads of `_unloads` (closure legs, delta per manipulation)."""
    unloads = _unloads(task, order)
    here, cost = index[task.start], 0
    for k, e in enumerate(order):
        if k in unloads:
            assert task.drop_off is not None
            cost += dist[here][index[task.drop_off]] + task.pickup_cost
            here = index[task.drop_off]
        cost += dist[here][index[e.entry]] + dist[index[e.entry]][index[e.exit]]
        cost += task.pickup_cost * e.manipulations
        here = index[e.exit]
    return cost


def _unloads(task: Task, order: list[Event]) -> set[int]:
    """The indices of the events preceded by an unload (the bin full, the event a pickup)."""
    out, fill = set(), 0
    for k, e in enumerate(order):
        if e.kind == PICKUP and task.capacity is not None and fill == task.capacity:
            out.add(k)
            fill = 0
        fill += int(e.kind == PICKUP)
    return out
