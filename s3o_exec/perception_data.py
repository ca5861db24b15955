"""DART-labelled data for the learned feasibility model, and its ground-truth evaluation.

Dataset: for every generated restaurant scene and every object, the overhead crop around
the object (`s3o_compile.learning.dataset`) and `trials_per_object` DART pick trials:
commanded base positions drawn over the crop (`NEAR_FRACTION` uniformly in the disc of
radius reach + 3 sigma where the outcome is uncertain, the rest uniformly over the whole
crop), each executed from a landing with the scene's Gaussian navigation noise; the outcome
is counted at the commanded position's crop pixel. Every scene draws from
`default_rng([seed, scene_seed])`, so the data do not depend on how scenes are spread over
worker processes: `data.npz` and `card.json` are byte-identical for any worker count or a
Dask cluster (the evaluation's engine, `s3o_exec.evaluation.engines.map_tasks`); the time it
took goes to `generation.json` beside them.

Evaluation: on held-out scenes, the DART Monte-Carlo heatmaps (`MonteCarloFeasibility`,
`n_repeats` landings per grid cell) against the learned and the geometric heatmaps on the
same grid: AUC, MAE and S3O's top-1 partition agreement (`s3o_compile.learning.evaluate`),
overall and per furniture kind. Scenes are generated restaurants by default; a `SceneSpec`
names homes (`s3o_compile.scene.home`) instead, for data and evaluation alike.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.feasibility import FeasibilityModel, get_feasibility
from s3o_compile.io.output import write_bytes_atomic
from s3o_compile.learning.dataset import (
    DEFAULT_PIXELS,
    DEFAULT_RESOLUTION,
    DEFAULT_SIZE_M,
    FORMAT,
    Dataset,
    concatenate,
    crop_images,
    npz_bytes,
    world_to_crop,
)
from s3o_compile.learning.evaluate import (
    agreement,
    compare,
    compare_by_kind,
    eval_masks,
    object_kinds,
    through_wall_masks,
)
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace.top1 import top1_groups
from s3o_compile.world.maps import GridFrame
from s3o_exec.evaluation.engines import map_tasks
from s3o_exec.trials import MonteCarloFeasibility, pick_successes

log = logging.getLogger(__name__)

NEAR_FRACTION = 0.8
NEAR_SIGMAS = 3.0
EVAL_FIRST_SEED = 1_000_000  # held-out scenes start here; training scenes start at 0


@dataclass(frozen=True)
class SceneSpec:
    """Which generated scenes a seed names: the generator and its count ranges (small and
    picklable, so worker processes regenerate the scenes instead of receiving them)."""

    kind: str = "restaurant"  # or "home"
    objects: tuple[int, int] = (5, 7)
    rooms: tuple[int, int] = (2, 6)  # homes only
    robot: str | None = None  # a URDF robot (shipped name or file) in every scene; None: the built-in one

    def make(self, seed: int) -> Scene:
        if self.kind == "home":
            from s3o_compile.scene.home import generate_home

            scene = generate_home(seed, self.objects, self.rooms)
        else:
            scene = generate_restaurant(seed, self.objects)
        if self.robot is None:
            return scene
        from s3o_exec.robot_choice import apply_robot

        return apply_robot(scene, self.robot)

    def seeds(self, first: int, count: int) -> list[int]:
        """The first `count` generator seeds from `first` whose scene holds the robot: a URDF
        robot's footprint may not fit a start placed for the built-in robot (the UR5 on its
        Segway base misses about a third of the restaurants' starts); such seeds are skipped."""
        if self.robot is None:
            return list(range(first, first + count))
        from s3o_compile.errors import InputError

        out: list[int] = []
        seed = first
        while len(out) < count and seed < first + 20 * count:
            try:
                self.make(seed)
                out.append(seed)
            except InputError:
                pass
            seed += 1
        return out

    @property
    def generator(self) -> str:
        if self.kind == "home":
            return "s3o_compile.scene.home.generate_home"
        return "s3o_compile.scene.generator.generate_restaurant"

    @property
    def tag(self) -> str:
        """Cache-file prefix: empty for restaurants (the truth-cache names before homes)."""
        robot = "" if self.robot is None else f"{robot_tag(self.robot)}-"
        if self.kind == "home":
            return f"{robot}home-o{self.objects[0]}-{self.objects[1]}-r{self.rooms[0]}-{self.rooms[1]}-"
        return robot + ("" if self.objects == (5, 7) else f"o{self.objects[0]}-{self.objects[1]}-")

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"generator": self.generator, "n_objects": list(self.objects)}
        if self.kind == "home":
            out["rooms"] = list(self.rooms)
        if self.robot is not None:
            out["robot"] = self.robot
        return out


