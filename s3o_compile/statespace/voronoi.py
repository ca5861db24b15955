"""Object-centric Voronoi cells (the paper's Section IV) as a raster label map.

A pixel belongs to the cell of object o when its centre is (1) a free base centre on the
**navigation** map in the component reachable from the robot's start (8-connected, the
same reachability as `geodesic`), (2) within robot.reach of o and (3) nearer to o than to
any other site (ties go to the earlier site). `labels` is the `Sym` function: site index,
or -1 where no cell is. Cells are geometric: feasibility does not shape them, it scores them.

Adjacency is the **shared border in the raster** (two cells touch where a pixel of one is a
4-neighbour of a pixel of the other), not the Delaunay edge of the object points used by
the authors' code. Merging cells means making their union one location, and only touching
cells make a union whose poses the robot can move between without leaving the location;
a Delaunay edge also links objects whose cells are separated by a table or that are more
than 2*reach apart (their cells cannot touch). A group of objects connected in this graph
therefore has a region connected through shared borders, as long as each cell is itself
connected (a table can split one object's cell in two; the paper's cells can be split too).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from s3o_compile.world.maps import GridFrame, OccupancyMap, nearest_free_pixel

_EIGHT = np.ones((3, 3), dtype=bool)


def reachable_free(occupancy: OccupancyMap, start: tuple[float, float]) -> np.ndarray:
    """Free pixels of `occupancy` in the 8-connected component of the start (or, when the
    start's own pixel is blocked by rasterisation, of the free pixel nearest to it)."""
    free = occupancy.free
    labels, count = ndimage.label(free, structure=_EIGHT)
    if count == 0:
        return np.zeros_like(free)
    r, c = nearest_free_pixel(occupancy.frame, free, start)
    return labels == labels[r, c]


@dataclass(frozen=True)
class Cells:
    """Voronoi cells of `sites` (object ids) on `frame`: label raster, pixels, adjacency."""

    frame: GridFrame
    sites: tuple[str, ...]
    labels: np.ndarray = field(repr=False)  # int16 (rows, cols), site index or -1
    pixels: tuple[np.ndarray, ...] = field(repr=False)  # sorted flat pixel indices per cell
    adjacency: np.ndarray = field(repr=False)  # bool (n, n), symmetric, False diagonal

    def neighbour_masks(self) -> tuple[int, ...]:
        """Adjacency as one bitmask of neighbours per site (for the candidate search)."""
        return tuple(sum(1 << int(j) for j in np.flatnonzero(row)) for row in self.adjacency)

    def area_m2(self, index: int) -> float:
        return float(len(self.pixels[index]) * self.frame.resolution**2)

    def sym(self, xy: np.ndarray) -> np.ndarray:
        """Site index of world points (..., 2); -1 outside every cell or off the grid."""
        return self.frame.sample(self.labels, xy, outside=-1)


def voronoi_labels(frame: GridFrame, positions: np.ndarray, reach: float, free: np.ndarray) -> np.ndarray:
    """int16 label raster: nearest site within `reach` on `free` pixels, -1 elsewhere."""
    positions = np.asarray(positions, dtype=float).reshape(-1, 2)
    centres = frame.centres()
    best = np.full(frame.shape, np.inf)
    labels = np.full(frame.shape, -1, dtype=np.int16)
    xs, ys = centres[0, :, 0], centres[:, 0, 1]  # x per column, y per row
    # a pixel within reach has |dx|, |dy| <= reach: each site's window, with a pixel of room for rounding
    margin = reach + frame.resolution
    for i, (x, y) in enumerate(positions):  # one vectorised pass per site (strict <: ties keep the earlier)
        cols, rows = np.flatnonzero(np.abs(xs - x) <= margin), np.flatnonzero(np.abs(ys - y) <= margin)
        if not len(cols) or not len(rows):
            continue
        win = (slice(rows[0], rows[-1] + 1), slice(cols[0], cols[-1] + 1))  # the same per-pixel arithmetic
        d2 = (centres[win][..., 0] - x) ** 2 + (centres[win][..., 1] - y) ** 2
        take = (d2 <= reach * reach) & (d2 < best[win]) & free[win]
        best[win][take] = d2[take]
        labels[win][take] = i
    return labels


def adjacency(labels: np.ndarray, n: int) -> np.ndarray:
    """Which cells share a border (4-neighbourhood) in the label raster."""
    adj = np.zeros((n, n), dtype=bool)
    for a, b in ((labels[:, :-1], labels[:, 1:]), (labels[:-1, :], labels[1:, :])):
        touch = (a != b) & (a >= 0) & (b >= 0)
        adj[a[touch], b[touch]] = True
    adj |= adj.T
    np.fill_diagonal(adj, False)
    return adj


def build_cells(
    frame: GridFrame, sites: tuple[str, ...], positions: np.ndarray, reach: float, free: np.ndarray
) -> Cells:
    labels = voronoi_labels(frame, positions, reach, free)
    flat = labels.ravel()
    order = np.argsort(flat, kind="stable")
    bounds = np.searchsorted(flat[order], np.arange(len(sites) + 1))
    pixels = tuple(np.sort(order[bounds[i] : bounds[i + 1]]) for i in range(len(sites)))
    labels.setflags(write=False)
    return Cells(frame, tuple(sites), labels, pixels, adjacency(labels, len(sites)))


def delaunay_adjacency(positions: np.ndarray) -> np.ndarray:
    """Sites joined by an edge of their Delaunay triangulation (the authors' merge rule).

    Unlike a shared cell border it links objects however far apart, which is what lets the
    S3O-Random ablation draw the unreasonable merges the paper describes. Fewer than three
    sites, or sites on one line, are joined in sequence along their principal axis.
    """
    from scipy.spatial import Delaunay, QhullError

    n = len(positions)
    adj = np.zeros((n, n), dtype=bool)
    try:
        if n < 3:
            raise QhullError("too few sites")
        for simplex in Delaunay(positions).simplices:
            for a in simplex:
                for b in simplex:
                    adj[a, b] = a != b
    except QhullError:
        centred = positions - positions.mean(axis=0)
        axis = np.linalg.svd(centred, full_matrices=False)[2][0] if n > 1 else np.zeros(2)
        order = np.argsort(centred @ axis, kind="stable")
        for a, b in zip(order[:-1], order[1:]):
            adj[a, b] = adj[b, a] = True
    return adj
