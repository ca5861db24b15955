"""Visibility-graph index over an occupancy raster: the geometry behind `geodesic`.

Shortest paths of a disc among boxes bend only at the corners of the boxes grown by the
disc's radius, so a graph on those corners answers geodesic queries far faster (and more
exactly) than a grid search. The index holds

* `vertices` (V, 2): corners of the union of box footprints grown by radius + margin with
  mitred joins (shapely), kept where the raster is free. The margin (a little over half a
  pixel diagonal) guarantees that a segment along a grown edge samples only free pixels;
* `dist` (V, V) and `pred` (V, V): all-pairs shortest paths between vertices over the edges
  that are free on the raster (`segments_free`), from `scipy.sparse.csgraph.shortest_path`;
* `visible` (rows*cols, V): which pixel centres see which vertex, by shadow casting: for every
  vertex and every box grown by the radius (a convex polygon that circumscribes the exact
  rounded shape) the region behind the box is filled with OpenCV, which also marks boundary
  pixels, so a pixel is only called visible when its centre's segment clears every grown box;
* `labels`: 8-connected components of the free raster, the exact reachability test.

Approximations: mitred corners make arcs around corners slightly longer than the true
rounded arcs (by under the margin times the turning angle); visibility from a query point
is that of its pixel's centre; the raster segment test samples every half pixel.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path
from shapely.geometry import MultiPolygon, Polygon
from shapely.ops import unary_union

from .maps import GridFrame
from .scene import Box

_QUAD_SEGS = 8  # segments per quarter circle of the shadow-casting polygons
_CHUNK = 1 << 16  # samples per vectorised slice of the segment test (bounds memory)


def segments_free(frame: GridFrame, blocked: np.ndarray, a: np.ndarray, b: np.ndarray, skip: float = 0.0) -> np.ndarray:
    """True for each row where segment a[i]-b[i] touches no blocked pixel (off-grid: blocked).

    Points are sampled every half pixel or closer, endpoints included, and looked up by the
    pixel that contains them; all segments are processed in ragged, vectorised slices.
    `skip` (metres) ignores the samples that close to `a`: a lenient test for leaving a
    point that hugs an obstacle, whose straight exit would clip a pixel corner.
    """
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    n = len(a)
    if n == 0:
        return np.zeros(0, dtype=bool)
    # Pixel units (col, row) and a padded raster whose border is blocked: off-grid samples
    # clip onto the border, so one flat lookup serves every sample.
    res = frame.resolution
    pa = np.stack([(a[:, 0] - frame.x_min) / res, (frame.y_max - a[:, 1]) / res], axis=1) + 1.0
    pb = np.stack([(b[:, 0] - frame.x_min) / res, (frame.y_max - b[:, 1]) / res], axis=1) + 1.0
    padded = np.pad(blocked, 1, constant_values=True).ravel()
    width = frame.cols + 2
    steps = np.ceil(2.0 * np.hypot(*(pb - pa).T)).astype(np.int64)
    counts = steps + 1
    ends = np.cumsum(counts)
    hit = np.zeros(n, dtype=bool)
    start = 0
    while start < n:  # slices of whole segments, about _CHUNK samples each
        base = ends[start - 1] if start else 0
        stop = max(start + 1, int(np.searchsorted(ends, base + _CHUNK, side="right")))
        seg = np.repeat(np.arange(start, stop), counts[start:stop])
        first = np.repeat(ends[start:stop] - counts[start:stop] - base, counts[start:stop])
        t = (np.arange(len(seg)) - first) / np.maximum(steps[seg], 1)
        col = np.clip(np.floor(pa[seg, 0] + t * (pb[seg, 0] - pa[seg, 0])), 0, frame.cols + 1).astype(np.int64)
        row = np.clip(np.floor(pa[seg, 1] + t * (pb[seg, 1] - pa[seg, 1])), 0, frame.rows + 1).astype(np.int64)
        bad = padded[row * width + col]
        if skip > 0:
            bad &= t * (steps[seg] * 0.5 * res) > skip
        hit[start:stop] = np.bincount(seg[bad] - start, minlength=stop - start) > 0
        start = stop
    return ~hit


def corner_vertices(boxes: tuple[Box, ...], grow: float) -> np.ndarray:
    """Corners (V, 2) of the union of the footprints grown by `grow` with mitred joins."""
    if not boxes:
        return np.zeros((0, 2))
    grown = unary_union([b.footprint() for b in boxes]).buffer(grow, join_style="mitre")
    polys = list(grown.geoms) if isinstance(grown, MultiPolygon) else [grown]
    pts: list[np.ndarray] = []
    for poly in polys:
        for ring in [poly.exterior, *poly.interiors]:
            pts.append(np.asarray(ring.coords)[:-1])
    return np.concatenate(pts) if pts else np.zeros((0, 2))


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


def visibility_rasters(frame: GridFrame, free: np.ndarray, vertices: np.ndarray,
                       outer: list[np.ndarray], inner: list[np.ndarray]) -> np.ndarray:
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
        hulls, own = [], []
        for shape, (idx, _) in zip(outer, rings):
            hulls.append(_shadow(shape, v, far))
            temp[:] = 0
            _fill(temp, frame, hulls[-1])
            count += temp
            own.append(temp.ravel()[idx])
        col = (count.ravel() == 0) & free_flat
        flat = count.ravel()
        for j, (idx, inside) in enumerate(rings):
            # Only ring pixels the fill put in j's shadow can be in its exact shadow.
            shadowed = own[j].astype(bool)
            test = np.flatnonzero(shadowed & ~inside)
            if len(test):
                shadowed[test] = _inside_convex(hulls[j], centres[idx[test]])
            test = np.flatnonzero(shadowed & inside)
            if len(test):
                shadowed[test] = _inside_convex(_shadow(inner[j], v, far), centres[idx[test]])
            col[idx] = (flat[idx] - own[j] == 0) & ~shadowed
        out[:, k] = col
    return out


@dataclass(frozen=True)
class VisibilityIndex:
    """The precomputed graph of one occupancy raster (see the module docstring)."""

    vertices: np.ndarray
    dist: np.ndarray
    pred: np.ndarray
    visible: np.ndarray
    labels: np.ndarray

    @classmethod
    def build(cls, frame: GridFrame, blocked: np.ndarray, boxes: tuple[Box, ...], radius: float) -> "VisibilityIndex":
        half_diagonal = 0.5 * math.sqrt(2.0) * frame.resolution
        candidates = corner_vertices(boxes, radius + 1.1 * half_diagonal)
        free = ~blocked
        if len(candidates):  # free corners only, without repeats (a zero-length edge is no edge)
            candidates = np.unique(np.round(candidates, 9), axis=0)
            candidates = candidates[~frame.sample(blocked, candidates, outside=True)]
        vertices = candidates
        nv = len(vertices)
        iu, ju = np.triu_indices(nv, k=1)
        ok = segments_free(frame, blocked, vertices[iu], vertices[ju])
        iu, ju = iu[ok], ju[ok]
        w = np.hypot(*(vertices[iu] - vertices[ju]).T)
        graph = csr_matrix((w, (iu, ju)), shape=(nv, nv))
        if nv:
            dist, pred = shortest_path(graph, method="D", directed=False, return_predecessors=True)
        else:
            dist, pred = np.zeros((0, 0)), np.zeros((0, 0), dtype=np.int32)
        outer, inner = grown_shapes(boxes, radius + half_diagonal), grown_shapes(boxes, radius)
        visible = visibility_rasters(frame, free, vertices, outer, inner)
        labels, _ = ndimage.label(free, structure=np.ones((3, 3), dtype=int))
        return cls(vertices, dist, pred, visible, labels.ravel())

    def chain(self, u: int, v: int) -> list[int]:
        """Vertex indices of the shortest path u -> v (both included)."""
        out = [v]
        while out[-1] != u:
            out.append(int(self.pred[u, out[-1]]))
        return out[::-1]