def robot_tag(robot: str) -> str:
    """A file-name-safe tag of a robot: its name and the first digits of its description's hash
    (a robot file changed since a truth cache was written gets a new cache)."""
    from s3o_compile.learning.robots import description_sha256
    from s3o_compile.robot import load_robot

    desc = load_robot(robot)
    return f"{desc.name}-{description_sha256(desc)[:8]}"


RESTAURANTS = SceneSpec()


def _restaurants(n_objects: tuple[int, int], robot: str | None = None) -> SceneSpec:
    return SceneSpec("restaurant", (int(n_objects[0]), int(n_objects[1])), robot=robot)


def sample_bases(
    rng: np.random.Generator, center: Sequence[float], n: int, size_m: float, near_radius: float
) -> np.ndarray:
    """(n, 2) commanded base positions over the crop around `center` (see module docstring)."""
    n_near = int(round(NEAR_FRACTION * n))
    r = near_radius * np.sqrt(rng.random(n_near))
    phi = rng.random(n_near) * 2 * np.pi
    near = np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1)
    wide = (rng.random((n - n_near, 2)) - 0.5) * size_m
    return np.asarray(center, dtype=float) + np.concatenate([near, wide])


def scene_samples(
    scene: Scene,
    scene_seed: int,
    trials_per_object: int,
    seed: int,
    pixels: int = DEFAULT_PIXELS,
    size_m: float = DEFAULT_SIZE_M,
    resolution: float = DEFAULT_RESOLUTION,
) -> Dataset:
    """Crops and DART-labelled trial counts for every object of one scene."""
    from s3o_exec.dart_world import DartWorld

    rng = np.random.default_rng([seed, scene_seed])
    images = crop_images(scene, pixels, size_m, resolution)
    n = len(scene.objects)
    counts = np.zeros((2, n, pixels * pixels), dtype=np.int64)
    sigma = scene.params.nav_noise_sigma
    world = DartWorld(scene)
    for i, obj in enumerate(scene.objects):
        bases = sample_bases(rng, obj.position, trials_per_object, size_m, scene.robot.reach + NEAR_SIGMAS * sigma)
        landed = bases + rng.normal(0.0, sigma, bases.shape)
        ok = pick_successes(scene, obj.id, landed, workers=1, world=world)
        rows, cols = world_to_crop(obj.position, bases, pixels, size_m)
        inside = (rows >= 0) & (rows < pixels) & (cols >= 0) & (cols < pixels)
        flat = rows[inside] * pixels + cols[inside]
        counts[0, i] = np.bincount(flat, minlength=pixels * pixels)
        counts[1, i] = np.bincount(flat, weights=ok[inside], minlength=pixels * pixels).astype(np.int64)
    if counts.max(initial=0) > 255:
        raise ValueError(f"scene {scene_seed}: more than 255 trials in one crop pixel; use fewer trials per object")
    shape = (n, pixels, pixels)
    return Dataset(
        images,
        counts[0].reshape(shape).astype(np.uint8),
        counts[1].reshape(shape).astype(np.uint8),
        np.full(n, scene_seed, dtype=np.int64),
        np.arange(n, dtype=np.int16),
    )


def _scene_job(args: tuple[int, int, int, int, float, float, SceneSpec]) -> tuple[Dataset, list[float], list[float]]:
    scene_seed, trials_per_object, seed, pixels, size_m, resolution, spec = args
    scene = spec.make(scene_seed)
    part = scene_samples(scene, scene_seed, trials_per_object, seed, pixels, size_m, resolution)
    return part, [t.height for t in scene.tables], [o.height for o in scene.obstacles]


