"""Grounding and the TAMP loop (issue 7) on generated restaurants.

* objective: Eq. 2-3 for 200 samples (sigma 0.5 m around the representatives) of the top
  sequence of k1, cold (no leg length cached: every leg a geodesic query) and warm (the
  same population again: the utility's own cost), target <= 20 ms;
* planning: S3O-GROP* within a 5 s wall budget on 2 workers (context load included) on 10
  7-object scenes, and its utility relative to a 60 s run of the same search (`--ref-seeds`
  of them: the 60 s runs dominate the benchmark's time), target >= 98 %;
* oracle: on 10 scenes with 5 objects, the best expected utility over every candidate
  partition x every visit order x a pose grid of `--grid` metres inside each region (exact
  over the grid by dynamic programming along the visit chain), against S3O-GROP*'s 5 s
  plan, target >= 95 %. The grid is coarser than the pixels, so a ratio above 1 is possible.

`python -m benchmarks ground [--seeds 0-9] [--ref-seeds 0-2]`
"""

from __future__ import annotations

import argparse
import itertools
import statistics
import time
from typing import Any

import numpy as np

from benchmarks.harness import Table, span, write
from s3o_compile.backends import get_backend
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace import optimise
from s3o_ground.context import GroundingContext
from s3o_ground.sequence import from_plan
from s3o_ground.tamp import plan_tamp
from s3o_ground.utility import LengthCache, SequenceObjective

OBJECTIVE_TARGET_S, PLAN_TARGET_S, REF_RATIO, ORACLE_RATIO = 0.020, 5.0, 0.98, 0.95
MARGIN_S = 0.4  # the running iterations finish and the pool shuts down after the budget
BACKEND = "exhaustive"  # the built-in exact visit-order planner: no solver start-up in the numbers


def bench_objective(scene: Scene) -> dict[str, float]:
    ctx = GroundingContext.from_spaces(optimise(scene))
    _ = ctx.geodesic.index  # the visibility graph is built once per map, not per evaluation
    space = ctx.spaces[0]
    best = from_plan(get_backend("exhaustive").solve(space.task, 60), space.task.start)
    obj = SequenceObjective(ctx, space, best, LengthCache(ctx), {})
    rng = np.random.default_rng(0)
    out = {}
    x = obj.representative()[None] + rng.normal(0, 0.5, (200, obj.dimension))
    for label in ("cold", "warm"):  # warm: the same population again, every leg length cached
        t0 = time.perf_counter()
        obj.evaluate(x)
        out[f"objective_{label}_s"] = time.perf_counter() - t0
    return out


def plan_once(scene: Scene, budget: float, seed: int = 0) -> tuple[float, float, Any]:
    """(wall seconds including the context, utility, plan) of one budgeted S3O-GROP* run."""
    t0 = time.perf_counter()
    ctx = GroundingContext.from_spaces(optimise(scene))
    left = budget - MARGIN_S - (time.perf_counter() - t0)
    plan, _ = plan_tamp(ctx, "s3o-grop*", backend=BACKEND, budget_s=max(left, 0.1), seed=seed, workers=2)
    return time.perf_counter() - t0, plan.utility, plan


