"""A home's rooms: the grid of rooms in one or two rows, the walls between them with their
doors, and the keep-out zones in front of the doors (see `home`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from shapely.geometry import Polygon
from shapely.geometry import box as shapely_box

from s3o_compile.scene.generator import Rect, round_mm
from s3o_compile.scene.home_spec import (
    DOOR_END_CLEARANCE,
    DOOR_WIDTH,
    DOOR_ZONE_DEPTH,
    DOOR_ZONE_MARGIN,
    EXTRA_DOOR,
    MIN_ROOM_WIDTH,
    WALL_THICKNESS,
    round_cm,
)


@dataclass
class Room:
    x0: float
    y0: float
    x1: float
    y1: float  # interior (between wall faces)

    def polygon(self) -> Polygon:
        return shapely_box(self.x0, self.y0, self.x1, self.y1)


def _split(rng: np.random.Generator, total: float, n: int) -> list[float] | None:
    """`n` widths summing to `total`, each at least MIN_ROOM_WIDTH."""
    spare = total - n * MIN_ROOM_WIDTH
    if spare < 0:
        return None
    shares = rng.dirichlet(np.full(n, 3.0)) * spare
    return [MIN_ROOM_WIDTH + float(s) for s in shares]


def walls_and_doors(
    rng: np.random.Generator, rows: list[int], width: float, depths: list[float]
) -> tuple[list[Room] | None, list[Rect], list[Polygon]]:
    """Rooms (interiors), wall boxes (doors are the gaps between them) and the door zones."""
    h = WALL_THICKNESS / 2
    rooms: list[Room] = []
    walls: list[Rect] = []
    zones: list[Polygon] = []
    y_lines = [0.0]
    for d in depths:
        y_lines.append(round_cm(y_lines[-1] + d))
    spans: list[list[tuple[float, float]]] = []  # per row, the (x0, x1) boundary lines of its rooms
    for j, n in enumerate(rows):
        widths = _split(rng, width, n)
        if widths is None:
            return None, [], []
        xs = [0.0]
        for w in widths[:-1]:
            xs.append(round_cm(xs[-1] + w))
        xs.append(width)
        spans.append(list(zip(xs[:-1], xs[1:])))
        ylo = y_lines[j] + (h if j > 0 else 0.0)
        yhi = y_lines[j + 1] - (h if j < len(rows) - 1 else 0.0)
        for i, (xa, xb) in enumerate(spans[-1]):
            rooms.append(Room(xa + (h if i > 0 else 0.0), ylo, xb - (h if i < n - 1 else 0.0), yhi))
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
    w = round_cm(rng.uniform(*DOOR_WIDTH))
    a, b = lo + DOOR_END_CLEARANCE, hi - DOOR_END_CLEARANCE - w
    if b < a:
        return None
    start = round_cm(rng.uniform(a, b))
    return (start, round_cm(start + w))


def _wall_segments(
    c: float, span: tuple[float, float], doors: list[tuple[float, float]], vertical: bool = False
) -> list[Rect]:
    """Boxes of a wall along x (or y if `vertical`) at coordinate `c`, with gaps at `doors`."""
    out: list[Rect] = []
    cuts = [span[0]] + [v for d in doors for v in d] + [span[1]]
    for a, b in zip(cuts[::2], cuts[1::2]):
        if b - a < 1e-3:
            continue
        mid, length = round_mm((a + b) / 2), round_mm(b - a)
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
