"""The elements of a scene: frozen dataclasses of the boxes, objects, robot, place goals,
workspace and planner constants, each with its JSON form.

Kept apart from `model`, which holds the `Scene` that assembles and validates them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from shapely.geometry import Polygon

from s3o_compile.scene.fields import DEFAULT_PLACE_TOLERANCE
from s3o_compile.world.geometry import box_corners, box_polygon, box_polygons


@dataclass(frozen=True)
class Box:
    """An oriented box on the floor: a table or an obstacle."""

    id: str
    center: tuple[float, float]
    size: tuple[float, float]
    yaw: float
    height: float

    def corners(self) -> list[tuple[float, float]]:
        return box_corners(self.center, self.size, self.yaw)

    def footprint(self) -> Polygon:
        return box_polygon(self.center, self.size, self.yaw)

    def _json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "center": list(self.center),
            "size": list(self.size),
            "yaw": self.yaw,
            "height": self.height,
        }


@dataclass(frozen=True)
class Table(Box):
    """A table; objects stand on its top at `height`."""

    def to_json(self) -> dict[str, Any]:
        return self._json()


@dataclass(frozen=True)
class Obstacle(Box):
    """Furniture in the way; `mapped=False` means the navigation map lacks it."""

    mapped: bool = False

    def to_json(self) -> dict[str, Any]:
        return {**self._json(), "mapped": self.mapped}


@dataclass(frozen=True)
class SceneObject:
    """An object to collect; `table` is the table whose top holds it (always filled)."""

    id: str
    position: tuple[float, float]
    table: str

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "position": list(self.position), "table": self.table}


@dataclass(frozen=True)
class Robot:
    """The mobile manipulator: start pose, footprint radius, arm reach and base speed."""

    start: tuple[float, float, float]
    radius: float = 0.3
    reach: float = 1.0
    speed: float = 0.4
    capacity: int | None = None  # objects the bin holds; None: no limit (the paper's assumption)
    place_tolerance: float = DEFAULT_PLACE_TOLERANCE  # m: how far from its target a placed object may rest

    def to_json(self) -> dict[str, Any]:
        """The robot's keys; the tidy-task keys only where they mean something (a capacity, or
        place goals: see `Scene.to_json`), so scenes without them keep their normal form."""
        out: dict[str, Any] = {
            "start": list(self.start),
            "radius": self.radius,
            "reach": self.reach,
            "speed": self.speed,
        }
        if self.capacity is not None:
            out["capacity"] = self.capacity
        return out


@dataclass(frozen=True)
class PlaceGoal:
    """A place goal: `object` must end on the top of `table` within the tolerance of `at`."""

    object: str
    at: tuple[float, float]
    table: str

    def to_json(self) -> dict[str, Any]:
        return {"object": self.object, "at": list(self.at)}


@dataclass(frozen=True)
class Workspace:
    """The floor rectangle; its border is a wall."""

    min: tuple[float, float]
    max: tuple[float, float]

    @property
    def width(self) -> float:
        return self.max[0] - self.min[0]

    @property
    def depth(self) -> float:
        return self.max[1] - self.min[1]

    def polygon(self) -> Polygon:
        (x0, y0), (x1, y1) = self.min, self.max
        return Polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])

    def to_json(self) -> dict[str, Any]:
        return {"min": list(self.min), "max": list(self.max)}


@dataclass(frozen=True)
class Params:
    """Planner constants (the paper's experimental values are the defaults)."""

    K: int = 5
    lam: float = 150.0  # JSON name "lambda"
    delta: float = 5.0
    gamma: float = 20.0
    samples_per_sequence: int = 200
    generations: int = 20
    budget_s: float = 300.0
    nav_noise_sigma: float = 0.177

    @property
    def population(self) -> int:
        return self.samples_per_sequence // self.generations

    def to_json(self) -> dict[str, Any]:
        return {
            "K": self.K,
            "lambda": self.lam,
            "delta": self.delta,
            "gamma": self.gamma,
            "samples_per_sequence": self.samples_per_sequence,
            "generations": self.generations,
            "budget_s": self.budget_s,
            "nav_noise_sigma": self.nav_noise_sigma,
        }


def footprints(boxes: Sequence[Box]) -> list[Polygon]:
    """The footprints of many boxes at once (a 5,000-table scene in milliseconds): see
    `world.geometry.box_polygons`."""
    return box_polygons([b.center for b in boxes], [b.size for b in boxes], [b.yaw for b in boxes])
