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
    e = np.concatenate([poly[1:], poly[:1]]) - poly  # = np.roll(poly, -1, axis=0) - poly
    cross = e[:, 0] * (pts[:, None, 1] - poly[:, 1]) - e[:, 1] * (pts[:, None, 0] - poly[:, 0])
    return (cross >= 0).all(axis=1) | (cross <= 0).all(axis=1)


def _inside_each(polys: list[np.ndarray], which: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """`_inside_convex(polys[which[i]], pts[i:i+1])[0]` for every i in one pass: the polygons
    used are padded to one length by repeating their last vertex, which adds only zero edges
    (cross product 0, accepted by both senses) and keeps every real edge's arithmetic."""
    used, slot = np.unique(which, return_inverse=True)
    size = max(len(polys[j]) for j in used.tolist())
    stack = np.stack([np.concatenate([polys[j], np.repeat(polys[j][-1:], size - len(polys[j]), axis=0)]) for j in used])
    poly = stack[slot.ravel()]  # (N, size, 2)
    e = np.concatenate([poly[:, 1:], poly[:, :1]], axis=1) - poly
    cross = e[..., 0] * (pts[:, None, 1] - poly[..., 1]) - e[..., 1] * (pts[:, None, 0] - poly[..., 0])
    return (cross >= 0).all(axis=1) | (cross <= 0).all(axis=1)


def _fill(canvas: np.ndarray, frame: GridFrame, poly: np.ndarray) -> None:
    cv2.fillConvexPoly(canvas, frame.to_cv_points(poly), 1, lineType=cv2.LINE_8, shift=4)


class _Shadows:
    """The shadow polygons of every shape seen from one vertex at a time (`_shadow` for all
    shapes at once: the same arithmetic on the shapes' concatenated points, one hull each)."""

    def __init__(self, shapes: list[np.ndarray], far: float) -> None:
        sizes = np.array([len(s) for s in shapes], dtype=np.int64)
        self.points = np.concatenate(shapes) if shapes else np.zeros((0, 2))
        start = np.concatenate([[0], np.cumsum(sizes)])
        # ring j = shape j's points, then their far points: rows of [points; far points]
        self.order = np.concatenate(
            [np.r_[a:b, len(self.points) + a : len(self.points) + b] for a, b in zip(start, start[1:])]
        )
        self.bounds = np.concatenate([[0], np.cumsum(2 * sizes)]).tolist()
        self.far = far

    def of(self, v: np.ndarray) -> list[np.ndarray]:
        d = self.points - v
        rings = np.concatenate([self.points, v + d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None] * self.far])
        rings = rings[self.order]
        small = rings.astype(np.float32)
        out = []
        for a, b in zip(self.bounds, self.bounds[1:]):
            out.append(rings[a:b][cv2.convexHull(small[a:b], returnPoints=False).ravel()])
        return out

    def one(self, j: int, v: np.ndarray) -> np.ndarray:
        """Shape j's shadow from v alone (as `_shadow`)."""
        a, b = self.bounds[j] // 2, self.bounds[j + 1] // 2
        return _shadow(self.points[a:b], v, self.far)


def visibility_rasters(
    frame: GridFrame, free: np.ndarray, vertices: np.ndarray, outer: list[np.ndarray], inner: list[np.ndarray]
) -> np.ndarray:
    """(V, rows*cols) bool: the pixel centre is free and sees vertex v (a row per vertex).

    "Sees" = its segment to v misses every `outer` shape (boxes grown by radius + half a
    pixel diagonal), which makes the segment free on the raster too. Shadows are filled
    with OpenCV, which also marks boundary pixels: conservative, except that it would hide
    the free pixels hugging a shape (its "ring") from everything; those pixels are decided
    by an exact point-in-polygon test against their own shape's shadow instead (against the
    `inner` shape, grown by the radius only, for centres inside the outer one).

    One canvas per vertex: shadow j is filled with the label j + 1 over the earlier ones, so
    the canvas ends as "no shadow" (0) or the last shadow that covers a pixel, and a ring
    pixel of j read just before and after j's fill tells whether j covers it and whether
    another shadow does (an earlier one: set before; a later one: a label above j + 1 at
    the end). Per vertex that is one clear and the fills, not a clear, a fill and a count
    of the whole raster per shadow; the rings' bookkeeping runs on their concatenation.
    """
    far = 50.0 * math.hypot(frame.rows, frame.cols) * frame.resolution
    free_flat = free.ravel()
    centres = frame.centres().reshape(-1, 2)
    rings, inside = [], []
    temp = np.zeros(frame.shape, dtype=np.uint8)
    for shape in outer:
        temp[:] = 0
        _fill(temp, frame, shape)
        idx = np.flatnonzero(temp.ravel().astype(bool) & free_flat)
        rings.append(idx)
        inside.append(_inside_convex(shape, centres[idx]))
    ring_bounds = np.concatenate([[0], np.cumsum([len(r) for r in rings])]).astype(np.int64)
    ring_px = np.concatenate(rings) if rings else np.zeros(0, dtype=np.int64)
    ring_of = np.repeat(np.arange(len(rings)), np.diff(ring_bounds))
    ring_in = np.concatenate(inside) if inside else np.zeros(0, dtype=bool)
    # a pixel in several rings takes the last ring's answer (the order of a loop over shapes)
    _, last_rev = np.unique(ring_px[::-1], return_index=True)
    final = len(ring_px) - 1 - last_rev
    shadows, inner_shadows = _Shadows(outer, far), _Shadows(inner, far)
    out = np.zeros((len(vertices), frame.rows * frame.cols), dtype=bool)
    label = np.uint8 if len(outer) < 255 else np.uint16 if len(outer) < 65535 else np.int32  # the fills' speed
    canvas = np.zeros(frame.shape, dtype=label)
    flat = canvas.ravel()
    before = np.zeros(len(ring_px), dtype=bool)
    own = np.zeros(len(ring_px), dtype=bool)
    for k, v in enumerate(vertices):
        canvas[:] = 0
        hulls = shadows.of(v)
        cv = np.split(frame.to_cv_points(np.concatenate(hulls)), np.cumsum([len(h) for h in hulls])[:-1])
        for j, points in enumerate(cv):
            a, b = ring_bounds[j], ring_bounds[j + 1]
            before[a:b] = flat[ring_px[a:b]] != 0
            cv2.fillConvexPoly(canvas, points, j + 1, lineType=cv2.LINE_8, shift=4)  # = _fill, labelled
            own[a:b] = flat[ring_px[a:b]] == j + 1
        col = out[k]
        np.logical_and(flat == 0, free_flat, out=col)
        # Only ring pixels the fill put in their shape's shadow can be in its exact shadow, and
        # only those in no other shadow (`alone`) can be visible: the exact tests are for them.
        last = flat[ring_px]
        alone = ~before & ((last == 0) | (last == ring_of + 1))
        shadowed = own.copy()
        test = np.flatnonzero(shadowed & alone)
        outside, within = test[~ring_in[test]], test[ring_in[test]]
        if len(outside):  # against their own shape's shadow, all shapes in one test
            shadowed[outside] = _inside_each(hulls, ring_of[outside], centres[ring_px[outside]])
        if len(within):  # centres inside the outer shape: against the inner one's shadow
            need = np.unique(ring_of[within])
            polys = [inner_shadows.one(j, v) for j in need.tolist()]
            shadowed[within] = _inside_each(polys, np.searchsorted(need, ring_of[within]), centres[ring_px[within]])
        col[ring_px[final]] = (alone & ~shadowed)[final]
    return out
