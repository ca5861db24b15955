"""The paper's restaurant task generator (Section VI-B): seven tables, dishes, unmapped chairs.

A scene is drawn from `numpy.random.default_rng(seed)` alone, so a seed names a task:

* a 10 m x 10 m room; one long bar (4-5 m x 0.7 m) parallel to a wall with a passage behind
  it, two mid-size tables (1.6 x 0.9 m) and four single-person tables (0.7 x 0.7 m) at
  random positions and yaws. Every table keeps `AISLE` metres (2 x robot radius + 0.3 m)
  from every other table and from the walls, so the navigation map's free space is one
  connected region from which every side of every table can be approached. The layout is
  drawn with the bar along the top wall and then turned by a random multiple of 90 degrees.
* objects ("dishes") on table tops, `OBJECT_INSET` from the edges and `OBJECT_SPACING`
  apart. Some come in close pairs on the bar or a mid-size table (0.2-0.45 m apart) so that
  one base pose reaches both and merging their locations pays off.
* one unmapped chair per object, 0.3-0.8 m (centre) off a table side near the object, at a
  random offset along that side and a random yaw: usually on the side nearest to the object,
  where it blocks the obvious approach, sometimes on another side, where it does not. Chairs
  never overlap a table or another chair.
* the robot starts in free space (its footprint clear of tables, chairs and walls).

Coordinates are rounded to millimetres (yaws to milliradians) *before* any check, so the
checked geometry is the written geometry. A draw that fails a check is redrawn from the same
generator: resampling is as deterministic as the first try, and the same seed gives the
byte-identical file (`scene.dumps()`).
"""

from __future__ import annotations

import math
import re
from typing import Any

import numpy as np
from shapely.geometry import Point, Polygon
from shapely.geometry import box as shapely_box

from s3o_compile.errors import InputError, SceneError
from s3o_compile.scene import FORMAT, Scene
from s3o_compile.scene.fields import NAME_PATTERN
from s3o_compile.world.geometry import box_corners, to_local, to_world

ROOM = 10.0  # m, side of the square room
ROBOT_RADIUS = 0.3
AISLE = 2 * ROBOT_RADIUS + 0.3  # m, least clearance between tables and from tables to walls
BAR_LENGTH = (4.0, 5.0)
BAR_DEPTH = 0.7
BAR_PASSAGE = (0.9, 1.2)  # m, free passage between the bar and its wall
BAR_HEIGHT = 1.0
MID_SIZE = (1.6, 0.9)
SMALL_SIZE = (0.7, 0.7)
TABLE_HEIGHT = 0.75
TABLE_YAW_JITTER = 0.15  # rad, of the mid-size tables around axis-aligned
OBJECT_INSET = 0.1  # m, from a table edge
OBJECT_SPACING = 0.15  # m, least distance between two objects
PAIR_DISTANCE = (0.2, 0.45)  # m, between the two objects of a close pair
CHAIR_SIZE = 0.45
CHAIR_HEIGHT = 0.9
CHAIR_OFFSET = (0.3, 0.8)  # m, chair centre from the table edge
CHAIR_ALONG = 0.4  # m, chair offset along the side from the object
CHAIR_NEAREST_SIDE = 0.6  # probability that the chair stands on the side nearest the object
CHAIR_SIDE_REACH = 0.7  # m, sides farther than this from the object get no chair
CHAIR_GAP = 0.02  # m, least gap between a chair and a table or another chair
START_CLEARANCE = 0.1  # m, extra clearance of the start footprint
SINGLE_WEIGHTS = {"bar": 0.3, "mid": 0.15, "small": 0.1}  # table choice of a lone object
PAIR_WEIGHTS = {"bar": 0.5, "mid": 0.25}  # table choice of a close pair
MAX_ATTEMPTS = 200  # whole-scene redraws before giving up
# Largest object count accepted: seven tables hold at most about this many dishes with a
# chair each (measured: every seed tried places 32 within 2 s; 40 take 9 s on average, 44
# mostly fail after a minute). Larger requests fail at once instead of after minutes.
MAX_OBJECTS = 32
TRIES = 300  # redraws of one table / object / chair / start pose

Rect = tuple[tuple[float, float], tuple[float, float], float]  # centre, size, yaw


