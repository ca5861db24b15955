"""A multi-room home generator (issue 14): rooms, walls with doors, furniture of several heights.

A scene is drawn from `numpy.random.default_rng(seed)` alone, so a seed names a task:

* 2-6 rooms in one or two rows (2-3 rooms per row) inside the workspace, separated by
  walls: mapped obstacles `WALL_THICKNESS` thick and `WALL_HEIGHT` tall. Every wall between
  two rooms of a row has a door, and the wall between the rows has at least one (more
  with probability `EXTRA_DOOR`), so every room is reachable; doors are 0.8-1.0 m wide,
  i.e. 0.2-0.4 m of free space for the 0.3 m base: the narrow passages of the geodesic.
  In front of each door, on both sides, a keep-out zone stays free of furniture and clutter.
* furniture, all `tables` of the format (surfaces objects stand on), of four kinds:
  dining/desk tables (0.75 m) and low coffee tables (0.45 m) stand free, `AISLE` from every
  wall and other piece; counters (0.9 m) and shelves (1.0-1.4 m: the highest surface the arm
  still reaches, boom centre 0.11 m above the top, lift up to 1.6 m) stand against a wall.
  Every kind appears at least once in a home, and carries at least one object.
* objects on the surfaces, `OBJECT_INSET` from the edges and `OBJECT_SPACING` apart, some in
  close pairs that one base pose reaches; collect-only goals (every object).
* unmapped clutter (chairs near tables, boxes near any surface) near about `CLUTTER_P` of the
  objects, on a side of their surface near the object, inside the object's room and out of
  the door zones.
* the robot starts in free space (footprint clear of everything by `START_CLEARANCE`).

Coordinates are rounded to millimetres before any check, so the checked geometry is the
written geometry. A draw that fails a check (including "every object has base poses in the
start's free component, within reach, whose arm approach crosses no taller furniture or
wall") is redrawn from the same generator, so the same seed gives the byte-identical file.
Clutter that leaves an object fewer than `MIN_POSES` such poses on the true map is removed
instead (`unpickable`): clutter makes picks harder, never impossible.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Point, Polygon
from shapely.geometry import box as shapely_box
from shapely.ops import unary_union

from s3o_compile.errors import InputError, SceneError
from s3o_compile.scene import FORMAT, Scene
from s3o_compile.scene.generator import _footprint, _local_to_world, _mm, _world_to_local, _wrap, count_range
from s3o_compile.world.arm import blocks_arm

ROBOT_RADIUS = 0.3
REACH = 1.0
ROOMS = (2, 6)  # default range of the room count
OBJECTS = (10, 60)  # default range of the object count
MAX_ROOMS = 6
MAX_OBJECTS = 120
ROOM_WIDTH = (3.8, 5.0)  # m, per room of the fullest row
ROOM_DEPTH = (3.6, 4.8)  # m, per row
MIN_ROOM_WIDTH = 3.2
WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.0
DOOR_WIDTH = (0.8, 1.0)
DOOR_END_CLEARANCE = 0.35  # m, door edge to the end of its wall
DOOR_ZONE_DEPTH = 1.0  # m, keep-out zone in front of a door (each side)
DOOR_ZONE_MARGIN = 0.2  # m, of the zone beyond each door edge
EXTRA_DOOR = 0.4  # probability of a second door in the wall between the rows
AISLE = 2 * ROBOT_RADIUS + 0.3  # m, least clearance between pieces, and free pieces to walls
WALL_GAP = 0.02  # m, between a wall-standing piece and its wall
OBJECT_INSET = 0.1
OBJECT_SPACING = 0.15
PAIR_DISTANCE = (0.2, 0.45)
CLUTTER_P = 0.4
CLUTTER_OFFSET = (0.3, 0.7)  # m, clutter centre from the surface edge
CLUTTER_ALONG = 0.4
CLUTTER_GAP = 0.02
CHAIR = ((0.45, 0.45), 0.9)  # size, height
BOX_SIZE = (0.3, 0.5)
BOX_HEIGHT = (0.3, 0.6)
START_CLEARANCE = 0.1
REACH_MARGIN = 0.05  # m: an object counts as reachable from a pose this much inside the reach
MIN_POSES = 40  # free base-pose pixels (0.1 m^2) an object needs: fewer blur below Fea^m's 2 % cut
CLUTTER_RADIUS = 1.5  # m: clutter this near an unpickable object may be taken away
MAX_ATTEMPTS = 100
TRIES = 200


@dataclass(frozen=True)
class Kind:
    """A kind of furniture: size ranges (w along the wall or long side, d), height range, placement."""

    width: tuple[float, float]
    depth: tuple[float, float]
    height: tuple[float, float]
    against_wall: bool
    weight: float  # chance of an extra piece being this kind


KINDS: dict[str, Kind] = {
    "table": Kind((1.0, 1.6), (0.7, 0.9), (0.75, 0.75), False, 0.3),
    "counter": Kind((1.4, 2.4), (0.6, 0.6), (0.9, 0.9), True, 0.25),
    "shelf": Kind((0.8, 1.4), (0.4, 0.4), (1.0, 1.4), True, 0.25),
    "coffee": Kind((0.8, 1.2), (0.5, 0.6), (0.45, 0.45), False, 0.2),
}

_Rect = tuple[tuple[float, float], tuple[float, float], float]


@dataclass
class _Room:
    x0: float
    y0: float
    x1: float
    y1: float  # interior (between wall faces)

    def polygon(self) -> Polygon:
        return shapely_box(self.x0, self.y0, self.x1, self.y1)


def generate_home(
    seed: int, n_objects: int | tuple[int, int] = OBJECTS, rooms: int | tuple[int, int] = ROOMS, name: str | None = None
) -> Scene:
    """A validated home scene; counts are a number or an inclusive (min, max) range."""
    olo, ohi = count_range(n_objects, "n_objects", 1, MAX_OBJECTS)
    rlo, rhi = count_range(rooms, "rooms", 2, MAX_ROOMS)
    rng = np.random.default_rng(seed)
    n_rooms = int(rng.integers(rlo, rhi + 1))
    count = int(rng.integers(olo, ohi + 1))
    name = f"home-{seed:04d}" if name is None else name
    for _ in range(MAX_ATTEMPTS):
        document = _draw_home(rng, n_rooms, count, name)
        if document is None:
            continue
        scene = _clear_for_picking(document)
        if scene is not None:
            return scene
    raise InputError(f"n_objects: could not place {count} objects in {n_rooms} rooms in {MAX_ATTEMPTS} attempts")


def generate_home_json(
    seed: int, n_objects: int | tuple[int, int] = OBJECTS, rooms: int | tuple[int, int] = ROOMS, name: str | None = None
) -> dict[str, Any]:
    """The normalised JSON document of `generate_home`."""
    return generate_home(seed, n_objects, rooms, name).to_json()


# -- layout ----------------------------------------------------------------------------


def _draw_home(rng: np.random.Generator, n_rooms: int, count: int, name: str) -> dict[str, Any] | None:
    rows = [n_rooms] if n_rooms <= 3 else [n_rooms // 2, n_rooms - n_rooms // 2]
    width = _cm(max(rows) * rng.uniform(*ROOM_WIDTH))
    depths = [_cm(rng.uniform(*ROOM_DEPTH)) for _ in rows]
    rooms, walls, zones = _walls_and_doors(rng, rows, width, depths)
    height = _cm(sum(depths))
    if rooms is None:
        return None
    surfaces = _draw_furniture(rng, rooms, walls, zones, count)
    if surfaces is None:
        return None
    objects = _draw_objects(rng, surfaces, count)
    if objects is None:
        return None
    clutter = _draw_clutter(rng, rooms, surfaces, objects, walls, zones)
    start = _draw_start(
        rng,
        rooms,
        [_footprint(r) for r in walls] + [_footprint(s[2]) for s in surfaces] + [_footprint(c[1]) for c in clutter],
        width,
        height,
    )
    if start is None:
        return None
    obstacles = [
        {"id": f"wall-{i + 1}", "center": list(c), "size": list(s), "yaw": y, "height": WALL_HEIGHT, "mapped": True}
        for i, (c, s, y) in enumerate(walls)
    ]
    obstacles += [
        {"id": cid, "center": list(c), "size": list(s), "yaw": y, "height": h, "mapped": False}
        for cid, (c, s, y), h in clutter
    ]
    return {
        "format": FORMAT,
        "name": name,
        "workspace": {"min": [0.0, 0.0], "max": [width, height]},
        "robot": {"start": list(start), "radius": ROBOT_RADIUS, "reach": REACH},
        "tables": [
            {"id": sid, "center": list(c), "size": list(s), "yaw": y, "height": h}
            for sid, _, (c, s, y), h, _ in surfaces
        ],
        "obstacles": obstacles,
        "objects": [{"id": f"item-{i + 1}", "position": list(p), "table": sid} for i, (p, sid) in enumerate(objects)],
    }


def _cm(value: float) -> float:
    """Wall lines and doors on a centimetre grid, so that wall boxes end exactly on them."""
    return round(float(value), 2) + 0.0


def _split(rng: np.random.Generator, total: float, n: int) -> list[float] | None:
    """`n` widths summing to `total`, each at least MIN_ROOM_WIDTH."""
    spare = total - n * MIN_ROOM_WIDTH
    if spare < 0:
        return None
    shares = rng.dirichlet(np.full(n, 3.0)) * spare
    return [MIN_ROOM_WIDTH + float(s) for s in shares]


def _walls_and_doors(
    rng: np.random.Generator, rows: list[int], width: float, depths: list[float]
) -> tuple[list[_Room] | None, list[_Rect], list[Polygon]]:
    """Rooms (interiors), wall boxes (doors are the gaps between them) and the door zones."""
    h = WALL_THICKNESS / 2
    rooms: list[_Room] = []
    walls: list[_Rect] = []
    zones: list[Polygon] = []
    y_lines = [0.0]
    for d in depths:
        y_lines.append(_cm(y_lines[-1] + d))
    spans: list[list[tuple[float, float]]] = []  # per row, the (x0, x1) boundary lines of its rooms
    for j, n in enumerate(rows):
        widths = _split(rng, width, n)
        if widths is None:
            return None, [], []
        xs = [0.0]
        for w in widths[:-1]:
            xs.append(_cm(xs[-1] + w))
        xs.append(width)
        spans.append(list(zip(xs[:-1], xs[1:])))
        ylo = y_lines[j] + (h if j > 0 else 0.0)
        yhi = y_lines[j + 1] - (h if j < len(rows) - 1 else 0.0)
        for i, (xa, xb) in enumerate(spans[-1]):
            rooms.append(_Room(xa + (h if i > 0 else 0.0), ylo, xb - (h if i < n - 1 else 0.0), yhi))
        for x in xs[1:-1]:  # a vertical wall with one door
            door = _door(rng, ylo, yhi)
            if door is None:
                return None, [], []
            walls += _wall_segments(x, (ylo, yhi), [door], vertical=True)
            zones.append(_zone(x, door, vertical=True))
    for j in range(len(rows) - 1):  # the horizontal wall between rows j and j+1
        y = y_lines[j + 1]
        overlaps = []
        for xa, xb in spans[j]:
            for xc, xd in spans[j + 1]:
                lo = max(xa, xc) + (h if max(xa, xc) > 0 else 0.0)
                hi = min(xb, xd) - (h if min(xb, xd) < width else 0.0)
                if hi - lo >= DOOR_WIDTH[1] + 2 * DOOR_END_CLEARANCE:
                    overlaps.append((lo, hi))
        if not overlaps:
            return None, [], []
        chosen = [overlaps[int(rng.integers(len(overlaps)))]]
        rest = [o for o in overlaps if o != chosen[0]]
        if rest and rng.random() < EXTRA_DOOR:
            chosen.append(rest[int(rng.integers(len(rest)))])
        doors = sorted(d for d in (_door(rng, lo, hi) for lo, hi in chosen) if d is not None)
        if len(doors) != len(chosen):
            return None, [], []
        walls += _wall_segments(y, (0.0, width), doors)
        zones += [_zone(y, door, vertical=False) for door in doors]
    return rooms, walls, zones


def _door(rng: np.random.Generator, lo: float, hi: float) -> tuple[float, float] | None:
    """(start, end) of a door along a wall span [lo, hi]."""
    w = _cm(rng.uniform(*DOOR_WIDTH))
    a, b = lo + DOOR_END_CLEARANCE, hi - DOOR_END_CLEARANCE - w
    if b < a:
        return None
    start = _cm(rng.uniform(a, b))
    return (start, _cm(start + w))


def _wall_segments(
    c: float, span: tuple[float, float], doors: list[tuple[float, float]], vertical: bool = False
) -> list[_Rect]:
    """Boxes of a wall along x (or y if `vertical`) at coordinate `c`, with gaps at `doors`."""
    out: list[_Rect] = []
    cuts = [span[0]] + [v for d in doors for v in d] + [span[1]]
    for a, b in zip(cuts[::2], cuts[1::2]):
        if b - a < 1e-3:
            continue
        mid, length = _mm((a + b) / 2), _mm(b - a)
        if vertical:
            out.append(((c, mid), (WALL_THICKNESS, length), 0.0))
        else:
            out.append(((mid, c), (length, WALL_THICKNESS), 0.0))
    return out


def _zone(c: float, door: tuple[float, float], vertical: bool) -> Polygon:
    a, b = door[0] - DOOR_ZONE_MARGIN, door[1] + DOOR_ZONE_MARGIN
    if vertical:
        return shapely_box(c - DOOR_ZONE_DEPTH, a, c + DOOR_ZONE_DEPTH, b)
    return shapely_box(a, c - DOOR_ZONE_DEPTH, b, c + DOOR_ZONE_DEPTH)


# -- furniture -------------------------------------------------------------------------

_Surface = tuple[str, str, _Rect, float, int]  # id, kind, rect, height, room index


def _draw_furniture(
    rng: np.random.Generator, rooms: list[_Room], walls: list[_Rect], zones: list[Polygon], count: int
) -> list[_Surface] | None:
    """Pieces per room; every kind at least once somewhere (else None: redraw)."""
    kinds = list(KINDS)
    per_room = max(2, min(5, math.ceil(count / 5 / len(rooms))))
    plan: list[list[str]] = [[] for _ in rooms]
    for i, k in enumerate(rng.permutation(kinds)):
        plan[int(rng.integers(len(rooms))) if i >= len(rooms) else i].append(str(k))
    weights = np.array([KINDS[k].weight for k in kinds])
    for items in plan:
        extra = per_room + int(rng.integers(0, 2)) - len(items)
        items += [kinds[int(rng.choice(len(kinds), p=weights / weights.sum()))] for _ in range(max(0, extra))]
    wall_feet = [_footprint(w) for w in walls]
    surfaces: list[_Surface] = []
    numbers = {k: 0 for k in kinds}
    for r, items in enumerate(plan):
        feet: list[Polygon] = []  # pieces of this room (walls separate the rooms)
        for k in items:
            rect = _place_piece(rng, rooms[r], KINDS[k], feet, wall_feet, zones)
            if rect is None:
                continue
            numbers[k] += 1
            spec = KINDS[k]
            height = _cm(rng.uniform(*spec.height))
            surfaces.append((f"{k}-{numbers[k]}", k, rect, height, r))
            feet.append(_footprint(rect))
    if any(n == 0 for n in numbers.values()):
        return None
    return surfaces


def _place_piece(
    rng: np.random.Generator,
    room: _Room,
    kind: Kind,
    feet: list[Polygon],
    wall_feet: list[Polygon],
    zones: list[Polygon],
) -> _Rect | None:
    """A piece against a wall of the room, or free standing AISLE from its walls; AISLE from
    the room's other pieces `feet`, out of the door zones. Cheap bounding-box tests first."""
    lo = (room.x0, room.y0) if kind.against_wall else (room.x0 + AISLE, room.y0 + AISLE)
    hi = (room.x1, room.y1) if kind.against_wall else (room.x1 - AISLE, room.y1 - AISLE)
    for _ in range(TRIES):
        w, d = _cm(rng.uniform(*kind.width)), _cm(rng.uniform(*kind.depth))
        if kind.against_wall:
            side = int(rng.integers(4))
            along = (room.x0, room.x1) if side < 2 else (room.y0, room.y1)
            a0, a1 = along[0] + WALL_GAP + w / 2, along[1] - WALL_GAP - w / 2
            if a1 < a0:
                continue
            a = float(rng.uniform(a0, a1))
            centre, yaw = [
                ((a, room.y0 + WALL_GAP + d / 2), 0.0),
                ((a, room.y1 - WALL_GAP - d / 2), 0.0),
                ((room.x0 + WALL_GAP + d / 2, a), math.pi / 2),
                ((room.x1 - WALL_GAP - d / 2, a), math.pi / 2),
            ][side]
        else:
            yaw = float(rng.integers(0, 2)) * math.pi / 2 + float(rng.uniform(-0.1, 0.1))
            centre = (float(rng.uniform(lo[0], hi[0])), float(rng.uniform(lo[1], hi[1])))
        rect = ((_mm(centre[0]), _mm(centre[1])), (w, d), _wrap(yaw))
        c, s = abs(math.cos(rect[2])), abs(math.sin(rect[2]))
        ex, ey = (c * w + s * d) / 2, (s * w + c * d) / 2  # half extents of the bounding box
        if not (
            lo[0] - 1e-9 <= rect[0][0] - ex
            and rect[0][0] + ex <= hi[0] + 1e-9
            and lo[1] - 1e-9 <= rect[0][1] - ey
            and rect[0][1] + ey <= hi[1] + 1e-9
        ):
            continue
        foot = _footprint(rect)
        if kind.against_wall and any(foot.distance(wf) < WALL_GAP - 2e-3 for wf in wall_feet):
            continue
        if any(foot.intersects(z) for z in zones) or any(foot.distance(f) < AISLE for f in feet):
            continue
        return rect
    return None


