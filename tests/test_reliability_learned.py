"""The learned feasibility model refuses a robot it was not trained for (issue 26 item 4):
the network has no input for reach, base radius or landing noise, so on another robot it
answered for the trained one (`robot.reach` 0.01 compiled with exit 0 and no infeasible
object, and `s3o run` promised 2.12 expected pickups and collected none). Now: exit 2, one
line naming the field, the trained values and the models that honour the robot."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from s3o_compile.cli.compile import main
from s3o_compile.errors import InputError
from s3o_compile.feasibility.learned import AutoLearnedFeasibility
from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "scenes"


def scene_doc(**changes: dict[str, float]) -> dict:
    doc = json.loads((EXAMPLES / "two-cups.json").read_text())
    for section, values in changes.items():
        doc.setdefault(section, {}).update(values)
    return doc


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"robot": {"reach": 0.01}}, "robot.reach 0.01"),
        ({"robot": {"radius": 0.45}}, "robot.radius 0.45"),
        ({"params": {"nav_noise_sigma": 0.5}}, "params.nav_noise_sigma 0.5"),
    ],
)
def test_an_untrained_robot_is_refused_with_one_line(tmp_path: Path, capsys, changes, field) -> None:
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scene_doc(**changes)))
    assert main([str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    assert err.startswith(f"error: two-cups: {field}: the learned feasibility model was trained only for ")
    assert "robot.reach 1, robot.radius 0.3, params.nav_noise_sigma 0.177" in err
    assert "--feasibility geometric" in err and "--feasibility montecarlo" in err
    assert not (tmp_path / "out").exists()  # nothing written


def test_the_geometric_model_honours_the_short_reach(tmp_path: Path, capsys) -> None:
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scene_doc(robot={"reach": 0.01})))
    assert main([str(path), "--out", str(tmp_path / "out"), "--feasibility", "geometric"]) == 3
    assert "no goal object can be picked" in capsys.readouterr().err


def test_the_trained_robot_is_served() -> None:
    scene = Scene.from_json(scene_doc())
    heat = AutoLearnedFeasibility().heatmaps(scene, GridFrame.for_scene(scene))
    assert heat.shape[0] == len(scene.objects) and float(heat.max()) > 0.5


def test_the_home_network_refuses_too() -> None:
    scene = Scene.from_json(scene_doc(robot={"reach": 2.0}))
    with pytest.raises(InputError, match="robot.reach 2: the learned-home feasibility model"):
        AutoLearnedFeasibility().home.crop_probabilities(scene)
