"""Step 4 of a `geodesic.Geodesic` query: the 8-connected grid Dijkstra on the free raster,
the fallback when no route through the visibility graph is found, and the local repair of
a path segment (see the `geodesic` module docstring).

`GridFallback` is a base class of `Geodesic` (it reads the map and the segment test of the
geodesic); it lives apart because it is the one part that searches pixels, not vertices.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from s3o_compile.world.maps import GridFrame
from s3o_compile.world.raster_segments import string_pull

if TYPE_CHECKING:
    from s3o_compile.world.raster_segments import SegmentTest


class GridFallback:
    """Grid lengths and grid paths between pixel centres (a base of `Geodesic`)."""

    frame: GridFrame
    blocked: np.ndarray
    _grid: csr_matrix | None

    if TYPE_CHECKING:  # provided by `Geodesic`

        @property
        def segments(self) -> SegmentTest: ...

        def _pixel(self, xy: np.ndarray) -> np.ndarray: ...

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
