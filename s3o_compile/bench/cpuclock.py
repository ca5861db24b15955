"""CPU time of a process tree, and a CPU clock for the benchmark worker's solver.

A benchmark's limit should measure the solver, not the machine: on 2 cores shared by other
jobs a 20 s wall deadline buys anything from 20 s to under 1 s of CPU. So the comparison's
primary limit is CPU time of the solver's process tree (the worker, its threads, and every
descendant: FD's translator and search, a UP engine's subprocess), read from
`getrusage` and /proc, with a generous wall-clock limit only as a safety net.

`install()` makes the backends' own deadlines CPU deadlines without changing them: in the
worker (one spawned process per run, nothing else in it), `time.perf_counter` and
`time.monotonic` are replaced by this tree's CPU seconds after the solver is imported. Every
backend then stops at its timeout of CPU the way it stops at a wall deadline, keeping what it
has (clingo's incumbent, anytime LAMA's last plan file, the bounds' path), and the bounds'
share of the timeout is the same share of CPU. Waits stay correct: a single-threaded tree
uses at most `left` CPU seconds in `left` wall seconds, so chunked waits converge on the
deadline from below. The standard library's own timers (`subprocess`, `threading`) bound
their clock at import and keep the real one. `wall()` is the real `perf_counter`.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

_REAL_PERF = time.perf_counter
_TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


def wall() -> float:
    """The real `time.perf_counter`, also after `install()`."""
    return _REAL_PERF()


def cpu_s(children_only: bool = False) -> float:
    """User + system seconds of this process and of its reaped children (`children_only`: the
    children's alone, for a command run as a subprocess): the one CPU-time helper of the
    benchmarks and the runner (a solve's CPU is the difference around the call)."""
    t = os.times()
    kids = t.children_user + t.children_system
    return kids if children_only else kids + t.user + t.system


def children(pid: int) -> list[int]:
    """Live child pids of `pid` (all its threads' children), [] if unreadable."""
    out: list[int] = []
    for f in Path(f"/proc/{pid}/task").glob("*/children"):
        try:
            out += [int(c) for c in f.read_text().split()]
        except (OSError, ValueError):
            pass
    return out


def descendants(pid: int) -> list[int]:
    todo, seen = children(pid), []
    while todo:
        c = todo.pop()
        seen.append(c)
        todo += children(c)
    return seen


def proc_cpu_s(pid: int, reaped: bool = True) -> float:
    """utime + stime of a live process (+ its waited-for children's with `reaped`), 0 if gone."""
    try:
        f = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        ticks = int(f[11]) + int(f[12]) + ((int(f[13]) + int(f[14])) if reaped else 0)
        return ticks / _TICK
    except (OSError, ValueError, IndexError):
        return 0.0


def status_kb(pid: int | str, key: str) -> int:
    """A `Vm*` field of /proc/<pid>/status in KiB (0 if the process is gone or not Linux)."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith(key + ":"):
                return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        pass
    return 0


def tree_cpu_s(pid: int) -> float:
    """CPU seconds of `pid` and all its descendants, live or reaped (each counted once: a live
    process by its own /proc entry, a reaped one in its reaper's children's times)."""
    return proc_cpu_s(pid) + sum(proc_cpu_s(c) for c in descendants(pid))


class _SelfTreeClock:
    """This process's tree CPU in seconds, made monotone (a child reaped between the two
    reads is missed once, never counted twice: rusage first, then /proc)."""

    def __init__(self) -> None:
        self.last = 0.0

    def __call__(self) -> float:
        now = cpu_s() + sum(proc_cpu_s(c) for c in descendants(os.getpid()))
        self.last = max(self.last, now)
        return self.last


self_tree_cpu_s = _SelfTreeClock()


def install() -> None:
    """Replace `time.perf_counter` and `time.monotonic` by this process tree's CPU seconds
    (only in a dedicated benchmark worker: see the module docstring)."""
    time.perf_counter = self_tree_cpu_s
    time.monotonic = self_tree_cpu_s


def wall_limit_s(cpu_limit: float) -> float:
    """The wall-clock safety limit of a run with `cpu_limit` CPU seconds: ten times it, at
    least a minute (a run must get a tenth of a core before this, rather than the CPU, stops it)."""
    return max(60.0, 10.0 * cpu_limit)


def solve_timeout(backend: str, cpu_limit: float) -> float:
    """The timeout a backend is given on the CPU clock: the CPU limit, except for `up:`
    engines, which time out on UP's own wall clock and get the wall limit (the runner stops
    them at the CPU limit)."""
    return wall_limit_s(cpu_limit) if backend.startswith("up:") else cpu_limit
