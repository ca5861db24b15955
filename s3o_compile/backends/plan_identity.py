"""What counts as one plan when k best plans are listed: the plan space of our encodings.

A top-k planner on the PDDL (SymK) enumerates *action sequences*: the same visits with the
pickups at a location swapped, walks with a detour or a useless last goto, a second unload in
a row are all different plans to it. Our encodings enumerate one plan per
*identity*, and a leg is always the cheapest walk (`s3o_compile.travel.closure`):

- collect-only task: the visit order (locations in the order of their first pickup,
  `SymbolicPlan.visit_order`), as in clingo's encoding and `topk.lawler_plans`;
- a task with place goals or a capacity (`Task.events`): the event sequence (pickup o /
  deliver o) and the events preceded by an unload, where consecutive pickups at one location
  count once (the event encoding of `emit.asp` takes them in id order). Its unloads come only
  when the bin cannot take every pickup, at most one between two events, none after the last,
  at most (pickups - 1) in all (the encoding's trips), and never with an empty bin: that unload is
  the PDDL action `unload(l, lvl0, lvl0)`, which changes no fact, so Fast Downward's
  translator drops it and SymK can never list such a plan (clingo's top-n forbids it too).
  Any other unload is dominated (deleting it leaves a valid plan of the same events that
  costs less), and a plan with one is outside the space (`plan_key` is None).

Every PDDL plan of an identity costs at least that identity's canonical plan, so the first
plan of each identity in a cost-ordered stream is its cheapest, and deduplicating the stream
by `plan_key` yields the k best plans of our space.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence

from s3o_compile.task import DELIVER, PICKUP, Step, Task

MAX_COUNTED_EVENTS = 14  # plan_count's subset DP: 2^14 subsets x events x fill x unloads


def plan_key(task: Task, steps: Sequence[Step]) -> Hashable | None:
    """The identity of a plan (equal for plans our encodings count once); None for a plan
    with a dominated unload (outside the space)."""
    if task.collect_only:
        seen: list[str] = []
        for s in steps:
            if s.action != "goto" and s.args[-1] not in seen:
                seen.append(s.args[-1])
        return tuple(seen)
    where = dict(task.placement)
    seq: list[tuple[str, str]] = []
    unloads: list[int] = []  # index of the event each unload precedes
    in_bin, empty_unload = 0, False
    for s in steps:
        if s.action == "pickup":
            seq.append((PICKUP, s.args[0]))
            in_bin += 1
        elif s.action == "pick":
            seq.append((DELIVER, s.args[0]))
        elif s.action == "unload":
            unloads.append(len(seq))
            empty_unload, in_bin = empty_unload or in_bin == 0, 0
    n_collect = sum(1 for kind, _ in seq if kind == PICKUP)
    if unloads and (
        empty_unload
        or not task.needs_unload
        or max(unloads) >= len(seq)
        or len(set(unloads)) < len(unloads)
        or len(unloads) > n_collect - 1
    ):
        return None
    i = 0
    while i < len(seq):  # sort each run of consecutive pickups at one location
        j = i
        while j + 1 < len(seq) and seq[j][0] == seq[j + 1][0] == PICKUP and where[seq[j][1]] == where[seq[j + 1][1]]:
            j += 1
        seq[i : j + 1] = sorted(seq[i : j + 1])
        i = j + 1
    return tuple(seq), tuple(sorted(unloads))


def plan_count(task: Task, limit: int) -> int:
    """min(limit, the number of plans of the task's space); `limit` when an event-sequence
    task has too many events to count (more than MAX_COUNTED_EVENTS)."""
    if task.collect_only:
        goals = {l for _, l in task.placement} - {task.start}
        return min(limit, math.factorial(len(goals)))
    evs = task.events
    if len(evs) > MAX_COUNTED_EVENTS:
        return limit
    n_collect = sum(1 for e in evs if e.kind == PICKUP)
    unload = task.needs_unload
    if unload and task.drop_off is None:
        return 0
    cap = task.capacity if task.capacity is not None else n_collect
    full = (1 << len(evs)) - 1
    memo: dict[tuple[int, int, int, int], int] = {}

    def completions(mask: int, last: int, fill: int, used: int) -> int:
        """Plans that continue from events `mask` done, `last` the latest (-1 = start), `fill`
        pickups in the bin, `used` unloads made."""
        if mask == full:
            return 1
        key = (mask, last, fill, used)
        if key not in memo:
            total = 0
            for j, e in enumerate(evs):
                if mask >> j & 1:
                    continue
                prev = evs[last] if last >= 0 else None
                if prev is not None and prev.kind == e.kind == PICKUP and prev.exit == e.entry and j < last:
                    continue  # consecutive pickups at one location: one order only
                c = int(e.kind == PICKUP)
                if fill + c <= cap:
                    total += completions(mask | 1 << j, j, fill + c, used)
                if unload and fill > 0 and used < n_collect - 1:
                    total += completions(mask | 1 << j, j, c, used + 1)
            memo[key] = total
        return memo[key]

    return min(limit, completions(0, -1, 0, 0))
