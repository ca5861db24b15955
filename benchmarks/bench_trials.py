"""Monte-Carlo dataset trials for TIAGo by a real run on worker processes (issue 23: >= 500 trials/s on 2 cores).

Each row is one whole command in a fresh interpreter (`CHILD`, run in the source tree measured):
it imports s3o, then times one `s3o_exec.trials.pick_successes(scene, "cup", landings,
workers=W, paths=...)` call, which starts the worker processes, builds a world in each and
returns every verdict. Printed per row: the call's wall clock (worker start, world builds and
trials: what a dataset generation pays), the whole command's wall (interpreter start and imports
too), the CPU of the command and its workers, trials per wall second and per CPU second, and the
1-minute load before and after (the CPU is shared: a loaded machine gives fewer trials/s).

Modes, in front of a cup 0.1 m inside the edge of a 0.75 m table (`tests/trials_reference.bench_scene`):
- `grasp`: grasp pose only (`paths=False`, `MonteCarloFeasibility(paths=False)`: IK + collision),
  `N` landings clustered as a dataset's trials fall: N/16 cells uniform over 0.3-1.2 m before the
  cup, 16 landings each with 5 cm noise (N = 4,000: the set of the session-9 figure, 156/s);
- `pick`: full picks (`DartWorld.pick_trials`: IK, collision, RRT-Connect, re-check; what the
  datasets and truths use) on the same kind of landings.
`--before TREE` runs every row also on another source tree (e.g. a `git archive` of an older
commit), in turn with this one, for an A/B at the same load.

`python -m benchmarks trials [--grasp 4000] [--picks 400] [--workers 2] [--before TREE]`
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any

from benchmarks.harness import ROOT, Table, command, write

TARGET = 500.0  # trials per second on 2 cores (grasp-only and, as the issue reads, any Monte-Carlo trial)
CELL_LANDINGS = 16
NOISE_M = 0.05
QUICK = {"grasp": 160, "picks": 16, "workers": 2}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--grasp", type=int, default=4000, help="grasp-only landings (0: none)")
    p.add_argument("--picks", type=int, default=400, help="full-pick landings (0: none)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--before", type=Path, default=None, help="another source tree, run in turn with this one")


# The command of one row, run in the source tree measured (its cwd: that tree's s3o is imported).
CHILD = """
import json, sys, time
import numpy as np
from s3o_compile.scene import Scene
from s3o_exec.trials import landings, pick_successes

mode, n, workers = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
scene = Scene.from_json({
    "format": "s3o-scene/1", "name": "room", "workspace": {"min": [0.0, 0.0], "max": [6.0, 4.0]},
    "robot": {"start": [1.0, 2.0, 0.0], "model": "tiago"},
    "tables": [{"id": "t", "center": [4.5, 2.0], "size": [0.8, 1.2], "yaw": 0.0, "height": 0.75}],
    "objects": [{"id": "cup", "position": [4.2, 2.0]}], "params": {"nav_noise_sigma": 0.0},
})
rng = np.random.default_rng(0)
cells = max(1, n // %(per)d)
centres = np.stack([rng.uniform(3.0, 3.9, cells), rng.uniform(1.5, 2.5, cells)], axis=1)
points = landings(centres, %(per)d, %(noise)r, 0).reshape(-1, 2)[:n]
t0 = time.perf_counter()
ok = pick_successes(scene, "cup", points, workers=workers, paths=mode == "pick")
wall = time.perf_counter() - t0
print(json.dumps({"call_wall_s": wall, "trials": len(points), "ok": int(ok.sum())}))
""" % {"per": CELL_LANDINGS, "noise": NOISE_M}


def row(mode: str, n: int, workers: int, tree: Path) -> dict[str, Any]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    load0 = os.getloadavg()[0]
    wall, cpu, proc = command([sys.executable, "-c", CHILD, mode, str(n), str(workers)], cwd=tree, env=env)
    if proc.returncode != 0:
        raise RuntimeError(proc.stderr)
    got = json.loads(proc.stdout.strip().splitlines()[-1])
    return {
        "mode": "grasp pose only" if mode == "grasp" else "full pick",
        "tree": "this" if tree == ROOT else str(tree),
        "workers": workers,
        "trials": got["trials"],
        "ok": got["ok"],
        "call_wall_s": got["call_wall_s"],
        "command_wall_s": wall,
        "cpu_s": cpu,
        "per_wall_s": got["trials"] / got["call_wall_s"],
        "per_command_s": got["trials"] / wall,
        "per_cpu_s": got["trials"] / cpu,
        "load_before": round(load0, 2),
        "load_after": round(os.getloadavg()[0], 2),
    }


def run(args: argparse.Namespace) -> int:
    trees = [ROOT] + ([args.before.resolve()] if args.before else [])
    header = ["mode", "tree", "trials", "ok", "call wall s", "command wall s", "CPU s", "trials/s (call)"]
    t = Table(*header, "trials/s (command)", "trials per CPU s", "load", ">= 500/s")
    rows = []
    for mode, n in (("grasp", args.grasp), ("pick", args.picks)):
        for tree in trees if n > 0 else []:
            r = row(mode, n, args.workers, tree)
            rows.append(r)
            load = f"{r['load_before']}-{r['load_after']}"
            t.add(r["mode"], r["tree"], r["trials"], r["ok"], r["call_wall_s"], r["command_wall_s"], r["cpu_s"],
                  r["per_wall_s"], r["per_command_s"], r["per_cpu_s"], load, r["per_wall_s"] >= TARGET)  # fmt: skip
    write(args.out, {"rows": rows, "target_per_s": TARGET, "workers": args.workers})
    mine = [r for r in rows if r["tree"] == "this" and r["mode"] == "grasp pose only"]
    return 0 if mine and all(r["per_wall_s"] >= TARGET for r in mine) else 1
