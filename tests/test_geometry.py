"""The oriented-box helper and the snap-to-free function, against independent computations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely import affinity
from shapely.geometry import Polygon, box

from s3o_compile.world.geometry import box_corners, box_polygon, box_polygons, rotation_matrix, to_local, to_world
from s3o_compile.world.maps import GridFrame, nearest_free_pixel, snap_to_free

BOXES = [((3.0, 2.5), (1.6, 0.8), 0.0), ((1.2, -0.7), (0.45, 0.45), 0.4), ((-2.0, 4.0), (2.0, 0.5), -2.9)]


@pytest.mark.parametrize(("center", "size", "yaw"), BOXES)
def test_box_polygon_is_shapelys_rotated_box(center, size, yaw):
    (x, y), (w, d) = center, size
    want = affinity.rotate(box(x - w / 2, y - d / 2, x + w / 2, y + d / 2), yaw, origin=(x, y), use_radians=True)
    got = box_polygon(center, size, yaw)
    assert got.symmetric_difference(want).area < 1e-12
    assert got.area == pytest.approx(w * d)
    assert Polygon(box_corners(center, size, yaw)).exterior.is_ccw  # counter-clockwise, as documented


def test_vectorised_polygons_match_one_by_one():
    rng = np.random.default_rng(3)
    centers, sizes, yaws = rng.uniform(-5, 5, (50, 2)), rng.uniform(0.1, 2, (50, 2)), rng.uniform(-4, 4, 50)
    many = box_polygons(centers, sizes, yaws)
    assert len(many) == 50 and box_polygons([], [], []) == []
    for poly, c, s, y in zip(many, centers, sizes, yaws):
        assert np.allclose(
            np.asarray(poly.exterior.coords), np.asarray(box_polygon(c, s, y).exterior.coords), atol=1e-12
        )


@pytest.mark.parametrize(("center", "size", "yaw"), BOXES)
def test_local_and_world_frames_are_inverse(center, size, yaw):
    rng = np.random.default_rng(4)
    for u, v in rng.uniform(-3, 3, (20, 2)):
        x, y = to_world(center, yaw, u, v)
        assert np.allclose(rotation_matrix(yaw) @ [u, v] + np.asarray(center), [x, y])
        assert np.allclose(to_local(center, yaw, x, y), (u, v))
    xs, ys = rng.uniform(-5, 5, (2, 7, 3))  # vectorised over arrays, as the map rasteriser uses it
    us, vs = to_local(center, yaw, xs, ys)
    assert us.shape == (7, 3)
    assert np.allclose(np.hypot(us, vs), np.hypot(xs - center[0], ys - center[1]))
    assert math.isclose(to_local(center, yaw, *to_world(center, yaw, size[0] / 2, 0.0))[0], size[0] / 2)


FRAME = GridFrame(0.0, 0.0, 0.5, 8, 10)  # 10 x 8 pixels of 0.5 m: x in [0, 5], y in [0, 4]


def _brute_nearest(free: np.ndarray, r: int, c: int) -> float:
    rows, cols = np.nonzero(free)
    return float(np.min(np.hypot(rows - r, cols - c)))


def test_snap_keeps_a_free_point_and_moves_a_blocked_one_to_the_nearest_free_pixel():
    rng = np.random.default_rng(7)
    for _ in range(30):
        free = rng.random(FRAME.shape) < 0.3
        free[0, 0] = True
        xy = rng.uniform([0, 0], [5, 4])
        r, c = (int(v) for v in FRAME.to_pixel(xy))
        got = snap_to_free(FRAME, free, xy)
        if free[r, c]:
            assert got == (float(xy[0]), float(xy[1]))
            continue
        gr, gc = (int(v) for v in FRAME.to_pixel(np.asarray(got)))
        assert free[gr, gc]
        assert np.allclose(FRAME.to_world(gr, gc), got)  # a pixel centre
        assert math.hypot(gr - r, gc - c) == pytest.approx(_brute_nearest(free, r, c))
        assert nearest_free_pixel(FRAME, free, xy) == (gr, gc)


def test_snap_clamps_points_off_the_grid_and_leaves_them_when_nothing_is_free():
    free = np.zeros(FRAME.shape, dtype=bool)
    assert snap_to_free(FRAME, free, (1.3, 1.1)) == (1.3, 1.1)
    free[7, 9] = True  # the bottom-right pixel: centre (4.75, 0.25)
    assert snap_to_free(FRAME, free, (9.0, -3.0)) == (4.75, 0.25)
    assert nearest_free_pixel(FRAME, free, (9.0, -3.0)) == (7, 9)
    free[:] = True
    assert nearest_free_pixel(FRAME, free, (-1.0, 2.2)) == (3, 0)  # clamped into column 0


def test_a_start_on_a_blocked_pixel_is_snapped_alike_by_compiler_and_grounding():
    """x = 0.3 is the closest a 0.3 m base may stand to the wall, but its pixel's centre is
    0.275 m from it: rasterisation blocks the start's own pixel, which has two free
    neighbours equally near the start (the compiler and the grounding used to pick different ones)."""
    from s3o_compile.compiler import symbolic_tasks
    from s3o_compile.statespace import optimise
    from s3o_compile.world.geodesic import geodesic
    from s3o_compile.world.maps import navigation_map
    from s3o_ground.context import GroundingContext
    from tests.helpers import room

    scene = room([(4.0, 3.0)], start=(0.3, 1.0, 0.0))
    nav = navigation_map(scene)
    own = nav.frame.to_pixel(np.array([0.3, 1.0]))
    assert nav.blocked[own]
    spaces = optimise(scene, mode="voronoi", feasibility="geometric")
    ctx = GroundingContext.from_spaces(spaces)
    assert ctx.start == snap_to_free(nav.frame, spaces.free, (0.3, 1.0)) == (0.325, 0.9749999999999996)
    (task,) = symbolic_tasks(spaces)
    length = geodesic(nav).length(ctx.start, task.representatives[1])
    speed, gamma = scene.robot.speed, scene.params.gamma
    assert task.travel[0][1] == int(round(10 * (length / speed + gamma)))  # travel measured from ctx.start
