"""Solvers at scale on collect-only tasks (issue 14 item 3): who proves optimality for 10-60
locations within 60 s, and how close each gets to the best known cost within 10 s.

Tasks: `s3o_compile.bench.synthetic.synthetic_task(N, seed)` (N locations, start included,
compiler cost formula) and, with `--homes`, the k1 partition of a generated home
(`generate_home(seed, objects)` compiled with the geometric model). Each backend runs on the
emitted folder through `get_backend(name).solve` in this process, one run at a time; its
wall time and CPU time (this process and its children: clingo and milp run in-process, FD is
a subprocess) are both reported, because on a shared machine the wall time mostly measures
the other load. Every plan is replayed (`plan_cost`) by the backend; the table's gap is the
plan's cost over the best cost any run found (a proven optimum where one exists).

`python -m benchmarks.bench_scale [--sizes 10,16,20,24,30,40,60] [--seeds 0-1]
 [--prove clingo,fd:seq-opt-lmcut,milp] [--quick clingo,fd:lama-first,milp] [--homes 30,60]
 [--out benchmarks/results/scale.json]`
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import tempfile
import time
from pathlib import Path
from typing import Any

from s3o_compile.backends import PlanStatus, get_backend
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.emit import emit_task
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json

DEFAULT_OUT = Path(__file__).parent / "results" / "scale.json"
PROVE_S, QUICK_S = 60.0, 10.0  # issue 14: prove within 60 s; within 5 % of the best known in 10 s
QUICK_MIN = 40  # locations from which the 10 s quality runs are made


def _cpu() -> float:
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def _span(text: str) -> list[int]:
    out: list[int] = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        out += list(range(int(lo), int(hi or lo) + 1))
    return out


def _home_folder(objects: int, seed: int, tmp: Path) -> tuple[Path, int]:
    import logging

    from s3o_compile.compiler import compile_scene
    from s3o_compile.scene.home import generate_home

    logging.getLogger("s3o_compile").setLevel(logging.ERROR)
    scene = generate_home(seed, objects)
    out = tmp / f"home-{objects}-{seed}"
    compile_scene(scene, out, feasibility="geometric")
    k1 = next(out.glob("*/k1"))
    from s3o_compile.backends.taskfiles import load_task_dir

    return k1, len(load_task_dir(k1).task.locations)


def run(backend: str, folder: Path, timeout_s: float) -> dict[str, Any]:
    b = get_backend(backend)
    c0, w0 = _cpu(), time.perf_counter()
    plan = b.solve(folder, timeout_s)
    return {
        "backend": backend,
        "timeout_s": timeout_s,
        "status": plan.status.value,
        "proved": plan.status == PlanStatus.SOLVED_OPTIMAL,
        "cost": plan.cost,
        "wall_s": round(time.perf_counter() - w0, 3),
        "cpu_s": round(_cpu() - c0, 3),
        "load": round(os.getloadavg()[0], 1),
        "stats": {k: v for k, v in plan.stats.items() if isinstance(v, (int, float))},
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_scale", description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="10,16,20,24,30,40,60")
    ap.add_argument("--seeds", default="0-1")
    ap.add_argument("--prove", default="clingo,fd:seq-opt-lmcut,milp", help="optimal backends, 60 s each")
    ap.add_argument("--quick", default="clingo,fd:lama-first,milp", help=f"10 s runs from {QUICK_MIN} locations")
    ap.add_argument("--homes", default="", help="home object counts whose k1 partition is added (e.g. 30,60)")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)
    import scipy.optimize  # noqa: F401  (imported once here, not inside the first timed run)

    prove, quick = [b for b in args.prove.split(",") if b], [b for b in args.quick.split(",") if b]
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="s3o-bench-scale-") as tmp:
        cases: list[tuple[str, Path, int]] = []
        for n in (int(s) for s in args.sizes.split(",")):
            for seed in _span(args.seeds):
                folder = Path(tmp) / f"syn-{n}-{seed}"
                folder.mkdir()
                emit_task(synthetic_task(n, seed), folder)
                cases.append((f"synthetic-n{n:02d}-s{seed}", folder, n))
        for objects in (int(s) for s in args.homes.split(",") if s):
            folder, n = _home_folder(objects, 0, Path(tmp))
            cases.append((f"home-o{objects:02d}-s0-k1", folder, n))
        for name, folder, n in cases:
            todo = [(b, PROVE_S) for b in prove] + ([(b, QUICK_S) for b in quick] if n >= QUICK_MIN else [])
            for backend, limit in todo:
                row = {"instance": name, "locations": n, **run(backend, folder, limit)}
                rows.append(row)
                print(
                    f"{name:24} {backend:20} {limit:4.0f}s {row['status']:15} {row['cost']!s:>6} "
                    f"wall {row['wall_s']:6.2f} cpu {row['cpu_s']:6.2f} load {row['load']}",
                    flush=True,
                )
    best: dict[str, int] = {}
    for r in rows:
        if r["cost"] is not None:
            best[r["instance"]] = min(best.get(r["instance"], r["cost"]), r["cost"])
    for r in rows:
        r["best_known"] = best.get(r["instance"])
        r["gap_pct"] = None if r["cost"] is None else round(100.0 * (r["cost"] / best[r["instance"]] - 1), 2)
    print()
    print("| instance | loc. | backend | limit | proved | wall s | CPU s | cost | gap to best |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        gap = "-" if r["gap_pct"] is None else f"{r['gap_pct']:.2f} %"
        print(
            f"| {r['instance']} | {r['locations']} | {r['backend']} | {r['timeout_s']:.0f} s | "
            f"{'yes' if r['proved'] else 'no'} | {r['wall_s']:.2f} | {r['cpu_s']:.2f} | {r['cost']} | {gap} |"
        )
    doc = {
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version()},
        "note": "wall times on a shared machine: compare CPU times; load is the 1-minute load average after each run",
        "prove_s": PROVE_S,
        "quick_s": QUICK_S,
        "rows": rows,
    }
    write_text_atomic(args.out, dump_json(doc))
    print(f"\nwrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
