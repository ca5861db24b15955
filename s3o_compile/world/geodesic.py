"""Geodesic path lengths and paths of the robot's base centre on an occupancy map.

Design: a visibility graph (`visibility.VisibilityIndex`, built lazily once per map). A query
(s, t) is answered as

1. unreachable (`math.inf`, empty path) when s or t is blocked, off the grid, or in another
   8-connected component of the free raster than the other: exact, never an exception;
2. |s - t| when the segment is free on the raster (sampled every half pixel;
   `raster_segments.SegmentTest`, which also says where a blocked segment is first blocked);
3. otherwise the cheapest of: c(s, u) + D[u, v] + c(v, t) over vertices u, v, with D the
   all-pairs vertex distances (scipy), and a straight segment between s or one of its
   escapes and t or one of t's. c(p, u) is |p - u| if p sees u, else through an escape
   e of p, |p - e| + |e - u| if e sees u. An escape exists for a point hugging a shape
   (clearance under 3 pixels): per clearance level (2 and 3 pixels) the nearest pixel
   centre within 3 pixels that has it and that the point sees. Without escapes a point in
   the vertex margin along a slanted edge sees no vertex along that edge (its view clips
   the edge's pixel steps) and was routed round the far end of the shape (up to 5 m
   longer than a grid search next to a restaurant's bar). `length` reads "sees" from the
   per-pixel visibility rasters (a batch is a few numpy gathers and one (distinct t, V, V)
   minimum); `path` casts exact rays from its few points (no rasters needed, so a sensed
   map costs its graph only) and re-checks every segment, repairing a failing end segment
   (a step-off ray, or a raster row that sees along its own shape) by a local grid search;
4. in the rare case that nothing is found although s and t share a component, an
   8-connected grid Dijkstra (scipy) on the free raster.

Approximations: chamfered corners make arcs round corners ~0.03 m per right angle longer
than the rounded raster (mitred ones made it ~0.15 m: on random pairs of generated homes,
whose paths wrap door jambs, length then exceeded an 8-connected grid search by > 0.1 m in
~10 % of pairs, now none of 800; restaurants 1.2 % before); visibility from a query point
is that of its pixel centre; `path` and `length` see differently (rays vs conservative
rasters), so a path can be up to ~0.1 m shorter than `length` or, after a repair, longer. A passage 1-2 pixels wide has no
corner vertices inside it; `graph_vertices.passage_vertices` adds vertices at its mouths and
bends. The grid fallback's lengths are 8-connected grid lengths (up to ~8 % long), its paths
are shortcut. Lengths are symmetric: a pair is always evaluated in one canonical order.

This module holds `Geodesic` (the queries, reachability, visibility of the ends) and its
per-map cache; the two searches it composes live beside it, each given the raster (and the
routes the visibility index and segment test) it works on: the routes of step 3 (escapes,
the vertex graph) `geodesic_routes.Routes`, the grid fallback of step 4
`geodesic_grid.GridSearch`.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Sequence

import numpy as np

from s3o_compile.world.geodesic_grid import GridSearch
from s3o_compile.world.geodesic_routes import Routes
from s3o_compile.world.maps import OccupancyMap
from s3o_compile.world.raster_segments import SegmentTest
from s3o_compile.world.visibility import STEP_OFF, VisibilityIndex


class Geodesic:
    """Shortest collision-free base-centre paths on one occupancy map (see module docstring).
    `index` replaces the map's own visibility graph (built on first use when None)."""

    def __init__(self, occupancy: OccupancyMap, index: VisibilityIndex | None = None) -> None:
        # Keep only what queries need (not the map object) so `geodesic`'s cache can be weak.
        self.frame = occupancy.frame
        self.blocked = occupancy.blocked
        self.boxes = occupancy.boxes
        self.robot_radius = occupancy.robot_radius
        self._index = index
        self._segments: SegmentTest | None = None
        self._routes: Routes | None = None
        self.grid = GridSearch(self.frame, self.blocked)  # step 4; its graph is built on first use

    @property
    def index(self) -> VisibilityIndex:
        """The visibility graph, built on first use and kept."""
        if self._index is None:
            self._index = VisibilityIndex.build(self.frame, self.blocked, self.boxes, self.robot_radius)
        return self._index

    @property
    def segments(self) -> SegmentTest:
        """The raster segment test (a distance transform, built on first use and kept)."""
        if self._segments is None:
            self._segments = self._index.segments if self._index is not None else SegmentTest(self.frame, self.blocked)
        return self._segments

    @property
    def routes(self) -> Routes:
        """The route search of step 3 on the visibility graph (made on first use and kept)."""
        if self._routes is None:
            index = self.index  # first, so that the segment test is the index's own
            self._routes = Routes(self.frame, self.blocked, index, self.segments)
        return self._routes

    # -- public queries ---------------------------------------------------------------
    def segment_free(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """(N,2),(N,2) -> (N,) bool: segment a[i]-b[i] crosses no blocked pixel."""
        return self.segments(a, b)

    def length(self, a: Sequence[float], b: Sequence[float]) -> float:
        """Geodesic length from a to b in metres; `math.inf` if unreachable."""
        return float(self.lengths(np.asarray([a], dtype=float), np.asarray([b], dtype=float))[0])

    def lengths(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """(N,2),(N,2) -> (N,) geodesic lengths of the pairs (a[i], b[i]); inf if unreachable."""
        a, b, _ = _canonical(a, b)
        out = np.full(len(a), math.inf)
        same = self._reachable(a, b)
        idx = np.flatnonzero(same)
        hit = self.segments.first_hit(a[idx], b[idx])
        direct = np.isnan(hit)
        out[idx[direct]] = np.hypot(*(b[idx[direct]] - a[idx[direct]]).T)
        idx, hit = idx[~direct], hit[~direct]
        if len(idx):
            out[idx] = self.routes.route(a[idx], b[idx], hit, self.seen).cost
            left = idx[np.isinf(out[idx])]
            if len(left):
                out[left] = self.grid.lengths(a[left], b[left])
        return out

    def length_matrix(self, points: np.ndarray) -> np.ndarray:
        """(N,2) -> (N,N) symmetric geodesic lengths; the diagonal is 0 where free, else inf."""
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        i, j = np.triu_indices(len(points), k=0)
        out = np.empty((len(points), len(points)))
        out[i, j] = out[j, i] = self.lengths(points[i], points[j])
        return out

    def path(self, a: Sequence[float], b: Sequence[float]) -> np.ndarray:
        """(k,2) waypoints from a to b (both included), every segment free on the raster;
        an empty (0,2) array if b is unreachable from a."""
        a2, b2, swapped = _canonical(np.asarray([a], dtype=float), np.asarray([b], dtype=float))
        s, t = a2[0], b2[0]
        pts = self._path(s, t)
        return pts[::-1].copy() if swapped[0] else pts

    # -- internals --------------------------------------------------------------------
    def _path(self, s: np.ndarray, t: np.ndarray) -> np.ndarray:
        if not self._reachable(s[None], t[None])[0]:
            return np.zeros((0, 2))
        hit = self.segments.first_hit(s[None], t[None])
        if np.isnan(hit[0]):
            return np.stack([s, t])
        route = self.routes.route(s[None], t[None], hit, self._seen_by_rays)
        if np.isinf(route.cost[0]):
            return self.grid.path(s, t, self.segments)
        index = self.index
        middle = index.vertices[index.chain(int(route.u[0]), int(route.v[0]))] if route.u[0] >= 0 else np.zeros((0, 2))
        lead = [route.ea[:1]] if not np.isnan(route.ea[0, 0]) else []
        tail = [route.eb[:1]] if not np.isnan(route.eb[0, 0]) else []
        pts = np.concatenate([s[None], *lead, middle, *tail, t[None]])
        pieces = [pts[:1]]
        for p, q, ok in zip(pts[:-1], pts[1:], self.segment_free(pts[:-1], pts[1:])):
            # Only an end segment can fail (pixel-resolution visibility of s or t): repair
            # it with a local grid search rather than rerouting the whole path.
            fixed = None if ok else self.grid.path(p, q, self.segments)
            pieces.append(q[None] if fixed is None or not len(fixed) else fixed[1:])
        return np.concatenate(pieces)

    def _reachable(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Both ends free and in the same 8-connected free component."""
        labels = self.index.labels
        pa, pb = self.frame.flat_pixels(a), self.frame.flat_pixels(b)
        la = np.where(pa >= 0, labels[np.maximum(pa, 0)], 0)
        lb = np.where(pb >= 0, labels[np.maximum(pb, 0)], 0)
        return (la > 0) & (la == lb)

    def _seen_by_rays(self, xy: np.ndarray) -> np.ndarray:
        """(N, V) vertices seen from each point by exact rays that may ignore their first two
        pixel diagonals (as `lost_seen`), for the few points of a path query: no per-pixel
        rasters needed. A superset of what the rasters see (they are conservative), so a
        path is never longer than `length` for want of a vertex; an end segment that needed
        the step-off is repaired by `_path`'s local grid search."""
        verts = self.index.vertices
        nv = len(verts)
        ends = np.repeat(xy, nv, axis=0)
        return self.segments(ends, np.tile(verts, (len(xy), 1)), STEP_OFF * self.frame.resolution).reshape(len(xy), nv)

    def seen(self, xy: np.ndarray) -> np.ndarray:
        """(N, V) vertices seen from each (reachable) point: its pixel's raster row, or, for
        the few points whose pixel sees none (hugging a shape, or in a pocket), exact rays
        that may ignore their first two pixel diagonals to step off the obstacle (read from
        the index for a point exactly at its pixel centre, cast here for any other)."""
        index = self.index
        pix = self.frame.flat_pixels(xy)
        vis = index.visible[pix]
        lost = np.flatnonzero(~vis.any(axis=1))
        nv = len(index.vertices)
        if not (len(lost) and nv):
            return vis
        k = np.minimum(np.searchsorted(index.lost, pix[lost]), max(len(index.lost) - 1, 0))
        rows, cols = np.divmod(pix[lost], self.frame.cols)
        centre = (xy[lost] == self.frame.to_world(rows, cols)).all(axis=1) & (index.lost[k] == pix[lost])
        vis[lost[centre]] = index.lost_seen[k[centre]]
        cast = lost[~centre]
        if len(cast):
            ends = np.repeat(xy[cast], nv, axis=0)
            free = self.segments(ends, np.tile(index.vertices, (len(cast), 1)), STEP_OFF * self.frame.resolution)
            vis[cast] = free.reshape(len(cast), nv)
        return vis


def _canonical(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Order each pair lexicographically so that lengths are exactly symmetric."""
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    swap = (a[:, 0] > b[:, 0]) | ((a[:, 0] == b[:, 0]) & (a[:, 1] > b[:, 1]))
    return np.where(swap[:, None], b, a), np.where(swap[:, None], a, b), swap


_CACHE: dict[int, Geodesic] = {}


def geodesic(occupancy: OccupancyMap) -> Geodesic:
    """The `Geodesic` of a map, one per map object (dropped when the map is collected)."""
    key = id(occupancy)
    found = _CACHE.get(key)
    if found is None:
        found = _CACHE[key] = Geodesic(occupancy)
        weakref.finalize(occupancy, _CACHE.pop, key, None)
    return found
