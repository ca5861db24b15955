#! /usr/bin/env python
"""Downward Lab experiment: s3o backends and any unified-planning engine on an s3o bench suite.

One Lab run per (instance, backend): the command is `python -m s3o_compile.bench.measure`
(the function `s3o bench run` runs in its workers, so both report the same statuses and costs)
under Lab's own CPU-time, wall-time and memory limits. Lab's parse step reads the run's
`result.json` and Lab's own `driver.log` (its wall-clock and CPU time of the command, exit
code); the reports are Lab's `AbsoluteReport` as HTML and Markdown (txt2tags "md").

    .venv/bin/python benchmarks/lab/experiment.py --suite domains/bench \\
        --backends clingo,fd:seq-opt-lmcut,fd:lama-first,up:symk-opt --time-limit 60 --all

See benchmarks/lab/README.md for the attributes and where the files land.
"""

from __future__ import annotations

import json
import math
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from downward.reports.absolute import AbsoluteReport
from lab.environments import LocalEnvironment
from lab.experiment import ARGPARSER, Experiment
from lab.parser import Parser
from lab.reports import Attribute, arithmetic_mean, geometric_mean

from s3o_compile.bench.cpuclock import wall_limit_s
from s3o_compile.bench.run import select
from s3o_compile.bench.solvers import split_names
from s3o_compile.bench.workers import cpu_grace_s

HERE = Path(__file__).resolve().parent
SOLVED = ("solved-optimal", "solved")

ATTRIBUTES = [
    Attribute("coverage", absolute=True, min_wins=False),
    Attribute("proven_optimal", absolute=True, min_wins=False),
    Attribute("cost", min_wins=True),
    Attribute("cost_ratio", min_wins=True, function=geometric_mean, digits=3),
    Attribute("wall_time", min_wins=True, function=geometric_mean),
    Attribute("cpu_time", min_wins=True, function=geometric_mean),
    Attribute("solver_memory", min_wins=True, function=arithmetic_mean, digits=1),
    Attribute("expansions", min_wins=True, function=geometric_mean),
    Attribute("lab_wall_clock_time", min_wins=True, function=geometric_mean),
    Attribute("lab_cpu_time", min_wins=True, function=geometric_mean),
    "error",  # the outcome of runs that did not solve (timeout, killed, ...)
]  # also in the properties, not tabled: status, memory_source, peak_process, backend, locations


def parse_result(content: str, props: Any) -> None:
    """result.json (one row of `s3o_compile.bench.measure`) -> Lab properties."""
    try:
        row = json.loads(content)
    except ValueError:
        return  # empty or cut off: the command was killed while writing; `no_result` reports it
    solved = row["status"] in SOLVED
    props["status"] = row["status"]
    props["error"] = row["status"]  # Lab's outcome column: why a run did not solve
    props["coverage"] = int(solved)
    props["proven_optimal"] = int(row["optimal"])
    if solved:
        props["cost"] = row["cost"]
    props["wall_time"] = row["wall_time_s"]
    props["cpu_time"] = row["cpu_time_s"]
    props["solver_memory"] = row["peak_memory_mb"]
    props["memory_source"] = row["memory_source"]
    props["peak_process"] = row.get("peak_process", "")
    if row.get("expanded") not in ("", None):
        props["expansions"] = int(row["expanded"])


def add_cost_ratio(run: dict[str, Any]) -> dict[str, Any]:
    """Fetch filter: plan cost / the suite's best known cost (static properties are only
    merged with the parsed ones when Lab fetches the runs)."""
    if run.get("cost") is not None and run.get("best_known_cost"):
        run["cost_ratio"] = run["cost"] / run["best_known_cost"]
    return run


def no_result(content: str, props: Any) -> None:
    """A run Lab stopped (time or memory limit) or that crashed writes no result.json."""
    if "coverage" not in props:
        props["coverage"] = 0
        props["proven_optimal"] = 0
        props["status"] = props["error"] = f"killed (exit {props.get('exit_code', '?')})"


def make_parser() -> Parser:
    parser = Parser()
    parser.add_pattern("lab_wall_clock_time", r"solve wall-clock time: (.+)s", type=float, file="driver.log")
    parser.add_pattern("lab_cpu_time", r"solve CPU time: (.+)s", type=float, file="driver.log")
    parser.add_pattern("exit_code", r"solve exit code: (.+)\n", type=int, file="driver.log")
    parser.add_function(parse_result, file="result.json")
    parser.add_function(no_result, file="driver.log")
    return parser


def algorithm_name(backend: str) -> str:
    """Lab names may use letters, digits, '-' and '_' only: `fd:seq-opt-lmcut` -> `fd_seq-opt-lmcut`."""
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in backend)


