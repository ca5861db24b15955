"""Task-level sequences: what a symbolic plan fixes and what grounding optimises.

A symbolic plan of a compiled task is a chain of `goto(from, to)` steps and manipulations
(`pickup`, `pick`, `place`, `unload`: `s3o_compile.task.Step`, the one step type of every stage).
Its motion-level parameters are one base position per *visit* (each goto's target), so the plan
reduces to the ordered visits with the manipulations at each; each but `unload` is scored at a
heatmap site (the object for pickup and pick, `place:<object>` for place;
`s3o_compile.statespace.sites`).
`from_plan` reads any backend's `SymbolicPlan` (the built-in exact planner is the ordinary
`exhaustive` backend, `s3o_compile.backends.exhaustive`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from s3o_compile.backends import SymbolicPlan
from s3o_compile.errors import InputError
from s3o_compile.statespace.sites import place_site
from s3o_compile.task import ACTIONS, Step


@dataclass(frozen=True)
class Visit:
    """One goto target and the objects manipulated there (possibly none: a pass-through).

    `objects` are the objects of the scored manipulations in order (pickups, picks and
    places); `manipulations` holds the visit's steps in order, and is empty when they are the
    pickups of `objects` (every visit of a collect-only plan)."""

    location: str
    objects: tuple[str, ...]
    manipulations: tuple[Step, ...] = ()

    @classmethod
    def of(cls, location: str, steps: Iterable[Step]) -> Visit:
        """The visit of `steps` at `location` in its canonical form: no `manipulations` when
        they are its pickups only."""
        ms = tuple(steps)
        objects = tuple(s.args[0] for s in ms if s.action != "unload")
        return cls(location, objects, () if all(s.action == "pickup" for s in ms) else ms)

    @property
    def sites(self) -> tuple[str, ...]:
        """The heatmap site of each scored manipulation, parallel to `objects`."""
        return tuple(place_site(s.args[0]) if s.action == "place" else s.args[0] for s in self.scored)

    @property
    def scored(self) -> tuple[Step, ...]:
        """The manipulations that earn lambda * Fea^m (all but unload)."""
        return tuple(s for s in self.steps if s.action != "unload")

    @property
    def steps(self) -> tuple[Step, ...]:
        """Every manipulation at this visit, in order."""
        return self.manipulations or tuple(Step("pickup", (o, self.location)) for o in self.objects)

    @property
    def unloads(self) -> int:
        return sum(1 for s in self.manipulations if s.action == "unload")

    def actions(self) -> list[tuple[str, str]]:
        """(action, object) of the visit's manipulations in order (unload: object '')."""
        return [(m.action, "" if m.action == "unload" else m.args[0]) for m in self.steps]


@dataclass(frozen=True)
class TaskSequence:
    """The ordered visits of one task-level plan, with the plan's steps and cost."""

    visits: tuple[Visit, ...]
    steps: tuple[Step, ...]
    cost: int | None = None  # the symbolic cost in tenths of a second, when known

    @property
    def picked(self) -> tuple[str, ...]:
        return tuple(o for v in self.visits for o in v.objects)

    @property
    def sites(self) -> tuple[str, ...]:
        """The heatmap site of every scored manipulation, in plan order (parallel to `picked`)."""
        return tuple(s for v in self.visits for s in v.sites)

    @property
    def manipulations(self) -> int:
        """Every manipulation, unloads included: each costs delta."""
        return len(self.picked) + sum(v.unloads for v in self.visits)

    def expected_goals(self, feasibility: np.ndarray) -> float:
        """Expected goals reached, given the Fea^m of each scored manipulation (parallel to
        `picked`): a pickup succeeds with its Fea^m, a delivery only when both its pick and its
        place do (the product of the two). Pickups only: numpy's sum, as the utility's."""
        if not any(v.manipulations for v in self.visits):
            return float(np.sum(feasibility))
        total, held = 0.0, {}
        scored = [(m.action, m.args[0]) for v in self.visits for m in v.scored]
        for (action, o), f in zip(scored, feasibility):
            if action == "pick":
                held[o] = float(f)
            elif action == "place":
                total += held.pop(o, 0.0) * float(f)
            else:
                total += float(f)
        return total


def from_steps(steps: Iterable[Step], start: str, cost: int | None = None) -> TaskSequence:
    """Visits of a plan's steps; InputError when a step is not a goto from where the robot
    is or a pickup where it is."""
    visits: list[tuple[str, list[Step]]] = []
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
        elif step.action in ACTIONS:
            if step.args[-1] != here or not visits:
                raise InputError(f"symbolic plan: {step} away from the robot at {here}")
            visits[-1][1].append(step)
        else:
            raise InputError(f"symbolic plan: unknown step {step}")
        kept.append(step)
    return TaskSequence(tuple(Visit.of(loc, ms) for loc, ms in visits), tuple(kept), cost)


def from_plan(plan: SymbolicPlan, start: str) -> TaskSequence:
    """The sequence of a solved plan (its cost is the replayed plan cost)."""
    return from_steps(plan.steps, start, plan.cost)
