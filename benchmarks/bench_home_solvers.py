"""Solvers on homes (issue 14 item 3): who proves optimality within 60 s, and how close clingo
gets to the best known cost within 10 s, on the committed homes family and on larger homes.

Instances: `domains/bench/homes` p13-p18 (26-46 locations, best known costs in its
`instances.json`) and, with `--homes`, the k1 partition of generated homes
(`generate_home(seed, objects)`, geometric model; 80 objects give 62-65 locations). Each
backend runs through `get_backend(name).solve` in this process (`bench_scale.run`: wall and
CPU time, clingo's child and FD's processes included), one run at a time: clingo 10 s and 60 s,
milp 60 s, FD seq-opt-lmcut 60 s up to `--fd-max` locations. Every plan is replayed by its
backend (`plan_cost`); the gap is to the best known cost (the suite's, or the best any run
found). `first_s` is clingo's first model (its local-search path comes first).

`python -m benchmarks.bench_home_solvers [--instances p13,...,p18] [--homes 80:1,80:2]
 [--fd-max 35] [--out benchmarks/results/home_solvers.json]`
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
from pathlib import Path
from typing import Any

from benchmarks.bench_scale import _home_folder, run
from s3o_compile.bench.measure import instance_folder
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"
DEFAULT_OUT = Path(__file__).parent / "results" / "home_solvers.json"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_home_solvers", description=__doc__.splitlines()[0])
    ap.add_argument("--instances", default="p13,p14,p15,p16,p17,p18")
    ap.add_argument("--homes", default="80:1,80:2", help="objects:seed of generated homes (k1 partition)")
    ap.add_argument("--fd-max", type=int, default=35, help="FD runs up to this many locations")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)
    import scipy.optimize  # noqa: F401  (imported once here, not inside the first timed run)

    known = {i["instance"]: i for i in json.loads((SUITE / "homes" / "instances.json").read_text())["instances"]}
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="s3o-bench-homes-") as tmp:
        cases: list[tuple[str, Path, int, int | None]] = []
        for stem in (s for s in args.instances.split(",") if s):
            meta = known[f"homes/{stem}"]
            (Path(tmp) / stem).mkdir()
            folder = instance_folder(SUITE, f"homes/{stem}", Path(tmp) / stem)
            cases.append((f"homes/{stem}", folder, meta["locations"], meta["best_known_cost"]))
        for spec in (s for s in args.homes.split(",") if s):
            objects, seed = (int(v) for v in spec.split(":"))
            folder, n = _home_folder(objects, seed, Path(tmp))
            cases.append((f"home-o{objects}-s{seed}-k1", folder, n, None))
        for name, folder, n, best in cases:
            todo = [("clingo", 10.0), ("clingo", 60.0), ("milp", 60.0)]
            todo += [("fd:seq-opt-lmcut", 60.0)] if n <= args.fd_max else []
            for backend, limit in todo:
                row = {"instance": name, "locations": n, "suite_best": best, **run(backend, folder, limit)}
                row["first_s"] = row["stats"].get("first_model_s")
                rows.append(row)
                print(
                    f"{name:22} {n:3} {backend:18} {limit:3.0f}s {row['status']:15} {row['cost']!s:>6} "
                    f"first {row['first_s']!s:>7} wall {row['wall_s']:6.2f} cpu {row['cpu_s']:6.2f} load {row['load']}",
                    flush=True,
                )
    for r in rows:
        found = [x["cost"] for x in rows if x["instance"] == r["instance"] and x["cost"] is not None]
        r["best_known"] = min(found + ([r["suite_best"]] if r["suite_best"] else []))
        r["gap_pct"] = None if r["cost"] is None else round(100.0 * (r["cost"] / r["best_known"] - 1), 2)
    print(
        "\n| instance | loc. | backend | limit | status | first model s | cost | gap to best known | wall s | CPU s | load |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        gap = "-" if r["gap_pct"] is None else f"{r['gap_pct']:.2f} %"
        print(
            f"| {r['instance']} | {r['locations']} | {r['backend']} | {r['timeout_s']:.0f} s | {r['status']} | "
            f"{r['first_s'] if r['first_s'] is not None else '-'} | {r['cost']} | {gap} | {r['wall_s']:.2f} | "
            f"{r['cpu_s']:.2f} | {r['load']} |"
        )
    doc = {
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version()},
        "note": "wall times on a shared machine: compare CPU times; load is the 1-minute load average after each run",
        "rows": rows,
    }
    write_text_atomic(args.out, dump_json(doc))
    print(f"\nwrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
