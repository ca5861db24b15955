"""Execution of a grounded plan in DART among unmapped chairs, with noisy landing.

Navigation follows the geodesic path on what the robot knows (the navigation map plus the
chairs it has sensed). Before each waypoint it looks at the rest of its intended path: an
unmapped obstacle that the base would touch there and that lies within `sensing_range` is
added to its map, and it replans from where it stands. The final leg of every goto ends at
the noisy landing point (goal + N(0, sigma^2) per axis); if the base would touch anything
of the true world on that leg, it stops at the last free pose (to `STOP_RESOLUTION`). Mid-
path waypoints are checked against unknown obstacles only: the map is trusted for what it
holds.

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
from shapely.geometry import Point

from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import PLAN_ANGLE_SLACK, normalise_angle
from s3o_compile.scene import Obstacle, Scene
from s3o_compile.world.geodesic import geodesic
from s3o_compile.world.maps import OccupancyMap, navigation_map, snap_to_free
from s3o_exec import tidy_exec
from s3o_exec.dart_world import DartWorld
from s3o_exec.profile import FAITHFUL, RobotProfile
from s3o_exec.result import ExecutionResult
from s3o_exec.trace import TraceData

WAYPOINT_STEP = 0.05  # metres between collision-checked waypoints
STOP_RESOLUTION = 0.01  # metres: precision of "the last free pose on the approach"
RECOVERY_DIRECTIONS = 16  # candidate poses per ring around the landing point
HEADING_EPS = 1e-6  # radians: waypoints closer than this in heading are one straight segment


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


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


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


class Executor:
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
        self._known: list[Obstacle] = []
        self._map: OccupancyMap = self._nav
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

    # -- navigation --------------------------------------------------------------------
    def _goto(
        self,
        st: _State,
        goal: tuple[float, float, float],
        rng: np.random.Generator,
        trace: TraceData,
        i: int,
        closed_loop: bool = False,
    ) -> str:
        """Drive to `goal`; returns 'arrived', 'goal unreachable' or (closed loop only)
        'pose blocked' when a newly sensed chair covers the goal on the robot's map."""
        sigma = self.scene.params.nav_noise_sigma
        noise = rng.normal(0.0, 1.0, 2) * sigma  # always two draws: later steps keep their noise
        landing = np.asarray(goal[:2]) + noise
        st.events.append({"t": st.time, "step": i, "event": "goto", "goal": list(goal)})
        trace.goals.append(goal[:2])
        prof = self.profile
        if not prof.kinematic:
            start = prof.startup(self.scene.params.gamma)
            st.time += start
            st.nav_time += start
        outcome = "done"
        while True:
            # the robot may stand within a pixel of an obstacle after stopping at the last free pose
            path = geodesic(self._map).path(snap_to_free(self._map.frame, self._map.free, st.pose[:2]), goal[:2])
            if len(path) == 0:
                st.events.append({"t": st.time, "step": i, "event": "unreachable", "at": list(st.pose[:2])})
                outcome = "unreachable"
                break
            # Start where the robot stands (even if its pixel is blocked after stopping next
            # to an obstacle); the drift acts on the last leg.
            path = np.concatenate([np.asarray([st.pose[:2]]), path[1:-1], landing[None]])
            outcome = self._drive(st, path, trace, i)
            if outcome != "replan":
                break
            if closed_loop and not self._map.is_free(np.asarray([goal[:2]]))[0]:
                st.events.append({"t": st.time, "step": i, "event": "pose blocked", "goal": list(goal)})
                return "pose blocked"
        if not prof.kinematic and outcome != "done":
            if outcome == "blocked" and self._recover(st, landing, trace, i):
                outcome = "done"
            else:
                turn = prof.turn_time(prof.recovery_rotation_rad)  # clearing rotation before giving up
                st.time += turn
                st.nav_time += turn
                trace.landings.append(st.pose[:2])
                trace.unreachable.append(goal[:2])
                st.events.append({"t": st.time, "step": i, "event": "goal unreachable", "at": list(st.pose[:2])})
                return "goal unreachable"
        x, y, heading = st.pose
        if not prof.kinematic:
            turn = prof.final_turn_time(_wrap(goal[2] - heading))
            st.time += turn
            st.nav_time += turn
        st.pose = (x, y, goal[2])
        self.world.set_base(*st.pose)
        trace.landings.append(st.pose[:2])
        st.events.append({"t": st.time, "step": i, "event": "arrived", "pose": list(st.pose)})
        return "arrived"

    def _recover(self, st: _State, landing: np.ndarray, trace: TraceData, i: int) -> bool:
        """The base stopped short of a blocked landing: done if within the goal tolerance,
        else drive straight to the first free pose within the tolerance of the landing
        (rings of increasing radius, `RECOVERY_DIRECTIONS` each); False when none is free."""
        tol = self.profile.xy_goal_tolerance
        here = np.asarray(st.pose[:2])
        if float(np.hypot(*(here - landing))) <= tol:
            return True
        for radius in (tol / 2, tol):
            for j in range(RECOVERY_DIRECTIONS):
                a = 2 * math.pi * j / RECOVERY_DIRECTIONS
                c = landing + radius * np.array([math.cos(a), math.sin(a)])
                pts, _ = _densify(np.asarray([here, c]), self.config.waypoint_step)
                heading = math.atan2(c[1] - here[1], c[0] - here[0])
                if any(self._blocked(p, True, heading) for p in pts[1:]):
                    continue
                for p in pts[1:]:
                    self._advance(st, p, self.scene.robot.speed, trace)
                self._flush(st)
                st.events.append({"t": st.time, "step": i, "event": "recovered", "at": list(st.pose[:2])})
                return True
        return False

    def _sensed_map(self) -> OccupancyMap:
        """The navigation map plus every obstacle sensed so far (memoised per instance)."""
        key = tuple(o.id for o in self._known)
        if key not in self._sensed_maps:
            self._sensed_maps[key] = self._nav.with_boxes(self.scene, self._known)
        return self._sensed_maps[key]

    def _drive(self, st: _State, path: np.ndarray, trace: TraceData, i: int) -> str:
        """Drive along `path`; returns 'done', 'replan' or 'blocked'."""
        pts, last_leg = _densify(path, self.config.waypoint_step)
        unknown = [o for o in self.scene.unmapped_obstacles if o.id not in {k.id for k in self._known}]
        hits = self._first_hits(pts, unknown)
        speed = self.scene.robot.speed
        for k in range(1, len(pts)):
            here = Point(st.pose[0], st.pose[1])
            ahead = [o for o, j in hits if j >= k and o.footprint().distance(here) <= self.config.sensing_range]
            if ahead:
                self._flush(st)  # the base stops where it senses the chair, then replans
                self._known.extend(ahead)
                self._map = self._sensed_map()
                st.replans += 1
                st.events.append(
                    {
                        "t": st.time,
                        "step": i,
                        "event": "sensed",
                        "obstacles": [o.id for o in ahead],
                        "at": list(st.pose[:2]),
                    }
                )
                return "replan"
            target = pts[k]
            if self._blocked(target, k >= last_leg, math.atan2(target[1] - st.pose[1], target[0] - st.pose[0])):
                target = self._last_free(np.asarray(st.pose[:2]), target, k >= last_leg)
                self._advance(st, target, speed, trace)
                self._flush(st)
                st.events.append({"t": st.time, "step": i, "event": "blocked", "at": list(st.pose[:2])})
                return "blocked"
            self._advance(st, target, speed, trace)
        self._flush(st)
        return "done"

    def _advance(self, st: _State, xy: np.ndarray, speed: float, trace: TraceData) -> None:
        d = math.hypot(xy[0] - st.pose[0], xy[1] - st.pose[1])
        heading = math.atan2(xy[1] - st.pose[1], xy[0] - st.pose[0]) if d > 0 else st.pose[2]
        st.driven += d
        if self.profile.kinematic:
            st.time += d / speed
        elif d > 0:
            if self._seg is not None and abs(_wrap(heading - self._seg[0])) > HEADING_EPS:
                self._flush(st)
            if self._seg is None:
                self._seg = [heading, 0.0, st.pose[2]]
            self._seg[1] += d
        st.pose = (float(xy[0]), float(xy[1]), heading)
        trace.path.append(st.pose[:2])

    def _flush(self, st: _State) -> None:
        """Charge the straight segment driven since the last flush: the in-place turn to its
        heading at its start, then the rest-to-rest trapezoid over its length."""
        if self._seg is None:
            return
        heading, length, before = self._seg
        self._seg = None
        t = self.profile.turn_time(_wrap(heading - before)) + self.profile.drive_time(length, self.scene.robot.speed)
        st.time += t
        st.nav_time += t

    def _first_hits(self, pts: np.ndarray, unknown: list[Obstacle]) -> list[tuple[Obstacle, int]]:
        """For each unknown obstacle, the first waypoint index where the base would touch it."""
        out = []
        r = self.scene.robot.radius
        for obs in unknown:
            near = np.hypot(pts[:, 0] - obs.center[0], pts[:, 1] - obs.center[1]) <= r + math.hypot(*obs.size) / 2
            for k in np.flatnonzero(near):
                if self.world.base_hits(pts[k, 0], pts[k, 1], (obs.id,)):
                    out.append((obs, int(k)))
                    break
        return out

    def _blocked(self, xy: np.ndarray, base: bool, heading: float) -> bool:
        """Would the robot at `xy`, driving along `heading`, touch the true world: its base
        (when `base`: the last leg, recovery) or, anywhere, the object in its gripper?"""
        if base and self.world.base_collides(xy[0], xy[1]):
            return True
        return self.world.gripped is not None and self.world.carried_collides(float(xy[0]), float(xy[1]), heading)

    def _last_free(self, start: np.ndarray, end: np.ndarray, base: bool = True) -> np.ndarray:
        """The last free pose on the segment start -> end (start is free)."""
        lo, hi = 0.0, 1.0
        length = float(np.hypot(*(end - start)))
        heading = math.atan2(end[1] - start[1], end[0] - start[0])
        while (hi - lo) * length > STOP_RESOLUTION:
            mid = (lo + hi) / 2
            if self._blocked(start + mid * (end - start), base, heading):
                hi = mid
            else:
                lo = mid
        return start + lo * (end - start)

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


def _densify(path: np.ndarray, step: float) -> tuple[np.ndarray, int]:
    """Waypoints every <= `step` along the polyline (first and last vertex included), and the
    index of the first waypoint of its last leg."""
    pts = [path[0]]
    last_leg = 1
    for j in range(1, len(path)):
        a, b = path[j - 1], path[j]
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / step - 1e-9)))
        last_leg = len(pts)
        pts.extend(a + (b - a) * (m / n) for m in range(1, n + 1))
    return np.asarray(pts, dtype=float), last_leg
