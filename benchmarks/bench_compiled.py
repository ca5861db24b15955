"""What proving a compiled folder intact costs, and what reading the compiler's rasters saves.

Per scene (the committed example scenes and generated restaurants of 7/12/30 objects,
learned Fea^m), in-process, median of `--repeats`:

- `files`: the manifest's file table (sha256 + size of every file) and `rasters.npz`
  (encode), i.e. what the compiler now does in addition; `rasters_kb` its size;
- `verify`: `load_task_dir` of every partition (hash checks included), what `s3o solve` adds;
- `load`: `GroundingContext.load` (scene, rasters, every partition, all verified);
- `recompute`: what `load` used to do instead of reading `rasters.npz`: the learned
  heatmaps and the Voronoi labels, recomputed from `scene.json`.

`python -m benchmarks compiled [--repeats 3] [--generated 7,12,30]`
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.harness import ROOT, span, table, write
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.compiler import compile_scene
from s3o_compile.emit.manifest import partition_dirs, read_manifest, record_tree
from s3o_compile.emit.rasters import FILE as RASTERS
from s3o_compile.emit.rasters import encode
from s3o_compile.feasibility import check_heatmaps, get_feasibility
from s3o_compile.scene import load_scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace.sites import site_position
from s3o_compile.statespace.voronoi import voronoi_labels
from s3o_ground.context import GroundingContext


def _median(fn: Callable[[], Any], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def measure(folder: Path, repeats: int) -> dict[str, Any]:
    manifest = read_manifest(folder)
    dirs = partition_dirs(folder, manifest)
    ctx = GroundingContext.load(folder)

    def recompute() -> None:
        model = get_feasibility("learned")
        check_heatmaps(model.heatmaps(ctx.scene, ctx.frame), ctx.scene, ctx.frame, "learned")
        sites = ctx.spaces[0].partition.sites
        voronoi_labels(
            ctx.frame, np.array([site_position(ctx.scene, s) for s in sites]), ctx.scene.robot.reach, ctx.free
        )

    cells = np.full(ctx.frame.shape, -1, dtype=np.int16)  # the encode cost is dominated by the heatmaps
    return {
        "scene": ctx.scene.name,
        "objects": len(ctx.scene.objects),
        "partitions": len(dirs),
        "files": len(manifest["files"]),
        "rasters_kb": round((folder / RASTERS).stat().st_size / 1024, 1),
        "files_s": round(_median(lambda: (record_tree(folder), encode(ctx.heat, cells)), repeats), 4),
        "verify_s": round(_median(lambda: [load_task_dir(folder / d) for d in dirs], repeats), 4),
        "load_s": round(_median(lambda: GroundingContext.load(folder), repeats), 4),
        "recompute_s": round(_median(recompute, repeats), 4),
    }


REPEATS = 3
QUICK = {"repeats": 1, "generated": "7"}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--generated", default="7,12,30", help="object counts of generated restaurants (default 7,12,30)")


def run(args: argparse.Namespace) -> int:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        scenes = [load_scene(p) for p in sorted((ROOT / "examples" / "scenes").glob("*.json"))]
        scenes += [
            generate_restaurant(seed, (n, n), name=f"restaurant-{n}-objects")
            for seed, n in enumerate(span(args.generated), 1)
        ]
        for scene in scenes:
            rows.append(measure(compile_scene(scene, Path(tmp)), args.repeats))
    cols = ["scene", "objects", "partitions", "files", "rasters_kb", "files_s", "verify_s", "load_s", "recompute_s"]
    table(cols, ([r[c] for c in cols] for r in rows))
    write(args.out, {"benchmark": "compiled", "repeats": args.repeats, "rows": rows})
    return 0
