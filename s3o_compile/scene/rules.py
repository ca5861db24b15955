"""The "must satisfy" rules of the scene format, each failing with the offending field's path.

Geometry uses shapely footprints; touching is allowed (tables may touch, a start pose may
graze a wall), overlapping by more than `EPS` square metres is not.
"""
from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

from shapely.geometry import Point

from s3o_compile.errors import SceneError

if TYPE_CHECKING:
    from s3o_compile.scene import Scene

EPS = 1e-9  # m or m^2: tolerance of "touching"


def check(scene: "Scene") -> "Scene":
    """Validate a scene and return it with every object's `table` resolved."""
    _check_ids(scene)
    ws = scene.workspace
    for axis, name in ((0, "x"), (1, "y")):
        if not ws.min[axis] < ws.max[axis]:
            raise SceneError(f"workspace.max[{axis}]", f"must be greater than workspace.min[{axis}] ({name} axis)")
    room = ws.polygon()
    for group, boxes in (("tables", scene.tables), ("obstacles", scene.obstacles)):
        for i, box in enumerate(boxes):
            if not room.buffer(EPS).covers(box.footprint()):
                raise SceneError(f"{group}[{i}].center", f"{box.id!r} is not inside the workspace")
    for i, obj in enumerate(scene.objects):
        if not room.covers(Point(obj.position)):
            raise SceneError(f"objects[{i}].position", f"{obj.id!r} is outside the workspace")
    _check_table_overlaps(scene)
    scene = dataclasses.replace(scene, objects=tuple(_resolve_table(scene, i) for i in range(len(scene.objects))))
    _check_start(scene)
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


def _check_table_overlaps(scene: "Scene") -> None:
    feet = [t.footprint() for t in scene.tables]
    for j in range(len(feet)):
        for i in range(j):
            if feet[i].intersection(feet[j]).area > EPS:
                raise SceneError(f"tables[{j}]", f"{scene.tables[j].id!r} overlaps table {scene.tables[i].id!r}")


def _resolve_table(scene: "Scene", i: int):
    obj = scene.objects[i]
    point = Point(obj.position)
    holders = [t.id for t in scene.tables if t.footprint().covers(point)]
    if obj.table:
        ids = {t.id for t in scene.tables}
        if obj.table not in ids:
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


def _check_start(scene: "Scene") -> None:
    x, y, _ = scene.robot.start
    r = scene.robot.radius
    ws = scene.workspace
    if x - r < ws.min[0] - EPS or x + r > ws.max[0] + EPS or y - r < ws.min[1] - EPS or y + r > ws.max[1] + EPS:
        raise SceneError("robot.start", f"the base footprint (radius {r:g} m) at ({x:g}, {y:g}) crosses a wall")
    disc = Point(x, y)
    for group, boxes in (("tables", scene.tables), ("obstacles", scene.obstacles)):
        for box in boxes:
            if box.footprint().distance(disc) < r - EPS:
                raise SceneError("robot.start", f"the base footprint at ({x:g}, {y:g}) collides with {box.id!r}")


def _check_goal(scene: "Scene") -> None:
    known = {o.id for o in scene.objects}
    seen: set[str] = set()
    for i, oid in enumerate(scene.goal):
        if oid not in known:
            raise SceneError(f"goal.collect[{i}]", f"no object with id {oid!r}")
        if oid in seen:
            raise SceneError(f"goal.collect[{i}]", f"{oid!r} is listed twice")
        seen.add(oid)
