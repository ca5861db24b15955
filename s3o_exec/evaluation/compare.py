"""Companion runs reported beside an evaluation folder DIR:

* `DIR/closed-loop/`: the same tasks and seeds executed with `--closed-loop` (some methods);
  compared with DIR's open-loop rows task by task (paired: same plans' tasks, same noise);
* `DIR/kinematic/`: the same tasks under the `kinematic` robot profile (the original time
  model), so the orderings can be read under both time models.

Each companion is an ordinary evaluation folder (its own config.json, results.csv,
`--rerun`); `report.write_report(DIR)` appends the sections written here.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from s3o_exec.evaluation.store import read_rows
from s3o_exec.evaluation.tables import (
    LABEL,
    Rows,
    aggregate,
    method_table,
    methods_in,
    paired_difference,
    task_means,
)
from s3o_exec.evaluation.tasks import TIERS


def _table(rows: Rows) -> list[str]:
    return method_table(
        aggregate(rows), methods_in(rows), ("completion", "completion", 3), ("time (s)", "execution_time_s", 1)
    )


def _header(what: str) -> list[str]:
    return ["| " + what + " | " + " | ".join(TIERS) + " |", "|---|" + "---|" * len(TIERS)]


def sections(out: Path, rows: Rows) -> list[str]:
    """Markdown lines for the companions of `out` that exist (none: an empty list)."""
    L: list[str] = []
    closed_dir = out / "closed-loop"
    if (closed_dir / "results.csv").exists():
        closed = read_rows(closed_dir / "results.csv")
        methods = methods_in(closed)
        L += [
            "",
            "## Closed loop (`--closed-loop`, `closed-loop/`)",
            "",
            "The same plans' tasks and noise seeds; after a failed goto or pick, or when a sensed chair covers the "
            "next pose, the rest of the task is re-grounded from the robot's pose on its updated map (CMA-ES within "
            "the re-planning budget, failed objects retried while their expected utility is positive). Planning "
            "during execution is counted in the execution time.",
            "",
        ]
        L += _table(closed)
        plan_s, _ = task_means(closed, "exec_planning_s")
        regrounds, _ = task_means(closed, "regrounds")
        L += ["", "| method | mean re-groundings per execution | mean planning during execution (s) |", "|---|---|---|"]
        for m in methods:
            ks = [k for k in plan_s if k[1] == m]
            L.append(
                f"| {LABEL.get(m, m)} | {np.mean([regrounds[k] for k in ks]):.2f} | {np.mean([plan_s[k] for k in ks]):.2f} |"
            )
        for col, what in (("completion", "completion"), ("execution_time_s", "execution time (s)")):
            L += [
                "",
                f"Paired difference closed loop minus open loop, {what}, mean ± SE over the tier's tasks "
                "(* = more than 2 SE from 0):",
                "",
            ] + _header("method")
            for m in methods:
                L.append(f"| {LABEL.get(m, m)} | " + " | ".join(paired_difference(closed, rows, m, m, col)) + " |")
        if {"s3o-grop*", "v-grop*"} <= set(methods):
            L += ["", "Paired difference S3O-GROP* minus V-GROP*, both closed loop:", ""] + _header("metric")
            for col in ("completion", "execution_time_s"):
                L.append(
                    f"| {col} | " + " | ".join(paired_difference(closed, closed, "s3o-grop*", "v-grop*", col)) + " |"
                )
    kin_dir = out / "kinematic"
    if (kin_dir / "results.csv").exists():
        kin = read_rows(kin_dir / "results.csv")
        L += [
            "",
            "## The same tasks under the kinematic profile (`kinematic/`)",
            "",
            "The original time model (driven distance / v, 5 s per pick attempt, free turning, no start-up, a blocked "
            "goal arrives where the base stopped), as committed before the robot profiles:",
            "",
        ]
        L += _table(kin)
        L += ["", "Paired difference S3O-GROP* minus method under the kinematic profile (* = more than 2 SE):", ""]
        L += _header("method / metric")
        for m in [m for m in methods_in(kin) if m != "s3o-grop*"]:
            for col in ("completion", "execution_time_s"):
                L.append(
                    f"| {LABEL.get(m, m)} {col} | "
                    + " | ".join(paired_difference(kin, kin, "s3o-grop*", m, col))
                    + " |"
                )
    return L
