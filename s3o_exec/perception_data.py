"""DART-labelled data for the learned feasibility model, and its ground-truth evaluation.

Dataset: for every generated restaurant scene and every object, the overhead crop around
the object (`s3o_compile.learning.dataset`) and `trials_per_object` DART pick trials:
commanded base positions drawn over the crop (`NEAR_FRACTION` uniformly in the disc of
radius reach + 3 sigma where the outcome is uncertain, the rest uniformly over the whole
crop), each executed from a landing with the scene's Gaussian navigation noise; the outcome
is counted at the commanded position's crop pixel. Every scene draws from
`default_rng([seed, scene_seed])`, so the data do not depend on how scenes are spread over
worker processes.

Evaluation: on held-out scenes, the DART Monte-Carlo heatmaps (`MonteCarloFeasibility`,
`n_repeats` landings per grid cell) against the learned and the geometric heatmaps on the
same grid: AUC, MAE and S3O's top-1 partition agreement (`s3o_compile.learning.evaluate`).
"""

from __future__ import annotations

import io
import logging
import multiprocessing
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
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
    world_to_crop,
)
from s3o_compile.learning.evaluate import agreement, compare, eval_masks
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace.top1 import top1_groups
from s3o_compile.world.maps import GridFrame
from s3o_exec.trials import MP_CONTEXT, MonteCarloFeasibility, pick_successes

log = logging.getLogger(__name__)

NEAR_FRACTION = 0.8
NEAR_SIGMAS = 3.0
EVAL_FIRST_SEED = 1_000_000  # held-out scenes start here; training scenes start at 0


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


def _scene_job(args: tuple[int, int, int, int, float, float, tuple[int, int]]) -> Dataset:
    scene_seed, trials_per_object, seed, pixels, size_m, resolution, n_objects = args
    return scene_samples(
        generate_restaurant(scene_seed, n_objects), scene_seed, trials_per_object, seed, pixels, size_m, resolution
    )


def _map(func: Callable[[Any], Any], jobs: list[Any], workers: int) -> Iterable[Any]:
    """Results in job order, in `workers` spawned processes (or inline for one)."""
    if workers <= 1:
        yield from map(func, jobs)
        return
    ctx = multiprocessing.get_context(MP_CONTEXT)
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        yield from pool.map(func, jobs, chunksize=max(1, len(jobs) // (workers * 8)))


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
) -> Dataset:
    """The dataset of the given generator seeds, with its card (timing included)."""
    start = time.perf_counter()
    jobs = [(int(s), trials_per_object, seed, pixels, size_m, resolution, tuple(n_objects)) for s in scene_seeds]
    parts = []
    for part in _map(_scene_job, jobs, workers):
        parts.append(part)
        if progress:
            progress(1)
    seconds = time.perf_counter() - start
    total = sum(int(p.trials.sum()) for p in parts)
    sample_scene = generate_restaurant(int(scene_seeds[0]), n_objects) if len(scene_seeds) else None
    card = {
        "format": FORMAT,
        "pixels": pixels,
        "size_m": size_m,
        "resolution": resolution,
        "seed": seed,
        "scenes": {
            "generator": "s3o_compile.scene.generator.generate_restaurant",
            "seeds": [int(min(scene_seeds)), int(max(scene_seeds))],
            "count": len(scene_seeds),
            "n_objects": list(n_objects),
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
        "generation": {
            "seconds": round(seconds, 3),
            "workers": workers,
            "trials_per_second": round(sum(len(p) for p in parts) * trials_per_object / max(seconds, 1e-9), 1),
        },
    }
    return concatenate(parts, card)


def _robot(scene: Scene) -> dict[str, float]:
    return {"reach": scene.robot.reach, "radius": scene.robot.radius, "nav_noise_sigma": scene.params.nav_noise_sigma}


# -- ground truth and evaluation ---------------------------------------------------------------


def _truth_job(args: tuple[int, int, float, int, tuple[int, int]]) -> np.ndarray:
    scene_seed, n_repeats, resolution, seed, n_objects = args
    scene = generate_restaurant(scene_seed, n_objects)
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
) -> list[np.ndarray]:
    """DART Monte-Carlo heatmaps of each scene (cached as npz per scene and setting)."""
    out: dict[int, np.ndarray] = {}
    todo = []
    for s in scene_seeds:
        path = Path(cache) / f"truth-{s}-r{n_repeats}-res{resolution:g}-seed{seed}.npz" if cache else None
        if path is not None and path.is_file():
            with np.load(path) as z:
                out[s] = z["heat"]
        else:
            todo.append(s)
    jobs = [(int(s), n_repeats, resolution, seed, tuple(n_objects)) for s in todo]
    for s, heat in zip(todo, _map(_truth_job, jobs, workers)):
        out[s] = heat
        if cache:
            buffer = io.BytesIO()
            np.savez_compressed(buffer, heat=heat)
            write_bytes_atomic(
                Path(cache) / f"truth-{s}-r{n_repeats}-res{resolution:g}-seed{seed}.npz", buffer.getvalue()
            )
    return [out[s] for s in scene_seeds]


def evaluate_models(
    models: dict[str, FeasibilityModel | str],
    scene_seeds: Sequence[int],
    n_repeats: int = 100,
    resolution: float = 0.1,
    seed: int = 0,
    n_objects: tuple[int, int] = (5, 7),
    workers: int = 1,
    cache: str | Path | None = None,
) -> dict[str, Any]:
    """AUC / MAE against Monte-Carlo truth and top-1 partition agreement for each model."""
    start = time.perf_counter()
    truth = truth_heatmaps(scene_seeds, n_repeats, resolution, seed, n_objects, workers, cache)
    truth_seconds = time.perf_counter() - start
    scenes = [generate_restaurant(int(s), n_objects) for s in scene_seeds]
    frames = [GridFrame.for_scene(sc, resolution) for sc in scenes]
    masks = [eval_masks(sc, fr) for sc, fr in zip(scenes, frames)]
    truth_top = [top1_groups(sc, h, resolution) for sc, h in zip(scenes, truth)]
    report: dict[str, Any] = {
        "scenes": {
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
    for name, model in models.items():
        model = get_feasibility(model) if isinstance(model, str) else model
        t0 = time.perf_counter()
        pred = [model.heatmaps(sc, fr) for sc, fr in zip(scenes, frames)]
        seconds = time.perf_counter() - t0
        metrics = compare(pred, truth, masks)
        top = [top1_groups(sc, h, resolution) for sc, h in zip(scenes, pred)]
        metrics["top1_agreement"] = agreement(top, truth_top)
        metrics["seconds_per_scene"] = seconds / max(len(scenes), 1)
        report["models"][name] = metrics
    return report
