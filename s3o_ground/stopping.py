"""When the budgeted search may stop: the remaining gain is below `--tolerance` (utility units).

Every task-level sequence s of every kept partition has an upper bound U_s of what any of its
groundings can reach (`bounds.sequence_bound`: the chain relaxation with straight-line legs).
With B the best utility found so far and T the tolerance, a sequence is

* *closed* when U_s <= B + T: no grounding of it can beat B by more than T (a proof);
* *settled* when it has two or more independent CMA-ES restarts and its best one, raised by
  the gap between its best two (the last gain a restart brought: the estimate of what one
  more may bring), is at most B + T. For the best sequence this says that two restarts agree
  within T (on generated restaurants the restarts of a sequence near the optimum reach the
  same utility to the last digit in nearly every case); for one well below B that its
  restarts are not spread widely enough to reach B. A restart is CMA-ES and then the climb of
  `samplers.refine` to the local optimum (without it, restarts agreed a few centimetres short
  of the optimum: 1 % lost on 2 of 20 generated restaurants). This part is empirical:
  `python -m benchmarks stopping` measures what it loses against long searches
  (docs/performance.md);
* *open* otherwise: it is grounded (again).

The search stops once no sequence is open and nothing is still running. The groundings are
scheduled highest bound first, in rounds (a sequence's r-th restart only after every open
sequence had r), so the best partitions are grounded first and most of the others are closed
by their bound without being grounded at all. `gain` is the provable part: max_s U_s - B,
what a complete search could still add at most (0 once every sequence is closed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

Key = tuple[int, int]  # (partition rank, sequence index)
DEFAULT_TOLERANCE = 0.5  # utility units: 1/300 of one expected pickup (lambda = 150), 0.2 s of driving


@dataclass(frozen=True)
class Item:
    """One grounding to run: restart `restart` of sequence `sequence` of partition `rank`."""

    rank: int
    sequence: int
    restart: int
    bound: float


@dataclass
class Stopping:
    """The schedule and the stopping rule of one budgeted search (module docstring)."""

    bounds: dict[Key, float]
    tolerance: float
    best: float = -math.inf
    results: dict[Key, list[float]] = field(default_factory=dict)
    running: set[Key] = field(default_factory=set)
    handed: int = 0  # groundings handed out so far

    def closed(self, s: Key) -> bool:
        return self.bounds[s] <= self.best + self.tolerance

    def settled(self, s: Key) -> bool:
        got = sorted(self.results.get(s, ()), reverse=True)
        return len(got) >= 2 and 2 * got[0] - got[1] <= self.best + self.tolerance

    def wanted(self) -> list[Item]:
        """The groundings still to run (none running), fewest restarts then highest bound first."""
        todo = [s for s in self.bounds if s not in self.running and not self.closed(s) and not self.settled(s)]
        todo.sort(key=lambda s: (len(self.results.get(s, ())), -self.bounds[s], s))
        return [Item(s[0], s[1], len(self.results.get(s, ())), self.bounds[s]) for s in todo]

    def take(self, n: int) -> list[Item]:
        """Up to n of the wanted groundings, marked running."""
        items = self.wanted()[: max(0, n)]
        self.running.update((i.rank, i.sequence) for i in items)
        self.handed += len(items)
        return items

    def record(self, item: Item, key: float | None) -> None:
        """A grounding finished (key None: skipped, closed by the bound when it was its turn)."""
        s = (item.rank, item.sequence)
        self.running.discard(s)
        if key is not None:
            self.results.setdefault(s, []).append(key)
            self.best = max(self.best, key)

    def release(self, items: list[Item]) -> None:
        """Items that were handed out but never run (cut for the deadline)."""
        self.running.difference_update((i.rank, i.sequence) for i in items)
        self.handed -= len(items)

    @property
    def done(self) -> bool:
        """Converged: nothing is running and no sequence is open."""
        return not self.running and not self.wanted()

    @property
    def gain(self) -> float:
        """The provable bound on what any grounding could still add to the best (>= 0)."""
        top = max(self.bounds.values(), default=-math.inf)
        return max(0.0, top - self.best) if self.best > -math.inf else math.inf

    @property
    def open(self) -> int:
        """Sequences neither closed nor settled."""
        return sum(1 for s in self.bounds if not self.closed(s) and not self.settled(s))