def generate_restaurant(seed: int, n_objects: int | tuple[int, int] = (5, 7), name: str | None = None) -> Scene:
    """A validated restaurant scene; `n_objects` is a count or an inclusive (min, max) range."""
    lo, hi = _object_range(n_objects)
    rng = np.random.default_rng(seed)
    count = int(rng.integers(lo, hi + 1))
    name = f"restaurant-{seed:04d}" if name is None else check_name(name, "name")
    for _ in range(MAX_ATTEMPTS):
        document = _draw_scene(rng, count, name)
        if document is None:
            continue
        try:
            return Scene.from_json(document)
        except SceneError:
            continue
    raise InputError(f"n_objects: could not place {count} objects with chairs in {MAX_ATTEMPTS} attempts")


def generate_restaurant_json(
    seed: int, n_objects: int | tuple[int, int] = (5, 7), name: str | None = None
) -> dict[str, Any]:
    """The normalised JSON document of `generate_restaurant`."""
    return generate_restaurant(seed, n_objects, name).to_json()


def check_name(name: str, option: str) -> str:
    """A scene name as the format allows it (it names output folders: never '.', '..' or a
    path), checked before drawing, so a bad one is not reported as a failed draw."""
    if not isinstance(name, str) or not re.fullmatch(NAME_PATTERN, name):
        raise InputError(
            f"{option}: expected a scene name matching {NAME_PATTERN} (no '/', not '.' or '..'), got {name!r}"
        )
    return name


def count_range(value: int | tuple[int, int], field: str, least: int, most: int | None = None) -> tuple[int, int]:
    """A count or a (min, max) pair of counts as (lo, hi), bounded by `least` (and `most`);
    an InputError naming `field` otherwise. Shared by the restaurant and home generators."""
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        lo = hi = int(value)
    else:
        try:
            pair: Any = value  # a bool or a malformed pair fails here and is reported below
            lo, hi = (int(v) for v in pair)
        except (TypeError, ValueError):
            raise InputError(f"{field}: expected a count or a (min, max) pair, got {value!r}") from None
    if most is None and not least <= lo <= hi:
        raise InputError(f"{field}: need {least} <= min <= max, got {lo}-{hi}")
    if most is not None and not least <= lo <= hi <= most:
        raise InputError(f"{field}: need {least} <= min <= max <= {most}, got {lo}-{hi}")
    return lo, hi


def _object_range(n_objects: int | tuple[int, int]) -> tuple[int, int]:
    lo, hi = count_range(n_objects, "n_objects", 1)
    if hi > MAX_OBJECTS:
        raise InputError(
            f"n_objects: at most {MAX_OBJECTS} objects fit the restaurant's seven tables with a chair each, got {hi}"
        )
    return lo, hi


# -- drawing ---------------------------------------------------------------------------


def round_mm(value: float) -> float:
    return round(float(value), 3) + 0.0  # + 0.0 turns -0.0 into 0.0


def wrap_yaw(yaw: float) -> float:
    """`yaw` in [-pi, pi], rounded to milliradians (round(pi, 3) would exceed pi)."""
    wrapped = round_mm(math.atan2(math.sin(yaw), math.cos(yaw)))
    return round_mm(wrapped - 2 * math.pi) if wrapped > math.pi else wrapped


def rect_footprint(rect: Rect) -> Polygon:
    return Polygon(box_corners(*rect))


def _draw_scene(rng: np.random.Generator, count: int, name: str) -> dict[str, Any] | None:
    tables = _draw_tables(rng)
    if tables is None:
        return None
    placed = _draw_objects(rng, tables, count)
    if placed is None:
        return None
    objects, chairs = placed
    obstacles = [rect_footprint(r) for r in tables.values()] + [rect_footprint(c) for c in chairs]
    start = _draw_start(rng, obstacles)
    if start is None:
        return None
    return {
        "format": FORMAT,
        "name": name,
        "workspace": {"min": [0.0, 0.0], "max": [ROOM, ROOM]},
        "robot": {"start": list(start), "radius": ROBOT_RADIUS},
        "tables": [
            {"id": tid, "center": list(c), "size": list(s), "yaw": y, "height": _table_height(tid)}
            for tid, (c, s, y) in tables.items()
        ],
        "obstacles": [
            {
                "id": f"chair-{i + 1}",
                "center": list(c),
                "size": list(s),
                "yaw": y,
                "height": CHAIR_HEIGHT,
                "mapped": False,
            }
            for i, (c, s, y) in enumerate(chairs)
        ],
        "objects": [{"id": f"dish-{i + 1}", "position": list(p), "table": t} for i, (p, t) in enumerate(objects)],
    }


