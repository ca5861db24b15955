"""The comparison's per-family sections of report.md and its coverage-vs-time curves.

Beside `run.report`'s per-size table: what each solver proves, coverage and proofs per
family, cost ratios to the best known cost (the suite's, improved by any run of this
comparison: the table says how many were improved), and the optimality gaps of the
satisficing planners on instances whose optimum is proven (by the suite or by a run).
`coverage.png`: per family, the number of instances a solver returned a plan for (solid)
and proved optimal (dashed) within t seconds of its own CPU time (the comparison's limit); a
plan counts at the end of its run (an anytime planner's last plan at the limit).
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from s3o_compile.backends.prune import MIN_TARGETS
from s3o_compile.bench.solvers import PROVES
from s3o_compile.io.output import write_figure


def _families(rows: list[dict[str, Any]]) -> list[str]:
    return list(dict.fromkeys(r["family"] for r in rows))


def _gmean(values: list[float]) -> float:
    return math.exp(statistics.fmean(math.log(v) for v in values))


def best_costs(rows: list[dict[str, Any]], known: dict[str, dict[str, Any]]) -> dict[str, tuple[int, bool, bool]]:
    """instance -> (best cost, optimum proven, improved by a run of this comparison)."""
    out = {}
    for inst in dict.fromkeys(r["instance"] for r in rows):
        k = known[inst]
        runs = [r for r in rows if r["instance"] == inst and r["cost"] != ""]
        cost = min([k["best_known_cost"]] + [r["cost"] for r in runs])
        proven = bool(k["proven_optimal"]) or any(r["optimal"] for r in runs)
        out[inst] = (cost, proven, cost < k["best_known_cost"])
    return out


def extra_sections(rows: list[dict[str, Any]], known: dict[str, dict[str, Any]], backends: Sequence[str]) -> str:
    best = best_costs(rows, known)
    fams = _families(rows)
    lines = ["", "## What each solver proves", "", "| solver | proves |", "|---|---|"]
    lines += [f"| `{b}` | {PROVES.get(b, 'see its documentation')} |" for b in backends]
    lines += [
        "",
        f"Configuration: every backend as `s3o solve` runs it. `clingo`, `clingo:usc` and every `fd:` "
        f"configuration compute the solve-time LP bounds (`backends.prune`: subtour relaxation with "
        f"reduced-cost fixing, local-search upper bound) on collect tasks of {MIN_TARGETS} or more goal "
        "locations, always (no switch); they forbid legs no optimal plan uses, return the local-search path "
        "when out of time (FD) and report a plan meeting the relaxation's lower bound as optimal. Tidy tasks "
        "and smaller collect tasks run without them. `milp` uses the same relaxation and path internally.",
    ]
    lines += [
        "",
        "## Per family",
        "",
        "Each cell: `plans/proofs of runs` and the cost ratio, the geometric mean of cost / best known over "
        "the solver's plans (1.000 = always the best known); `not run`: the solver did not run on that family "
        "(`milp` refuses tidy tasks) or only on its smaller sizes (`of` says how many).",
        "",
        "| solver | " + " | ".join(fams) + " |",
        "|" + "---|" * (1 + len(fams)),
        "| instances (best known improved here) | "
        + " | ".join(
            f"{len(ins)} ({sum(best[i][2] for i in ins)})"
            for ins in ([i for i in best if i.startswith(f + "/")] for f in fams)
        )
        + " |",
    ]
    for b in backends:
        cells = [f"`{b}`"]
        for fam in fams:
            rs = [r for r in rows if r["family"] == fam and r["backend"] == b]
            if not rs:
                cells.append("not run")
                continue
            solved = [r for r in rs if r["cost"] != ""]
            ratios = [r["cost"] / best[r["instance"]][0] for r in solved]
            ratio = f"; {_gmean(ratios):.3f}" if ratios else ""
            cells.append(f"{len(solved)}/{sum(r['optimal'] for r in rs)} of {len(rs)}{ratio}")
        lines.append("| " + " | ".join(cells) + " |")
    sat = [  # by what the solver claims (a satisficing plan meeting the LP lower bound is still proven optimal)
        b
        for b in backends
        if PROVES.get(b, "").startswith("satisficing")
        or (b not in PROVES and not any(r["optimal"] for r in rows if r["backend"] == b))
    ]
    if sat:
        lines += [
            "",
            "## Optimality gaps of the satisficing solvers",
            "",
            "On instances whose optimum is proven (by the suite's provers or a run here): gap = cost / optimum - 1.",
            "",
            "| solver | plans on proven instances | optimal | median gap | mean gap | max gap |",
            "|---|---|---|---|---|---|",
        ]
        for b in sat:
            gaps = [
                r["cost"] / best[r["instance"]][0] - 1
                for r in rows
                if r["backend"] == b and r["cost"] != "" and best[r["instance"]][1]
            ]
            if gaps:
                lines.append(
                    f"| `{b}` | {len(gaps)} | {sum(g == 0 for g in gaps)} | {100 * statistics.median(gaps):.1f} % | "
                    f"{100 * statistics.fmean(gaps):.1f} % | {100 * max(gaps):.1f} % |"
                )
            else:
                lines.append(f"| `{b}` | 0 | - | - | - | - |")
    return "\n".join(lines) + "\n"


def coverage_plot(rows: list[dict[str, Any]], backends: Sequence[str], timeout: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fams = _families(rows)
    cols = min(3, len(fams))
    nrows = math.ceil(len(fams) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.4 * nrows), dpi=100, squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"] + ["black", "gold", "navy", "lime"]
    top = max([timeout] + [r["cpu_time_s"] for r in rows])  # a run stopped at its limit ends a little past it
    grid = [min(top, 5e-3 * (top / 5e-3) ** (k / 200)) for k in range(201)]
    for ax, fam in zip(axes.flat, fams):
        n = len({r["instance"] for r in rows if r["family"] == fam})
        for i, b in enumerate(backends):
            rs = [r for r in rows if r["family"] == fam and r["backend"] == b]
            if not rs:
                continue  # not run on this family (milp on tidy tasks)
            plans = sorted(r["cpu_time_s"] for r in rs if r["cost"] != "")
            proofs = sorted(r["cpu_time_s"] for r in rs if r["optimal"])
            colour = colours[i % len(colours)]
            ax.plot(grid, [sum(t <= g for t in plans) for g in grid], color=colour, linewidth=1.2, label=b)
            if proofs:
                ax.plot(grid, [sum(t <= g for t in proofs) for g in grid], color=colour, linewidth=0.9, linestyle="--")
        ax.set_xscale("log")
        ax.set_ylim(0, n + 0.5)
        ax.set_title(f"{fam} ({n} instances)", fontsize=9)
        ax.set_xlabel("CPU time [s]", fontsize=8)
        ax.set_ylabel("solved (--- proved)", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(fams) :]:
        ax.axis("off")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(4, len(backends)), fontsize=7)
    fig.tight_layout(rect=(0, 0.04 + 0.03 * math.ceil(len(backends) / 4), 1, 1))
    write_figure(path, fig, metadata={"Software": None})
    plt.close(fig)
