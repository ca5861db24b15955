"""`s3o-ground DOMAINS_DIR/<scene> --method M --out PLAN.json` (also `s3o ground`): run the TAMP
search on a compiled scene folder and write an `s3o-plan/1` file.

Exit codes (DEVELOPERS.md): 0 ok, 2 bad input, 3 no plan, 4 solver failure or timeout.
`--iterations N` runs exactly N iterations (byte-identical plan for one seed, any
`--workers`); otherwise the command returns within `--budget` seconds of wall time counted
from its start (default: the scene's `params.budget_s`, 300 s): no grounding starts that
would end after it, except the first one (there is always a plan), so only a budget shorter
than start-up + loading + one grounding is overrun. The plan records its `timing` and why it
stopped (`statistics.stopped`: budget, converged, max_iterations).

Stopping rule (budget mode): the search ends once what further groundings could still add
is below `--tolerance` (default 0.5, in utility units: lambda = 150 per expected pickup).
Every task-level plan has an upper bound of its utility (the best poses for its pickups
with straight-line legs, solved exactly over the regions' pixels: a geodesic is never
shorter than the segment); plans are grounded best bound first, a plan whose bound is at
most the best utility found + tolerance is never grounded again (proven), and any other is
restarted until its best grounding plus the gap to its second best is within the tolerance
of the best utility (empirical: for the best plan, two restarts agree within the tolerance).
In budget mode every GROP* grounding (CMA-ES) is then climbed to its local optimum over
one-pixel moves of single visits (CMA-ES's 200 samples stop 1-6 utility short of it, where
its restarts agree: the rule alone lost 1 % on 2 of 20 generated restaurants); `--iterations`
grounds with CMA-ES alone, as the paper (and the evaluation's committed rows).
The plan records the provable remaining gain (`statistics.stopping.gain_bound`). `--patience N` also stops once
N consecutive groundings have not raised the best utility by more than 0.01 (a backstop
for samplers whose restarts never agree: GROP, PETLON). `--tolerance off` keeps only the
patience rule, counted in iterations as before (40 iterations, each a partition's plans);
`--tolerance off --patience 0` uses the whole budget. Measured against long searches:
`python -m benchmarks stopping` (docs/performance.md). On a terminal, stderr shows a
progress bar (seconds used, iterations, best utility, time left).
"""

from __future__ import annotations

import argparse
import logging
import math
import sys
from pathlib import Path

from s3o_compile.cli import types as T
from s3o_compile.cli.common import Parser, cli_main
from s3o_compile.errors import InputError
from s3o_compile.io.output import write_text_atomic
from s3o_ground.budget import CONVERGED_EPSILON, CONVERGED_PATIENCE
from s3o_ground.stopping import DEFAULT_TOLERANCE
from s3o_ground.tamp import BUILTIN_BACKEND, DEFAULT_PLANS, METHODS

log = logging.getLogger(__name__)
DEFAULT_BACKEND = "clingo"


def add_search_arguments(parser: argparse.ArgumentParser) -> None:
    """The search options shared by `s3o ground` and `s3o run`."""
    parser.add_argument(
        "--method", required=True, choices=list(METHODS), help="planning method (the paper's Sec. VI-A)"
    )
    parser.add_argument(
        "--backend",
        default=DEFAULT_BACKEND,
        help=f"symbolic backend (default {DEFAULT_BACKEND}; '{BUILTIN_BACKEND}' = built-in exact visit orders)",
    )
    parser.add_argument(
        "--plans",
        type=T.count(1, 10_000),
        default=DEFAULT_PLANS,
        help=f"task-level plans per state space (default {DEFAULT_PLANS})",
    )
    parser.add_argument(
        "--budget",
        type=T.seconds(),
        default=None,
        help="wall-clock seconds from the command's start until the plan is written, start-up and "
        "loading (s3o run: compiling) included, at most one day (default: the scene's budget_s, "
        "the paper's 300); the search ends sooner once converged (see --tolerance, --patience)",
    )
    parser.add_argument(
        "--patience",
        type=T.count(0),
        default=CONVERGED_PATIENCE,
        help=f"with a budget, also stop once this many consecutive groundings (with --tolerance off: "
        f"iterations) have not raised the best utility by more than {CONVERGED_EPSILON}; 0 = never "
        f"(default {CONVERGED_PATIENCE})",
    )
    parser.add_argument(
        "--tolerance",
        type=tolerance,
        default=DEFAULT_TOLERANCE,
        help=f"with a budget, stop once no grounding can add more than this utility: proven by each plan's "
        f"upper bound, or estimated from two or more restarts of the plan (CMA-ES, then a one-pixel "
        f"climb; the best plan's agree within it); 'off' = the patience rule alone (default {DEFAULT_TOLERANCE})",
    )
    parser.add_argument(
        "--iterations", type=T.count(), default=None, help="run exactly N iterations (reproducible; overrides --budget)"
    )
    parser.add_argument("--seed", type=T.seed, default=0, help="seed of the search, 0 <= SEED < 2**32 (default 0)")
    parser.add_argument("--workers", type=T.count(1, 1024), default=None, help="worker processes (default: all CPUs)")
    parser.add_argument(
        "--timeout",
        type=T.seconds(),
        default=60.0,
        help="symbolic solver timeout per state space, seconds (at most one day)",
    )


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("folder", type=Path, help="compiled scene folder DOMAINS_DIR/<scene> (from s3o-compile)")
    add_search_arguments(parser)
    parser.add_argument("--out", type=T.output_file, required=True, help="s3o-plan/1 file to write")
    parser.add_argument(
        "--trace-samples", type=T.output_file, default=None, help="PNG of the CMA-ES samples (the paper's Fig. 4)"
    )
    parser.add_argument("-v", "--verbose", action="count", default=0)


