"""The per-robot evaluation report (issue 23 item 2): `python examples/evaluation-robots/make_report.py`.

Reads each robot's evaluation folder beside this file (`tiago/`, `ur5-rmp110/`: ordinary
`s3o eval --robot NAME` folders, each with its own report.md) and the built-in robot's
committed rows (`examples/evaluation/results.csv`, read only), and writes `report.md` here:
per robot and method the completion and execution time (mean ± SE over tasks of the per-task
mean over executions, as `s3o eval`'s report), the paired differences robot minus built-in
(same task, same method; the built-in rows restricted to the tasks the robot ran) and, within
each robot, S3O-GROP* minus the other methods. Only tasks every method of a robot finished are
used, so a run stopped early still gives paired numbers. Tiers are the robot runs' own (the
30-task set split into thirds by the built-in robot's difficulty area, `tasks.json`).
"""

from __future__ import annotations

import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
BUILTIN = HERE.parent / "evaluation"
ROBOTS = ("tiago", "ur5-rmp110")
TIERS = ("Easy", "Moderate", "Difficult")
LABEL = {"s3o-grop*": "S3O-GROP*", "v-grop*": "V-GROP*", "v-petlon": "V-PETLON"}
COLUMNS = (("completion", "completion", 3), ("execution_time_s", "execution time (s)", 1))

Rows = list[dict[str, str]]


