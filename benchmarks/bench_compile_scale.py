"""Compile scaling (issue 26 item 3): the whole `s3o-compile SCENE --out TMP` of grid scenes
of 150 / 250 / 500 / 1000 objects, as one fresh process per size.

The scenes are a grid of 1.6 x 0.9 m tables (3 m apart in x, 2.5 m in y), 8 objects on each,
placed uniformly on the top from one seeded generator (the layout H8 and H14 measured with);
no obstacles. Per size: wall time, the child's CPU (user + sys) and peak RSS (`os.wait4`),
and the locations of the best partition (k1). Target: 500 objects <= 15 s CPU on 2 cores.
The scaling: the least-squares exponent p of CPU s ~ objects^p over the sizes >= 150, and the
local exponent between neighbouring sizes. Also plots CPU s and peak RSS against objects,
log-log, with the target, the fit and the measurement before the issue 26 rewrite (`BEFORE`;
`--out` with .png).

`python -m benchmarks compile_scale [--sizes 150,250,500,1000] [--seed 0] [--before TREE]`
(`--before`: a source tree of an older commit, compiled in turn with this one at every size,
so the comparison sees the same load.)
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.harness import Table, span, waited, write
from s3o_compile.scene import dump_json

TARGET_OBJECTS = 500
TARGET_CPU_S = 15.0
PER_TABLE = 8
BIN = Path(sys.executable).parent
# the same benchmark at 1abf2cf, before the rewrite (2 cores, load ~4): objects -> (CPU s, peak MB)
BEFORE = {150: (3.80, 379.0), 250: (7.98, 750.0), 500: (31.47, 2195.0)}
# ... and 1abf2cf's 500-object compile rerun beside the 2026-12-24 11:00 run, load ~25: (CPU s, peak MB)
BEFORE_LOADED = {500: (45.33, 2146.0)}
# the end of session 8 (12fad8e), measured idle (load 0.6): objects -> (CPU s, peak MB, wall s)
SESSION8_IDLE = {150: (3.5, 229.0, 3.1), 250: (5.9, 416.0, 5.3), 500: (16.4, 1124.0, 15.6)}


def grid_scene(objects: int, seed: int = 0) -> dict[str, Any]:
    """An s3o-scene/1 document: ceil(n / 8) tables in a near-square grid, 8 objects per table."""
    rng = np.random.default_rng(seed)
    count = -(-objects // PER_TABLE)
    cols = math.ceil(math.sqrt(count))
    rows = -(-count // cols)
    tables = []
    for t in range(count):
        r, c = divmod(t, cols)
        center = [2.0 + c * 3.0, 2.0 + r * 2.5]
        tables.append({"id": f"t{t}", "center": center, "size": [1.6, 0.9], "yaw": 0.0, "height": 0.75})
    objs = []
    for i in range(objects):
        table = tables[i // PER_TABLE]
        cx, cy = table["center"]
        x, y = cx - 0.7 + 1.4 * rng.random(), cy - 0.35 + 0.7 * rng.random()
        objs.append({"id": f"o{i}", "position": [round(x, 3), round(y, 3)], "table": table["id"]})
    return {
        "format": "s3o-scene/1",
        "name": f"bench-grid-{objects}",
        "workspace": {"min": [0, 0], "max": [cols * 3.0 + 1.0, rows * 2.5 + 1.5]},
        "robot": {"start": [0.5, 0.5, 0.0]},
        "tables": tables,
        "obstacles": [],
        "objects": objs,
    }


def compile_command(scene: Path, out: Path, timeout: float, tree: Path | None = None) -> dict[str, Any]:
    """Wall s, CPU s (user + sys) and peak RSS MB of the child, and its exit code; `tree`: run
    the compiler of that source tree instead (its s3o_compile first on the path)."""
    argv = [str(BIN / "s3o-compile"), str(scene), "--out", str(out)]
    if tree is not None:
        main = (
            f"import sys; sys.path.insert(0, {str(tree)!r}); from s3o_compile.cli.compile import main; sys.exit(main())"
        )
        argv = [sys.executable, "-c", main, str(scene), "--out", str(out)]
    wall, usage, code, err = waited(argv, timeout)
    if code:
        print(err[-1000:], file=sys.stderr)
    return {
        "wall_s": wall,
        "cpu_s": usage.ru_utime + usage.ru_stime,
        "user_s": usage.ru_utime,
        "sys_s": usage.ru_stime,
        "peak_mb": usage.ru_maxrss / 1024,
        "exit": code,
        "load_1min": round(os.getloadavg()[0], 2),
    }


def exponents(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """The fitted exponent of CPU s ~ objects^p (sizes >= 150, least squares in log-log) and
    the local exponent between neighbouring sizes."""
    ok = sorted((r["objects"], r["cpu_s"]) for r in rows if r["exit"] == 0 and r["objects"] >= 150)
    out: dict[str, Any] = {
        "local": {f"{a}-{b}": round(math.log(tb / ta) / math.log(b / a), 2) for (a, ta), (b, tb) in zip(ok, ok[1:])}
    }
    if len(ok) >= 2:
        slope, _ = np.polyfit(np.log([n for n, _ in ok]), np.log([t for _, t in ok]), 1)
        out["fitted"] = round(float(slope), 2)
    return out


def figure(
    rows: list[dict[str, Any]],
    path: Path,
    fit: dict[str, Any],
    paired: list[dict[str, Any]] | None = None,
    before_label: str = "--before tree",
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, mem) = plt.subplots(1, 2, figsize=(10.0, 4.2))
    n = [r["objects"] for r in rows]
    loads = [r["load_1min"] for r in rows]
    now = f"now, load {min(loads):.0f}-{max(loads):.0f}" if loads else "now"
    ax.plot(n, [r["cpu_s"] for r in rows], "o-", label=f"{now}: CPU (user + sys)")
    ax.plot(n, [r["wall_s"] for r in rows], ".:", color="tab:blue", alpha=0.6, label=f"{now}: wall")
    ax.plot(
        list(BEFORE), [c for c, _ in BEFORE.values()], "s--", color="tab:gray", label="before (1abf2cf), load ~4: CPU"
    )
    ax.plot(
        list(SESSION8_IDLE),
        [c for c, _, _ in SESSION8_IDLE.values()],
        "^--",
        color="tab:orange",
        label="session 8 end (12fad8e), idle: CPU",
    )
    if paired:
        ax.plot(
            [r["objects"] for r in paired],
            [r["cpu_s"] for r in paired],
            "v:",
            color="tab:green",
            label=f"{before_label}, in turn with now (same load): CPU",
        )
    if "fitted" in fit:
        ax.plot([], [], " ", label=f"fitted (>= 150 objects): CPU ~ objects^{fit['fitted']:.2f}")
    ax.axhline(TARGET_CPU_S, color="tab:red", ls="--", label=f"target: {TARGET_OBJECTS} objects <= {TARGET_CPU_S:g} s")
    ax.axvline(TARGET_OBJECTS, color="tab:red", ls=":", alpha=0.5)
    mem.plot(n, [r["peak_mb"] for r in rows], "o-", label="now")
    mem.plot(list(BEFORE), [m for _, m in BEFORE.values()], "s--", color="tab:gray", label="before (1abf2cf)")
    mem.plot(
        list(SESSION8_IDLE), [m for _, m, _ in SESSION8_IDLE.values()], "^--", color="tab:orange", label="session 8 end"
    )
    if paired:
        peaks = [r["peak_mb"] for r in paired]
        mem.plot([r["objects"] for r in paired], peaks, "v:", color="tab:green", label=before_label)
    from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter

    ticks = sorted(set(n) | set(BEFORE))
    for a in (ax, mem):
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_xticks(ticks)
        a.xaxis.set_major_formatter(ScalarFormatter())
        a.xaxis.set_minor_formatter(NullFormatter())
        a.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        a.yaxis.set_major_formatter(ScalarFormatter())
        a.yaxis.set_minor_formatter(NullFormatter())
        a.set_xlabel("objects (grid of 1.6 x 0.9 m tables, 8 per table)")
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    ax.set_ylabel("seconds")
    mem.set_ylabel("peak RSS (MB)")
    ax.set_title(f"Whole s3o-compile per scene size ({os.cpu_count()} cores)", fontsize=9)
    mem.set_title("Peak memory of the compile", fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    print(f"wrote {path}")


QUICK = {"sizes": "30,60"}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sizes", default="150,250,500,1000", help="object counts (default 150,250,500,1000)")
    p.add_argument("--seed", type=int, default=0, help="seed of the object positions (default 0)")
    p.add_argument("--timeout", type=float, default=1800.0, help="wall s per compile before it is killed")
    p.add_argument(
        "--before",
        type=Path,
        default=None,
        metavar="TREE",
        help="also compile each size with the source tree TREE (e.g. `git archive` of an older commit), "
        "in turn with this one, so both see the same load",
    )
    p.add_argument("--before-label", default="--before tree", help="the --before tree's name in the figure")


def run(args: argparse.Namespace) -> int:
    rows: list[dict[str, Any]] = []
    paired: list[dict[str, Any]] = []
    out = Table("objects", "tables", "locations (k1)", "wall s", "CPU s", "peak MB", "exit", "load")
    with tempfile.TemporaryDirectory() as name:
        tmp = Path(name)
        for n in span(args.sizes):
            doc = grid_scene(n, args.seed)
            scene = tmp / f"{doc['name']}.json"
            scene.write_text(dump_json(doc))
            if args.before is not None:
                old = compile_command(scene, tmp / f"before-{n}", args.timeout, args.before)
                paired.append({"objects": n, **old})
            r = {"objects": n, "tables": len(doc["tables"]), **compile_command(scene, tmp / f"out-{n}", args.timeout)}
            k1 = tmp / f"out-{n}" / doc["name"] / "k1" / "partition.json"  # OUT/<scene name>/
            r["locations_k1"] = len(json.loads(k1.read_text())["locations"]) if r["exit"] == 0 else None
            rows.append(r)
            out.add(
                n,
                r["tables"],
                r["locations_k1"],
                r["wall_s"],
                r["cpu_s"],
                round(r["peak_mb"]),
                r["exit"],
                r["load_1min"],
            )
    at_target = [r for r in rows if r["objects"] == TARGET_OBJECTS]
    summary: dict[str, Any] = {"all_exit_0": all(r["exit"] == 0 for r in rows)}
    if at_target:
        summary["cpu_s_at_500"] = at_target[0]["cpu_s"]
        summary["target_ok"] = at_target[0]["cpu_s"] <= TARGET_CPU_S and at_target[0]["exit"] == 0
        print(f"500 objects: {at_target[0]['cpu_s']:.1f} s CPU: {'ok' if summary['target_ok'] else 'TARGET MISSED'}")
    summary["exponent"] = exponents(rows)
    print(f"CPU ~ objects^p: {summary['exponent']}")
    for old in paired:
        new = next(r for r in rows if r["objects"] == old["objects"])
        print(
            f"{old['objects']} objects, {args.before} then this tree: CPU {old['cpu_s']:.2f} -> {new['cpu_s']:.2f} s, "
            f"wall {old['wall_s']:.2f} -> {new['wall_s']:.2f} s (load {old['load_1min']:.1f} / {new['load_1min']:.1f})"
        )
    doc = {
        "before": {str(k): {"cpu_s": c, "peak_mb": m} for k, (c, m) in BEFORE.items()},
        "before_loaded": {str(k): {"cpu_s": c, "peak_mb": m} for k, (c, m) in BEFORE_LOADED.items()},
        "benchmark": "compile_scale",
        "command": "s3o-compile SCENE --out TMP",
        "seed": args.seed,
        "targets": {"objects": TARGET_OBJECTS, "cpu_s": TARGET_CPU_S},
        "runs": rows,
        "before_tree": {"tree": str(args.before), "label": args.before_label, "runs": paired} if paired else None,
        "session8_idle": {str(k): {"cpu_s": c, "peak_mb": m, "wall_s": w} for k, (c, m, w) in SESSION8_IDLE.items()},
        "summary": summary,
    }
    write(args.out, doc)
    figure(rows, args.out.with_suffix(".png"), summary["exponent"], paired, args.before_label)
    return 0 if summary["all_exit_0"] else 1
