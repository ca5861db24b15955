"""The committed solver comparison: which solvers run on which instances, under what limits.

Every solver of the comparison on the committed suite (`domains/bench/`), one run per
(instance, solver) in `s3o bench run`'s workers (`s3o_compile.bench.workers`): the limit is
`--cpu` CPU seconds of the solver's process tree, with a wall-clock safety limit of ten times
that (at least 60 s). The strong solvers run on all 135 instances (`milp` on the collect
families only: it refuses tidy tasks); the weaker ones on the smaller sizes only (`WEAK`:
their largest number of locations), where they still finish. Runs go smallest instance first
across families, the anytime planner after the other strong solvers, so a run stopped early
keeps a clean prefix; every row is appended to
`--progress` as it arrives. The report is written from those rows (`--report-only`).

    python examples/solver-comparison/run_comparison.py --part strong --cpu 10 --jobs 1 --progress /tmp/strong.jsonl
    python examples/solver-comparison/run_comparison.py --part weak --cpu 10 --jobs 1 --progress /tmp/weak.jsonl
    python examples/solver-comparison/run_comparison.py --report-only --progress /tmp/strong.jsonl /tmp/weak.jsonl
    python examples/solver-comparison/run_comparison.py --report-only --all-instances --out .../strong-all \
        --report-solvers clingo,fd:seq-opt-lmcut,fd:lama-first,milp --progress /tmp/strong.jsonl /tmp/weak.jsonl
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

SUITE = Path(__file__).resolve().parents[2] / "domains" / "bench"
OUT = Path(__file__).resolve().parent
STRONG = ("clingo", "fd:seq-opt-lmcut", "fd:lama-first", "fd:seq-sat-lama-2011", "milp")
WEAK = {  # solver -> the largest instance (locations) it runs on
    "clingo:usc": 12,
    "fd:merge-and-shrink": 9,
    "fd:blind": 7,
    "up:symk-opt": 9,
    "up:enhsp-opt": 5,
    "up:enhsp": 5,
    "up:tamer": 5,
}
COLLECT = ("synthetic", "restaurant", "homes")
ANYTIME = "fd:seq-sat-lama-2011"  # always runs to the limit: after the others, so a cut-off run loses only it
BACKENDS = STRONG + tuple(WEAK)


def work_list(
    suite: Path, cpu: float, part: str = "all"
) -> tuple[list[tuple[str, str, str, float, bool]], dict[str, dict]]:
    """The runs of `part`, in the order they run (smallest instance first in each group).
    `strong`: the strong solvers on the first instance of each family and size, then on the
    others; `weak`: the weaker solvers on the first instances of their sizes, then the anytime
    planner on the first instances (it always runs to the limit); `all`: both."""
    from s3o_compile.bench.run import select

    rows = json.loads((suite / "instances.json").read_text())["instances"]
    first = {r["instance"] for r in select(rows, 1)}  # the first instance of each family and size
    order = sorted(rows, key=lambda r: (r["locations"], r["objects"], r["instance"]))
    strong = tuple(b for b in STRONG if b != ANYTIME)
    groups = {
        "strong": [(strong, True), (strong, False)],
        "weak": [(tuple(WEAK), True), ((ANYTIME,), True)],
    }
    work = []
    for name in ("strong", "weak") if part == "all" else (part,):
        for backends, firsts in groups[name]:
            for r in order:
                if (r["instance"] in first) != firsts:
                    continue
                for b in backends:
                    if b == "milp" and r["family"] not in COLLECT:
                        continue
                    if b in WEAK and r["locations"] > WEAK[b]:
                        continue
                    work.append((str(suite), r["instance"], b, cpu, False))
    return work, {r["instance"]: r for r in rows}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cpu", type=float, default=10.0, help="CPU seconds per run (default 10)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--memory", type=int, default=4096, help="MiB per run")
    ap.add_argument(
        "--progress", type=Path, nargs="+", required=True, help="JSON lines, one row per finished run (read: several)"
    )
    ap.add_argument("--report-only", action="store_true", help="write the report from --progress, run nothing")
    ap.add_argument("--suite", type=Path, default=SUITE)
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument(
        "--all-instances", action="store_true", help="report every instance run (default: the first of each size)"
    )
    ap.add_argument("--report-solvers", default="", help="comma-separated: report only these (default: all)")
    ap.add_argument("--shard", default="0/1", help="K/N: run every N-th remaining run from the K-th")
    ap.add_argument("--part", choices=("all", "strong", "weak"), default="all", help="which solvers to run")
    args = ap.parse_args()
    work, meta = work_list(args.suite, args.cpu)
    if not args.report_only:
        work = work_list(args.suite, args.cpu, args.part)[0]
        from s3o_compile.bench.workers import run_jobs

        done = set()
        progress = args.progress[0]
        for f in args.progress:  # resume: skip runs already measured (in any of the files)
            if f.exists():
                done |= {(r["instance"], r["backend"]) for r in map(json.loads, f.read_text().splitlines())}
        todo = [w for w in work if (w[1], w[2]) not in done]
        k, n = (int(x) for x in args.shard.split("/"))
        todo = todo[k::n]  # this process's share (two processes, one job each, share a part)
        run_jobs(todo, meta, args.jobs, args.memory, progress=progress)
    from s3o_compile.bench.run import write_results

    rows = [json.loads(l) for p in args.progress for l in p.read_text().splitlines() if l.strip()]
    rows = list({(r["instance"], r["backend"]): r for r in reversed(rows)}.values())  # a run measured twice: the first
    work = work_list(args.suite, args.cpu)[0]
    if not args.all_instances:  # the instances every solver group ran on: the first of each family and size
        firsts = {w[1] for w in work if w[2] == ANYTIME}
        work = [w for w in work if w[1] in firsts]
    key = {(w[1], w[2]): i for i, w in enumerate(work)}
    rows = sorted(
        (r for r in rows if (r["instance"], r["backend"]) in key), key=lambda r: key[r["instance"], r["backend"]]
    )
    names = tuple(args.report_solvers.split(",")) if args.report_solvers else BACKENDS
    rows = [r for r in rows if r["backend"] in names]
    full = json.loads((args.suite / "instances.json").read_text())
    write_results(full, rows, names, args.cpu, args.out)


if __name__ == "__main__":
    main()
