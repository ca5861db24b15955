"""`report.md` and figures from an evaluation folder: Fig. 5 and Table I analogues, planning
time per method, and a side-by-side with the paper's published numbers.

Statistics: every execution is one sample of completion and execution time; a method's
value in a tier is the mean over the tier's tasks of the per-task mean over executions, and
its standard error is the standard deviation of those per-task means / sqrt(tasks) (the
executions of one plan are not independent samples of the method).
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.io.output import write_figure, write_text_atomic
from s3o_exec.evaluation.jobs import COLUMNS
from s3o_exec.evaluation.store import read_rows
from s3o_exec.evaluation.tasks import TIERS

ORDER = ("s3o-grop*", "s3o-grop", "v-grop*", "v-grop", "v-petlon", "s3o-random")
LABEL = {
    "s3o-grop*": "S3O-GROP*",
    "s3o-grop": "S3O-GROP",
    "v-grop*": "V-GROP*",
    "v-grop": "V-GROP",
    "v-petlon": "V-PETLON",
    "s3o-random": "S3O-Random",
}
# facts.md: the authors' plot script ("GROP" = V-GROP, the paper's ref. [18]) and Table I.
PAPER = {
    ("completion", "s3o-grop*"): (0.52, 0.36, 0.29),
    ("completion", "v-grop"): (0.41, 0.30, 0.26),
    ("time", "s3o-grop*"): (107.9, 118.7, 131.3),
    ("time", "v-grop"): (138.1, 141.2, 157.1),
    ("completion", "s3o-random"): (0.30, 0.18, 0.17),
    ("time", "s3o-random"): (97.0, 97.9, 102.9),
}
COLUMN_DOC = {
    "task": "task name (`taskNNN`; its scene seed is in tasks.json)",
    "difficulty": "Easy / Moderate / Difficult (thirds of the tasks by pick area)",
    "area_m2": "ground-truth area (m^2) from which the robot can reach and pick each object, summed over objects",
    "n_objects": "goal objects of the task",
    "method": "planning method",
    "execution": "execution index 0..E-1",
    "execution_seed": "seed of the landing noise (shared by all methods of a task)",
    "status": "`ok`, or `no-plan` when planning found nothing (counted as completion 0)",
    "completion": "fraction of goal objects collected",
    "success": "1 when all were collected",
    "collected": "objects collected",
    "execution_time_s": "simulated robot time under the run's robot profile (faithful: start-up, turns, trapezoidal "
    "driving, arm motions, re-planning; kinematic: driving + 5 s per pick attempt)",
    "navigation_time_s": "simulated navigation time (kinematic: driving only)",
    "replans": "navigation replans after sensing a chair",
    "partition_rank": "rank k of the state space the plan uses",
    "gotos": "goto actions in the plan",
    "expected_collected": "sum of Fea^m over the plan's pickups (the planner's estimate)",
    "utility": "plan utility (Eq. 2-3)",
    "iterations": "TAMP iterations the search ran",
    "backend": "symbolic backend",
    "feasibility": "feasibility model of the compiler",
    "planning_time_s": "wall-clock seconds to compile + plan (machine-dependent; not compared)",
    "compile_time_s": "wall-clock seconds of the compile part (not compared)",
    "profile": "robot profile of the execution time model (`s3o-exec --help`)",
    "mode": "`open-loop` (the paper's setting) or `closed-loop` (re-grounding after failures)",
    "regrounds": "closed-loop re-groundings of the rest of the task",
    "skipped": "pickups not attempted (goal unreachable)",
    "exec_planning_s": "planning seconds charged during execution (closed loop; included in execution_time_s)",
}


def _f(x: float, digits: int = 2) -> str:
    return "n/a" if x is None or not math.isfinite(x) else f"{x:.{digits}f}"


def aggregate(rows: list[dict[str, str]]) -> dict[tuple[str, str], dict[str, float]]:
    """(tier, method) -> mean and standard error of completion, time, success (over tasks)."""
    per_task: dict[tuple[str, str, str], list[dict[str, str]]] = defaultdict(list)
    for r in rows:
        per_task[(r["difficulty"], r["method"], r["task"])].append(r)
    groups: dict[tuple[str, str], dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    for (tier, method, _), rs in per_task.items():
        g = groups[(tier, method)]
        for col in ("completion", "execution_time_s", "success", "gotos", "planning_time_s"):
            g[col].append(float(np.mean([float(r[col]) for r in rs])))
    out = {}
    for key, g in groups.items():
        stats: dict[str, float] = {"tasks": float(len(g["completion"]))}
        for col, vals in g.items():
            a = np.asarray(vals)
            stats[col] = float(a.mean())
            stats[col + "_se"] = float(a.std(ddof=1) / math.sqrt(len(a))) if len(a) > 1 else float("nan")
        out[key] = stats
    return out


def _methods(rows: list[dict[str, str]]) -> list[str]:
    present = {r["method"] for r in rows}
    return [m for m in ORDER if m in present] + sorted(present - set(ORDER))


def figure_fig5(path: Path, agg: dict, methods: list[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(TIERS))
    for ax, col, title in (
        (axes[0], "completion", "task completion rate"),
        (axes[1], "execution_time_s", "execution time (s)"),
    ):
        for j, m in enumerate(methods):
            vals = [agg.get((t, m), {}).get(col, np.nan) for t in TIERS]
            errs = [agg.get((t, m), {}).get(col + "_se", np.nan) for t in TIERS]
            ax.bar(
                x + (j - (len(methods) - 1) / 2) * width,
                vals,
                width,
                yerr=np.nan_to_num(errs),
                capsize=3,
                label=LABEL.get(m, m),
            )
        ax.set_xticks(x, TIERS)
        ax.set_title(title)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylim(0, 1)
    axes[0].legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    write_figure(path, fig, dpi=110, metadata={"Software": None})
    plt.close(fig)


def figure_planning(path: Path, rows: list[dict[str, str]], methods: list[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    per_job = {(r["task"], r["method"]): float(r["planning_time_s"]) for r in rows}
    data = [[v for (t, m), v in sorted(per_job.items()) if m == method] for method in methods]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.boxplot(data, showfliers=True)
    ax.set_xticks(range(1, len(methods) + 1), [LABEL.get(m, m) for m in methods], fontsize=8)
    ax.set_ylabel("planning time per task (s)")
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    write_figure(path, fig, dpi=110, metadata={"Software": None})
    plt.close(fig)


def method_table(agg: Any, methods: Sequence[str], *columns: tuple[str, str, int]) -> list[str]:
    """A Markdown table, one row per method, for each (heading, column, digits) one cell per tier."""
    head = " | ".join(f"{t} {heading}" for heading, _, _ in columns for t in TIERS)
    lines = [f"| method | {head} |", "|---|" + "---|" * (len(columns) * len(TIERS))]
    for m in methods:
        cells = " | ".join(_cell(agg, t, m, col, digits) for _, col, digits in columns for t in TIERS)
        lines.append(f"| {LABEL.get(m, m)} | {cells} |")
    return lines


def _cell(agg: dict, tier: str, m: str, col: str, digits: int) -> str:
    s = agg.get((tier, m))
    return "n/a" if s is None else f"{_f(s[col], digits)} ± {_f(s[col + '_se'], digits)}"


def orderings(agg: dict, methods: list[str]) -> list[str]:
    """Plain statements of where our ordering agrees with the paper's claims and where not."""
    lines = []
    for t in TIERS:
        have = [m for m in methods if (t, m) in agg]
        if not have:
            continue
        by_c = sorted(have, key=lambda m: -agg[(t, m)]["completion"])
        by_t = sorted(have, key=lambda m: agg[(t, m)]["execution_time_s"])
        c_ok, t_ok = by_c[0] == "s3o-grop*", by_t[0] == "s3o-grop*"
        rank = ", ".join(f"{LABEL.get(m, m)} {agg[(t, m)]['completion']:.3f}" for m in by_c)
        trank = ", ".join(f"{LABEL.get(m, m)} {agg[(t, m)]['execution_time_s']:.1f}" for m in by_t)
        lines.append(
            f"- **{t}**: completion (high to low): {rank}. "
            f"S3O-GROP* {'has' if c_ok else 'does NOT have'} the highest completion (paper: it has)."
        )
        lines.append(
            f"  Execution time (low to high, s): {trank}. "
            f"S3O-GROP* {'has' if t_ok else 'does NOT have'} the lowest execution time (paper: it has)."
        )
        if "s3o-random" in have and "s3o-grop*" in have:
            a, b = agg[(t, "s3o-grop*")], agg[(t, "s3o-random")]
            same_c, same_t = a["completion"] > b["completion"], a["execution_time_s"] > b["execution_time_s"]
            lines.append(
                f"  Table I: S3O {'completes more than' if same_c else 'does NOT complete more than'} S3O-Random "
                f"(paper: more) and is {'slower' if same_t else 'NOT slower'} in execution (paper: slower)."
            )
    return lines


