"""Does early stopping lose anything? (issue 15 item 3: `--patience`, s3o_ground.budget)

Runs the deterministic TAMP loop (S3O-GROP*, clingo-free `exhaustive` backend, default 10
plans per partition, 2 workers) for N iterations on generated restaurants, records every
iteration's best key (iteration i depends only on the seed and i, so this is exactly what a
budget run sees, in iteration order), then replays the convergence rule offline: where it
would stop for patience 10 / 20 / 40, and the best there against the best of all N.

`python -m benchmarks convergence [--scenes 0:7:100,1:7:100,3:12:60]`
(`--from DIR` re-analyses saved traces instead of running; about 10 min per scene here)
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import time
from pathlib import Path
from typing import Any

from benchmarks.harness import table, write

PATIENCES = (10, 20, 40)


def trace(seed: int, n_objects: int, iterations: int, workers: int = 2) -> dict[str, Any]:
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.statespace import optimise
    from s3o_ground import tamp
    from s3o_ground.context import GroundingContext

    scene = generate_restaurant(seed, n_objects=(n_objects, n_objects))
    ctx = GroundingContext.from_spaces(optimise(scene))
    sequences = tamp.task_sequences(ctx, "exhaustive", tamp.DEFAULT_PLANS, 60.0)
    tamp._WORKER = tamp.Worker(ctx, tamp.get_method("s3o-grop*"), sequences, 0)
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


QUICK = {"scenes": "0:7:12"}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenes", default="0:7:100,1:7:100,3:12:60", help="SEED:OBJECTS:ITERATIONS,...")
    p.add_argument("--from", dest="source", type=Path, default=None, help="folder of saved trace-*.json to analyse")


def run(args: argparse.Namespace) -> int:
    if args.source is not None:
        traces = [json.loads(p.read_text()) for p in sorted(args.source.glob("trace-*.json"))]
    else:
        traces = [trace(*(int(v) for v in spec.split(":"))) for spec in args.scenes.split(",")]
    results = [analyse(t) for t in traces]
    table(
        ["scene", "obj", "N", "last improvement"] + [f"{c} p{p}" for p in PATIENCES for c in ("stop", "loss")],
        (
            [r["scene"], r["objects"], r["iterations"], r["improvements"][-1]["iteration"]]
            + [v for s in r["stops"] for v in (s["stops_after"], s["loss"])]
            for r in results
        ),
    )
    ok = all(s["loss"] == 0 and s["same_plan"] for r in results for s in r["stops"] if s["patience"] == max(PATIENCES))
    print("the default patience loses nothing on these scenes" if ok else "EARLY STOP LOST UTILITY")
    doc = {"benchmark": "convergence", "method": "s3o-grop*", "backend": "exhaustive", "scenes": results}
    write(args.out, {**doc, "default_patience_loses_nothing": ok})
    return 0 if ok else 1
