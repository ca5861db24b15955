"""What several test modules share: hand-made scene documents and builders, and the
brute-force oracle over visit orders (one copy, so every test checks against the same one).

Scene documents are plain dicts, so tests can mutate them before `Scene.from_json`.
"""

from __future__ import annotations

import copy
import itertools
from collections.abc import Sequence
from typing import Any

from s3o_compile.scene import Scene
from s3o_compile.task import START, Task

BASE: dict[str, Any] = {
    "format": "s3o-scene/1",
    "name": "unit-room",
    "workspace": {"min": [0.0, 0.0], "max": [8.0, 6.0]},
    "robot": {"start": [1.0, 1.0, 0.0], "radius": 0.3, "reach": 1.0, "speed": 0.4},
    "tables": [
        {"id": "t1", "center": [4.0, 3.0], "size": [1.6, 0.8], "yaw": 0.0, "height": 0.75},
        {"id": "t2", "center": [6.5, 4.5], "size": [0.8, 0.8], "yaw": 0.3, "height": 0.75},
    ],
    "obstacles": [
        {"id": "chair-1", "center": [6.5, 3.6], "size": [0.45, 0.45], "yaw": 0.4, "height": 0.9, "mapped": False},
    ],
    "objects": [
        {"id": "cup-1", "position": [3.6, 2.8], "table": "t1"},
        {"id": "cup-2", "position": [3.9, 2.75]},
        {"id": "plate-1", "position": [6.5, 4.5]},
    ],
}


def doc(**overrides: Any) -> dict[str, Any]:
    """A deep copy of BASE with top-level keys replaced."""
    d = copy.deepcopy(BASE)
    d.update(copy.deepcopy(overrides))
    return d


def scene(**overrides: Any) -> Scene:
    return Scene.from_json(doc(**overrides))


CHAIR = (0.45, 0.45)


def room_doc(
    objects: Sequence[Any],
    obstacles: Sequence[Any] = (),
    tables: Sequence[Any] = (((4.0, 3.0), (1.6, 0.8)),),
    *,
    size: tuple[float, float] = (8.0, 6.0),
    start: Sequence[float] = (0.8, 0.8, 0.0),
    name: str = "room",
    chair_yaw: float = 0.0,
    **params: Any,
) -> dict[str, Any]:
    """A walled room of `size` with 0.75 m tables given as (centre, size), objects as
    positions (ids cup-0, cup-1, ...) or (id, position) pairs, obstacles 0.9 m high given as
    centres (0.45 m chairs), (centre, size) pairs or (id, centre) pairs, `params` as keywords."""

    def obstacle(i: int, o: Any) -> dict[str, Any]:
        if isinstance(o[0], str):
            oid, centre, extent = o[0], o[1], CHAIR
        elif isinstance(o[0], (int, float)):
            oid, centre, extent = f"chair-{i}", o, CHAIR
        else:
            oid, centre, extent = f"chair-{i}", o[0], o[1]
        return {"id": oid, "center": list(centre), "size": list(extent), "yaw": chair_yaw, "height": 0.9}

    out: dict[str, Any] = {
        "format": "s3o-scene/1",
        "name": name,
        "workspace": {"min": [0.0, 0.0], "max": list(size)},
        "robot": {"start": list(start)},
        "tables": [
            {"id": f"t{i + 1}", "center": list(c), "size": list(s), "yaw": 0.0, "height": 0.75}
            for i, (c, s) in enumerate(tables)
        ],
        "obstacles": [obstacle(i, o) for i, o in enumerate(obstacles)],
        "objects": [
            {"id": p[0], "position": list(p[1])} if isinstance(p[0], str) else {"id": f"cup-{i}", "position": list(p)}
            for i, p in enumerate(objects)
        ],
    }
    if params:
        out["params"] = dict(params)
    return out


def room(
    objects: Sequence[Any],
    obstacles: Sequence[Any] = (),
    tables: Sequence[Any] = (((4.0, 3.0), (1.6, 0.8)),),
    **kw: Any,
) -> Scene:
    """`room_doc` parsed into a validated Scene."""
    return Scene.from_json(room_doc(objects, obstacles, tables, **kw))


def visit_order_costs(task: Task) -> list[int]:
    """The cost of every plan that visits the goal objects' locations in some order, ascending
    (travel from the start through each order, plus one pickup per goal object)."""
    targets = sorted({loc for _, loc in task.placement})
    picks = task.pickup_cost * len(task.placement)
    return sorted(sum(task.cost(a, b) for a, b in zip((START, *p), p)) + picks for p in itertools.permutations(targets))


def brute_force(task: Task) -> int:
    """The optimal plan cost, by trying every visit order."""
    return visit_order_costs(task)[0]
