"""Top-k plans: SymK's own top-k (`up:symk`) vs clingo's cost-level enumeration vs the Lawler
partitioning around Fast Downward (`fd:seq-opt-lmcut`), k = 1, 5, 10, 50.

On instances of the committed suite (domains/bench), each (instance, backend, k) once, with a
deadline per call; every backend must return the same costs as clingo (the `agree` column: the plans a backend
returned within the deadline cost what clingo's first ones cost; `complete`: all k returned).
The plans compared are those of our plan space (`s3o_compile.backends.plan_identity`): SymK
enumerates action sequences and `up:symk` keeps the first of each plan identity; the Lawler
partitioning is by visit order, so on a tidy task FD-Lawler returns its one best plan.
Wall time of the whole `plans(k)` call (for `up:symk` this includes unified-planning reading
the PDDL, about 1 s, and the one SymK process, stopped at the k-th plan) and its CPU time
(this process and the solver processes it waited for; unified-planning kills SymK's process
group at the k-th plan, and killed processes are not counted, so up:symk's CPU column is
mostly unified-planning's reading of the plans, not SymK's search). Prints a table, writes
benchmarks/results/topk.json and benchmarks/results/topk.png.

    .venv/bin/python benchmarks/bench_topk.py [--instances synthetic/p07,restaurant/p05,tidy-place/p05] [--ks 1,5,10,50] [--timeout 300] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

from s3o_compile.backends import get_backend
from s3o_compile.bench.suite import load_instance
from s3o_compile.scene import dump_json

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"
OUT = Path(__file__).parent / "results" / "topk.json"
BACKENDS = {"clingo": "clingo", "up:symk": "up:symk", "fd-lawler": "fd:seq-opt-lmcut"}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--instances", default="synthetic/p07,restaurant/p05,tidy-place/p05")
    ap.add_argument("--ks", default="1,5,10,50")
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--out", type=Path, default=OUT, help="JSON file (the plot beside it, .png)")
    args = ap.parse_args(argv)
    out: Path = args.out
    ks = [int(k) for k in args.ks.split(",")]
    tiny = load_instance(SUITE, "synthetic/p01")
    for name in BACKENDS.values():  # imports and first-call costs out of the timings
        get_backend(name).plans(tiny, 2, args.timeout)
    rows = []
    print(f"{'instance':<16} {'k':>3} " + " ".join(f"{b + ' s (cpu)':>20}" for b in BACKENDS) + "  load  plans  agree")
    for inst in args.instances.split(","):
        task = load_instance(SUITE, inst)
        for k in ks:
            row = {"instance": inst, "locations": len(task.locations), "k": k}
            costs = {}
            for label, name in BACKENDS.items():
                t0, c0 = time.perf_counter(), cpu_s()
                plans = get_backend(name).plans(task, k, args.timeout)
                row[f"{label}_s"] = round(time.perf_counter() - t0, 3)
                row[f"{label}_cpu_s"] = round(cpu_s() - c0, 3)
                costs[label] = [p.cost for p in plans if p.cost is not None]
            row["load_1min"] = round(os.getloadavg()[0], 1)
            row["plans"] = {b: len(c) for b, c in costs.items()}
            row["costs"] = costs
            # the plans a backend returned within the deadline cost what clingo's first ones cost
            row["agree"] = all(c == costs["clingo"][: len(c)] for c in costs.values())
            row["complete"] = all(len(c) == k for c in costs.values())
            rows.append(row)
            print(
                f"{inst:<16} {k:>3} "
                + " ".join(f"{row[b + '_s']:>11.2f} ({row[b + '_cpu_s']:>6.2f})" for b in BACKENDS)
                + f"  {row['load_1min']:>4.1f}  {'/'.join(str(n) for n in row['plans'].values()):>5}  {row['agree']}",
                flush=True,
            )
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(
        dump_json(
            {
                "machine": f"{platform.machine()} 2 cores (shared)",
                "python": platform.python_version(),
                "timeout_s": args.timeout,
                "backends": BACKENDS,
                "rows": rows,
            }
        ),
        encoding="utf-8",
    )
    plot(rows, out.with_suffix(".png"))
    print(f"wrote {out} and {out.with_suffix('.png')}")
    return 0 if all(r["agree"] for r in rows) else 1  # an incomplete (timed-out) row is not a disagreement


def cpu_s() -> float:
    """CPU seconds of this process and of its waited-for children (SymK, the FD driver, a
    forked clingo): `plans(k)`'s CPU is the difference around the call."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def plot(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    markers = {"clingo": "o", "up:symk": "s", "fd-lawler": "^"}
    for inst in dict.fromkeys(r["instance"] for r in rows):
        rs = [r for r in rows if r["instance"] == inst]
        for (b, marker), color in zip(markers.items(), ("C0", "C1", "C2")):
            ax.plot(
                [r["k"] for r in rs],
                [r[f"{b}_s"] for r in rs],
                marker=marker,
                color=color,
                linestyle=("-", "--", ":", "-.")[list(dict.fromkeys(r["instance"] for r in rows)).index(inst) % 4],
                label=f"{b} {inst} ({rs[0]['locations']} loc)",
            )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("k (plans requested)")
    ax.set_ylabel("wall time of plans(k) [s]")
    ax.set_title("Top-k: SymK vs clingo cost levels vs FD-Lawler (2 shared cores)")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)


if __name__ == "__main__":
    raise SystemExit(main())
