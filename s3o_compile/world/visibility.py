"""Visibility-graph index over an occupancy raster: the geometry behind `geodesic`.

Shortest paths of a disc among boxes bend only at the corners of the boxes grown by the
disc's radius, so a graph on those corners answers geodesic queries far faster (and more
exactly) than a grid search. The index holds

* `vertices` (V, 2): corners of the union of box footprints grown by radius + margin with
  mitred joins (shapely), each convex one cut by the tangent to its rounded arc (two
  vertices: ~0.03 m instead of ~0.15 m too long per right angle turned), kept where the
  raster is free. The margin (a little over half a
  pixel diagonal) guarantees that a segment along a grown edge samples only free pixels;
  then the pixel centres that `passage_vertices` puts at the mouths and bends of passages
  1-2 pixels wide, where the grown corners merge and leave no vertex (their visibility
  rows come from exact raster rays: they lie within the shadow shapes' margin);
* `dist` (V, V) and `pred` (V, V): all-pairs shortest paths between vertices over the edges
  that are free on the raster (`segments_free`), from `scipy.sparse.csgraph.shortest_path`;
* `visible` (rows*cols, V): which pixel centres see which vertex, by shadow casting: for every
  vertex and every box grown by the radius (a convex polygon that circumscribes the exact
  rounded shape) the region behind the box is filled with OpenCV, which also marks boundary
  pixels, so a pixel is only called visible when its centre's segment clears every grown box;
* `labels`: 8-connected components of the free raster, the exact reachability test;
* `lost`, `lost_seen`: the few free pixels whose raster row sees no vertex (centres hugging
  a shape) and what their centres see by rays that ignore their first two pixel diagonals;
* `segments`: the `SegmentTest` (sphere tracing on a distance transform) of the raster, which
  also says where a segment is first blocked (`first_hit`).

Approximations: chamfered corners make arcs round corners slightly longer than the true
rounded arcs; visibility from a query point
is that of its pixel's centre; the raster segment test samples every half pixel
(`segments_free` is the reference; `SegmentTest` gives the same answers, faster).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra, shortest_path
from shapely.geometry import MultiPolygon
from shapely.geometry.polygon import orient
from shapely.ops import unary_union

from s3o_compile.scene import Box
from s3o_compile.world.maps import GridFrame

_QUAD_SEGS = 8  # segments per quarter circle of the shadow-casting polygons
_CHUNK = 1 << 16  # samples per vectorised slice of the segment test (bounds memory)
_SAFETY = 1e-6  # pixels of clearance given up for the float error of sample positions
_TRACE_MIN = 2.0  # pixels: below this clearance a segment advances by exact samples
_WINDOW = 16  # exact samples per round near an obstacle (8 pixels of segment)
_ROUNDS = 16  # rounds before the segments still running get one exact pass
_EXACT_BELOW = 2048  # remaining samples below which one exact pass beats more rounds
STEP_OFF = 2.0 * math.sqrt(2.0)  # pixels a ray from a point hugging a shape may ignore


def _pixel_units(frame: GridFrame, xy: np.ndarray) -> np.ndarray:
    """(col, row) in pixel units of the raster padded by one blocked pixel on every side."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    res = frame.resolution
    return np.stack([(xy[:, 0] - frame.x_min) / res, (frame.y_max - xy[:, 1]) / res], axis=1) + 1.0


def _samples_blocked(
    frame: GridFrame, padded: np.ndarray, pa: np.ndarray, pb: np.ndarray, steps: np.ndarray, k: np.ndarray, skip: float
) -> np.ndarray:
    """Whether sample k of its segment lies in a blocked pixel (broadcast over pa, pb, steps, k).

    The one sampling formula of both segment tests, so that they agree bit for bit: sample k
    of a segment with `steps` steps is at t = k / steps; off-grid samples clip onto the
    padded raster's blocked border."""
    t = k / np.maximum(steps, 1)
    col = np.clip(np.floor(pa[..., 0] + t * (pb[..., 0] - pa[..., 0])), 0, frame.cols + 1).astype(np.int64)
    row = np.clip(np.floor(pa[..., 1] + t * (pb[..., 1] - pa[..., 1])), 0, frame.rows + 1).astype(np.int64)
    bad = padded[row * (frame.cols + 2) + col]
    if skip > 0:
        bad &= t * (steps * 0.5 * frame.resolution) > skip
    return bad


