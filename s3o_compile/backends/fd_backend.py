"""Fast Downward (`fd`, `fd:<alias>`, `fd:<search string>`): the driver that up-fast-downward
ships, run as a subprocess on the compiled PDDL files.

The driver is found with `importlib.util.find_spec` and never imported, and unified-planning is
not imported at all: importing `up_fast_downward` pulls in UP's engines and ConfigSpace (about
2 s), while the driver itself answers a compiled restaurant partition in about 0.15 s. The
driver runs in its own session and temporary folder (its `output.sas` and `sas_plan` never land
in the input folder); at the deadline its whole process group is killed. Its exit code is read
through `returncodes` (12, an incomplete search that gave up, is not a proof of anything), and
its plan is replayed against `task.json` (`s3o_compile.task.plan_cost`).

For a collect-only task of `prune.MIN_TARGETS` goal locations or more, the driver gets the
compiled files with goto limited to the legs some plan within the local-search upper bound
can use (`backends.prune`, reduced-cost fixing of the subtour relaxation: every optimal plan
is kept, so optimal configurations still prove the optimum); a plan meeting the lower bound
is labelled optimal, and a timeout without a plan returns the upper bound's path (`timeout`).
"""

from __future__ import annotations

import contextlib
import functools
import importlib.util
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from s3o_compile.backends import (
    PlanStatus,
    SymbolicPlan,
    TaskLike,
    check_timeout,
    prune,
    returncodes,
)
from s3o_compile.backends.sas_plan import read_sas_plan
from s3o_compile.backends.taskfiles import TaskFiles, steps_for_order, task_files
from s3o_compile.errors import InputError
from s3o_compile.task import plan_cost

ADMISSIBLE = ("lmcut", "blind", "hmax", "ipdb", "cegar", "merge_and_shrink", "cpdbs", "operatorcounting", "zopdbs")
BOUNDS_SHARE = 0.25  # of the timeout, as CPU seconds, at most for the relaxation's cut rounds
MAX_WAIT_S = 3600.0  # one wait call at most this long: any finite or infinite deadline is safe


def make(kind: str, arg: str) -> FastDownwardBackend:
    return FastDownwardBackend(arg or "seq-opt-lmcut")


