"""Kinematic execution of a grounded plan in DART among unmapped chairs, with noisy landing.

Navigation follows the geodesic path on what the robot knows (the navigation map plus the
chairs it has sensed). Before each waypoint it looks at the rest of its intended path: an
unmapped obstacle that the base would touch there and that lies within `sensing_range` is
added to its map, and it replans from where it stands. The final leg of every goto ends at
the noisy landing point (goal + N(0, sigma^2) per axis); if the base would touch anything
of the true world on that leg, it stops at the last free pose (to `STOP_RESOLUTION`). Mid-
path waypoints are checked against unknown obstacles only: the map is trusted for what it
holds. Time = driven distance / speed + `manipulation_time_s` per pick attempt.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np
from scipy.ndimage import distance_transform_edt
from shapely.geometry import Point

from s3o_compile.errors import InputError
from s3o_compile.world.geodesic import geodesic
from s3o_compile.world.maps import OccupancyMap, navigation_map
from s3o_compile.scene import Obstacle, Scene

from s3o_exec.dart_world import DartWorld
from s3o_exec.result import ExecutionResult
from s3o_exec.trace import TraceData

WAYPOINT_STEP = 0.05  # metres between collision-checked waypoints
STOP_RESOLUTION = 0.01  # metres: precision of "the last free pose on the approach"


@dataclass(frozen=True)
class Step:
    """One grounded action: `goto` a base pose or `pickup` an object."""

    action: str
    pose: tuple[float, float, float] | None = None
    object: str | None = None


@dataclass(frozen=True)
class ExecConfig:
    """Execution constants (defaults from the issue and the paper)."""

    sensing_range: float = 1.5
    manipulation_time_s: float = 5.0
    waypoint_step: float = WAYPOINT_STEP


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
            if not (ws.min[0] <= x <= ws.max[0] and ws.min[1] <= y <= ws.max[1]):
                raise InputError(f"{where}.pose: ({x}, {y}) is outside the workspace")
            steps.append(Step("goto", pose=(x, y, yaw)))
        elif action == "pickup":
            oid = raw.get("object")
            if not isinstance(oid, str):
                raise InputError(f"{where}.object: expected an object id")
            if oid not in ids:
                raise InputError(f"{where}.object: no object {oid!r} in the scene")
            steps.append(Step("pickup", object=oid))
        else:
            raise InputError(f"{where}.action: expected 'goto' or 'pickup', got {action!r}")
    return steps


def _finite(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass
class _State:
    pose: tuple[float, float, float]
    time: float = 0.0
    driven: float = 0.0
    replans: int = 0
    collected: list[str] = field(default_factory=list)
    failed: dict[str, str] = field(default_factory=dict)
    events: list[dict[str, Any]] = field(default_factory=list)


class Executor:
    """Runs grounded plans on one scene; one instance = one DART world (one process)."""

    def __init__(self, scene: Scene, config: ExecConfig = ExecConfig(), world: DartWorld | None = None) -> None:
        self.scene = scene
        self.config = config
        self.world = world or DartWorld(scene)
        self._nav = navigation_map(scene)
        # Maps grown by sensed obstacles, by the ids sensed so far in order. Each new map
        # costs a geodesic visibility graph (~0.2 s); repeated executions of one plan sense
        # the same chairs in the same order, so they reuse the very same map objects.
        self._sensed_maps: dict[tuple[str, ...], OccupancyMap] = {}

    def run(self, steps: Sequence[Step], seed: int) -> tuple[ExecutionResult, TraceData]:
        """Execute `steps` from the robot's start; deterministic given `seed`."""
        rng = np.random.default_rng(seed)
        self.world = DartWorld(self.scene, self.world.model)  # fresh: objects back on tables
        st = _State(pose=tuple(self.scene.robot.start))
        trace = TraceData(path=[st.pose[:2]])
        self._known: list[Obstacle] = []
        self._map: OccupancyMap = self._nav
        self.world.set_base(*st.pose)
        for i, step in enumerate(steps):
            if step.action == "goto":
                assert step.pose is not None
                self._goto(st, step.pose, rng, trace, i)
            else:
                assert step.object is not None
                self._pickup(st, step.object, trace, i)
        goal = self.scene.goal
        done = [g for g in goal if g in st.collected]
        nav_time = st.driven / self.scene.robot.speed
        result = ExecutionResult(
            collected=tuple(st.collected), failed={k: st.failed[k] for k in sorted(st.failed)},
            completion=len(done) / len(goal) if goal else 1.0, success=len(done) == len(goal),
            execution_time_s=st.time, navigation_time_s=nav_time, replans=st.replans, seed=seed,
            events=tuple(st.events),
        )
        trace.sensed = [o.id for o in self._known]
        return result, trace

    # -- navigation --------------------------------------------------------------------
    def _goto(self, st: _State, goal: tuple[float, float, float], rng: np.random.Generator, trace: TraceData, i: int) -> None:
        sigma = self.scene.params.nav_noise_sigma
        noise = rng.normal(0.0, 1.0, 2) * sigma  # always two draws: later steps keep their noise
        landing = np.asarray(goal[:2]) + noise
        st.events.append({"t": st.time, "step": i, "event": "goto", "goal": list(goal)})
        trace.goals.append(goal[:2])
        while True:
            path = geodesic(self._map).path(_free_start(self._map, st.pose[:2]), goal[:2])
            if len(path) == 0:
                st.events.append({"t": st.time, "step": i, "event": "unreachable", "at": list(st.pose[:2])})
                break
            # Start where the robot stands (even if its pixel is blocked after stopping next
            # to an obstacle); the drift acts on the last leg.
            path = np.concatenate([np.asarray([st.pose[:2]]), path[1:-1], landing[None]])
            outcome = self._drive(st, path, trace, i)
            if outcome != "replan":
                break
        x, y, _ = st.pose
        st.pose = (x, y, goal[2])
        self.world.set_base(*st.pose)
        trace.landings.append(st.pose[:2])
        st.events.append({"t": st.time, "step": i, "event": "arrived", "pose": list(st.pose)})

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
                self._known.extend(ahead)
                self._map = self._sensed_map()
                st.replans += 1
                st.events.append({"t": st.time, "step": i, "event": "sensed", "obstacles": [o.id for o in ahead],
                                  "at": list(st.pose[:2])})
                return "replan"
            target = pts[k]
            if k >= last_leg and self.world.base_collides(*target):
                target = self._last_free(np.asarray(st.pose[:2]), target)
                self._advance(st, target, speed, trace)
                st.events.append({"t": st.time, "step": i, "event": "blocked", "at": list(st.pose[:2])})
                return "blocked"
            self._advance(st, target, speed, trace)
        return "done"

    def _advance(self, st: _State, xy: np.ndarray, speed: float, trace: TraceData) -> None:
        d = math.hypot(xy[0] - st.pose[0], xy[1] - st.pose[1])
        heading = math.atan2(xy[1] - st.pose[1], xy[0] - st.pose[0]) if d > 0 else st.pose[2]
        st.driven += d
        st.time += d / speed
        st.pose = (float(xy[0]), float(xy[1]), heading)
        trace.path.append(st.pose[:2])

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

    def _last_free(self, start: np.ndarray, end: np.ndarray) -> np.ndarray:
        """The last free pose on the segment start -> end (start is free)."""
        lo, hi = 0.0, 1.0
        length = float(np.hypot(*(end - start)))
        while (hi - lo) * length > STOP_RESOLUTION:
            mid = (lo + hi) / 2
            if self.world.base_collides(*(start + mid * (end - start))):
                hi = mid
            else:
                lo = mid
        return start + lo * (end - start)

    # -- manipulation ------------------------------------------------------------------
    def _pickup(self, st: _State, oid: str, trace: TraceData, i: int) -> None:
        if oid in st.collected:
            st.events.append({"t": st.time, "step": i, "event": "pickup", "object": oid, "ok": True, "note": "already held"})
            return
        outcome = self.world.pick(oid, st.pose)
        st.time += self.config.manipulation_time_s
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


def _free_start(occ: OccupancyMap, xy: Sequence[float]) -> np.ndarray:
    """`xy`, or the nearest free pixel centre when the raster blocks the robot's own pixel
    (it may stand within a pixel of an obstacle after stopping at the last free pose)."""
    xy = np.asarray(xy, dtype=float)
    if occ.is_free(xy[None])[0]:
        return xy
    _, (rows, cols) = distance_transform_edt(occ.blocked, return_indices=True)
    r, c = occ.frame.to_pixel(xy)
    r = int(np.clip(r, 0, occ.frame.rows - 1))
    c = int(np.clip(c, 0, occ.frame.cols - 1))
    return occ.frame.to_world(rows[r, c], cols[r, c])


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
