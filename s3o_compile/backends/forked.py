"""Run a solver in a forked child that streams its events, and kill it at the deadline.

Why: a solver call's timeout is a wall-clock promise for the whole call, and some phases
cannot be interrupted from Python (clingo's grounding: 30-location tidy tasks ground for
minutes). Only a process can be stopped at any instant, so the solver runs in a child that
reports every event (each better model, each proven level) as it happens; at the deadline
the parent kills it and keeps what it has. `os.fork`, not `multiprocessing`: the child starts
in milliseconds with the solver already imported and the files already read, and a daemonic
caller (a worker pool) may still fork. The child must not use thread pools the parent may have
started (HiGHS, BLAS): callers do their numeric work in the parent and run only the solver
here. The child resets SIGINT/SIGTERM (the parent's handlers clean the parent's temporaries)
and leaves by `os._exit`, never through the parent's code, atexit or stdio buffers.
"""

from __future__ import annotations

import contextlib
import marshal
import os
import select
import signal
import time
from collections.abc import Callable
from typing import Any, NoReturn

from s3o_compile.record import Record

Emit = Callable[[Any], None]
MAX_POLL_S = 3600.0
_ERROR = "__forked_error__"


class Ending(Record):
    """How the child ended: `done` (its function returned), `deadline` (killed at it),
    `raised` (its function raised: `error` is the exception's class name and message),
    `died` (it exited without a word: a crash, a signal, a memory limit)."""

    how: str
    error_type: str = ""
    message: str = ""


class Pipe:
    """One end of an `os.pipe` carrying values, each length-prefixed: what
    `multiprocessing.connection.Connection` does here, without importing multiprocessing
    (about 60 M instructions, more than clingo's whole solve of a restaurant partition).
    The values are serialised with `marshal` (built-in values only: None, bool, int, float,
    str, bytes, tuple, list, dict, set; ValueError for anything else), which both ends share,
    being one interpreter forked: `pickle` and `struct` would cost 8 M instructions more."""

    def __init__(self, fd: int) -> None:
        self.fd = fd

    def send(self, obj: Any) -> None:
        data = marshal.dumps(obj)
        view = memoryview(len(data).to_bytes(8, "big") + data)
        while view:
            view = view[os.write(self.fd, view) :]

    def poll(self, timeout: float) -> bool:
        """Whether a message (or the end of the pipe) is there to read within `timeout` s."""
        return bool(select.select([self.fd], [], [], timeout)[0])

    def recv(self) -> Any:
        """The next object; EOFError when the pipe ends, also in the middle of a message."""
        size = int.from_bytes(self._read(8), "big")
        return marshal.loads(self._read(size))

    def _read(self, n: int) -> bytes:
        chunks = []
        while n:
            chunk = os.read(self.fd, min(n, 1 << 20))
            if not chunk:
                raise EOFError("the pipe ended")
            chunks.append(chunk)
            n -= len(chunk)
        return b"".join(chunks)

    def close(self) -> None:
        os.close(self.fd)


def available() -> bool:
    return hasattr(os, "fork")


def run(work: Callable[[Emit], None], deadline: float, on_event: Callable[[Any], None]) -> Ending:
    """Call `work(emit)` in a forked child until it returns or `deadline` (a `time.perf_counter`
    instant; the monotonic clock is shared with the child) passes; every value the child
    emits (built-in values, `Pipe`) reaches `on_event` in the parent, in order, before this
    returns."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        os.close(r)
        _child(work, Pipe(w))
    os.close(w)
    conn = Pipe(r)
    killed = False
    try:
        while True:
            if not killed:
                left = deadline - time.perf_counter()
                if left <= 0:  # kill first, then read what it wrote before it died
                    _kill(pid)
                    killed = True
                elif not conn.poll(min(left, MAX_POLL_S)):
                    continue
            try:
                event = conn.recv()
            except (EOFError, OSError):  # a message cut short by the kill counts as not sent
                return Ending("deadline" if killed else "died")
            if isinstance(event, tuple) and event and event[0] == _ERROR:
                return Ending("raised", event[1], event[2]) if len(event) == 3 else Ending("done")
            on_event(event)
    finally:
        _kill(pid)
        with contextlib.suppress(ChildProcessError):
            os.waitpid(pid, 0)
        conn.close()


def _kill(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, signal.SIGKILL)


def _die_with_parent() -> None:
    """Linux: SIGKILL this child when its parent dies (a killed caller leaves no solver behind)."""
    with contextlib.suppress(Exception):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def _child(work: Callable[[Emit], None], conn: Pipe) -> NoReturn:
    code = 0
    try:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        _die_with_parent()
        work(conn.send)
        conn.send((_ERROR,))  # the end marker: returned normally
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, which decides
        code = 1
        with contextlib.suppress(BaseException):
            import traceback

            conn.send((_ERROR, type(exc).__name__, str(exc) or traceback.format_exc(limit=3)))
    finally:
        os._exit(code)
