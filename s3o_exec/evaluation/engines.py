"""Where jobs run: a local process pool (default) or an existing Dask scheduler.

Both engines call the same pure `run_job` and hand each finished job to a callback in the
calling process, which appends it to the store; results therefore do not depend on the
engine, the number of workers or the completion order (the store sorts at the end).
Processes, never threads: DART is not thread-safe. The local pool uses the `spawn` context
(no inherited DART or BLAS state) and its workers ignore SIGINT, so Ctrl-C reaches only the
parent, which terminates the pool and keeps what finished. On Dask, a process lock
serialises jobs inside one worker process in case its workers run several threads
(start them with `--nthreads 1` to use every core).
"""

from __future__ import annotations

import logging
import multiprocessing
import signal
import threading
from collections.abc import Callable, Sequence
from typing import Any

from s3o_compile.errors import InputError
from s3o_exec.evaluation.jobs import Job, run_job

log = logging.getLogger(__name__)

Callback = Callable[[Job, list[dict[str, str]]], None]
_LOCK = threading.Lock()


def _ignore_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _indexed(item: tuple[int, Job]) -> tuple[int, list[dict[str, str]]]:
    i, job = item
    return i, run_job(job)


def run_local(jobs: Sequence[Job], workers: int, on_result: Callback) -> None:
    """Run `jobs` on `workers` processes (inline when 1), calling `on_result` as each ends."""
    if workers <= 1:
        for job in jobs:
            on_result(job, run_job(job))
        return
    pool = multiprocessing.get_context("spawn").Pool(workers, initializer=_ignore_sigint)
    try:
        for i, rows in pool.imap_unordered(_indexed, list(enumerate(jobs)), chunksize=1):
            on_result(jobs[i], rows)
        pool.close()
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()


def _locked_job(job: Job) -> list[dict[str, str]]:
    with _LOCK:
        return run_job(job)


def dask_client(address: Any) -> tuple[Any, bool]:
    """(client, whether we opened it) for `--dask ADDR` or an existing `Client`; one error line
    when `distributed` is missing or the scheduler cannot be reached."""
    try:
        from distributed import Client
    except ImportError:
        raise InputError("--dask: the 'distributed' package is not installed (pip install 's3o[dask]')") from None
    if isinstance(address, Client):
        return address, False
    try:
        return Client(address), True
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError(f"--dask: cannot connect to the scheduler at {address!r}: {exc}") from None


def run_dask(jobs: Sequence[Job], address: Any, on_result: Callback) -> None:
    """Submit `jobs` to the Dask scheduler at `address` (or an existing `Client`/cluster)."""
    from distributed import as_completed  # installed: dask_client checked it

    client, own = dask_client(address)
    try:
        threads = client.nthreads()
        if any(n > 1 for n in threads.values()):
            log.warning("Dask workers run several threads; jobs are serialised per worker process (use --nthreads 1)")
        keys = [f"s3o-eval-{j.task.name}-{j.method}-{abs(hash(j)) % 10**12}" for j in jobs]
        futures = client.map(_locked_job, list(jobs), key=keys, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for fut in as_completed(futures):
                on_result(jobs[index[fut.key]], fut.result())
        except BaseException:
            client.cancel(futures)
            raise
    finally:
        if own:
            client.close()


def _call(item: tuple[Callable[[Any], Any], Any]) -> Any:
    fn, arg = item
    return fn(arg)


def _locked_call(item: tuple[Callable[[Any], Any], Any]) -> Any:
    with _LOCK:
        return _call(item)


def map_tasks(
    fn: Callable[[Any], Any],
    items: Sequence[Any],
    workers: int = 1,
    dask: Any = None,
    on_result: Callable[[int, Any], None] | None = None,
) -> list[Any]:
    """`[fn(item) for item in items]` on the evaluation's engine: inline (1 worker), local
    `spawn` processes, or the Dask scheduler at `dask`; results in the order of `items`, so
    they do not depend on the engine. `fn` must be a module-level function (picklable);
    `on_result(index, result)` is called in this process as each item ends (any order: a
    caller can keep what finished, a progress bar can tick)."""
    calls = [(fn, item) for item in items]
    tick = on_result or (lambda i, r: None)
    if dask is not None:
        client, own = dask_client(dask)
        from distributed import as_completed  # installed: dask_client checked it

        try:
            futures = client.map(_locked_call, calls, pure=False)
            index = {f.key: i for i, f in enumerate(futures)}
            try:
                for fut in as_completed(futures):
                    tick(index[fut.key], fut.result())
                return list(client.gather(futures))
            except BaseException:
                client.cancel(futures)
                raise
        finally:
            if own:
                client.close()
    if workers <= 1 or len(calls) <= 1:
        out = []
        for i, c in enumerate(calls):
            out.append(_call(c))
            tick(i, out[-1])
        return out
    pool = multiprocessing.get_context("spawn").Pool(min(workers, len(calls)), initializer=_ignore_sigint)
    try:
        out = []
        for i, result in enumerate(pool.imap(_call, calls, chunksize=1)):
            out.append(result)
            tick(i, result)
        pool.close()
        return out
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()
