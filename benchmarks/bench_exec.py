"""Execution benchmark: a 7-object plan vs its simulated time (kinematic and faithful
profiles), the wall time of a closed-loop re-grounding per CMA-ES generation against the
`SECONDS_PER_GENERATION` charged to the robot's clock, pick-trial throughput, and the
agreement of DART's Monte-Carlo feasibility with the geometric model on 10 restaurants.

Run: `python -m benchmarks exec` (prints a table, writes results/exec.json).
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np
from scipy.ndimage import binary_erosion

from benchmarks.harness import table, write
from s3o_compile.feasibility.geometric import GeometricFeasibility
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.world.maps import GridFrame
from s3o_exec.closed_loop import SECONDS_PER_GENERATION
from s3o_exec.dart_world import DartWorld
from s3o_exec.executor import ExecConfig, Executor
from s3o_exec.profile import PROFILES
from s3o_exec.trials import landings, monte_carlo_feasibility
from s3o_ground.plan import GroundedStep


def seven_object_scene() -> Scene:
    for seed in range(200):
        scene = generate_restaurant(seed, n_objects=7)
        if len(scene.objects) == 7:
            return scene
    raise RuntimeError("no 7-object restaurant")


def best_plan(scene: Scene) -> list[GroundedStep]:
    """goto the most feasible pose of each object (geometric heatmap), then pick it."""
    frame = GridFrame.for_scene(scene)
    heat = GeometricFeasibility().heatmaps(scene, frame)
    steps = []
    for i, obj in enumerate(scene.objects):
        r, c = np.unravel_index(int(np.argmax(heat[i])), frame.shape)
        x, y = frame.to_world(r, c)
        steps += [GroundedStep("goto", pose=(float(x), float(y), 0.0)), GroundedStep("pickup", object=obj.id)]
    return steps


def bench_plan(profile: str = "kinematic", runs: int = 5) -> dict:
    scene = seven_object_scene()
    steps = best_plan(scene)
    ex = Executor(scene, ExecConfig(profile=PROFILES[profile]))
    ex.run(steps, seed=0)  # warm-up: geodesic caches, imports
    t = time.perf_counter()
    for seed in range(runs):
        result, _ = ex.run(steps, seed=seed)
    wall = (time.perf_counter() - t) / runs
    return {
        "scene": scene.name,
        "objects": 7,
        "profile": profile,
        "wall_s": wall,
        "simulated_s": result.execution_time_s,
        "speedup": result.execution_time_s / wall,
        "completion": result.completion,
        "replans": result.replans,
    }


def bench_replan(n_scenes: int = 5, generations: int = 20) -> dict:
    """Re-ground every location of the best state space of generated restaurants from the
    start, on the map with every chair sensed: wall seconds per generation, cold (a new
    map: its visibility graph and leg lengths) and warm (a second call on the same map)."""
    from s3o_compile.statespace import optimise
    from s3o_compile.world.maps import navigation_map
    from s3o_ground.context import GroundingContext
    from s3o_ground.replan import reground
    from s3o_ground.sequence import Visit

    cold, warm, visits = [], [], []
    for seed in range(n_scenes):
        scene = generate_restaurant(seed)
        ctx = GroundingContext.from_spaces(optimise(scene, mode="s3o", feasibility="geometric", seed=0))
        space = ctx.spaces[0]
        todo = [Visit(loc.id, tuple(loc.objects)) for loc in space.partition.locations if loc.objects]
        known = navigation_map(scene).with_boxes(scene, list(scene.unmapped_obstacles))
        reground(ctx, space.rank, todo[:1], ctx.start, navigation_map(scene), 0, 1)  # imports (cma), not timed
        for out in (cold, warm):
            t = time.perf_counter()
            reground(ctx, space.rank, todo, ctx.start, known, seed, generations)
            out.append((time.perf_counter() - t) / generations)
        visits.append(len(todo))
    return {
        "scenes": n_scenes,
        "generations": generations,
        "visits": visits,
        "cold_s_per_generation_max": max(cold),
        "cold_s_per_generation_mean": float(np.mean(cold)),
        "warm_s_per_generation_max": max(warm),
        "charged_s_per_generation": SECONDS_PER_GENERATION,
    }


def bench_trials() -> dict:
    scene = seven_object_scene()
    obj = scene.objects[0]
    world = DartWorld(scene)
    frame = GridFrame.for_scene(scene)
    centres = frame.centres().reshape(-1, 2)
    near = centres[np.hypot(*(centres - obj.position).T) <= scene.robot.reach + 0.3]
    pts = landings(near, 8, scene.params.nav_noise_sigma, 0).reshape(-1, 2)
    t = time.perf_counter()
    ok = world.pick_trials(obj.id, pts)
    wall = time.perf_counter() - t
    return {"trials": len(pts), "wall_s": wall, "trials_per_s": len(pts) / wall, "success_rate": float(ok.mean())}


def bench_agreement(n_scenes: int = 10, per_class: int = 150) -> dict:
    """Clearly feasible (noise-free geometric success mask) and infeasible (outside it,
    within reach + 0.5 m) pixels, 2 px from the class boundary; DART's verdict there with
    sigma = 0 must be the same. Then, with the scene's noise, |MC(16) - heatmap| on the
    same cells."""
    agree = total = 0
    noisy_err: list[float] = []
    per_table: dict[str, list[int]] = {}
    rng = np.random.default_rng(0)
    for seed in range(n_scenes):
        scene = generate_restaurant(seed)
        noisy = scene
        scene = Scene.from_json({**scene.to_json(), "params": {**scene.params.to_json(), "nav_noise_sigma": 0.0}})
        frame = GridFrame.for_scene(scene)
        heat = GeometricFeasibility().heatmaps(scene, frame)
        noisy_heat = GeometricFeasibility().heatmaps(noisy, frame)
        centres = frame.centres()
        for i, obj in enumerate(scene.objects):
            near = (
                np.hypot(centres[..., 0] - obj.position[0], centres[..., 1] - obj.position[1])
                <= scene.robot.reach + 0.5
            )
            for label, cls in (
                (1, binary_erosion(heat[i] > 0.5, iterations=2)),
                (0, binary_erosion(heat[i] < 0.5, iterations=2) & near),
            ):
                rows, cols = np.nonzero(cls)
                if len(rows) == 0:
                    continue
                pick = rng.choice(len(rows), size=min(per_class, len(rows)), replace=False)
                pts = frame.to_world(rows[pick], cols[pick])
                p = monte_carlo_feasibility(scene, obj.id, pts, 1, seed=seed)
                hits = int(((p >= 0.5) == bool(label)).sum())
                q = monte_carlo_feasibility(noisy, obj.id, pts, 16, seed=seed)
                noisy_err.extend(np.abs(q - noisy_heat[i][rows[pick], cols[pick]]).tolist())
                agree += hits
                total += len(pts)
                stat = per_table.setdefault(f"{obj.table}:{'feasible' if label else 'infeasible'}", [0, 0])
                stat[0] += hits
                stat[1] += len(pts)
    return {
        "scenes": n_scenes,
        "cells": total,
        "agreement": agree / total,
        "noisy_mean_abs_diff": float(np.mean(noisy_err)),
        "by_table": {k: {"cells": v[1], "agreement": v[0] / v[1]} for k, v in sorted(per_table.items())},
    }


REPEATS = 5
QUICK = {"repeats": 1, "scenes": 1, "agreement_scenes": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenes", type=int, default=5, help="restaurants re-grounded (default 5)")
    p.add_argument("--agreement-scenes", type=int, default=10, help="restaurants of the DART agreement (default 10)")


def run(args: argparse.Namespace) -> int:
    results: dict[str, Any] = {
        "processes": 1,
        "plan": bench_plan("kinematic", args.repeats),
        "plan_faithful": bench_plan("faithful", args.repeats),
        "replan": bench_replan(args.scenes),
        "trials": bench_trials(),
        "agreement": bench_agreement(args.agreement_scenes),
    }
    p, t, a, rp = results["plan"], results["trials"], results["agreement"], results["replan"]
    lines: list[tuple[str, object]] = []
    for q in (p, results["plan_faithful"]):
        lines += [
            (f"7-object plan wall time (s, {q['profile']})", round(q["wall_s"], 3)),
            (f"7-object plan simulated time (s, {q['profile']})", round(q["simulated_s"], 1)),
            (f"speed-up over simulated time ({q['profile']})", f"{q['speedup']:.0f}x"),
        ]
    visits = f"{min(rp['visits'])}-{max(rp['visits'])} visits"
    lines += [
        (f"re-grounding s/generation, cold (max of {rp['scenes']} scenes, {visits})", rp["cold_s_per_generation_max"]),
        ("re-grounding s/generation, warm", rp["warm_s_per_generation_max"]),
        ("charged to the robot per generation", rp["charged_s_per_generation"]),
        ("pick trials per second (1 core)", round(t["trials_per_s"])),
        (f"MC vs geometric agreement ({a['cells']} cells)", a["agreement"]),
        ("noisy mean abs(MC(16) - heatmap)", a["noisy_mean_abs_diff"]),
        ("pick trial success rate", t["success_rate"]),
    ]
    lines += [(f"  {k} ({v['cells']})", v["agreement"]) for k, v in a["by_table"].items()]
    table(("benchmark", "value"), lines)
    write(args.out, results)
    return 0
