"""The symbolic task of one partition: what every emitter writes and every backend solves.

It is the boundary between the state-space optimiser (which decides the locations and their
representative poses) and the planner files (PDDL, ASP). Costs are integers in tenths of a
second so that PDDL action costs, ASP `#minimize` and the plan cost all agree exactly.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

START = "start"  # scene-side id of the robot's start location (its start pose)


@dataclass(frozen=True)
class SymbolicTask:
    """A visit-and-pick task over symbolic locations, in the scene's own ids.

    `locations[0]` is always `START`; `travel[i][j]` is the cost of goto(locations[i],
    locations[j]) = round(10 * (len/v + gamma)); `placement` maps every goal object to the
    location whose region it belongs to; `pickup_cost` = round(10 * delta).
    """

    domain_name: str
    scene_name: str
    scene_sha256: str
    rank: int
    locations: tuple[str, ...]
    placement: tuple[tuple[str, str], ...]  # (object id, location id), goal objects only
    travel: tuple[tuple[int, ...], ...]
    pickup_cost: int
    representatives: tuple[tuple[float, float], ...]  # pose (x, y) of each location
    params: tuple[tuple[str, Any], ...] = ()  # scene planner constants, for file headers

    @property
    def start(self) -> str:
        return self.locations[0]

    @property
    def goal(self) -> tuple[str, ...]:
        return tuple(o for o, _ in self.placement)

    def location_of(self, object_id: str) -> str:
        return dict(self.placement)[object_id]

    def cost(self, frm: str, to: str) -> int:
        index = {l: i for i, l in enumerate(self.locations)}
        return self.travel[index[frm]][index[to]]

    def to_json(self) -> dict[str, Any]:
        return {
            "domain_name": self.domain_name, "scene_name": self.scene_name,
            "scene_sha256": self.scene_sha256, "rank": self.rank,
            "locations": list(self.locations),
            "placement": [list(p) for p in self.placement],
            "travel": [list(r) for r in self.travel], "pickup_cost": self.pickup_cost,
            "representatives": [list(r) for r in self.representatives],
            "params": {k: v for k, v in self.params},
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "SymbolicTask":
        return cls(
            domain_name=d["domain_name"], scene_name=d["scene_name"], scene_sha256=d["scene_sha256"],
            rank=int(d["rank"]), locations=tuple(d["locations"]),
            placement=tuple((o, l) for o, l in d["placement"]),
            travel=tuple(tuple(int(c) for c in r) for r in d["travel"]), pickup_cost=int(d["pickup_cost"]),
            representatives=tuple((float(x), float(y)) for x, y in d["representatives"]),
            params=tuple(sorted(d.get("params", {}).items())),
        )