def build_dataset(
    scene_seeds: Sequence[int],
    trials_per_object: int,
    seed: int = 0,
    pixels: int = DEFAULT_PIXELS,
    size_m: float = DEFAULT_SIZE_M,
    resolution: float = DEFAULT_RESOLUTION,
    n_objects: tuple[int, int] = (5, 7),
    workers: int = 1,
    progress: Callable[[int], None] | None = None,
    spec: SceneSpec | None = None,
    dask: Any = None,
) -> Dataset:
    """The dataset of the given generator seeds (restaurants of `n_objects` unless `spec`
    says otherwise), with its card; one task per scene on `workers` local processes or the
    Dask scheduler `dask`, the same bytes either way (the timing is `Dataset.generation`)."""
    spec = _restaurants(n_objects) if spec is None else spec
    start = time.perf_counter()
    jobs = [(int(s), trials_per_object, seed, pixels, size_m, resolution, spec) for s in scene_seeds]
    parts = []
    surfaces: list[float] = []
    obstacles: list[float] = []
    tick = None if progress is None else (lambda i, result: progress(1))
    for part, surface_heights, obstacle_heights in map_tasks(_scene_job, jobs, workers, dask, tick):
        parts.append(part)
        surfaces += surface_heights
        obstacles += obstacle_heights
    seconds = time.perf_counter() - start
    total = sum(int(p.trials.sum()) for p in parts)
    sample_scene = spec.make(int(scene_seeds[0])) if len(scene_seeds) else None
    card = {
        "format": FORMAT,
        "pixels": pixels,
        "size_m": size_m,
        "resolution": resolution,
        "seed": seed,
        "scenes": {
            **spec.to_json(),
            "seeds": [int(min(scene_seeds)), int(max(scene_seeds))],
            "count": len(scene_seeds),
        },
        "samples": sum(len(p) for p in parts),
        "trials_per_object": trials_per_object,
        "trials_in_crops": total,
        "successes": sum(int(p.successes.sum()) for p in parts),
        "sampling": {
            "near_fraction": NEAR_FRACTION,
            "near_radius": f"reach + {NEAR_SIGMAS:g} sigma",
            "rest": "uniform over the crop",
        },
        "labels": "DART pick trials (s3o_exec.dart_world.DartWorld.pick_trials) from noisy landings",
        "robot": _robot(sample_scene) if sample_scene else {},
        # the furniture heights seen (LearnedFeasibility warns about others): the weights' meta
        "trained_on": {
            "scenes": f"generated {spec.kind}s",
            "surface_heights": [min(surfaces, default=0.0), max(surfaces, default=0.0)],
            "obstacle_heights": [min(obstacles, default=0.0), max(obstacles, default=0.0)],
        },
    }
    generation = {
        "seconds": round(seconds, 3),
        "engine": "dask" if dask is not None else f"{max(workers, 1)} local process(es)",
        "trials_per_second": round(sum(len(p) for p in parts) * trials_per_object / max(seconds, 1e-9), 1),
    }
    return replace(concatenate(parts, card), generation=generation)


def _robot(scene: Scene) -> dict[str, Any]:
    """The robot the labels are for (the weights' meta; `LearnedFeasibility` checks scenes against it):
    the built-in robot by its parameters, a URDF robot also by name and description hash."""
    from s3o_compile.learning.robots import robot_identity

    return {
        "reach": scene.robot.reach,
        "radius": scene.robot.radius,
        "nav_noise_sigma": scene.params.nav_noise_sigma,
        **robot_identity(scene),
    }


# -- ground truth and evaluation ---------------------------------------------------------------


def _truth_job(args: tuple[int, int, float, int, SceneSpec]) -> np.ndarray:
    scene_seed, n_repeats, resolution, seed, spec = args
    scene = spec.make(scene_seed)
    frame = GridFrame.for_scene(scene, resolution)
    return MonteCarloFeasibility(n_repeats=n_repeats, seed=seed + scene_seed).heatmaps(scene, frame)


def truth_heatmaps(
    scene_seeds: Sequence[int],
    n_repeats: int,
    resolution: float,
    seed: int = 0,
    n_objects: tuple[int, int] = (5, 7),
    workers: int = 1,
    cache: str | Path | None = None,
    spec: SceneSpec | None = None,
    dask: Any = None,
) -> list[np.ndarray]:
    """DART Monte-Carlo heatmaps of each scene (cached as npz per scene and setting; one task
    per scene on the evaluation's engine, the same bytes for any worker count or Dask)."""
    spec = _restaurants(n_objects) if spec is None else spec
    out: dict[int, np.ndarray] = {}
    todo = []
    for s in scene_seeds:
        path = Path(cache) / truth_file_name(spec, s, n_repeats, resolution, seed) if cache else None
        if path is not None and path.is_file():
            with np.load(path) as z:
                out[s] = z["heat"]
        else:
            todo.append(s)
    jobs = [(int(s), n_repeats, resolution, seed, spec) for s in todo]

    def keep(i: int, heat: np.ndarray) -> None:  # as each scene ends: an interrupted run keeps what finished
        out[todo[i]] = heat
        if cache:
            name = truth_file_name(spec, todo[i], n_repeats, resolution, seed)
            write_bytes_atomic(Path(cache) / name, npz_bytes(heat=heat))

    map_tasks(_truth_job, jobs, workers, dask, keep)
    return [out[s] for s in scene_seeds]