def tolerance(text: str) -> float | None:
    """`--tolerance`: utility units >= 0 (finite), or `off` (None: the patience rule alone)."""
    if str(text).strip().lower() == "off":
        return None
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of utility units or 'off', got {text!r}") from None
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0 or 'off', got {text!r}")
    return value


def register(subparsers: argparse._SubParsersAction) -> None:
    """Mount as `s3o ground` in the umbrella command."""
    parser = subparsers.add_parser("ground", help="ground a compiled scene into a task-motion plan (s3o-plan/1)")
    add_arguments(parser)
    parser.set_defaults(handler=cmd_ground)


def check_search_arguments(args: argparse.Namespace) -> None:
    if args.budget is not None and not args.budget > 0:
        raise InputError(f"--budget: must be > 0 seconds, got {args.budget:g}")
    if args.iterations is not None and args.iterations < 1:
        raise InputError(f"--iterations: must be at least 1, got {args.iterations}")
    if args.plans < 1:
        raise InputError(f"--plans: must be at least 1, got {args.plans}")
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers: must be at least 1, got {args.workers}")
    if not args.timeout > 0:
        raise InputError(f"--timeout: must be > 0 seconds, got {args.timeout:g}")


def ground_folder(folder: Path, args: argparse.Namespace, out: Path, trace: Path | None = None):
    """Load, search, write the plan (and the Fig. 4 image); returns the plan."""
    from s3o_ground.budget import Progress, command_deadline
    from s3o_ground.context import GroundingContext
    from s3o_ground.tamp import plan_tamp

    check_search_arguments(args)
    ctx = GroundingContext.load(folder)
    record = trace is not None
    budget = ctx.scene.params.budget_s if args.budget is None else args.budget
    deadline = command_deadline(budget)  # counted from the process start: the budget covers the whole command
    bar = Progress(deadline, args.iterations, desc=f"{ctx.scene.name} {args.method}")
    try:
        plan, grounding = plan_tamp(
            ctx,
            args.method,
            backend=args.backend,
            n_plans=args.plans,
            iterations=args.iterations,
            budget_s=budget,
            seed=args.seed,
            workers=args.workers,
            timeout_s=args.timeout,
            record=record,
            deadline=deadline,
            patience=getattr(args, "patience", CONVERGED_PATIENCE),
            on_progress=bar.update,
            tolerance=getattr(args, "tolerance", DEFAULT_TOLERANCE),
        )
    finally:
        bar.close()
    write_text_atomic(out, plan.dumps())
    if trace is not None:
        from s3o_ground.figures import write_samples_figure

        write_samples_figure(trace, ctx, grounding)
    return plan


def cmd_ground(args: argparse.Namespace) -> int:
    plan = ground_folder(args.folder, args, args.out, args.trace_samples)
    print(
        f"{plan.scene}: {plan.method} k{plan.partition_rank} utility {plan.utility:.1f}, "
        f"{plan.gotos} gotos, expected collected {plan.expected_collected:.2f}, "
        f"estimated time {plan.estimated_execution_time_s:.1f} s -> {args.out}"
    )
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = Parser(prog="s3o-ground", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_arguments(parser)
    return cli_main(parser, argv, cmd_ground)


if __name__ == "__main__":
    sys.exit(main())
