"""Geodesic path lengths and paths of the robot's base centre on an occupancy map.

Design: a visibility graph (`visibility.VisibilityIndex`, built lazily once per map). A query
(s, t) is answered as

1. unreachable (`math.inf`, empty path) when s or t is blocked, off the grid, or in another
   8-connected component of the free raster than the other: exact, never an exception;
2. |s - t| when the segment is free on the raster (sampled every half pixel; answered by
   `visibility.SegmentTest`, which sphere-traces a distance field and samples exactly only
   near obstacles, with the same answers as the sampler);
3. otherwise min over vertices u seen from s and v seen from t of |s-u| + D[u, v] + |v-t|,
   with D the all-pairs vertex distances (scipy) and "seen from" read from precomputed
   per-vertex visibility rasters, so a batch of queries is a few numpy gathers and one
   (distinct t, V, V) minimum (a population's legs share their ends), with no ray casting
   beyond the direct s-t test;
4. in the rare case that the graph finds nothing although s and t share a component (a
   pocket whose centre sees no vertex), an 8-connected grid Dijkstra (scipy) on the free
   raster.

Approximations and limits: mitred corners overestimate arcs around corners a little (by
under the margin, ~0.8 pixel, times the turning angle); visibility from a query point is
that of its pixel centre (a point whose pixel sees no vertex, e.g. one hugging an obstacle,
is ray-tested instead, ignoring the first two pixel diagonals so it can step off). `path`
re-checks every segment on the raster and repairs a failing end segment with a local grid
search, so its polyline can be a few cm longer than `length`; the grid fallback's lengths
are 8-connected grid lengths (up to ~8% long), its paths are shortcut. A passage open on
the raster but narrower than twice (radius + margin), i.e. 1-2 pixels wide, has no corner
vertices inside it (the grown corners merge across it); `visibility.passage_vertices` adds
vertices at its mouths and bends, so the graph goes through it instead of detouring (on the
true maps of generated restaurants 0-19 this cut the worst excess over an 8-connected grid
search from 3.59 m to 1.94 m). Remaining known excess: a query point hugging a shape (its
pixel within 1.5 pixels of a blocked one) that sees some far vertex but not the near one
along the shape's edge is routed via the far one (41% of the random pairs that still come
out > 6 cm longer than the grid search, 3.5% of all); mitred corners add the rest.
Lengths are symmetric: a pair is always evaluated in one canonical order.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable, Sequence

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from s3o_compile.world.maps import OccupancyMap
from s3o_compile.world.visibility import STEP_OFF, SegmentTest, VisibilityIndex, string_pull

_PAIR_BUDGET = 1 << 16  # queries x V x V elements per vectorised slice of the graph step


class Geodesic:
    """Shortest collision-free base-centre paths on one occupancy map (see module docstring)."""

    def __init__(self, occupancy: OccupancyMap) -> None:
        # Keep only what queries need (not the map object) so `geodesic`'s cache can be weak.
        self.frame = occupancy.frame
        self.blocked = occupancy.blocked
        self.boxes = occupancy.boxes
        self.robot_radius = occupancy.robot_radius
        self._index: VisibilityIndex | None = None
        self._grid: csr_matrix | None = None
        self._segments: SegmentTest | None = None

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
        direct = self.segment_free(a[idx], b[idx])
        out[idx[direct]] = np.hypot(*(b[idx[direct]] - a[idx[direct]]).T)
        idx = idx[~direct]
        if len(idx):
            out[idx], _, _ = self._via_graph(a[idx], b[idx])
            left = idx[np.isinf(out[idx])]
            if len(left):
                out[left] = self._grid_lengths(a[left], b[left])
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
        if self.segment_free(s[None], t[None])[0]:
            return np.stack([s, t])
        index = self.index
        cost, u, v = self._via_graph(s[None], t[None], self._seen_by_rays)
        if np.isinf(cost[0]):
            return self._grid_path(s, t)
        pts = np.concatenate([[s], index.vertices[index.chain(int(u[0]), int(v[0]))], [t]])
        pieces = [pts[:1]]
        for p, q in zip(pts[:-1], pts[1:]):
            # Only an end segment can fail (pixel-resolution visibility of s or t): repair
            # it with a local grid search rather than rerouting the whole path.
            fixed = self._grid_path(p, q) if not self.segment_free(p[None], q[None])[0] else None
            pieces.append(q[None] if fixed is None or not len(fixed) else fixed[1:])
        return np.concatenate(pieces)

    def _pixel(self, xy: np.ndarray) -> np.ndarray:
        """Flat pixel index of each point, -1 off the grid."""
        rows, cols = self.frame.to_pixel(xy)
        ok = self.frame.inside(rows, cols)
        return np.where(ok, rows * self.frame.cols + cols, -1)

    def _reachable(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Both ends free and in the same 8-connected free component."""
        labels = self.index.labels
        pa, pb = self._pixel(a), self._pixel(b)
        la = np.where(pa >= 0, labels[np.maximum(pa, 0)], 0)
        lb = np.where(pb >= 0, labels[np.maximum(pb, 0)], 0)
        return (la > 0) & (la == lb)

    def _via_graph(
        self, a: np.ndarray, b: np.ndarray, seen: Callable[[np.ndarray], np.ndarray] | None = None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Cheapest |a-u| + D[u,v] + |v-b| over u seen from a, v seen from b: (cost, u, v).

        `seen` (default: the pixel rasters, `_seen`) says which vertices each point sees.

        Batches repeat points (a population's legs share their ends), so visibility and the
        inner minimum E[b, u] = min_v D[u, v] + |v-b| are computed once per distinct point;
        the (distinct b, V, V) minimum runs in slices small enough to stay in cache."""
        verts, dist = self.index.vertices, self.index.dist
        nv, n = len(verts), len(a)
        if nv == 0:
            return np.full(n, math.inf), np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
        (ua, ia), (ub, ib) = _unique_rows(a), _unique_rows(b)
        seen = self._seen if seen is None else seen
        da = np.where(seen(ua), np.hypot(ua[:, None, 0] - verts[:, 0], ua[:, None, 1] - verts[:, 1]), math.inf)
        db = np.where(seen(ub), np.hypot(ub[:, None, 0] - verts[:, 0], ub[:, None, 1] - verts[:, 1]), math.inf)
        inner = np.empty((len(ub), nv))
        step = max(1, _PAIR_BUDGET // (nv * nv))
        for lo in range(0, len(ub), step):
            inner[lo : lo + step] = (dist[None] + db[lo : lo + step, None, :]).min(axis=2)  # [j, u]
        total = da[ia] + inner[ib]
        best_u = total.argmin(axis=1)
        rows = np.arange(n)
        best_v = (dist[best_u] + db[ib]).argmin(axis=1)  # the v that gave inner[ib, best_u]
        return total[rows, best_u], best_u, best_v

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

    def _seen(self, xy: np.ndarray) -> np.ndarray:
        """(N, V) vertices seen from each (reachable) point: its pixel's raster row, or, for
        the few points whose pixel sees none (hugging a shape, or in a pocket), exact rays
        that may ignore their first two pixel diagonals to step off the obstacle (read from
        the index for a point exactly at its pixel centre, cast here for any other)."""
        index = self.index
        pix = self._pixel(xy)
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

    def _grid_graph(self) -> csr_matrix:
        """8-connected graph over all pixels, edges between free neighbours (built once)."""
        if self._grid is None:
            rows, cols = self.frame.shape
            ids = np.arange(rows * cols).reshape(rows, cols)
            free = ~self.blocked
            res = self.frame.resolution
            src, dst, w = [], [], []
            for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
                r0, r1 = slice(0, rows - dr), slice(dr, rows)
                c0, c1 = (slice(0, cols - dc), slice(dc, cols)) if dc >= 0 else (slice(1, cols), slice(0, cols - 1))
                ok = free[r0, c0] & free[r1, c1]
                src.append(ids[r0, c0][ok])
                dst.append(ids[r1, c1][ok])
                w.append(np.full(int(ok.sum()), res * math.hypot(dr, dc)))
            self._grid = csr_matrix(
                (np.concatenate(w), (np.concatenate(src), np.concatenate(dst))), shape=(rows * cols,) * 2
            )
        return self._grid

    def _grid_lengths(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """8-connected grid lengths between the points' pixel centres, plus the end offsets."""
        pa, pb = self._pixel(a), self._pixel(b)
        sources, inverse = np.unique(pa, return_inverse=True)
        dist = dijkstra(self._grid_graph(), directed=False, indices=sources)
        centres = self.frame.centres().reshape(-1, 2)
        ends = np.hypot(*(a - centres[pa]).T) + np.hypot(*(b - centres[pb]).T)
        return dist[inverse, pb] + ends

    def _grid_path(self, s: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Grid Dijkstra path s -> t through pixel centres, shortcut greedily on the raster;
        the search stops beyond a few times the straight distance when that is enough."""
        ps, pt = int(self._pixel(s[None])[0]), int(self._pixel(t[None])[0])
        graph = self._grid_graph()
        dist, pred = dijkstra(
            graph,
            directed=False,
            indices=ps,
            return_predecessors=True,
            limit=3.0 * float(np.hypot(*(t - s))) + 4 * self.frame.resolution,
        )
        if not np.isfinite(dist[pt]):
            dist, pred = dijkstra(graph, directed=False, indices=ps, return_predecessors=True)
        if not np.isfinite(dist[pt]):
            return np.zeros((0, 2))
        chain = [pt]
        while chain[-1] != ps:
            chain.append(int(pred[chain[-1]]))
        centres = self.frame.centres().reshape(-1, 2)
        pts = np.concatenate([[s], centres[chain[::-1]], [t]])
        return pts[string_pull(self.segments, pts)]  # jump to the farthest waypoint in straight sight


def _unique_rows(xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of (N, 2) `xy` and, per row, the index of its distinct row."""
    keys = np.ascontiguousarray(xy, dtype=float).view(np.complex128).ravel()  # sorts by x, then y
    uniq, inverse = np.unique(keys, return_inverse=True)
    return np.stack([uniq.real, uniq.imag], axis=1), inverse.ravel()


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
