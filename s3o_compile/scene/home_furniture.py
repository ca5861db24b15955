"""A home's furniture: pieces of every kind per room, against a wall or free standing, clear
of each other and of the door zones (see `home`)."""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Polygon

from s3o_compile.scene.generator import Rect, rect_footprint, round_mm, wrap_yaw
from s3o_compile.scene.home_layout import Room
from s3o_compile.scene.home_spec import AISLE, KINDS, TRIES, WALL_GAP, Kind, round_cm

Surface = tuple[str, str, Rect, float, int]  # id, kind, rect, height, room index


def draw_furniture(
    rng: np.random.Generator, rooms: list[Room], walls: list[Rect], zones: list[Polygon], count: int
) -> list[Surface] | None:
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
    wall_feet = [rect_footprint(w) for w in walls]
    surfaces: list[Surface] = []
    numbers = {k: 0 for k in kinds}
    for r, items in enumerate(plan):
        feet: list[Polygon] = []  # pieces of this room (walls separate the rooms)
        for k in items:
            rect = _place_piece(rng, rooms[r], KINDS[k], feet, wall_feet, zones)
            if rect is None:
                continue
            numbers[k] += 1
            spec = KINDS[k]
            height = round_cm(rng.uniform(*spec.height))
            surfaces.append((f"{k}-{numbers[k]}", k, rect, height, r))
            feet.append(rect_footprint(rect))
    if any(n == 0 for n in numbers.values()):
        return None
    return surfaces


def _place_piece(
    rng: np.random.Generator,
    room: Room,
    kind: Kind,
    feet: list[Polygon],
    wall_feet: list[Polygon],
    zones: list[Polygon],
) -> Rect | None:
    """A piece against a wall of the room, or free standing AISLE from its walls; AISLE from
    the room's other pieces `feet`, out of the door zones. Cheap bounding-box tests first."""
    lo = (room.x0, room.y0) if kind.against_wall else (room.x0 + AISLE, room.y0 + AISLE)
    hi = (room.x1, room.y1) if kind.against_wall else (room.x1 - AISLE, room.y1 - AISLE)
    for _ in range(TRIES):
        w, d = round_cm(rng.uniform(*kind.width)), round_cm(rng.uniform(*kind.depth))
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
        rect = ((round_mm(centre[0]), round_mm(centre[1])), (w, d), wrap_yaw(yaw))
        c, s = abs(math.cos(rect[2])), abs(math.sin(rect[2]))
        ex, ey = (c * w + s * d) / 2, (s * w + c * d) / 2  # half extents of the bounding box
        if not (
            lo[0] - 1e-9 <= rect[0][0] - ex
            and rect[0][0] + ex <= hi[0] + 1e-9
            and lo[1] - 1e-9 <= rect[0][1] - ey
            and rect[0][1] + ey <= hi[1] + 1e-9
        ):
            continue
        foot = rect_footprint(rect)
        if kind.against_wall and any(foot.distance(wf) < WALL_GAP - 2e-3 for wf in wall_feet):
            continue
        if any(foot.intersects(z) for z in zones) or any(foot.distance(f) < AISLE for f in feet):
            continue
        return rect
    return None