def _ragged_hit(
    frame: GridFrame,
    padded: np.ndarray,
    pa: np.ndarray,
    pb: np.ndarray,
    steps: np.ndarray,
    first: np.ndarray,
    skip: float,
) -> np.ndarray:
    """(N,) the first blocked sample among first[i]..steps[i] of segment i (-1: none), in
    vectorised slices."""
    n = len(pa)
    counts = np.maximum(steps + 1 - first, 0)
    ends = np.cumsum(counts)
    hit = np.full(n, -1, dtype=np.int64)
    start = 0
    while start < n:  # slices of whole segments, about _CHUNK samples each
        base = ends[start - 1] if start else 0
        stop = max(start + 1, int(np.searchsorted(ends, base + _CHUNK, side="right")))
        seg = np.repeat(np.arange(start, stop), counts[start:stop])
        k = (
            np.arange(len(seg))
            - np.repeat(ends[start:stop] - counts[start:stop] - base, counts[start:stop])
            + first[seg]
        )
        bad = _samples_blocked(frame, padded, pa[seg], pb[seg], steps[seg], k, skip)
        rows, at = np.unique(seg[bad], return_index=True)  # samples run in order within a segment
        hit[rows] = k[bad][at]
        start = stop
    return hit


def segments_free(frame: GridFrame, blocked: np.ndarray, a: np.ndarray, b: np.ndarray, skip: float = 0.0) -> np.ndarray:
    """True for each row where segment a[i]-b[i] touches no blocked pixel (off-grid: blocked).

    The reference test: points are sampled every half pixel or closer, endpoints included,
    and looked up by the pixel that contains them. `skip` (metres) ignores the samples that
    close to `a`: a lenient test for leaving a point that hugs an obstacle, whose straight
    exit would clip a pixel corner. `SegmentTest` gives the same answers much faster.
    """
    pa, pb = _pixel_units(frame, a), _pixel_units(frame, b)
    padded = np.pad(blocked, 1, constant_values=True).ravel()
    steps = np.ceil(2.0 * np.hypot(*(pb - pa).T)).astype(np.int64)
    return _ragged_hit(frame, padded, pa, pb, steps, np.zeros(len(pa), dtype=np.int64), skip) < 0


class SegmentTest:
    """`segments_free` of one raster, with the same answers, by sphere tracing.

    The clearance of a point p in pixel P, d(P) - |p - centre(P)| - half a pixel diagonal
    with d the Euclidean distance transform of the free raster (pixel centre to nearest
    blocked pixel centre), bounds its distance to every blocked pixel square from below,
    so no sample within it of p can be blocked. Every segment keeps a parameter t below
    which its samples are known free and, per vectorised round, either advances t by the
    clearance at its point t (far from obstacles), or, where the clearance is under a
    pixel, looks up the next few samples exactly as `segments_free` does (a blocked one
    ends the segment as not free). Segments still running after a fixed number of rounds
    (long runs along a wall), or once few samples remain in all (small batches), get one
    exact pass over their remaining samples. A free segment is thus certified in a few
    steps, a blocked one stops near its first obstacle.
    """

    def __init__(self, frame: GridFrame, blocked: np.ndarray) -> None:
        self.frame = frame
        padded = np.pad(blocked, 1, constant_values=True)
        self._padded = padded.ravel()
        self._clearance = (ndimage.distance_transform_edt(~padded) - math.sqrt(0.5) - _SAFETY).ravel()

    def __call__(self, a: np.ndarray, b: np.ndarray, skip: float = 0.0) -> np.ndarray:
        """(N,2),(N,2) -> (N,) bool, exactly `segments_free(frame, blocked, a, b, skip)`."""
        return np.isnan(self.first_hit(a, b, skip))

    def first_hit(self, a: np.ndarray, b: np.ndarray, skip: float = 0.0) -> np.ndarray:
        """(N,) where on a[i]-b[i] (0 at a, 1 at b) its first blocked sample lies, NaN if free."""
        frame, padded = self.frame, self._padded
        pa, pb = _pixel_units(frame, a), _pixel_units(frame, b)
        n = len(pa)
        if not n:
            return np.zeros(0)
        d = pb - pa
        length = np.hypot(d[:, 0], d[:, 1])
        steps = np.ceil(2.0 * length).astype(np.int64)
        inv_len = 1.0 / np.maximum(length, 1e-12)
        last = (steps > 0).astype(float)  # t of the last sample
        # Invariant: every sample with t_k < t[i] is free (or skipped).
        t0 = skip / (np.maximum(steps, 1) * 0.5 * frame.resolution) * (1.0 - 1e-12)  # boundary sample: re-tested
        t = np.minimum(t0, 1.0) if skip > 0 else np.zeros(n)
        hit = np.full(n, -1, dtype=np.int64)  # first blocked sample
        act = np.flatnonzero(t <= last)
        window = np.arange(_WINDOW)
        width, right, bottom = frame.cols + 2, frame.cols + 1.5, frame.rows + 1.5
        for _ in range(_ROUNDS):
            if not len(act):
                break
            if (steps[act] - t[act] * steps[act]).sum() < _EXACT_BELOW:  # few samples left: sample
                break
            # Off the grid a point clips onto the blocked border, whose clearance is negative.
            x = np.minimum(np.maximum(pa[act, 0] + t[act] * d[act, 0], 0.0), right)
            y = np.minimum(np.maximum(pa[act, 1] + t[act] * d[act, 1], 0.0), bottom)
            col, row = np.floor(x), np.floor(y)
            c = self._clearance[(row * width + col).astype(np.int64)] - np.hypot(x - col - 0.5, y - row - 0.5)
            far = c >= _TRACE_MIN
            i = act[far]
            t[i] += c[far] * inv_len[i]
            i = act[~far]  # near an obstacle (or off the grid): the next samples, exactly
            if len(i):
                k = np.minimum(np.floor(t[i] * steps[i]).astype(np.int64)[:, None] + window, steps[i, None])
                bad = _samples_blocked(frame, padded, pa[i, None], pb[i, None], steps[i, None], k, skip)
                hit[i] = np.where(bad.any(axis=1), k[np.arange(len(i)), bad.argmax(axis=1)], -1)
                t[i] = (k[:, -1] + 0.5) / np.maximum(steps[i], 1)
            act = act[(hit[act] < 0) & (t[act] <= last[act])]
        if len(act):
            first = np.floor(t[act] * steps[act]).astype(np.int64)
            hit[act] = _ragged_hit(frame, padded, pa[act], pb[act], steps[act], first, skip)
        return np.where(hit >= 0, hit / np.maximum(steps, 1), np.nan)


