"""Learned feasibility per robot (issue 23): which network serves which robot, the refusal
rule for robots without one, the robot's identity in the weights' meta, per-robot data and
fine-tuning from the shipped network."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.errors import InputError
from s3o_compile.feasibility import get_feasibility
from s3o_compile.feasibility.learned import AutoLearnedFeasibility, LearnedFeasibility
from s3o_compile.learning.robots import (
    description_sha256,
    robot_identity,
    robot_weights,
    trained_robots,
    untrained_message,
)
from s3o_compile.robot import load_robot
from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame

SCENE = {
    "format": "s3o-scene/1",
    "name": "learned-robots",
    "workspace": {"min": [0.0, 0.0], "max": [6.0, 5.0]},
    "robot": {"start": [1.0, 1.0, 0.0]},
    "tables": [{"id": "t", "center": [3.5, 2.5], "size": [1.2, 0.8], "yaw": 0.0, "height": 0.75}],
    "objects": [{"id": "cup", "position": [3.2, 2.3]}],
}


def scene_with(model: str | None) -> Scene:
    d = copy.deepcopy(SCENE)
    if model is not None:
        d["robot"]["model"] = model
    return Scene.from_json(d)


def fake_weights(tmp_path: Path, scene: Scene, name: str = "fake.pt") -> Path:
    """A small untrained network whose meta claims `scene`'s robot (torch runtime)."""
    torch = pytest.importorskip("torch")
    from s3o_compile.learning.fcn import FeasibilityFCN, save_weights

    torch.manual_seed(0)
    widths = (4, 4, 4, 4)
    meta = {
        "widths": list(widths),
        "channels": 5,
        "pixels": 64,
        "size_m": 4.0,
        "resolution": 0.05,
        "robot": {
            "reach": scene.robot.reach,
            "radius": scene.robot.radius,
            "nav_noise_sigma": scene.params.nav_noise_sigma,
            **robot_identity(scene),
        },
    }
    path = tmp_path / name
    save_weights(path, FeasibilityFCN(widths), meta)
    return path


def untrained_robot(tmp_path: Path, name: str = "my-pr2") -> str:
    """A robot file no network was trained for: the PR2 under another name (every shipped
    robot has its network)."""
    doc = copy.deepcopy(load_robot("pr2").to_json())
    doc["name"] = name
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(doc))
    return str(path)


def test_a_robot_without_a_network_is_refused_in_one_line_naming_the_alternatives(tmp_path: Path):
    """The rule (docs/robots.md): `learned` on a robot no shipped network was trained for is
    refused, never answered by another robot's network."""
    assert set(trained_robots()) == {"pr2", "tiago", "ur5-rmp110"}  # every shipped robot
    scene = scene_with(untrained_robot(tmp_path))
    frame = GridFrame.for_scene(scene)
    with pytest.raises(InputError) as info:
        get_feasibility("learned").heatmaps(scene, frame)
    message = str(info.value)
    assert message == untrained_message("learned", "my-pr2")
    assert message.startswith("robot.model:") and "\n" not in message
    assert "'my-pr2'" in message and "--feasibility geometric" in message and "--feasibility montecarlo" in message


def test_each_shipped_robot_network_serves_its_robot_only():
    for name in trained_robots():
        path = robot_weights(name)
        card = json.loads(path.with_name(path.name + ".json").read_text())
        meta = card["meta"]["robot"]
        # the network was trained for the robot file as shipped now (a changed file must retrain it)
        assert meta["model"] == name
        assert meta["description_sha256"] == description_sha256(load_robot(name))
        scene = scene_with(name)
        auto = AutoLearnedFeasibility()
        assert auto.choose(scene).weights == path
        heat = auto.heatmaps(scene, GridFrame.for_scene(scene))
        assert auto.name == f"learned-{name}" and heat.shape[0] == 1 and 0.0 <= heat.min() <= heat.max() <= 1.0
        assert heat.max() > 0.5  # a cup 0.2 m inside a table edge is pickable from somewhere
        with pytest.raises(InputError, match="knows only the built-in robot"):
            LearnedFeasibility().heatmaps(scene, GridFrame.for_scene(scene))  # the built-in robot's network
        with pytest.raises(InputError, match="was trained for .* not the built-in robot"):
            LearnedFeasibility(path).heatmaps(scene_with(None), GridFrame.for_scene(scene_with(None)))


