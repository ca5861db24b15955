"""Compile (state space + all emitters) for 7 / 12 / 30 objects (issue 3): <= 1 / 3 / 10 s on
2 cores, peak memory <= 1 GB. Bigger scenes tile generated restaurants side by side (the
walls between tiles removed), so the density of tables, chairs and objects stays the
paper's. Each size runs in a fresh process, so its peak RSS is its own.

`python -m benchmarks compile [--seeds 0-2]`
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import resource
import statistics
import tempfile
import time
from typing import Any

from benchmarks.harness import span, table, write
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant

SIZES = {7: ((1, 1), 7, 1.0), 12: ((2, 1), 6, 3.0), 30: ((3, 2), 5, 10.0)}  # objects: (tiles, per tile, target s)
MEMORY_TARGET_MB = 1024


def tiled_scene(seed: int, tiles: tuple[int, int], per_tile: int) -> Scene:
    """`tiles` = (columns, rows) of generated restaurants merged into one scene."""
    docs = []
    for i in range(tiles[0] * tiles[1]):
        doc = generate_restaurant(seed * 100 + i, n_objects=per_tile).to_json()
        docs.append(doc)
    width = docs[0]["workspace"]["max"][0] - docs[0]["workspace"]["min"][0]
    depth = docs[0]["workspace"]["max"][1] - docs[0]["workspace"]["min"][1]
    if tiles == (1, 1):
        return Scene.from_json(docs[0])
    out = {**docs[0], "name": f"tiled-{tiles[0]}x{tiles[1]}-{seed}", "tables": [], "obstacles": [], "objects": []}
    x0, y0 = docs[0]["workspace"]["min"]
    out["workspace"] = {"min": [x0, y0], "max": [x0 + tiles[0] * width, y0 + tiles[1] * depth]}
    for i, doc in enumerate(docs):
        dx, dy = (i % tiles[0]) * width, (i // tiles[0]) * depth

        def shift(p: list[float], dx: float = dx, dy: float = dy) -> list[float]:
            return [p[0] + dx, p[1] + dy]

        for key in ("tables", "obstacles"):
            out[key] += [{**b, "id": f"r{i}-{b['id']}", "center": shift(b["center"])} for b in doc[key]]
        out["objects"] += [
            {**o, "id": f"r{i}-{o['id']}", "table": f"r{i}-{o['table']}", "position": shift(o["position"])}
            for o in doc["objects"]
        ]
    out["goal"] = {"collect": [o["id"] for o in out["objects"]]}
    return Scene.from_json(out)


def _run(size: int, seed: int, queue: Any) -> None:
    import logging

    logging.getLogger("s3o_compile").setLevel(logging.ERROR)  # infeasible-object warnings are expected here
    from s3o_compile.compiler import compile_scene, symbolic_tasks  # noqa: F401 - imports outside the timing
    from s3o_compile.statespace import optimise

    tiles, per_tile, _ = SIZES[size]
    scene = tiled_scene(seed, tiles, per_tile)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        spaces = optimise(scene)
        t1 = time.perf_counter()
        compile_scene(scene, tmp)  # the whole thing, state space included
        t2 = time.perf_counter()
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    queue.put(
        {
            "objects": len(scene.objects),
            "seed": seed,
            "scene": scene.name,
            "compile_s": t2 - t1,
            "state_space_s": t1 - t0,
            "candidates": spaces.candidates_total,
            "search": spaces.search,
            "peak_mb": peak_mb,
            "grid": list(spaces.frame.shape),
        }
    )


def measure(size: int, seed: int) -> dict[str, Any]:
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_run, args=(size, seed, queue))
    proc.start()
    result = queue.get()
    proc.join()
    return result


QUICK = {"seeds": "0"}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seeds", default="0-2", help="seeds, N, A-B or a list (default 0-2)")


def run(args: argparse.Namespace) -> int:
    rows = []
    ok = True
    for size, (_, _, target) in SIZES.items():
        runs = [measure(size, seed) for seed in span(args.seeds)]
        worst = max(r["compile_s"] for r in runs)
        row = {
            "objects": size,
            "target_s": target,
            "median_compile_s": statistics.median(r["compile_s"] for r in runs),
            "max_compile_s": worst,
            "max_peak_mb": max(r["peak_mb"] for r in runs),
            "runs": runs,
        }
        ok &= worst <= target and row["max_peak_mb"] <= MEMORY_TARGET_MB
        rows.append(row)
    table(
        ("objects", "grid", "cands", "search", "state s", "compile s", "target s", "peak MB"),
        (
            (
                r["objects"],
                "x".join(str(v) for v in r["runs"][0]["grid"]),
                max(x["candidates"] for x in r["runs"]),
                r["runs"][0]["search"],
                statistics.median(x["state_space_s"] for x in r["runs"]),
                r["max_compile_s"],
                r["target_s"],
                round(r["max_peak_mb"]),
            )
            for r in rows
        ),
    )
    print("all targets met" if ok else "TARGET MISSED")
    write(
        args.out, {"benchmark": "compile", "memory_target_mb": MEMORY_TARGET_MB, "sizes": rows, "all_targets_met": ok}
    )
    return 0 if ok else 1
