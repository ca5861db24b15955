"""The geometric feasibility model: what the overhead camera's scene says about a pick.

A base centre y succeeds for object o when (1) the base footprint at y is free on the
**true** map (the camera sees the unmapped chairs), (2) |y - o| <= robot.reach and (3) the
straight segment from y to o crosses no furniture that is taller than the arm's underside
(`s3o_compile.world.arm`: the boom rides just above the object's table top, so a 0.9 m chair
blocks a pick from a 0.75 m table but not from the 1.0 m bar; lower tables never block). Fea^m is the
expectation of that success mask under the Gaussian landing noise of a navigation action,
i.e. the mask blurred with sigma = params.nav_noise_sigma (zero outside the grid). The DART
executor applies the same three rules, so its Monte-Carlo estimate is comparable.

Everything is vectorised per object over a window of radius reach + 4 sigma around it: the
segment test is the object's "shadow" of each nearby obstacle (the convex hull of the
obstacle and its copy scaled away from the object, exact for convex footprints), tested
at pixel centres with shapely's vectorised predicates.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
import shapely
from shapely import affinity
from shapely.geometry import MultiPoint, Point, Polygon

from s3o_compile.robot.reachability import find_map
from s3o_compile.scene import Scene, Table
from s3o_compile.world.arm import ArmReach
from s3o_compile.world.geometry import nearest_on_shape
from s3o_compile.world.maps import GridFrame, true_map

_TRUNCATE = 4.0  # Gaussian kernel radius in sigmas (OpenCV's own choice for float images)


class GeometricFeasibility:
    """Fea^m from geometry alone (see module docstring); deterministic and fast."""

    name = "geometric"

    def heatmaps(self, scene: Scene, frame: GridFrame) -> np.ndarray:
        occupancy = true_map(scene, frame.resolution)
        if occupancy.frame != frame:
            raise ValueError("geometric feasibility needs the scene's own grid frame (GridFrame.for_scene)")
        heat = np.zeros((len(scene.objects),) + frame.shape, dtype=np.float32)
        for i, obj in enumerate(scene.objects):
            self._fill(heat[i], scene, frame, occupancy.blocked, obj.position)
        return heat

    def success_mask(self, scene: Scene, frame: GridFrame, position: tuple[float, float]) -> np.ndarray:
        """The noise-free success mask (rows, cols) of an object at `position` (for tests and
        comparisons with Monte-Carlo models)."""
        blocked = true_map(scene, frame.resolution).blocked
        out = np.zeros(frame.shape, dtype=np.float32)
        _paste(out, *self._window(scene, frame, blocked, position, pad=0))
        return out.astype(bool)

    def point_heatmap(self, scene: Scene, frame: GridFrame, position: tuple[float, float], table: str) -> np.ndarray:
        """Fea^m (rows, cols) of reaching the point `position` on the top of `table` (a place
        target): the same three rules and landing noise as a pick from there."""
        occupancy = true_map(scene, frame.resolution)
        out = np.zeros(frame.shape, dtype=np.float32)
        self._fill(out, scene, frame, occupancy.blocked, position, scene.table(table))
        return out

    def table_heatmap(self, scene: Scene, frame: GridFrame, table: str) -> np.ndarray:
        """Fea^m (rows, cols) of reaching the top of `table` at all (the drop-off): the base is
        free, the table's nearest edge point is within reach and the segment to it crosses no
        arm-blocking furniture; blurred with the same landing noise. The arm empties the bin
        over that nearest edge point, so any side of the table serves."""
        top = scene.table(table)
        occupancy = true_map(scene, frame.resolution)
        sigma_px = scene.params.nav_noise_sigma / frame.resolution
        pad = int(math.ceil(_TRUNCATE * sigma_px)) if sigma_px > 0 else 0
        arm = arm_reach(scene, top.height)
        reach = arm.r_max
        half = int(math.ceil((math.hypot(*top.size) / 2 + reach) / frame.resolution)) + 1 + pad
        pr, pc = frame.to_pixel(np.asarray(top.center))
        r0, c0 = int(pr) - half, int(pc) - half
        rows, cols = np.mgrid[r0 : r0 + 2 * half + 1, c0 : c0 + 2 * half + 1]
        xy = frame.to_world(rows, cols)
        inside = frame.inside(rows, cols)
        ok = np.zeros(rows.shape, dtype=bool)
        ok[inside] = ~occupancy.blocked[rows[inside], cols[inside]]
        near = nearest_on_shape(top, xy)  # the top's nearest edge point (a round top's on its circle)
        ok &= np.hypot(*(xy - near).transpose(2, 0, 1)) <= reach
        blockers = [b for b in (*scene.tables, *scene.obstacles) if b.id != top.id and arm.blocks(b.height)]
        for box in blockers:
            idx = np.flatnonzero(ok)
            if not idx.size:
                break
            a, b = xy.reshape(-1, 2)[idx], near.reshape(-1, 2)[idx]
            hit = shapely.intersects(box.footprint(), shapely.linestrings(np.stack([a, b], axis=1)))
            ok.ravel()[idx[hit]] = False
        mask: np.ndarray = ok.astype(np.float32)
        if pad:
            size = 2 * pad + 1
            mask = cv2.GaussianBlur(
                mask, (size, size), sigmaX=sigma_px, sigmaY=sigma_px, borderType=cv2.BORDER_CONSTANT
            )
        out = np.zeros(frame.shape, dtype=np.float32)
        _paste(out, np.clip(mask, 0.0, 1.0), r0, c0)
        return out

    def _fill(
        self,
        out: np.ndarray,
        scene: Scene,
        frame: GridFrame,
        blocked: np.ndarray,
        position: tuple[float, float],
        table: Table | None = None,
    ) -> None:
        sigma_px = scene.params.nav_noise_sigma / frame.resolution
        pad = int(math.ceil(_TRUNCATE * sigma_px)) if sigma_px > 0 else 0
        mask, r0, c0 = self._window(scene, frame, blocked, position, pad, table)
        if pad:
            size = 2 * pad + 1
            mask = cv2.GaussianBlur(
                mask, (size, size), sigmaX=sigma_px, sigmaY=sigma_px, borderType=cv2.BORDER_CONSTANT
            )
        _paste(out, np.clip(mask, 0.0, 1.0), r0, c0)

    @staticmethod
    def _window(
        scene: Scene,
        frame: GridFrame,
        blocked: np.ndarray,
        position: tuple[float, float],
        pad: int,
        table: Table | None = None,
    ) -> tuple[np.ndarray, int, int]:
        """Success mask (float32) on a square window around the object, its top-left pixel."""
        own = _table_under(scene, position) if table is None else table
        arm = arm_reach(scene, own.height)
        reach = arm.r_max
        half = int(math.ceil(reach / frame.resolution)) + 1 + pad
        pr, pc = frame.to_pixel(np.asarray(position))
        r0, c0 = int(pr) - half, int(pc) - half
        rows, cols = np.mgrid[r0 : r0 + 2 * half + 1, c0 : c0 + 2 * half + 1]
        xy = frame.to_world(rows, cols)
        inside = frame.inside(rows, cols)
        free = np.zeros(rows.shape, dtype=bool)
        free[inside] = ~blocked[rows[inside], cols[inside]]
        ok = free & arm.reaches(np.hypot(xy[..., 0] - position[0], xy[..., 1] - position[1]))
        for shadow in _shadows(scene, position, arm, own):
            if not ok.any():
                break
            idx = np.flatnonzero(ok)
            hit = shapely.intersects_xy(shadow, xy[..., 0].ravel()[idx], xy[..., 1].ravel()[idx])
            ok.ravel()[idx[hit]] = False
        if arm.weight is not None:  # a calibrated map: the share of grasps that succeed at that distance
            d = np.hypot(xy[..., 0] - position[0], xy[..., 1] - position[1])
            return (ok * arm.weight(d)).astype(np.float32), r0, c0
        return ok.astype(np.float32), r0, c0


def arm_reach(scene: Scene, table_height: float) -> ArmReach:
    """The arm's rule at a table height: the built-in boom's reach disc and clearance, or for
    a URDF robot (`robot.model`) its reach envelope's ring r_min..r_max at that height with
    the grasp height as the arm's underside (a top-down hand comes from above the object, a
    side grasp at its height: furniture taller than that, crossed by the approach, blocks)."""
    description = scene.robot.description
    if description is None:
        return ArmReach.builtin(scene.robot.reach, table_height)
    calibrated = find_map(description, table_height)  # `s3o robot calibrate`'s map, where one exists
    if calibrated is not None:  # read at the bearing the executor turns the object to (its envelope's)
        profile = calibrated.along(description.envelope(table_height).bearing_for)
        if profile.empty:
            return ArmReach(1.0, 0.0, calibrated.grasp_height)
        return ArmReach(profile.r_min, profile.r_max, calibrated.grasp_height, profile)
    envelope = description.envelope(table_height)
    if envelope.empty:  # nothing on a table of this height is reachable
        return ArmReach(1.0, 0.0, envelope.grasp_height)
    return ArmReach(envelope.r_min, envelope.r_max, envelope.grasp_height)


def _shadows(scene: Scene, position: tuple[float, float], arm: ArmReach, own: Table) -> list[Polygon]:
    """For every arm-blocking box within reach: the points p whose segment p -> object meets it
    (`own`: the table the point stands on)."""
    origin = Point(position)
    reach = arm.r_max
    blockers = [box for box in (*scene.tables, *scene.obstacles) if box.id != own.id and arm.blocks(box.height)]
    out = []
    for obstacle in blockers:
        footprint = obstacle.footprint()
        d = footprint.distance(origin)
        if d > reach:
            continue
        if d <= 1e-9:  # the object stands inside the obstacle: nothing can reach it
            out.append(origin.buffer(2 * reach + 1.0))
            continue
        far = affinity.scale(footprint, (reach + 1.0) / d * 2, (reach + 1.0) / d * 2, origin=origin)
        out.append(MultiPoint(list(footprint.exterior.coords) + list(far.exterior.coords)).convex_hull)
    return out


def _table_under(scene: Scene, position: tuple[float, float]) -> Table:
    """The table whose top holds `position` (the object's table)."""
    for obj in scene.objects:
        if obj.position == tuple(position):
            return scene.table(obj.table)
    point = Point(position)
    return next(t for t in scene.tables if t.footprint().covers(point))


def _paste(out: np.ndarray, window: np.ndarray, r0: int, c0: int) -> None:
    """Copy the in-grid part of a window whose top-left pixel is (r0, c0) into `out`."""
    rows, cols = out.shape
    h, w = window.shape
    ra, ca = max(r0, 0), max(c0, 0)
    rb, cb = min(r0 + h, rows), min(c0 + w, cols)
    if ra < rb and ca < cb:
        out[ra:rb, ca:cb] = np.maximum(out[ra:rb, ca:cb], window[ra - r0 : rb - r0, ca - c0 : cb - c0])