def build_experiment(
    suite: Path,
    backends: Sequence[str],
    path: Path,
    time_limit: float = 60.0,
    memory_limit: int = 4096,
    processes: int = 1,
    instances: Sequence[str] | None = None,
) -> Experiment:
    """The experiment (not yet run): its steps are build, start, parse, fetch, report-html, report-md."""
    suite = suite.resolve()
    meta = json.loads((suite / "instances.json").read_text())
    rows = [r for r in meta["instances"] if instances is None or r["instance"] in instances]
    exp = Experiment(path=str(path.resolve()), environment=LocalEnvironment(processes=processes))
    exp.add_parser(make_parser())
    exp.set_property("suite", str(suite))
    for row in rows:
        family, _, stem = row["instance"].partition("/")
        for backend in backends:
            run = exp.add_run()
            # The backend's own deadline is the time limit in CPU seconds of its process tree
            # (--cpu-clock; it reports `timeout`), as in `s3o bench run`; Lab's CPU limit (per
            # process, RLIMIT_CPU) and wall limit sit above it, as the bench workers' do.
            run.add_command(
                "solve",
                [
                    sys.executable,
                    "-m",
                    "s3o_compile.bench.measure",
                    str(suite),
                    row["instance"],
                    backend,
                    "--timeout",
                    f"{time_limit:g}",
                    "--cpu-clock",
                    "--out",
                    "result.json",
                ],
                time_limit=math.ceil(time_limit + cpu_grace_s(backend, time_limit)) + 1,
                wall_time_limit=math.ceil(wall_limit_s(time_limit)),
                memory_limit=memory_limit,
            )
            run.set_property("domain", family)
            run.set_property("problem", f"{stem}.pddl")
            run.set_property("algorithm", algorithm_name(backend))
            run.set_property("backend", backend)
            run.set_property("instance", row["instance"])
            run.set_property("locations", row["locations"])
            run.set_property("best_known_cost", row.get("best_known_cost"))
            run.set_property("id", [algorithm_name(backend), family, stem])
    exp.add_step("build", _fresh_build, exp)
    exp.add_step("start", exp.start_runs)
    exp.add_step("parse", exp.parse)
    exp.add_fetcher(name="fetch", filter=add_cost_ratio, merge=False)  # a fresh eval dir, no prompt
    algorithms = [algorithm_name(b) for b in backends]
    for fmt in ("html", "md"):
        exp.add_report(
            AbsoluteReport(attributes=ATTRIBUTES, format=fmt, filter_algorithm=algorithms),
            outfile=f"s3o-{exp.name}.{fmt}",
            name=f"report-{fmt}",
        )
    return exp


def _fresh_build(exp: Experiment) -> None:
    """Lab asks before overwriting an experiment folder; this script rebuilds it without asking."""
    for p in (Path(exp.path), Path(exp.eval_dir)):
        if p.exists():
            shutil.rmtree(p)
    exp.build()


def main() -> None:
    ARGPARSER.add_argument(
        "--suite",
        type=Path,
        default=HERE.parent.parent / "domains" / "bench",
        help="an s3o bench suite (default: domains/bench)",
    )
    ARGPARSER.add_argument(
        "--backends",
        default="clingo,fd:seq-opt-lmcut,fd:lama-first",
        help="comma-separated s3o backends, any up:<engine> included",
    )
    ARGPARSER.add_argument(
        "--per-size",
        type=int,
        default=None,
        help="only the first N instances of each family and size (as s3o bench run)",
    )
    ARGPARSER.add_argument(
        "--max-locations", type=int, default=None, help="only instances of at most N locations (start included)"
    )
    ARGPARSER.add_argument("--instances", default="", help="only these family/pNN, comma-separated")
    ARGPARSER.add_argument("--families", default="", help="only these families, comma-separated")
    ARGPARSER.add_argument("--time-limit", type=float, default=60.0, help="CPU seconds per run (default 60)")
    ARGPARSER.add_argument("--memory-limit", type=int, default=4096, help="MiB per run (default 4096)")
    ARGPARSER.add_argument("--processes", type=int, default=1, help="runs in parallel (default 1: clean timings)")
    ARGPARSER.add_argument(
        "--path",
        type=Path,
        default=HERE / "data" / "s3o",
        help="experiment folder (default benchmarks/lab/data/s3o; results in <path>-eval)",
    )
    args, _ = ARGPARSER.parse_known_args()
    if not (args.suite / "instances.json").is_file():
        sys.exit(f"error: --suite: {args.suite} is not a suite (no instances.json)")
    backends = split_names(args.backends)  # an FD search string's commas stay inside it
    rows = json.loads((args.suite / "instances.json").read_text())["instances"]
    names, families = split_names(args.instances), split_names(args.families)
    instances = [r["instance"] for r in select(rows, args.per_size, names, families, args.max_locations)]
    exp = build_experiment(
        args.suite, backends, args.path, args.time_limit, args.memory_limit, args.processes, instances
    )
    exp.run_steps()


if __name__ == "__main__":
    main()
