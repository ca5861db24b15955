"""Occupancy rasters agree with shapely geometry pixel for pixel."""

from __future__ import annotations

import numpy as np
import shapely

from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.world.maps import GridFrame, navigation_map, true_map


def test_rasters_match_shapely_at_pixel_centres():
    scene = generate_restaurant(11)
    nav, true = navigation_map(scene), true_map(scene)
    frame = nav.frame
    centres = frame.centres().reshape(-1, 2)
    tables = shapely.union_all([t.footprint() for t in scene.tables])
    everything = shapely.union_all([b.footprint() for b in (*scene.tables, *scene.obstacles)])
    in_tables = shapely.intersects_xy(tables, centres[:, 0], centres[:, 1]).reshape(frame.shape)
    assert np.array_equal(nav.occupied, in_tables)
    in_all = shapely.intersects_xy(everything, centres[:, 0], centres[:, 1]).reshape(frame.shape)
    assert np.array_equal(true.occupied, in_all)
    # blocked = within the robot radius of a box, or of a wall
    r = scene.robot.radius
    dist = shapely.distance(everything, shapely.points(centres)).reshape(frame.shape)
    ws = scene.workspace
    wall = np.minimum.reduce(
        [centres[:, 0] - ws.min[0], ws.max[0] - centres[:, 0], centres[:, 1] - ws.min[1], ws.max[1] - centres[:, 1]]
    ).reshape(frame.shape)
    expected = (dist <= r) | (wall < r)
    near_boundary = np.abs(dist - r) < 1e-9
    assert np.array_equal(true.blocked[~near_boundary], expected[~near_boundary])
    assert not (nav.blocked & ~true.blocked).any()  # the true map only adds obstacles


def test_pixel_transform_round_trip_and_orientation():
    scene = generate_restaurant(2)
    frame = GridFrame.for_scene(scene, 0.05)
    assert frame.shape == (200, 200)
    rows, cols = frame.to_pixel(np.array([[0.01, 9.99], [9.99, 0.01]]))
    assert rows.tolist() == [0, 199] and cols.tolist() == [0, 199]  # row 0 is the top (max y)
    r, c = np.array([3, 150]), np.array([7, 42])
    back = frame.to_pixel(frame.to_world(r, c))
    assert back[0].tolist() == r.tolist() and back[1].tolist() == c.tolist()


def test_free_space_query_and_sensed_obstacles():
    scene = generate_restaurant(4)
    nav = navigation_map(scene)
    chair = scene.unmapped_obstacles[0]
    assert nav.is_free(np.array([chair.center]))[0]  # the robot's map does not know the chair
    sensed = nav.with_boxes(scene, [chair])
    assert not sensed.is_free(np.array([chair.center]))[0]
    assert not nav.is_free(np.array([[-1.0, -1.0]]))[0]  # off the grid is never free
