"""The grounded plan `s3o-plan/1`: what `s3o-ground` writes and `s3o-exec` runs.

Everything but `timing` is a pure function of the compiled folder, method, backend, seed and
`--iterations`; `timing` (wall-clock seconds) is written only for budgeted runs, so a run with
`--iterations N --seed S` gives a byte-identical file whatever the machine or worker count.
Floats are rounded to 6 decimals.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from s3o_compile.errors import InputError, SceneError
from s3o_compile.io import jsonread as jr
from s3o_compile.scene import dump_json
from s3o_compile.task import Step

FORMAT = "s3o-plan/1"
DIGITS = 6


def _round(value: Any) -> Any:
    if isinstance(value, float):
        return round(value, DIGITS)
    if isinstance(value, dict):
        return {k: _round(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_round(v) for v in value]
    return value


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
    steps: tuple[dict[str, Any], ...]
    utility: float
    expected_collected: float  # sum of Fea^m over the pickups (tidy: expected goals reached)
    estimated_execution_time_s: float  # navigation length / v + delta per pickup
    navigation_length_m: float
    statistics: dict[str, Any]  # iterations, sequences, samples, seed, plans per partition
    timing: dict[str, float] | None = None  # wall-clock seconds; budgeted runs only

    @property
    def gotos(self) -> int:
        return sum(1 for s in self.steps if s["action"] == "goto")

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
            "steps": [dict(s) for s in self.steps],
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
        steps = tuple(_step(v, p) for v, p in jr.items(rd, "steps", required=True))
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


def _step(value: Any, path: str) -> dict[str, Any]:
    """One grounded step: goto {pose: [x, y, yaw]}, pickup {object} or, in a tidy plan, collect /
    pick / place {object} and unload; other keys kept as read."""
    step = _object(value, path)
    action = step.get("action")
    if action == "goto":
        x, y, yaw = jr.vector(3)(step.get("pose"), f"{path}.pose")
        step["pose"] = [
            _COORD(x, f"{path}.pose[0]"),
            _COORD(y, f"{path}.pose[1]"),
            jr.normalise_angle(yaw, jr.PLAN_ANGLE_SLACK),
        ]
    elif action in ("pickup", "collect", "pick", "place"):
        jr.matching(r"[A-Za-z][A-Za-z0-9_-]{0,63}", "id")(step.get("object"), f"{path}.object")
    elif action != "unload":
        raise SceneError(
            f"{path}.action",
            "expected 'goto', 'pickup' or (tidy plans) 'collect', 'pick', 'place', 'unload', got "
            f"{json.dumps(action) if _jsonable(action) else jr.kind(action)}",
        )
    return step
