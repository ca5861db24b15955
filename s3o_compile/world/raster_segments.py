"""The raster segment test of the visibility index (`visibility`): is a straight segment of the
base centre free on an occupancy raster, and where is it first blocked.

`segments_free` is the reference (samples every half pixel, endpoints included);
`SegmentTest` gives the same answers bit for bit, faster, by sphere tracing on a distance
transform; `string_pull` shortcuts a polyline with it.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from s3o_compile.world.maps import GridFrame

_CHUNK = 1 << 16  # samples per vectorised slice of the segment test (bounds memory)
_SAFETY = 1e-6  # pixels of clearance given up for the float error of sample positions
_TRACE_MIN = 2.0  # pixels: below this clearance a segment advances by exact samples
_WINDOW = 16  # exact samples per round near an obstacle (8 pixels of segment)
_ROUNDS = 16  # rounds before the segments still running get one exact pass
_EXACT_BELOW = 2048  # remaining samples below which one exact pass beats more rounds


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


def string_pull(segments: SegmentTest, pts: np.ndarray) -> list[int]:
    """Indices of the polyline `pts` kept by greedy shortcutting: from each kept point to the
    farthest later point in straight sight on the raster (both ends always kept)."""
    keep, i = [0], 0
    while i < len(pts) - 1:
        ok = segments(np.repeat(pts[i][None], len(pts) - i - 1, 0), pts[i + 1 :])
        i = i + 1 + int(np.flatnonzero(ok)[-1]) if ok.any() else i + 1
        keep.append(i)
    return keep
