"""The scene model: frozen dataclasses for the `s3o-scene/1` format and their JSON forms.

`Scene.from_json` implements ../shared/spec/scene-format.md exactly (defaults included) and
checks every rule of its "must satisfy" list through `rules` (which sits below this module
and reads plain values); `to_json` writes the normalised form (all defaults filled, keys
sorted) that every later stage reads.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from shapely.geometry import Polygon

from s3o_compile.errors import SceneError
from s3o_compile.io import jsonread as jr
from s3o_compile.scene.rules import EXTENT_MAX_M, check, check_tidy
from s3o_compile.world.geometry import box_corners, box_polygon, box_polygons

FORMAT = "s3o-scene/1"
NAME_PATTERN = r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}"  # never "." or "..": names output folders
ID_PATTERN = r"[A-Za-z][A-Za-z0-9_-]{0,63}"

# Documented ranges (beyond them finite values overflow costs, rasters or times later).
COORD_MAX_M = 1e5  # |x|, |y| of every coordinate
SPEED_RANGE = (1e-3, 100.0)  # m/s
PARAM_MAX = 1e6  # lambda, delta, gamma
BUDGET_MAX_S = 86_400.0  # one day

_ID = jr.matching(ID_PATTERN, "id")
_COORD = jr.bounded(-COORD_MAX_M, COORD_MAX_M)
_XY = jr.vector(2, _COORD)
_LENGTH = jr.bounded(0.0, EXTENT_MAX_M, low_open=True)
_SIZE = jr.vector(2, _LENGTH)
_HEIGHT = jr.bounded(0.0, 100.0, low_open=True)
DEFAULT_PLACE_TOLERANCE = 0.10  # m (the spec's default)
CAPACITY_MAX = 10**6
_CAPACITY = jr.integer(1, CAPACITY_MAX)
_TOLERANCE = jr.bounded(0.0, 10.0, low_open=True)
# JSON name -> (converter, default) of the robot's optional numbers.
ROBOT_FIELDS: dict[str, tuple[Any, float]] = {
    "radius": (jr.bounded(0.0, 10.0, low_open=True), 0.3),
    "reach": (jr.bounded(0.0, 100.0, low_open=True), 1.0),
    "speed": (jr.bounded(*SPEED_RANGE), 0.4),
}


def _pose(value: Any, path: str) -> tuple[float, float, float]:
    x, y, yaw = jr.vector(3)(value, path)
    return (_COORD(x, f"{path}[0]"), _COORD(y, f"{path}[1]"), jr.normalise_angle(yaw))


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


# JSON name -> (attribute, converter) of every planner constant.
PARAM_FIELDS: dict[str, tuple[str, Any]] = {
    "K": ("K", jr.integer(1, 1000)),
    "lambda": ("lam", jr.bounded(0.0, PARAM_MAX, low_open=True)),
    "delta": ("delta", jr.bounded(0.0, PARAM_MAX)),
    "gamma": ("gamma", jr.bounded(0.0, PARAM_MAX)),
    "samples_per_sequence": ("samples_per_sequence", jr.integer(1, 1_000_000)),
    "generations": ("generations", jr.integer(1, 10_000)),
    "budget_s": ("budget_s", jr.bounded(0.0, BUDGET_MAX_S, low_open=True)),
    "nav_noise_sigma": ("nav_noise_sigma", jr.bounded(0.0, 10.0)),
}


@dataclass(frozen=True)
class Scene:
    """A validated scene. Build it with `Scene.from_json` or `load_scene`, never by hand
    (only they check the rules of `s3o_compile.scene.rules`)."""

    name: str
    workspace: Workspace
    robot: Robot
    tables: tuple[Table, ...]
    objects: tuple[SceneObject, ...]
    obstacles: tuple[Obstacle, ...] = ()
    goal: tuple[str, ...] = ()  # the collect goals (goal.collect)
    params: Params = field(default_factory=Params)
    places: tuple[PlaceGoal, ...] = ()  # goal.place
    drop_off: str | None = None  # the table where the bin is emptied

    @property
    def is_tidy(self) -> bool:
        """Place goals, a capacity or a drop-off: a tidy task (pickup and delivery)."""
        return bool(self.places) or self.robot.capacity is not None or self.drop_off is not None

    # -- lookups -----------------------------------------------------------------------
    def object(self, object_id: str) -> SceneObject:
        for obj in self.objects:
            if obj.id == object_id:
                return obj
        raise KeyError(object_id)

    def table(self, table_id: str) -> Table:
        for table in self.tables:
            if table.id == table_id:
                return table
        raise KeyError(table_id)

    @property
    def goal_objects(self) -> tuple[SceneObject, ...]:
        wanted = set(self.goal)
        return tuple(o for o in self.objects if o.id in wanted)

    @property
    def mapped_obstacles(self) -> tuple[Obstacle, ...]:
        return tuple(o for o in self.obstacles if o.mapped)

    @property
    def unmapped_obstacles(self) -> tuple[Obstacle, ...]:
        return tuple(o for o in self.obstacles if not o.mapped)

    # -- JSON --------------------------------------------------------------------------
    @classmethod
    def from_json(cls, document: Any) -> Scene:
        """Parse and validate a decoded JSON document; raises SceneError naming the field."""
        root = jr.Reader(document, "")
        fmt = root.get("format", lambda v, p: v)
        if fmt != FORMAT:
            raise SceneError("format", f"expected {FORMAT!r}, got {json.dumps(fmt)}")
        name = root.get("name", jr.matching(NAME_PATTERN, "name"))
        ws = root.object("workspace")
        workspace = Workspace(ws.get("min", _XY), ws.get("max", _XY))
        ws.finish()
        rb = root.object("robot")
        robot = Robot(
            start=rb.get("start", _pose),
            **{key: rb.get(key, convert, default) for key, (convert, default) in ROBOT_FIELDS.items()},
            capacity=rb.get("capacity", _CAPACITY, None),
            place_tolerance=rb.get("place_tolerance", _TOLERANCE, DEFAULT_PLACE_TOLERANCE),
        )
        rb.finish()
        tables = tuple(_box(Table, v, p, read_mapped=False) for v, p in jr.items(root, "tables", required=True))
        if not tables:
            raise SceneError("tables", "at least one table is required")
        obstacles = tuple(
            _box(Obstacle, v, p, read_mapped=True) for v, p in jr.items(root, "obstacles", required=False)
        )
        raw_objects = [_object(v, p) for v, p in jr.items(root, "objects", required=True)]
        if not raw_objects:
            raise SceneError("objects", "at least one object is required")
        goal_reader = root.object("goal", default_empty=True)
        goal_items = jr.items(goal_reader, "collect", required=False) if goal_reader.has("collect") else None
        place_items = [_place(v, p) for v, p in jr.items(goal_reader, "place", required=False)]
        goal_reader.finish()
        drop_off = root.get("drop_off", _ID, None)
        pr = root.object("params", default_empty=True)
        params = Params(**{attr: pr.get(key, conv) for key, (attr, conv) in PARAM_FIELDS.items() if pr.has(key)})
        pr.finish()
        root.finish()
        if params.samples_per_sequence % params.generations:
            raise SceneError(
                "params.generations", f"must divide params.samples_per_sequence ({params.samples_per_sequence})"
            )

        placed = [(oid, pos, table or "") for oid, pos, table in raw_objects]
        moved = {oid for oid, _ in place_items}
        if goal_items is None:  # default: every object that is not placed is collected
            goal = tuple(p[0] for p in placed if p[0] not in moved)
        else:
            goal = tuple(_ID(v, p) for v, p in goal_items)
        table_feet = list(zip([t.id for t in tables], footprints(tables)))
        on = check(
            workspace=(workspace.min, workspace.max),
            tables=table_feet,
            obstacles=list(zip([o.id for o in obstacles], footprints(obstacles))),
            objects=placed,
            start=robot.start,
            radius=robot.radius,
            goal=goal,
        )
        target_tables = check_tidy(
            tables=table_feet,
            objects=[(oid, pos) for oid, pos, _ in placed],
            collect=goal,
            places=place_items,
            tolerance=robot.place_tolerance,
            capacity=robot.capacity,
            drop_off=drop_off,
        )
        objects = tuple(SceneObject(oid, pos, table) for (oid, pos, _), table in zip(placed, on))
        places = tuple(PlaceGoal(oid, at, table) for (oid, at), table in zip(place_items, target_tables))
        return cls(
            name=name,
            workspace=workspace,
            robot=robot,
            tables=tables,
            objects=objects,
            obstacles=obstacles,
            goal=goal,
            params=params,
            places=places,
            drop_off=drop_off,
        )

    def to_json(self) -> dict[str, Any]:
        """The normalised document: every default written out (the tidy keys only in tidy scenes)."""
        doc: dict[str, Any] = {
            "format": FORMAT,
            "name": self.name,
            "workspace": self.workspace.to_json(),
            "robot": self.robot.to_json(),
            "tables": [t.to_json() for t in self.tables],
            "obstacles": [o.to_json() for o in self.obstacles],
            "objects": [o.to_json() for o in self.objects],
            "goal": {"collect": list(self.goal)},
            "params": self.params.to_json(),
        }
        if self.places:  # the tidy keys only where present: other scenes keep their normal form (and hash)
            doc["goal"]["place"] = [p.to_json() for p in self.places]
            doc["robot"]["place_tolerance"] = self.robot.place_tolerance
        if self.drop_off is not None:
            doc["drop_off"] = self.drop_off
        return doc

    def dumps(self) -> str:
        """Canonical text: sorted keys, two-space indent, trailing newline."""
        return dump_json(self.to_json())

    def sha256(self) -> str:
        """Hash of the normalised scene, written into every compiled file."""
        canonical = json.dumps(self.to_json(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(canonical.encode()).hexdigest()


def footprints(boxes: Sequence[Box]) -> list[Polygon]:
    """The footprints of many boxes at once (a 5,000-table scene in milliseconds): see
    `world.geometry.box_polygons`."""
    return box_polygons([b.center for b in boxes], [b.size for b in boxes], [b.yaw for b in boxes])


def dump_json(document: Any) -> str:
    """The project's one JSON writer: sorted keys, deterministic, newline-terminated; lists
    of plain values stay on one line so that coordinates read as `[x, y]`."""
    return _dump(document, "") + "\n"


def _dump(value: Any, indent: str) -> str:
    inner = indent + "  "
    if isinstance(value, dict):
        if not value:
            return "{}"
        body = ",\n".join(f"{inner}{json.dumps(str(k))}: {_dump(value[k], inner)}" for k in sorted(value))
        return "{\n" + body + "\n" + indent + "}"
    if isinstance(value, (list, tuple)):
        if all(not isinstance(v, (dict, list, tuple)) for v in value):
            return "[" + ", ".join(json.dumps(v, allow_nan=False) for v in value) + "]"
        return "[\n" + ",\n".join(inner + _dump(v, inner) for v in value) + "\n" + indent + "]"
    return json.dumps(value, allow_nan=False)


def _box(cls: type, value: Any, path: str, read_mapped: bool) -> Any:
    rd = jr.Reader(value, path)
    kwargs = dict(
        id=rd.get("id", _ID),
        center=rd.get("center", _XY),
        size=rd.get("size", _SIZE),
        yaw=rd.get("yaw", jr.angle),
        height=rd.get("height", _HEIGHT),
    )
    if read_mapped:
        kwargs["mapped"] = rd.get("mapped", jr.boolean, False)
    rd.finish()
    return cls(**kwargs)


def _object(value: Any, path: str) -> tuple[str, tuple[float, float], str | None]:
    rd = jr.Reader(value, path)
    result = (rd.get("id", _ID), rd.get("position", _XY), rd.get("table", _ID, None))
    rd.finish()
    return result


def _place(value: Any, path: str) -> tuple[str, tuple[float, float]]:
    rd = jr.Reader(value, path)
    result = (rd.get("object", _ID), rd.get("at", _XY))
    rd.finish()
    return result


def load_scene(path: str | Path) -> Scene:
    """Read, parse and validate a scene file."""
    return Scene.from_json(jr.read_json_file(path))


def loads_scene(text: str, source: str = "<scene>") -> Scene:
    return Scene.from_json(jr.parse_json_text(text, source))


def numeric_ranges() -> dict[str, dict[str, Any]]:
    """The range of every bounded number, keyed by its place in the shipped JSON Schema (a
    `/`-separated pointer), as JSON Schema keywords: the reader is the source of truth and a
    test keeps the schema in step."""
    ranges = {f"properties/params/properties/{key}": conv.json_schema for key, (_, conv) in PARAM_FIELDS.items()}
    ranges |= {f"properties/robot/properties/{key}": conv.json_schema for key, (conv, _) in ROBOT_FIELDS.items()}
    ranges |= {
        "properties/robot/properties/capacity": _CAPACITY.json_schema,
        "properties/robot/properties/place_tolerance": _TOLERANCE.json_schema,
    }
    ranges |= {
        "$defs/xy/items": _COORD.json_schema,
        "$defs/size/items": _LENGTH.json_schema,
        "$defs/table/properties/height": _HEIGHT.json_schema,
        "$defs/obstacle/properties/height": _HEIGHT.json_schema,
    }
    return ranges


def schema_path() -> Path:
    """The JSON Schema of the format shipped in the package (structure only; the geometric
    rules are checked by `Scene.from_json`)."""
    return Path(__file__).with_name("schema") / "s3o-scene-1.schema.json"
