"""`s3o scene generate --place N --capacity C`: valid by construction, seeded, the layout of
the plain scene of the same seed, every target on one table top clear of the objects that stay."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from shapely.geometry import Point

from s3o_compile.errors import InputError
from s3o_compile.scene import Scene, load_scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.scene.home import generate_home
from s3o_compile.scene.tidy_goals import SPACING, add_tidy_goals
from s3o_exec.cli import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples" / "scenes"


def _check(plain: Scene, tidy: Scene, n_place: int, capacity: int | None) -> None:
    assert Scene.from_json(tidy.to_json()) == tidy  # valid and round-trips
    assert (tidy.tables, tidy.obstacles, tidy.objects, tidy.robot.start) == (
        plain.tables,
        plain.obstacles,
        plain.objects,
        plain.robot.start,
    )
    placed = [p.object for p in tidy.places]
    assert len(placed) == n_place and set(placed) <= set(plain.goal)
    assert set(tidy.goal) | set(placed) == set(plain.goal) and not set(tidy.goal) & set(placed)
    stay = [o.position for o in tidy.objects if o.id not in placed]
    for i, p in enumerate(tidy.places):
        assert sum(t.footprint().covers(Point(p.at)) for t in tidy.tables) == 1
        assert p.table == next(t.id for t in tidy.tables if t.footprint().covers(Point(p.at)))
        assert all(math.dist(p.at, q) >= SPACING - 1e-9 for q in stay)
        assert all(math.dist(p.at, q.at) >= SPACING - 1e-9 for q in tidy.places[:i])
    assert tidy.robot.capacity == capacity
    assert (tidy.drop_off is not None) == (capacity is not None)


@pytest.mark.parametrize("seed", range(0, 60, 3))
def test_restaurant_tidy_goals_are_valid_by_construction(seed: int) -> None:
    plain = generate_restaurant(seed)
    n_place, capacity = seed % (len(plain.goal) + 1), (None, 1, 2, 3)[seed % 4]
    tidy = add_tidy_goals(plain, seed, n_place, capacity)
    _check(plain, tidy, n_place, capacity)
    if capacity is not None:
        assert tidy.drop_off == "bar"
    assert add_tidy_goals(plain, seed, n_place, capacity).dumps() == tidy.dumps()  # seeded


@pytest.mark.parametrize("seed", range(4))
def test_home_tidy_goals_are_valid_by_construction(seed: int) -> None:
    plain = generate_home(seed, 12, 3)
    tidy = add_tidy_goals(plain, seed, 3, 4)
    _check(plain, tidy, 3, 4)
    assert tidy.drop_off is not None and tidy.table(tidy.drop_off)


def test_out_of_range_counts_are_refused() -> None:
    plain = generate_restaurant(0)
    with pytest.raises(InputError, match="--place"):
        add_tidy_goals(plain, 0, len(plain.goal) + 1)
    with pytest.raises(InputError, match="--capacity"):
        add_tidy_goals(plain, 0, 1, 0)


def test_cli_generate_place_and_capacity(tmp_path: Path, capsys) -> None:
    out = tmp_path / "s.json"
    assert main(["scene", "generate", "--seed", "5", "--place", "2", "--capacity", "3", "--out", str(out)]) == 0
    scene = load_scene(out)
    assert scene.name == "restaurant-0005-p2-c3" and len(scene.places) == 2 and scene.robot.capacity == 3
    assert "2 to place, bin capacity 3, drop-off bar" in capsys.readouterr().out
    plain = tmp_path / "p.json"
    assert main(["scene", "generate", "--seed", "5", "--out", str(plain)]) == 0
    assert plain.read_text() == generate_restaurant(5).dumps()  # without the options: unchanged
    with pytest.raises(SystemExit) as refused:  # argparse's own range check
        main(["scene", "generate", "--seed", "5", "--capacity", "0", "--out", str(out)])
    assert refused.value.code == 2
    assert main(["scene", "generate", "--seed", "5", "--place", "40", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("error: --place:"), err


def test_bus_tables_example_is_the_generated_scene() -> None:
    """examples/scenes/bus-tables.json = `s3o scene generate --seed 4 --objects 7 --capacity 3 --name bus-tables`."""
    doc = json.loads((EXAMPLES / "bus-tables.json").read_text())
    want = add_tidy_goals(generate_restaurant(4, 7, name="bus-tables"), 4, 0, 3)
    assert Scene.from_json(doc) == want
    assert len(want.goal) == 7 and want.robot.capacity == 3 and want.drop_off == "bar"
