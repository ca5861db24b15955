"""Batched pick trials in DART and the Monte-Carlo feasibility model built on them.

A trial = one noisy landing around a commanded base position + DART's pick verdict there
(base free in the true world, arm IK within reach, arm collision-free). All landing noise
is drawn up front in the calling process from one seeded Generator, so counts do not depend
on how the batch is split over worker processes. Each worker builds its own `DartWorld`
once (a World cannot be pickled) and reuses it for every chunk; parallelism is processes
(`ProcessPoolExecutor` with an explicit context, `start_method`), never threads.
"""

from __future__ import annotations

import math
import multiprocessing
import threading
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame
from s3o_exec.dart_world import REACH_MARGIN, URDF_IK_RESTARTS, DartWorld

MP_CONTEXT = "spawn"  # where a fork is not safe (`start_method`): a fresh interpreter per worker
_CHUNKS_PER_WORKER = 16
_TRUNCATE = 4.0  # heatmap window: reach + this many sigmas around each object

_worker_world: DartWorld | None = None
_worker_key: str | None = None


def landings(base_xy: np.ndarray, n_repeats: int, sigma: float, seed: int) -> np.ndarray:
    """(N, n_repeats, 2) landing positions: base + N(0, sigma^2) per axis."""
    base = np.asarray(base_xy, dtype=float).reshape(-1, 2)
    noise = np.random.default_rng(seed).normal(0.0, 1.0, (len(base), n_repeats, 2)) * sigma
    return base[:, None, :] + noise


def _world_for(scene_json: str) -> DartWorld:
    global _worker_world, _worker_key
    if _worker_world is None or _worker_key != scene_json:
        from s3o_compile.scene import loads_scene

        _worker_world, _worker_key = DartWorld(loads_scene(scene_json)), scene_json
    return _worker_world


def _chunk(args: tuple[str, list[tuple[str, np.ndarray]], bool]) -> list[np.ndarray]:
    scene_json, segments, paths = args
    world = _world_for(scene_json)
    return [_verdicts(world, object_id, points, paths) for object_id, points in segments]


def _verdicts(world: DartWorld, object_id: str, points: np.ndarray, paths: bool) -> np.ndarray:
    if paths or not world.urdf:
        return world.pick_trials(object_id, points)
    return grasp_trials(world, object_id, points)


def grasp_trials(world: DartWorld, object_id: str, landings: np.ndarray) -> np.ndarray:
    """A URDF robot's picks from each landing (M, 2) without the arm path: the base, facing the
    object, free in the true world, and a collision-free IK solution of the grasp (the
    calibration's test, `calibrate.grasp_success`, with the warm seeds), seeded per landing.
    Many times faster than `pick_trials` for TIAGo, which plans and re-checks RRT-Connect paths."""
    scene = world.scene
    obj = scene.object(object_id)
    table_h = scene.table(obj.table).height
    ok = np.zeros(len(landings), dtype=bool)
    assert world.description is not None, "URDF robots only"
    envelope = world.description.envelope(table_h)  # the executor's own cut: no IK beyond it
    for i, (x, y) in enumerate(np.asarray(landings, dtype=float)):
        dx, dy = obj.position[0] - x, obj.position[1] - y
        yaw = math.atan2(dy, dx)
        if not envelope.r_min - REACH_MARGIN <= math.hypot(dx, dy) <= envelope.r_max + REACH_MARGIN:
            continue
        if world.base_collides(x, y, yaw):
            continue
        world.set_base(x, y, yaw)
        rng = np.random.default_rng([world.seed, int(round(x * 1e4)) % 2**32, int(round(y * 1e4)) % 2**32])
        ok[i] = grasp_feasible(world, obj.position, table_h, rng, object_id)
    return ok


