"""Hand-made scene documents shared by the tests (plain dicts, so tests can mutate them)."""
from __future__ import annotations

import copy
from typing import Any

from s3o_compile.scene import Scene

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
