"""The "must satisfy" rules of the scene format, each failing with the offending field's path.

Geometry uses shapely footprints; touching is allowed (tables may touch, a start pose may
graze a wall), overlapping by more than `EPS` square metres is not. Every pairwise test goes
through one shapely STRtree, so validation is O(n log n) in the number of boxes (a legal
5,000-table scene is checked in well under a second; `benchmarks/bench_scene_check.py`).
"""
from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Sequence

import numpy as np
import shapely
from shapely.geometry import Point, Polygon
from shapely.strtree import STRtree

from s3o_compile.errors import SceneError

if TYPE_CHECKING:
    from s3o_compile.scene import Scene, SceneObject

EPS = 1e-9  # m or m^2: tolerance of "touching"
EXTENT_MAX_M = 1000.0  # workspace width and depth at most
AREA_MAX_M2 = 1e4  # workspace area at most: 4 million map pixels at the default 0.05 m


def check(scene: "Scene") -> "Scene":
    """Validate a scene and return it with every object's `table` resolved."""
    _check_ids(scene)
    ws = scene.workspace
    for axis, name in ((0, "x"), (1, "y")):
        if not ws.min[axis] < ws.max[axis]:
            raise SceneError(f"workspace.max[{axis}]", f"must be greater than workspace.min[{axis}] ({name} axis)")
        if ws.max[axis] - ws.min[axis] > EXTENT_MAX_M:
            raise SceneError(f"workspace.max[{axis}]", f"the workspace is at most {EXTENT_MAX_M:g} m along {name}, "
                                                     f"got {ws.max[axis] - ws.min[axis]:g} m")
    if ws.width * ws.depth > AREA_MAX_M2:
        raise SceneError("workspace.max", f"the workspace is at most {AREA_MAX_M2:g} m^2, got {ws.width * ws.depth:g} m^2")
    room = ws.polygon()
    table_feet = [t.footprint() for t in scene.tables]
    obstacle_feet = [o.footprint() for o in scene.obstacles]
    grown = room.buffer(EPS)
    for group, boxes, feet in (("tables", scene.tables, table_feet), ("obstacles", scene.obstacles, obstacle_feet)):
        if feet:
            inside = shapely.covers(grown, np.array(feet, dtype=object))
            for i in np.flatnonzero(~inside)[:1]:
                raise SceneError(f"{group}[{i}].center", f"{boxes[i].id!r} is not inside the workspace")
    for i, obj in enumerate(scene.objects):
        if not room.covers(Point(obj.position)):
            raise SceneError(f"objects[{i}].position", f"{obj.id!r} is outside the workspace")
    tree = STRtree(table_feet)
    _check_table_overlaps(scene, table_feet, tree)
    holders = _holders(scene, table_feet, tree)
    ids = {t.id for t in scene.tables}
    scene = dataclasses.replace(scene, objects=tuple(_resolve_table(scene, i, holders[i], ids) for i in range(len(scene.objects))))
    _check_start(scene, table_feet, obstacle_feet)
    _check_goal(scene)
    return scene


def _check_ids(scene: "Scene") -> None:
    seen: dict[str, str] = {}
    for group, things in (("tables", scene.tables), ("obstacles", scene.obstacles), ("objects", scene.objects)):
        for i, thing in enumerate(things):
            path = f"{group}[{i}].id"
            if thing.id in seen:
                raise SceneError(path, f"duplicate id {thing.id!r} (also {seen[thing.id]})")
            seen[thing.id] = path


def _check_table_overlaps(scene: "Scene", feet: Sequence[Polygon], tree: STRtree) -> None:
    """The first table (in file order) that overlaps an earlier one, naming both."""
    if len(feet) < 2:
        return
    left, right = tree.query(feet, predicate="intersects")  # candidate pairs (input j, tree i)
    pairs = [(int(j), int(i)) for j, i in zip(left, right) if i < j]
    if not pairs:
        return
    js = np.array([p[0] for p in pairs])
    is_ = np.array([p[1] for p in pairs])
    areas = shapely.area(shapely.intersection(np.array(feet, dtype=object)[is_], np.array(feet, dtype=object)[js]))
    bad = [(j, i) for j, i, a in zip(js.tolist(), is_.tolist(), areas.tolist()) if a > EPS]
    if bad:
        j, i = min(bad)
        raise SceneError(f"tables[{j}]", f"{scene.tables[j].id!r} overlaps table {scene.tables[i].id!r}")


def _holders(scene: "Scene", feet: Sequence[Polygon], tree: STRtree) -> list[list[str]]:
    """Ids of the tables whose footprint covers each object's position (file order)."""
    holders: list[list[str]] = [[] for _ in scene.objects]
    if not scene.objects:
        return holders
    points = shapely.points(np.array([o.position for o in scene.objects], dtype=float))
    obj_idx, table_idx = tree.query(points, predicate="intersects")
    for o, t in sorted(zip(obj_idx.tolist(), table_idx.tolist())):
        if feet[t].covers(points[o]):
            holders[o].append(scene.tables[t].id)
    return holders


def _resolve_table(scene: "Scene", i: int, holders: list[str], table_ids: set[str]) -> "SceneObject":
    obj = scene.objects[i]
    if obj.table:
        if obj.table not in table_ids:
            raise SceneError(f"objects[{i}].table", f"no table with id {obj.table!r}")
        if obj.table not in holders:
            where = f"it is on {holders[0]!r}" if holders else "it is on no table"
            raise SceneError(f"objects[{i}].position", f"not on the top of table {obj.table!r} ({where})")
        return obj
    if not holders:
        raise SceneError(f"objects[{i}].position", f"{obj.id!r} is not on any table top")
    if len(holders) > 1:
        raise SceneError(f"objects[{i}].position", f"{obj.id!r} is on the edge of tables {', '.join(holders)}: name one in 'table'")
    return dataclasses.replace(obj, table=holders[0])


def _check_start(scene: "Scene", table_feet: Sequence[Polygon], obstacle_feet: Sequence[Polygon]) -> None:
    x, y, _ = scene.robot.start
    r = scene.robot.radius
    ws = scene.workspace
    if x - r < ws.min[0] - EPS or x + r > ws.max[0] + EPS or y - r < ws.min[1] - EPS or y + r > ws.max[1] + EPS:
        raise SceneError("robot.start", f"the base footprint (radius {r:g} m) at ({x:g}, {y:g}) crosses a wall")
    disc = Point(x, y)
    boxes = [*scene.tables, *scene.obstacles]
    feet = np.array([*table_feet, *obstacle_feet], dtype=object)
    if not len(feet):
        return
    hits = np.flatnonzero(shapely.distance(feet, disc) < r - EPS)
    if len(hits):
        raise SceneError("robot.start", f"the base footprint at ({x:g}, {y:g}) collides with {boxes[hits[0]].id!r}")


def _check_goal(scene: "Scene") -> None:
    known = {o.id for o in scene.objects}
    seen: set[str] = set()
    for i, oid in enumerate(scene.goal):
        if oid not in known:
            raise SceneError(f"goal.collect[{i}]", f"no object with id {oid!r}")
        if oid in seen:
            raise SceneError(f"goal.collect[{i}]", f"{oid!r} is listed twice")
        seen.add(oid)
