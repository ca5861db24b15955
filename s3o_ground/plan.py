"""The grounded plan `s3o-plan/1`: what `s3o-ground` writes and `s3o-exec` runs.

Its steps are `GroundedStep`s (the one grounded step type; the symbolic one is
`s3o_compile.task.Step`, the same actions), read by `read_steps`, the one reader of
`s3o-plan/1` steps: `GroundedPlan.from_json` for whole documents, and with a scene (the
executor's checks: workspace, objects, goals) for `s3o-exec`, which also runs bare
`{"steps": [...]}` documents.

Everything but `timing` is a pure function of the compiled folder, method, backend, seed and
`--iterations`; `timing` (wall-clock seconds) is written only for budgeted runs, so a run with
`--iterations N --seed S` gives a byte-identical file whatever the machine or worker count.
Floats are rounded to 6 decimals.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from s3o_compile.errors import InputError, SceneError
from s3o_compile.io import jsonread as jr
from s3o_compile.scene import Scene, dump_json
from s3o_compile.task import ACTIONS as TASK_ACTIONS
from s3o_compile.task import Step

FORMAT = "s3o-plan/1"
DIGITS = 6
ACTIONS = tuple(TASK_ACTIONS)  # goto, pickup (into the bin), pick (into the gripper), place, unload


def _round(value: Any) -> Any:
    if isinstance(value, float):
        return round(value, DIGITS)
    if isinstance(value, dict):
        return {k: _round(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_round(v) for v in value]
    return value


@dataclass(frozen=True)
class GroundedStep:
    """One grounded action: `goto` a base pose (`location`: its symbolic target, `origin`:
    where it leaves from), or a manipulation (`pickup`/`pick`/`place` an object, `unload`) at
    `location` with its `feasibility` (Fea^m at the goto's pose). The symbolic locations are
    optional (hand-written plans); the closed loop re-grounds by them."""

    action: str
    pose: tuple[float, float, float] | None = None
    object: str | None = None
    location: str | None = None
    origin: str | None = None
    feasibility: float | None = None

    def to_json(self) -> dict[str, Any]:
        """goto {pose, from, to}; pickup/pick/place {object, location, feasibility}; unload
        {location}: the keys that are set."""
        if self.action == "goto":
            assert self.pose is not None
            keys: tuple[tuple[str, Any], ...] = (
                ("pose", list(self.pose)),
                ("from", self.origin),
                ("to", self.location),
            )
        else:
            keys = (("object", self.object), ("location", self.location), ("feasibility", self.feasibility))
        return {"action": self.action} | {k: v for k, v in keys if v is not None}

    @classmethod
    def from_json(cls, value: Any, path: str) -> GroundedStep:
        """One step: InputError naming the field (`steps[3].pose: ...`); other keys are
        ignored (hand-written plans annotate their steps)."""
        rd = jr.Reader(value, path)
        action = rd.get("action", lambda v, p: v)
        if action not in ACTIONS:
            got = json.dumps(action) if _jsonable(action) else jr.kind(action)
            names = ", ".join(repr(a) for a in ACTIONS[:-1])
            raise SceneError(rd.sub("action"), f"expected {names} or {ACTIONS[-1]!r}, got {got}")
        if action == "goto":
            x, y, yaw = rd.get("pose", jr.vector(3))
            yaw = jr.normalise_angle(yaw, jr.PLAN_ANGLE_SLACK)  # 1e155 rad is a direction; DART would misplace the base
            pose = (_COORD(x, f"{path}.pose[0]"), _COORD(y, f"{path}.pose[1]"), yaw)
            step = cls(action, pose=pose, location=rd.get("to", _LABEL, None), origin=rd.get("from", _LABEL, None))
        else:
            oid = None if action == "unload" else rd.get("object", _ID)
            fea = rd.get("feasibility", jr.bounded(0.0, 1.0), None)
            step = cls(action, object=oid, location=rd.get("location", _LABEL, None), feasibility=fea)
        return step


def read_steps(document: Any, scene: Scene | None = None) -> tuple[GroundedStep, ...]:
    """The steps of a plan document (`{"steps": [...]}`; the other keys are
    `GroundedPlan.from_json`'s), checked against `scene` when given (`check_steps`)."""
    if not isinstance(document, dict) or not isinstance(document.get("steps"), list):
        raise InputError("steps: the plan must be a JSON object with a list 'steps'")
    steps = tuple(GroundedStep.from_json(v, f"steps[{i}]") for i, v in enumerate(document["steps"]))
    if scene is not None:
        check_steps(steps, scene)
    return steps


def check_steps(steps: Sequence[GroundedStep], scene: Scene) -> None:
    """InputError naming the first step `scene` cannot run: a pose outside the workspace, an
    unknown object, a pickup of an object with a place goal, a pick or place of one without,
    an unload without a drop-off table."""
    ids = {o.id for o in scene.objects}
    placed = {g.object for g in scene.places}
    ws = scene.workspace
    for i, step in enumerate(steps):
        where = f"steps[{i}]"
        if step.pose is not None:
            x, y, _ = step.pose
            if not (ws.min[0] <= x <= ws.max[0] and ws.min[1] <= y <= ws.max[1]):
                raise InputError(f"{where}.pose: ({x}, {y}) is outside the workspace")
        if step.action == "unload" and scene.drop_off is None:
            raise InputError(f"{where}.action: unload needs a drop_off table in the scene")
        oid = step.object
        if oid is None:
            continue
        if oid not in ids:
            raise InputError(f"{where}.object: no object {oid!r} in the scene")
        if step.action == "pickup" and oid in placed:
            raise InputError(f"{where}.object: {oid!r} has a place goal (goal.place): pick and place it")
        if step.action in ("pick", "place") and oid not in placed:
            raise InputError(f"{where}.object: {oid!r} has no place goal (goal.place): {step.action} needs one")


@dataclass(frozen=True)
class GroundedPlan:
    """A task-motion plan: the symbolic plan of one partition with a base pose per goto."""

    scene: str
    scene_sha256: str
    method: str
    backend: str
    state_space: str
    partition_rank: int
    symbolic_plan: tuple[Step, ...]  # written as text, "goto(start, l1)"
    symbolic_cost: int | None  # tenths of a second, as the backend reported it
    steps: tuple[GroundedStep, ...]
    utility: float
    expected_collected: float  # sum of Fea^m over the pickups (tidy: expected goals reached)
    estimated_execution_time_s: float  # navigation length / v + delta per pickup
    navigation_length_m: float
    statistics: dict[str, Any]  # iterations, sequences, samples, seed, plans per partition
    timing: dict[str, float] | None = None  # wall-clock seconds; budgeted runs only

    @property
    def gotos(self) -> int:
        return sum(1 for s in self.steps if s.action == "goto")

    def to_json(self) -> dict[str, Any]:
        doc = {
            "format": FORMAT,
            "scene": self.scene,
            "scene_sha256": self.scene_sha256,
            "method": self.method,
            "backend": self.backend,
            "state_space": self.state_space,
            "partition_rank": self.partition_rank,
            "symbolic_plan": {"steps": [str(s) for s in self.symbolic_plan], "cost": self.symbolic_cost},
            "steps": [s.to_json() for s in self.steps],
            "utility": self.utility,
            "expected_collected": self.expected_collected,
            "estimated_execution_time_s": self.estimated_execution_time_s,
            "navigation_length_m": self.navigation_length_m,
            "statistics": dict(self.statistics),
        }
        if self.timing is not None:
            doc["timing"] = dict(self.timing)
        return _round(doc)

    def dumps(self) -> str:
        return dump_json(self.to_json())

    @classmethod
    def from_json(cls, d: Any) -> GroundedPlan:
        """Read an `s3o-plan/1` document strictly (through `s3o_compile.io.jsonread`): every
        field typed, numbers finite and in range, goto yaws normalised to (-pi, pi]; an
        InputError names the JSON path of the first bad field."""
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            got = d.get("format") if isinstance(d, dict) else d
            raise InputError(
                f"format: expected {FORMAT!r}, got {json.dumps(got)[:60] if _jsonable(got) else type(got).__name__}"
            )
        rd = jr.Reader(d, "")
        rd.get("format", lambda v, p: v)
        text = jr.matching(r"[^\x00-\x1f]{1,256}", "text")
        sym = rd.object("symbolic_plan")
        steps_sym = tuple(_symbolic_step(v, p) for v, p in jr.items(sym, "steps", required=True))
        cost = sym.get("cost", _optional(jr.integer(0, 2**53)), None)
        sym.finish()
        steps = tuple(GroundedStep.from_json(v, p) for v, p in jr.items(rd, "steps", required=True))
        stats = rd.get("statistics", _object)
        timing = rd.get("timing", _optional(_timing), None)
        plan = cls(
            rd.get("scene", text),
            rd.get("scene_sha256", jr.matching(r"[0-9a-f]{64}", "sha256")),
            rd.get("method", text),
            rd.get("backend", text),
            rd.get("state_space", text),
            rd.get("partition_rank", jr.integer(1, 10_000)),
            steps_sym,
            cost,
            steps,
            rd.get("utility", _FINITE),
            rd.get("expected_collected", jr.bounded(0.0, 1e6)),
            rd.get("estimated_execution_time_s", jr.bounded(0.0, 1e9)),
            rd.get("navigation_length_m", jr.bounded(0.0, 1e9)),
            stats,
            timing,
        )
        rd.finish()
        return plan


_FINITE = jr.bounded(-1e12, 1e12)
_COORD = jr.bounded(-1e5, 1e5)
_ID = jr.matching(r"[A-Za-z][A-Za-z0-9_-]{0,63}", "id")
_LABEL = jr.matching(r"[^\x00-\x1f]{1,256}", "location")


def _jsonable(value: Any) -> bool:
    return value is None or isinstance(value, (str, int, float, bool))


def _optional(convert: Any) -> Any:
    return lambda v, p: None if v is None else convert(v, p)


def _object(value: Any, path: str) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise SceneError(path, f"expected an object, got {jr.kind(value)}")
    return dict(value)


def _timing(value: Any, path: str) -> dict[str, float]:
    return {k: jr.bounded(0.0, 1e9)(v, f"{path}.{k}") for k, v in _object(value, path).items()}


def _symbolic_step(value: Any, path: str) -> Step:
    """One step of `symbolic_plan.steps`, the text of a `Step` such as "goto(start, l1)"."""
    try:
        return Step.parse(value)
    except ValueError as exc:
        raise SceneError(path, str(exc)) from None
