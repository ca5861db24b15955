"""The TAMP loop's wall clock: a deadline counted from the process start, when to stop
starting work, early stopping on convergence, and the terminal progress bar.

`--budget S` promises the whole command back within S seconds of wall time, start-up and
loading included: `command_deadline` counts from the moment the operating system started
the process (Linux `/proc/self/stat`; elsewhere from the first call). The loop starts a
sequence's grounding only when the mean duration of the ones before it still fits, so the
last one ends near the deadline, not one whole iteration after it.
"""

from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Any

# A hard stop for every search: `--budget inf` (or a huge one) still ends.
MAX_ITERATIONS = 100_000
# Early stopping (budget mode only): the best utility has not risen by more than
# CONVERGED_EPSILON over CONVERGED_PATIENCE consecutive finished iterations.
CONVERGED_PATIENCE = 40
CONVERGED_EPSILON = 0.01


def process_age_s() -> float:
    """Seconds since the operating system started this process (0 where unknown)."""
    try:
        with open("/proc/self/stat", encoding="ascii") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        started = int(fields[19]) / os.sysconf("SC_CLK_TCK")  # field 22: start time, ticks since boot
        return max(0.0, time.clock_gettime(time.CLOCK_BOOTTIME) - started)
    except (OSError, ValueError, IndexError, AttributeError):
        return 0.0


def command_deadline(budget_s: float) -> float:
    """`time.monotonic()` value at which a command given `budget_s` seconds must be done."""
    return time.monotonic() - process_age_s() + budget_s


@dataclass
class Pace:
    """Mean duration of one unit of work (a sequence's grounding), to decide whether the
    next one still fits before the deadline."""

    deadline: float = math.inf
    total_s: float = 0.0
    count: int = 0

    def fits(self) -> bool:
        if self.deadline == math.inf:
            return True
        mean = self.total_s / self.count if self.count else 0.0
        return time.monotonic() + mean <= self.deadline

    def add(self, seconds: float) -> None:
        self.total_s += seconds
        self.count += 1


@dataclass
class Convergence:
    """Stop when the best key has not improved by more than `epsilon` for `patience`
    consecutive finished iterations (counted in iteration order: a straggler that improves
    resets the count when it arrives)."""

    patience: int = CONVERGED_PATIENCE
    epsilon: float = CONVERGED_EPSILON
    best: float = -math.inf
    since: int = 0
    history: list[float] = field(default_factory=list)

    def update(self, key: float | None) -> bool:
        """Record one finished iteration's best key (None: nothing grounded); True once converged."""
        if key is not None and key > self.best + self.epsilon:
            self.best, self.since = key, 0
        else:
            if key is not None:
                self.best = max(self.best, key)
            self.since += 1
        self.history.append(self.best)
        return self.converged

    @property
    def converged(self) -> bool:
        return self.patience > 0 and self.since >= self.patience


class Progress:
    """A tqdm bar on stderr, only when stderr is a terminal: with a budget it fills with the
    seconds used (tqdm's remaining time is then the time left), with `iterations` it counts
    them; either way it shows the finished iterations and the best utility so far."""

    def __init__(
        self, deadline: float, iterations: int | None = None, enabled: bool | None = None, desc: str = "search"
    ) -> None:
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.deadline, self.iterations, self.start = deadline, iterations, time.monotonic()
        self._bar: Any = None
        if self.enabled:
            from tqdm import tqdm

            timed = iterations is None and deadline < math.inf
            total = max(1, round(deadline - self.start)) if timed else iterations
            fmt = "{desc}: {percentage:3.0f}%|{bar}| {n_fmt}/{total_fmt} s{postfix}" if timed else None
            self._bar = tqdm(
                total=total,
                unit="s" if timed else "it",
                desc=desc,
                file=sys.stderr,
                dynamic_ncols=True,
                leave=False,
                mininterval=0.5,
                bar_format=fmt,
            )

    def update(self, iterations: int, best: float | None) -> None:
        if self._bar is None:
            return
        now = time.monotonic()
        if self.iterations is None and self.deadline < math.inf:
            self._bar.n = min(self._bar.total, round(now - self.start))
            post = {
                "iterations": iterations,
                "best": "-" if best is None else f"{best:.1f}",
                "left": f"{max(0.0, self.deadline - now):.0f}s",
            }
        else:
            self._bar.n = iterations
            post = {"best": "-" if best is None else f"{best:.1f}"}
        self._bar.set_postfix(post, refresh=True)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
