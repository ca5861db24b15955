"""`s3o robot calibrate`: a URDF robot's reachability map per table height, measured in DART.

For every cell of the polar grid (`s3o_compile.robot.reachability`) a few seeded grasp
positions are drawn inside it; each is tried as the executor's pick tries its grasp (the
robot file's grasp rotations, DART's IK from the travel configuration and three random
restarts, `dart_world.URDF_IK_RESTARTS`) and counts when a solution is collision-free (arm
against the world and itself). No arm path is planned: a map is about where the hand can
be, the Monte-Carlo trials (`trials.py`) add the path. The world is one large table of the
height in front of the base: its edge perpendicular to the grasp's bearing, as near as the
base can stand (its collision shapes in the travel configuration 2 cm off the edge), which
puts the most arm over the table top, as in a real pick from the edge.

Every draw comes from seeds (the grid's from the calibration seed, each grasp's restarts from
the seed and its cell), so the map is the same for any number of workers or a Dask cluster
(`evaluation.engines.map_tasks`). Maps are cached by content hash (`reachability.map_path`).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from s3o_compile.io.output import write_text_atomic
from s3o_compile.robot import RobotDescription, load_robot
from s3o_compile.robot.reachability import (
    DEFAULT,
    CalibrationParams,
    ReachabilityMap,
    calibration_key,
    clear_cache,
    dumps_map,
    map_path,
    stored_map,
)
from s3o_compile.scene import Scene
from s3o_exec.evaluation.engines import map_tasks

log = logging.getLogger(__name__)

EDGE_X, MID_Y = 6.0, 6.0  # the calibration table's near edge (x) and the line the base stands on (y)
TABLE_DEPTH, TABLE_WIDTH = 3.0, 8.0
ROOM = 12.0
EDGE_STEP = 0.01  # m: the base backs off this much at a time until it is clear of the table
REACH_SAMPLES = 20000  # random configurations for the chain's reach bound
REACH_MARGIN = 0.15  # m beyond the sampled reach where IK is still tried


@dataclass(frozen=True)
class Query:
    """One grasp to try: cell (ring, bearing index, sample), base-relative r and bearing."""

    ring: int
    col: int
    sample: int
    r: float
    bearing: float


def calibration_scene(table_height: float) -> Scene:
    """A 12 x 12 m room with one large table of `table_height` (edge at x = EDGE_X), no objects."""
    return Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "calibration",
            "workspace": {"min": [0.0, 0.0], "max": [ROOM, ROOM]},
            "robot": {"start": [1.0, 1.0, 0.0]},
            "tables": [
                {
                    "id": "table",
                    "center": [EDGE_X + TABLE_DEPTH / 2, MID_Y],
                    "size": [TABLE_DEPTH, TABLE_WIDTH],
                    "yaw": 0.0,
                    "height": float(table_height),
                }
            ],
            "objects": [],
            "obstacles": [],
            "params": {"nav_noise_sigma": 0.0},
        }
    )


def reach_bound(desc: RobotDescription, seed: int = 0) -> float:
    """An upper estimate of the gripper's horizontal distance from the base centre (random
    configurations within the planned joints' limits, numpy FK), plus `REACH_MARGIN`."""
    arm = desc.arm
    config = desc.configuration()
    chain = desc.model.chain(arm.root_link, arm.tip_link, arm.joints, config)
    to_base = (
        desc.model.link_pose(desc.base.frame, arm.root_link, config) if arm.root_link != desc.base.frame else np.eye(4)
    )
    limits = chain.limits
    low = np.where(np.isfinite(limits[:, 0]), limits[:, 0], -math.pi)
    high = np.where(np.isfinite(limits[:, 1]), limits[:, 1], math.pi)
    q = np.random.default_rng(seed).uniform(low, high, size=(REACH_SAMPLES, len(low)))
    pose = to_base @ chain.fk(q) @ arm.gripper_transform
    return float(np.hypot(pose[:, 0, 3], pose[:, 1, 3]).max()) + REACH_MARGIN


def queries(params: CalibrationParams) -> list[Query]:
    """Every grasp of the grid: `samples` uniform positions inside each cell, from the seed."""
    edges, bearings = params.ring_edges(), np.radians(params.bearings_deg())
    step = math.radians(params.bearing_step_deg)
    u = np.random.default_rng(params.seed).uniform(0.0, 1.0, (len(edges) - 1, len(bearings), params.samples, 2))
    out = []
    for i in range(len(edges) - 1):
        for j, b in enumerate(bearings):
            for k in range(params.samples):
                r = edges[i] + u[i, j, k, 0] * params.ring_m
                out.append(Query(i, j, k, float(r), float(b + (u[i, j, k, 1] - 0.5) * step)))
    return out


# -- one worker process ------------------------------------------------------------------------
_worlds: dict[tuple[str, float], Any] = {}
_edges: dict[tuple[str, float, float], float] = {}