def paired(rows: list[dict[str, str]], methods: list[str], col: str = "completion") -> list[str]:
    """S3O-GROP* minus each other method, per tier: mean ± SE of per-task differences (the
    methods of a task share the task and the noise seeds, so the comparison is paired)."""
    per: dict[tuple[str, str, str], list[float]] = defaultdict(list)
    tier_of = {}
    for r in rows:
        per[(r["task"], r["method"], r["difficulty"])].append(float(r[col]))
        tier_of[r["task"]] = r["difficulty"]
    mean = {(t, m): float(np.mean(v)) for (t, m, _), v in per.items()}
    lines = []
    for m in [m for m in methods if m != "s3o-grop*"]:
        cells = []
        for tier in TIERS:
            d = [
                mean[(t, "s3o-grop*")] - mean[(t, m)]
                for t in sorted(tier_of)
                if tier_of[t] == tier and (t, m) in mean and (t, "s3o-grop*") in mean
            ]
            if len(d) < 2:
                cells.append("n/a")
                continue
            mu, se = float(np.mean(d)), float(np.std(d, ddof=1) / math.sqrt(len(d)))
            mark = " *" if abs(mu) > 2 * se else ""
            cells.append(f"{mu:+.3f} ± {se:.3f}{mark}")
        lines.append(f"| {LABEL.get(m, m)} | " + " | ".join(cells) + " |")
    return lines


