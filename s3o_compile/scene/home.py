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

This module draws the whole home and writes its document; the parts live beside it: the
numbers in `home_spec`, rooms, walls and doors in `home_layout`, furniture in
`home_furniture`, objects and clutter in `home_items`, the reachability check in
`home_pickable`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from shapely.geometry import Point, Polygon
from shapely.ops import unary_union

from s3o_compile.errors import InputError
from s3o_compile.scene import FORMAT, Scene
from s3o_compile.scene.generator import count_range, rect_footprint, round_mm, wrap_yaw
from s3o_compile.scene.home_furniture import draw_furniture
from s3o_compile.scene.home_items import draw_clutter, draw_objects
from s3o_compile.scene.home_layout import Room, walls_and_doors
from s3o_compile.scene.home_pickable import clear_for_picking
from s3o_compile.scene.home_spec import (
    MAX_ATTEMPTS,
    MAX_OBJECTS,
    MAX_ROOMS,
    OBJECTS,
    REACH,
    ROBOT_RADIUS,
    ROOM_DEPTH,
    ROOM_WIDTH,
    ROOMS,
    START_CLEARANCE,
    TRIES,
    WALL_HEIGHT,
    round_cm,
)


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
        scene = clear_for_picking(document)
        if scene is not None:
            return scene
    raise InputError(f"n_objects: could not place {count} objects in {n_rooms} rooms in {MAX_ATTEMPTS} attempts")


def generate_home_json(
    seed: int, n_objects: int | tuple[int, int] = OBJECTS, rooms: int | tuple[int, int] = ROOMS, name: str | None = None
) -> dict[str, Any]:
    """The normalised JSON document of `generate_home`."""
    return generate_home(seed, n_objects, rooms, name).to_json()


def _draw_home(rng: np.random.Generator, n_rooms: int, count: int, name: str) -> dict[str, Any] | None:
    rows = [n_rooms] if n_rooms <= 3 else [n_rooms // 2, n_rooms - n_rooms // 2]
    width = round_cm(max(rows) * rng.uniform(*ROOM_WIDTH))
    depths = [round_cm(rng.uniform(*ROOM_DEPTH)) for _ in rows]
    rooms, walls, zones = walls_and_doors(rng, rows, width, depths)
    height = round_cm(sum(depths))
    if rooms is None:
        return None
    surfaces = draw_furniture(rng, rooms, walls, zones, count)
    if surfaces is None:
        return None
    objects = draw_objects(rng, surfaces, count)
    if objects is None:
        return None
    clutter = draw_clutter(rng, rooms, surfaces, objects, walls, zones)
    start = _draw_start(
        rng,
        rooms,
        [rect_footprint(r) for r in walls]
        + [rect_footprint(s[2]) for s in surfaces]
        + [rect_footprint(c[1]) for c in clutter],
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


def _draw_start(
    rng: np.random.Generator, rooms: list[Room], obstacles: list[Polygon], width: float, height: float
) -> tuple[float, float, float] | None:
    margin = ROBOT_RADIUS + START_CLEARANCE
    everything = unary_union(obstacles)
    room = rooms[int(rng.integers(len(rooms)))]
    for _ in range(TRIES):
        x, y = (
            round_mm(rng.uniform(room.x0 + margin, room.x1 - margin)),
            round_mm(rng.uniform(room.y0 + margin, room.y1 - margin)),
        )
        if (
            Point(x, y).distance(everything) >= margin
            and margin <= x <= width - margin
            and margin <= y <= height - margin
        ):
            return (x, y, wrap_yaw(rng.uniform(-math.pi, math.pi)))
    return None
