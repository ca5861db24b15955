"""Homes at scale (issue 14): generate and compile generated homes of 10 / 20 / 30 / 60 objects,
and the beam search's recall of the exact top-K on scenes small enough to enumerate.

Per size and seed: the generator in-process (best of 3; target 60 objects < 1 s), the whole
commands `s3o scene generate --kind home` and `s3o-compile` (wall time and the child's peak
RSS, from `os.wait4`), and an in-process compile in a fresh process (state space alone, then
the whole compile; its peak RSS). The issue's goal for 60 objects is compile <= 10 s and
<= 2 GB on 2 cores. Recall: optimise once exactly and once with the beam forced (`limit=0`),
geometric Fea^m, K = 5; the share of the exact top-K partitions the beam keeps.

`python -m benchmarks homes [--seeds 0-1] [--sizes 10,20,30,60] [--recall-seeds 0-9]`
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from benchmarks.harness import Table, span, table, timed, waited, write
from s3o_compile.bench.cpuclock import cpu_s
from s3o_compile.scene.home import generate_home

GENERATE_TARGET_S = 1.0  # 60 objects
COMPILE_TARGET_S = 10.0  # 60 objects (issue 14, item 2)
MEMORY_TARGET_MB = 2048
BIN = Path(sys.executable).parent


def _command(argv: list[str], timeout: float = 900.0) -> tuple[float, float, int]:
    """(wall s, peak RSS MB of the child, exit code) of one command."""
    wall, usage, code, _ = waited(argv, timeout)
    return wall, usage.ru_maxrss / 1024, code


def _in_process(path: str, queue: Any) -> None:
    import logging

    logging.getLogger("s3o_compile").setLevel(logging.ERROR)  # infeasible objects are reported, not timed
    from s3o_compile.compiler import compile_scene
    from s3o_compile.scene import load_scene
    from s3o_compile.statespace import optimise

    scene = load_scene(path)
    with tempfile.TemporaryDirectory() as tmp:
        t0, c0 = time.perf_counter(), cpu_s()
        spaces = optimise(scene)
        t1, c1 = time.perf_counter(), cpu_s()
        compile_scene(scene, tmp)
        t2, c2 = time.perf_counter(), cpu_s()
    queue.put(
        {
            "state_space_s": t1 - t0,
            "compile_s": t2 - t1,
            "state_space_cpu_s": c1 - c0,
            "compile_cpu_s": c2 - c1,
            "load_average": os.getloadavg()[0],
            "candidates": spaces.candidates_total,
            "search": spaces.search,
            "locations_k1": len(spaces.partitions[0].locations),
            "infeasible": len(spaces.infeasible_objects),
            "grid": list(spaces.frame.shape),
            "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        }
    )


def measure(objects: int, seed: int, tmp: Path, repeats: int = 3) -> dict[str, Any]:
    best = best_cpu = float("inf")
    for _ in range(repeats):  # wall and CPU time: on a shared machine the CPU time is the steadier figure
        wall, cpu, scene = timed(generate_home, seed, objects)
        best, best_cpu = min(best, wall), min(best_cpu, cpu)
    path = tmp / f"{scene.name}-{objects}.json"
    gen_s, _, code = _command(
        [
            str(BIN / "s3o"),
            "scene",
            "generate",
            "--kind",
            "home",
            "--seed",
            str(seed),
            "--objects",
            str(objects),
            "--out",
            str(path),
        ]
    )
    assert code == 0 and path.read_text() == scene.dumps()
    cmd_s, cmd_mb, code = _command([str(BIN / "s3o-compile"), str(path), "--out", str(tmp / f"out-{objects}-{seed}")])
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_in_process, args=(str(path), queue))
    proc.start()
    inner = queue.get()
    proc.join()
    return {
        "objects": objects,
        "seed": seed,
        "scene": scene.name,
        "tables": len(scene.tables),
        "walls": len(scene.mapped_obstacles),
        "clutter": len(scene.unmapped_obstacles),
        "workspace": list(scene.workspace.max),
        "generate_s": best,
        "generate_cpu_s": best_cpu,
        "generate_command_s": gen_s,
        "compile_command_s": cmd_s,
        "compile_command_exit": code,
        "compile_command_peak_mb": cmd_mb,
        **inner,
    }


def recall_rows(seeds: list[int]) -> list[dict[str, Any]]:
    import logging

    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.statespace import optimise

    logging.getLogger("s3o_compile").setLevel(logging.ERROR)
    rows = []
    makers = [("restaurant", None, lambda s: generate_restaurant(s))]
    makers += [("home", n, lambda s, n=n: generate_home(s, n, rooms=(2, 3))) for n in (10, 15, 20)]
    for kind, _n, make in makers:
        for seed in seeds:
            scene = make(seed)
            exact = optimise(scene, feasibility="geometric")
            if exact.search != "exact":
                rows.append({"kind": kind, "objects": len(scene.objects), "seed": seed, "exact": False})
                continue
            t0 = time.perf_counter()
            beam = optimise(scene, feasibility="geometric", limit=0)
            beam_s = time.perf_counter() - t0
            top, found = {p.groups for p in exact.partitions}, {p.groups for p in beam.partitions}
            rows.append(
                {
                    "kind": kind,
                    "objects": len(scene.objects),
                    "seed": seed,
                    "exact": True,
                    "exact_candidates": exact.candidates_total,
                    "beam_candidates": beam.candidates_total,
                    "recall": len(top & found) / len(top),
                    "best_score_gap": exact.partitions[0].score - beam.partitions[0].score,
                    "beam_optimise_s": beam_s,
                }
            )
    return rows


REPEATS = 3
QUICK = {"repeats": 1, "seeds": "0", "sizes": "10", "recall_seeds": "0"}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seeds", default="0-1", help="home seeds, N, A-B or a list")
    p.add_argument("--sizes", default="10,20,30,60", help="object counts")
    p.add_argument("--recall-seeds", default="0-9", help="seeds of the recall scenes; '' skips them")


def run(args: argparse.Namespace) -> int:
    sizes = span(args.sizes)
    runs = []
    cols = ("objects", "seed", "grid", "gen s", "gen cpu", "gen cmd s", "cands", "search", "locs", "infeas")
    out = Table(*cols, "state s", "compile s", "cpu s", "cmd s", "cmd MB", "peak MB", "load")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            for seed in span(args.seeds):
                r = measure(n, seed, Path(tmp), args.repeats)
                runs.append(r)
                out.add(
                    *(n, seed, "x".join(map(str, r["grid"])), r["generate_s"], r["generate_cpu_s"]),
                    *(r["generate_command_s"], r["candidates"], r["search"], r["locations_k1"], r["infeasible"]),
                    *(r["state_space_s"], r["compile_s"], r["compile_cpu_s"], r["compile_command_s"]),
                    *(round(r["compile_command_peak_mb"]), round(r["peak_mb"]), round(r["load_average"], 1)),
                )
    biggest = [r for r in runs if r["objects"] == max(sizes)]
    summary = {
        "max_generate_s_at_max_size": max(r["generate_s"] for r in biggest),
        "max_compile_s_at_max_size": max(r["compile_s"] for r in biggest),
        "max_compile_command_s_at_max_size": max(r["compile_command_s"] for r in biggest),
        "max_peak_mb": max(max(r["peak_mb"], r["compile_command_peak_mb"]) for r in runs),
    }
    summary["generate_ok"] = summary["max_generate_s_at_max_size"] < GENERATE_TARGET_S
    summary["compile_ok"] = (
        summary["max_compile_s_at_max_size"] <= COMPILE_TARGET_S and summary["max_peak_mb"] <= MEMORY_TARGET_MB
    )
    recall = recall_rows(span(args.recall_seeds)) if args.recall_seeds else []
    if recall:
        groups: dict[tuple[str, int], list[dict[str, Any]]] = {}
        for row in recall:
            groups.setdefault((row["kind"], row["objects"]), []).append(row)
        exact = {key: [r for r in rows if r["exact"]] for key, rows in sorted(groups.items())}
        table(
            ("kind", "objects", "scenes", "exact", "recall min", "recall mean", "max exact cands"),
            (
                (kind, n, len(groups[kind, n]), len(ex), min(r["recall"] for r in ex))
                + (statistics.mean(r["recall"] for r in ex), max(r["exact_candidates"] for r in ex))
                for (kind, n), ex in exact.items()
                if ex
            ),
        )
        exact_rows = [r for r in recall if r["exact"]]
        summary["recall_min"] = min((r["recall"] for r in exact_rows), default=None)
        summary["recall_scenes"] = len(exact_rows)
    print(
        f"generate at {max(sizes)} objects: {'ok' if summary['generate_ok'] else 'TARGET MISSED'}; compile: "
        f"{'ok' if summary['compile_ok'] else 'TARGET MISSED'}"
    )
    targets = {"generate_s_60": GENERATE_TARGET_S, "compile_s_60": COMPILE_TARGET_S, "memory_mb": MEMORY_TARGET_MB}
    doc = {"benchmark": "homes", "targets": targets, "runs": runs, "recall": recall, "summary": summary}
    write(args.out, doc)
    return 0
