"""Batched pick trials in DART and the Monte-Carlo feasibility model built on them.

A trial = one noisy landing around a commanded base position + DART's pick verdict there
(base free in the true world, arm IK within reach, arm collision-free). All landing noise
is drawn up front in the calling process from one seeded Generator, so counts do not depend
on how the batch is split over worker processes. Each worker builds its own `DartWorld`
once (a World cannot be pickled) and reuses it for every chunk; parallelism is processes
(`ProcessPoolExecutor` with an explicit context), never threads.
"""

from __future__ import annotations

import math
import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame
from s3o_exec.dart_world import REACH_MARGIN, DartWorld

MP_CONTEXT = "spawn"  # no inherited DART state; results are identical under fork too
_CHUNKS_PER_WORKER = 4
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


def _chunk(args: tuple[str, str, np.ndarray, bool]) -> np.ndarray:
    scene_json, object_id, points, paths = args
    return _verdicts(_world_for(scene_json), object_id, points, paths)


def _verdicts(world: DartWorld, object_id: str, points: np.ndarray, paths: bool) -> np.ndarray:
    if paths or not world.urdf:
        return world.pick_trials(object_id, points)
    return grasp_trials(world, object_id, points)


def grasp_trials(world: DartWorld, object_id: str, landings: np.ndarray) -> np.ndarray:
    """A URDF robot's picks from each landing (M, 2) without the arm path: the base, facing the
    object, free in the true world, and a collision-free IK solution of the grasp (the
    calibration's test, `calibrate.grasp_success`), seeded per landing. About 7x faster than
    `pick_trials` for TIAGo, which plans and re-checks RRT-Connect paths."""
    from s3o_exec.calibrate import grasp_success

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
        warm = world.warm_seeds(obj.position, table_h)
        ok[i] = grasp_success(world, obj.position, table_h, rng, ignore=object_id, warm=warm)
    return ok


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
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    if workers <= 1 or len(points) < 2 * workers:
        return _verdicts(world or DartWorld(scene), object_id, points, paths)
    text = scene.dumps()
    parts = np.array_split(points, workers * _CHUNKS_PER_WORKER)
    ctx = multiprocessing.get_context(MP_CONTEXT)
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        done = list(pool.map(_chunk, [(text, object_id, p, paths) for p in parts]))
    return np.concatenate(done)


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
        for i, obj in enumerate(scene.objects):
            near = np.hypot(centres[..., 0] - obj.position[0], centres[..., 1] - obj.position[1]) <= window
            rows, cols = np.nonzero(near)
            p = monte_carlo_feasibility(
                scene, obj.id, centres[rows, cols], self.n_repeats, self.seed + i, self.workers, self.paths
            )
            heat[i, rows, cols] = p
        return heat

    def to_json(self) -> dict[str, Any]:
        doc: dict[str, Any] = {"name": self.name, "n_repeats": self.n_repeats, "seed": self.seed}
        if not self.paths:  # written only when set: manifests of the default model are unchanged
            doc["paths"] = False
        return doc
