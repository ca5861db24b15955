"""The home generator: a property test over 200 seeds (valid, deterministic, counts, doors
passable) and the promises of its docstring, checked with geometry independent of the
generator's own raster reachability test (shapely free-space polygons)."""

from __future__ import annotations

from collections import defaultdict

import pytest
from shapely.geometry import Point
from shapely.geometry import box as shapely_box
from shapely.ops import unary_union

from s3o_compile.errors import InputError
from s3o_compile.scene import Scene, loads_scene
from s3o_compile.scene.home import generate_home
from s3o_compile.scene.home_spec import DOOR_WIDTH, KINDS, OBJECTS, WALL_HEIGHT
from s3o_compile.world.arm import ARM_CLEARANCE
from s3o_exec.robot_model import BASE_HEIGHT, LIFT_RANGE

SEEDS = range(200)


@pytest.fixture(scope="module")
def homes() -> list[Scene]:
    return [generate_home(seed) for seed in SEEDS]


def _free_space(scene: Scene):
    """Where the base centre may be on the navigation map, as shapely polygons (exact up to
    the buffers' arcs): the floor shrunk by the radius minus the mapped boxes grown by it."""
    r = scene.robot.radius
    (x0, y0), (x1, y1) = scene.workspace.min, scene.workspace.max
    mapped = [t.footprint() for t in scene.tables] + [o.footprint() for o in scene.mapped_obstacles]
    return shapely_box(x0 + r, y0 + r, x1 - r, y1 - r).difference(unary_union(mapped).buffer(r, quad_segs=16))


def _kind(table_id: str) -> str:
    return table_id.rsplit("-", 1)[0]


def test_every_home_is_valid_round_trips_and_counts(homes: list[Scene]) -> None:
    for seed, scene in zip(SEEDS, homes):
        assert Scene.from_json(scene.to_json()) == scene, seed
        assert loads_scene(scene.dumps()).dumps() == scene.dumps(), seed
        assert scene.name == f"home-{seed:04d}"
        assert OBJECTS[0] <= len(scene.objects) <= OBJECTS[1], seed
        assert set(scene.goal) == {o.id for o in scene.objects}  # collect-only
        assert scene.robot.radius == 0.3


def test_same_seed_same_bytes_other_seed_other_home(homes: list[Scene]) -> None:
    for seed in range(0, 200, 20):
        assert generate_home(seed).dumps() == homes[seed].dumps()
    assert len({h.dumps() for h in homes}) == len(homes)
    assert generate_home(5, 23, rooms=3).dumps() == generate_home(5, 23, rooms=3).dumps()


def test_doors_passable_every_object_reachable_from_the_start(homes: list[Scene]) -> None:
    """Doors passable: the start's free-space component reaches within reach of every object."""
    for seed, scene in zip(SEEDS, homes):
        free = _free_space(scene)
        parts = list(getattr(free, "geoms", [free]))
        start = Point(scene.robot.start[:2])
        home = [p for p in parts if p.covers(start)]
        assert len(home) == 1, seed
        for obj in scene.objects:
            assert home[0].intersects(Point(obj.position).buffer(scene.robot.reach - 0.05)), (seed, obj.id)


def test_rooms_walls_and_doors(homes: list[Scene]) -> None:
    for seed, scene in zip(SEEDS, homes):
        walls = scene.mapped_obstacles
        assert walls and all(w.id.startswith("wall-") and w.height == WALL_HEIGHT for w in walls), seed
        assert all(not o.mapped and o.id.split("-")[0] in ("chair", "box") for o in scene.unmapped_obstacles), seed
        # Collinear wall pieces: the gaps between consecutive ones are doors of 0.8-1.0 m.
        lines = defaultdict(list)
        for w in walls:
            vertical = w.size[0] < w.size[1]
            lines[(vertical, w.center[0] if vertical else w.center[1])].append(
                (w.center[1] - w.size[1] / 2, w.center[1] + w.size[1] / 2)
                if vertical
                else (w.center[0] - w.size[0] / 2, w.center[0] + w.size[0] / 2)
            )
        doors = 0
        for spans in lines.values():
            spans.sort()
            for (_, end), (begin, _) in zip(spans, spans[1:]):
                assert DOOR_WIDTH[0] - 1e-6 <= begin - end <= DOOR_WIDTH[1] + 1e-6, seed
                doors += 1
        assert doors >= 1, seed
    rooms = {len({(w.center, w.size) for w in h.mapped_obstacles}) for h in homes}
    assert len(rooms) > 3  # layouts vary


def test_every_kind_of_surface_carries_objects_at_pickable_heights(homes: list[Scene]) -> None:
    for seed, scene in zip(SEEDS, homes):
        used = {_kind(o.table) for o in scene.objects}
        assert used == set(KINDS), seed
        for t in scene.tables:
            lo, hi = KINDS[_kind(t.id)].height
            assert lo <= t.height <= hi, (seed, t.id)
            # The boom rides ARM_CLEARANCE above the top: within the lift, above the base.
            assert LIFT_RANGE[0] <= t.height + ARM_CLEARANCE <= LIFT_RANGE[1], (seed, t.id)
            assert t.height > BASE_HEIGHT
        heights = {t.height for t in scene.tables}
        assert min(heights) < 0.5 and max(heights) >= 1.0 or "shelf" not in used, seed


def test_clutter_near_some_objects_and_start_clear(homes: list[Scene]) -> None:
    with_clutter = 0
    for seed, scene in zip(SEEDS, homes):
        clutter = scene.unmapped_obstacles
        with_clutter += bool(clutter)
        carrying = [scene.table(t).footprint() for t in {o.table for o in scene.objects}]
        for c in clutter:  # off a side of a surface that holds objects (centre 0.3-0.7 m out)
            assert min(c.footprint().distance(f) for f in carrying) < 0.7, (seed, c.id)
        start = Point(scene.robot.start[:2]).buffer(scene.robot.radius)
        assert all(not start.intersects(b.footprint()) for b in (*scene.tables, *scene.obstacles)), seed
    assert with_clutter >= 190


def test_counts_and_room_options() -> None:
    for n in (10, 20, 60):
        assert len(generate_home(1, n).objects) == n
    small, big = generate_home(3, 12, rooms=2), generate_home(3, 12, rooms=6)
    assert small.workspace.max[0] * small.workspace.max[1] < big.workspace.max[0] * big.workspace.max[1]
    for bad in ({"rooms": 1}, {"rooms": 7}, {"rooms": (4, 3)}, {"n_objects": 0}, {"n_objects": "many"}):
        with pytest.raises(InputError):
            generate_home(0, **bad)


def test_cli_generates_homes_and_rejects_bad_options(tmp_path, capsys) -> None:
    from s3o_exec.cli import main

    out = tmp_path / "home.json"
    assert (
        main(
            ["scene", "generate", "--kind", "home", "--seed", "4", "--objects", "15", "--rooms", "3", "--out", str(out)]
        )
        == 0
    )
    assert out.read_text() == generate_home(4, 15, rooms=3).dumps()
    capsys.readouterr()
    assert (
        main(["scene", "generate", "--kind", "home", "--seed", "4", "--rooms", "9", "--out", str(tmp_path / "x.json")])
        == 2
    )
    assert main(["scene", "generate", "--seed", "4", "--rooms", "3", "--out", str(tmp_path / "y.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith("error: --rooms") for line in err)
    assert not (tmp_path / "x.json").exists() and not (tmp_path / "y.json").exists()
