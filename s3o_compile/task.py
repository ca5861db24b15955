"""The symbolic task of one partition: what every emitter writes and every backend solves.

It is the boundary between the state-space optimiser (which decides the locations and their
representative poses) and the planner files (PDDL, ASP). Costs are integers in tenths of a
second so that PDDL action costs, ASP `#minimize` and the plan cost all agree exactly.

One task for every scene: goal objects are collected into the bin (`pickup`), or, with a
place goal, carried in the gripper (`pick`) to their target (`place`); a bin with a capacity is
emptied at the drop-off (`unload`). The gripper holds one object, so a place goal's `pick` is
followed by its `place` with nothing picked in between, and an `unload` needs the gripper empty.
A collect-only task (no place goals, no capacity) is the paper's visit-and-pick task: a plan is a
visit order. Every plan is a sequence of *events*, each with the location where it starts and
the one where it ends: `pickup(o)` at o's location, or `deliver(o)` (`pick(o)` at o's location,
then `place(o)` at its target's location), with an optional `unload` between two events. A leg
between locations costs the shortest-path closure of the travel matrix, so the sequence
determines the plan and its cost: this is what the ASP event encoding chooses and what the
reference search enumerates.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from s3o_compile.record import Record

START = "start"  # scene-side id of the robot's start location (its start pose)
# action name -> arity: goto(from, to), pickup(object, location) into the bin, pick(object,
# location) into the gripper, place(object, location) at its target, unload(location) the bin
ACTIONS = {"goto": 2, "pickup": 2, "pick": 2, "place": 2, "unload": 1}
PICKUP, DELIVER = "pickup", "deliver"  # event kinds
_ID = r"[A-Za-z][A-Za-z0-9_-]*"
_TEXT = re.compile(rf"({_ID})\(((?:{_ID}(?:, {_ID})*)?)\)")


class Step(Record):
    """One step of a task-level plan in scene ids, e.g. `goto(from, to)` or `pickup(object, location)`.

    The single step shape of every stage (backends, `SymbolicPlan`, `TaskSequence`, the TAMP
    loop, `s3o-plan/1`). Two JSON forms, both read strictly: `{"action": ..., "args": [...]}`
    in symbolic plans, and the text `goto(start, l1)` in `s3o-plan/1`'s `symbolic_plan`.
    """

    action: str
    args: tuple[str, ...]

    def __post_init__(self) -> None:
        if ACTIONS.get(self.action) != len(self.args) or not all(isinstance(a, str) and a for a in self.args):
            raise ValueError(f"not a plan step: {self.action}{tuple(self.args)}")

    def __str__(self) -> str:
        return f"{self.action}({', '.join(self.args)})"

    @classmethod
    def parse(cls, text: Any) -> Step:
        """The step written as `goto(start, l1)`; ValueError on anything else."""
        m = _TEXT.fullmatch(text) if isinstance(text, str) else None
        if m is None:
            raise ValueError(f"not a plan step: {text!r} (expected e.g. 'goto(start, l1)')")
        return cls(m.group(1), tuple(m.group(2).split(", ")) if m.group(2) else ())

    def to_json(self) -> dict[str, Any]:
        return {"action": self.action, "args": list(self.args)}

    @classmethod
    def from_json(cls, d: Any) -> Step:
        if not isinstance(d, dict) or set(d) != {"action", "args"} or not isinstance(d["args"], list):
            raise ValueError(f"not a plan step: {d!r} (expected {{'action': ..., 'args': [...]}})")
        return cls(d["action"], tuple(d["args"]))


class Event(Record):
    """One node of the event sequence: `kind` pickup or deliver, its object, and the
    locations where it starts (the pick) and ends (the pick for pickup, the place for deliver)."""

    kind: str
    obj: str
    entry: str
    exit: str

    @property
    def fills_bin(self) -> bool:
        return self.kind == PICKUP

    @property
    def manipulations(self) -> int:
        return 1 if self.kind == PICKUP else 2


class Task(Record):
    """A task over symbolic locations, in the scene's own ids.

    `locations[0]` is always `START`; `travel[i][j]` is the cost of goto(locations[i],
    locations[j]) = round(10 * (len/v + gamma)); `placement` maps every goal object (collected
    or placed) to the location whose region it belongs to; `pickup_cost` = round(10 * delta),
    the cost of every manipulation. `places` maps each object to be placed to the location
    holding its target; the other goal objects are collected. `capacity` is None for an
    unlimited bin; `drop_off` is the location whose region serves the drop-off table (None when
    there is none). `after` holds the pairs (a, b) where a's place target is occupied by b: a
    is placed only once b has left its spot (the compiler finds them in the scene).
    """

    domain_name: str
    scene_name: str
    scene_sha256: str
    rank: int
    locations: tuple[str, ...]
    placement: tuple[tuple[str, str], ...]  # (object id, location id), goal objects only
    travel: tuple[tuple[int, ...], ...]
    pickup_cost: int
    representatives: tuple[tuple[float, float], ...]  # pose (x, y) of each location
    params: tuple[tuple[str, Any], ...] = ()  # scene planner constants, for file headers
    places: tuple[tuple[str, str], ...] = ()  # (object id, location of its target): place goals
    capacity: int | None = None  # objects the bin holds; None: unlimited
    drop_off: str | None = None  # location where the bin is emptied
    # (a, b): a's place target is where b stands, so place(a) only once b has left its spot
    # (picked up or picked); b is a collect goal or placed elsewhere
    after: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        if self.capacity is not None and self.capacity < 1:
            raise ValueError("capacity must be at least 1")

    @property
    def start(self) -> str:
        return self.locations[0]

    @property
    def goal(self) -> tuple[str, ...]:
        return tuple(o for o, _ in self.placement)

    @property
    def placed(self) -> frozenset[str]:
        """The objects with a place goal."""
        return frozenset(o for o, _ in self.places)

    @property
    def collected(self) -> tuple[str, ...]:
        """The collect goals (into the bin), in placement order."""
        placed = self.placed
        return tuple(o for o, _ in self.placement if o not in placed)

    @property
    def collect_only(self) -> bool:
        """No place goals and no capacity: a plan is a visit order (the paper's task)."""
        return not self.places and self.capacity is None

    @property
    def needs_unload(self) -> bool:
        """True when the bin cannot hold every collect goal at once."""
        return self.capacity is not None and self.capacity < len(self.collected)

    def location_of(self, object_id: str) -> str:
        return dict(self.placement)[object_id]

    def target_of(self, object_id: str) -> str:
        return dict(self.places)[object_id]

    def cost(self, frm: str, to: str) -> int:
        index = {l: i for i, l in enumerate(self.locations)}
        return self.travel[index[frm]][index[to]]

    @property
    def events(self) -> tuple[Event, ...]:
        """The events of the task, in placement order (the task's goal order)."""
        placed = self.placed
        return tuple(
            Event(DELIVER, o, l, self.target_of(o)) if o in placed else Event(PICKUP, o, l, l)
            for o, l in self.placement
        )

    def walk(self, frm: str, to: str) -> list[tuple[str, str]]:
        """The gotos of the cheapest walk frm -> to over the travel matrix (none when frm == to)."""
        from s3o_compile import travel  # numpy-only; kept lazy so this module stays light

        if frm == to:
            return []
        index = {l: i for i, l in enumerate(self.locations)}
        _, nxt = travel.closure(self.travel)
        hops = travel.path(nxt, index[frm], index[to])
        return [(self.locations[a], self.locations[b]) for a, b in zip(hops, hops[1:])]

    def event_steps(self, order: Sequence[Event], unload_before: set[int]) -> list[Step]:
        """The plan of an event sequence: `order` in execution order, `unload_before` the indices
        of the events preceded by an unload at the drop-off."""
        steps: list[Step] = []
        here = self.start
        for k, event in enumerate(order):
            if k in unload_before:
                if self.drop_off is None:
                    raise ValueError("an unload needs a drop-off")
                steps += [Step("goto", leg) for leg in self.walk(here, self.drop_off)]
                steps.append(Step("unload", (self.drop_off,)))
                here = self.drop_off
            steps += [Step("goto", leg) for leg in self.walk(here, event.entry)]
            if event.kind == PICKUP:
                steps.append(Step("pickup", (event.obj, event.entry)))
            else:
                steps.append(Step("pick", (event.obj, event.entry)))
                steps += [Step("goto", leg) for leg in self.walk(event.entry, event.exit)]
                steps.append(Step("place", (event.obj, event.exit)))
            here = event.exit
        return steps

    def to_json(self) -> dict[str, Any]:
        extra = not self.collect_only or self.drop_off is not None
        tidy = {"places": [list(p) for p in self.places], "capacity": self.capacity, "drop_off": self.drop_off}
        if self.after:  # only then: tasks without dependencies keep their bytes
            tidy["after"] = [list(p) for p in self.after]
        return {
            "domain_name": self.domain_name,
            "scene_name": self.scene_name,
            "scene_sha256": self.scene_sha256,
            "rank": self.rank,
            "locations": list(self.locations),
            "placement": [list(p) for p in self.placement],
            "travel": [list(r) for r in self.travel],
            "pickup_cost": self.pickup_cost,
            "representatives": [list(r) for r in self.representatives],
            "params": {k: v for k, v in self.params},
        } | ({"tidy": tidy} if extra else {})

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Task:
        tidy = d.get("tidy", {})
        cap = tidy.get("capacity")
        return cls(
            domain_name=d["domain_name"],
            scene_name=d["scene_name"],
            scene_sha256=d["scene_sha256"],
            rank=int(d["rank"]),
            locations=tuple(d["locations"]),
            placement=tuple((o, l) for o, l in d["placement"]),
            travel=tuple(tuple(int(c) for c in r) for r in d["travel"]),
            pickup_cost=int(d["pickup_cost"]),
            representatives=tuple((float(x), float(y)) for x, y in d["representatives"]),
            params=tuple(sorted(d.get("params", {}).items())),
            places=tuple((str(o), str(l)) for o, l in tidy.get("places", ())),
            capacity=None if cap is None else int(cap),
            drop_off=tidy.get("drop_off"),
            after=tuple((str(a), str(b)) for a, b in tidy.get("after", ())),
        )


def plan_cost(task: Task, steps: Sequence[Step]) -> int:
    """The cost of `steps` on `task`, by simulating them; ValueError if a step is not
    applicable or the goal is not reached. The one plan-cost function: every backend's
    cost is this replay (an independent check of the solver), never the solver's own sum.

    One object in the gripper and nothing picked while it is full, `capacity` objects in the
    bin, `unload` at the drop-off with the gripper empty, a place only where no object still
    stands (`after`); every manipulation costs delta."""
    where = dict(task.placement)
    placed = task.placed
    waits: dict[str, set[str]] = {}
    for waiter, blocker in task.after:
        waits.setdefault(waiter, set()).add(blocker)
    left: set[str] = set()  # objects lifted from their spot
    index = {l: i for i, l in enumerate(task.locations)}
    robot, holding, fill, cost = task.start, None, 0, 0
    done: set[str] = set()
    for k, s in enumerate(steps):
        a = s.args
        if s.action == "goto" and a[0] == robot and a[1] in index:
            cost += task.travel[index[robot]][index[a[1]]]
            robot = a[1]
            continue
        can_take = holding is None and len(a) == 2 and where.get(a[0]) == a[1] == robot and a[0] not in done
        if s.action == "pickup" and can_take and a[0] not in placed and (task.capacity is None or fill < task.capacity):
            done.add(a[0])
            left.add(a[0])
            fill += 1
        elif s.action == "pick" and can_take and a[0] in placed:
            holding = a[0]
            left.add(a[0])
        elif (
            s.action == "place"
            and holding == a[0]
            and task.target_of(a[0]) == a[1] == robot
            and waits.get(a[0], set()) <= left
        ):
            holding = None
            done.add(a[0])
        elif s.action == "unload" and task.capacity is not None and a[0] == task.drop_off == robot and holding is None:
            fill = 0
        else:
            raise ValueError(f"step {k + 1} {s} is not applicable")
        cost += task.pickup_cost
    if done != set(where):
        raise ValueError(f"goal not reached: {sorted(set(where) - done)} not collected or placed")
    return cost