def oracle(scene: Scene, grid: float) -> float:
    """Best utility over all candidate partitions x visit orders x a pose grid (see docstring)."""
    spaces = optimise(scene, k=10**6)
    ctx = GroundingContext.from_spaces(spaces)
    p, v = scene.params, scene.robot.speed
    frame, step = ctx.frame, max(1, int(round(grid / ctx.frame.resolution)))
    cache = LengthCache(ctx)
    sub = np.zeros(frame.shape, dtype=bool)
    sub[step // 2 :: step, step // 2 :: step] = True
    poses: dict[tuple[str, ...], np.ndarray] = {}
    legs: dict[tuple[tuple[str, ...], tuple[str, ...]], np.ndarray] = {}
    best = -np.inf
    for space in ctx.spaces:
        locs = {l.id: l for l in space.partition.locations}
        gain: dict[str, np.ndarray] = {}
        for li, loc in enumerate(space.partition.locations):
            mask = space.labels == li
            pix = np.flatnonzero((mask & sub).ravel()) if (mask & sub).any() else np.flatnonzero(mask.ravel())
            poses[loc.objects] = pix
            heat = sum(ctx.heat[ctx.object_index(o)].ravel()[pix].astype(float) for o in loc.objects)
            gain[loc.id] = p.lam * heat - p.delta * len(loc.objects) - p.gamma
        goals = {l for _, l in space.task.placement}
        for order in itertools.permutations([l for l in space.task.locations if l in goals]):
            first = poses[locs[order[0]].objects]
            value = gain[order[0]] - cache.lengths(np.full(len(first), cache.start_key), first) / v
            for a, b in zip(order, order[1:]):
                ka, kb = locs[a].objects, locs[b].objects
                if (ka, kb) not in legs:
                    pa, pb = poses[ka], poses[kb]
                    legs[(ka, kb)] = cache.lengths(np.repeat(pa, len(pb)), np.tile(pb, len(pa))).reshape(
                        len(pa), len(pb)
                    )
                value = (value[:, None] - legs[(ka, kb)] / v).max(axis=0) + gain[b]
            best = max(best, float(value.max()))
    return best


QUICK = {"seeds": "0", "ref_seeds": "0", "ref_budget": 10.0, "grid": 0.3}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seeds", default="0-9")
    p.add_argument("--ref-seeds", default="0-2", help="scenes that also get the 60 s reference run")
    p.add_argument("--ref-budget", type=float, default=60.0)
    p.add_argument("--grid", type=float, default=0.15, help="oracle pose grid spacing, metres")


def run(args: argparse.Namespace) -> int:
    seeds, ref_seeds = span(args.seeds), set(span(args.ref_seeds))
    rows = []
    out = Table("seed", "obj cold ms", "obj warm ms", "plan s", "utility", "ref ratio", "oracle ratio")
    for seed in seeds:
        scene7 = generate_restaurant(seed, 7)
        row: dict[str, Any] = {"seed": seed, **bench_objective(scene7)}
        row["plan_s"], row["utility"], plan = plan_once(scene7, PLAN_TARGET_S)
        row["iterations"] = plan.statistics["iterations"]
        if seed in ref_seeds:
            _, row["ref_utility"], _ = plan_once(scene7, args.ref_budget)
            row["ref_ratio"] = row["utility"] / row["ref_utility"]
        scene5 = generate_restaurant(seed, 5)
        t0 = time.perf_counter()
        row["oracle_utility"] = oracle(scene5, args.grid)
        row["oracle_s"] = time.perf_counter() - t0
        row["utility5"] = plan_once(scene5, PLAN_TARGET_S)[1]
        row["oracle_ratio"] = row["utility5"] / row["oracle_utility"]
        rows.append(row)
        out.add(
            seed,
            round(1e3 * row["objective_cold_s"], 1),
            round(1e3 * row["objective_warm_s"], 1),
            row["plan_s"],
            round(row["utility"], 1),
            row.get("ref_ratio"),
            row["oracle_ratio"],
        )
    refs = [r["ref_ratio"] for r in rows if "ref_ratio" in r]
    summary = {
        "objective_cold_max_s": max(r["objective_cold_s"] for r in rows),
        "objective_warm_median_s": statistics.median(r["objective_warm_s"] for r in rows),
        "plan_max_s": max(r["plan_s"] for r in rows),
        "ref_ratio_min": min(refs) if refs else None,
        "ref_ratio_mean": statistics.mean(refs) if refs else None,
        "oracle_ratio_min": min(r["oracle_ratio"] for r in rows),
        "oracle_ratio_mean": statistics.mean(r["oracle_ratio"] for r in rows),
    }
    ok = {
        "objective": summary["objective_cold_max_s"] <= OBJECTIVE_TARGET_S,
        "plan_time": summary["plan_max_s"] <= PLAN_TARGET_S,
        "ref_ratio": refs != [] and summary["ref_ratio_min"] >= REF_RATIO,
        "oracle_ratio": summary["oracle_ratio_min"] >= ORACLE_RATIO,
    }
    print("summary:", ", ".join(f"{k} {v:.4g}" for k, v in summary.items() if v is not None))
    print("targets met:", ", ".join(f"{k} {'yes' if v else 'NO'}" for k, v in ok.items()))
    doc = {
        "benchmark": "ground",
        "backend": BACKEND,
        "grid_m": args.grid,
        "ref_budget_s": args.ref_budget,
        "targets": {
            "objective_s": OBJECTIVE_TARGET_S,
            "plan_s": PLAN_TARGET_S,
            "ref_ratio": REF_RATIO,
            "oracle_ratio": ORACLE_RATIO,
        },
        "met": ok,
        "summary": summary,
        "rows": rows,
    }
    write(args.out, doc)
    return 0
