"""Geodesic path lengths and paths of the robot's base centre on an occupancy map.

Design: a visibility graph (`visibility.VisibilityIndex`, built lazily once per map). A query
(s, t) is answered as

1. unreachable (`math.inf`, empty path) when s or t is blocked, off the grid, or in another
   8-connected component of the free raster than the other: exact, never an exception;
2. |s - t| when the segment is free on the raster (sampled every half pixel;
   `visibility.SegmentTest`, which also says where a blocked segment is first blocked);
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
corner vertices inside it; `visibility.passage_vertices` adds vertices at its mouths and
bends. The grid fallback's lengths are 8-connected grid lengths (up to ~8 % long), its paths
are shortcut. Lengths are symmetric: a pair is always evaluated in one canonical order.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from s3o_compile.world.maps import OccupancyMap
from s3o_compile.world.visibility import STEP_OFF, SegmentTest, VisibilityIndex, string_pull

_PAIR_BUDGET = 1 << 16  # queries x V x V elements per vectorised slice of the graph step
_ESCAPE_LEVELS = (2.0, 3.0)  # clearances (pixels, centre to nearest blocked centre) of a point's escapes
_ESCAPE_WINDOW = 3  # pixels around a point searched for its escape
_ESCAPE_TRIES = 4  # nearest candidates ray-tested per point


@dataclass(frozen=True)
class _Route:
    """Routes of a batch: cost, vertices u, v (-1: none) and the escapes used (NaN: none)."""

    cost: np.ndarray
    u: np.ndarray
    v: np.ndarray
    ea: np.ndarray
    eb: np.ndarray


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
        self._clearance: np.ndarray | None = None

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
        hit = self.segments.first_hit(a[idx], b[idx])
        direct = np.isnan(hit)
        out[idx[direct]] = np.hypot(*(b[idx[direct]] - a[idx[direct]]).T)
        idx, hit = idx[~direct], hit[~direct]
        if len(idx):
            out[idx] = self._route(a[idx], b[idx], hit, self._seen).cost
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
        hit = self.segments.first_hit(s[None], t[None])
        if np.isnan(hit[0]):
            return np.stack([s, t])
        route = self._route(s[None], t[None], hit, self._seen_by_rays)
        if np.isinf(route.cost[0]):
            return self._grid_path(s, t)
        index = self.index
        middle = index.vertices[index.chain(int(route.u[0]), int(route.v[0]))] if route.u[0] >= 0 else np.zeros((0, 2))
        lead = [route.ea[:1]] if not np.isnan(route.ea[0, 0]) else []
        tail = [route.eb[:1]] if not np.isnan(route.eb[0, 0]) else []
        pts = np.concatenate([s[None], *lead, middle, *tail, t[None]])
        pieces = [pts[:1]]
        for p, q, ok in zip(pts[:-1], pts[1:], self.segment_free(pts[:-1], pts[1:])):
            # Only an end segment can fail (pixel-resolution visibility of s or t): repair
            # it with a local grid search rather than rerouting the whole path.
            fixed = None if ok else self._grid_path(p, q)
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

    def _escapes(self, xy: np.ndarray) -> np.ndarray:
        """(N, L, 2) escapes of each point hugging a shape (NaN where none, see the module
        docstring): per clearance level of `_ESCAPE_LEVELS`, the nearest pixel centre within
        `_ESCAPE_WINDOW` pixels of at least that clearance which the point sees on the raster."""
        levels = np.asarray(_ESCAPE_LEVELS)
        out = np.full((len(xy), len(levels), 2), np.nan)
        if self._clearance is None:
            self._clearance = ndimage.distance_transform_edt(~self.blocked)
        frame, w = self.frame, _ESCAPE_WINDOW
        rows, cols = frame.to_pixel(xy)
        rows, cols = np.clip(rows, 0, frame.rows - 1), np.clip(cols, 0, frame.cols - 1)
        near = np.flatnonzero(self._clearance[rows, cols] < levels.max())
        if not len(near):
            return out
        dr, dc = (g.ravel() for g in np.mgrid[-w : w + 1, -w : w + 1])
        r, c = rows[near, None] + dr, cols[near, None] + dc
        inside = frame.inside(r, c)
        r, c = np.clip(r, 0, frame.rows - 1), np.clip(c, 0, frame.cols - 1)
        centres = frame.to_world(r, c)
        gap = np.hypot(*(centres - xy[near, None]).transpose(2, 0, 1))
        gap[~inside] = math.inf
        cut = np.where(self._clearance[r, c][:, None] >= levels[:, None], gap[:, None], math.inf)  # (near, L, w*w)
        order = np.argsort(cut, axis=2, kind="stable")[..., :_ESCAPE_TRIES]
        # The nearest candidate is almost always in sight: test it first, the others in one go.
        done = np.zeros(cut.shape[:2], dtype=bool)
        for tries in (slice(0, 1), slice(1, _ESCAPE_TRIES)):
            picks = order[..., tries]
            ok = np.isfinite(np.take_along_axis(cut, picks, axis=2)) & ~done[..., None]
            i, k, j = np.nonzero(ok)
            if not len(i):
                break
            cand = centres[i, picks[i, k, j]]
            free = np.zeros(ok.shape, dtype=bool)
            free[i, k, j] = self.segment_free(xy[near[i]], cand)
            has = free.any(axis=2)
            i, k = np.nonzero(has)
            first = free[i, k].argmax(axis=1)
            out[near[i], k] = centres[i, picks[i, k, first]]
            done |= has
        return out

    def _end_costs(
        self, xy: np.ndarray, esc: np.ndarray, seen: Callable[[np.ndarray], np.ndarray]
    ) -> tuple[np.ndarray, np.ndarray]:
        """(N, V) cost from each point to each vertex (inf if unseen), directly or through
        one of its escapes `esc` (N, L, 2), and (N, V) which escape (-1: none)."""
        verts = self.index.vertices
        rows, level = np.nonzero(~np.isnan(esc[..., 0]))
        pts = np.concatenate([xy, esc[rows, level]])
        d = np.where(seen(pts), np.hypot(pts[:, None, 0] - verts[:, 0], pts[:, None, 1] - verts[:, 1]), math.inf)
        cost, via = d[: len(xy)].copy(), np.full((len(xy), len(verts)), -1)
        alt = d[len(xy) :] + np.hypot(*(esc[rows, level] - xy[rows]).T)[:, None]
        for k in range(esc.shape[1]):  # rows are distinct within a level
            at = np.flatnonzero(level == k)
            better = alt[at] < cost[rows[at]]
            cost[rows[at]] = np.where(better, alt[at], cost[rows[at]])
            via[rows[at]] = np.where(better, k, via[rows[at]])
        return cost, via

    def _route(self, a: np.ndarray, b: np.ndarray, hit: np.ndarray, seen: Callable[[np.ndarray], np.ndarray]) -> _Route:
        """The cheapest route a -> b other than the straight segment, whose first blocked
        sample is at `hit` (0 at a, 1 at b): through the vertex graph (`_via_graph`), or
        straight between an end or one of its escapes and the other's."""
        (ua, ia), (ub, ib) = _unique_rows(a), _unique_rows(b)
        esc_ua, esc_ub = np.split(self._escapes(np.concatenate([ua, ub])), [len(ua)])
        cost, u, v, ea, eb = self._via_graph((ua, ia), (ub, ib), seen, esc_ua, esc_ub)
        esc_a, esc_b = esc_ua[ia], esc_ub[ib]
        nan = np.full((len(a), 1, 2), np.nan)
        opt_a, opt_b = np.concatenate([nan, esc_a], axis=1), np.concatenate([nan, esc_b], axis=1)
        opt_a[:, 0], opt_b[:, 0] = a, b
        near = np.flatnonzero(~np.isnan(esc_a[:, :, 0]).all(axis=1) | ~np.isnan(esc_b[:, :, 0]).all(axis=1))
        # An escape moves an end by a few pixels: it cannot clear a segment blocked in its
        # middle. Blocked first beyond that reach of a: the rest lies within reach of b, or not.
        span = b[near] - a[near]
        cut = (_ESCAPE_WINDOW + 1.5) * self.frame.resolution / np.maximum(np.hypot(*span.T), 1e-12)
        keep = (hit[near] <= cut) | (hit[near] >= 1.0 - cut)
        test = np.flatnonzero((hit[near] <= cut) & (cut < 0.5))
        lo, hi = cut[test, None] * span[test], (1.0 - cut[test, None]) * span[test]
        keep[test] = self.segment_free(a[near[test]] + lo, a[near[test]] + hi)
        near = near[keep]
        if not len(near):
            return _Route(cost, u, v, ea, eb)
        a, b, opt_a, opt_b = a[near], b[near], opt_a[near], opt_b[near]
        combos = [(i, j) for i in range(opt_a.shape[1]) for j in range(opt_b.shape[1]) if i or j]
        pi, pj = np.array([i for i, _ in combos]), np.array([j for _, j in combos])
        p, q = opt_a[:, pi], opt_b[:, pj]  # (N, combos, 2)
        c = np.hypot(*(q - p).transpose(2, 0, 1)) + np.hypot(*(p - a[:, None]).transpose(2, 0, 1))
        c += np.hypot(*(q - b[:, None]).transpose(2, 0, 1))
        n, k = np.nonzero(c < cost[near, None])  # NaN (no escape) compares False
        if len(n):
            free = np.zeros(c.shape, dtype=bool)
            free[n, k] = self.segment_free(p[n, k], q[n, k])
            c = np.where(free, c, math.inf)
            best = c.argmin(axis=1)
            at = np.flatnonzero(c[np.arange(len(near)), best] < cost[near])
            k, rows = best[at], near[at]
            cost[rows], u[rows], v[rows] = c[at, k], -1, -1
            ea[rows] = np.where(pi[k, None] > 0, p[at, k], np.nan)
            eb[rows] = np.where(pj[k, None] > 0, q[at, k], np.nan)
        return _Route(cost, u, v, ea, eb)

    def _via_graph(
        self,
        a: tuple[np.ndarray, np.ndarray],
        b: tuple[np.ndarray, np.ndarray],
        seen: Callable[[np.ndarray], np.ndarray],
        esc_a: np.ndarray,
        esc_b: np.ndarray,
    ) -> tuple[np.ndarray, ...]:
        """Cheapest c(a,u) + D[u,v] + c(v,b) over vertices u, v, with c the `_end_costs`
        (`seen` says which vertices a point sees): (cost, u, v, escape of a, escape of b),
        an escape NaN where the route does not use one. `a` and `b` are (distinct rows,
        inverse) pairs (`_unique_rows`), `esc_a`, `esc_b` the distinct rows' escapes.

        Batches repeat points (a population's legs share their ends), so visibility and the
        inner minimum E[b, u] = min_v D[u, v] + c(v, b) are computed once per distinct point;
        the (distinct b, V, V) minimum runs in slices small enough to stay in cache."""
        (ua, ia), (ub, ib) = a, b
        dist = self.index.dist
        nv, n = len(dist), len(ia)
        nan = np.full((n, 2), np.nan)
        if nv == 0:
            return np.full(n, math.inf), np.full(n, -1), np.full(n, -1), nan, nan.copy()
        both = self._end_costs(np.concatenate([ua, ub]), np.concatenate([esc_a, esc_b]), seen)
        (da, db), (via_a, via_b) = (np.split(x, [len(ua)]) for x in both)
        inner = np.empty((len(ub), nv))
        step = max(1, _PAIR_BUDGET // (nv * nv))
        for lo in range(0, len(ub), step):
            inner[lo : lo + step] = (dist[None] + db[lo : lo + step, None, :]).min(axis=2)  # [j, u]
        total = da[ia] + inner[ib]
        best_u = total.argmin(axis=1)
        rows = np.arange(n)
        best_v = (dist[best_u] + db[ib]).argmin(axis=1)  # the v that gave inner[ib, best_u]
        ka, kb = via_a[ia, best_u], via_b[ib, best_v]
        ea = np.where(ka[:, None] >= 0, esc_a[ia, np.maximum(ka, 0)], np.nan)
        eb = np.where(kb[:, None] >= 0, esc_b[ib, np.maximum(kb, 0)], np.nan)
        return total[rows, best_u], best_u, best_v, ea, eb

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
