"""An independent optimal planner for tidy tasks, written from the action semantics.

Uniform-cost search over the states of the PDDL domain itself (robot location, each
object's status, the gripper, the bin's fill level), with every action the domain has:
goto over the raw travel matrix (not its closure), pickup, pick, place, unload. It shares
no code with the encodings (no events, no closure, no regrets), so agreement with clingo
and Fast Downward checks the event abstraction as well as the files.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from typing import Any

AT, HELD, DONE = 0, 1, 2


@dataclass(frozen=True)
class Reference:
    cost: int
    steps: tuple[tuple[str, ...], ...]


def optimal_plan(task: Any) -> Reference | None:
    locs = list(task.locations)
    li = {l: i for i, l in enumerate(locs)}
    objs = [o for o, _ in task.placement]
    where = [li[l] for _, l in task.placement]
    target = {i: li[task.target_of(o)] for i, o in enumerate(objs) if o in task.placed}
    to_place = set(target)
    cap = task.capacity
    drop = li[task.drop_off] if task.drop_off is not None else None
    delta = int(task.pickup_cost)
    start = (li[task.start], tuple(AT for _ in objs), 0)
    best = {start: 0}
    parent: dict[Any, tuple[Any, tuple[str, ...]]] = {}
    heap = [(0, start)]
    while heap:
        cost, state = heapq.heappop(heap)
        if cost > best.get(state, float("inf")):
            continue
        loc, status, fill = state
        if all(s == DONE for s in status):
            steps = []
            while state in parent:
                state, step = parent[state]
                steps.append(step)
            return Reference(cost, tuple(reversed(steps)))
        holding = HELD in status
        succ = []
        for j in range(len(locs)):
            succ.append(((j, status, fill), task.travel[loc][j], ("goto", locs[loc], locs[j])))
        for i, s in enumerate(status):
            if s == AT and where[i] == loc and not holding:
                new = status[:i] + ((HELD if i in to_place else DONE),) + status[i + 1 :]
                if i in to_place:
                    succ.append(((loc, new, fill), delta, ("pick", objs[i], locs[loc])))
                elif cap is None or fill < cap:
                    succ.append(((loc, new, fill + (cap is not None)), delta, ("pickup", objs[i], locs[loc])))
            if s == HELD and target[i] == loc:
                new = status[:i] + (DONE,) + status[i + 1 :]
                succ.append(((loc, new, fill), delta, ("place", objs[i], locs[loc])))
        if cap is not None and drop == loc and not holding:
            succ.append(((loc, status, 0), delta, ("unload", locs[loc])))
        for nxt, c, step in succ:
            nc = cost + c
            if nc < best.get(nxt, float("inf")):
                best[nxt] = nc
                parent[nxt] = (state, step)
                heapq.heappush(heap, (nc, nxt))
    return None


def replay(task: Any, steps: list[tuple[str, ...]]) -> int:
    """The cost of `steps` under the tidy semantics; AssertionError on an illegal step or an
    unreached goal (the reference's own rules, independent of the encodings)."""
    li = {l: i for i, l in enumerate(task.locations)}
    where = dict(task.placement)
    robot, holding, fill, cost = task.start, None, 0, 0
    done: set[str] = set()
    for step in steps:
        act, *args = step
        if act == "goto":
            assert args[0] == robot, step
            cost += task.travel[li[robot]][li[args[1]]]
            robot = args[1]
            continue
        cost += int(task.pickup_cost)
        if act == "pickup":
            o, l = args
            assert o not in task.placed and where[o] == l == robot and holding is None and o not in done, step
            assert task.capacity is None or fill < task.capacity, step
            fill += 1
            done.add(o)
        elif act == "pick":
            o, l = args
            assert o in task.placed and where[o] == l == robot and holding is None and o not in done, step
            holding = o
        elif act == "place":
            o, l = args
            assert holding == o and task.target_of(o) == l == robot, step
            holding = None
            done.add(o)
        elif act == "unload":
            assert task.drop_off == args[0] == robot and holding is None, step
            fill = 0
        else:
            raise AssertionError(f"unknown action {step}")
    assert done == set(where) and holding is None, "goal not reached"
    return cost
