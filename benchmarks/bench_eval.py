"""Evaluation benchmark: the cost of one `s3o eval` job per method at the default settings,
the extrapolated wall time of the full evaluation (100 tasks x 6 methods x 10 executions on
2 processes), the committed run's recorded wall time, and a rerun of 5 of its jobs.

Run: `python -m benchmarks eval [--sample-tasks N] [--rerun N]`
(prints a table, writes results/eval.json). The machine may be shared: the load average
at the start is recorded with the numbers.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

from benchmarks.harness import ROOT, table, write
from s3o_exec.cli_eval import DEFAULT_ITERATIONS, EVAL_PLANS
from s3o_exec.evaluation import runner
from s3o_exec.evaluation.engines import run_local
from s3o_exec.evaluation.jobs import Settings
from s3o_exec.evaluation.store import read_rows
from s3o_ground.tamp import METHODS

COMMITTED = ROOT / "examples" / "evaluation"
FULL_JOBS = 100 * len(METHODS)


def bench_sample(n_tasks: int, workers: int) -> dict:
    """Run n_tasks x 6 methods at the defaults (seed 1000: not the committed tasks)."""
    settings = Settings(seed=1000, executions=10, iterations=DEFAULT_ITERATIONS, n_plans=EVAL_PLANS)
    ev = runner.Experiment(n_tasks, (5, 7), tuple(METHODS), settings)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.monotonic()
        info = runner.run(Path(tmp), ev, lambda jobs, cb: run_local(jobs, workers, cb), progress=False)
        wall = time.monotonic() - t0
        rows = read_rows(Path(tmp) / "results.csv")
    per_method = {}
    for m in METHODS:
        p = [float(r["planning_time_s"]) for r in rows if r["method"] == m and r["execution"] == "0"]
        per_method[m] = sum(p) / len(p)
    jobs = info["jobs"]
    return {
        "tasks": n_tasks,
        "jobs": jobs,
        "workers": workers,
        "wall_s": wall,
        "s_per_job": wall / jobs,
        "full_estimate_s": wall / jobs * FULL_JOBS,
        "planning_s_per_method": per_method,
    }


def committed_run() -> dict:
    runs = COMMITTED / "runs.jsonl"
    if not runs.exists():
        return {}
    entries = [json.loads(line) for line in runs.read_text().splitlines() if line.strip()]
    rows = read_rows(COMMITTED / "results.csv")
    return {
        "runs": len(entries),
        "wall_s": sum(e["wall_s"] for e in entries),
        "jobs": len({(r["task"], r["method"]) for r in rows}),
    }


def bench_rerun(n: int) -> dict:
    if not (COMMITTED / "results.csv").exists():
        return {}
    keys = runner.choose_jobs(COMMITTED, n, seed=int(time.time()) % 1000)
    t0 = time.monotonic()
    res = runner.rerun(COMMITTED, keys)
    return {
        "jobs": [f"{r['task']}/{r['method']}" for r in res],
        "match": sum(r["match"] for r in res),
        "of": len(res),
        "wall_s": time.monotonic() - t0,
        "differs": {f"{r['task']}/{r['method']}": r["differs"] for r in res if not r["match"]},
    }


QUICK = {"sample_tasks": 1, "rerun": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sample-tasks", type=int, default=2)
    p.add_argument("--rerun", type=int, default=5)
    p.add_argument("--workers", type=int, default=2)


def run(args: argparse.Namespace) -> int:
    load = os.getloadavg()[0]
    sample = bench_sample(args.sample_tasks, args.workers)
    committed, rerun = committed_run(), bench_rerun(args.rerun)
    lines = [
        ("sample jobs (tasks x 6 methods)", sample["jobs"]),
        (f"seconds per job (wall, {sample['workers']} processes)", round(sample["s_per_job"], 2)),
        (f"full evaluation estimate (s, {FULL_JOBS} jobs)", round(sample["full_estimate_s"])),
    ]
    lines += [(f"planning time {m}", round(s, 2)) for m, s in sample["planning_s_per_method"].items()]
    if committed:
        lines.append(("committed run: jobs / total wall (s)", f"{committed['jobs']} / {committed['wall_s']:.0f}"))
    if rerun:
        lines.append(
            ("committed jobs rerun that match", f"{rerun['match']} / {rerun['of']} ({', '.join(rerun['jobs'])})")
        )
    table(("benchmark", "value"), lines)
    write(args.out, {"load_1min_at_start": round(load, 2), "sample": sample, "committed": committed, "rerun": rerun})
    return 0 if not rerun or rerun["match"] == rerun["of"] else 1