def grasp_feasible(
    world: DartWorld, xy: tuple[float, float], table_h: float, rng: np.random.Generator, ignore: str
) -> bool:
    """`calibrate.grasp_success(world, xy, table_h, rng, ignore, warm=world.warm_seeds(xy, table_h))`,
    the same verdict for less IK. That verdict is "some (grasp rotation, seed) attempt gives a
    collision-free solution", and each attempt's outcome depends only on its pose, its seed and
    the base (DART's IK from a set seed is deterministic), so the attempts may run in any order
    and stop at the first success: the warm seeds of every rotation first (they succeed most),
    a rotation's warm seed solved only when reached (`WarmCell`), then the travel
    configuration, then the random restarts, drawn from `rng` when first reached, every
    rotation's in turn, the values `grasp_success` draws. Rotations `DartWorld.grasp_reachable`
    proves out of reach are not tried."""
    arm = world.urdf_arm
    assert arm is not None, "URDF robots only"
    bx, by, _ = world.base_pose()
    bearing = math.atan2(xy[1] - by, xy[0] - bx)
    travel = arm.travel_arm()
    poses = world.goal_poses(xy, table_h, bearing, place=False)
    open_k = [k for k, reachable in enumerate(world.grasp_reachable(poses)) if reachable]
    if not open_k:
        return False
    cell = world.warm_cell(xy, table_h)

    def attempts() -> Iterator[tuple[int, np.ndarray | None]]:
        yield from ((k, cell.seed(k)) for k in open_k)
        yield from ((k, travel) for k in open_k)
        # drawn only now (most trials end before), every rotation's in turn as `grasp_success` draws them
        restarts = [[arm.random_arm(rng) for _ in range(URDF_IK_RESTARTS)] for _ in poses]
        yield from ((k, seed) for k in open_k for seed in restarts[k])

    try:
        for k, seed in attempts():
            if seed is None:  # the cell has no warm seed for this rotation
                continue
            q, _ = arm.solve(poses[k], seed)
            if q is not None and not world.arm_collides(q, ignore):
                return True
        return False
    finally:
        arm.set_arm(travel)


def pick_successes(
    scene: Scene,
    object_id: str,
    points: np.ndarray,
    workers: int = 1,
    world: DartWorld | None = None,
    paths: bool = True,
) -> np.ndarray:
    """(M,) bool: DART's pick verdict from each landing point (M, 2); `paths=False`: a URDF
    robot's grasp pose only (IK + collision, no arm path: `grasp_trials`)."""
    return verdict_batches(scene, [(object_id, points)], workers, world, paths)[0]


def verdict_batches(
    scene: Scene,
    jobs: Sequence[tuple[str, np.ndarray]],
    workers: int = 1,
    world: DartWorld | None = None,
    paths: bool = True,
) -> list[np.ndarray]:
    """`pick_successes` of each (object id, landings) in `jobs`, on one pool of `workers`
    processes for all of them (one world per worker and scene, kept for every chunk). The
    landings are dealt out by table height and distance to their object, so that a worker gets
    neighbouring ones: the warm IK seeds (`DartWorld.warm_cell`, per base-relative cell) it
    solves serve its own trials instead of being solved again by every worker; about
    `_CHUNKS_PER_WORKER` chunks a worker, so none waits long for the last. A verdict does not
    depend on which worker or chunk it came from."""
    jobs = [(oid, np.asarray(p, dtype=float).reshape(-1, 2)) for oid, p in jobs]
    total = sum(len(p) for _, p in jobs)
    if workers <= 1 or total < 2 * workers:
        world = world or DartWorld(scene)
        return [_verdicts(world, oid, p, paths) for oid, p in jobs]
    job = np.concatenate([np.full(len(p), j) for j, (_, p) in enumerate(jobs)])
    index = np.concatenate([np.arange(len(p)) for _, p in jobs])
    where = [scene.object(oid) for oid, _ in jobs]
    height = np.concatenate([np.full(len(p), scene.table(o.table).height) for o, (_, p) in zip(where, jobs)])
    dist = np.concatenate([np.hypot(*(np.asarray(o.position) - p).T) for o, (_, p) in zip(where, jobs)])
    order = np.lexsort((index, job, dist, height))
    size = max(1, math.ceil(total / (workers * _CHUNKS_PER_WORKER)))
    text = scene.dumps()
    tasks = []
    for start in range(0, total, size):
        part = order[start : start + size]
        segments = []
        for j in np.unique(job[part]):  # one segment per object, in the order drawn
            mine = np.sort(index[part][job[part] == j])
            segments.append((jobs[j][0], jobs[j][1][mine], j, mine))
        tasks.append(segments)
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context(start_method())) as pool:
        done = pool.map(_chunk, [(text, [(oid, pts) for oid, pts, _, _ in seg], paths) for seg in tasks])
        out = [np.zeros(len(p), dtype=bool) for _, p in jobs]
        for segments, verdicts in zip(tasks, done):
            for (_, _, j, mine), ok in zip(segments, verdicts):
                out[j][mine] = ok
    return out


