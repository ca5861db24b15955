"""The evaluation report's figures: the Fig. 5 analogue (completion and execution time per
tier and method) and planning time per method. matplotlib is imported when one is drawn, so
reading or writing results does not pay for it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from s3o_compile.io.output import write_figure
from s3o_exec.evaluation.tables import LABEL
from s3o_exec.evaluation.tasks import TIERS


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
