"""`s3o eval` end to end: local pool vs Dask LocalCluster give identical results.csv, and a
run killed midway (SIGKILL of the CLI process) resumes to the same file as an uninterrupted run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from s3o_exec.evaluation import runner
from s3o_exec.evaluation.engines import run_dask, run_local
from s3o_exec.evaluation.jobs import COLUMNS, TIMING_COLUMNS, Settings
from s3o_exec.evaluation.store import identity, read_rows

METHODS = ("s3o-grop", "v-grop")
SETTINGS = Settings(seed=3, executions=2, iterations=1, n_plans=2, feasibility="geometric")
EV = runner.Experiment(n_tasks=3, objects=(5, 5), methods=METHODS, settings=SETTINGS)
CLI = [
    sys.executable,
    "-m",
    "s3o_exec.cli",
    "eval",
    "--tasks",
    "3",
    "--objects",
    "5",
    "--methods",
    ",".join(METHODS),
    "--executions",
    "2",
    "--iterations",
    "1",
    "--plans",
    "2",
    "--seed",
    "3",
    "--feasibility",
    "geometric",
    "--no-progress",
    "--no-report",
]


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("local")
    info = runner.run(out, EV, lambda jobs, cb: run_local(jobs, 2, cb), progress=False)
    assert info["complete"] and info["ran"] == 6
    return out


def test_local_pool_results_are_complete_and_consistent(reference: Path) -> None:
    rows = read_rows(reference / "results.csv")
    assert len(rows) == 3 * len(METHODS) * SETTINGS.executions
    assert list(rows[0]) == list(COLUMNS)
    keys = [(r["task"], r["method"], int(r["execution"])) for r in rows]
    assert keys == sorted(keys)  # finalized: sorted whatever the completion order
    tasks = {t.name: t for t in runner.prepare(reference, EV)}
    for r in rows:
        n = int(r["n_objects"])
        assert n == 5 == tasks[r["task"]].n_objects and r["difficulty"] == tasks[r["task"]].difficulty
        assert r["status"] == "ok"
        assert float(r["completion"]) == pytest.approx(int(r["collected"]) / n, abs=1e-6)
        assert r["success"] == ("1" if int(r["collected"]) == n else "0")
        # 5 s per pick attempt on top of the driving time
        assert float(r["execution_time_s"]) >= float(r["navigation_time_s"]) + 5.0 * int(r["collected"]) - 1e-6
    # every method of a task meets the same landing-noise seeds
    seeds = {(r["task"], r["execution"]): set() for r in rows}
    for r in rows:
        seeds[(r["task"], r["execution"])].add(r["execution_seed"])
    assert all(len(s) == 1 for s in seeds.values())


def test_dask_local_cluster_gives_identical_results(reference: Path, tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        info = runner.run(tmp_path, EV, lambda jobs, cb: run_dask(jobs, cluster.scheduler_address, cb), progress=False)
    assert info["complete"]
    ours, ref = read_rows(tmp_path / "results.csv"), read_rows(reference / "results.csv")
    assert identity(ours) == identity(ref)
    # byte-identical once the wall-clock columns are dropped
    strip = [c for c in COLUMNS if c not in TIMING_COLUMNS]
    assert [[r[c] for c in strip] for r in ours] == [[r[c] for c in strip] for r in ref]


def test_killed_run_resumes_to_the_same_file(reference: Path, tmp_path: Path) -> None:
    out = tmp_path / "ev"
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        [*CLI, "--out", str(out), "--workers", "1"],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    csv = out / "results.csv"
    deadline = time.monotonic() + 600  # a safety net: a loaded machine may take minutes to the first rows
    try:
        while time.monotonic() < deadline:
            if csv.exists() and len(read_rows(csv)) >= SETTINGS.executions:
                break
            if proc.poll() is not None:
                pytest.fail("the run ended before it could be killed")
            time.sleep(0.05)
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    partial = read_rows(csv)
    assert SETTINGS.executions <= len(partial) < 3 * len(METHODS) * SETTINGS.executions
    with open(csv, "a", encoding="utf-8") as f:  # what a kill in mid-write could leave
        f.write("task002,Easy,1.0,5,v-grop,0")
    info = runner.run(out, EV, lambda jobs, cb: run_local(jobs, 2, cb), progress=False)
    assert info["complete"] and info["ran"] == 3 * len(METHODS) - len(partial) // SETTINGS.executions
    assert identity(read_rows(csv)) == identity(read_rows(reference / "results.csv"))


def test_max_jobs_stops_and_resume_skips_finished(reference: Path, tmp_path: Path) -> None:
    seen: list[str] = []

    def engine(jobs, cb):
        seen.extend(f"{j.task.name}/{j.method}" for j in jobs)
        run_local(jobs, 1, cb)

    first = runner.run(tmp_path, EV, engine, max_jobs=2, progress=False)
    assert not first["complete"] and first["ran"] == 2
    second = runner.run(tmp_path, EV, engine, progress=False)
    assert second["complete"] and second["ran"] == 4 and len(set(seen)) == 6
    assert identity(read_rows(tmp_path / "results.csv")) == identity(read_rows(reference / "results.csv"))
