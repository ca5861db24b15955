"""Which network `learned` runs (issue 14 item 5): the restaurant weights for scenes without
mapped obstacles (their compiled files unchanged), the restaurants + homes weights for scenes
with walls, and the manifest naming the one that served; training on joined datasets."""

from __future__ import annotations

import numpy as np
import pytest

from s3o_compile.errors import InputError
from s3o_compile.feasibility import get_feasibility
from s3o_compile.feasibility.learned import AutoLearnedFeasibility, LearnedFeasibility, has_walls
from s3o_compile.learning import DEFAULT_ONNX, HOME_ONNX
from s3o_compile.learning.dataset import Dataset, join
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.scene.home import generate_home
from s3o_compile.statespace import optimise
from s3o_compile.world.maps import GridFrame


def test_selection_rule_is_mapped_obstacles() -> None:
    restaurant = generate_restaurant(3)
    home = generate_home(1, 4, 2)
    auto = AutoLearnedFeasibility()
    assert not has_walls(restaurant) and has_walls(home)
    assert auto.choose(restaurant).weights == DEFAULT_ONNX and auto.choose(home).weights == HOME_ONNX
    # One mapped chair is enough: the restaurant network never saw an obstacle in the map.
    doc = restaurant.to_json()
    doc["obstacles"][0]["mapped"] = True
    assert auto.choose(Scene.from_json(doc)).weights == HOME_ONNX
    assert isinstance(get_feasibility("learned"), AutoLearnedFeasibility)
    assert get_feasibility("learned-home").weights == HOME_ONNX
    assert get_feasibility("learned-restaurant").weights == DEFAULT_ONNX


def test_auto_gives_each_networks_heatmaps_and_names_it() -> None:
    auto = AutoLearnedFeasibility()
    restaurant, home = generate_restaurant(3), generate_home(1, 4, 2)
    for scene, weights, name in ((restaurant, DEFAULT_ONNX, "learned"), (home, HOME_ONNX, "learned-home")):
        frame = GridFrame.for_scene(scene, 0.2)
        got = auto.heatmaps(scene, frame)
        assert auto.name == name
        assert got.tobytes() == LearnedFeasibility(weights).heatmaps(scene, frame).tobytes()
    # The two networks differ on the home (else the selection would be moot).
    frame = GridFrame.for_scene(home, 0.2)
    assert np.abs(LearnedFeasibility().heatmaps(home, frame) - auto.heatmaps(home, frame)).max() > 0.05


def test_the_manifest_names_the_network_that_served() -> None:
    assert optimise(generate_restaurant(3), k=1, feasibility="learned").feasibility == "learned"
    assert optimise(generate_home(1, 4, 2), k=1, feasibility="learned").feasibility == "learned-home"
    assert optimise(generate_home(1, 4, 2), k=1, feasibility="learned-restaurant").feasibility == "learned-restaurant"


def _part(seeds: list[int], card: dict) -> Dataset:
    n = len(seeds)
    return Dataset(
        np.zeros((n, 16, 16, 3), np.uint8),
        np.ones((n, 16, 16), np.uint8),
        np.broadcast_to((np.arange(256).reshape(16, 16) % 2).astype(np.uint8), (n, 16, 16)).copy(),
        np.array(seeds, np.int64),
        np.zeros(n, np.int16),
        card,
    )


def test_join_unites_the_heights_and_refuses_shared_seeds() -> None:
    base = {"format": "s3o-perception-data/1", "pixels": 16, "size_m": 4.0, "resolution": 0.05, "robot": {}}
    a = _part(
        [0, 1], {**base, "trained_on": {"scenes": "r", "surface_heights": [0.75, 1.0], "obstacle_heights": [0.9, 0.9]}}
    )
    b = _part(
        [10], {**base, "trained_on": {"scenes": "h", "surface_heights": [0.45, 1.4], "obstacle_heights": [0.3, 2.0]}}
    )
    joined = join([a, b])
    assert len(joined) == 3 and joined.scene_seed.tolist() == [0, 1, 10]
    assert joined.card["trained_on"] == {
        "scenes": "r and h",
        "surface_heights": [0.45, 1.4],
        "obstacle_heights": [0.3, 2.0],
    }
    assert [p["trained_on"]["scenes"] for p in joined.card["parts"]] == ["r", "h"]
    with pytest.raises(InputError, match="scene seeds 1"):
        join([a, _part([1], b.card)])
    with pytest.raises(InputError, match="size_m"):
        join([a, _part([10], {**b.card, "size_m": 3.0})])


def test_train_on_joined_folders_holds_out_each_parts_last_scenes(tmp_path) -> None:
    from s3o_compile.learning.dataset import save_dataset
    from s3o_exec.cli_perception import main

    base = {"format": "s3o-perception-data/1", "pixels": 16, "size_m": 4.0, "resolution": 0.05, "robot": {}}
    heights = {"surface_heights": [0.75, 1.0], "obstacle_heights": [0.9, 0.9]}
    save_dataset(tmp_path / "r", _part(list(range(10)), {**base, "trained_on": {"scenes": "r", **heights}}))
    home = {"scenes": "h", "surface_heights": [0.45, 1.4], "obstacle_heights": [0.3, 2.0]}
    save_dataset(tmp_path / "h", _part(list(range(100, 105)), {**base, "trained_on": home}))
    argv = ["train", str(tmp_path / "r"), str(tmp_path / "h"), "--out", str(tmp_path / "w.pt"), "--epochs", "1"]
    assert main([*argv, "--val-fraction", "0.2"]) == 0
    import json

    log = json.loads((tmp_path / "w.json").read_text())
    assert log["train"]["val_scene_seeds"] == [[8, 9], [104, 104]] and log["train"]["val_crops"] == 3
    assert log["meta"]["trained_on"]["surface_heights"] == [0.45, 1.4]
    assert log["meta"]["trained_on"]["obstacle_heights"] == [0.3, 2.0]


def test_home_network_knows_home_furniture(caplog) -> None:
    """`fcn-home` was trained on the home generator's heights: no warning on a home, and its
    meta records the union of restaurants and homes."""
    import logging

    home = generate_home(1, 4, 2)
    model = LearnedFeasibility(HOME_ONNX, "learned-home")
    with caplog.at_level(logging.WARNING, logger="s3o_compile.feasibility.learned"):
        model.heatmaps(home, GridFrame.for_scene(home, 0.2))
    assert not [r for r in caplog.records if r.name == "s3o_compile.feasibility.learned"]
    assert model.meta["trained_on"]["obstacle_heights"][1] == 2.0
    assert "restaurants" in model.meta["trained_on"]["scenes"] and "homes" in model.meta["trained_on"]["scenes"]