def corner_vertices(boxes: tuple[Box, ...], grow: float) -> np.ndarray:
    """Corners (V, 2) of the union of the footprints grown by `grow`, mitred, with each convex
    corner cut by the line tangent to the corner's rounded arc (two vertices instead of the
    mitre point): a path round a right angle is then ~0.03 m instead of ~0.15 m longer than
    the arc at `grow`, and every vertex-to-vertex edge along the shape stays `grow` off it."""
    if not boxes:
        return np.zeros((0, 2))
    grown = unary_union([b.footprint() for b in boxes]).buffer(grow, join_style="mitre")
    polys = list(grown.geoms) if isinstance(grown, MultiPolygon) else [grown]
    pts: list[np.ndarray] = []
    for poly in polys:
        poly = orient(poly, 1.0)  # the shape on the left of every ring
        for ring in [poly.exterior, *poly.interiors]:
            pts.append(_chamfer(np.asarray(ring.coords)[:-1], grow))
    return np.concatenate(pts) if pts else np.zeros((0, 2))


def _chamfer(ring: np.ndarray, grow: float) -> np.ndarray:
    """The ring's vertices with each convex one (a left turn) replaced by the two ends of the
    tangent chamfer, when they fit on its edges."""
    e_in = ring - np.roll(ring, 1, axis=0)
    e_out = np.roll(ring, -1, axis=0) - ring
    l_in, l_out = np.hypot(*e_in.T), np.hypot(*e_out.T)
    u_in, u_out = e_in / np.maximum(l_in, 1e-12)[:, None], e_out / np.maximum(l_out, 1e-12)[:, None]
    turn = np.arctan2(u_in[:, 0] * u_out[:, 1] - u_in[:, 1] * u_out[:, 0], (u_in * u_out).sum(axis=1))
    back = grow * (np.tan(turn / 2) - np.tan(turn / 4))  # from the mitre point to the chamfer's ends
    cut = (turn > 1e-6) & (turn < 0.75 * math.pi) & (back < 0.45 * np.minimum(l_in, l_out))
    out = []
    for k, p in enumerate(ring):
        out.extend([p - back[k] * u_in[k], p + back[k] * u_out[k]] if cut[k] else [p])
    return np.asarray(out)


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


