"""`s3o robot check|show|calibrate`: R1's `check` and `show` (s3o_compile.cli.robot) and the
DART calibration of a reachability map (`s3o_exec.calibrate`), which s3o_compile cannot run."""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable
from typing import TYPE_CHECKING

from s3o_compile.cli import robot as compile_robot
from s3o_compile.cli import types as T

if TYPE_CHECKING:
    from s3o_compile.robot.reachability import ReachabilityMap

HELP = "check, show or calibrate a robot (s3o-robot/1 file or shipped name: tiago, pr2, ur5-rmp110)"


def register(subparsers: argparse._SubParsersAction) -> None:
    sub = compile_robot.register(subparsers, help=HELP)
    p = sub.add_parser(
        "calibrate",
        help="measure the robot's reachability map per table height in DART (cached by content hash)",
        description="Measure the share of IK-and-collision successes of base-relative grasps on a polar "
        "grid per table height (DART), cached in $S3O_CACHE/reachability (default the XDG cache folder); "
        "the geometric feasibility model uses the map instead of the reach envelope.",
    )
    compile_robot.add_robot_arguments(p, "to calibrate")
    p.add_argument("--samples", type=T.count(1, 100), default=None, help="grasps per grid cell (default 6)")
    p.add_argument("--seed", type=T.seed, default=None, help="calibration seed (default 0)")
    p.add_argument("--workers", type=T.count(1, 256), default=None, help="local worker processes (default: cores)")
    p.add_argument("--dask", metavar="ADDR", default=None, help="run on the Dask scheduler at ADDR instead")
    p.add_argument("--force", action="store_true", help="recalibrate even if a stored map matches")
    p.set_defaults(handler=cmd_calibrate)
    compile_robot.name_subcommands(sub)


def cmd_calibrate(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from s3o_compile.robot import load_robot
    from s3o_compile.robot.reachability import DEFAULT
    from s3o_exec.calibrate import calibrate

    desc = load_robot(args.robot)
    params = DEFAULT
    if args.samples is not None:
        params = replace(params, samples=args.samples)
    if args.seed is not None:
        params = replace(params, seed=args.seed)
    workers = args.workers or min(os.cpu_count() or 1, 13)
    heights = tuple(args.table_height) if args.table_height else desc.envelope_spec.table_heights
    for h in heights:
        m, stored = calibrate(desc, h, params, workers=workers, dask=args.dask, force=args.force)
        trials = int(m.trials.sum()) if m.trials is not None else 0
        state = "stored" if stored else f"calibrated ({trials} grasps)"
        print(f"{desc.name} table {h:g} m: {state}, {reach_summary(m, desc.envelope(h).bearing_for)}, key {m.key[:16]}")
    return 0


def reach_summary(m: ReachabilityMap, bearing_for: Callable[[float], float | None]) -> str:
    """The reach the geometric model reads (the map along the bearing the base turns to before
    a pick) beside the map's ring straight ahead, where an arm mounted off-centre reaches less."""
    turned = m.along(bearing_for)
    if turned.empty:
        return "unreachable"
    ahead = "unreachable" if m.empty else f"{m.r_min:.2f}-{m.r_max:.2f} m"
    return f"reach {turned.r_min:.2f}-{turned.r_max:.2f} m at the bearing the base turns to (straight ahead {ahead})"
