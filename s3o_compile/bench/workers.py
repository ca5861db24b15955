"""`s3o bench run`'s workers: one spawned process per run, killed when it overruns its deadline.

A backend's own deadline covers its search, not everything before it: clingo grounds before
its asynchronous solve starts, and on the largest tidy tasks (30 locations, 44 objects)
grounding alone takes minutes and most of a gigabyte. So each run gets a hard wall limit
(its timeout plus a grace period, counted from the moment the worker has imported its solver:
unified-planning and its engines take seconds to import, far more on a loaded machine); a
worker still running then is killed and its row says
`killed` (no plan), with the CPU time and peak resident set read from /proc just before the
kill (the worker's own: the backends that overrun are in-process ones). Each worker carries
the address-space limit, which FD's subprocesses inherit.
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

Job = tuple[str, str, str, float, bool]  # suite, instance, backend, timeout, validate
KILLED = "killed"
READY = "ready"  # sent by a worker once its solver is imported: the hard limit counts from there
IMPORT_ALLOWANCE_S = 600.0  # before that: spawning and importing, which load stretches without bound
POLL_S = 0.05


def grace_s(timeout: float) -> float:
    """How long past its own deadline a run may take (set-up, replay, validation)."""
    return max(20.0, 0.5 * timeout)


def _child(job: Job, memory_mb: int, conn: Connection) -> None:
    limit = memory_mb * 1024 * 1024
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    from s3o_compile.bench.measure import run_one
    from s3o_compile.bench.solvers import bench_backend

    suite, instance, backend, timeout, check = job
    try:
        bench_backend(backend)  # the solver's imports (unified-planning: seconds) before the clock
    except Exception:  # noqa: BLE001 - run_one reports it as the run's error
        pass
    conn.send(READY)
    conn.send(run_one(Path(suite), instance, backend, timeout, check))
    conn.close()


def _proc_usage(pid: int) -> tuple[float, float]:
    """(CPU seconds, peak RSS MB) of a live process, from /proc (0, 0 if unreadable)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        cpu = (int(fields[11]) + int(fields[12])) / 100.0  # utime + stime in clock ticks (USER_HZ 100)
        hwm = next(
            int(l.split()[1]) for l in Path(f"/proc/{pid}/status").read_text().splitlines() if l.startswith("VmHWM:")
        )
        return cpu, hwm / 1024
    except (OSError, ValueError, IndexError, StopIteration):
        return 0.0, 0.0


def _kill_descendants(pid: int) -> None:
    from s3o_compile.bench.measure import _children

    todo, seen = _children(pid), []
    while todo:
        c = todo.pop()
        seen.append(c)
        todo += _children(c)
    for c in seen:
        with contextlib.suppress(OSError):
            os.kill(c, signal.SIGKILL)


def killed_row(job: Job, meta: dict[str, Any], wall: float, cpu: float, peak_mb: float) -> dict[str, Any]:
    _, instance, backend, _, _ = job
    return {
        "instance": instance,
        "family": instance.split("/")[0],
        "locations": meta["locations"],
        "objects": meta["objects"],
        "backend": backend,
        "status": KILLED,
        "cost": "",
        "optimal": 0,
        "wall_time_s": round(wall, 4),
        "cpu_time_s": round(cpu, 4),
        "peak_memory_mb": round(peak_mb, 1),
        "memory_source": "killed-worker",
        "peak_process": "",
        "runner_peak_mb": round(peak_mb, 1),
        "expanded": "",
        "valid": "",
    }


def run_jobs(
    work: list[Job], meta: dict[str, dict[str, Any]], jobs: int, memory_mb: int, progress: Path | None = None
) -> list[dict[str, Any]]:
    """Every job's row, in the order of `work`; at most `jobs` workers at a time. With
    `progress`, each finished row is appended to that file as a JSON line as it arrives (a
    long comparison stopped early keeps what it measured)."""
    ctx = mp.get_context("spawn")
    rows: list[dict[str, Any] | None] = [None] * len(work)
    running: dict[int, tuple[Any, Connection, float, bool]] = {}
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
            running[k] = (proc, parent, time.monotonic(), False)
        time.sleep(POLL_S)
        for k, (proc, conn, t0, ready) in list(running.items()):
            elapsed = time.monotonic() - t0
            if conn.poll():
                try:
                    msg = conn.recv()
                    if msg == READY:
                        running[k] = (proc, conn, time.monotonic(), True)
                        continue
                    rows[k] = msg
                except EOFError:
                    rows[k] = killed_row(work[k], meta[work[k][1]], elapsed, 0.0, 0.0)  # died without a row
                proc.join()
            elif not proc.is_alive():
                rows[k] = killed_row(work[k], meta[work[k][1]], elapsed, 0.0, 0.0)
            elif elapsed > (work[k][3] + grace_s(work[k][3]) if ready else IMPORT_ALLOWANCE_S):
                cpu, peak = _proc_usage(proc.pid)
                _kill_descendants(proc.pid)  # FD and UP engines run in their own sessions
                proc.kill()
                proc.join()
                rows[k] = killed_row(work[k], meta[work[k][1]], elapsed, cpu, peak)
            else:
                continue
            conn.close()
            del running[k]
            if progress is not None:
                with progress.open("a", encoding="utf-8") as f:
                    f.write(json.dumps(rows[k], sort_keys=True) + "\n")
    return [r for r in rows if r is not None]
