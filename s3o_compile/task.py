"""The symbolic task of one partition: what every emitter writes and every backend solves.

It is the boundary between the state-space optimiser (which decides the locations and their
representative poses) and the planner files (PDDL, ASP). Costs are integers in tenths of a
second so that PDDL action costs, ASP `#minimize` and the plan cost all agree exactly.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from s3o_compile.record import Record
from s3o_compile.tidy import TidyGoals

START = "start"  # scene-side id of the robot's start location (its start pose)
# action name -> arity: goto(from, to), pickup(object, location); tidy tasks (s3o_compile.tidy)
# use collect / pick / place(object, location) and unload(location) instead of pickup.
ACTIONS = {"goto": 2, "pickup": 2, "collect": 2, "pick": 2, "place": 2, "unload": 1}
_ID = r"[A-Za-z][A-Za-z0-9_-]*"
_TEXT = re.compile(rf"({_ID})\(((?:{_ID}(?:, {_ID})*)?)\)")


class Step(Record):
    """One step of a task-level plan in scene ids: `goto(from, to)` or `pickup(object, location)`.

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


class SymbolicTask(Record):
    """A visit-and-pick task over symbolic locations, in the scene's own ids.

    `locations[0]` is always `START`; `travel[i][j]` is the cost of goto(locations[i],
    locations[j]) = round(10 * (len/v + gamma)); `placement` maps every goal object to the
    location whose region it belongs to; `pickup_cost` = round(10 * delta).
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
    tidy: TidyGoals | None = None  # place goals / capacity / drop-off; None: collect everything

    @property
    def start(self) -> str:
        return self.locations[0]

    @property
    def goal(self) -> tuple[str, ...]:
        return tuple(o for o, _ in self.placement)

    def location_of(self, object_id: str) -> str:
        return dict(self.placement)[object_id]

    def cost(self, frm: str, to: str) -> int:
        index = {l: i for i, l in enumerate(self.locations)}
        return self.travel[index[frm]][index[to]]

    def to_json(self) -> dict[str, Any]:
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
        } | ({} if self.tidy is None else {"tidy": self.tidy.to_json()})

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> SymbolicTask:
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
            tidy=TidyGoals.from_json(d["tidy"]) if "tidy" in d else None,
        )


def plan_cost(task: SymbolicTask, steps: Sequence[Step]) -> int:
    """The cost of `steps` on `task`, by simulating them; ValueError if a step is not
    applicable or the goal is not reached. The one plan-cost function: every backend's
    cost is this replay (an independent check of the solver), never the solver's own sum."""
    if task.tidy is not None:
        return _tidy_plan_cost(task, task.tidy, steps)
    where = dict(task.placement)
    index = {l: i for i, l in enumerate(task.locations)}
    robot, held, cost = task.start, set(), 0
    for k, s in enumerate(steps):
        if s.action == "goto" and s.args[0] == robot and s.args[1] in index:
            cost += task.travel[index[robot]][index[s.args[1]]]
            robot = s.args[1]
        elif s.action == "pickup" and where.get(s.args[0]) == s.args[1] == robot and s.args[0] not in held:
            held.add(s.args[0])
            cost += task.pickup_cost
        else:
            raise ValueError(f"step {k + 1} {s} is not applicable")
    if held != set(where):
        raise ValueError(f"goal not reached: {sorted(set(where) - held)} not in hand")
    return cost


def _tidy_plan_cost(task: SymbolicTask, goals: TidyGoals, steps: Sequence[Step]) -> int:
    """plan_cost under the tidy rules: one object in the gripper and nothing picked while it
    is full, `capacity` objects in the bin, `unload` at the drop-off with the gripper empty."""
    where = dict(task.placement)
    index = {l: i for i, l in enumerate(task.locations)}
    robot, holding, fill, cost = task.start, None, 0, 0
    done: set[str] = set()
    for k, s in enumerate(steps):
        a = s.args
        free_hand = holding is None
        if s.action == "goto" and a[0] == robot and a[1] in index:
            cost += task.travel[index[robot]][index[a[1]]]
            robot = a[1]
            continue
        if (
            s.action == "collect"
            and a[0] not in goals.placed
            and where.get(a[0]) == a[1] == robot
            and a[0] not in done
            and free_hand
            and (goals.capacity is None or fill < goals.capacity)
        ):
            done.add(a[0])
            fill += 1
        elif (
            s.action == "pick"
            and a[0] in goals.placed
            and where.get(a[0]) == a[1] == robot
            and a[0] not in done
            and free_hand
        ):
            holding = a[0]
        elif s.action == "place" and holding == a[0] and goals.target_of(a[0]) == a[1] == robot:
            holding = None
            done.add(a[0])
        elif s.action == "unload" and goals.capacity is not None and a[0] == goals.drop_off == robot and free_hand:
            fill = 0
        else:
            raise ValueError(f"step {k + 1} {s} is not applicable")
        cost += task.pickup_cost
    if done != set(where):
        raise ValueError(f"goal not reached: {sorted(set(where) - done)} not collected or placed")
    return cost
