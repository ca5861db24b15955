"""Compile (state space + all emitters) for 7 / 12 / 30 objects (issue 3): <= 1 / 3 / 10 s on
2 cores, peak memory <= 1 GB. Bigger scenes tile generated restaurants side by side (the
walls between tiles removed), so the density of tables, chairs and objects stays the
paper's. Each size runs in a fresh process, so its peak RSS is its own.

`python -m benchmarks compile [--seeds 0-2] [--out benchmarks/results/compile.json]`
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import platform
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import Scene, dump_json
from s3o_compile.scene.generator import generate_restaurant

DEFAULT_OUT = Path(__file__).parent / "results" / "compile.json"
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks compile")
    parser.add_argument("--seeds", default="0-2", help="seed range LO-HI (inclusive)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    lo, hi = (int(v) for v in args.seeds.split("-"))
    rows = []
    print(
        f"{'objects':>7} {'grid':>9} {'cands':>6} {'search':>6} {'state s':>8} {'compile s':>9} {'target':>6} {'peak MB':>8}"
    )
    ok = True
    for size, (_, _, target) in SIZES.items():
        runs = [measure(size, seed) for seed in range(lo, hi + 1)]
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
        grid = "x".join(str(v) for v in runs[0]["grid"])
        print(
            f"{size:>7} {grid:>9} {max(r['candidates'] for r in runs):>6} {runs[0]['search']:>6} "
            f"{statistics.median(r['state_space_s'] for r in runs):>8.3f} {worst:>9.3f} {target:>6.1f} {row['max_peak_mb']:>8.0f}"
        )
    report = {
        "benchmark": "compile",
        "machine": {"cpus": os.cpu_count(), "python": sys.version.split()[0], "platform": platform.platform()},
        "memory_target_mb": MEMORY_TARGET_MB,
        "sizes": rows,
        "all_targets_met": ok,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(args.out, dump_json(json.loads(json.dumps(report))))
    print(f"{'all targets met' if ok else 'TARGET MISSED'}; written {args.out}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
