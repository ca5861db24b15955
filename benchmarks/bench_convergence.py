"""Does early stopping lose anything? (issue 15 item 3: `--patience`, s3o_ground.budget)

Runs the deterministic TAMP loop (S3O-GROP*, clingo-free `exhaustive` backend, default 10
plans per partition, 2 workers) for N iterations on generated restaurants, records every
iteration's best key (iteration i depends only on the seed and i, so this is exactly what a
budget run sees, in iteration order), then replays the convergence rule offline: where it
would stop for patience 10 / 20 / 40, and the best there against the best of all N.

`python -m benchmarks convergence [--scenes 0:7:100,1:7:100,3:12:60] [--out benchmarks/results/convergence.json]`
(`--from DIR` re-analyses saved traces instead of running; about 10 min per scene here)
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import os
import platform
import sys
import time
from pathlib import Path
from typing import Any

from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json

DEFAULT_OUT = Path(__file__).parent / "results" / "convergence.json"
PATIENCES = (10, 20, 40)


def trace(seed: int, n_objects: int, iterations: int, workers: int = 2) -> dict[str, Any]:
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.statespace import optimise
    from s3o_ground import tamp
    from s3o_ground.context import GroundingContext

    scene = generate_restaurant(seed, n_objects=(n_objects, n_objects))
    ctx = GroundingContext.from_spaces(optimise(scene))
    sequences = tamp.task_sequences(ctx, "exhaustive", tamp.DEFAULT_PLANS, 60.0)
    tamp._WORKER = tamp._Worker(ctx, tamp.get_method("s3o-grop*"), sequences, 0)
    t0 = time.monotonic()
    try:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            out = [c for c, _ in pool.map(tamp._run, range(iterations), chunksize=1)]
    finally:
        tamp._WORKER = None
    rows = [None if c is None else [c.iteration, c.key, c.utility, c.rank, c.sequence] for c in out]
    return {"scene": scene.name, "objects": n_objects, "N": iterations, "seconds": time.monotonic() - t0, "rows": rows}


def stop_point(keys: list[float | None], patience: int, epsilon: float) -> int | None:
    """Iterations after which `budget.Convergence` stops (None: not within the trace)."""
    from s3o_ground.budget import Convergence

    rule = Convergence(patience=patience, epsilon=epsilon)
    for i, k in enumerate(keys):
        if rule.update(k):
            return i + 1
    return None


def analyse(t: dict[str, Any]) -> dict[str, Any]:
    from s3o_ground.budget import CONVERGED_EPSILON

    rows = t["rows"]
    keys = [r[1] if r else None for r in rows]

    def best(upto: int) -> tuple[float, int]:
        return max(((k, -i) for i, k in enumerate(keys[:upto]) if k is not None))

    full_key, full_i = best(len(keys))
    improvements, top = [], -math.inf
    for i, k in enumerate(keys):
        if k is not None and k > top:
            top = k
            improvements.append({"iteration": i, "key": round(k, 4), "rank": rows[i][3], "sequence": rows[i][4]})
    out = {
        "scene": t["scene"],
        "objects": t["objects"],
        "iterations": t["N"],
        "seconds": round(t["seconds"], 1),
        "improvements": improvements,
        "full_best": round(full_key, 4),
        "full_plan": {"rank": rows[-full_i][3], "sequence": rows[-full_i][4]},
        "stops": [],
    }
    for p in PATIENCES:
        n = stop_point(keys, p, CONVERGED_EPSILON)
        k, i = best(n or len(keys))
        out["stops"].append(
            {
                "patience": p,
                "stops_after": n,
                "best": round(k, 4),
                "loss": round(full_key - k, 6),
                "same_plan": [rows[-i][3], rows[-i][4]] == [rows[-full_i][3], rows[-full_i][4]],
            }
        )
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks convergence")
    parser.add_argument("--scenes", default="0:7:100,1:7:100,3:12:60", help="SEED:OBJECTS:ITERATIONS,...")
    parser.add_argument(
        "--from", dest="source", type=Path, default=None, help="folder of saved trace-*.json to analyse"
    )
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    if args.source is not None:
        traces = [json.loads(p.read_text()) for p in sorted(args.source.glob("trace-*.json"))]
    else:
        traces = [trace(*(int(v) for v in spec.split(":"))) for spec in args.scenes.split(",")]
    results = [analyse(t) for t in traces]
    print(
        f"{'scene':<18} {'obj':>3} {'N':>4} {'last improvement':>16} "
        + " ".join(f"{'stop@p' + str(p):>9} {'loss':>6}" for p in PATIENCES)
    )
    ok = True
    for r in results:
        stops = " ".join(f"{s['stops_after'] or '-':>9} {s['loss']:>6.3f}" for s in r["stops"])
        print(
            f"{r['scene']:<18} {r['objects']:>3} {r['iterations']:>4} {r['improvements'][-1]['iteration']:>16} {stops}"
        )
        ok &= all(s["loss"] == 0 and s["same_plan"] for s in r["stops"] if s["patience"] == max(PATIENCES))
    report = {
        "benchmark": "convergence",
        "machine": {"cpus": os.cpu_count(), "python": sys.version.split()[0], "platform": platform.platform()},
        "method": "s3o-grop*",
        "backend": "exhaustive",
        "scenes": results,
        "default_patience_loses_nothing": ok,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(args.out, dump_json(json.loads(json.dumps(report))))
    print(
        f"{'the default patience loses nothing on these scenes' if ok else 'EARLY STOP LOST UTILITY'}; written {args.out}"
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
