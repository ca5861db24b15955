"""Execution of a grounded plan in DART among unmapped chairs, with noisy landing.

Plan steps are parsed and checked here (`parse_plan`); driving, sensing, landing noise and
recovery are `s3o_exec.navigation` (the `Navigation` base class of `Executor`); the rest of
a run, picking and its bookkeeping, is here.

Time follows the robot profile (`s3o_exec.profile`). `kinematic`: driven distance / speed
plus a constant per pick attempt, and a goto that cannot reach its goal "arrives" where the
base stopped (the original model). Any other profile: start-up per goto, trapezoidal
segments, rotation in place, arm-motion pick times, and navigation-stack recovery: a
blocked landing farther than the goal tolerance from where the base stopped tries free
poses within the tolerance, else the goto ends `goal unreachable` and its pickups are
`skipped` (no pick is attempted from wherever the base stopped). A `replanner`
(`s3o_exec.closed_loop`) re-grounds the rest of the task after failures.

Tidy plans (`collect`, `pick`, `place`, `unload`; `s3o_exec.tidy_exec`) carry a gripped
object with the hand: while it is held, every waypoint is also checked for the object
against the true world, and a collision stops the base like a blocked last leg.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import PLAN_ANGLE_SLACK, normalise_angle
from s3o_compile.scene import Scene
from s3o_compile.world.maps import OccupancyMap, navigation_map
from s3o_exec import tidy_exec
from s3o_exec.dart_world import DartWorld
from s3o_exec.navigation import (  # noqa: F401  (the step constants are re-exported: they were defined here)
    HEADING_EPS,
    RECOVERY_DIRECTIONS,
    STOP_RESOLUTION,
    WAYPOINT_STEP,
    Navigation,
)
from s3o_exec.profile import FAITHFUL, RobotProfile
from s3o_exec.result import ExecutionResult
from s3o_exec.trace import TraceData


@dataclass(frozen=True)
class Step:
    """One grounded action: `goto` a base pose, `pickup` an object, or a tidy manipulation
    (`collect`/`pick`/`place` an object, `unload`); `location`: the symbolic location, when
    the plan names it (the closed loop re-grounds by it)."""

    action: str
    pose: tuple[float, float, float] | None = None
    object: str | None = None
    location: str | None = None


@dataclass(frozen=True)
class ExecConfig:
    """Execution constants: sensing range (m) and the robot profile's time model."""

    sensing_range: float = 1.5
    manipulation_time_s: float | None = None  # kinematic profile only; None = the profile's
    waypoint_step: float = WAYPOINT_STEP
    profile: RobotProfile = FAITHFUL


class Replanner(Protocol):
    """Re-grounds the rest of the task; returns the new remaining steps."""

    def replan(
        self, executor: Executor, st: _State, remaining: list[Step], retry: list[str], reason: str, step: int
    ) -> list[Step]: ...


def parse_plan(document: Any, scene: Scene) -> list[Step]:
    """Steps of a plan document (`{"steps": [...]}`, extra keys ignored); InputError naming
    the step on anything malformed, unknown or outside the workspace."""
    if not isinstance(document, dict) or not isinstance(document.get("steps"), list):
        raise InputError("steps: the plan must be a JSON object with a list 'steps'")
    ids = {o.id for o in scene.objects}
    ws = scene.workspace
    steps: list[Step] = []
    for i, raw in enumerate(document["steps"]):
        where = f"steps[{i}]"
        if not isinstance(raw, dict):
            raise InputError(f"{where}: expected an object")
        action = raw.get("action")
        if action == "goto":
            pose = raw.get("pose")
            if not (isinstance(pose, list) and len(pose) == 3 and all(_finite(v) for v in pose)):
                raise InputError(f"{where}.pose: expected [x, y, yaw] of finite numbers")
            x, y, yaw = (float(v) for v in pose)
            yaw = normalise_angle(yaw, PLAN_ANGLE_SLACK)  # 1e155 rad is a direction; DART would misplace the base
            if not (ws.min[0] <= x <= ws.max[0] and ws.min[1] <= y <= ws.max[1]):
                raise InputError(f"{where}.pose: ({x}, {y}) is outside the workspace")
            steps.append(Step("goto", pose=(x, y, yaw), location=_label(raw.get("to"))))
        elif action == "pickup":
            oid = raw.get("object")
            if not isinstance(oid, str):
                raise InputError(f"{where}.object: expected an object id")
            if oid not in ids:
                raise InputError(f"{where}.object: no object {oid!r} in the scene")
            if any(g.object == oid for g in scene.places):
                raise InputError(f"{where}.object: {oid!r} has a place goal (goal.place): pick and place it")
            steps.append(Step("pickup", object=oid, location=_label(raw.get("location"))))
        elif action in tidy_exec.TIDY_ACTIONS:
            steps.append(Step(**tidy_exec.parse_step(raw, where, scene)))
        else:
            raise InputError(
                f"{where}.action: expected 'goto', 'pickup', 'collect', 'pick', 'place' or 'unload', got {action!r}"
            )
    return steps


