"""The `s3o-result/1` record of one execution and its JSON form.

Outcomes: `failed` maps an object to the reason of its last failed pick (`out of reach`,
`ik failure`, `collision`) or to `skipped` when its goto ended `goal unreachable` and the
pick was not attempted. `profile`, `mode`, `planning_time_s`, `regrounds` and `skipped` are
written for every run except a `kinematic` open-loop one, whose document is the original.

Tidy runs (a scene with place goals, a capacity or a drop-off: `Scene.is_tidy`) add `placed`
(objects resting within `robot.place_tolerance` of their target on its table),
`place_error_m` (distance of every released object from its target) and `goals`, the
outcome of every goal object (`GOAL_OUTCOMES`); `completion` then counts collect and place
goals alike. `collected` keeps its meaning: objects taken into the bin (unloaded ones too).
Collect-only documents have none of these keys.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from s3o_compile.scene import dump_json

FORMAT = "s3o-result/1"
# collected: in the bin or unloaded at the drop-off; placed: within tolerance on its table;
# misplaced: released elsewhere; held: still in the gripper, its place not attempted;
# failed: its last attempt failed (`failed` says why); refused: not attempted because the
# gripper or the bin was full; skipped: not attempted after an unreachable goal; unplanned:
# no step of the plan touches it.
GOAL_OUTCOMES = ("collected", "placed", "misplaced", "held", "failed", "refused", "skipped", "unplanned")
DIGITS = 6  # floats are rounded so files read well and compare across runs


def rounded(value: Any) -> Any:
    """Round every float in a JSON-like value to `DIGITS` decimals."""
    if isinstance(value, float):
        return round(value, DIGITS)
    if isinstance(value, dict):
        return {k: rounded(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [rounded(v) for v in value]
    return value


@dataclass(frozen=True)
class ExecutionResult:
    """What happened when a grounded plan ran: picks, times, replans, time-stamped events."""

    collected: tuple[str, ...]
    failed: dict[str, str]  # object id -> reason of its last failed pick
    completion: float  # fraction of the scene's goal objects collected
    success: bool  # every goal object collected
    execution_time_s: float
    navigation_time_s: float
    replans: int
    seed: int
    events: tuple[dict[str, Any], ...] = field(default=())
    # Written only when set (a `kinematic` open-loop run keeps the original document):
    profile: str | None = None  # robot profile of the time model
    mode: str | None = None  # "open-loop" | "closed-loop"
    planning_time_s: float = 0.0  # re-grounding during execution (included in execution_time_s)
    regrounds: int = 0  # closed-loop re-groundings of the rest of the task
    skipped: tuple[str, ...] = ()  # pickups not attempted because their goal was unreachable
    # Tidy tasks only (None: a collect-only run, whose document has none of these keys):
    placed: tuple[str, ...] | None = None  # placed within tolerance on the target's table, in order
    goals: dict[str, str] | None = None  # goal object -> one of GOAL_OUTCOMES
    place_error_m: dict[str, float] | None = None  # released object -> distance from its target

    def to_json(self) -> dict[str, Any]:
        doc = {
            "format": FORMAT,
            "collected": list(self.collected),
            "failed": dict(self.failed),
            "completion": self.completion,
            "success": self.success,
            "execution_time_s": self.execution_time_s,
            "navigation_time_s": self.navigation_time_s,
            "replans": self.replans,
            "events": [dict(e) for e in self.events],
            "seed": self.seed,
        }
        if self.profile is not None:
            doc.update(
                profile=self.profile,
                mode=self.mode,
                planning_time_s=self.planning_time_s,
                regrounds=self.regrounds,
                skipped=list(self.skipped),
            )
        if self.goals is not None:
            doc.update(
                placed=list(self.placed or ()),
                goals=dict(self.goals),
                place_error_m=dict(self.place_error_m or {}),
            )
        return rounded(doc)

    def dumps(self) -> str:
        return dump_json(self.to_json())

    @classmethod
    def from_json(cls, doc: dict[str, Any]) -> ExecutionResult:
        if doc.get("format") != FORMAT:
            raise ValueError(f"format: expected {FORMAT!r}")
        return cls(
            collected=tuple(doc["collected"]),
            failed=dict(doc["failed"]),
            completion=float(doc["completion"]),
            success=bool(doc["success"]),
            execution_time_s=float(doc["execution_time_s"]),
            navigation_time_s=float(doc["navigation_time_s"]),
            replans=int(doc["replans"]),
            seed=int(doc["seed"]),
            events=tuple(doc["events"]),
            profile=doc.get("profile"),
            mode=doc.get("mode"),
            planning_time_s=float(doc.get("planning_time_s", 0.0)),
            regrounds=int(doc.get("regrounds", 0)),
            skipped=tuple(doc.get("skipped", ())),
            placed=tuple(doc["placed"]) if "placed" in doc else None,
            goals=dict(doc["goals"]) if "goals" in doc else None,
            place_error_m={k: float(v) for k, v in doc["place_error_m"].items()} if "place_error_m" in doc else None,
        )
