"""`s3o solve` as a whole command against the raw solvers on the same files (issue 13 item 5):
goal `s3o solve` within 1.5x of the raw solver's wall time on `domains/restaurant-0001/k1`.

Each command is a fresh process, wall clock from spawn to exit, median of `--repeats`, the
commands taking turns (one run of each per round, so that the load of a shared machine falls
on all alike):
* the raw Fast Downward driver shipped by up-fast-downward (`python <driver> --alias
  seq-opt-lmcut domain.pddl problem.pddl`; the driver wants its options before the files)
  and `s3o solve --backend fd:seq-opt-lmcut`;
* `python -m clingo domain.lp problem.lp` and `s3o solve --backend clingo`;
* the same `solve` subcommand mounted alone (`s3o_compile.cli.solve` on its own parser, no
  umbrella `s3o`), so that the umbrella's own start-up shows as the difference;
* `python -c pass` as the interpreter floor.

Bytecode: every command runs with `PYTHONPYCACHEPREFIX` set to a private temporary folder
and `PYTHONDONTWRITEBYTECODE` unset, after one warm-up run, so every module (ours, the
driver's, the translator's) loads from cached bytecode as after an ordinary `pip install`.
`--bytecode off` keeps the caller's environment instead (this machine's shells set
`PYTHONDONTWRITEBYTECODE=1`: then every run compiles the project's and FD's sources, about
0.1 s of CPU per command). CPU time (user + system of the command and its children) is
reported beside the wall time: on a shared machine it is the steadier figure.

`python -m benchmarks solve [--repeats 5] [--folder domains/restaurant-0001/k1] [--bytecode cached|off]`
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
from pathlib import Path

from benchmarks.harness import ROOT, command, spread, table, write
from s3o_compile.backends.fd_backend import driver

DEFAULT_FOLDER = ROOT / "domains" / "restaurant-0001" / "k1"
TARGET_RATIO = 1.5
SOLVE_ALONE = (
    "import sys; from s3o_compile.cli.common import Parser, run_command; from s3o_compile.cli import solve; "
    "p = Parser(prog='s3o'); solve.register(p.add_subparsers()); a = p.parse_args(sys.argv[1:]); "
    "sys.exit(run_command(a.handler, a))"
)


def once(
    argv: list[str], cwd: Path, ok: tuple[int, ...] = (0,), env: dict[str, str] | None = None
) -> tuple[float, float]:
    """(wall, CPU) seconds of one run of `argv`, CPU = user + system of it and its children."""
    wall, cpu, run = command(argv, cwd, env)
    if run.returncode not in ok:
        raise RuntimeError(f"{' '.join(argv)}: exit {run.returncode}: {(run.stderr or run.stdout).strip()[-300:]}")
    return wall, cpu


REPEATS = 5
QUICK = {"repeats": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--folder", type=Path, default=DEFAULT_FOLDER, help="a compiled partition folder")
    p.add_argument(
        "--bytecode",
        choices=("cached", "off"),
        default="cached",
        help="cached: a private bytecode cache, warmed once (default); off: the caller's environment",
    )


def run(args: argparse.Namespace) -> int:
    py, s3o, fd = sys.executable, str(Path(sys.executable).parent / "s3o"), driver()
    if fd is None:
        print("up-fast-downward is not installed", file=sys.stderr)
        return 2
    folder = args.folder.resolve()
    with tempfile.TemporaryDirectory(prefix="s3o-bench-solve-") as tmp:
        raw = Path(tmp) / "raw"
        raw.mkdir()
        for name in ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp"):
            shutil.copy(folder / name, raw / name)
        cases: list[tuple[str, str, list[str], tuple[int, ...]]] = [
            ("floor", "python -c pass", [py, "-c", "pass"], (0,)),
            (
                "fd",
                "raw FD driver --alias seq-opt-lmcut",
                [py, str(fd), "--alias", "seq-opt-lmcut", "domain.pddl", "problem.pddl"],
                (0,),
            ),
            (
                "fd",
                "s3o solve --backend fd:seq-opt-lmcut",
                [s3o, "solve", str(folder), "--backend", "fd:seq-opt-lmcut"],
                (0,),
            ),
            (
                "fd",
                "solve alone --backend fd:seq-opt-lmcut",
                [py, "-c", SOLVE_ALONE, "solve", str(folder), "--backend", "fd:seq-opt-lmcut"],
                (0,),
            ),
            ("clingo", "raw python -m clingo", [py, "-m", "clingo", "domain.lp", "problem.lp"], (0, 10, 20, 30)),
            ("clingo", "s3o solve --backend clingo", [s3o, "solve", str(folder), "--backend", "clingo"], (0,)),
            (
                "clingo",
                "solve alone --backend clingo",
                [py, "-c", SOLVE_ALONE, "solve", str(folder), "--backend", "clingo"],
                (0,),
            ),
        ]
        env = dict(os.environ)
        if args.bytecode == "cached":
            env.pop("PYTHONDONTWRITEBYTECODE", None)
            env["PYTHONPYCACHEPREFIX"] = str(Path(tmp) / "pycache")
        load = os.getloadavg()[0]
        if args.bytecode == "cached":
            for _, _, cmd, ok in cases:
                once(cmd, raw, ok, env)  # warm-up: writes the bytecode cache
        # round-robin (every command once per round), so that a change in the machine's load
        # during the run falls on all commands alike, not on the ones measured at that moment
        runs: list[list[tuple[float, float]]] = [[] for _ in cases]
        for _ in range(args.repeats):
            for i, (_, _, cmd, ok) in enumerate(cases):
                runs[i].append(once(cmd, raw, ok, env))
        rows = [spread(r) | {"solver": solver, "command": label} for r, (solver, label, _, _) in zip(runs, cases)]
    raw_s = {r["solver"]: r["median_s"] for r in rows if r["command"].startswith("raw")}
    raw_cpu = {r["solver"]: r["cpu_median_s"] for r in rows if r["command"].startswith("raw")}
    load1 = os.getloadavg()[0]
    print(f"{args.repeats} runs each, folder {args.folder}; bytecode {args.bytecode}; load {load:.1f} -> {load1:.1f}")
    for r in rows:
        r["ratio_to_raw"] = round(r["median_s"] / raw_s[r["solver"]], 3) if r["solver"] in raw_s else None
        r["cpu_ratio_to_raw"] = round(r["cpu_median_s"] / raw_cpu[r["solver"]], 3) if r["solver"] in raw_cpu else None
    cols = ("command", "median_s", "min_s", "max_s", "ratio_to_raw", "cpu_median_s", "cpu_ratio_to_raw")
    table(cols, ([r[c] for c in cols] for r in rows))
    met = {
        s: next(r["ratio_to_raw"] for r in rows if r["command"] == f"s3o solve --backend {b}") <= TARGET_RATIO
        for s, b in (("fd", "fd:seq-opt-lmcut"), ("clingo", "clingo"))
    }
    report = {
        "benchmark": "solve",
        "folder": str(args.folder),
        "repeats": args.repeats,
        "bytecode": args.bytecode,
        "load_average_1min": [round(load, 2), round(load1, 2)],
        "target_ratio": TARGET_RATIO,
        "commands": rows,
        "target_met": met,
        "target_met_cpu": {
            s: next(r["cpu_ratio_to_raw"] for r in rows if r["command"] == f"s3o solve --backend {b}") <= TARGET_RATIO
            for s, b in (("fd", "fd:seq-opt-lmcut"), ("clingo", "clingo"))
        },
    }
    print(
        f"target {TARGET_RATIO}x raw: fd {'met' if met['fd'] else 'MISSED'}, clingo {'met' if met['clingo'] else 'MISSED'}"
    )
    write(args.out, report)
    return 0
