"""Per-pixel visibility of the graph's vertices by shadow casting (`visibility`): which free
pixel centres see which vertex past the boxes grown by the robot radius."""

from __future__ import annotations

import math

import cv2
import numpy as np

from s3o_compile.scene import Box
from s3o_compile.world.maps import GridFrame

_QUAD_SEGS = 8  # segments per quarter circle of the shadow-casting polygons


def grown_shapes(boxes: tuple[Box, ...], grow: float) -> list[np.ndarray]:
    """Convex polygons (k, 2) circumscribing each box footprint grown (rounded) by `grow`."""
    circumscribe = grow / math.cos(math.pi / (4 * _QUAD_SEGS))
    return [np.asarray(b.footprint().buffer(circumscribe, quad_segs=_QUAD_SEGS).exterior.coords)[:-1] for b in boxes]


def _shadow(shape: np.ndarray, v: np.ndarray, far: float) -> np.ndarray:
    """Convex polygon of `shape` and everything behind it seen from v (hull with far points)."""
    d = shape - v
    ring = np.concatenate([shape, v + d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None] * far])
    return ring[cv2.convexHull(ring.astype(np.float32), returnPoints=False).ravel()]


def _inside_convex(poly: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Points inside or on a convex polygon given by its vertices in order (either sense)."""
    e = np.roll(poly, -1, axis=0) - poly
    cross = e[:, 0] * (pts[:, None, 1] - poly[:, 1]) - e[:, 1] * (pts[:, None, 0] - poly[:, 0])
    return (cross >= 0).all(axis=1) | (cross <= 0).all(axis=1)


def _fill(canvas: np.ndarray, frame: GridFrame, poly: np.ndarray) -> None:
    cv2.fillConvexPoly(canvas, frame.to_cv_points(poly), 1, lineType=cv2.LINE_8, shift=4)


def visibility_rasters(
    frame: GridFrame, free: np.ndarray, vertices: np.ndarray, outer: list[np.ndarray], inner: list[np.ndarray]
) -> np.ndarray:
    """(rows*cols, V) bool: the pixel centre is free and sees vertex v.

    "Sees" = its segment to v misses every `outer` shape (boxes grown by radius + half a
    pixel diagonal), which makes the segment free on the raster too. Shadows are filled
    with OpenCV, which also marks boundary pixels: conservative, except that it would hide
    the free pixels hugging a shape (its "ring") from everything; those pixels are decided
    by an exact point-in-polygon test against their own shape's shadow instead (against the
    `inner` shape, grown by the radius only, for centres inside the outer one).
    """
    far = 50.0 * math.hypot(frame.rows, frame.cols) * frame.resolution
    free_flat = free.ravel()
    centres = frame.centres().reshape(-1, 2)
    rings = []
    temp = np.zeros(frame.shape, dtype=np.uint8)
    for shape in outer:
        temp[:] = 0
        _fill(temp, frame, shape)
        idx = np.flatnonzero(temp.ravel().astype(bool) & free_flat)
        rings.append((idx, _inside_convex(shape, centres[idx])))
    out = np.zeros((frame.rows * frame.cols, len(vertices)), dtype=bool)
    count = np.zeros(frame.shape, dtype=np.uint8)
    for k, v in enumerate(vertices):
        count[:] = 0
        hulls = [_shadow(shape, v, far) for shape in outer]
        own = []
        cv = np.split(frame.to_cv_points(np.concatenate(hulls)), np.cumsum([len(h) for h in hulls])[:-1])
        for points, (idx, _) in zip(cv, rings):
            temp[:] = 0
            cv2.fillConvexPoly(temp, points, 1, lineType=cv2.LINE_8, shift=4)  # = _fill(temp, frame, hull)
            count += temp
            own.append(temp.ravel()[idx])
        col = (count.ravel() == 0) & free_flat
        flat = count.ravel()
        for j, (idx, inside) in enumerate(rings):
            # Only ring pixels the fill put in j's shadow can be in its exact shadow, and only
            # those in no other shadow (`alone`) can be visible: the exact tests are for them.
            alone = flat[idx] - own[j] == 0
            shadowed = own[j].astype(bool)
            test = np.flatnonzero(shadowed & ~inside & alone)
            if len(test):
                shadowed[test] = _inside_convex(hulls[j], centres[idx[test]])
            test = np.flatnonzero(shadowed & inside & alone)
            if len(test):
                shadowed[test] = _inside_convex(_shadow(inner[j], v, far), centres[idx[test]])
            col[idx] = alone & ~shadowed
        out[:, k] = col
    return out
