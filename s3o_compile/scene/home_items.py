"""What a home's surfaces carry and what stands around them: objects on the furniture, and
the unmapped clutter (chairs, boxes) near some of them (see `home`)."""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Polygon

from s3o_compile.scene.generator import Rect, local_to_world, rect_footprint, world_to_local, wrap_yaw
from s3o_compile.scene.home_furniture import Surface
from s3o_compile.scene.home_layout import Room
from s3o_compile.scene.home_spec import (
    BOX_HEIGHT,
    BOX_SIZE,
    CHAIR,
    CLUTTER_ALONG,
    CLUTTER_GAP,
    CLUTTER_OFFSET,
    CLUTTER_P,
    KINDS,
    OBJECT_INSET,
    OBJECT_SPACING,
    PAIR_DISTANCE,
    TRIES,
    round_cm,
)


def _on_top(rect: Rect, xy: tuple[float, float]) -> bool:
    u, v = world_to_local(rect, xy)
    w, d = rect[1]
    return abs(u) <= w / 2 - OBJECT_INSET + 1e-3 and abs(v) <= d / 2 - OBJECT_INSET + 1e-3


def draw_objects(
    rng: np.random.Generator, surfaces: list[Surface], count: int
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
            group = [local_to_world(rect, u, v)]
            if kind == "pair":
                dist, angle = float(rng.uniform(*PAIR_DISTANCE)), float(rng.uniform(-math.pi, math.pi))
                group.append(local_to_world(rect, u + dist * math.cos(angle), v + dist * math.sin(angle)))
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


def draw_clutter(
    rng: np.random.Generator,
    rooms: list[Room],
    surfaces: list[Surface],
    objects: list[tuple[tuple[float, float], str]],
    walls: list[Rect],
    zones: list[Polygon],
) -> list[tuple[str, Rect, float]]:
    """Unmapped chairs (near tables) and boxes near about CLUTTER_P of the objects."""
    by_id = {s[0]: s for s in surfaces}
    fixed = [rect_footprint(w) for w in walls] + [rect_footprint(s[2]) for s in surfaces]
    out: list[tuple[str, Rect, float]] = []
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
            s = round_cm(rng.uniform(*BOX_SIZE))
            size, height = (s, s), round_cm(rng.uniform(*BOX_HEIGHT))
        item = _place_clutter(rng, rect, xy, size, rooms[room].polygon(), fixed + feet, zones, KINDS[kind].against_wall)
        if item is None:
            continue
        numbers[what] += 1
        out.append((f"{what}-{numbers[what]}", item, height))
        feet.append(rect_footprint(item))
    return out


def _place_clutter(
    rng: np.random.Generator,
    rect: Rect,
    xy: tuple[float, float],
    size: tuple[float, float],
    room: Polygon,
    others: list[Polygon],
    zones: list[Polygon],
    against_wall: bool,
) -> Rect | None:
    """Clutter off a side of the surface near the object: any side of a free-standing piece
    (nearest first), only the ends of one against a wall, whose front is its one approach."""
    u, v = world_to_local(rect, xy)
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
        item = (local_to_world(rect, cu, cv), size, wrap_yaw(yaw + rng.uniform(-math.pi / 4, math.pi / 4)))
        foot = rect_footprint(item)
        if (
            room.covers(foot)
            and not any(foot.intersects(z) for z in zones)
            and all(foot.distance(o) >= CLUTTER_GAP for o in others)
        ):
            return item
    return None
