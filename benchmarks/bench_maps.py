"""Maps and geodesics on generated restaurants (issue 2): map construction <= 0.2 s and
10,000 geodesic length queries <= 1 s after map construction; the visibility-graph index
build is reported separately (it is paid once per map, on the first query).

`python -m benchmarks maps [--seeds 0-4] [--queries 10000] [--repeats 3]`
"""

from __future__ import annotations

import argparse
import statistics
from typing import Any

import numpy as np
import scipy
import shapely

from benchmarks.harness import best_of, span, table, write
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.world.geodesic import Geodesic
from s3o_compile.world.maps import OccupancyMap, navigation_map, true_map

MAP_TARGET_S = 0.2
QUERY_TARGET_S = 1.0


def _free_points(occ: OccupancyMap, n: int, rng: np.random.Generator) -> np.ndarray:
    """`n` random free base positions, anywhere inside free pixels (not only at centres)."""
    free = np.argwhere(~occ.blocked)
    px = free[rng.integers(len(free), size=n)]
    return occ.frame.to_world(*px.T) + rng.uniform(-0.49, 0.49, (n, 2)) * occ.frame.resolution


def measure(seed: int, kind: str, queries: int, repeats: int = 3) -> dict[str, Any]:
    """One restaurant, one map kind: the timings and what the queries found."""
    scene = generate_restaurant(seed)
    build = navigation_map if kind == "navigation" else true_map
    map_s, occ = best_of(lambda: build(scene), repeats)
    index_s, g = best_of(lambda: _indexed(occ), repeats)
    rng = np.random.default_rng(seed)
    a, b = _free_points(occ, queries, rng), _free_points(occ, queries, rng)
    query_s, lengths = best_of(lambda: g.lengths(a, b), repeats)
    single = min(1000, queries)
    single_s, _ = best_of(lambda: [g.length(a[i], b[i]) for i in range(single)], 1)
    npath = min(200, queries)
    path_s, paths = best_of(lambda: [g.path(a[i], b[i]) for i in range(npath)], 1)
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


REPEATS = 3
QUICK = {"seeds": "0", "queries": 1000, "repeats": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seeds", default="0-4", help="restaurant seeds, N or A-B (default 0-4)")
    p.add_argument("--queries", type=int, default=10_000)


def run(args: argparse.Namespace) -> int:
    rows = [
        measure(seed, kind, args.queries, args.repeats) for seed in span(args.seeds) for kind in ("navigation", "true")
    ]
    print(f"maps + geodesic (targets: map <= {MAP_TARGET_S} s, {args.queries} queries <= {QUERY_TARGET_S} s)")
    cols = ["seed", "map", "vertices", "map_s", "index_s", "queries_s", "single_query_us", "path_ms"]
    cols += ["direct_fraction", "unreachable_fraction", "mean_detour_ratio", "ok"]
    table(cols, ([r[c] for c in cols] for r in rows))
    summary = {key: max(r[key] for r in rows) for key in ("map_s", "index_s", "queries_s")}
    summary["median_queries_s"] = statistics.median(r["queries_s"] for r in rows)
    summary["ok"] = all(r["ok"] for r in rows)
    print(
        f"worst: map {summary['map_s']:.3f} s, index {summary['index_s']:.3f} s, queries {summary['queries_s']:.3f} s"
        f" -> {'all targets met' if summary['ok'] else 'TARGET MISSED'}"
    )
    versions = {"numpy": np.__version__, "scipy": scipy.__version__, "shapely": shapely.__version__}
    targets = {"map_s": MAP_TARGET_S, "queries_s": QUERY_TARGET_S, "queries": args.queries}
    write(args.out, {"benchmark": "maps", "targets": targets, "versions": versions, "rows": rows, "summary": summary})
    return 0 if summary["ok"] else 1
