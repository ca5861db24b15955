"""The solver benchmarks as selections of the one suite runner (`s3o bench run`).

A solver benchmark (`bench_optimal`, `bench_tidy`, `bench_home_solvers`, `bench_scale`,
`bench_topk`) is a `Comparison`: instances of a suite (the committed `domains/bench`, or a
synthetic suite generated for the run with `--generate`) and passes of backends with a limit
each. Every pass is `s3o_compile.bench.run.run_suite`: each run in a fresh spawned worker,
the limit in CPU seconds of the solver's process tree, memory and status as in the solver
comparison (`examples/solver-comparison`), so these numbers and the comparison's are one
measurement. The benchmark prints one table row per run (gap: cost over the best known, the
suite's or the best any run found) and writes the rows to `benchmarks/results/<name>.json`;
it fails (exit 1) when two backends prove different optima, when a backend fails (status
`error`, or its worker died), or, with `--ks`, when a backend's plan costs are not the first
backend's (the reference) in order.
"""

from __future__ import annotations

import argparse
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from benchmarks.harness import ROOT, Table, span, write
from s3o_compile.bench.run import run_suite, select
from s3o_compile.bench.solvers import split_names
from s3o_compile.io.jsonread import read_json_file

SUITE = ROOT / "domains" / "bench"
GENERATED_PROOF_S = 1.0  # a generated suite's best known costs: mostly the local-search bound


@dataclass(frozen=True)
class Pass:
    """Backends run with one CPU limit on the instances of `min_locations` to `max_locations`."""

    backends: tuple[str, ...]
    timeout: float
    min_locations: int = 0
    max_locations: int = 10**6


@dataclass(frozen=True)
class Comparison:
    passes: tuple[Pass, ...]
    instances: str = ""  # comma-separated family/pNN; "" = every instance of `families`
    families: str = ""  # "" = every family
    max_locations: int | None = None
    generate: str = ""  # sizes of a synthetic suite generated for the run, instead of --suite
    per_size: int | None = None
    ks: str = ""  # top-k: the numbers of plans asked for


def add_options(p: argparse.ArgumentParser, c: Comparison) -> None:
    """The options of a solver benchmark, with `c`'s defaults."""
    p.add_argument("--suite", type=Path, default=SUITE, help="a suite of `s3o bench generate` (default domains/bench)")
    p.add_argument("--generate", default=c.generate, help="sizes of a synthetic suite made for this run (not --suite)")
    p.add_argument("--seed", type=int, default=0, help="generator seed of --generate (default 0)")
    p.add_argument("--instances", default=c.instances, help="comma-separated family/pNN (default: all)")
    p.add_argument("--families", default=c.families, help="comma-separated families (default: all)")
    p.add_argument("--max-locations", type=int, default=c.max_locations, help="largest instance (start included)")
    p.add_argument("--per-size", type=int, default=c.per_size, help="instances per family and size")
    p.add_argument("--timeout", type=float, default=None, help="CPU seconds per run for every pass")
    p.add_argument("--backends", default=None, help="one pass of these backends instead of the preset's")
    p.add_argument("--jobs", type=int, default=1, help="runs in parallel (default 1: clean timings)")
    if c.ks:
        p.add_argument("--ks", default=c.ks, help=f"numbers of plans asked for (default {c.ks})")


def passes(args: argparse.Namespace, c: Comparison) -> list[Pass]:
    todo = list(c.passes)
    if args.backends:
        todo = [Pass(tuple(split_names(args.backends)), todo[0].timeout)]
    if args.timeout is not None:
        todo = [Pass(p.backends, args.timeout, p.min_locations, p.max_locations) for p in todo]
    return todo


