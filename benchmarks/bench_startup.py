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

`python -m benchmarks startup [--repeats 5] [--seed 3] [--out benchmarks/results/startup.json]`
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json
from s3o_compile.scene.generator import generate_restaurant

DEFAULT_OUT = Path(__file__).parent / "results" / "startup.json"
BIN = Path(sys.executable).parent
OBJECTS = 12


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def wall(argv: list[str], repeats: int, cwd: Path) -> dict[str, Any]:
    """Median and spread of the wall time of `argv` as a fresh process, and its CPU time
    (user + system, its worker processes included: what the command costs on an idle
    machine, less its waiting); fails on a non-zero exit."""
    times, cpus = [], []
    for _ in range(repeats):
        c0, t0 = _children_cpu(), time.perf_counter()
        run = subprocess.run(argv, cwd=cwd, capture_output=True, text=True)
        times.append(time.perf_counter() - t0)
        cpus.append(_children_cpu() - c0)
        if run.returncode != 0:
            raise RuntimeError(f"{' '.join(argv)}: exit {run.returncode}: {run.stderr.strip()[-300:]}")
    return {
        "median_s": statistics.median(times),
        "min_s": min(times),
        "max_s": max(times),
        "runs": len(times),
        "median_cpu_s": statistics.median(cpus),
    }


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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks startup")
    parser.add_argument("--repeats", type=int, default=5, help="runs per command (median reported)")
    parser.add_argument("--seed", type=int, default=3, help="restaurant generator seed of the 12-object scene")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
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
        print(f"load average before: {os.getloadavg()[0]:.1f}")
        print(f"{'command':<40} {'median s':>9} {'min s':>7} {'max s':>7} {'CPU s':>7} {'target':>7}")
        for label, cmd, target in cases:
            res = wall(cmd, args.repeats, work)
            res.update(
                {"command": label, "target_s": target, "met": None if target is None else res["median_s"] <= target}
            )
            rows.append(res)
            mark = "" if target is None else f"{target:>7.1f}" + ("" if res["met"] else " MISSED")
            print(
                f"{label:<40} {res['median_s']:>9.3f} {res['min_s']:>7.3f} {res['max_s']:>7.3f} {res['median_cpu_s']:>7.3f} {mark}"
            )
        plan = json.loads((work / "plan.json").read_text())
        inproc = in_process(scene_path, work)
    for key, value in inproc.items():
        print(f"{'in-process ' + key:<40} {value:>9.3f}")
    print(f"s3o-ground --budget 5: {plan['statistics']['iterations']} iteration(s), timing {plan.get('timing')}")
    ok = all(r["met"] is not False for r in rows)
    report = {
        "benchmark": "startup",
        "machine": {"cpus": os.cpu_count(), "python": sys.version.split()[0], "platform": platform.platform()},
        "load_average": os.getloadavg()[0],
        "scene": {"generator_seed": args.seed, "objects": OBJECTS},
        "repeats": args.repeats,
        "commands": rows,
        "in_process": inproc,
        "ground_statistics": plan["statistics"],
        "ground_timing": plan.get("timing"),
        "all_targets_met": ok,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(args.out, dump_json(json.loads(json.dumps(report))))
    print(f"{'all targets met' if ok else 'TARGET MISSED'}; written {args.out}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
