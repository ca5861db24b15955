"""The budgeted search's stopping rule (issue 27): default planning time and what it loses.

Per task (generated restaurants of 5-7 objects, `5 + seed % 3`; generated homes of 30 and 60
objects), in a work folder that keeps every file (`--work`, reused on a rerun):

* *default*: `s3o run SCENE --method 's3o-grop*'` as a fresh command, everything else at its
  default (homes: `--backend fd:lama-first --plans 1`, since clingo needs up to its 60 s
  timeout per partition there and the exact backend refuses more than 9 locations): the
  printed planning wall time (compile + solve + ground), the command's CPU time, and the
  plan's utility, stop reason and remaining-gain bound;
* *reference*: long searches on the same compiled folder (the same state spaces: their
  manifests are compared) with the same seed and plans, the patience rule off: `s3o-ground
  --budget R --patience 0 --tolerance off` (`--reference R`, default 300 s) and, with
  `--reference-iterations N`, the reproducible `--iterations N` search; the reference utility
  is the best of those found in the work folder (`ref-*.json`, each recorded with its budget
  or iterations and CPU time).

Reported per task: planning wall / CPU, utility / reference utility. Targets: 6-object
restaurants plan in <= 3 s wall at >= 99.5 % of the reference in every task; 30-object homes
<= 10 s at >= 99.9 %. The machine is shared (its load is recorded): wall times move with it,
CPU times much less.

`python -m benchmarks stopping [--restaurants 0-19] [--homes30 0-4] [--homes60 0-2] [--reference 300]
[--reference-iterations 60] [--work DIR]` (the whole benchmark: hours of references on 2 cores;
`--quick`: one restaurant, a 30 s reference)
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import tempfile
from pathlib import Path
from typing import Any

from benchmarks.harness import Table, command, span, write

QUICK = {"restaurants": "1", "homes30": "", "homes60": "", "reference": 30.0}
METHOD = "s3o-grop*"
HOME_SEARCH = ["--backend", "fd:lama-first", "--plans", "1"]
WORK = Path(tempfile.gettempdir()) / "s3o-bench-stopping"
TARGETS = {"restaurant6": (3.0, 0.995), "home30": (10.0, 0.999)}  # planning wall s, utility ratio


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--restaurants", default="0-19", help="restaurant seeds (objects 5 + seed %% 3)")
    p.add_argument("--homes30", default="0-4", help="seeds of 30-object homes")
    p.add_argument("--homes60", default="0-2", help="seeds of 60-object homes")
    p.add_argument("--reference", type=float, default=300.0, help="budget of the reference search, s (0: none)")
    p.add_argument("--reference-iterations", type=int, default=0, help="also an --iterations N reference")
    p.add_argument("--fresh", action="store_true", help="rerun the default runs found in the work folder")
    p.add_argument("--work", type=Path, default=WORK, help=f"work folder, kept and reused (default {WORK})")


def tasks(args: argparse.Namespace) -> list[tuple[str, str, int, int]]:
    """(name, kind, objects, seed) of every task."""
    out = [(f"restaurant{5 + s % 3}-{s}", "restaurant", 5 + s % 3, s) for s in span(args.restaurants)]
    out += [(f"home30-{s}", "home", 30, s) for s in span(args.homes30)]
    return out + [(f"home60-{s}", "home", 60, s) for s in span(args.homes60)]


def _s3o(*argv: str, module: str = "s3o_exec.cli") -> list[str]:
    return [sys.executable, "-m", module, *argv]


def _checked(argv: list[str]) -> tuple[float, float, str]:
    wall, cpu, proc = command(argv)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)}: exit {proc.returncode}: {proc.stderr[-500:]}")
    return wall, cpu, proc.stdout


def reference(d: Path, name: str, search: list[str], budget: float, iterations: int) -> list[dict[str, Any]]:
    """The task's long searches (run unless their file exists), each with its utility."""
    folder = d / "domains" / name
    if not (folder / "manifest.json").is_file():
        _checked(_s3o(str(d / "scene.json"), "--out", str(d / "domains"), "--force", module="s3o_compile.cli.compile"))
    wanted = []
    if budget > 0:
        wanted.append((f"ref-{budget:g}s.json", ["--budget", f"{budget:g}", "--patience", "0", "--tolerance", "off"]))
    if iterations > 0:
        wanted.append((f"ref-it{iterations}.json", ["--iterations", str(iterations)]))
    for file, extra in wanted:
        out = d / file
        if not out.is_file():
            _, cpu, _ = _checked(
                _s3o(str(folder), "--method", METHOD, *search, *extra, "--out", str(out), module="s3o_ground.cli")
            )
            (d / f"{out.stem}.cpu").write_text(f"{cpu:.2f}\n")
    refs = []
    for p in sorted(d.glob("ref-*.json")):
        plan = json.loads(p.read_text())
        cpu_file = p.with_suffix(".cpu")
        refs.append(
            {
                "file": p.name,
                "utility": plan["utility"],
                "iterations": plan["statistics"]["iterations"],
                "budget_s": (plan.get("timing") or {}).get("budget_s"),
                "cpu_s": float(cpu_file.read_text()) if cpu_file.is_file() else None,
            }
        )
    return refs


