"""A machine-independent upper bound for a tidy suite instance (place goals, a bin capacity).

A tidy plan is a sequence of events (`s3o_compile.task.Event`): pick up an object, or deliver one
(pick, carry, place), with unloads at the drop-off in between. The bound fixes the unload
policy (unload only when the bin is full and the next event collects) and searches the event
order: nearest neighbour from the start, then 2-opt and or-opt (segments of 1-3 events moved
anywhere, in either direction) to a local optimum, in integer arithmetic and a fixed move
order as `bounds.local_search_order` does. The plan of the order is replayed by
`task.plan_cost`, so the bound is the cost of a valid plan.
"""

from __future__ import annotations

from s3o_compile import travel
from s3o_compile.task import PICKUP, Event, Task, plan_cost


def _order_cost(task: Task, dist: list[list[int]], index: dict[str, int], order: list[Event]) -> int:
    cap, drop = task.capacity, task.drop_off
    here, fill, cost = index[task.start], 0, 0
    for e in order:
        if e.kind == PICKUP and cap is not None and fill == cap:
            assert drop is not None
            cost += dist[here][index[drop]] + task.pickup_cost
            here, fill = index[drop], 0
        cost += dist[here][index[e.entry]] + dist[index[e.entry]][index[e.exit]]
        cost += task.pickup_cost * e.manipulations
        fill += int(e.kind == PICKUP)
        here = index[e.exit]
    return cost


def _unloads(task: Task, order: list[Event]) -> set[int]:
    out, fill = set(), 0
    for k, e in enumerate(order):
        if e.kind == PICKUP and task.capacity is not None and fill == task.capacity:
            out.add(k)
            fill = 0
        fill += int(e.kind == PICKUP)
    return out


def tidy_local_search(task: Task) -> list[Event]:
    """An event order at a 2-opt / or-opt local optimum (deterministic)."""
    if task.collect_only:
        raise ValueError("not a tidy task")
    dist = travel.closure(task.travel)[0].tolist()
    index = {l: i for i, l in enumerate(task.locations)}
    left = list(task.events)
    order: list[Event] = []
    while left:  # nearest neighbour by the cost of appending the event, ties by goal order
        nxt = min(left, key=lambda e: _order_cost(task, dist, index, order + [e]))
        order.append(nxt)
        left.remove(nxt)
    best = _order_cost(task, dist, index, order)
    improved = True
    while improved:
        improved = False
        n = len(order)
        for i in range(n - 1):
            for j in range(i + 1, n):
                cand = order[:i] + order[i : j + 1][::-1] + order[j + 1 :]
                c = _order_cost(task, dist, index, cand)
                if c < best:
                    order, best, improved = cand, c, True
        for size in (1, 2, 3):
            for i in range(len(order) - size + 1):
                seg, rest = order[i : i + size], order[:i] + order[i + size :]
                moved = False
                for k in range(len(rest) + 1):
                    for s in (seg, seg[::-1]):
                        cand = rest[:k] + s + rest[k:]
                        c = _order_cost(task, dist, index, cand)
                        if c < best:
                            order, best, improved, moved = cand, c, True, True
                            break
                    if moved:
                        break
    return order


def tidy_upper_bound(task: Task) -> int:
    """The cost of the local-search plan, replayed by `plan_cost` (so it is a valid plan)."""
    if task.collect_only:
        raise ValueError("not a tidy task")
    order = tidy_local_search(task)
    steps = task.event_steps(order, _unloads(task, order))
    cost = plan_cost(task, steps)
    dist = travel.closure(task.travel)[0].tolist()
    expected = _order_cost(task, dist, {l: i for i, l in enumerate(task.locations)}, order)
    if cost != expected:
        raise RuntimeError(f"{task.scene_name}: tidy bound {expected} but its plan replays at {cost}")
    return cost