def _label(value: Any) -> str | None:
    return value if isinstance(value, str) else None


def _finite(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass
class _State:
    pose: tuple[float, float, float]
    time: float = 0.0
    driven: float = 0.0
    nav_time: float = 0.0
    planning_time: float = 0.0
    replans: int = 0
    regrounds: int = 0
    collected: list[str] = field(default_factory=list)
    failed: dict[str, str] = field(default_factory=dict)
    skipped: list[str] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    # tidy runs (s3o_exec.tidy_exec)
    in_bin: list[str] = field(default_factory=list)
    unloaded: list[str] = field(default_factory=list)
    placed: list[str] = field(default_factory=list)  # released within tolerance on the target's table
    place_error: dict[str, float] = field(default_factory=dict)  # every released object


class Executor(Navigation):
    """Runs grounded plans on one scene; one instance = one DART world (one process)."""

    def __init__(self, scene: Scene, config: ExecConfig = ExecConfig(), world: DartWorld | None = None) -> None:
        self.scene = scene
        self.config = config
        self.profile = config.profile
        self.world = world or DartWorld(scene)
        self._nav = navigation_map(scene)
        # Maps grown by sensed obstacles, by the ids sensed so far in order. Each new map
        # costs a geodesic visibility graph (~0.2 s); repeated executions of one plan sense
        # the same chairs in the same order, so they reuse the very same map objects.
        self._sensed_maps: dict[tuple[str, ...], OccupancyMap] = {}
        self._seg: list[float] | None = None  # [heading, length, yaw before] of the segment being driven

    @property
    def known_map(self) -> OccupancyMap:
        """What the robot knows now: the navigation map plus the chairs sensed so far."""
        return self._map

    def run(
        self, steps: Sequence[Step], seed: int, replanner: Replanner | None = None
    ) -> tuple[ExecutionResult, TraceData]:
        """Execute `steps` from the robot's start; deterministic given `seed`."""
        rng = np.random.default_rng(seed)
        self.world = DartWorld(self.scene, self.world.model)  # fresh: objects back on tables
        x0, y0, yaw0 = self.scene.robot.start
        st = _State(pose=(x0, y0, yaw0))
        trace = TraceData(path=[st.pose[:2]])
        self._known = []
        self._map = self._nav
        self._seg = None
        self.world.set_base(*st.pose)
        queue = list(steps)
        tidy = tidy_exec.is_tidy(self.scene, queue)
        if tidy and replanner is not None and not self.scene.is_tidy:
            raise InputError("--closed-loop: tidy steps (collect, pick, place, unload) need a tidy scene")
        retry: list[str] = []  # objects failed at the current visit (closed loop)
        k = 0  # event step index (= the plan's step index when nothing is re-grounded)
        while True:
            if replanner is not None and retry and (not queue or queue[0].action == "goto"):
                queue = replanner.replan(self, st, queue, retry, "failure", k)
                retry = []
            if not queue:
                break
            step = queue.pop(0)
            if step.action == "goto":
                assert step.pose is not None
                outcome = self._goto(st, step.pose, rng, trace, k, closed_loop=replanner is not None)
                if outcome == "pose blocked":
                    assert replanner is not None
                    k += 1
                    queue = replanner.replan(self, st, [step] + queue, [], "pose blocked", k)
                    continue
                if outcome == "goal unreachable":
                    while queue and queue[0].action != "goto":
                        k += 1
                        skipped = queue.pop(0)
                        if tidy:
                            tidy_exec.skip(self, st, skipped, k)
                            if replanner is not None:
                                retry.append(skipped.object or "")
                            continue
                        oid = skipped.object
                        assert oid is not None
                        self._skip(st, oid, k)
                        if replanner is not None and oid not in st.collected:
                            retry.append(oid)
            elif tidy:
                if not tidy_exec.manipulate(self, st, step, trace, k) and replanner is not None:
                    retry.append(step.object or "")  # "": a missed unload
            else:
                assert step.object is not None
                if not self._pickup(st, step.object, trace, k) and replanner is not None:
                    retry.append(step.object)
            k += 1
        goal = self.scene.goal
        done = [g for g in goal if g in st.collected]
        legacy = self.profile.kinematic and replanner is None
        nav_time = st.driven / self.scene.robot.speed if self.profile.kinematic else st.nav_time
        extra: dict[str, Any] = {
            "completion": len(done) / len(goal) if goal else 1.0,
            "success": len(done) == len(goal),
        }
        if tidy:
            extra = tidy_exec.result_fields(self.scene, st, self.world.gripped)
        result = ExecutionResult(
            collected=tuple(st.collected),
            failed={k: st.failed[k] for k in sorted(st.failed)},
            execution_time_s=st.time,
            navigation_time_s=nav_time,
            replans=st.replans,
            seed=seed,
            events=tuple(st.events),
            profile=None if legacy else self.profile.name,
            mode=None if legacy else ("closed-loop" if replanner is not None else "open-loop"),
            planning_time_s=st.planning_time,
            regrounds=st.regrounds,
            skipped=tuple(st.skipped),
            **extra,
        )
        trace.sensed = [o.id for o in self._known]
        return result, trace

    # -- manipulation ------------------------------------------------------------------
    def pick_time(self, oid: str, base: tuple[float, float, float]) -> float:
        """Seconds one pick attempt of `oid` from `base` takes under the profile."""
        if self.profile.kinematic:
            return (
                self.profile.manipulation_time_s
                if self.config.manipulation_time_s is None
                else self.config.manipulation_time_s
            )
        obj = self.scene.object(oid)
        return self.profile.pick_time(self.world.model, base, obj.position, self.scene.table(obj.table).height)

    def _pickup(self, st: _State, oid: str, trace: TraceData, i: int) -> bool:
        if oid in st.collected:
            st.events.append(
                {"t": st.time, "step": i, "event": "pickup", "object": oid, "ok": True, "note": "already held"}
            )
            return True
        outcome = self.world.pick(oid, st.pose)
        st.time += self.pick_time(oid, st.pose)
        if outcome.ok:
            self.world.attach(oid)
            st.collected.append(oid)
            st.failed.pop(oid, None)
        else:
            st.failed[oid] = str(outcome.reason)
        self.world.retract()
        trace.picks.append((oid, st.pose[:2], outcome.ok))
        event = {"t": st.time, "step": i, "event": "pickup", "object": oid, "ok": outcome.ok}
        if not outcome.ok:
            event["reason"] = outcome.reason
        st.events.append(event)
        return outcome.ok

    def _skip(self, st: _State, oid: str, i: int) -> None:
        """A pickup after an unreachable goal: not attempted."""
        if oid in st.collected:
            return
        st.failed[oid] = "skipped"
        st.skipped.append(oid)
        st.events.append({"t": st.time, "step": i, "event": "pickup", "object": oid, "ok": False, "reason": "skipped"})