def test_a_network_refuses_another_robot_and_another_description_of_its_robot(tmp_path):
    tiago = scene_with("tiago")
    weights = fake_weights(tmp_path, tiago)
    model = LearnedFeasibility(weights, "learned-test")
    assert model.heatmaps(tiago, GridFrame.for_scene(tiago)).shape[0] == 1
    ur5 = scene_with("ur5-rmp110")
    with pytest.raises(InputError) as info:
        LearnedFeasibility(weights, "learned-test").heatmaps(ur5, GridFrame.for_scene(ur5))
    assert str(info.value) == untrained_message("learned-test", "ur5-rmp110")
    # the same robot name with another grasp: another robot for the network
    doc = copy.deepcopy(load_robot("tiago").to_json())
    doc["grasp"]["height_above_table"] = 0.12
    doc["notes"] = "changed"
    robot_file = tmp_path / "tiago-high.json"
    robot_file.write_text(json.dumps(doc))
    other = scene_with(str(robot_file))
    with pytest.raises(InputError, match=r"trained for another tiago description .* retrain it"):
        LearnedFeasibility(weights, "learned-test").heatmaps(other, GridFrame.for_scene(other))


def test_the_description_hash_ignores_free_text_only(tmp_path):
    base = load_robot("tiago")
    doc = copy.deepcopy(base.to_json())
    doc["notes"] = "another comment"
    doc["base"]["sources"] = "elsewhere"
    (tmp_path / "a.json").write_text(json.dumps(doc))
    assert description_sha256(load_robot(str(tmp_path / "a.json"))) == description_sha256(base)
    doc["arm"]["velocity_scale"] = 0.5
    (tmp_path / "b.json").write_text(json.dumps(doc))
    assert description_sha256(load_robot(str(tmp_path / "b.json"))) != description_sha256(base)
    assert robot_identity(scene_with(None)) == {}


def test_fine_tuning_starts_from_the_given_weights(tmp_path):
    pytest.importorskip("torch")
    from s3o_compile.learning.dataset import Dataset
    from s3o_compile.learning.fcn import load_weights, train

    init = fake_weights(tmp_path, scene_with(None))
    rng = np.random.default_rng(0)
    n, p = 2, 64
    trials = rng.integers(0, 3, (n, p, p)).astype(np.uint8)
    data = Dataset(
        rng.integers(0, 255, (n, p, p, 3)).astype(np.uint8),
        trials,
        (trials // 2).astype(np.uint8),
        np.arange(n, dtype=np.int64),
        np.zeros(n, dtype=np.int16),
        {"size_m": 4.0},
    )
    start, _ = load_weights(init)
    tuned, _ = train(data, epochs=1, batch_size=2, lr=1e-12, widths=(4, 4, 4, 4), init=init)
    scratch, _ = train(data, epochs=1, batch_size=2, lr=1e-12, widths=(4, 4, 4, 4), seed=1)
    a, b, c = (dict(m.named_parameters())["enc1.0.weight"].detach().numpy() for m in (start, tuned, scratch))
    assert np.allclose(a, b, atol=1e-6) and not np.allclose(a, c, atol=1e-3)
    with pytest.raises(InputError, match="widths"):
        train(data, epochs=1, widths=(8, 8, 8, 8), init=init)


def test_a_robot_dataset_is_labelled_by_the_robots_own_trials():
    """`SceneSpec(robot=...)`: the scenes carry the robot, DART picks with its arm, and the
    card (the weights' meta) names it."""
    from s3o_exec.perception_data import SceneSpec, build_dataset

    spec = SceneSpec(robot="ur5-rmp110")
    scene = spec.make(3)
    assert scene.robot.model == "ur5-rmp110" and scene.robot.reach == load_robot("ur5-rmp110").reach
    assert spec.tag.startswith("ur5-rmp110-") and SceneSpec().tag == ""
    data = build_dataset([3], 8, seed=0, spec=spec)
    robot = data.card["robot"]
    assert robot["model"] == "ur5-rmp110" and robot["description_sha256"] == description_sha256(
        load_robot("ur5-rmp110")
    )
    assert robot["reach"] == scene.robot.reach and data.card["scenes"]["robot"] == "ur5-rmp110"
    assert int(data.trials.sum()) > 0
