"""Oriented boxes in the plane: the one place that turns a box's own frame by its yaw.

A box's own frame has its origin at the box centre and its u axis along the box's width
(`size[0]`), turned by `yaw` counter-clockwise from world x. The scene model, the map
rasteriser, the overhead image, the generator and the DART world all go through these
functions, so a box is the same shape everywhere (down to the last float bit: the
arithmetic below is the one every caller used before it was shared).

A leaf module (math, numpy and shapely only), so the scene model below the world may use it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TypeVar

import numpy as np
import shapely
from shapely.geometry import Polygon

# a float, or a numpy array of them (`to_local` is vectorised over pixel grids)
Coordinate = TypeVar("Coordinate", float, np.ndarray)

_CORNERS = ((-1, -1), (1, -1), (1, 1), (-1, 1))  # counter-clockwise, in half-sizes


def to_world(center: Sequence[float], yaw: float, u: float, v: float) -> tuple[float, float]:
    """The world point at (u, v) of the frame centred at `center` and turned by `yaw`."""
    c, s = math.cos(yaw), math.sin(yaw)
    return (center[0] + c * u - s * v, center[1] + s * u + c * v)


def to_local(center: Sequence[float], yaw: float, x: Coordinate, y: Coordinate) -> tuple[Coordinate, Coordinate]:
    """(u, v) of world point(s) (x, y) in the frame centred at `center` and turned by `yaw`."""
    c, s = math.cos(yaw), math.sin(yaw)
    dx = x - center[0]
    dy = y - center[1]
    return (c * dx + s * dy, -s * dx + c * dy)


def rotation_matrix(yaw: float) -> np.ndarray:
    """The 2 x 2 matrix turning by `yaw` (columns: the frame's u and v axes in the world)."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s], [s, c]])


def box_corners(center: Sequence[float], size: Sequence[float], yaw: float) -> list[tuple[float, float]]:
    """Corners of an oriented box, counter-clockwise, in world coordinates."""
    hw, hd = size[0] / 2.0, size[1] / 2.0
    return [to_world(center, yaw, a * hw, b * hd) for a, b in _CORNERS]


def box_polygon(center: Sequence[float], size: Sequence[float], yaw: float) -> Polygon:
    """The footprint of an oriented box as a shapely polygon."""
    return Polygon(box_corners(center, size, yaw))


def box_polygons(
    centers: Sequence[Sequence[float]], sizes: Sequence[Sequence[float]], yaws: Sequence[float]
) -> list[Polygon]:
    """`box_polygon` of many boxes at once (shapely's vectorised constructor). The same
    arithmetic as `to_world`, but numpy's cos/sin may differ from math's in the last bit: use
    it where that cannot matter (validation with a tolerance), `box_polygon` elsewhere."""
    if not len(yaws):
        return []
    centre = np.asarray(centers, dtype=float)
    half = np.asarray(sizes, dtype=float) / 2.0
    yaw = np.asarray(yaws, dtype=float)
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    signs = np.array(_CORNERS, dtype=float)
    u, v = signs[None, :, 0] * half[:, :1], signs[None, :, 1] * half[:, 1:]
    corners = np.stack([centre[:, :1] + c * u - s * v, centre[:, 1:] + s * u + c * v], axis=-1)
    return list(shapely.polygons(corners))
