"""The grounded plan `s3o-plan/1`: what `s3o-ground` writes and `s3o-exec` runs.

Everything but `timing` is a pure function of the compiled folder, method, backend, seed and
`--iterations`; `timing` (wall-clock seconds) is written only for budgeted runs, so a run with
`--iterations N --seed S` gives a byte-identical file whatever the machine or worker count.
Floats are rounded to 6 decimals.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from s3o_compile.errors import InputError
from s3o_compile.scene import dump_json

FORMAT = "s3o-plan/1"
DIGITS = 6


def _round(value: Any) -> Any:
    if isinstance(value, float):
        return round(value, DIGITS)
    if isinstance(value, dict):
        return {k: _round(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_round(v) for v in value]
    return value


@dataclass(frozen=True)
class GroundedPlan:
    """A task-motion plan: the symbolic plan of one partition with a base pose per goto."""

    scene: str
    scene_sha256: str
    method: str
    backend: str
    state_space: str
    partition_rank: int
    symbolic_plan: tuple[str, ...]
    symbolic_cost: int | None  # tenths of a second, as the backend reported it
    steps: tuple[dict[str, Any], ...]
    utility: float
    expected_collected: float  # sum of Fea^m over the pickups
    estimated_execution_time_s: float  # navigation length / v + delta per pickup
    navigation_length_m: float
    statistics: dict[str, Any]  # iterations, sequences, samples, seed, plans per partition
    timing: dict[str, float] | None = None  # wall-clock seconds; budgeted runs only

    @property
    def gotos(self) -> int:
        return sum(1 for s in self.steps if s["action"] == "goto")

    def to_json(self) -> dict[str, Any]:
        doc = {
            "format": FORMAT, "scene": self.scene, "scene_sha256": self.scene_sha256, "method": self.method,
            "backend": self.backend, "state_space": self.state_space, "partition_rank": self.partition_rank,
            "symbolic_plan": {"steps": list(self.symbolic_plan), "cost": self.symbolic_cost},
            "steps": [dict(s) for s in self.steps], "utility": self.utility,
            "expected_collected": self.expected_collected,
            "estimated_execution_time_s": self.estimated_execution_time_s,
            "navigation_length_m": self.navigation_length_m, "statistics": dict(self.statistics),
        }
        if self.timing is not None:
            doc["timing"] = dict(self.timing)
        return _round(doc)

    def dumps(self) -> str:
        return dump_json(self.to_json())

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "GroundedPlan":
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            raise InputError(f"format: expected {FORMAT!r}, got {d.get('format') if isinstance(d, dict) else d!r}")
        try:
            sym = d["symbolic_plan"]
            return cls(
                d["scene"], d["scene_sha256"], d["method"], d["backend"], d["state_space"], int(d["partition_rank"]),
                tuple(sym["steps"]), sym.get("cost"), tuple(d["steps"]), float(d["utility"]),
                float(d["expected_collected"]), float(d["estimated_execution_time_s"]),
                float(d["navigation_length_m"]), dict(d["statistics"]), d.get("timing"),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(f"{FORMAT}: missing or malformed field {exc}") from None