def _table_height(table_id: str) -> float:
    return BAR_HEIGHT if table_id == "bar" else TABLE_HEIGHT


def _draw_tables(rng: np.random.Generator) -> dict[str, Rect] | None:
    """Seven tables, drawn with the bar along the top wall, then turned about the room centre."""
    length = float(rng.uniform(*BAR_LENGTH))
    passage = float(rng.uniform(*BAR_PASSAGE))
    bar_y = ROOM - passage - BAR_DEPTH / 2
    bar_x = float(rng.uniform(AISLE + length / 2, ROOM - AISLE - length / 2))
    canonical: dict[str, Rect] = {"bar": ((bar_x, bar_y), (length, BAR_DEPTH), float(rng.uniform(-0.02, 0.02)))}
    room = shapely_box(AISLE, AISLE, ROOM - AISLE, ROOM - AISLE)
    feet = [rect_footprint(canonical["bar"])]
    specs = [("mid-1", MID_SIZE), ("mid-2", MID_SIZE)] + [(f"small-{i}", SMALL_SIZE) for i in range(1, 5)]
    for tid, size in specs:
        for _ in range(TRIES):
            if size == MID_SIZE:
                yaw = float(rng.integers(0, 2)) * math.pi / 2 + float(rng.uniform(-TABLE_YAW_JITTER, TABLE_YAW_JITTER))
            else:
                yaw = float(rng.uniform(0.0, math.pi / 2))
            centre = (float(rng.uniform(AISLE, ROOM - AISLE)), float(rng.uniform(AISLE, bar_y)))
            foot = rect_footprint((centre, size, yaw))
            if room.covers(foot) and all(foot.distance(f) >= AISLE for f in feet):
                canonical[tid] = (centre, size, yaw)
                feet.append(foot)
                break
        else:
            return None
    turns = int(rng.integers(0, 4))
    tables = {tid: _turned(rect, turns) for tid, rect in canonical.items()}
    # Rounding moves corners by < 2 mm: re-check the clearances on the rounded geometry.
    rounded = [rect_footprint(r) for r in tables.values()]
    inner = shapely_box(AISLE - 0.005, AISLE - 0.005, ROOM - AISLE + 0.005, ROOM - AISLE + 0.005)
    for j, foot in enumerate(rounded):
        if not inner.covers(foot) or any(foot.distance(rounded[i]) < AISLE - 0.005 for i in range(j)):
            return None
    return tables


def _turned(rect: Rect, turns: int) -> Rect:
    """`rect` turned by `turns` quarter turns about the room centre, rounded to millimetres."""
    (x, y), size, yaw = rect
    h = ROOM / 2
    dx, dy = x - h, y - h
    for _ in range(turns):
        dx, dy = -dy, dx
    return (
        (round_mm(h + dx), round_mm(h + dy)),
        (round_mm(size[0]), round_mm(size[1])),
        wrap_yaw(yaw + turns * math.pi / 2),
    )


def local_to_world(rect: Rect, u: float, v: float) -> tuple[float, float]:
    x, y = to_world(rect[0], rect[2], u, v)
    return (round_mm(x), round_mm(y))


def world_to_local(rect: Rect, xy: tuple[float, float]) -> tuple[float, float]:
    return to_local(rect[0], rect[2], xy[0], xy[1])


def _on_top(rect: Rect, xy: tuple[float, float]) -> bool:
    """Whether `xy` lies on the table top at least OBJECT_INSET from every edge (less 1 mm)."""
    u, v = world_to_local(rect, xy)
    (w, d) = rect[1]
    return abs(u) <= w / 2 - OBJECT_INSET + 1e-3 and abs(v) <= d / 2 - OBJECT_INSET + 1e-3