def _world(robot_file: str, table_height: float) -> Any:
    from s3o_exec.dart_world import DartWorld

    key = (robot_file, table_height)
    if key not in _worlds:
        _worlds[key] = DartWorld(calibration_scene(table_height), description=load_robot(robot_file))
    return _worlds[key]


def edge_distance(world: Any, bearing: float, clearance: float) -> float:
    """How far the table edge is from the base centre when the grasp is at `bearing` in the
    base frame: the footprint's extent in that direction + `clearance`, more while the robot
    in its travel configuration (arm and all) would touch the table."""
    desc = world.description
    key = (desc.source, round(bearing, 9), clearance)
    if key not in _edges:
        foot = np.asarray(desc.base.footprint)
        e = float((foot @ np.array([math.cos(bearing), math.sin(bearing)])).max()) + clearance
        while world.base_collides(EDGE_X - e, MID_Y, -bearing) and e < 2.0:
            e += EDGE_STEP
        _edges[key] = round(e, 6)
    return _edges[key]


def grasp_success(
    world: Any,
    xy: tuple[float, float],
    table_h: float,
    rng: np.random.Generator,
    ignore: str = "",
    warm: Mapping[int, np.ndarray] | None = None,
) -> bool:
    """Can the arm of `world`'s URDF robot (base where it is) take a grasp over `xy` on a table
    top of height `table_h`: DART IK of a grasp rotation from the travel configuration or a
    random restart, and that configuration free of the world (less `ignore`) and of itself.
    `warm` ({rotation index: joints}, `DartWorld.warm_seeds`) adds a first seed per rotation."""
    from s3o_exec.dart_world import URDF_IK_RESTARTS

    arm = world.urdf_arm
    bx, by, _ = world.base_pose()
    bearing = math.atan2(xy[1] - by, xy[0] - bx)
    travel = arm.travel_arm()
    try:
        for k, pose in enumerate(world.goal_poses(xy, table_h, bearing, place=False)):
            seeds = [travel] + [rng.uniform(arm.lower, arm.upper) for _ in range(URDF_IK_RESTARTS)]
            if warm and k in warm:
                seeds.insert(0, warm[k])
            for seed in seeds:
                q, _ = arm.solve(pose, seed)
                if q is not None and not world.arm_collides(q, ignore):
                    return True
        return False
    finally:
        arm.set_arm(travel)


def _column(args: tuple[str, float, CalibrationParams, float, list[Query]]) -> list[bool | None]:
    """The verdicts of one bearing's queries (None: no table there for this grasp). No early
    stop at the rim: TIAGo's reach has rings without a success inside it (6 grasps a cell)."""
    robot_file, table_h, params, bound, column = args
    world = _world(robot_file, table_h)
    out: list[bool | None] = []
    for q in column:
        e = edge_distance(world, q.bearing, params.edge_clearance)
        if q.r < e + params.object_inset:
            out.append(None)
            continue
        if q.r > bound:
            out.append(False)
            continue
        world.set_base(EDGE_X - e, MID_Y, -q.bearing)
        rng = np.random.default_rng([params.seed, q.ring, q.col, q.sample])
        out.append(grasp_success(world, (EDGE_X - e + q.r, MID_Y), table_h, rng))
    return out


# -- the calibration ---------------------------------------------------------------------------
def measure(
    desc: RobotDescription, table_height: float, params: CalibrationParams = DEFAULT, workers: int = 1, dask: Any = None
) -> ReachabilityMap:
    """Calibrate (no cache): the map of `desc` at `table_height`."""
    table_height = round(float(table_height), 3)
    bound = reach_bound(desc, params.seed)
    todo = queries(params)
    parts = [[q for q in todo if q.col == j] for j in range(len(params.bearings_deg()))]  # ring order
    verdicts = map_tasks(_column, [(desc.source, table_height, params, bound, p) for p in parts], workers, dask)
    shape = (len(params.ring_edges()) - 1, len(params.bearings_deg()))
    successes, trials = np.zeros(shape, dtype=np.int64), np.zeros(shape, dtype=np.int64)
    for part, result in zip(parts, verdicts):
        for q, ok in zip(part, result):
            if ok is not None:
                trials[q.ring, q.col] += 1
                successes[q.ring, q.col] += int(ok)
    key = calibration_key(desc, table_height, params)
    grasp = table_height + desc.grasp.height_above_table
    return ReachabilityMap.from_counts(desc.name, table_height, round(grasp, 6), key, params, successes, trials)


def calibrate(
    desc: RobotDescription,
    table_height: float,
    params: CalibrationParams = DEFAULT,
    workers: int = 1,
    dask: Any = None,
    force: bool = False,
) -> tuple[ReachabilityMap, bool]:
    """The map of `desc` at `table_height` and whether it was stored already (shipped or
    cached); a new one is written to the cache atomically."""
    if not force:
        found = stored_map(desc, table_height, params)
        if found is not None:
            return found, True
    m = measure(desc, table_height, params, workers, dask)
    write_text_atomic(map_path(desc, table_height, params), dumps_map(m))
    clear_cache()
    return m, False
