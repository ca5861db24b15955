"""Task-level sequences: what a symbolic plan fixes and what grounding optimises.

A symbolic plan of a compiled task is a chain of `goto(from, to)` and `pickup(o, l)` steps
(`s3o_compile.task.Step`, the one step type of every stage). Its motion-level parameters are
one base position per *visit* (each goto's target), so the plan reduces to the ordered visits
with the objects picked at each. `from_plan` reads any backend's `SymbolicPlan` (the built-in
exact planner is the ordinary `exhaustive` backend, `s3o_compile.backends.exhaustive`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from s3o_compile.backends import SymbolicPlan
from s3o_compile.errors import InputError
from s3o_compile.task import Step


@dataclass(frozen=True)
class Visit:
    """One goto target and the objects picked there (possibly none: a pass-through)."""

    location: str
    objects: tuple[str, ...]


@dataclass(frozen=True)
class TaskSequence:
    """The ordered visits of one task-level plan, with the plan's steps and cost."""

    visits: tuple[Visit, ...]
    steps: tuple[Step, ...]
    cost: int | None = None  # the symbolic cost in tenths of a second, when known

    @property
    def picked(self) -> tuple[str, ...]:
        return tuple(o for v in self.visits for o in v.objects)


def from_steps(steps: Iterable[Step], start: str, cost: int | None = None) -> TaskSequence:
    """Visits of a plan's steps; InputError when a step is not a goto from where the robot
    is or a pickup where it is."""
    visits: list[tuple[str, list[str]]] = []
    here = start
    kept: list[Step] = []
    for step in steps:
        if not isinstance(step, Step):
            raise TypeError(f"symbolic plan: steps must be Step objects, got {type(step).__name__}")
        if step.action == "goto":
            if step.args[0] != here:
                raise InputError(f"symbolic plan: {step} starts away from the robot at {here}")
            here = step.args[1]
            visits.append((here, []))
        elif step.action == "pickup":
            if step.args[1] != here or not visits:
                raise InputError(f"symbolic plan: {step} away from the robot at {here}")
            visits[-1][1].append(step.args[0])
        else:
            raise InputError(f"symbolic plan: unknown step {step}")
        kept.append(step)
    return TaskSequence(tuple(Visit(l, tuple(o)) for l, o in visits), tuple(kept), cost)


def from_plan(plan: SymbolicPlan, start: str) -> TaskSequence:
    """The sequence of a solved plan (its cost is the replayed plan cost)."""
    return from_steps(plan.steps, start, plan.cost)