def _runs(out: Path) -> list[dict[str, Any]]:
    path = out / "runs.jsonl"
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]


def _generated(cfg: dict[str, Any]) -> str:
    """What the tasks are: restaurants unless config.json names another kind (homes)."""
    return "homes (`generate_home`" if cfg.get("kind") == "home" else "restaurants (`generate_restaurant`"


def write_report(out: Path, notes: str | None = None) -> Path:
    """Write `out/report.md`, `out/fig5.png` and `out/planning_time.png`; returns the report path.
    `notes` (Markdown), or the file `out/NOTES.md` when present, is included verbatim."""
    out = Path(out)
    for name in ("config.json", "tasks.json", "results.csv"):
        if not (out / name).exists():
            raise InputError(f"{out}: no {name} (not an evaluation folder, or no job has finished yet)")
    rows = read_rows(out / "results.csv")
    cfg = read_json_file(out / "config.json")
    tasks = read_json_file(out / "tasks.json")["tasks"]
    methods = _methods(rows)
    agg = aggregate(rows)
    figure_fig5(out / "fig5.png", agg, methods)
    figure_planning(out / "planning_time.png", rows, methods)
    s = cfg["settings"]
    jobs = {(r["task"], r["method"]) for r in rows}
    expected = cfg["tasks"] * len(methods)
    L: list[str] = ["# s3o evaluation: the paper's Sec. VI experiment", ""]
    L += [
        f"{len(jobs)} of {expected} jobs ({cfg['tasks']} tasks x {len(methods)} methods) are in `results.csv`, "
        f"{s['executions']} executions each ({len(rows)} rows)."
        + (
            ""
            if len(jobs) == expected
            else " **The run is incomplete**: rerun the same command to resume it; "
            "the numbers below cover the finished jobs only."
        ),
        "",
    ]
    L += [
        "## Set-up",
        "",
        f"- Tasks: {cfg['tasks']} generated {_generated(cfg)}, {cfg['objects'][0]}-{cfg['objects'][1]} objects, "
        f"seed {s['seed']}); difficulty = total area from which the robot can navigate to and pick each object "
        "(geometric ground truth on the true map, start-connected), sorted and split into equal thirds.",
        f"- Search: {'exactly %d TAMP iteration(s) per plan (reproducible)' % s['iterations'] if s['iterations'] else 'a budget of %g s per plan (wall-clock; not reproducible)' % s['budget_s']}, "
        f"{s['n_plans']} task-level plans per state space, backend `{s['backend']}`, feasibility `{s['feasibility']}`, "
        "one process per job; each plan executed in the DART executor with different landing-noise seeds "
        "(the same seeds for every method of a task).",
        "- **Deviation from the paper**: the paper plans for 300 s on 12 CPUs per task; the whole evaluation here has to fit "
        "in one hour on 2 cores (600 jobs: at most 12 core-seconds per job for compile + plan + 10 executions), so each plan gets "
        f"{('%d iterations (each: %d task-level plans x 200 motion samples)' % (s['iterations'], s['n_plans'])) if s['iterations'] else ('%g s' % (s['budget_s'] or 0))}, "
        "a few seconds of one core. All methods get the same number of iterations (the same number of motion samples), "
        "not the same wall time: GROP and PETLON iterations are cheaper than GROP*'s CMA-ES ones.",
        f"- Execution: robot profile `{s.get('profile', 'kinematic')}`, "
        f"{'closed loop' if s.get('closed_loop') else 'open loop'}, in our DART executor (geodesic navigation with chair "
        "sensing and replanning, Gaussian landing noise, IK pick), not the paper's Gazebo/ROS stack, so absolute times "
        "and rates are not comparable, only orderings.",
        "",
    ]
    tiers_info = defaultdict(list)
    for t in tasks:
        tiers_info[t["difficulty"]].append(t["area_m2"])
    L += ["| tier | tasks | pick area (m²), range |", "|---|---|---|"]
    for t in TIERS:
        a = tiers_info.get(t, [])
        L.append(f"| {t} | {len(a)} | {_f(min(a)) if a else 'n/a'} - {_f(max(a)) if a else 'n/a'} |")
    L += [
        "",
        "## Fig. 5 analogue: completion rate and execution time",
        "",
        "![Fig. 5 analogue](fig5.png)",
        "",
        "Mean ± standard error over the tier's tasks (per-task means over the executions).",
        "",
    ]
    L += method_table(agg, methods, ("completion", "completion", 3), ("time (s)", "execution_time_s", 1))
    L += [""] + method_table(agg, methods, ("success", "success", 3), ("gotos", "gotos", 2))
    gamma = 20.0  # the paper's per-goto navigation start cost (scene params gamma)
    with_gamma = [{**r, "execution_time_s": str(float(r["execution_time_s"]) + gamma * int(r["gotos"]))} for r in rows]
    agg_g = aggregate(with_gamma)
    kinematic = s.get("profile", "kinematic") == "kinematic"  # other profiles already charge a start-up per goto
    L += (
        []
        if not kinematic
        else [
            "",
            f"Execution time plus γ = {gamma:g} s per goto (the planner's cost model, Cst(goto) = len/v + γ; our executor "
            "charges only driving and picking, so merging locations saves no start-up time unless it is counted):",
            "",
            "| method | " + " | ".join(f"{t} time + γ·gotos (s)" for t in TIERS) + " |",
            "|---|" + "---|" * len(TIERS),
        ]
    )
    for m in methods if kinematic else []:
        L.append(
            f"| {LABEL.get(m, m)} | " + " | ".join(_cell(agg_g, t, m, "execution_time_s", 1) for t in TIERS) + " |"
        )
    L += [
        "",
        "## Table I analogue: S3O vs S3O-Random",
        "",
        "completion / execution time (s), ours (paper)",
        "",
        "| tier | S3O (S3O-GROP*) | S3O-Random |",
        "|---|---|---|",
    ]
    for i, t in enumerate(TIERS):
        cells = []
        for m in ("s3o-grop*", "s3o-random"):
            ours = f"{_cell(agg, t, m, 'completion', 2)} / {_cell(agg, t, m, 'execution_time_s', 1)}"
            cells.append(f"{ours} ({PAPER[('completion', m)][i]:.2f} / {PAPER[('time', m)][i]:.1f})")
        L.append(f"| {t} | " + " | ".join(cells) + " |")
    L += [
        "",
        "## Side by side with the published numbers (facts.md)",
        "",
        "The authors' plot script gives S3O-GROP* and \"GROP\" (we read GROP as V-GROP, the paper's ref. [18]).",
        "",
        "| metric | method | " + " | ".join(f"{t} paper | {t} ours" for t in TIERS) + " |",
        "|---|---|" + "---|" * (2 * len(TIERS)),
    ]
    for metric, col, d in (("completion", "completion", 2), ("time", "execution_time_s", 1)):
        for m in ("s3o-grop*", "v-grop", "s3o-random"):
            cells = [
                f"{PAPER[(metric, m)][i]:.{d}f} | {_f(agg[(t, m)][col], d) if (t, m) in agg else 'n/a'}"
                for i, t in enumerate(TIERS)
            ]
            L.append(f"| {metric} | {LABEL[m]} | " + " | ".join(cells) + " |")
    L += ["", "## Where the ordering agrees with the paper and where it differs", ""] + orderings(agg, methods)
    for col, what in (("completion", "completion"), ("execution_time_s", "execution time (s)")):
        L += [
            "",
            f"Paired difference S3O-GROP* minus method, {what}, mean ± SE over the tier's tasks "
            "(* = more than 2 SE from 0):",
            "",
            "| method | " + " | ".join(TIERS) + " |",
            "|---|" + "---|" * len(TIERS),
        ]
        L += paired(rows, methods, col)
    from s3o_exec.evaluation.compare import sections

    L += sections(out, rows)
    L += [
        "",
        "## Planning time per method",
        "",
        "![planning time](planning_time.png)",
        "",
        "Wall-clock seconds per job (compile + search), on a shared machine: indicative only.",
        "",
        "| method | mean | median | max | mean compile |",
        "|---|---|---|---|---|",
    ]
    for m in methods:
        p = [float(r["planning_time_s"]) for r in rows if r["method"] == m and r["execution"] == "0"]
        c = [float(r["compile_time_s"]) for r in rows if r["method"] == m and r["execution"] == "0"]
        L.append(
            f"| {LABEL.get(m, m)} | {_f(float(np.mean(p)))} | {_f(float(np.median(p)))} | {_f(max(p))} | {_f(float(np.mean(c)))} |"
        )
    runs = _runs(out)
    if runs:
        L += [
            "",
            "## Runs (command, machine, wall time)",
            "",
            "| started | command | code | engine | machine | jobs run | wall (s) |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in runs:
            L.append(
                f"| {r.get('started', '')} | `{r.get('command', '')}` | {r.get('code', 'n/a')} | {r.get('engine', '')} | "
                f"{r.get('machine', '')} | {r.get('ran', '')} | {_f(r.get('wall_s', float('nan')), 0)} |"
            )
        L += ["", f"Total wall time of the runs: {_f(sum(r.get('wall_s', 0.0) for r in runs), 0)} s."]
    notes_path = out / "NOTES.md"
    if notes is None and notes_path.exists():
        notes = notes_path.read_text(encoding="utf-8")
    if notes:
        L += ["", "## Notes", "", notes.strip()]
    L += [
        "",
        "## results.csv columns",
        "",
        "One row per execution, sorted by (task, method, execution). "
        "The timing columns are excluded when comparing runs (pool vs Dask, resumed, `--rerun`).",
        "",
    ]
    L += [f"- `{c}`: {COLUMN_DOC.get(c, '')}" for c in COLUMNS]
    L += ["", "Check any jobs against this file: `s3o eval --out DIR --rerun 5` (or `--jobs task003/s3o-grop*`)."]
    path = out / "report.md"
    write_text_atomic(path, "\n".join(L) + "\n")
    return path
