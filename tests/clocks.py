"""Clocks for the tests of timeouts and deadlines (issue 28): a deadline passes because the test
says so, never because the machine is fast, slow or loaded. A clock is replaced in one module
only (its `time` global becomes a copy of the time module with some functions swapped), so
pytest, the solver's child processes and every other module keep the real one."""

from __future__ import annotations

import time
import types

import pytest

DAY = 86_400.0


class StallingClock:
    """The real clock until `stall()`; from then on every reading is a day after the previous
    one, as on an infinitely slow machine: a deadline (at most a day away) set from one reading
    has passed at the next. `readings` counts the readings, so a test can check that the code
    under test really asked this clock."""

    def __init__(self, stalled: bool = True) -> None:
        self.stalled = stalled
        self.readings = 0
        self._late = 0.0

    def stall(self) -> None:
        self.stalled = True

    def __call__(self) -> float:
        self.readings += 1
        if self.stalled:
            self._late += DAY
        return time.perf_counter() + self._late


class FrozenClock:
    """A clock that never moves: no time passes between two readings, however slow the machine."""

    def __init__(self, at: float = 1_000.0) -> None:
        self.at = at
        self.readings = 0

    def __call__(self) -> float:
        self.readings += 1
        return self.at


def replace_clock(monkeypatch: pytest.MonkeyPatch, module: types.ModuleType, clock, *names: str):
    """`module.time.<name>` reads `clock` for each of `names` (perf_counter, monotonic) until the
    test ends; the module's other uses of `time` stay real. Returns `clock`."""
    fake = types.SimpleNamespace(**{n: getattr(time, n) for n in dir(time) if not n.startswith("__")})
    for name in names:
        setattr(fake, name, clock)
    monkeypatch.setattr(module, "time", fake)
    return clock
