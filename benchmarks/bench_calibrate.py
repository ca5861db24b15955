"""Reachability maps and Monte-Carlo truth for URDF robots (issue 23 part A), CPU time.

1. `s3o robot calibrate NAME --table-height H --workers 2` as a whole command into an empty
   cache (target <= 60 s per robot and height on 2 cores: CPU / 2 is what an idle 2-core
   machine takes, given the work splits over 13 bearings).
2. Monte-Carlo trials per second for TIAGo (target >= 500 on 2 cores): landings in front
   of a cup on a 0.75 m table, `DartWorld.pick_trials` (IK, collision, RRT-Connect path and
   re-check) and `trials.grasp_trials` (the grasp pose only), one process; 2 cores = 2x (an
   extrapolation: the real run on 2 worker processes is `python -m benchmarks trials`).
   Uniform landings (one per place), and clustered ones (50 cells x n/50 landings with 5 cm
   noise, as a dataset's or a heatmap's trials fall: the warm IK seeds of neighbours help).
3. `s3o compile examples/scenes/two-cups.json` for the built-in robot (its default, learned,
   and geometric) and with `robot.model` ur5-rmp110 and tiago on the shipped maps, with a
   cold and a warm robot cache (target: tiago warm <= 1.5x built-in; `--robots ''` skips 1).

`python -m benchmarks calibrate [--robots tiago,pr2,ur5-rmp110] [--heights 0.75] [--trials 200] [--repeats 3]`
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path
from typing import Any

from benchmarks.harness import ROOT, command, table, timed, write

CALIBRATE_TARGET_S = 60.0
TRIALS_TARGET = 500.0
COMPILE_RATIO = 1.5
REPEATS = 3
CELLS = 50  # heatmap cells of the clustered Monte-Carlo mode
NOISE_M = 0.05  # their landings' noise (m)
QUICK = {"robots": "ur5-rmp110", "heights": "0.75", "trials": 40, "repeats": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robots", default="tiago,pr2,ur5-rmp110")
    p.add_argument("--heights", default="0.75")
    p.add_argument("--trials", type=int, default=200, help="Monte-Carlo landings per mode")


def calibrate_row(robot: str, height: float) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "S3O_CACHE": cache}
        argv = [sys.executable, "-m", "s3o_exec.cli", "robot", "calibrate", robot, "--table-height", str(height)]
        wall, cpu, proc = command([*argv, "--workers", "2", "--force"], cwd=ROOT, env=env)
    if proc.returncode != 0:
        raise RuntimeError(proc.stderr)
    return {"robot": robot, "table_height": height, "wall_s": wall, "cpu_s": cpu, "line": proc.stdout.strip()}


def trials_rows(n: int) -> list[dict[str, Any]]:
    import numpy as np

    import s3o_exec.calibrate  # noqa: F401  (grasp_trials imports it on first use: ~0.7 s, not a trial's cost)
    from s3o_compile.scene import Scene
    from s3o_exec.dart_world import DartWorld
    from s3o_exec.trials import grasp_trials, landings

    scene = Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "room",
            "workspace": {"min": [0.0, 0.0], "max": [6.0, 4.0]},
            "robot": {"start": [1.0, 2.0, 0.0], "model": "tiago"},
            "tables": [{"id": "t", "center": [4.5, 2.0], "size": [0.8, 1.2], "yaw": 0.0, "height": 0.75}],
            "objects": [{"id": "cup", "position": [4.2, 2.0]}],
            "params": {"nav_noise_sigma": 0.0},
        }
    )
    rng = np.random.default_rng(0)
    pts = np.stack([rng.uniform(3.0, 3.9, n), rng.uniform(1.5, 2.5, n)], axis=1)  # cup at (4.2, 2), edge x = 4.1
    cells = np.stack([rng.uniform(3.0, 3.9, CELLS), rng.uniform(1.5, 2.5, CELLS)], axis=1)
    clustered = landings(cells, max(1, n // CELLS), NOISE_M, 0).reshape(-1, 2)  # as a dataset's trials fall
    rows = []
    for mode, kind, points in (
        ("pick (IK + path)", "pick", pts),
        ("grasp pose only", "grasp", pts),
        (
            f"grasp pose only, {CELLS} cells x {len(clustered) // CELLS} landings (sigma {NOISE_M} m)",
            "grasp",
            clustered,
        ),
    ):
        world = DartWorld(scene)  # fresh: no warm IK seeds from another mode
        fn = world.pick_trials if kind == "pick" else (lambda o, p, w=world: grasp_trials(w, o, p))
        wall, cpu, ok = timed(fn, "cup", points)
        rate = len(points) / cpu
        rows.append(
            {
                "mode": mode,
                "trials": len(points),
                "ok": int(ok.sum()),
                "cpu_s": cpu,
                "per_core": rate,
                "two_cores": 2 * rate,
            }
        )
    return rows


def compile_rows(repeats: int) -> list[dict[str, Any]]:
    """Whole `s3o compile` commands, median of `repeats`: the built-in robot (learned, geometric)
    and URDF robots on their shipped maps, each with a cold robot cache (a fresh `$S3O_CACHE`
    per run: the footprint's meshes and the reach envelopes computed) and a warm one (the
    cache `s3o_compile.robot.derived` wrote on an earlier load: the steady state)."""
    scene = json.loads((ROOT / "examples/scenes/two-cups.json").read_text())
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        cases: list[tuple[str, Path, list[str], str | None]] = [
            ("built-in (learned)", ROOT / "examples/scenes/two-cups.json", [], "warm"),
            ("built-in (geometric)", ROOT / "examples/scenes/two-cups.json", ["--feasibility", "geometric"], "warm"),
        ]
        for robot in ("ur5-rmp110", "tiago"):  # the target row last: TIAGo, warm
            doc = dict(scene, robot={k: v for k, v in scene["robot"].items() if k not in ("radius", "reach")})
            doc["robot"]["model"] = robot
            path = Path(tmp) / f"two-cups-{robot}.json"
            path.write_text(json.dumps(doc))
            cases += [(f"{robot} (shipped map, cold cache)", path, [], "cold")]
            cases += [(f"{robot} (shipped map, warm cache)", path, [], "warm")]
        warm = Path(tmp) / "warm-cache"
        for c, (name, scene_path, extra, cache) in enumerate(cases):
            cpus, walls = [], []
            for k in range(repeats + (cache == "warm")):  # a warm case's first run fills the cache, untimed
                folder = warm if cache == "warm" else Path(tmp) / f"cold-{c}-{k}"
                env = {**os.environ, "S3O_CACHE": str(folder)}
                argv = [sys.executable, "-m", "s3o_exec.cli", "compile", str(scene_path), "--out", f"{tmp}/o{c}-{k}"]
                wall, cpu, proc = command([*argv, *extra], cwd=ROOT, env=env)
                if proc.returncode != 0:
                    raise RuntimeError(proc.stderr)
                if cache == "warm" and k == 0:
                    continue
                cpus.append(cpu)
                walls.append(wall)
            rows.append(
                {
                    "case": name,
                    "cpu_s": statistics.median(cpus),
                    "wall_s": statistics.median(walls),
                    "cpu_runs": cpus,
                    "load_1min": round(os.getloadavg()[0], 2),
                }
            )
    return rows


def run(args: argparse.Namespace) -> int:
    robots = [r for r in args.robots.split(",") if r]
    heights = [float(h) for h in args.heights.split(",") if h]
    cal = [calibrate_row(r, h) for r in robots for h in heights]
    table(
        ["robot", "table m", "CPU s", "CPU/2 s", "wall s (loaded)", "<= 60 s"],
        [
            (
                c["robot"],
                c["table_height"],
                c["cpu_s"],
                c["cpu_s"] / 2,
                c["wall_s"],
                c["cpu_s"] / 2 <= CALIBRATE_TARGET_S,
            )
            for c in cal
        ],
    )
    mc = trials_rows(args.trials)
    table(
        ["TIAGo trials", "n", "ok", "CPU s", "trials/s/core", "trials/s on 2 cores", ">= 500"],
        [
            (
                m["mode"],
                m["trials"],
                m["ok"],
                m["cpu_s"],
                m["per_core"],
                m["two_cores"],
                m["two_cores"] >= TRIALS_TARGET,
            )
            for m in mc
        ],
    )
    comp = compile_rows(args.repeats)
    base = next(c["cpu_s"] for c in comp if c["case"] == "built-in (learned)")
    table(
        ["compile two-cups", "CPU s (median)", "wall s", "x built-in (CPU)", "load"],
        [(c["case"], c["cpu_s"], c["wall_s"], c["cpu_s"] / base, c["load_1min"]) for c in comp],
    )
    write(args.out, {"calibrate": cal, "trials": mc, "compile": comp})
    met = all(c["cpu_s"] / 2 <= CALIBRATE_TARGET_S for c in cal) and comp[-1]["cpu_s"] <= COMPILE_RATIO * base
    return 0 if met and mc[-1]["two_cores"] >= TRIALS_TARGET else 1
