"""Overhead image, navigation-map picture, PNG writer and crops: alignment with the maps."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import shapely
from shapely.geometry import Point

from s3o_compile.errors import InputError
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.world import overhead as ov
from s3o_compile.world.maps import GridFrame, navigation_map, rasterise_boxes, true_map


@pytest.fixture(scope="module")
def scene() -> Scene:
    return generate_restaurant(3)


def _colour_mask(image: np.ndarray, colours) -> np.ndarray:
    return np.any([np.all(image == np.array(c, np.uint8), axis=-1) for c in colours], axis=0)


def _near_objects(frame: GridFrame, scene: Scene, radius: float) -> np.ndarray:
    centres = frame.centres()
    near = np.zeros(frame.shape, bool)
    for obj in scene.objects:
        near |= np.hypot(centres[..., 0] - obj.position[0], centres[..., 1] - obj.position[1]) <= radius
    return near


@pytest.mark.parametrize("resolution", [0.05, 0.02])
def test_tables_and_chairs_are_where_the_maps_have_them(scene: Scene, resolution: float) -> None:
    image = ov.render_overhead(scene, resolution=resolution)
    frame = GridFrame.for_scene(scene, resolution)
    assert image.shape == frame.shape + (3,) and image.dtype == np.uint8
    tables = navigation_map(scene, resolution).occupied  # generated scenes map no obstacle
    everything = true_map(scene, resolution).occupied
    heights = {t.height for t in scene.tables}
    wood = _colour_mask(
        image, [ov.table_colour(h) for h in heights] + [ov.shade(ov.table_colour(h), 0.75) for h in heights]
    )
    chair = _colour_mask(image, [ov.CHAIR, ov.CHAIR_OUTLINE])
    discs = _near_objects(frame, scene, ov.OBJECT_RADIUS + 2.5 * resolution)
    assert wood.any() and chair.any()
    assert not (wood & ~tables).any()  # a table pixel of the image is a table pixel of the map
    assert not (tables & ~discs & ~wood).any()  # and the other way round, dishes aside
    assert not (chair & ~(everything & ~tables)).any()
    assert not ((everything & ~tables) & ~chair & ~discs).any()


def test_objects_are_white_discs_at_their_pixel(scene: Scene) -> None:
    image = ov.render_overhead(scene)
    frame = GridFrame.for_scene(scene)
    rows, cols = frame.to_pixel(np.array([o.position for o in scene.objects]))
    assert (image[rows, cols] == ov.OBJECT).all()
    white = np.all(image == ov.OBJECT, axis=-1)
    assert not (white & ~_near_objects(frame, scene, ov.OBJECT_RADIUS + frame.resolution)).any()
    dark = np.all(image == ov.OBJECT_OUTLINE, axis=-1)
    assert dark.sum() >= len(scene.objects) * 4  # each disc has an outline


def test_walls_floor_and_robot(scene: Scene) -> None:
    image = ov.render_overhead(scene)
    for edge in (image[0], image[-1], image[:, 0], image[:, -1]):
        assert (edge == ov.WALL).all()
    r, c = GridFrame.for_scene(scene).to_pixel(np.array([5.0, 5.0]))
    floor = np.all(image == ov.FLOOR, axis=-1)
    assert floor.mean() > 0.6
    with_robot = ov.render_overhead(scene, draw_robot=True)
    changed = np.any(with_robot != image, axis=-1)
    assert changed.any()
    frame = GridFrame.for_scene(scene)
    rows, cols = np.nonzero(changed)
    dist = np.hypot(*(frame.to_world(rows, cols) - np.array(scene.robot.start[:2])).T)
    assert dist.max() <= scene.robot.radius + 2 * frame.resolution


def test_rendering_is_deterministic(scene: Scene, tmp_path) -> None:
    a, b = ov.render_overhead(scene), ov.render_overhead(scene)
    assert np.array_equal(a, b)
    ov.write_png(tmp_path / "a.png", a)
    ov.write_png(tmp_path / "b.png", b)
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


def test_png_is_rgb_on_disk(tmp_path) -> None:
    rgb = np.zeros((4, 5, 3), np.uint8)
    rgb[..., 0] = 200  # red
    ov.write_png(tmp_path / "red.png", rgb)
    bgr = cv2.imread(str(tmp_path / "red.png"))
    assert bgr.shape == (4, 5, 3) and (bgr[..., 2] == 200).all() and (bgr[..., :2] == 0).all()
    with pytest.raises(InputError):
        ov.write_png(tmp_path / "bad.png", rgb.astype(float))
    assert not (tmp_path / "bad.png").exists()


def test_navigation_map_has_three_greys_and_no_chairs(scene: Scene) -> None:
    image = ov.render_navigation_map(scene)
    nav = navigation_map(scene)
    assert (image[nav.occupied] == ov.NAV_OCCUPIED).all()
    assert (image[nav.blocked & ~nav.occupied] == ov.NAV_INFLATED).all()
    assert (image[nav.free] == ov.NAV_FREE).all()
    frame = nav.frame
    for chair in scene.obstacles:
        rows, cols = frame.to_pixel(np.array(chair.center))
        occupied_by_table = any(t.footprint().covers(Point(chair.center)) for t in scene.tables)
        assert not occupied_by_table and (image[rows, cols] != ov.NAV_OCCUPIED).any()


def test_crop_matches_the_transform_of_a_linear_ramp() -> None:
    scene = generate_restaurant(0)
    frame = GridFrame.for_scene(scene)
    rows, cols = np.mgrid[0 : frame.rows, 0 : frame.cols].astype(np.float32)
    ramp = 3.0 * rows + 0.5 * cols  # bilinear interpolation is exact on it
    centre = (4.123, 6.789)
    crop = ov.crop_around(ramp, frame, centre, size_m=4.0, pixels=64)
    s = 4.0 / 64
    i, j = np.mgrid[0:64, 0:64]
    x = centre[0] + (j + 0.5 - 32) * s
    y = centre[1] - (i + 0.5 - 32) * s
    expected = 3.0 * ((frame.y_max - y) / frame.resolution - 0.5) + 0.5 * ((x - frame.x_min) / frame.resolution - 0.5)
    assert crop.shape == (64, 64)
    assert np.allclose(crop, expected, atol=1e-2)


def test_crop_centre_and_border(scene: Scene) -> None:
    frame = GridFrame.for_scene(scene)
    image = ov.render_overhead(scene)
    obj = scene.objects[0]
    # One output pixel per map pixel, odd size: the middle pixel is the object's own pixel.
    r, c = frame.to_pixel(np.array(frame.to_world(*frame.to_pixel(np.array(obj.position)))))
    centre_xy = frame.to_world(r, c)
    crop = ov.crop_around(image, frame, centre_xy, size_m=9 * frame.resolution, pixels=9)
    assert np.array_equal(crop, image[r - 4 : r + 5, c - 4 : c + 5])
    grey = ov.crop_around(image, frame, obj.position, 4.0, 64).min(axis=-1).astype(float)
    middle, ring = (
        grey[31:33, 31:33],
        np.concatenate([grey[29, 29:35], grey[34, 29:35], grey[30:34, 29], grey[30:34, 34]]),
    )
    assert middle.max() > 170 and middle.mean() > ring.mean()  # the (blended) white disc is in the middle
    corner = ov.crop_around(image, frame, (0.0, 0.0), 4.0, 64)
    assert (corner[:, :30] == ov.WALL).all() and (corner[34:] == ov.WALL).all()
    occupied = true_map(scene).occupied
    mask = ov.crop_around(occupied, frame, (0.0, 0.0), 4.0, 64)
    assert mask.dtype == np.bool_ and not mask[:, :30].any()
    assert ov.crop_around(occupied, frame, scene.tables[0].center, 0.5, 8).all()  # inside the bar


def test_crop_rejects_a_mismatched_array(scene: Scene) -> None:
    frame = GridFrame.for_scene(scene)
    with pytest.raises(InputError):
        ov.crop_around(np.zeros((3, 3)), frame, (1.0, 1.0))


def test_explicit_frame_and_table_shading() -> None:
    scene = generate_restaurant(1)
    frame = GridFrame.for_scene(scene, 0.1)
    assert ov.render_overhead(scene, frame=frame).shape == (100, 100, 3)
    assert sum(ov.table_colour(1.0)) > sum(ov.table_colour(0.75))  # higher tops look brighter
    image = ov.render_overhead(scene, frame=frame)
    assert np.array_equal(image, ov.render_overhead(scene, resolution=0.1))  # drawn on the given frame
    hidden = rasterise_boxes(frame, scene.obstacles) | _near_objects(
        frame, scene, ov.OBJECT_RADIUS + 2.5 * frame.resolution
    )
    for table in scene.tables:  # every visible top pixel in its own height's wood or edge colour
        top = rasterise_boxes(frame, [table]) & ~hidden
        wood, edge = ov.table_colour(table.height), ov.shade(ov.table_colour(table.height), 0.75)
        assert top.any() and {tuple(int(v) for v in c) for c in image[top]} <= {wood, edge}
        inner = shapely.contains_xy(
            table.footprint().buffer(-1.5 * frame.resolution), *np.moveaxis(frame.centres(), -1, 0)
        )
        assert (inner & ~hidden).any() and np.all(image[inner & ~hidden] == wood, axis=-1).all()  # a 1-pixel edge