def passage_vertices(frame: GridFrame, blocked: np.ndarray, segments: SegmentTest | None = None) -> np.ndarray:
    """Pixel centres (G, 2) at the mouths and bends of the narrow passages of the free raster,
    which the corner vertices miss (free space 1-2 pixels wide, narrower than twice the vertex
    margin, so the grown corners merge across it and are dropped).

    A passage is a connected set of free pixels that a morphological opening with a 3 x 3
    cross removes and that opens into the remaining (wide) free space at two or more
    separate mouths; dead ends and corners (one mouth) carry no shortest path through them.
    Between every two mouths the 8-connected pixel chain through the passage (Dijkstra on
    its pixels, from the mouth pixel of largest clearance) is string-pulled on the raster:
    from each kept pixel to the farthest one of the chain in straight sight. A straight slit
    thus costs two vertices, a bent one a few more."""
    free = ~blocked
    cross = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))
    wide = cv2.morphologyEx(free.astype(np.uint8), cv2.MORPH_OPEN, cross).astype(bool)
    eight = np.ones((3, 3), dtype=bool)
    labels, count = ndimage.label(free & ~wide, structure=eight)
    if not count:
        return np.zeros((0, 2))
    segments = SegmentTest(frame, blocked) if segments is None else segments
    clearance = None
    out: set[tuple[int, int]] = set()
    for k, window in enumerate(ndimage.find_objects(labels), start=1):
        r0, c0 = max(window[0].start - 1, 0), max(window[1].start - 1, 0)
        r1, c1 = min(window[0].stop + 1, frame.rows), min(window[1].stop + 1, frame.cols)
        part = labels[r0:r1, c0:c1] == k
        mouth_labels, mouths = ndimage.label(
            ndimage.binary_dilation(part, structure=eight) & wide[r0:r1, c0:c1], structure=eight
        )
        if mouths < 2:
            continue
        if clearance is None:
            clearance = ndimage.distance_transform_edt(free)
        rows, cols = np.nonzero(part)
        ids = np.full(part.shape, -1, dtype=np.int64)
        ids[rows, cols] = np.arange(len(rows))
        touching = ndimage.grey_dilation(mouth_labels, footprint=eight)[rows, cols]  # a mouth next to each pixel
        ends = []
        for m in range(1, mouths + 1):
            at = np.flatnonzero(touching == m)
            if len(at):
                gain = clearance[rows[at] + r0, cols[at] + c0]
                ends.append(int(at[np.lexsort((cols[at], rows[at], -gain))[0]]))
        graph = _pixel_graph(ids, rows, cols)
        dist, pred = dijkstra(graph, directed=False, indices=ends, return_predecessors=True)
        centres = frame.to_world(rows + r0, cols + c0)
        for i in range(len(ends)):
            for j in range(i + 1, len(ends)):
                if not np.isfinite(dist[i, ends[j]]):
                    continue
                chain = [ends[j]]
                while chain[-1] != ends[i]:
                    chain.append(int(pred[i, chain[-1]]))
                for q in string_pull(segments, centres[chain]):
                    out.add((int(rows[chain[q]] + r0), int(cols[chain[q]] + c0)))
    if not out:
        return np.zeros((0, 2))
    rc = np.asarray(sorted(out))
    return frame.to_world(rc[:, 0], rc[:, 1])


