"""Statistics and Markdown tables of an evaluation's rows (`results.csv`), for `report.md`
and its companions (`compare`).

Statistics: every execution is one sample of completion and execution time; a method's
value in a tier is the mean over the tier's tasks of the per-task mean over executions, and
its standard error is the standard deviation of those per-task means / sqrt(tasks) (the
executions of one plan are not independent samples of the method).
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Sequence
from typing import Any

import numpy as np

from s3o_exec.evaluation.tasks import TIERS

Rows = list[dict[str, str]]

ORDER = ("s3o-grop*", "s3o-grop", "v-grop*", "v-grop", "v-petlon", "s3o-random")
LABEL = {
    "s3o-grop*": "S3O-GROP*",
    "s3o-grop": "S3O-GROP",
    "v-grop*": "V-GROP*",
    "v-grop": "V-GROP",
    "v-petlon": "V-PETLON",
    "s3o-random": "S3O-Random",
}


def format_value(x: float, digits: int = 2) -> str:
    """`x` to `digits` decimals; `n/a` for a missing or non-finite value."""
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


def methods_in(rows: list[dict[str, str]]) -> list[str]:
    """The methods present in `rows`: the paper's order first, then any others by name."""
    present = {r["method"] for r in rows}
    return [m for m in ORDER if m in present] + sorted(present - set(ORDER))


def method_table(agg: Any, methods: Sequence[str], *columns: tuple[str, str, int]) -> list[str]:
    """A Markdown table, one row per method, for each (heading, column, digits) one cell per tier."""
    head = " | ".join(f"{t} {heading}" for heading, _, _ in columns for t in TIERS)
    lines = [f"| method | {head} |", "|---|" + "---|" * (len(columns) * len(TIERS))]
    for m in methods:
        cells = " | ".join(mean_se_cell(agg, t, m, col, digits) for _, col, digits in columns for t in TIERS)
        lines.append(f"| {LABEL.get(m, m)} | {cells} |")
    return lines


def mean_se_cell(agg: dict, tier: str, m: str, col: str, digits: int) -> str:
    """`mean ± SE` of `col` for method `m` in `tier`; `n/a` when it has no tasks there."""
    s = agg.get((tier, m))
    return "n/a" if s is None else f"{format_value(s[col], digits)} ± {format_value(s[col + '_se'], digits)}"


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


def task_means(rows: Rows, col: str) -> tuple[dict[tuple[str, str], float], dict[str, str]]:
    """(task, method) -> the mean of `col` over the task's executions, and task -> its tier."""
    per: dict[tuple[str, str], list[float]] = defaultdict(list)
    tier = {}
    for r in rows:
        per[(r["task"], r["method"])].append(float(r[col]))
        tier[r["task"]] = r["difficulty"]
    return {k: float(np.mean(v)) for k, v in per.items()}, tier


def _mean_se(d: list[float]) -> str:
    if len(d) < 2:
        return "n/a"
    mu, se = float(np.mean(d)), float(np.std(d, ddof=1) / math.sqrt(len(d)))
    return f"{mu:+.3f} ± {se:.3f}{' *' if abs(mu) > 2 * se else ''}"


def paired_difference(a: Rows, b: Rows, method_a: str, method_b: str, col: str) -> list[str]:
    """Per tier: mean ± SE over tasks of (a's method_a - b's method_b), tasks present in both."""
    ma, tier = task_means(a, col)
    mb, _ = task_means(b, col)
    cells = []
    for t in TIERS:
        d = [
            ma[(k, method_a)] - mb[(k, method_b)]
            for k in sorted(tier)
            if tier[k] == t and (k, method_a) in ma and (k, method_b) in mb
        ]
        cells.append(_mean_se(d))
    return cells


def paired(rows: Rows, methods: list[str], col: str = "completion") -> list[str]:
    """S3O-GROP* minus each other method, per tier: mean ± SE of per-task differences (the
    methods of a task share the task and the noise seeds, so the comparison is paired)."""
    return [
        f"| {LABEL.get(m, m)} | " + " | ".join(paired_difference(rows, rows, "s3o-grop*", m, col)) + " |"
        for m in methods
        if m != "s3o-grop*"
    ]