def measure(work: Path, name: str, kind: str, objects: int, seed: int, args: argparse.Namespace) -> dict[str, Any]:
    d = work / name
    d.mkdir(parents=True, exist_ok=True)
    scene = d / "scene.json"
    if not scene.is_file():
        _checked(_s3o("scene", "generate", "--kind", kind, "--objects", str(objects), "--seed", str(seed),
                      "--name", name, "--out", str(scene)))  # fmt: skip
    search = HOME_SEARCH if kind == "home" else []
    refs = reference(d, name, search, args.reference, args.reference_iterations)
    measured = d / "default.json"  # the default run's command figures, kept unless --fresh
    if args.fresh or not measured.is_file():
        wall, cpu, out = _checked(_s3o("run", str(scene), "--method", METHOD, *search, "--out", str(d / "run")))
        measured.write_text(json.dumps({"wall": wall, "cpu": cpu, "out": out, "load": os.getloadavg()[0]}))
    got = json.loads(measured.read_text())
    wall, cpu, out = got["wall"], got["cpu"], got["out"]
    planning = re.search(r"planning ([0-9.]+) s \(compile ([0-9.]+) s", out)
    plan = json.loads((d / "run" / "plan.json").read_text())
    same = (d / "run" / "domains" / name / "manifest.json").read_bytes() == (
        d / "domains" / name / "manifest.json"
    ).read_bytes()
    best = max(r["utility"] for r in refs) if refs else None
    best_ref = max(refs, key=lambda r: r["utility"])["file"] if refs else None
    stats = plan["statistics"]
    return {
        "task": name,
        "kind": kind,
        "objects": objects,
        "seed": seed,
        "planning_wall_s": float(planning.group(1)) if planning else None,
        "compile_wall_s": float(planning.group(2)) if planning else None,
        "ground_s": plan["timing"]["total_s"],
        "command_wall_s": wall,
        "command_cpu_s": cpu,
        "load_1min": got["load"],
        "utility": plan["utility"],
        "groundings": stats["iterations"],
        "stopped": stats.get("stopped"),
        "gain_bound": stats.get("stopping", {}).get("gain_bound"),
        "reference_utility": best,
        "reference_file": best_ref,
        "ratio": plan["utility"] / best if best else None,
        "references": refs,
        "same_state_space": same,
    }


def run(args: argparse.Namespace) -> int:
    args.work.mkdir(parents=True, exist_ok=True)
    table = Table(
        "task",
        "planning wall s",
        "CPU s",
        "groundings",
        "utility",
        "reference",
        "best reference",
        "ratio",
        "gain bound",
    )
    rows = []
    for name, kind, objects, seed in tasks(args):
        r = measure(args.work, name, kind, objects, seed, args)
        rows.append(r)
        table.add(
            name, r["planning_wall_s"], r["command_cpu_s"], r["groundings"], r["utility"], r["reference_utility"],
            r["reference_file"], r["ratio"], r["gain_bound"],
        )  # fmt: skip
    verdicts = {}
    for group, (wall, ratio) in TARGETS.items():
        mine = [r for r in rows if r["task"].startswith(group + "-")]
        if mine:
            verdicts[group] = {
                "tasks": len(mine),
                "max_planning_wall_s": max(r["planning_wall_s"] or 0.0 for r in mine),
                "min_ratio": min(r["ratio"] or 0.0 for r in mine),
                "met": all((r["planning_wall_s"] or 1e9) <= wall and (r["ratio"] or 0) >= ratio for r in mine),
            }
    print(json.dumps(verdicts, indent=1))
    figure(rows, args.out.with_suffix(".png"))
    write(args.out, {"benchmark": "stopping", "method": METHOD, "rows": rows, "targets": verdicts})
    return 0 if all(v["met"] for v in verdicts.values()) else 1


def figure(rows: list[dict[str, Any]], out: Path) -> None:
    """Planning wall time against utility ratio, one point per task."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for group, marker in (("restaurant5", "o"), ("restaurant6", "s"), ("restaurant7", "^"), ("home30", "D"),
                          ("home60", "P")):  # fmt: skip
        mine = [r for r in rows if r["task"].startswith(group + "-") and r["ratio"] is not None]
        if mine:
            ax.scatter([r["planning_wall_s"] for r in mine], [100 * r["ratio"] for r in mine], marker=marker,
                       label=group.replace("restaurant", "restaurant, ").replace("home", "home, ") + " objects")  # fmt: skip
    ax.axhline(99.5, color="grey", lw=0.8, ls="--")
    ax.axhline(99.9, color="grey", lw=0.8, ls=":")
    ax.set_xscale("log")
    ax.set_xlabel("default s3o run planning, wall s (2 shared cores)")
    ax.set_ylabel("utility, % of the reference search")
    ax.legend(fontsize=7)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