def compare(
    args: argparse.Namespace,
    c: Comparison,
    name: str,
    figure: Callable[[list[dict[str, Any]], Path], None] | None = None,
    summary: Callable[[list[dict[str, Any]]], dict[str, Any]] | None = None,
) -> int:
    """Run the comparison, print its table, write its JSON with `summary(rows)` (printed too)
    and `figure(rows, --out with .png)`."""
    with tempfile.TemporaryDirectory(prefix=f"s3o-bench-{name}-") as tmp:
        suite = args.suite
        if args.generate:
            from s3o_compile.bench.suite import generate_suite

            suite = Path(tmp) / "suite"
            sizes = tuple(span(args.generate))
            generate_suite(suite, sizes, args.per_size or 2, args.seed, ("synthetic",), prove_s=GENERATED_PROOF_S)
        meta = read_json_file(suite / "instances.json")["instances"]
        names, families = split_names(args.instances), split_names(args.families)
        index = select(meta, None if args.generate else args.per_size, names, families, args.max_locations)
        ks = span(args.ks) if c.ks else [None]
        rows: list[dict[str, Any]] = []
        out = Table("instance", "loc.", "backend", "plans/k", "limit s", "status", "cost", "gap %", "CPU s", "wall s")
        for i, p in enumerate(passes(args, c)):
            names = [r["instance"] for r in index if p.min_locations <= r["locations"] <= p.max_locations]
            for k in ks:
                if not names:
                    continue
                done = run_suite(
                    suite, p.backends, p.timeout, args.jobs, out=Path(tmp) / f"pass{i}", instances=names, top_k=k
                )
                rows += [r | {"timeout_s": p.timeout, "pass": i} for r in done]
        best = best_costs(rows, {r["instance"]: r for r in index})
        for r in rows:
            r["best_known"] = best.get(r["instance"])
            r["gap_pct"] = None if r["cost"] == "" else round(100.0 * (r["cost"] / r["best_known"] - 1), 2)
            out.add(
                *(r["instance"], r["locations"], r["backend"], top_k_cell(r), r["timeout_s"], r["status"]),
                *(r["cost"], r["gap_pct"], r["cpu_time_s"], r["wall_time_s"]),
            )
        disagree = disagreements(rows)
        failed = [f"{r['instance']} {r['backend']}: {r['status']}" for r in rows if r["status"] in ("error", "killed")]
        for line in [f"DISAGREE {d}" for d in disagree] + [f"FAILED {f}" for f in failed]:
            print(line)
        extra = summary(rows) if summary is not None else {}
        for key, value in extra.items():
            print(f"{key}: {value}")
        suite_name = f"generated synthetic {args.generate}, seed {args.seed}" if args.generate else str(suite)
        doc = {"benchmark": name, "suite": suite_name, "passes": [vars(p) for p in passes(args, c)], "rows": rows}
        write(args.out, doc | extra | {"disagreements": disagree, "failed": failed, "cpu_limit": True})
        if figure is not None:
            figure(rows, args.out.with_suffix(".png"))
    return 1 if disagree or failed else 0


def top_k_cell(row: dict[str, Any]) -> str | None:
    return f"{len(row['plan_costs'])}/{row['top_k']}" if "plan_costs" in row else None


def best_costs(rows: list[dict[str, Any]], index: dict[str, dict[str, Any]]) -> dict[str, int]:
    """instance -> the lowest of the suite's best known cost and every run's cost."""
    best: dict[str, int] = {}
    for r in rows:
        known = index[r["instance"]].get("best_known_cost")
        costs = [c for c in (known, r["cost"], best.get(r["instance"])) if c not in ("", None)]
        if costs:
            best[r["instance"]] = min(costs)
    return best


def disagreements(rows: Sequence[dict[str, Any]]) -> list[str]:
    """Proven optima that differ on one instance; with top-k, plan costs that are not the
    reference's (the first backend of the pass, per instance and k) in order."""
    out = []
    for inst in dict.fromkeys(r["instance"] for r in rows):
        proved = {r["cost"] for r in rows if r["instance"] == inst and r["optimal"]}
        if len(proved) > 1:
            out.append(f"{inst}: proven optima {sorted(proved)}")
    for r in (r for r in rows if "plan_costs" in r):
        key = (r["instance"], r["top_k"], r["pass"])
        ref = next(x for x in rows if (x["instance"], x.get("top_k"), x["pass"]) == key)
        n = min(len(r["plan_costs"]), len(ref["plan_costs"]))  # the plans both returned within the limit
        if r["plan_costs"][:n] != ref["plan_costs"][:n]:
            out.append(f"{r['instance']} k={r['top_k']}: {r['backend']} {r['plan_costs']} vs {ref['backend']}")
    return out


def benchmark(
    name: str, c: Comparison, **hooks: Any
) -> tuple[Callable[[argparse.ArgumentParser], None], Callable[[argparse.Namespace], int]]:
    """The harness's `options` and `run` of the solver benchmark `name` (`hooks`: `compare`'s)."""
    return (lambda p: add_options(p, c)), (lambda args: compare(args, c, name, **hooks))
