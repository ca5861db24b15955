"""`s3o bench run`'s workers: one spawned process per run, stopped at a CPU limit.

The limit is CPU time of the run's process tree, not wall time: on a shared machine a wall
deadline measures the load. The worker runs its backend on a CPU clock
(`cpuclock.install`, after the solver's imports), so every backend stops itself at its
timeout of CPU and keeps what it has found. This parent watches each worker's tree CPU from
/proc (counted from the moment the worker has imported its solver) and stops a run that
overruns: past its CPU limit plus a grace (`cpu_grace_s`: clingo grounds before its solve
starts, and the largest tidy tasks ground for minutes) the row says `cpu-limit`; past the
wall-clock safety limit (`cpuclock.wall_limit_s`, generous: only a starved or hung run
reaches it) `wall-limit`; a worker that dies without a row `killed`. Such rows have no plan
and carry the CPU and peak resident set read from /proc just before the kill. unified-planning
engines time out on UP's wall clock, so they get the wall limit as their timeout and this
parent stops them at the CPU limit itself (no grace). Each worker carries the address-space
limit, which FD's subprocesses inherit.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing as mp
import os
import resource
import signal
import time
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

from s3o_compile.bench.cpuclock import descendants, status_kb, tree_cpu_s, wall_limit_s
from s3o_compile.bench.measure import FIELDS

Job = tuple[str, str, str, float, bool, int | None]  # suite, instance, backend, CPU limit s, validate, top-k
KILLED = "killed"  # died without a row
CPU_LIMIT = "cpu-limit"
WALL_LIMIT = "wall-limit"
READY = "ready"  # sent by a worker once its solver is imported: the limits count from there
IMPORT_ALLOWANCE_S = 600.0  # before that: spawning and importing, which load stretches without bound
POLL_S = 0.05
CPU_POLL_S = 0.2


def cpu_grace_s(backend: str, cpu_limit: float) -> float:
    """CPU past its own limit a run may use (set-up, grounding, replay, validation); none for
    `up:` engines, which this parent stops at the limit itself."""
    return 0.0 if backend.startswith("up:") else max(10.0, 0.5 * cpu_limit)


def _child(job: Job, memory_mb: int, conn: Connection) -> None:
    limit = memory_mb * 1024 * 1024
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    from s3o_compile.bench.measure import run_one
    from s3o_compile.bench.solvers import bench_backend

    suite, instance, backend, timeout, check, top_k = job
    try:
        bench_backend(backend)  # the solver's imports (unified-planning: seconds) before the clock
    except Exception:  # noqa: BLE001 - run_one reports it as the run's error
        pass
    conn.send(READY)
    conn.send(run_one(Path(suite), instance, backend, timeout, check, cpu_clock=True, top_k=top_k))
    conn.close()


def _tree_peak_mb(pid: int) -> float:
    """The largest peak RSS among `pid` and its descendants (a killed run's solver memory)."""
    return max(status_kb(p, "VmHWM") for p in [pid, *descendants(pid)]) / 1024


def _kill_descendants(pid: int) -> None:
    for c in descendants(pid):
        with contextlib.suppress(OSError):
            os.kill(c, signal.SIGKILL)


def killed_row(
    job: Job, meta: dict[str, Any], wall: float, cpu: float, peak_mb: float, status: str = KILLED
) -> dict[str, Any]:
    """The row of a run without one of its own (`measure.FIELDS`, no plan, the /proc readings)."""
    instance, backend = job[1], job[2]
    return dict.fromkeys(FIELDS, "") | {
        "instance": instance,
        "family": instance.split("/")[0],
        "locations": meta["locations"],
        "objects": meta["objects"],
        "backend": backend,
        "status": status,
        "optimal": 0,
        "wall_time_s": round(wall, 4),
        "cpu_time_s": round(cpu, 4),
        "peak_memory_mb": round(peak_mb, 1),
        "memory_source": "killed-worker",
        "runner_peak_mb": round(peak_mb, 1),
    }


class _Run:
    """A running worker: its process, pipe, and clocks (wall from start or READY, CPU at READY)."""

    def __init__(self, proc: Any, conn: Connection) -> None:
        self.proc, self.conn = proc, conn
        self.t0, self.ready, self.cpu0, self.cpu, self.polled = time.monotonic(), False, 0.0, 0.0, 0.0

    def overrun(self, job: Job) -> str | None:
        """CPU_LIMIT / WALL_LIMIT if the run is past a limit, else None."""
        now = time.monotonic()
        if not self.ready:
            return WALL_LIMIT if now - self.t0 > IMPORT_ALLOWANCE_S else None
        if now - self.t0 > wall_limit_s(job[3]):
            return WALL_LIMIT
        if now - self.polled >= CPU_POLL_S:
            self.polled, self.cpu = now, tree_cpu_s(self.proc.pid) - self.cpu0
        return CPU_LIMIT if self.cpu > job[3] + cpu_grace_s(job[2], job[3]) else None


def run_jobs(
    work: list[Job], meta: dict[str, dict[str, Any]], jobs: int, memory_mb: int, progress: Path | None = None
) -> list[dict[str, Any]]:
    """Every job's row, in the order of `work`; at most `jobs` workers at a time. With
    `progress`, each finished row is appended to that file as a JSON line as it arrives (a
    long comparison stopped early keeps what it measured)."""
    ctx = mp.get_context("spawn")
    rows: list[dict[str, Any] | None] = [None] * len(work)
    running: dict[int, _Run] = {}
    todo = list(range(len(work)))
    while todo or running:
        while todo and len(running) < max(1, jobs):
            k = todo.pop(0)
            parent, child = ctx.Pipe(duplex=False)
            proc = ctx.Process(
                target=_child, args=(work[k], memory_mb, child)
            )  # not daemonic: UP engines may start processes
            proc.start()
            child.close()
            running[k] = _Run(proc, parent)
        time.sleep(POLL_S)
        for k, run in list(running.items()):
            job, m = work[k], meta[work[k][1]]
            if run.conn.poll():
                try:
                    msg = run.conn.recv()
                    if msg == READY:
                        run.ready, run.t0, run.cpu0 = True, time.monotonic(), tree_cpu_s(run.proc.pid)
                        continue
                    rows[k] = msg
                except EOFError:
                    rows[k] = killed_row(job, m, time.monotonic() - run.t0, run.cpu, 0.0)  # died without a row
                run.proc.join()
            elif not run.proc.is_alive():
                rows[k] = killed_row(job, m, time.monotonic() - run.t0, run.cpu, 0.0)
            elif (why := run.overrun(job)) is not None:
                cpu, peak = tree_cpu_s(run.proc.pid) - run.cpu0, _tree_peak_mb(run.proc.pid)
                _kill_descendants(run.proc.pid)  # FD and UP engines run in their own sessions
                run.proc.kill()
                run.proc.join()
                rows[k] = killed_row(job, m, time.monotonic() - run.t0, cpu, peak, why)
            else:
                continue
            run.conn.close()
            del running[k]
            if progress is not None:
                with progress.open("a", encoding="utf-8") as f:
                    f.write(json.dumps(rows[k], sort_keys=True) + "\n")
    return [r for r in rows if r is not None]
