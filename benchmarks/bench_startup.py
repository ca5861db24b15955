"""Whole commands as a user runs them from a shell (issue 15 item 3, issue 13 item 5): each
command is a fresh process (`subprocess`, wall clock from spawn to exit, median of `--repeats`),
next to the same work measured in-process (imports already paid).

* `s3o --help`, `s3o solve --help`: target <= 0.3 s; the other commands' `--help` for reference;
* `s3o-compile` of a generated 12-object restaurant, learned (default) and geometric
  feasibility: target <= 2.5 s for the default;
* `s3o-ground --budget 5` on that compiled scene: target <= 6 s (the budget is wall clock for
  the whole command);
* the interpreter floor (`python -c pass`). `s3o solve` against the raw solvers is
  `benchmarks/bench_solve.py`.

`python -m benchmarks startup [--repeats 5] [--seed 3]`
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from benchmarks.harness import Table, command, spread, table, write
from s3o_compile.scene.generator import generate_restaurant

BIN = Path(sys.executable).parent
OBJECTS = 12


def wall(argv: list[str], repeats: int, cwd: Path) -> dict[str, Any]:
    """Median and spread of the wall time of `argv` as a fresh process, and its CPU time
    (`harness.command`); fails on a non-zero exit."""
    runs = []
    for _ in range(repeats):
        wall_s, cpu, run = command(argv, cwd)
        if run.returncode != 0:
            raise RuntimeError(f"{' '.join(argv)}: exit {run.returncode}: {run.stderr.strip()[-300:]}")
        runs.append((wall_s, cpu))
    return spread(runs)


def in_process(scene_path: Path, work: Path) -> dict[str, float]:
    """The same compile and ground work in this process, after one warm-up (imports paid)."""
    from s3o_compile.compiler import compile_scene
    from s3o_compile.scene import load_scene

    scene = load_scene(scene_path)
    out: dict[str, float] = {}
    for model in ("learned", "geometric"):
        compile_scene(scene, work / f"warm-{model}", feasibility=model, force=True)
        t0 = time.perf_counter()
        compile_scene(scene, work / f"warm-{model}", feasibility=model, force=True)
        out[f"compile_{model}_s"] = time.perf_counter() - t0
    return out


REPEATS = 5
QUICK = {"repeats": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seed", type=int, default=3, help="restaurant generator seed of the 12-object scene")


def run(args: argparse.Namespace) -> int:
    s3o, compile_, ground, exec_ = (str(BIN / n) for n in ("s3o", "s3o-compile", "s3o-ground", "s3o-exec"))
    with tempfile.TemporaryDirectory(prefix="s3o-startup-") as tmp:
        work = Path(tmp)
        scene = generate_restaurant(args.seed, n_objects=(OBJECTS, OBJECTS))
        scene_path = work / "scene.json"
        scene_path.write_text(scene.dumps())
        subprocess.run([compile_, str(scene_path), "--out", str(work / "dom")], check=True, capture_output=True)
        folder = work / "dom" / scene.name
        cases: list[tuple[str, list[str], float | None]] = [
            ("s3o --help", [s3o, "--help"], 0.3),
            ("s3o solve --help", [s3o, "solve", "--help"], 0.3),
            ("s3o-compile --help", [compile_, "--help"], None),
            ("s3o-ground --help", [ground, "--help"], None),
            ("s3o-exec --help", [exec_, "--help"], None),
            (
                f"s3o-compile ({OBJECTS} objects, learned)",
                [compile_, str(scene_path), "--out", str(work / "c"), "--force"],
                2.5,
            ),
            (
                f"s3o-compile ({OBJECTS} objects, geometric)",
                [compile_, str(scene_path), "--out", str(work / "g"), "--force", "--feasibility", "geometric"],
                None,
            ),
            (
                f"s3o-ground --budget 5 ({OBJECTS} objects)",
                [ground, str(folder), "--method", "s3o-grop*", "--budget", "5", "--out", str(work / "plan.json")],
                6.0,
            ),
            ("python -c pass (interpreter floor)", [sys.executable, "-c", "pass"], None),
        ]
        rows = []
        load = os.getloadavg()[0]
        out = Table("command", "median s", "min s", "max s", "CPU s", "target s", "met")
        for label, cmd, target in cases:
            res = wall(cmd, args.repeats, work)
            res.update(
                {"command": label, "target_s": target, "met": None if target is None else res["median_s"] <= target}
            )
            rows.append(res)
            out.add(label, res["median_s"], res["min_s"], res["max_s"], res["cpu_median_s"], target, res["met"])
        plan = json.loads((work / "plan.json").read_text())
        inproc = in_process(scene_path, work)
    table(("in-process", "s"), inproc.items())
    print(f"s3o-ground --budget 5: {plan['statistics']['iterations']} iteration(s), timing {plan.get('timing')}")
    ok = all(r["met"] is not False for r in rows)
    report = {
        "benchmark": "startup",
        "load_1min_at_start": round(load, 2),
        "scene": {"generator_seed": args.seed, "objects": OBJECTS},
        "repeats": args.repeats,
        "commands": rows,
        "in_process": inproc,
        "ground_statistics": plan["statistics"],
        "ground_timing": plan.get("timing"),
        "all_targets_met": ok,
    }
    print("all targets met" if ok else "TARGET MISSED")
    write(args.out, report)
    return 0 if ok else 1
