"""Step 4 of a `geodesic.Geodesic` query: the 8-connected grid Dijkstra on the free raster,
the fallback when no route through the visibility graph is found, and the local repair of
a path segment (see the `geodesic` module docstring).

`GridSearch` is composed by `Geodesic` and given the raster it searches; it lives apart
because it is the one part that searches pixels, not vertices.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from s3o_compile.world.maps import GridFrame
from s3o_compile.world.raster_segments import SegmentTest, string_pull


class GridSearch:
    """Grid lengths and grid paths between pixel centres of one raster (its graph built once)."""

    def __init__(self, frame: GridFrame, blocked: np.ndarray) -> None:
        self.frame = frame
        self.blocked = blocked
        self._graph: csr_matrix | None = None

    def graph(self) -> csr_matrix:
        """8-connected graph over all pixels, edges between free neighbours (built once)."""
        if self._graph is None:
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
            self._graph = csr_matrix(
                (np.concatenate(w), (np.concatenate(src), np.concatenate(dst))), shape=(rows * cols,) * 2
            )
        return self._graph

    def lengths(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """8-connected grid lengths between the points' pixel centres, plus the end offsets."""
        pa, pb = self.frame.flat_pixels(a), self.frame.flat_pixels(b)
        sources, inverse = np.unique(pa, return_inverse=True)
        dist = dijkstra(self.graph(), directed=False, indices=sources)
        centres = self.frame.centres().reshape(-1, 2)
        ends = np.hypot(*(a - centres[pa]).T) + np.hypot(*(b - centres[pb]).T)
        return dist[inverse, pb] + ends

    def path(self, s: np.ndarray, t: np.ndarray, segments: SegmentTest) -> np.ndarray:
        """Grid Dijkstra path s -> t through pixel centres, shortcut greedily by `segments` (the
        raster's segment test); the search stops beyond a few times the straight distance when
        that is enough."""
        ps, pt = int(self.frame.flat_pixels(s[None])[0]), int(self.frame.flat_pixels(t[None])[0])
        graph = self.graph()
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
        return pts[string_pull(segments, pts)]  # jump to the farthest waypoint in straight sight
