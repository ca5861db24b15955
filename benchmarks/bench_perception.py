"""Learned feasibility (issue 6): inference for a 7-object scene <= 0.1 s on CPU, dataset
generation >= 1,000 DART trials/s on 2 cores, training throughput (crops/s, one torch thread).

`python -m benchmarks perception [--scenes 40] [--trials 1000] [--repeats 20]`
"""

from __future__ import annotations

import argparse
import statistics
import time
from typing import Any

from benchmarks.harness import table, write
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.world.maps import GridFrame

INFERENCE_TARGET_S = 0.1
TRIALS_TARGET = 1000.0


def _seven_object_scene():
    for seed in range(1000):
        scene = generate_restaurant(seed, 7)
        if len(scene.objects) == 7:
            return scene
    raise RuntimeError("no 7-object scene")


def bench_inference(repeats: int = 20) -> dict[str, Any]:
    from s3o_compile.feasibility.learned import LearnedFeasibility

    scene = _seven_object_scene()
    frame = GridFrame.for_scene(scene)
    model = LearnedFeasibility()
    t0 = time.perf_counter()
    model.heatmaps(scene, frame)
    cold = time.perf_counter() - t0
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        model.heatmaps(scene, frame)
        times.append(time.perf_counter() - t0)
    return {
        "scene": scene.name,
        "objects": 7,
        "cold_s": round(cold, 4),
        "median_s": round(statistics.median(times), 4),
        "min_s": round(min(times), 4),
        "target_s": INFERENCE_TARGET_S,
        "ok": statistics.median(times) <= INFERENCE_TARGET_S,
    }


def bench_dataset(scenes: int, trials: int, workers: int = 2) -> dict[str, Any]:
    from s3o_exec.perception_data import build_dataset

    t0 = time.perf_counter()
    data = build_dataset(range(500_000, 500_000 + scenes), trials, workers=workers)
    seconds = time.perf_counter() - t0
    rate = len(data) * trials / seconds
    return {
        "scenes": scenes,
        "crops": len(data),
        "trials": len(data) * trials,
        "workers": workers,
        "seconds": round(seconds, 2),
        "trials_per_s": round(rate, 1),
        "target": TRIALS_TARGET,
        "ok": rate >= TRIALS_TARGET,
    }


def bench_training(epochs: int = 3) -> dict[str, Any]:
    from s3o_compile.learning.fcn import train
    from s3o_exec.perception_data import build_dataset

    data = build_dataset(range(600_000, 600_000 + 16), 200)
    train(data.subset(slice(0, 32)), epochs=1, batch_size=32)  # warm-up (first-call allocations)
    t0 = time.perf_counter()
    train(data, epochs=epochs, batch_size=32)
    seconds = time.perf_counter() - t0
    return {
        "crops": len(data),
        "epochs": epochs,
        "seconds": round(seconds, 2),
        "crops_per_s": round(epochs * len(data) / seconds, 1),
    }


REPEATS = 20
QUICK = {"scenes": 2, "trials": 100, "repeats": 3}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenes", type=int, default=40)
    p.add_argument("--trials", type=int, default=1000)


def run(args: argparse.Namespace) -> int:
    results = {
        "inference": bench_inference(args.repeats),
        "dataset": bench_dataset(args.scenes, args.trials),
        "training": bench_training(),
    }
    inf, ds, tr = results["inference"], results["dataset"], results["training"]
    table(
        ("benchmark", "measured", "target", "ok"),
        [
            ("inference, 7 objects (median)", f"{inf['median_s']:.4f} s", "<= 0.1 s", "yes" if inf["ok"] else "NO"),
            ("inference, first call (load)", f"{inf['cold_s']:.4f} s", "", ""),
            (
                "dataset generation, 2 workers",
                f"{ds['trials_per_s']:.0f} tr/s",
                ">= 1000/s",
                "yes" if ds["ok"] else "NO",
            ),
            ("training, 1 thread", f"{tr['crops_per_s']:.1f} crops/s", "", ""),
        ],
    )
    write(args.out, results)
    return 0 if inf["ok"] and ds["ok"] else 1