def start_method() -> str:
    """How worker processes start: forked where this process runs no other thread (a fork
    inherits the imported modules, ~0.7 s CPU a worker less than a fresh interpreter), else
    `MP_CONTEXT`. Verdicts are the same either way: every worker builds its own world."""
    if "fork" in multiprocessing.get_all_start_methods() and threading.active_count() == 1:
        return "fork"
    return MP_CONTEXT


def trials(
    scene: Scene,
    object_id: str,
    base_positions: np.ndarray,
    n_repeats: int,
    seed: int,
    workers: int = 1,
    paths: bool = True,
) -> np.ndarray:
    """(N,) int: successful picks out of `n_repeats` noisy landings around each base position."""
    pts = landings(base_positions, n_repeats, scene.params.nav_noise_sigma, seed)
    ok = pick_successes(scene, object_id, pts.reshape(-1, 2), workers, paths=paths)
    return ok.reshape(pts.shape[:2]).sum(axis=1).astype(np.int64)


def monte_carlo_feasibility(
    scene: Scene,
    object_id: str,
    base_xy: np.ndarray,
    n_repeats: int,
    seed: int,
    workers: int = 1,
    paths: bool = True,
) -> np.ndarray:
    """(N,) float: estimated probability that sending the robot to each base position and
    picking `object_id` succeeds (Fea^m by simulation)."""
    return trials(scene, object_id, base_xy, n_repeats, seed, workers, paths) / float(n_repeats)


class MonteCarloFeasibility:
    """The compiler's feasibility protocol by DART simulation (slow, exact ground truth).

    Pixels farther than reach + 4 sigma from an object are 0 without simulation (no landing
    can get within reach from there, up to a 4-sigma tail)."""

    name = "montecarlo"

    def __init__(self, n_repeats: int = 16, seed: int = 0, workers: int = 1, paths: bool = True) -> None:
        # paths=False: a URDF robot's grasp pose only (IK + collision), no arm path (faster labels)
        self.n_repeats, self.seed, self.workers, self.paths = n_repeats, seed, workers, paths

    def heatmaps(self, scene: Scene, frame: GridFrame) -> np.ndarray:
        heat = np.zeros((len(scene.objects),) + frame.shape, dtype=np.float32)
        centres = frame.centres()
        window = scene.robot.reach + _TRUNCATE * scene.params.nav_noise_sigma
        cells, jobs = [], []
        for i, obj in enumerate(scene.objects):
            near = np.hypot(centres[..., 0] - obj.position[0], centres[..., 1] - obj.position[1]) <= window
            rows, cols = np.nonzero(near)
            pts = landings(centres[rows, cols], self.n_repeats, scene.params.nav_noise_sigma, self.seed + i)
            cells.append((rows, cols))
            jobs.append((obj.id, pts.reshape(-1, 2)))
        # every object's trials on one pool (`monte_carlo_feasibility` per object: the same numbers)
        for i, ((rows, cols), ok) in enumerate(
            zip(cells, verdict_batches(scene, jobs, self.workers, None, self.paths))
        ):
            counts = ok.reshape(len(rows), self.n_repeats).sum(axis=1).astype(np.int64)
            heat[i, rows, cols] = counts / float(self.n_repeats)
        return heat

    def to_json(self) -> dict[str, Any]:
        doc: dict[str, Any] = {"name": self.name, "n_repeats": self.n_repeats, "seed": self.seed}
        if not self.paths:  # written only when set: manifests of the default model are unchanged
            doc["paths"] = False
        return doc
