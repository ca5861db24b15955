"""What proving a compiled folder intact costs, and what reading the compiler's rasters saves.

Per scene (the committed example scenes and generated restaurants of 7/12/30 objects,
learned Fea^m), in-process, median of `--repeats`:

- `files`: the manifest's file table (sha256 + size of every file) and `rasters.npz`
  (encode), i.e. what the compiler now does in addition; `rasters_kb` its size;
- `verify`: `load_task_dir` of every partition (hash checks included), what `s3o solve` adds;
- `load`: `GroundingContext.load` (scene, rasters, every partition, all verified);
- `recompute`: what `load` used to do instead of reading `rasters.npz`: the learned
  heatmaps and the Voronoi labels, recomputed from `scene.json`.

`python -m benchmarks compiled [--repeats 3] [--out benchmarks/results/compiled.json]`
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.compiler import compile_scene
from s3o_compile.emit.manifest import partition_dirs, read_manifest, record_tree
from s3o_compile.emit.rasters import FILE as RASTERS
from s3o_compile.emit.rasters import encode
from s3o_compile.feasibility import check_heatmaps, get_feasibility
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json, load_scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace.voronoi import voronoi_labels
from s3o_ground.context import GroundingContext

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = Path(__file__).parent / "results" / "compiled.json"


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
            ctx.frame, np.array([ctx.scene.object(s).position for s in sites]), ctx.scene.robot.reach, ctx.free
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks compiled", description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        scenes = [load_scene(p) for p in sorted((ROOT / "examples" / "scenes").glob("*.json"))]
        scenes += [
            generate_restaurant(seed, (n, n), name=f"restaurant-{n}-objects") for seed, n in ((1, 7), (2, 12), (3, 30))
        ]
        for scene in scenes:
            rows.append(measure(compile_scene(scene, Path(tmp)), args.repeats))
    cols = ["scene", "objects", "partitions", "files", "rasters_kb", "files_s", "verify_s", "load_s", "recompute_s"]
    print(" | ".join(cols))
    for r in rows:
        print(" | ".join(str(r[c]) for c in cols))
    doc = {
        "benchmark": "compiled",
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(), "platform": platform.platform()},
        "repeats": args.repeats,
        "rows": rows,
    }
    write_text_atomic(args.out, dump_json(doc))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