# -- objects and clutter ---------------------------------------------------------------


def _on_top(rect: _Rect, xy: tuple[float, float]) -> bool:
    u, v = _world_to_local(rect, xy)
    w, d = rect[1]
    return abs(u) <= w / 2 - OBJECT_INSET + 1e-3 and abs(v) <= d / 2 - OBJECT_INSET + 1e-3


def _draw_objects(
    rng: np.random.Generator, surfaces: list[_Surface], count: int
) -> list[tuple[tuple[float, float], str]] | None:
    """(position, surface id) of every object; the first ones cover every kind of surface."""
    pairs = int(rng.integers(0, count // 4 + 1)) if count >= 2 * len(KINDS) else 0
    groups = ["pair"] * pairs + ["single"] * (count - 2 * pairs)
    rng.shuffle(groups)
    must = [str(k) for k in rng.permutation(list(KINDS))]
    area = np.array(
        [max(r[1][0] - 2 * OBJECT_INSET, 0.01) * max(r[1][1] - 2 * OBJECT_INSET, 0.01) for _, _, r, _, _ in surfaces]
    )
    placed: dict[str, list[tuple[float, float]]] = {s[0]: [] for s in surfaces}
    out: list[tuple[tuple[float, float], str]] = []
    for g, kind in enumerate(groups):
        allowed = [i for i, s in enumerate(surfaces) if g >= len(must) or s[1] == must[g]]
        p = area[allowed] / area[allowed].sum()
        for _ in range(TRIES):
            sid, _, rect, _, _ = surfaces[allowed[int(rng.choice(len(allowed), p=p))]]
            w, d = rect[1]
            u = float(rng.uniform(-w / 2 + OBJECT_INSET, w / 2 - OBJECT_INSET))
            v = float(rng.uniform(-d / 2 + OBJECT_INSET, d / 2 - OBJECT_INSET))
            group = [_local_to_world(rect, u, v)]
            if kind == "pair":
                dist, angle = float(rng.uniform(*PAIR_DISTANCE)), float(rng.uniform(-math.pi, math.pi))
                group.append(_local_to_world(rect, u + dist * math.cos(angle), v + dist * math.sin(angle)))
            pts = placed[sid] + group
            if all(_on_top(rect, xy) for xy in group) and all(
                math.dist(pts[i], pts[j]) >= OBJECT_SPACING for j in range(len(placed[sid]), len(pts)) for i in range(j)
            ):
                placed[sid] += group
                out += [(xy, sid) for xy in group]
                break
        else:
            return None
    return out


def _draw_clutter(
    rng: np.random.Generator,
    rooms: list[_Room],
    surfaces: list[_Surface],
    objects: list[tuple[tuple[float, float], str]],
    walls: list[_Rect],
    zones: list[Polygon],
) -> list[tuple[str, _Rect, float]]:
    """Unmapped chairs (near tables) and boxes near about CLUTTER_P of the objects."""
    by_id = {s[0]: s for s in surfaces}
    fixed = [_footprint(w) for w in walls] + [_footprint(s[2]) for s in surfaces]
    out: list[tuple[str, _Rect, float]] = []
    feet: list[Polygon] = []
    numbers = {"chair": 0, "box": 0}
    for xy, sid in objects:
        if rng.random() >= CLUTTER_P:
            continue
        _, kind, rect, _, room = by_id[sid]
        what = "chair" if kind == "table" and rng.random() < 0.7 else "box"
        if what == "chair":
            size, height = CHAIR
        else:
            s = _cm(rng.uniform(*BOX_SIZE))
            size, height = (s, s), _cm(rng.uniform(*BOX_HEIGHT))
        item = _place_clutter(rng, rect, xy, size, rooms[room].polygon(), fixed + feet, zones, KINDS[kind].against_wall)
        if item is None:
            continue
        numbers[what] += 1
        out.append((f"{what}-{numbers[what]}", item, height))
        feet.append(_footprint(item))
    return out


def _place_clutter(
    rng: np.random.Generator,
    rect: _Rect,
    xy: tuple[float, float],
    size: tuple[float, float],
    room: Polygon,
    others: list[Polygon],
    zones: list[Polygon],
    against_wall: bool,
) -> _Rect | None:
    """Clutter off a side of the surface near the object: any side of a free-standing piece
    (nearest first), only the ends of one against a wall, whose front is its one approach."""
    u, v = _world_to_local(rect, xy)
    (w, d), yaw = rect[1], rect[2]
    sides = [(0, 1.0, w / 2 - u), (0, -1.0, w / 2 + u), (1, 1.0, d / 2 - v), (1, -1.0, d / 2 + v)]
    order = sorted(range(2) if against_wall else range(4), key=lambda k: sides[k][2])
    for _ in range(TRIES // 4):
        k = order[0] if rng.random() < 0.6 else order[int(rng.integers(0, len(order)))]
        axis, sign, _ = sides[k]
        half_along = (d if axis == 0 else w) / 2
        along = float(
            np.clip((v if axis == 0 else u) + rng.uniform(-CLUTTER_ALONG, CLUTTER_ALONG), -half_along, half_along)
        )
        out = sign * ((w if axis == 0 else d) / 2 + float(rng.uniform(*CLUTTER_OFFSET)))
        cu, cv = (out, along) if axis == 0 else (along, out)
        item = (_local_to_world(rect, cu, cv), size, _wrap(yaw + rng.uniform(-math.pi / 4, math.pi / 4)))
        foot = _footprint(item)
        if (
            room.covers(foot)
            and not any(foot.intersects(z) for z in zones)
            and all(foot.distance(o) >= CLUTTER_GAP for o in others)
        ):
            return item
    return None


def _draw_start(
    rng: np.random.Generator, rooms: list[_Room], obstacles: list[Polygon], width: float, height: float
) -> tuple[float, float, float] | None:
    margin = ROBOT_RADIUS + START_CLEARANCE
    everything = unary_union(obstacles)
    room = rooms[int(rng.integers(len(rooms)))]
    for _ in range(TRIES):
        x, y = (
            _mm(rng.uniform(room.x0 + margin, room.x1 - margin)),
            _mm(rng.uniform(room.y0 + margin, room.y1 - margin)),
        )
        if (
            Point(x, y).distance(everything) >= margin
            and margin <= x <= width - margin
            and margin <= y <= height - margin
        ):
            return (x, y, _wrap(rng.uniform(-math.pi, math.pi)))
    return None


# -- the reachability check ------------------------------------------------------------


def _clear_for_picking(document: dict[str, Any]) -> Scene | None:
    """The valid scene of `document` once every object is pickable (`unpickable`): the clutter
    item nearest to each object that is not (within CLUTTER_RADIUS) is taken away, until all
    are; None when the document is invalid or furniture alone is to blame."""
    while True:
        try:
            scene = Scene.from_json(document)
        except SceneError:
            return None
        bad = unpickable(scene)
        if not bad:
            return scene
        clutter = [i for i, o in enumerate(document["obstacles"]) if not o["mapped"]]
        drop = set()
        for o in bad:  # the clutter item nearest to each unpickable object, if near
            p = scene.object(o).position
            near = [(math.dist(document["obstacles"][i]["center"], p), i) for i in clutter]
            if near and min(near)[0] <= CLUTTER_RADIUS:
                drop.add(min(near)[1])
        if not drop:
            return None
        document = {**document, "obstacles": [o for i, o in enumerate(document["obstacles"]) if i not in drop]}


def unpickable(scene: Scene, min_poses: int = MIN_POSES) -> list[str]:
    """Ids of the objects with fewer than `min_poses` base poses (pixel centres) in the start's
    8-connected free component of the **true** map (clutter included), within reach less
    REACH_MARGIN, whose straight arm approach crosses no box taller than the arm's underside.
    Empty: every object can be picked despite the clutter (and, the true map being the
    navigation map plus clutter, every object's table is reachable through the doors)."""
    from scipy import ndimage

    from s3o_compile.world.maps import true_map

    occ = true_map(scene)
    frame = occ.frame
    labels, _ = ndimage.label(occ.free, structure=np.ones((3, 3), dtype=int))
    start = frame.to_pixel(np.asarray(scene.robot.start[:2]))
    if not frame.inside(*start) or labels[start] == 0:
        return [o.id for o in scene.objects]
    free = labels == labels[start]
    res = frame.resolution
    reach = scene.robot.reach - REACH_MARGIN
    boxes = [(b, b.footprint()) for b in (*scene.tables, *scene.obstacles)]
    unions: dict[str, Any] = {}
    out = []
    for obj in scene.objects:
        if obj.table not in unions:
            own = scene.table(obj.table).height
            blockers = [f for b, f in boxes if b.id != obj.table and blocks_arm(b.height, own)]
            unions[obj.table] = unary_union(blockers) if blockers else None
            if blockers:
                shapely.prepare(unions[obj.table])
        union = unions[obj.table]
        rows, cols = frame.to_pixel(np.asarray(obj.position))
        k = int(math.ceil(reach / res)) + 1
        r0, r1 = max(int(rows) - k, 0), min(int(rows) + k + 1, frame.rows)
        c0, c1 = max(int(cols) - k, 0), min(int(cols) + k + 1, frame.cols)
        rr, cc = np.nonzero(free[r0:r1, c0:c1])
        pts = frame.to_world(rr + r0, cc + c0)
        pts = pts[np.hypot(*(pts - obj.position).T) <= reach]
        if union is not None and len(pts) >= min_poses:
            lines = shapely.linestrings(np.stack([pts, np.broadcast_to(obj.position, pts.shape)], axis=1))
            pts = pts[~shapely.intersects(union, lines)]
        if len(pts) < min_poses:
            out.append(obj.id)
    return out
