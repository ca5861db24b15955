"""Solver comparison: clingo (this project's encoding) vs Fast Downward seq-opt-lmcut.

Synthetic tasks of N locations (s3o_compile.bench.synthetic: random points in a 10 m
room, compiler cost formula), 5 seeds per size; both solvers must prove optimality and agree
on the cost. Also measures the fd backend's per-call overhead (a 2-location task, where the
search itself is instantaneous). Prints a table, writes benchmarks/results/solvers.json.

    .venv/bin/python benchmarks/bench_solvers.py [--sizes 3,5,...] [--seeds 5] [--timeout 60]
"""

from __future__ import annotations

import argparse
import platform
import statistics
from pathlib import Path

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.scene import dump_json

OUT = Path(__file__).parent / "results" / "solvers.json"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="3,5,7,9,12,13,16,20")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--timeout", type=float, default=60.0)
    args = ap.parse_args(argv)
    clingo, fd = get_backend("clingo"), get_backend("fd:seq-opt-lmcut")
    tiny = synthetic_task(2, 0)
    fd.solve(tiny, 30)  # warm the file cache
    overhead = statistics.median(fd.solve(tiny, 30).wall_time_s for _ in range(5))
    rows = []
    print(f"fd per-call overhead (median of 5, 2-location task): {overhead:.3f} s")
    print(
        f"{'N':>3} {'clingo opt':>10} {'clingo mean s':>13} {'clingo max s':>12} {'fd opt':>6} {'fd mean s':>9} {'fd max s':>8} {'ratio':>6} agree"
    )
    for n in (int(s) for s in args.sizes.split(",")):
        runs = []
        for seed in range(args.seeds):
            task = synthetic_task(n, 1000 + seed)
            a, b = clingo.solve(task, args.timeout), fd.solve(task, args.timeout)
            runs.append(
                {
                    "seed": 1000 + seed,
                    "clingo": [a.status, a.cost, round(a.wall_time_s, 4)],
                    "fd": [b.status, b.cost, round(b.wall_time_s, 4)],
                }
            )
        ct = [r["clingo"][2] for r in runs]
        ft = [r["fd"][2] for r in runs]
        row = {
            "locations": n,
            "runs": runs,
            "clingo_optimal": sum(r["clingo"][0] == SOLVED_OPTIMAL for r in runs),
            "fd_optimal": sum(r["fd"][0] == SOLVED_OPTIMAL for r in runs),
            "clingo_mean_s": round(statistics.fmean(ct), 4),
            "clingo_max_s": round(max(ct), 4),
            "fd_mean_s": round(statistics.fmean(ft), 4),
            "fd_max_s": round(max(ft), 4),
            "agree": all(r["clingo"][1] == r["fd"][1] for r in runs if r["clingo"][0] == r["fd"][0] == SOLVED_OPTIMAL),
        }
        rows.append(row)
        print(
            f"{n:>3} {row['clingo_optimal']:>7}/{args.seeds} {row['clingo_mean_s']:>13.3f} {row['clingo_max_s']:>12.3f} "
            f"{row['fd_optimal']:>3}/{args.seeds} {row['fd_mean_s']:>9.3f} {row['fd_max_s']:>8.3f} "
            f"{row['clingo_mean_s'] / row['fd_mean_s']:>6.2f} {row['agree']}",
            flush=True,
        )
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(
        dump_json(
            {
                "machine": f"{platform.machine()} {platform.processor() or ''} 2 cores".strip(),
                "python": platform.python_version(),
                "timeout_s": args.timeout,
                "fd_overhead_s": round(overhead, 4),
                "sizes": rows,
            }
        )
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
