"""The restaurant generator: validity, determinism and the layout promises of its docstring."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest
from scipy import ndimage
from shapely.geometry import Point, Polygon

from s3o_compile.errors import InputError
from s3o_compile.scene import Scene, load_scene, loads_scene
from s3o_compile.scene.generator import generate_restaurant, generate_restaurant_json
from s3o_compile.world.maps import navigation_map, true_map

SEEDS = range(200)


@pytest.fixture(scope="module")
def scenes() -> list[Scene]:
    return [generate_restaurant(seed) for seed in SEEDS]


def _poly(box) -> Polygon:
    # Independent of Box.footprint: corners from the box's own axes.
    c, s = math.cos(box.yaw), math.sin(box.yaw)
    ax, ay = (c * box.size[0] / 2, s * box.size[0] / 2), (-s * box.size[1] / 2, c * box.size[1] / 2)
    x, y = box.center
    return Polygon(
        [
            (x - ax[0] - ay[0], y - ax[1] - ay[1]),
            (x + ax[0] - ay[0], y + ax[1] - ay[1]),
            (x + ax[0] + ay[0], y + ax[1] + ay[1]),
            (x - ax[0] + ay[0], y - ax[1] + ay[1]),
        ]
    )


def test_every_scene_is_valid_and_round_trips(scenes: list[Scene]) -> None:
    for seed, scene in zip(SEEDS, scenes):
        again = Scene.from_json(scene.to_json())
        assert again == scene, seed
        assert loads_scene(scene.dumps()).dumps() == scene.dumps(), seed
        assert scene.name == f"restaurant-{seed:04d}"


def test_seven_tables_of_the_paper(scenes: list[Scene]) -> None:
    for scene in scenes:
        assert [t.id for t in scene.tables] == ["bar", "mid-1", "mid-2", "small-1", "small-2", "small-3", "small-4"]
        bar = scene.table("bar")
        assert 4.0 <= bar.size[0] <= 5.0 and bar.size[1] == 0.7
        assert all(scene.table(f"mid-{i}").size == (1.6, 0.9) for i in (1, 2))
        assert all(scene.table(f"small-{i}").size == (0.7, 0.7) for i in range(1, 5))
        assert scene.workspace.min == (0.0, 0.0) and scene.workspace.max == (10.0, 10.0)
        # The bar runs along a wall: its long axis is parallel to the nearest wall.
        along_x = abs(math.cos(bar.yaw)) > 0.99
        wall_gap = min(bar.center[1], 10 - bar.center[1]) if along_x else min(bar.center[0], 10 - bar.center[0])
        assert wall_gap < 1.2 + 0.35 + 0.05


def test_aisles_leave_room_for_the_base(scenes: list[Scene]) -> None:
    room = Polygon([(0, 0), (10, 0), (10, 10), (0, 10)])
    for scene in scenes:
        feet = [_poly(t) for t in scene.tables]
        aisle = 2 * scene.robot.radius + 0.2
        for a, b in itertools.combinations(feet, 2):
            assert a.distance(b) >= aisle
        for foot in feet:
            assert foot.distance(room.exterior) >= aisle


@pytest.mark.parametrize("seed", range(0, 200, 10))
def test_navigation_space_is_connected_and_every_table_side_reachable(seed: int) -> None:
    scene = generate_restaurant(seed)
    nav = navigation_map(scene)
    labels, _ = ndimage.label(nav.free)
    start_label = labels[nav.frame.to_pixel(np.array(scene.robot.start[:2]))]
    assert start_label > 0
    assert set(np.unique(labels[labels > 0])) == {start_label}  # one free region
    for table in scene.tables:
        c, s = math.cos(table.yaw), math.sin(table.yaw)
        for sign, axis in itertools.product((1, -1), (0, 1)):
            out = table.size[axis] / 2 + scene.robot.radius + 0.1
            u, v = (sign * out, 0.0) if axis == 0 else (0.0, sign * out)
            xy = np.array([table.center[0] + c * u - s * v, table.center[1] + s * u + c * v])
            assert labels[nav.frame.to_pixel(xy)] == start_label, (seed, table.id, sign, axis)


def test_objects_on_table_tops_apart_and_in_close_pairs(scenes: list[Scene]) -> None:
    counts = set()
    for scene in scenes:
        counts.add(len(scene.objects))
        assert [o.id for o in scene.objects] == [f"dish-{i}" for i in range(1, len(scene.objects) + 1)]
        for obj in scene.objects:
            foot = _poly(scene.table(obj.table))
            assert foot.exterior.distance(Point(obj.position)) >= 0.1 - 1.5e-3 and foot.covers(Point(obj.position))
        for a, b in itertools.combinations(scene.objects, 2):
            assert math.dist(a.position, b.position) >= 0.15
        close = [
            (a, b)
            for a, b in itertools.combinations(scene.objects, 2)
            if a.table == b.table and not a.table.startswith("small") and math.dist(a.position, b.position) <= 0.46
        ]
        assert close, scene.name  # at least one pair that one base pose can serve
        assert set(scene.goal) == {o.id for o in scene.objects}
    assert counts == {5, 6, 7}


def test_one_unmapped_chair_per_object_clear_of_tables_and_chairs(scenes: list[Scene]) -> None:
    for scene in scenes:
        assert len(scene.obstacles) == len(scene.objects)
        tables = [_poly(t) for t in scene.tables]
        chairs = [_poly(c) for c in scene.obstacles]
        for obj, chair, foot in zip(scene.objects, scene.obstacles, chairs):
            assert not chair.mapped and chair.size == (0.45, 0.45) and chair.height == 0.9
            assert all(foot.intersection(t).area == 0 and foot.distance(t) > 0 for t in tables)
            # near its object: centre at most 0.8 m off the object's table
            assert _poly(scene.table(obj.table)).distance(Point(chair.center)) <= 0.8 + 1e-3
        for a, b in itertools.combinations(chairs, 2):
            assert a.distance(b) > 0


def test_start_pose_is_free(scenes: list[Scene]) -> None:
    for scene in scenes:
        x, y, yaw = scene.robot.start
        r = scene.robot.radius
        assert r <= x <= 10 - r and r <= y <= 10 - r and -math.pi <= yaw <= math.pi
        disc = Point(x, y).buffer(r, 64)
        for box in list(scene.tables) + list(scene.obstacles):
            assert disc.intersection(_poly(box)).area == 0


def test_coordinates_are_millimetres(scenes: list[Scene]) -> None:
    for scene in scenes[:50]:
        values = list(scene.robot.start)
        for box in list(scene.tables) + list(scene.obstacles):
            values += [*box.center, *box.size, box.yaw]
        for obj in scene.objects:
            values += list(obj.position)
        assert all(abs(v * 1000 - round(v * 1000)) < 1e-6 for v in values)


def test_same_seed_same_bytes_other_seed_other_scene() -> None:
    assert generate_restaurant(7).dumps() == generate_restaurant(7).dumps()
    assert generate_restaurant(7).dumps() != generate_restaurant(8).dumps()
    assert generate_restaurant_json(3, 6) == generate_restaurant(3, 6).to_json()


def test_object_count_options() -> None:
    assert all(len(generate_restaurant(s, 6).objects) == 6 for s in range(10))
    assert len(generate_restaurant(0, (1, 1)).objects) == 1
    assert len(generate_restaurant(0, 30).objects) == 30
    assert generate_restaurant(5, name="cafe").name == "cafe"
    for bad in (0, (3, 2), (0, 4), "many"):
        with pytest.raises(InputError, match="n_objects"):
            generate_restaurant(0, bad)  # type: ignore[arg-type]  # deliberately wrong: the check under test


EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "scenes"


def _poses_reaching(scene: Scene, object_ids: list[str]) -> int:
    """Free base-centre pixels of the true map from which every listed object is within reach."""
    free = true_map(scene).free
    centres = true_map(scene).frame.centres()
    ok = free.copy()
    for oid in object_ids:
        x, y = scene.object(oid).position
        ok &= np.hypot(centres[..., 0] - x, centres[..., 1] - y) <= scene.robot.reach
    return int(ok.sum())


def test_example_scenes() -> None:
    restaurant = load_scene(EXAMPLES / "restaurant-0001.json")
    assert (EXAMPLES / "restaurant-0001.json").read_text() == generate_restaurant(1).dumps()  # not stale
    assert restaurant.name == "restaurant-0001"

    two = load_scene(EXAMPLES / "two-cups.json")
    assert 3 <= len(two.objects) <= 4 and len(two.unmapped_obstacles) == 1 and len(two.tables) == 2
    assert math.dist(two.object("cup-1").position, two.object("cup-2").position) <= 0.5
    assert _poses_reaching(two, ["cup-1", "cup-2"]) > 100  # > 0.25 m^2 serve both: merging pays
    assert all(_poses_reaching(two, [o.id]) > 0 for o in two.objects)

    unreachable = load_scene(EXAMPLES / "unreachable.json")
    banquet = unreachable.table("banquet")
    piece = Point(unreachable.object("centrepiece").position)
    assert _poly(banquet).exterior.distance(piece) > 1.0
    assert _poses_reaching(unreachable, ["centrepiece"]) == 0
    assert navigation_map(unreachable).free.any()
    others = [o.id for o in unreachable.objects if o.id != "centrepiece"]
    assert others and all(_poses_reaching(unreachable, [oid]) > 0 for oid in others)
