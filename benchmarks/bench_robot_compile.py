"""Compile with a URDF robot vs the built-in robot (issue 23: within 1.5x), first and later compiles.

`s3o compile examples/scenes/two-cups.json` for the built-in robot (its default, learned) and the
same scene with `robot.model` set to each shipped robot and to a robot file of one's own (a copy of
`--own`'s file under another name: no shipped data can serve it), each as a whole command:
- cold: a fresh temporary `$S3O_CACHE` per run (the first compile of a robot on a machine: the
  footprint and the reach envelopes derived, `s3o_compile.robot.derived`);
- warm: one `$S3O_CACHE` that an untimed run filled (every later compile).
Rounds run every case once in turn (`--repeats` rounds), so a change of load meets all cases
alike; the figures are medians. Beside the whole command's CPU (what the user waits for on an
idle machine), the in-process CPU of `load_scene` + `compile_scene` in a fresh interpreter with
the imports done first (the robot's own cost, without the interpreter's start and imports).
Target: cold and warm CPU of every shipped robot <= 1.5x the built-in robot's.

`--before TREE` (a `git archive` of an older commit) measures that code in the same rounds (through
`PYTHONPATH`), each tree against its own built-in robot.

`python -m benchmarks robot_compile [--robots tiago,pr2,ur5-rmp110] [--own tiago] [--repeats 5] [--before TREE]`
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

from benchmarks.harness import ROOT, command, table, write

RATIO = 1.5
REPEATS = 5
QUICK = {"robots": "ur5-rmp110", "own": "", "repeats": 1}
SCENE = ROOT / "examples/scenes/two-cups.json"
# The in-process figure: imports first, then the CPU of reading and compiling the scene.
IN_PROCESS = """
import json, sys, time
from s3o_compile.compiler import compile_scene
from s3o_compile.scene import load_scene
import s3o_compile.robot, s3o_compile.robot.description, s3o_compile.robot.envelope  # noqa: F401
t = time.process_time()
compile_scene(load_scene(sys.argv[1]), sys.argv[2], force=True)
print(json.dumps({"cpu_s": time.process_time() - t, "code": s3o_compile.__file__}))
"""


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robots", default="tiago,pr2,ur5-rmp110", help="shipped robots (comma-separated)")
    p.add_argument("--own", default="tiago", help="shipped robot whose file is copied as one's own ('' skips)")
    p.add_argument("--before", type=Path, default=None, help="an older tree (git archive) measured in the same rounds")
    p.add_argument("--before-label", default="before", help="its name in the table")


def s3o() -> list[str]:
    """The `s3o` command as a user runs it (the venv's console script), else the module."""
    script = Path(sys.executable).with_name("s3o")
    return [str(script)] if script.is_file() else [sys.executable, "-m", "s3o_exec.cli"]


def scenes(tmp: Path, robots: list[str], own: str) -> dict[str, Path]:
    """Case name -> scene file: the built-in robot's, then one per robot (own file last)."""
    from s3o_compile.robot import robot_file

    doc = json.loads(SCENE.read_text())
    out = {"built-in": SCENE}
    models: list[tuple[str, str]] = [(r, r) for r in robots]
    if own:
        mine = json.loads(robot_file(own, None).read_text())
        mine["name"] = f"my-{own}"
        source = robot_file(own, None).parent
        if not str(mine["urdf"]).startswith("package://"):  # a file beside the robot file: take it along
            (tmp / Path(mine["urdf"]).name).write_bytes((source / mine["urdf"]).read_bytes())
        (tmp / f"my-{own}.json").write_text(json.dumps(mine))
        models.append((f"my-{own} (own file)", str(tmp / f"my-{own}.json")))
    for name, model in models:
        robot = {k: v for k, v in doc["robot"].items() if k not in ("radius", "reach")} | {"model": model}
        path = tmp / f"two-cups-{len(out)}.json"
        path.write_text(json.dumps(doc | {"robot": robot}))
        out[name] = path
    return out


def run_once(scene: Path, caches: tuple[Path, Path], out: Path, tree: Path | None) -> tuple[float, float, float]:
    """(whole command CPU s, wall s, in-process CPU s) of one compile, each with its cache folder
    (the same one twice for a warm case, two fresh ones for a cold case), with the code of
    `tree` first on the path when given."""
    env = {**os.environ, "S3O_CACHE": str(caches[0])}
    if tree is not None:
        env["PYTHONPATH"] = str(tree)
    wall, cpu, proc = command([*s3o(), "compile", str(scene), "--out", str(out), "--force"], cwd=ROOT, env=env)
    if proc.returncode != 0:
        raise RuntimeError(proc.stderr)
    env["S3O_CACHE"] = str(caches[1])
    # not from ROOT: `python -c` puts its working folder first on the path, before PYTHONPATH
    _, _, inner = command([sys.executable, "-c", IN_PROCESS, str(scene), f"{out}-in"], cwd=out.parent, env=env)
    if inner.returncode != 0:
        raise RuntimeError(inner.stderr)
    doc = json.loads(inner.stdout.strip().splitlines()[-1])
    if not Path(doc["code"]).is_relative_to(tree or ROOT):
        raise RuntimeError(f"the in-process run imported {doc['code']}, not the code of {tree or ROOT}")
    return cpu, wall, float(doc["cpu_s"])


def run(args: argparse.Namespace) -> int:
    robots = [r for r in args.robots.split(",") if r]
    trees: list[tuple[str, Path | None]] = [("now", None)]
    if args.before is not None:
        trees.append((args.before_label, args.before.resolve()))
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        found = scenes(tmp, robots, args.own)
        cases = [(t, name, mode) for t in trees for name in found for mode in ("cold", "warm")]
        cases = [c for c in cases if c[1] != "built-in" or c[2] == "cold"]  # the built-in robot derives nothing
        rows: list[dict[str, Any]] = [
            {"tree": t[0], "case": name, "cache": mode, "runs": []} for t, name, mode in cases
        ]
        for i, (tree, name, mode) in enumerate(cases):  # fill the warm caches, untimed
            if mode == "warm":
                run_once(found[name], (tmp / f"warm-{i}", tmp / f"warm-{i}"), tmp / "out", tree[1])
        for k in range(args.repeats):
            for i, (tree, name, mode) in enumerate(cases):
                warm = tmp / f"warm-{i}"
                caches = (warm, warm) if mode == "warm" else (tmp / f"cold-{i}-{k}", tmp / f"cold-{i}-{k}-in")
                cpu, wall, inner = run_once(found[name], caches, tmp / "out", tree[1])
                rows[i]["runs"].append({"cpu_s": cpu, "wall_s": wall, "in_process_cpu_s": inner, "load_1min": load()})
    for row in rows:
        for field in ("cpu_s", "wall_s", "in_process_cpu_s", "load_1min"):
            row[field] = statistics.median(r[field] for r in row["runs"])
    for row in rows:
        base = next(r for r in rows if r["tree"] == row["tree"] and r["case"] == "built-in")
        row["ratio"] = row["cpu_s"] / base["cpu_s"]
        row["in_process_ratio"] = row["in_process_cpu_s"] / base["in_process_cpu_s"]
    table(
        ["tree", "compile two-cups", "cache", "CPU s", "wall s", "x built-in (CPU)", "in-process CPU s", "x built-in"]
        + ["load"],
        [
            (r["tree"], r["case"], r["cache"] if r["case"] != "built-in" else "-", r["cpu_s"], r["wall_s"])
            + (r["ratio"], r["in_process_cpu_s"], r["in_process_ratio"], r["load_1min"])
            for r in rows
        ],
    )
    shipped = [r for r in rows if r["tree"] == "now" and r["case"] in robots]
    met = all(r["ratio"] <= RATIO for r in shipped)
    print(f"every shipped robot within {RATIO}x of the built-in robot (whole command CPU, cold and warm): {met}")
    write(args.out, {"compile": rows, "ratio_target": RATIO, "scene": str(SCENE.relative_to(ROOT))})
    return 0 if met else 1


def load() -> float:
    return round(os.getloadavg()[0], 2)
