"""The state of one execution run: where the robot is, its clocks, what it holds and what
happened (events). The executor, its navigator, its manipulation and the closed-loop
replanner all read and update one `RunState`; it imports nothing of them."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass
class RunState:
    """Mutable bookkeeping of one run (`Executor.run` makes a fresh one)."""

    pose: tuple[float, float, float]
    time: float = 0.0
    driven: float = 0.0
    nav_time: float = 0.0
    planning_time: float = 0.0
    replans: int = 0
    regrounds: int = 0
    collected: list[str] = field(default_factory=list)  # taken into the bin (unloaded ones too)
    failed: dict[str, str] = field(default_factory=dict)  # object -> reason of its last failure
    skipped: list[str] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    in_bin: list[str] = field(default_factory=list)
    unloaded: list[str] = field(default_factory=list)
    placed: list[str] = field(default_factory=list)  # released within tolerance on the target's table
    place_error: dict[str, float] = field(default_factory=dict)  # every released object

    def done(self, oid: str) -> bool:
        """Collected, or released at its target (placed or not): nothing left to try."""
        return oid in self.collected or oid in self.place_error
