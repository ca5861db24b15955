"""`s3o bench generate|run|best-known`: build a solver-comparison suite, run backends on it,
merge what the runs proved into its best known costs."""

from __future__ import annotations

import argparse
from pathlib import Path

from s3o_compile.cli import types as T
from s3o_compile.errors import InputError

# The family names, repeated from `s3o_compile.bench.suite.FAMILIES` so that building the
# parser imports no generator (a test keeps the two equal).
FAMILIES = ("synthetic", "restaurant", "tidy-place", "tidy-capacity", "tidy-both", "homes")


def _ints(text: str, option: str) -> tuple[int, ...]:
    try:
        values = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise InputError(f"{option}: expected comma-separated integers, got {text!r}") from None
    if not values or min(values) < 2:
        raise InputError(f"{option}: sizes must be >= 2")
    return values


def register(subparsers: argparse._SubParsersAction) -> None:
    bench = subparsers.add_parser("bench", help="generate solver-comparison suites and run backends on them")
    sub = bench.add_subparsers(dest="bench_command", required=True, metavar="{generate,run}")
    gen = sub.add_parser("generate", help="write an IPC-layout suite (PDDL + ASP) and instances.json")
    gen.add_argument(
        "--out", type=T.output_folder, required=True, help="suite folder to write (IPC layout: one folder per family)"
    )
    gen.add_argument(
        "--sizes",
        default="3,5,7,9,12,16,20,30,40",
        help="locations per instance (synthetic, tidy-*; start included) / objects (restaurant, homes)",
    )
    gen.add_argument("--per-size", type=T.count(1, 1000), default=5, help="instances per size (default 5)")
    gen.add_argument(
        "--seed", type=T.seed, default=0, help="generator seed (default 0); same seed, byte-identical suite"
    )
    gen.add_argument(
        "--families",
        default="synthetic",
        help=f"comma-separated, of {', '.join(FAMILIES)}; other family folders already in --out are kept "
        "and indexed in its instances.json",
    )
    gen.add_argument(
        "--max-restaurant",
        type=T.count(1, 1000),
        default=7,
        help="largest restaurant (objects) to compile; larger sizes are synthetic only (default 7)",
    )
    gen.add_argument(
        "--prove",
        type=T.seconds(),
        default=20.0,
        help="proof budget per instance and prover (FD seq-opt-lmcut, then clingo) for instances.json (s)",
    )
    gen.set_defaults(handler=cmd_generate)
    run = sub.add_parser("run", help="run backends on a suite: results.csv, report.md, time.png")
    run.add_argument("suite", type=Path, help="a suite folder from `s3o bench generate`")
    run.add_argument(
        "--backends",
        default="clingo,fd:seq-opt-lmcut,fd:lama-first",
        help="comma-separated backend names (commas inside an FD search string's parentheses kept) or the bench's "
        "short names fd:blind, fd:merge-and-shrink, clingo:usc",
    )
    run.add_argument(
        "--timeout",
        type=T.seconds(),
        default=60.0,
        help="CPU seconds per run, of the solver's process tree (default 60)",
    )
    run.add_argument(
        "--jobs",
        type=T.count(1, 1024),
        default=1,
        help="runs in parallel, each in its own process (default 1: clean timings)",
    )
    run.add_argument(
        "--memory", type=T.count(16, 2**24), default=4096, help="memory limit per run in MiB (default 4096)"
    )
    run.add_argument(
        "--per-size",
        type=T.count(1, 1000),
        default=None,
        help="run only the first N instances of each family and size (default: every instance)",
    )
    run.add_argument(
        "--instances", default=None, help="comma-separated family/pNN to run (default: every instance; with --per-size)"
    )
    run.add_argument(
        "--top-k", type=T.count(1, 10_000), default=None, help="ask each backend for K plans (rows gain plan_costs)"
    )
    run.add_argument("--validate", action="store_true", help="validate every plan with unified-planning")
    run.add_argument("--out", type=T.output_folder, default=None, help="result folder (default: the suite)")
    run.set_defaults(handler=cmd_run)
    best = sub.add_parser(
        "best-known", help="merge the proofs and cheaper plans of result CSVs into a suite's instances.json"
    )
    best.add_argument("suite", type=Path, help="a suite folder (with instances.json)")
    best.add_argument("results", nargs="+", help="result CSVs of `s3o bench run`")
    best.set_defaults(handler=cmd_best_known)


def cmd_generate(args: argparse.Namespace) -> int:
    from s3o_compile.bench.suite import generate_suite

    families = tuple(f for f in args.families.split(",") if f)
    bad = [f for f in families if f not in FAMILIES]
    if bad or not families:
        raise InputError(f"--families: unknown family {bad[0] if bad else ''!r} ({', '.join(FAMILIES)})")
    if args.per_size < 1:
        raise InputError("--per-size: must be >= 1")
    path = generate_suite(
        args.out,
        _ints(args.sizes, "--sizes"),
        args.per_size,
        args.seed,
        families,
        max_restaurant=args.max_restaurant,
        prove_s=args.prove,
    )
    print(f"wrote {path}")
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    from s3o_compile.bench.run import run_suite
    from s3o_compile.bench.solvers import bench_backend, split_names

    if not (args.suite / "instances.json").is_file():
        raise InputError(f"{args.suite}: not a suite (no instances.json)")
    backends = split_names(args.backends)
    for b in backends:
        bench_backend(b)  # fail early, naming what to install
    instances = None if args.instances is None else [i for i in args.instances.split(",") if i]
    settings = (args.timeout, args.jobs, args.memory, args.validate, args.out, args.per_size, instances, args.top_k)
    rows = run_suite(args.suite, backends, *settings)
    print(f"{len(rows)} runs; wrote results.csv, report.md, time.png, coverage.png in {args.out or args.suite}")
    return 0


def cmd_best_known(args: argparse.Namespace) -> int:
    from s3o_compile.bench.bestknown import merge, read_results

    if not (args.suite / "instances.json").is_file():
        raise InputError(f"{args.suite}: not a suite (no instances.json)")
    rows = read_results(args.results)
    try:
        changed = merge(args.suite, rows)
    except ValueError as exc:  # a contradiction, or a cost that is not a number
        raise InputError(f"results: {exc}") from None
    print(f"{len(changed)} instances updated")
    return 0
