"""Top-k plans: SymK's own top-k (`up:symk`) vs clingo's cost-level enumeration vs the Lawler
partitioning around Fast Downward (`fd:seq-opt-lmcut`), k = 1, 5, 10, 50.

On instances of domains/bench, each (instance, backend, k) once through the suite runner
(`benchmarks.solver_runs`: `plans(k)` in a fresh worker, 300 s of CPU); every backend's plan
costs must be clingo's, in order, as far as both returned plans within the limit. The
plans compared are those of our plan space (`s3o_compile.backends.plan_identity`): SymK
enumerates action sequences and `up:symk` keeps the first of each plan identity; the Lawler
partitioning is by visit order, so on a tidy task FD-Lawler returns its one best plan. Wall
and CPU time are the whole `plans(k)` call's (for `up:symk`, unified-planning reading the
PDDL and the one SymK process). Also plots wall time against k (`--out` with .png).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from benchmarks import solver_runs as S

COMPARISON = S.Comparison(
    (S.Pass(("clingo", "up:symk", "fd:seq-opt-lmcut"), 300.0),),
    instances="synthetic/p07,restaurant/p05,tidy-place/p05",
    ks="1,5,10,50",
)
QUICK = {"instances": "synthetic/p01", "ks": "1,2", "timeout": 10.0}


def plot(rows: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from s3o_compile.io.output import write_figure

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    instances = list(dict.fromkeys(r["instance"] for r in rows))
    for b, marker in zip(dict.fromkeys(r["backend"] for r in rows), "os^v"):
        for i, inst in enumerate(instances):
            rs = [r for r in rows if r["instance"] == inst and r["backend"] == b]
            ax.plot(
                [r["top_k"] for r in rs],
                [max(r["wall_time_s"], 1e-3) for r in rs],
                marker=marker,
                linestyle=("-", "--", ":", "-.")[i % 4],
                label=f"{b} {inst} ({rs[0]['locations']} loc)",
            )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("k (plans requested)")
    ax.set_ylabel("wall time of plans(k) [s]")
    ax.set_title("Top-k: SymK vs clingo cost levels vs FD-Lawler")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    write_figure(path, fig, metadata={"Software": None})
    plt.close(fig)


options, run = S.benchmark("topk", COMPARISON, figure=plot)
