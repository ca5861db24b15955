"""Tidy tasks (place goals, capacity, drop-off) against collect-only ones: clingo vs Fast Downward.

Synthetic tasks (`s3o_compile.bench.synthetic`: random points in a 10 m room, the compiler's
cost formula), two seeds per size, each solved by `clingo` and `fd:seq-opt-lmcut` through
`get_backend` on the emitted files with a per-run timeout; the table shows each backend's
wall time and whether it proved optimality, and whether the proved costs agree.

`python -m benchmarks tidy` (defaults), or `python -m benchmarks.bench_tidy [--timeout 60] [--out FILE]`
"""

from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time
from pathlib import Path
from typing import Any

from s3o_compile.backends import PlanStatus, get_backend
from s3o_compile.bench.synthetic import synthetic_task, synthetic_tidy_task
from s3o_compile.emit import emit_task
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json

DEFAULT_OUT = Path(__file__).parent / "results" / "tidy.json"
# (locations incl. start, objects, objects to place, capacity); capacity None and no places = collect-only
SIZES = [
    (5, 6, 0, None),
    (5, 6, 2, 3),
    (7, 8, 0, 3),
    (7, 10, 3, 3),
    (9, 12, 0, None),
    (9, 12, 0, 3),
    (9, 12, 3, 3),
    (11, 14, 4, 4),
    (13, 16, 4, 4),
    (13, 20, 4, 3),
]
BACKENDS = ("clingo", "fd:seq-opt-lmcut")


def run(timeout_s: float, seeds: tuple[int, ...] = (0, 1)) -> list[dict[str, Any]]:
    rows = []
    for n_loc, n_obj, n_place, cap in SIZES:
        for seed in seeds:
            if n_place == 0 and cap is None:
                task = synthetic_task(n_loc, seed, n_obj)
            else:
                task = synthetic_tidy_task(n_loc, seed, n_obj, n_place, cap)
            row: dict[str, Any] = {
                "locations": n_loc,
                "objects": n_obj,
                "place": n_place,
                "capacity": cap,
                "seed": seed,
                "family": "collect" if task.tidy is None else "tidy",
            }
            with tempfile.TemporaryDirectory() as tmp:
                folder = Path(tmp)
                t0 = time.perf_counter()
                emit_task(task, folder)
                row["emit_s"] = round(time.perf_counter() - t0, 3)
                for name in BACKENDS:
                    t0 = time.perf_counter()
                    plan = get_backend(name).solve(folder, timeout_s=timeout_s)
                    row[name] = {
                        "wall_s": round(time.perf_counter() - t0, 3),
                        "status": str(plan.status),
                        "cost": plan.cost,
                    }
            proved = {row[b]["cost"] for b in BACKENDS if row[b]["status"] == PlanStatus.SOLVED_OPTIMAL}
            row["agree"] = len(proved) <= 1
            rows.append(row)
            print(_line(row), flush=True)
    return rows


def _line(row: dict[str, Any]) -> str:
    cells = [
        f"{row['family']:7} n={row['locations']:2} o={row['objects']:2} p={row['place']} "
        f"c={row['capacity'] or '-':>2} s={row['seed']}"
    ]
    for name in BACKENDS:
        r = row[name]
        mark = "opt" if r["status"] == PlanStatus.SOLVED_OPTIMAL else r["status"]
        cells.append(f"{name} {r['wall_s']:7.2f}s {mark:>14} {r['cost']}")
    return " | ".join(cells) + ("" if row["agree"] else "  DISAGREE")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per solver run (default 60)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    rows = run(args.timeout)
    machine = {"cpus": os.cpu_count(), "python": platform.python_version(), "load_1min": os.getloadavg()[0]}
    write_text_atomic(args.out, dump_json({"machine": machine, "timeout_s": args.timeout, "rows": rows}))
    return 0 if all(r["agree"] for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