def _pixel_graph(ids: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> csr_matrix:
    """8-connected graph over the pixels numbered by `ids` (-1: not in the graph)."""
    src, dst, w = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        r, c = rows + dr, cols + dc
        ok = (r < ids.shape[0]) & (c >= 0) & (c < ids.shape[1])
        j = np.full(len(rows), -1)
        j[ok] = ids[r[ok], c[ok]]
        keep = j >= 0
        src.append(np.flatnonzero(keep))
        dst.append(j[keep])
        w.append(np.full(int(keep.sum()), math.hypot(dr, dc)))
    n = len(rows)
    return csr_matrix((np.concatenate(w), (np.concatenate(src), np.concatenate(dst))), shape=(n, n))


def string_pull(segments: SegmentTest, pts: np.ndarray) -> list[int]:
    """Indices of the polyline `pts` kept by greedy shortcutting: from each kept point to the
    farthest later point in straight sight on the raster (both ends always kept)."""
    keep, i = [0], 0
    while i < len(pts) - 1:
        ok = segments(np.repeat(pts[i][None], len(pts) - i - 1, 0), pts[i + 1 :])
        i = i + 1 + int(np.flatnonzero(ok)[-1]) if ok.any() else i + 1
        keep.append(i)
    return keep


@dataclass(frozen=True)
class PixelVisibility:
    """Which pixel centres see which vertex: the per-pixel part of the index (see the module
    docstring), the costly part of a build, made on first use: batched length queries (the
    compiler, the grounding) need it, a few path queries (the executor) do not."""

    visible: np.ndarray  # (rows*cols, V)
    lost: np.ndarray  # (L,) sorted free pixels whose raster row sees no vertex
    lost_seen: np.ndarray  # (L, V) what their centres see by rays that step off first


@dataclass(frozen=True)
class VisibilityIndex:
    """The precomputed graph of one occupancy raster (see the module docstring)."""

    vertices: np.ndarray
    dist: np.ndarray
    pred: np.ndarray
    labels: np.ndarray
    segments: SegmentTest
    frame: GridFrame
    free: np.ndarray
    shapes: tuple[list[np.ndarray], list[np.ndarray]]  # (outer, inner) shadow-casting shapes
    n_passage: int  # the last `n_passage` vertices are passage vertices
    _pixels: dict[str, PixelVisibility] = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def build(cls, frame: GridFrame, blocked: np.ndarray, boxes: tuple[Box, ...], radius: float) -> VisibilityIndex:
        half_diagonal = 0.5 * math.sqrt(2.0) * frame.resolution
        candidates = corner_vertices(boxes, radius + 1.1 * half_diagonal)
        free = ~blocked
        if len(candidates):  # free corners only, without repeats (a zero-length edge is no edge)
            candidates = np.unique(np.round(candidates, 9), axis=0)
            candidates = candidates[~frame.sample(blocked, candidates, outside=True)]
        segments = SegmentTest(frame, blocked)
        extra = passage_vertices(frame, blocked, segments)
        vertices = np.concatenate([candidates.reshape(-1, 2), extra]) if len(extra) else candidates
        nv = len(vertices)
        iu, ju = np.triu_indices(nv, k=1)
        ok = segments(vertices[iu], vertices[ju])
        iu, ju = iu[ok], ju[ok]
        w = np.hypot(*(vertices[iu] - vertices[ju]).T)
        graph = csr_matrix((w, (iu, ju)), shape=(nv, nv))
        if nv:
            dist, pred = shortest_path(graph, method="D", directed=False, return_predecessors=True)
        else:
            dist, pred = np.zeros((0, 0)), np.zeros((0, 0), dtype=np.int32)
        shapes = (grown_shapes(boxes, radius + half_diagonal), grown_shapes(boxes, radius))
        labels, _ = ndimage.label(free, structure=np.ones((3, 3), dtype=int))
        return cls(vertices, dist, pred, labels.ravel(), segments, frame, free, shapes, len(extra))

    @property
    def pixels(self) -> PixelVisibility:
        """The per-pixel visibility, built on first use and kept."""
        if "v" not in self._pixels:
            self._pixels["v"] = self._build_pixels()
        return self._pixels["v"]

    @property
    def visible(self) -> np.ndarray:
        return self.pixels.visible

    @property
    def lost(self) -> np.ndarray:
        return self.pixels.lost

    @property
    def lost_seen(self) -> np.ndarray:
        return self.pixels.lost_seen

    def _build_pixels(self) -> PixelVisibility:
        frame, free, segments, vertices = self.frame, self.free, self.segments, self.vertices
        nv, n_extra = len(vertices), self.n_passage
        visible = visibility_rasters(frame, free, vertices[: nv - n_extra], *self.shapes)
        if n_extra:  # passage vertices lie within the shadow shapes' margin: exact rays instead
            seen = np.zeros((frame.rows * frame.cols, n_extra), dtype=bool)
            idx = np.flatnonzero(free.ravel())
            ends = frame.centres().reshape(-1, 2)[idx]
            for g, v in enumerate(vertices[nv - n_extra :]):
                seen[idx, g] = segments(ends, np.broadcast_to(v, ends.shape))
            visible = np.concatenate([visible, seen], axis=1)
        lost = np.flatnonzero(free.ravel() & ~visible.any(axis=1))
        lost_seen = np.zeros((len(lost), nv), dtype=bool)
        if len(lost) and nv:  # centres hugging a shape: exact rays that first step off it
            ends = np.repeat(frame.centres().reshape(-1, 2)[lost], nv, axis=0)
            seen = segments(ends, np.tile(vertices, (len(lost), 1)), STEP_OFF * frame.resolution)
            lost_seen = seen.reshape(len(lost), nv)
        return PixelVisibility(visible, lost, lost_seen)

    def chain(self, u: int, v: int) -> list[int]:
        """Vertex indices of the shortest path u -> v (both included)."""
        out = [v]
        while out[-1] != u:
            out.append(int(self.pred[u, out[-1]]))
        return out[::-1]
