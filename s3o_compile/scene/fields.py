"""The JSON fields of `s3o-scene/1`: the readers of every value with its documented range.

Kept apart from the model so that the ranges (which the shipped JSON Schema mirrors, see
`numeric_ranges`) read as one table; `model.Scene.from_json` builds the scene from them.
"""

from __future__ import annotations

from typing import Any

from s3o_compile.io import jsonread as jr
from s3o_compile.scene.rules import EXTENT_MAX_M

NAME_PATTERN = r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}"  # never "." or "..": names output folders
ID_PATTERN = r"[A-Za-z][A-Za-z0-9_-]{0,63}"

# Documented ranges (beyond them finite values overflow costs, rasters or times later).
COORD_MAX_M = 1e5  # |x|, |y| of every coordinate
SPEED_RANGE = (1e-3, 100.0)  # m/s
PARAM_MAX = 1e6  # lambda, delta, gamma
BUDGET_MAX_S = 86_400.0  # one day

read_id = jr.matching(ID_PATTERN, "id")
_COORD = jr.bounded(-COORD_MAX_M, COORD_MAX_M)
read_xy = jr.vector(2, _COORD)
_LENGTH = jr.bounded(0.0, EXTENT_MAX_M, low_open=True)
_SIZE = jr.vector(2, _LENGTH)
_HEIGHT = jr.bounded(0.0, 100.0, low_open=True)
DEFAULT_PLACE_TOLERANCE = 0.10  # m (the spec's default)
CAPACITY_MAX = 10**6
read_capacity = jr.integer(1, CAPACITY_MAX, strict=True)  # the format says integer: 1.0 is refused
# Below 1 mm (the executor's IK tolerance, s3o_exec.dart_world) no release would ever count as placed.
PLACE_TOLERANCE_MIN = 0.001  # m
read_tolerance = jr.bounded(PLACE_TOLERANCE_MIN, 10.0)
# JSON name -> (converter, default) of the robot's optional numbers.
ROBOT_FIELDS: dict[str, tuple[Any, float]] = {
    "radius": (jr.bounded(0.0, 10.0, low_open=True), 0.3),
    "reach": (jr.bounded(0.0, 100.0, low_open=True), 1.0),
    "speed": (jr.bounded(*SPEED_RANGE), 0.4),
}


def read_pose(value: Any, path: str) -> tuple[float, float, float]:
    x, y, yaw = jr.vector(3)(value, path)
    return (_COORD(x, f"{path}[0]"), _COORD(y, f"{path}[1]"), jr.normalise_angle(yaw))


# JSON name -> (attribute, converter) of every planner constant.
PARAM_FIELDS: dict[str, tuple[str, Any]] = {
    "K": ("K", jr.integer(1, 1000)),
    "lambda": ("lam", jr.bounded(0.0, PARAM_MAX, low_open=True)),
    "delta": ("delta", jr.bounded(0.0, PARAM_MAX)),
    "gamma": ("gamma", jr.bounded(0.0, PARAM_MAX)),
    "samples_per_sequence": ("samples_per_sequence", jr.integer(1, 1_000_000)),
    "generations": ("generations", jr.integer(1, 10_000)),
    "budget_s": ("budget_s", jr.bounded(0.0, BUDGET_MAX_S, low_open=True)),
    "nav_noise_sigma": ("nav_noise_sigma", jr.bounded(0.0, 10.0)),
}


def read_box(cls: type, value: Any, path: str, read_mapped: bool) -> Any:
    rd = jr.Reader(value, path)
    kwargs = dict(
        id=rd.get("id", read_id),
        center=rd.get("center", read_xy),
        size=rd.get("size", _SIZE),
        yaw=rd.get("yaw", jr.angle),
        height=rd.get("height", _HEIGHT),
    )
    if read_mapped:
        kwargs["mapped"] = rd.get("mapped", jr.boolean, False)
    rd.finish()
    return cls(**kwargs)


def read_object(value: Any, path: str) -> tuple[str, tuple[float, float], str | None]:
    rd = jr.Reader(value, path)
    result = (rd.get("id", read_id), rd.get("position", read_xy), rd.get("table", read_id, None))
    rd.finish()
    return result


def read_place(value: Any, path: str) -> tuple[str, tuple[float, float]]:
    rd = jr.Reader(value, path)
    result = (rd.get("object", read_id), rd.get("at", read_xy))
    rd.finish()
    return result


def numeric_ranges() -> dict[str, dict[str, Any]]:
    """The range of every bounded number, keyed by its place in the shipped JSON Schema (a
    `/`-separated pointer), as JSON Schema keywords: the reader is the source of truth and a
    test keeps the schema in step."""
    ranges = {f"properties/params/properties/{key}": conv.json_schema for key, (_, conv) in PARAM_FIELDS.items()}
    ranges |= {f"properties/robot/properties/{key}": conv.json_schema for key, (conv, _) in ROBOT_FIELDS.items()}
    ranges |= {
        "properties/robot/properties/capacity": read_capacity.json_schema,
        "properties/robot/properties/place_tolerance": read_tolerance.json_schema,
    }
    ranges |= {
        "$defs/xy/items": _COORD.json_schema,
        "$defs/size/items": _LENGTH.json_schema,
        "$defs/table/properties/height": _HEIGHT.json_schema,
        "$defs/obstacle/properties/height": _HEIGHT.json_schema,
    }
    return ranges
