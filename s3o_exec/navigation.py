"""Navigation of the executor: geodesic driving among unmapped chairs, noisy landing, recovery.

Navigation follows the geodesic path on what the robot knows (the navigation map plus the
chairs it has sensed). Before each waypoint it looks at the rest of its intended path: an
unmapped obstacle that the base would touch there and that lies within `sensing_range` is
added to its map, and it replans from where it stands. The final leg of every goto ends at
the noisy landing point (goal + N(0, sigma^2) per axis); if the base would touch anything
of the true world on that leg, it stops at the last free pose (to `STOP_RESOLUTION`). Mid-
path waypoints are checked against unknown obstacles only: the map is trusted for what it
holds. While an object is gripped, every waypoint is also checked for it against the true
world. Time: `kinematic` charges distance / speed; other profiles charge start-up, in-place
turns and trapezoidal segments (`_flush`), and recover a blocked landing within the goal
tolerance (`_recover`).

A URDF robot's base is a polygon (`DartWorld.urdf`): every collision check then holds
the heading the base has there (the direction of travel on a leg), and the final in-place
turn to the goal yaw is swept in steps of `TURN_STEP`; a turn that would touch the true world
blocks the landing like a collision on the last leg (recovery, then `goal unreachable`). The
in-place turns where a leg starts are swept the same way against the unmapped obstacles ahead
(the map's inflation by the circumscribed radius already keeps them off mapped ones). The
built-in robot's cylinder is the same at every heading, so none of this changes its runs.

A `Navigator` is made by the executor with what it needs (scene, world, profile, sensing
range, waypoint step) and owns the map state: the navigation map, the maps grown by sensed chairs,
the map the robot plans on now and the segment being driven. `begin` starts a run on a
fresh world and trace; the run's clocks and events are the `RunState` it is handed.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Point

from s3o_compile.robot.envelope import BEARINGS
from s3o_compile.scene import Obstacle, Scene
from s3o_compile.world.geodesic import geodesic
from s3o_compile.world.maps import OccupancyMap, navigation_map, snap_to_free
from s3o_exec.dart_world import DartWorld
from s3o_exec.profile import RobotProfile
from s3o_exec.run_state import RunState
from s3o_exec.trace import TraceData

WAYPOINT_STEP = 0.05  # metres between collision-checked waypoints
STOP_RESOLUTION = 0.01  # metres: precision of "the last free pose on the approach"
RECOVERY_DIRECTIONS = 16  # candidate poses per ring around the landing point
HEADING_EPS = 1e-6  # radians: waypoints closer than this in heading are one straight segment
TURN_STEP = 0.1  # radians between the headings checked while an oriented base turns in place


class Navigator:
    """Goto, driving, sensing and recovery on one scene (a run's clocks are its `RunState`)."""

    def __init__(
        self, scene: Scene, world: DartWorld, profile: RobotProfile, sensing_range: float, waypoint_step: float
    ) -> None:
        self.scene = scene
        self.profile = profile
        self.sensing_range = sensing_range
        self.waypoint_step = waypoint_step
        self.oriented = world.urdf  # a URDF robot: its collisions depend on the heading
        # prefilter of the chair checks: a URDF robot's stowed arm may stand out of its footprint
        self.base_radius = scene.robot.radius + (scene.robot.reach if self.oriented else 0.0)
        self.nav = navigation_map(scene)  # what the robot knows at the start
        # Maps grown by sensed obstacles, by the ids sensed so far in order. Each new map
        # costs a geodesic visibility graph (~0.2 s); repeated executions of one plan sense
        # the same chairs in the same order, so they reuse the very same map objects.
        self._sensed_maps: dict[tuple[str, ...], OccupancyMap] = {}
        self.begin(world, TraceData())

    def begin(self, world: DartWorld, trace: TraceData) -> None:
        """Start a run on `world`, drawing on `trace`: nothing sensed yet."""
        self.world = world
        self.trace = trace
        self.sensed: list[Obstacle] = []  # unmapped obstacles sensed so far, in order
        self.known_map = self.nav  # what the robot knows now: the map it plans on
        self._seg: list[float] | None = None  # [heading, length, yaw before] of the segment being driven

    def goto(
        self,
        st: RunState,
        goal: tuple[float, float, float],
        rng: np.random.Generator,
        i: int,
        closed_loop: bool = False,
    ) -> str:
        """Drive to `goal`; returns 'arrived', 'goal unreachable' or (closed loop only)
        'pose blocked' when a newly sensed chair covers the goal on the robot's map."""
        sigma = self.scene.params.nav_noise_sigma
        noise = rng.normal(0.0, 1.0, 2) * sigma  # always two draws: later steps keep their noise
        landing = np.asarray(goal[:2]) + noise
        st.events.append({"t": st.time, "step": i, "event": "goto", "goal": list(goal)})
        self.trace.goals.append(goal[:2])
        prof = self.profile
        if not prof.kinematic:
            start = prof.startup(self.scene.params.gamma)
            st.time += start
            st.nav_time += start
        outcome = "done"
        while True:
            # the robot may stand within a pixel of an obstacle after stopping at the last free pose
            path = geodesic(self.known_map).path(
                snap_to_free(self.known_map.frame, self.known_map.free, st.pose[:2]), goal[:2]
            )
            if len(path) == 0:
                st.events.append({"t": st.time, "step": i, "event": "unreachable", "at": list(st.pose[:2])})
                outcome = "unreachable"
                break
            # Start where the robot stands (even if its pixel is blocked after stopping next
            # to an obstacle); the drift acts on the last leg.
            path = np.concatenate([np.asarray([st.pose[:2]]), path[1:-1], landing[None]])
            outcome = self._drive(st, path, i)
            if outcome == "done" and not prof.kinematic and self._turn_blocked(st.pose[:2], st.pose[2], goal[2]):
                st.events.append({"t": st.time, "step": i, "event": "blocked", "at": list(st.pose[:2])})
                outcome = "blocked"  # the turn to the goal yaw would touch the world: as a blocked landing
            if outcome != "replan":
                break
            if closed_loop and not self.known_map.is_free(np.asarray([goal[:2]]))[0]:
                st.events.append({"t": st.time, "step": i, "event": "pose blocked", "goal": list(goal)})
                return "pose blocked"
        if not prof.kinematic and outcome != "done":
            if outcome == "blocked" and self._recover(st, landing, goal[2], i):
                outcome = "done"
            else:
                turn = prof.turn_time(prof.recovery_rotation_rad)  # clearing rotation before giving up
                st.time += turn
                st.nav_time += turn
                self.trace.landings.append(st.pose[:2])
                self.trace.unreachable.append(goal[:2])
                st.events.append({"t": st.time, "step": i, "event": "goal unreachable", "at": list(st.pose[:2])})
                return "goal unreachable"
        x, y, heading = st.pose
        if not prof.kinematic:
            turn = prof.final_turn_time(_wrap(goal[2] - heading))
            st.time += turn
            st.nav_time += turn
        st.pose = (x, y, goal[2])
        self.world.set_base(*st.pose)
        self.trace.landings.append(st.pose[:2])
        st.events.append({"t": st.time, "step": i, "event": "arrived", "pose": list(st.pose)})
        return "arrived"

    def face(self, st: RunState, xy: tuple[float, float], table_height: float, i: int) -> None:
        """A URDF robot turns in place before a manipulation so that the target lies at the
        bearing where its arm reaches that distance (`ReachEnvelope.bearing_for`: the PR2's
        right arm reaches farthest to its right), as the built-in robot's base turns its arm
        (faithful profiles only; the turn is timed and must be free, else the base stays)."""
        desc = self.world.description
        if not self.oriented or self.profile.kinematic or desc is None:
            return
        x, y, yaw = st.pose
        d, towards = math.hypot(xy[0] - x, xy[1] - y), math.atan2(xy[1] - y, xy[0] - x)
        bearing = desc.envelope(table_height).bearing_for(d)
        if bearing is None:
            return  # out of the ring: the pick says why
        want = _wrap(towards - bearing)
        delta = _wrap(want - yaw)
        if abs(delta) <= max(self.profile.yaw_goal_tolerance, math.pi / BEARINGS):
            return  # the target already lies in that bearing sector
        if self._turn_blocked((x, y), yaw, want):
            st.events.append({"t": st.time, "step": i, "event": "turn", "ok": False, "reason": "collision"})
            self.world.set_base(*st.pose)
            return
        turn = self.profile.turn_time(delta)
        st.time += turn
        st.nav_time += turn
        st.pose = (x, y, want)
        self.world.set_base(*st.pose)
        st.events.append({"t": st.time, "step": i, "event": "turn", "ok": True, "pose": list(st.pose)})

    def unknown_ids(self) -> tuple[str, ...]:
        """The unmapped obstacles not sensed yet: what the robot's arm planner cannot know of."""
        seen = {o.id for o in self.sensed}
        return tuple(o.id for o in self.scene.unmapped_obstacles if o.id not in seen)

    def _recover(self, st: RunState, landing: np.ndarray, goal_yaw: float, i: int) -> bool:
        """The base stopped short of a blocked landing: done if within the goal tolerance,
        else drive straight to the first free pose within the tolerance of the landing
        (rings of increasing radius, `RECOVERY_DIRECTIONS` each); False when none is free.
        An oriented base must also be able to turn to `goal_yaw` there."""
        tol = self.profile.xy_goal_tolerance
        here = np.asarray(st.pose[:2])
        if float(np.hypot(*(here - landing))) <= tol and not self._turn_blocked(here, st.pose[2], goal_yaw):
            return True
        for radius in (tol / 2, tol):
            for j in range(RECOVERY_DIRECTIONS):
                a = 2 * math.pi * j / RECOVERY_DIRECTIONS
                c = landing + radius * np.array([math.cos(a), math.sin(a)])
                pts, _ = _densify(np.asarray([here, c]), self.waypoint_step)
                heading = math.atan2(c[1] - here[1], c[0] - here[0])
                if any(self._blocked(p, True, heading) for p in pts[1:]) or self._turn_blocked(c, heading, goal_yaw):
                    continue
                for p in pts[1:]:
                    self._advance(st, p, self.scene.robot.speed)
                self._flush(st)
                st.events.append({"t": st.time, "step": i, "event": "recovered", "at": list(st.pose[:2])})
                return True
        return False

    def _sensed_map(self) -> OccupancyMap:
        """The navigation map plus every obstacle sensed so far (memoised per instance)."""
        key = tuple(o.id for o in self.sensed)
        if key not in self._sensed_maps:
            self._sensed_maps[key] = self.nav.with_boxes(self.scene, self.sensed)
        return self._sensed_maps[key]

    def _drive(self, st: RunState, path: np.ndarray, i: int) -> str:
        """Drive along `path`; returns 'done', 'replan' or 'blocked'."""
        pts, last_leg = _densify(path, self.waypoint_step)
        unknown = [o for o in self.scene.unmapped_obstacles if o.id not in {k.id for k in self.sensed}]
        hits = self._first_hits(pts, unknown, st.pose[2])
        speed = self.scene.robot.speed
        for k in range(1, len(pts)):
            here = Point(st.pose[0], st.pose[1])
            ahead = [o for o, j in hits if j >= k and o.footprint().distance(here) <= self.sensing_range]
            if ahead:
                self._flush(st)  # the base stops where it senses the chair, then replans
                self.sensed.extend(ahead)
                self.known_map = self._sensed_map()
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
                self._advance(st, target, speed)
                self._flush(st)
                st.events.append({"t": st.time, "step": i, "event": "blocked", "at": list(st.pose[:2])})
                return "blocked"
            self._advance(st, target, speed)
        self._flush(st)
        return "done"

    def _advance(self, st: RunState, xy: np.ndarray, speed: float) -> None:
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
        self.trace.path.append(st.pose[:2])

    def _flush(self, st: RunState) -> None:
        """Charge the straight segment driven since the last flush: the in-place turn to its
        heading at its start, then the rest-to-rest trapezoid over its length."""
        if self._seg is None:
            return
        heading, length, before = self._seg
        self._seg = None
        t = self.profile.turn_time(_wrap(heading - before)) + self.profile.drive_time(length, self.scene.robot.speed)
        st.time += t
        st.nav_time += t

    def _first_hits(self, pts: np.ndarray, unknown: list[Obstacle], yaw0: float) -> list[tuple[Obstacle, int]]:
        """For each unknown obstacle, the first waypoint index where the base would touch it.
        An oriented base reaches waypoint k by turning in place at k - 1 from the heading it
        arrived with to the new leg's heading: that turn is swept (`TURN_STEP`) as part of k."""
        out = []
        r = self.base_radius
        headings = _headings(pts, yaw0) if self.oriented else None
        for obs in unknown:
            near = np.hypot(pts[:, 0] - obs.center[0], pts[:, 1] - obs.center[1]) <= r + math.hypot(*obs.size) / 2
            for k in np.flatnonzero(near | (np.roll(near, 1) & (np.arange(len(pts)) > 0))):
                if headings is None:
                    hit = near[k] and self.world.base_hits(pts[k, 0], pts[k, 1], (obs.id,))
                else:
                    hit = (
                        k > 0 and near[k - 1] and self._turn_hits(pts[k - 1], headings[k - 1], headings[k], obs.id)
                    ) or (near[k] and self.world.base_hits(pts[k, 0], pts[k, 1], (obs.id,), float(headings[k])))
                if hit:
                    out.append((obs, int(k)))
                    break
        return out

    def _turn_hits(self, xy: np.ndarray, yaw0: float, yaw1: float, obstacle_id: str) -> bool:
        """Would the base turning in place at `xy` from `yaw0` to `yaw1` touch the obstacle?
        (The base stood at `yaw0` already; `yaw1` is checked where the next leg starts.)"""
        delta = _wrap(float(yaw1 - yaw0))
        if abs(delta) <= HEADING_EPS:
            return False
        n = max(1, int(math.ceil(abs(delta) / TURN_STEP - 1e-9)))
        x, y = float(xy[0]), float(xy[1])
        return any(self.world.base_hits(x, y, (obstacle_id,), float(yaw0) + delta * m / n) for m in range(1, n + 1))

    def _blocked(self, xy: np.ndarray, base: bool, heading: float) -> bool:
        """Would the robot at `xy`, driving along `heading`, touch the true world: its base
        (when `base`: the last leg, recovery) or, anywhere, the object in its gripper?"""
        if base and self._base_collides(xy, heading):
            return True
        return self.world.gripped is not None and self.world.carried_collides(float(xy[0]), float(xy[1]), heading)

    def _base_collides(self, xy: np.ndarray, heading: float) -> bool:
        if self.oriented:
            return bool(self.world.base_collides(float(xy[0]), float(xy[1]), heading))
        return bool(self.world.base_collides(xy[0], xy[1]))

    def _turn_blocked(self, xy: np.ndarray | tuple[float, float], yaw0: float, yaw1: float) -> bool:
        """Would an oriented base turning in place at `xy` from `yaw0` to `yaw1` (the short way)
        touch the true world (or the gripped object)? Always False for the built-in cylinder."""
        if not self.oriented:
            return False
        delta = _wrap(yaw1 - yaw0)
        n = max(1, int(math.ceil(abs(delta) / TURN_STEP - 1e-9)))
        p = np.asarray(xy, dtype=float)
        return any(self._blocked(p, True, yaw0 + delta * m / n) for m in range(1, n + 1))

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


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def _headings(pts: np.ndarray, yaw0: float) -> np.ndarray:
    """The base's heading at each waypoint: the direction of the leg that reaches it (`yaw0`
    at the first one, and where two waypoints coincide)."""
    out = np.full(len(pts), yaw0, dtype=float)
    for k in range(1, len(pts)):
        d = pts[k] - pts[k - 1]
        out[k] = math.atan2(d[1], d[0]) if (d[0] or d[1]) else out[k - 1]
    return out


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
