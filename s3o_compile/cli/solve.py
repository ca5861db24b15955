"""`s3o solve DIR`: run a symbolic backend on compiled partitions, write `sas_plan` files.

DIR is a partition folder (`domains/<scene>/k1`) or a scene folder holding `k1`..`kK`.
Plans are written in Fast Downward's format, by default in the current folder as Fast
Downward's driver does (`sas_plan`, or `sas_plan.1`..`sas_plan.N` with `--n N`; `kX.sas_plan`
for a scene folder), never into the input folder; `--out FILE` names the file for a single
partition, and a folder (`OUT/<kX>.sas_plan[.i]`) for a scene folder.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from s3o_compile.cli import types as T
from s3o_compile.errors import ExitCode, InputError, SolverError
from s3o_compile.io.output import check_file_target, ensure_folder, write_text_atomic

# The backends, the emitters and the scene model are imported where they are used, not here:
# building the parser (`s3o solve --help`, the umbrella) then imports no numpy, shapely or solver.
if TYPE_CHECKING:
    from s3o_compile.backends import SymbolicPlan


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "solve", help="solve compiled partitions with a symbolic backend (clingo, fd:<alias>, up:<engine>)"
    )
    p.add_argument("dir", type=Path, help="a partition folder (k1) or a compiled scene folder (all k)")
    p.add_argument("--backend", default="clingo", help="clingo (default), fd, fd:<alias or search>, up:<engine>")
    p.add_argument("--n", type=T.count(1, 1000), default=1, help="number of distinct plans, cheapest first (default 1)")
    p.add_argument(
        "--timeout", type=T.seconds(), default=60.0, help="seconds per partition, at most one day (default 60)"
    )
    p.add_argument("--validate", action="store_true", help="validate every plan with unified-planning against the PDDL")
    p.add_argument("--out", type=Path, default=None, help="plan file (one partition) or folder (scene folder)")
    p.set_defaults(handler=cmd_solve)


def partitions(folder: Path) -> list[Path]:
    """The partition folders under `folder`, best rank first: `folder` itself when it holds a
    `task.json` (file or not: a folder there is reported by `load_task_dir`), else the
    partitions its manifest lists (each must exist), else `k1`..`kK` with no rank missing."""
    from s3o_compile.emit.manifest import MANIFEST, partition_dirs, read_manifest

    if not folder.is_dir():
        raise InputError(f"{folder}: no such folder")
    if os.path.lexists(folder / "task.json"):
        return [folder]
    if os.path.lexists(folder / MANIFEST):
        return [folder / d for d in partition_dirs(folder, read_manifest(folder))]
    ks = sorted((d for d in folder.iterdir() if re.fullmatch(r"k[1-9][0-9]*", d.name)), key=lambda d: int(d.name[1:]))
    if not ks:
        raise InputError(f"{folder}: neither a partition folder (task.json) nor a scene folder with k1..kK")
    for rank, d in enumerate(ks, 1):
        if d.name != f"k{rank}":
            raise InputError(
                f"{folder / f'k{rank}'}: partition missing (the scene folder has {', '.join(k.name for k in ks)})"
            )
    return ks


def plan_paths(part: Path, n: int, out: Path | None, many: bool) -> list[Path]:
    if out is None:  # the current folder, as Fast Downward's driver does; never the input folder
        base = Path(f"{part.name}.sas_plan" if many else "sas_plan")
    elif many:
        ensure_folder(out)
        base = out / f"{part.name}.sas_plan"
    else:
        base = out
    return [base] if n == 1 else [base.with_name(f"{base.name}.{i}") for i in range(1, n + 1)]


def cmd_solve(args: argparse.Namespace) -> int:
    from s3o_compile.backends import ERROR, get_backend
    from s3o_compile.backends.sas_plan import write_sas_plan
    from s3o_compile.backends.taskfiles import load_task_dir

    if args.n < 1:
        raise InputError(f"--n: must be >= 1, got {args.n}")
    if not args.timeout > 0:
        raise InputError(f"--timeout: must be > 0, got {args.timeout:g}")
    parts = partitions(args.dir)
    backend = get_backend(args.backend)
    worst = ExitCode.OK
    loaded = [load_task_dir(part) for part in parts]  # every partition checked before any is solved
    targets = [plan_paths(part, args.n, args.out, len(parts) > 1) for part in parts]
    for path in (p for paths in targets for p in paths):
        check_file_target(path)  # an unusable --out fails before any solving
    outputs: list[tuple[Path, str]] = []  # written once every partition is solved: --out complete or absent
    for part, tf, paths in zip(parts, loaded, targets):
        plans = backend.plans(tf, args.n, args.timeout) if args.n > 1 else [backend.solve(tf, args.timeout)]
        if args.validate:
            plans = [_validated(tf.dir, p) for p in plans]
        for i, (plan, path) in enumerate(zip(plans, paths), 1):
            cost = "-" if plan.cost is None else plan.cost
            print(
                f"{part.name} plan {i}: {plan.status} cost {cost} time {plan.wall_time_s:.3f}s backend {backend.name}"
            )
            if plan.steps and plan.status != ERROR:
                bins = tf.task.capacity is not None
                text = write_sas_plan(plan.steps, plan.cost, tf.names, bin_levels=bins, after=dict(tf.task.after))
                outputs.append((path, text))
            worst = max(worst, _exit_code(plan))
    held = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGTERM, signal.SIGINT})
    try:  # a few small files: SIGTERM and SIGINT wait until all of them are written
        for path, text in outputs:
            write_text_atomic(path, text)
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)
    if worst == ExitCode.SOLVER_FAILURE:
        raise SolverError(f"{args.backend}: a solve timed out or failed (see the lines above)")
    if worst == ExitCode.NO_PLAN:
        print("error: no plan exists for at least one partition", file=sys.stderr)
    return int(worst)


def _validated(folder: Path, plan: SymbolicPlan) -> SymbolicPlan:
    if not plan.steps:
        return plan
    from s3o_compile.backends import ERROR, SymbolicPlan
    from s3o_compile.backends.up_backend import validate

    ok, cost, reason = validate(folder, plan.steps)
    if ok and cost == plan.cost:
        return plan
    why = reason if not ok else f"cost mismatch: backend says {plan.cost}, validator {cost}"
    return SymbolicPlan(
        ERROR, plan.steps, plan.cost, plan.wall_time_s, plan.backend, plan.stats, f"validation failed: {why}"
    )


def _exit_code(plan: SymbolicPlan) -> ExitCode:
    return plan.status.exit_code  # 0 solved, 3 proven unsolvable, 4 anything else (timeout, error, gave up)
