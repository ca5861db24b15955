"""Maps and geodesics on generated restaurants (issue 2): map construction <= 0.2 s and
10,000 geodesic length queries <= 1 s after map construction; the visibility-graph index
build is reported separately (it is paid once per map, on the first query).

`python -m benchmarks maps [--seeds 0-4] [--queries 10000] [--out benchmarks/results/maps.json]`
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import scipy
import shapely

from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.world.geodesic import Geodesic
from s3o_compile.world.maps import OccupancyMap, navigation_map, true_map

MAP_TARGET_S = 0.2
QUERY_TARGET_S = 1.0
DEFAULT_OUT = Path(__file__).parent / "results" / "maps.json"


def _best_of(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """Fastest of `repeats` runs (the least disturbed by other load) and the last result."""
    best, result = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t0)
    return best, result


def _free_points(occ: OccupancyMap, n: int, rng: np.random.Generator) -> np.ndarray:
    """`n` random free base positions, anywhere inside free pixels (not only at centres)."""
    free = np.argwhere(~occ.blocked)
    px = free[rng.integers(len(free), size=n)]
    return occ.frame.to_world(*px.T) + rng.uniform(-0.49, 0.49, (n, 2)) * occ.frame.resolution


def measure(seed: int, kind: str, queries: int) -> dict[str, Any]:
    """One restaurant, one map kind: the timings and what the queries found."""
    scene = generate_restaurant(seed)
    build = navigation_map if kind == "navigation" else true_map
    map_s, occ = _best_of(lambda: build(scene), 3)
    index_s, g = _best_of(lambda: _indexed(occ), 3)
    rng = np.random.default_rng(seed)
    a, b = _free_points(occ, queries, rng), _free_points(occ, queries, rng)
    query_s, lengths = _best_of(lambda: g.lengths(a, b), 3)
    single = min(1000, queries)
    single_s, _ = _best_of(lambda: [g.length(a[i], b[i]) for i in range(single)], 1)
    npath = min(200, queries)
    path_s, paths = _best_of(lambda: [g.path(a[i], b[i]) for i in range(npath)], 1)
    poly = np.array([np.hypot(*np.diff(p, axis=0).T).sum() if len(p) else np.inf for p in paths])
    same = np.isclose(poly, lengths[:npath], atol=1e-9) | (np.isinf(poly) & np.isinf(lengths[:npath]))
    straight = np.hypot(*(b - a).T)
    finite = np.isfinite(lengths)
    return {
        "seed": seed,
        "map": kind,
        "queries": queries,
        "vertices": int(len(g.index.vertices)),
        "map_s": map_s,
        "index_s": index_s,
        "queries_s": query_s,
        "single_query_us": 1e6 * single_s / single,
        "path_ms": 1e3 * path_s / npath,
        "direct_fraction": float(np.mean(finite & np.isclose(lengths, straight, rtol=0, atol=1e-12))),
        "unreachable_fraction": float(np.mean(~finite)),
        "mean_detour_ratio": float(np.mean(lengths[finite] / np.maximum(straight[finite], 1e-9))),
        "path_equals_length_fraction": float(np.mean(same)),
        "ok": map_s <= MAP_TARGET_S and query_s <= QUERY_TARGET_S,
    }


def _indexed(occ: OccupancyMap) -> Geodesic:
    g = Geodesic(occ)
    _ = g.index  # build now, so that the query timing excludes it
    return g


def _machine() -> dict[str, Any]:
    return {
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "shapely": shapely.__version__,
    }


def _seeds(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks maps", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", default="0-4", help="restaurant seeds, N or A-B (default 0-4)")
    parser.add_argument("--queries", type=int, default=10_000)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    rows = [measure(seed, kind, args.queries) for seed in _seeds(args.seeds) for kind in ("navigation", "true")]
    head = f"{'seed':>4} {'map':>10} {'V':>4} {'map s':>7} {'index s':>8} {f'{args.queries} q s':>9} {'1 q us':>7} {'path ms':>8} {'direct':>7} {'unreach':>7} {'detour':>7} ok"
    print(f"maps + geodesic (targets: map <= {MAP_TARGET_S} s, {args.queries} queries <= {QUERY_TARGET_S} s)")
    print(head)
    for r in rows:
        print(
            f"{r['seed']:>4} {r['map']:>10} {r['vertices']:>4} {r['map_s']:>7.3f} {r['index_s']:>8.3f} {r['queries_s']:>9.3f} "
            f"{r['single_query_us']:>7.0f} {r['path_ms']:>8.2f} {r['direct_fraction']:>7.2f} {r['unreachable_fraction']:>7.3f} "
            f"{r['mean_detour_ratio']:>7.3f} {'yes' if r['ok'] else 'NO'}"
        )
    summary = {key: max(r[key] for r in rows) for key in ("map_s", "index_s", "queries_s")}
    summary["median_queries_s"] = statistics.median(r["queries_s"] for r in rows)
    summary["ok"] = all(r["ok"] for r in rows)
    print(
        f"worst: map {summary['map_s']:.3f} s, index {summary['index_s']:.3f} s, queries {summary['queries_s']:.3f} s"
        f" -> {'all targets met' if summary['ok'] else 'TARGET MISSED'}"
    )
    document = {
        "benchmark": "maps",
        "targets": {"map_s": MAP_TARGET_S, "queries_s": QUERY_TARGET_S, "queries": args.queries},
        "machine": _machine(),
        "rows": rows,
        "summary": summary,
    }
    write_text_atomic(args.out, dump_json(document))
    return 0 if summary["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