def read_rows(path: Path) -> Rows:
    with path.open(newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def task_means(rows: Rows, col: str) -> dict[tuple[str, str], float]:
    """(task, method) -> mean of `col` over the task's executions."""
    per: dict[tuple[str, str], list[float]] = defaultdict(list)
    for r in rows:
        per[(r["task"], r["method"])].append(float(r[col]))
    return {k: float(np.mean(v)) for k, v in per.items()}


def mean_se(values: list[float], digits: int, signed: bool = False) -> str:
    if not values:
        return "n/a"
    mu = float(np.mean(values))
    if len(values) < 2:
        return f"{mu:+.{digits}f}" if signed else f"{mu:.{digits}f}"
    se = float(np.std(values, ddof=1) / math.sqrt(len(values)))
    star = " *" if signed and abs(mu) > 2 * se else ""
    return (f"{mu:+.{digits}f}" if signed else f"{mu:.{digits}f}") + f" ± {se:.{digits}f}{star}"


def complete_tasks(rows: Rows, methods: list[str]) -> list[str]:
    have = {(r["task"], r["method"]) for r in rows}
    return sorted({r["task"] for r in rows if all((r["task"], m) in have for m in methods)})


def groups(tasks: list[str], tier: dict[str, str]) -> list[tuple[str, list[str]]]:
    return [(t, [k for k in tasks if tier[k] == t]) for t in TIERS] + [("all", tasks)]


def header(first: str) -> list[str]:
    return [f"| {first} | " + " | ".join((*TIERS, "all")) + " |", "|---|" + "---|" * (len(TIERS) + 1)]


def report() -> str:
    builtin = read_rows(BUILTIN / "results.csv")
    builtin_settings = json.loads((BUILTIN / "config.json").read_text())["settings"]
    L = [
        "# s3o evaluation per robot (issue 23 item 2)",
        "",
        "Written by `python examples/evaluation-robots/make_report.py` from the folders beside it; each folder is an "
        "ordinary `s3o eval --robot NAME` run with its own `report.md`. The built-in robot's rows are the committed "
        f"`examples/evaluation/` run (feasibility `{builtin_settings['feasibility']}`, unchanged), restricted to the "
        "tasks each robot ran. Mean ± SE over tasks of the per-task mean over executions; paired differences are "
        "per task (same task, same method, same landing-noise seeds); * = more than 2 SE from 0.",
        "",
    ]
    runs = {}
    for robot in ROBOTS:
        folder = HERE / robot
        if not (folder / "results.csv").is_file():
            L += [f"- `{robot}/`: no results yet.", ""]
            continue
        rows = read_rows(folder / "results.csv")
        cfg = json.loads((folder / "config.json").read_text())
        tasks_doc = json.loads((folder / "tasks.json").read_text())["tasks"]
        methods = list(LABEL)  # the three methods every robot run has
        tasks = complete_tasks(rows, methods)
        runs[robot] = (rows, cfg, {t["name"]: t["difficulty"] for t in tasks_doc}, methods, tasks)
    L += ["## Set-up", ""]
    for robot, (rows, cfg, _tier, methods, tasks) in runs.items():
        s = cfg["settings"]
        L.append(
            f"- `{robot}`: {len(tasks)} of {cfg['tasks']} tasks finished by every method ({', '.join(LABEL[m] for m in methods)}), "
            f"{s['executions']} executions each, {s['iterations']} iterations, feasibility `{s['feasibility']}` "
            f"(the robot's shipped calibrated reachability maps: every table of these tasks is 0.75 or 1.0 m high), profile `{s['profile']}`, seed {s['seed']}, "
            f"{'closed' if s['closed_loop'] else 'open'} loop; {len(rows)} rows in `{robot}/results.csv`."
        )
    L += [
        "- The tasks are the committed evaluation's first ones (`task000`...: the same generator seeds, checked in "
        "`tasks.json`); the robots' tiers split these tasks into thirds by the same difficulty area, so a task's tier can "
        "differ from its tier among the committed 100.",
        "- Execution times follow each robot's own limits (URDF joint velocities and the robot file's accelerations, "
        "the built-in robot's Stretch-like profile), so robot-minus-built-in times measure the robots as well as the plans.",
        "",
    ]
    for col, what, digits in COLUMNS:
        L += [f"## {what.capitalize()} per robot", ""] + header("robot / method")
        for robot, (rows, _cfg, tier, methods, tasks) in runs.items():
            means, base = task_means(rows, col), task_means(builtin, col)
            for m in methods:
                cells = [mean_se([means[(k, m)] for k in ks], digits) for _, ks in groups(tasks, tier)]
                L.append(f"| {robot} {LABEL[m]} | " + " | ".join(cells) + " |")
                cells = [mean_se([base[(k, m)] for k in ks if (k, m) in base], digits) for _, ks in groups(tasks, tier)]
                L.append(f"| built-in {LABEL[m]} (same tasks) | " + " | ".join(cells) + " |")
        L += ["", f"Paired difference robot minus built-in, {what} (same task and method):", ""] + header(
            "robot / method"
        )
        for robot, (rows, _cfg, tier, methods, tasks) in runs.items():
            means, base = task_means(rows, col), task_means(builtin, col)
            for m in methods:
                cells = [
                    mean_se([means[(k, m)] - base[(k, m)] for k in ks if (k, m) in base], digits, signed=True)
                    for _, ks in groups(tasks, tier)
                ]
                L.append(f"| {robot} {LABEL[m]} | " + " | ".join(cells) + " |")
        L += ["", f"Paired difference S3O-GROP* minus method within each robot, {what}:", ""] + header("robot / method")
        for robot, (rows, _cfg, tier, methods, tasks) in runs.items():
            for who, source in ((robot, rows), (f"built-in on {robot}'s tasks", builtin)):
                means = task_means(source, col)
                for m in methods[1:]:  # S3O-GROP* first
                    cells = [
                        mean_se(
                            [
                                means[(k, "s3o-grop*")] - means[(k, m)]
                                for k in ks
                                if (k, m) in means and (k, "s3o-grop*") in means
                            ],
                            digits,
                            signed=True,
                        )
                        for _, ks in groups(tasks, tier)
                    ]
                    L.append(f"| {who} S3O-GROP* − {LABEL[m]} | " + " | ".join(cells) + " |")
        L.append("")
    return "\n".join(L).rstrip() + "\n"


def main() -> int:
    text = report()
    out = HERE / "report.md"
    tmp = out.with_name(".report.md.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(out)
    print(f"report -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
