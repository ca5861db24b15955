"""Evaluation benchmark: the cost of one `s3o eval` job per method at the default settings,
the extrapolated wall time of the full evaluation (100 tasks x 6 methods x 10 executions on
2 processes), the committed run's recorded wall time, and a rerun of 5 of its jobs.

Run: `.venv/bin/python -m benchmarks.bench_eval [--sample-tasks N] [--rerun N]`
(prints a table, writes results/eval.json). The machine may be shared: the load average
at the start is recorded with the numbers.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

from s3o_compile.scene import dump_json
from s3o_exec.cli_eval import DEFAULT_ITERATIONS, EVAL_PLANS
from s3o_exec.evaluation import runner
from s3o_exec.evaluation.engines import run_local
from s3o_exec.evaluation.jobs import Settings
from s3o_exec.evaluation.store import read_rows
from s3o_ground.tamp import METHODS

ROOT = Path(__file__).resolve().parent.parent
COMMITTED = ROOT / "examples" / "evaluation"
OUT = Path(__file__).resolve().parent / "results" / "eval.json"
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


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="bench_eval")
    ap.add_argument("--sample-tasks", type=int, default=2)
    ap.add_argument("--rerun", type=int, default=5)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args(argv)
    load = os.getloadavg()[0]
    sample = bench_sample(args.sample_tasks, args.workers)
    committed, rerun = committed_run(), bench_rerun(args.rerun)
    results = {
        "machine": f"{platform.machine()} {os.cpu_count()} CPUs, Python {platform.python_version()}, load {load:.1f} at start",
        "sample": sample,
        "committed": committed,
        "rerun": rerun,
    }
    print(f"{'benchmark':<44} {'value':>12}")
    print(f"{'sample jobs (tasks x 6 methods)':<44} {sample['jobs']:>12d}")
    print(f"{'seconds per job (wall, %d processes)' % sample['workers']:<44} {sample['s_per_job']:>12.2f}")
    print(f"{'full evaluation estimate (s, 600 jobs)':<44} {sample['full_estimate_s']:>12.0f}")
    for m, s in sample["planning_s_per_method"].items():
        print(f"  planning time {m:<29} {s:>12.2f}")
    if committed:
        print(f"{'committed run: jobs / total wall (s)':<44} {committed['jobs']:>5d} / {committed['wall_s']:.0f}")
    if rerun:
        print(
            f"{'committed jobs rerun that match':<44} {rerun['match']:>5d} / {rerun['of']}  ({', '.join(rerun['jobs'])})"
        )
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(dump_json(results))
    return 0 if not rerun or rerun["match"] == rerun["of"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