def truth_file_name(spec: SceneSpec, scene_seed: int, n_repeats: int, resolution: float, seed: int) -> str:
    """The cache file of one scene's Monte-Carlo truth (`heat` in an npz)."""
    return f"truth-{spec.tag}{scene_seed}-r{n_repeats}-res{resolution:g}-seed{seed}.npz"


def evaluate_models(
    models: dict[str, FeasibilityModel | str],
    scene_seeds: Sequence[int],
    n_repeats: int = 100,
    resolution: float = 0.1,
    seed: int = 0,
    n_objects: tuple[int, int] = (5, 7),
    workers: int = 1,
    cache: str | Path | None = None,
    spec: SceneSpec | None = None,
    baseline: str | None = "geometric",
    top1: bool = True,
    dask: Any = None,
) -> dict[str, Any]:
    """AUC / MAE against Monte-Carlo truth (overall and per furniture kind, the latter with
    bootstrap standard errors and paired differences to `baseline`) and, if `top1`, S3O's
    top-1 partition agreement, for each model."""
    spec = _restaurants(n_objects) if spec is None else spec
    start = time.perf_counter()
    truth = truth_heatmaps(scene_seeds, n_repeats, resolution, seed, workers=workers, cache=cache, spec=spec, dask=dask)
    truth_seconds = time.perf_counter() - start
    scenes = [spec.make(int(s)) for s in scene_seeds]
    frames = [GridFrame.for_scene(sc, resolution) for sc in scenes]
    masks = [eval_masks(sc, fr) for sc, fr in zip(scenes, frames)]
    truth_top = [top1_groups(sc, h, resolution) for sc, h in zip(scenes, truth)] if top1 else []
    report: dict[str, Any] = {
        "scenes": {
            **({"kind": spec.kind, **spec.to_json()} if spec != RESTAURANTS else {}),
            "seeds": [int(s) for s in scene_seeds],
            "count": len(scene_seeds),
            "objects": sum(len(s.objects) for s in scenes),
        },
        "truth": {
            "model": "montecarlo (DART)",
            "n_repeats": n_repeats,
            "resolution": resolution,
            "cells": int(sum(m.sum() for m in masks)),
            "seconds": round(truth_seconds, 1),
            "cell_radius": "reach + 3 sigma around each object",
        },
        "models": {},
    }
    preds: dict[str, list[np.ndarray]] = {}
    for name, model in models.items():
        model = get_feasibility(model) if isinstance(model, str) else model
        t0 = time.perf_counter()
        pred = preds[name] = [model.heatmaps(sc, fr) for sc, fr in zip(scenes, frames)]
        seconds = time.perf_counter() - t0
        metrics = compare(pred, truth, masks)
        if top1:
            top = [top1_groups(sc, h, resolution) for sc, h in zip(scenes, pred)]
            metrics["top1_agreement"] = agreement(top, truth_top)
        metrics["seconds_per_scene"] = seconds / max(len(scenes), 1)
        report["models"][name] = metrics
    kinds = [object_kinds(sc) for sc in scenes]
    report["by_kind"] = compare_by_kind(preds, truth, masks, kinds, n_repeats, baseline)
    walls = [through_wall_masks(sc, fr, m) for sc, fr, m in zip(scenes, frames, masks)]
    if any(w.any() for w in walls):  # pixels whose line to the object crosses a mapped obstacle, and the rest
        report["by_wall"] = {
            side: {
                name: compare(p, truth, [m & (w if side == "through" else ~w) for m, w in zip(masks, walls)])
                for name, p in preds.items()
            }
            for side in ("through", "clear")
        }
    report["surfaces"] = surface_heights(scenes)
    return json_safe(report)


def json_safe(value: Any) -> Any:
    """NaN (an AUC without both classes, a standard error of one object) as null in JSON."""
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, list):
        return [json_safe(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def surface_heights(scenes: Sequence[Scene]) -> dict[str, list[float]]:
    """[lowest, highest] height (m) of the surfaces of each furniture kind that hold objects."""
    from s3o_compile.learning.evaluate import furniture_kind

    heights: dict[str, list[float]] = {}
    for sc in scenes:
        for o in sc.objects:
            heights.setdefault(furniture_kind(o.table), []).append(sc.table(o.table).height)
    return {k: [min(v), max(v)] for k, v in sorted(heights.items())}