@functools.lru_cache(maxsize=1)
def driver() -> Path | None:
    """`up_fast_downward/downward/fast-downward.py`, located without importing the package."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    for folder in spec.submodule_search_locations:
        path = Path(folder) / "downward" / "fast-downward.py"
        if path.is_file():
            return path
    return None


def is_optimal_config(config: str) -> bool:
    """Whether an FD alias or search string guarantees optimal plans."""
    if not config.startswith("astar("):
        return config.startswith("seq-opt")
    return any(h in config for h in ADMISSIBLE)


def wait(proc: subprocess.Popen[str], timeout_s: float) -> tuple[str, bool]:
    """(output, killed): wait for `proc` at most `timeout_s` seconds (any positive float,
    `inf` included: waits are chunked, so no conversion of a huge timeout can overflow), then
    kill its process group."""
    deadline = time.monotonic() + timeout_s
    while True:
        left = deadline - time.monotonic()
        if left <= 0 or math.isnan(left):
            break
        try:
            out, _ = proc.communicate(timeout=min(left, MAX_WAIT_S))
            return out, False
        except subprocess.TimeoutExpired:
            continue
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)
    out, _ = proc.communicate()
    return out, True


class FastDownwardBackend:
    """`fd:<alias>` (any FD alias) or `fd:<search string>` such as `fd:astar(lmcut())`."""

    def __init__(self, config: str = "seq-opt-lmcut") -> None:
        self.config = config
        self.name = f"fd:{config}"
        self.optimal = is_optimal_config(config)

    def available(self) -> bool:
        return driver() is not None

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan:
        check_timeout(timeout_s)
        with task_files(task) as tf:
            return self._run(tf, timeout_s)

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]:
        from s3o_compile.backends.topk import lawler_plans  # its logging only for top-n

        check_timeout(timeout_s)
        with task_files(task) as tf:
            return lawler_plans(tf, n, timeout_s, self.solve, self.name, self.optimal)

    def command(self, tf: TaskFiles, plan_file: Path, files: tuple[Path, Path] | None = None) -> list[str]:
        path = driver()
        if path is None:
            raise InputError(f"--backend {self.name}: up-fast-downward is not installed (pip install up-fast-downward)")
        cmd = [sys.executable, str(path), "--plan-file", str(plan_file), "--log-level", "warning"]
        domain, problem = files or (tf.path("domain.pddl"), tf.path("problem.pddl"))
        if "(" in self.config:
            return cmd + [str(domain), str(problem), "--search", self.config]
        return cmd + ["--alias", self.config, str(domain), str(problem)]

    def _run(self, tf: TaskFiles, timeout_s: float) -> SymbolicPlan:
        t0 = time.perf_counter()
        bounds = prune.prune(tf, BOUNDS_SHARE * timeout_s) if prune.applies(tf) else None
        with tempfile.TemporaryDirectory(prefix="s3o-fd-") as tmp:
            plan_file = Path(tmp) / "sas_plan"
            inputs = _restricted(tf, bounds, Path(tmp)) if bounds is not None and bounds.beyond else None
            timeout_s = max(0.01, timeout_s - (time.perf_counter() - t0))
            proc = subprocess.Popen(
                self.command(tf, plan_file, inputs),
                cwd=tmp,
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                text=True,
                start_new_session=True,
            )
            log, killed = wait(proc, timeout_s)
            elapsed = time.perf_counter() - t0
            # anytime configurations write sas_plan.1, .2, ...: the last one is the best
            files = sorted(
                Path(tmp).glob("sas_plan*"), key=lambda p: int(p.suffix[1:]) if p.suffix[1:].isdigit() else 0
            )
            text = files[-1].read_text() if files else None
        code = None if killed else proc.returncode
        stats: dict[str, Any] = {"exit_code": proc.returncode} | search_statistics(log)
        if bounds is not None:
            stats |= {"lower_bound": bounds.lower_bound, "upper_bound": bounds.upper_bound}
            stats["pruned_legs"] = sum(1 for _, b in bounds.beyond if b is not None)
        tail = "\n".join(log.strip().splitlines()[-20:] + [f"fast downward: {returncodes.name(code)}"])
        if code in returncodes.INPUT_ERRORS:
            lines = [l.strip() for l in log.splitlines() if l.strip()]
            why = next(
                (l for l in reversed(lines) if re.search(r"error|unknown|could not|invalid", l, re.IGNORECASE)),
                lines[-1] if lines else "",
            )
            where = str(tf.dir) if code == returncodes.FDExitCode.TRANSLATE_INPUT_ERROR else f"--backend {self.name}"
            raise InputError(f"{where}: Fast Downward rejects it ({returncodes.name(code)}): {why[:200]}")
        status = returncodes.status(code, text is not None, self.optimal, killed)
        if text is None:
            if bounds is not None and killed:  # out of time: the upper bound's path is the best known plan
                best = steps_for_order(tf, list(bounds.order), direct=True)
                return SymbolicPlan(status, best, plan_cost(tf.task, best), elapsed, self.name, stats, tail)
            return SymbolicPlan(status, (), None, elapsed, self.name, stats, tail)
        try:
            steps = read_sas_plan(text, tf.names)
            cost = plan_cost(tf.task, steps)
        except ValueError as exc:
            return SymbolicPlan(
                PlanStatus.ERROR, (), None, elapsed, self.name, stats, f"invalid plan from FD: {exc}\n{tail}"
            )
        if bounds is not None and cost <= bounds.lower_bound:
            status = PlanStatus.SOLVED_OPTIMAL  # meets the relaxation's lower bound
        return SymbolicPlan(status, tuple(steps), cost, elapsed, self.name, stats, tail)


def _restricted(tf: TaskFiles, bounds: prune.Pruning, tmp: Path) -> tuple[Path, Path]:
    """The compiled PDDL with goto limited to the legs `bounds` keeps, written into `tmp`."""
    from s3o_compile.emit.pddl import restrict_gotos

    loc = tf.names.loc
    forbidden = [(loc(a), loc(b)) for a, b in bounds.beyond if b is not None]
    domain, problem = restrict_gotos(tf.path("domain.pddl").read_text(), tf.path("problem.pddl").read_text(), forbidden)
    paths = (tmp / "bounded-domain.pddl", tmp / "bounded-problem.pddl")
    for path, text in zip(paths, (domain, problem)):
        path.write_text(text, encoding="utf-8")
    return paths


# The search component's final statistics lines (printed whatever the driver's --log-level):
# key -> (pattern, type). `expanded` is the key the bench rows and the Lab parser read.
_STATISTICS = {
    "expanded": (r"\] Expanded (\d+) state", int),
    "generated": (r"\] Generated (\d+) state", int),
    "evaluated": (r"\] Evaluated (\d+) state", int),
    "search_time_s": (r"\] Search time: ([0-9.]+)s", float),
    "fd_total_time_s": (r"\] Total time: ([0-9.]+)s", float),
    "fd_peak_memory_kb": (r"^Peak memory: (\d+) KB", int),
}


def search_statistics(log: str) -> dict[str, Any]:
    """What the search printed of its effort (the last value of each line, absent keys left
    out): read from the log the backend captures anyway, so it costs the solve nothing."""
    out: dict[str, Any] = {}
    for key, (pattern, kind) in _STATISTICS.items():
        found = re.findall(pattern, log, re.MULTILINE)
        if found:
            out[key] = kind(found[-1])
    return out
