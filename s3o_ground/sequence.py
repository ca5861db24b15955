"""Task-level sequences: what a symbolic plan fixes and what grounding optimises.

A symbolic plan of a compiled task is a chain of `goto(from, to)` and `pickup(o, l)`. Its
motion-level parameters are one base position per *visit* (each goto's target), so the
plan reduces to the ordered visits with the objects picked at each. `from_steps` reads the
steps of any backend's `SymbolicPlan`; `cheapest_orders` is an exact built-in planner (the
`exhaustive` backend: every visit order of the goal locations, cheapest first) used when no
solver backend is wanted, and by the benchmark's oracle.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from typing import Any, Iterable

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.task import SymbolicTask

MAX_EXHAUSTIVE_LOCATIONS = 9  # 9! = 362,880 orders: still well under a second
_CALL = re.compile(r"^\(?\s*([A-Za-z_-]+)\s*[( ]\s*([^()]*?)\s*\)?\s*\)?$")


@dataclass(frozen=True)
class Visit:
    """One goto target and the objects picked there (possibly none: a pass-through)."""

    location: str
    objects: tuple[str, ...]


@dataclass(frozen=True)
class TaskSequence:
    """The ordered visits of one task-level plan, with the plan's symbolic text and cost."""

    visits: tuple[Visit, ...]
    steps: tuple[str, ...]  # "goto(start, l1)", "pickup(cup-1, l1)", ...
    cost: int | None = None  # the symbolic cost in tenths of a second, when known

    @property
    def picked(self) -> tuple[str, ...]:
        return tuple(o for v in self.visits for o in v.objects)


def _parse_step(step: Any) -> tuple[str, tuple[str, ...]]:
    """(action, args) of a step given as text, a sequence, a mapping or an object."""
    if isinstance(step, str):
        m = _CALL.match(step.strip())
        if not m:
            raise InputError(f"symbolic plan: cannot read step {step!r}")
        args = tuple(a for a in re.split(r"[,\s]+", m.group(2)) if a)
        return m.group(1).lower(), args
    if isinstance(step, dict):
        return str(step.get("action", step.get("name"))).lower(), tuple(str(a) for a in step.get("args", ()))
    if isinstance(step, (list, tuple)):
        return str(step[0]).lower(), tuple(str(a) for a in step[1:])
    action = getattr(step, "action", None) or getattr(step, "name", None)
    return str(action).lower(), tuple(str(a) for a in getattr(step, "args", ()))


def from_steps(steps: Iterable[Any], start: str, cost: int | None = None) -> TaskSequence:
    """Visits of a plan's steps; InputError when a pickup happens away from the robot."""
    visits: list[tuple[str, list[str]]] = []
    here = start
    text = []
    for step in steps:
        action, args = _parse_step(step)
        if action == "goto" and len(args) == 2:
            if args[0] != here:
                raise InputError(f"symbolic plan: goto{args} starts away from the robot at {here}")
            here = args[1]
            visits.append((here, []))
            text.append(f"goto({args[0]}, {args[1]})")
        elif action == "pickup" and len(args) == 2:
            if args[1] != here or not visits:
                raise InputError(f"symbolic plan: pickup{args} away from the robot at {here}")
            visits[-1][1].append(args[0])
            text.append(f"pickup({args[0]}, {args[1]})")
        else:
            raise InputError(f"symbolic plan: unknown step {action}{args}")
    return TaskSequence(tuple(Visit(l, tuple(o)) for l, o in visits), tuple(text), cost)


def sequence_from_order(task: SymbolicTask, order: Iterable[str]) -> TaskSequence:
    """The plan that visits `order` (goal locations) once each and picks everything there."""
    here, steps = task.start, []
    for loc in order:
        steps.append(("goto", here, loc))
        steps += [("pickup", o, loc) for o, l in task.placement if l == loc]
        here = loc
    return from_steps(steps, task.start, plan_cost(task, order))


def plan_cost(task: SymbolicTask, order: Iterable[str]) -> int:
    index = {l: i for i, l in enumerate(task.locations)}
    chain = [0] + [index[l] for l in order]
    return sum(task.travel[a][b] for a, b in zip(chain, chain[1:])) + task.pickup_cost * len(task.placement)


def goal_locations(task: SymbolicTask) -> tuple[str, ...]:
    wanted = {l for _, l in task.placement}
    return tuple(l for l in task.locations if l in wanted)


def cheapest_orders(task: SymbolicTask, n: int) -> list[TaskSequence]:
    """Up to n visit orders of the goal locations, cheapest first (ties: lexicographic).

    Exact for the single-visit plans; the compiler's travel costs satisfy the triangle
    inequality (geodesic + constant), so no cheaper plan revisits a location.
    """
    locs = goal_locations(task)
    if len(locs) > MAX_EXHAUSTIVE_LOCATIONS:
        raise InputError(f"--backend exhaustive: {len(locs)} locations is too many (at most {MAX_EXHAUSTIVE_LOCATIONS})")
    if not locs:
        return []
    index = {l: i for i, l in enumerate(task.locations)}
    travel = np.asarray(task.travel, dtype=np.int64)
    perms = np.array(list(itertools.permutations([index[l] for l in locs])), dtype=np.int64)
    chain = np.concatenate([np.zeros((len(perms), 1), dtype=np.int64), perms], axis=1)
    costs = travel[chain[:, :-1], chain[:, 1:]].sum(axis=1)
    best = np.lexsort((np.arange(len(perms)), costs))[: max(n, 0)]
    return [sequence_from_order(task, [task.locations[i] for i in perms[b]]) for b in best]