def _draw_objects(
    rng: np.random.Generator, tables: dict[str, Rect], count: int
) -> tuple[list[tuple[tuple[float, float], str]], list[Rect]] | None:
    """Objects (position, table id) and one chair per object, in object order."""
    pairs = int(rng.integers(1, max(1, count // 3) + 1)) if count >= 2 else 0
    kinds = ["pair"] * pairs + ["single"] * (count - 2 * pairs)
    rng.shuffle(kinds)
    objects: list[tuple[tuple[float, float], str]] = []
    chairs: list[Rect] = []
    table_feet = [rect_footprint(r) for r in tables.values()]
    for kind in kinds:
        group = _draw_group(rng, tables, objects, kind)
        if group is None:
            return None
        for xy, tid in group:
            chair = _draw_chair(rng, tables[tid], xy, table_feet, [rect_footprint(c) for c in chairs])
            if chair is None:
                return None
            objects.append((xy, tid))
            chairs.append(chair)
    return objects, chairs


def _pick_table(rng: np.random.Generator, tables: dict[str, Rect], weights: dict[str, float]) -> str:
    ids = [tid for tid in tables if tid.split("-")[0] in weights]
    w = np.array([weights[tid.split("-")[0]] for tid in ids])
    return ids[int(rng.choice(len(ids), p=w / w.sum()))]


def _draw_group(
    rng: np.random.Generator, tables: dict[str, Rect], objects: list[tuple[tuple[float, float], str]], kind: str
) -> list[tuple[tuple[float, float], str]] | None:
    """One lone object or a close pair on one table, clear of the objects already placed."""
    taken = [xy for xy, _ in objects]
    for _ in range(TRIES):
        tid = _pick_table(rng, tables, PAIR_WEIGHTS if kind == "pair" else SINGLE_WEIGHTS)
        rect = tables[tid]
        (w, d) = rect[1]
        u = float(rng.uniform(-w / 2 + OBJECT_INSET, w / 2 - OBJECT_INSET))
        v = float(rng.uniform(-d / 2 + OBJECT_INSET, d / 2 - OBJECT_INSET))
        group = [local_to_world(rect, u, v)]
        if kind == "pair":
            dist, angle = float(rng.uniform(*PAIR_DISTANCE)), float(rng.uniform(-math.pi, math.pi))
            group.append(local_to_world(rect, u + dist * math.cos(angle), v + dist * math.sin(angle)))
        points = taken + group
        spaced = all(math.dist(points[i], points[j]) >= OBJECT_SPACING for j in range(len(points)) for i in range(j))
        if spaced and all(_on_top(rect, xy) for xy in group):
            return [(xy, tid) for xy in group]
    return None


def _draw_chair(
    rng: np.random.Generator, rect: Rect, xy: tuple[float, float], table_feet: list[Polygon], chair_feet: list[Polygon]
) -> Rect | None:
    """A chair off a side of the object's table near the object, clear of tables and chairs."""
    u, v = world_to_local(rect, xy)
    (w, d), yaw = rect[1], rect[2]
    # (axis, sign, distance from the object to that edge) of each side of the table
    sides = [(0, 1.0, w / 2 - u), (0, -1.0, w / 2 + u), (1, 1.0, d / 2 - v), (1, -1.0, d / 2 + v)]
    nearest = min(range(4), key=lambda k: sides[k][2])
    near = [k for k in range(4) if sides[k][2] <= max(CHAIR_SIDE_REACH, sides[nearest][2])]
    room = shapely_box(0.0, 0.0, ROOM, ROOM)
    for _ in range(TRIES):
        k = nearest if rng.random() < CHAIR_NEAREST_SIDE else near[int(rng.integers(0, len(near)))]
        axis, sign, _ = sides[k]
        half_along = (d if axis == 0 else w) / 2
        along = float(
            np.clip((v if axis == 0 else u) + rng.uniform(-CHAIR_ALONG, CHAIR_ALONG), -half_along, half_along)
        )
        out = sign * ((w if axis == 0 else d) / 2 + float(rng.uniform(*CHAIR_OFFSET)))
        cu, cv = (out, along) if axis == 0 else (along, out)
        chair = (
            local_to_world(rect, cu, cv),
            (CHAIR_SIZE, CHAIR_SIZE),
            wrap_yaw(yaw + rng.uniform(-math.pi / 4, math.pi / 4)),
        )
        foot = rect_footprint(chair)
        if (
            room.covers(foot)
            and all(foot.distance(t) >= CHAIR_GAP for t in table_feet)
            and all(foot.distance(c) >= CHAIR_GAP for c in chair_feet)
        ):
            return chair
    return None


def _draw_start(rng: np.random.Generator, obstacles: list[Polygon]) -> tuple[float, float, float] | None:
    """A start pose whose footprint clears every table, chair and wall by START_CLEARANCE."""
    margin = ROBOT_RADIUS + START_CLEARANCE
    for _ in range(TRIES):
        x, y = round_mm(rng.uniform(margin, ROOM - margin)), round_mm(rng.uniform(margin, ROOM - margin))
        yaw = wrap_yaw(rng.uniform(-math.pi, math.pi))
        disc = Point(x, y)
        if all(disc.distance(o) >= margin for o in obstacles):
            return (x, y, yaw)
    return None
