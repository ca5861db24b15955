"""`robot.model` in a scene: derived radius and reach, the normal form, one-line errors, the
learned model's refusal, the geometric model on each robot's own envelope."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from s3o_compile.errors import InputError, SceneError
from s3o_compile.feasibility import default_feasibility
from s3o_compile.feasibility.geometric import GeometricFeasibility, arm_reach
from s3o_compile.robot import load_robot
from s3o_compile.robot.packages import example_robot_data_dir
from s3o_compile.scene import Scene, load_scene
from s3o_compile.statespace.optimiser import optimise
from s3o_compile.world.maps import GridFrame
from s3o_exec.cli import main
from tests.helpers import BASE, doc

NEEDS_ERD = pytest.mark.skipif(example_robot_data_dir() is None, reason="example-robot-data is not installed")
pytestmark = NEEDS_ERD


# One wide table: `deep` stands 0.60 m inside its near edge, `near` 0.15 m. TIAGo (footprint
# radius 0.251 m, side reach 1.04 m at 0.75 m) reaches 0.79 m past a table edge, the PR2
# (0.43 m, top-down 1.031 m) only 0.60 m minus the map's pixel: its arm sits on a wider base.
REACH_SCENE = {
    "format": "s3o-scene/1",
    "name": "reach-test",
    "workspace": {"min": [0.0, 0.0], "max": [8.0, 6.0]},
    "robot": {"start": [1.0, 1.0, 0.0]},
    "tables": [{"id": "wide", "center": [4.0, 3.0], "size": [1.6, 1.6], "yaw": 0.0, "height": 0.75}],
    "objects": [{"id": "deep", "position": [4.0, 2.8]}, {"id": "near", "position": [3.5, 2.35]}],
}


def with_model(model: str, **robot) -> dict:
    d = copy.deepcopy(REACH_SCENE)
    d["robot"].update(model=model, **robot)
    return d


def test_model_derives_radius_and_reach_and_writes_its_normal_form():
    scene = Scene.from_json(with_model("tiago"))
    tiago = load_robot("tiago")
    assert scene.robot.model == "tiago" and scene.robot.description is tiago
    assert scene.robot.radius == tiago.base.radius == pytest.approx(0.251, abs=0.01)
    assert scene.robot.reach == tiago.reach == max(tiago.envelope(h).r_max for h in (0.5, 0.75, 1.0))
    assert scene.robot.speed == tiago.base.speed
    robot_json = scene.to_json()["robot"]
    assert robot_json == {"start": [1.0, 1.0, 0.0], "speed": 0.4, "model": "tiago"}
    again = Scene.from_json(scene.to_json())
    assert again.sha256() == scene.sha256() and again.robot == scene.robot
    assert Scene.from_json(with_model("pr2")).sha256() != scene.sha256()


def test_builtin_robot_keeps_its_normal_form():
    scene = Scene.from_json(doc())
    assert scene.robot.model is None and scene.robot.description is None
    assert "model" not in scene.to_json()["robot"]
    assert repr(scene.robot) == (
        "Robot(start=(1.0, 1.0, 0.0), radius=0.3, reach=1.0, speed=0.4, capacity=None, place_tolerance=0.1)"
    )


@pytest.mark.parametrize(
    "robot,path,needle",
    [
        ({"model": "tiago", "radius": 0.3}, "robot.radius", "follows from robot.model"),
        ({"model": "pr2", "reach": 1.0}, "robot.reach", "follows from robot.model"),
        ({"model": "wall-e"}, "robot.model", "neither a shipped robot"),
        ({"model": 3}, "robot.model", "expected a shipped robot name"),
    ],
)
def test_bad_model_is_one_line_naming_the_field(robot, path, needle, tmp_path, capsys):
    d = with_model(**robot) if "model" in robot and isinstance(robot["model"], str) else copy.deepcopy(REACH_SCENE)
    d["robot"].update(robot)
    with pytest.raises(SceneError) as info:
        Scene.from_json(d)
    assert info.value.path == path and needle in str(info.value)
    file = tmp_path / "scene.json"
    file.write_text(json.dumps(d))
    assert main(["scene", "check", str(file)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {path}:"), err


def test_robot_file_beside_the_scene_and_its_errors(tmp_path, capsys):
    """A relative robot file is found next to the scene; a wrong link in it is one line
    naming both fields; the normal form names the file absolutely."""
    tiago = json.loads(Path(load_robot("tiago").source).read_text())
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots" / "mine.json").write_text(json.dumps(tiago))
    scene_file = tmp_path / "scene.json"
    scene_file.write_text(json.dumps(with_model("robots/mine.json")))
    scene = load_scene(scene_file)
    assert scene.robot.model == str((tmp_path / "robots" / "mine.json").resolve())
    assert scene.robot.radius == load_robot("tiago").base.radius
    tiago["arm"]["tip_link"] = "foo"
    (tmp_path / "robots" / "mine.json").write_text(json.dumps(tiago))
    assert main(["scene", "check", str(scene_file)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["error: robot.model: arm.tip_link: 'foo' is not a link of tiago.urdf"]


def test_learned_refuses_a_urdf_robot_and_geometric_is_the_default(tmp_path: Path):
    scene = Scene.from_json(with_model("tiago"))
    assert default_feasibility(scene) == "geometric"
    assert default_feasibility(Scene.from_json(doc())) == "learned"
    mine = {**copy.deepcopy(load_robot("pr2").to_json()), "name": "my-pr2"}  # every shipped robot has a network
    (tmp_path / "my-pr2.json").write_text(json.dumps(mine))
    untrained = Scene.from_json(with_model(str(tmp_path / "my-pr2.json")))
    for name in ("learned", "learned-restaurant"):
        with pytest.raises(InputError) as info:
            optimise(untrained, k=1, feasibility=name)
        message = str(info.value)
        assert message.startswith("robot.model:") and "--feasibility geometric" in message and "\n" not in message
    assert optimise(scene, k=1).feasibility == "geometric"


def _mask(scene: Scene, object_id: str):
    frame = GridFrame.for_scene(scene)
    return GeometricFeasibility().success_mask(scene, frame, scene.object(object_id).position)


def test_tiago_and_pr2_differ_where_their_reach_differs():
    """The same scene: TIAGo can pick `deep`, the PR2 cannot; both pick `near`; the compiled
    state spaces differ accordingly."""
    tiago, pr2 = Scene.from_json(with_model("tiago")), Scene.from_json(with_model("pr2"))
    assert _mask(tiago, "deep").any() and not _mask(pr2, "deep").any()
    assert _mask(tiago, "near").any() and _mask(pr2, "near").any()
    # every success pose lies in its robot's ring (the calibrated map's where one ships, else the envelope's)
    for scene in (tiago, pr2):
        env = arm_reach(scene, 0.75)
        frame = GridFrame.for_scene(scene)
        rows, cols = _mask(scene, "near").nonzero()
        xy = frame.to_world(rows, cols)
        d = ((xy[..., 0] - 3.5) ** 2 + (xy[..., 1] - 2.35) ** 2) ** 0.5
        assert d.min() >= env.r_min - 1e-9 and d.max() <= env.r_max + 1e-9
    spaces_tiago, spaces_pr2 = optimise(tiago, k=1), optimise(pr2, k=1)
    assert spaces_tiago.infeasible_objects == () and spaces_pr2.infeasible_objects == ("deep",)
    objects = lambda s: sorted(o for loc in s.partitions[0].locations for o in loc.objects)  # noqa: E731
    assert objects(spaces_tiago) == ["deep", "near"] and objects(spaces_pr2) == ["near"]


def test_envelope_height_matters_and_the_builtin_mask_is_the_reach_disc():
    """0.38 m inside a 1.0 m table is out of the UR5's reach on the RMP (0.51 m base, 0.867 m
    reach there), inside a 0.75 m one it is not (0.936 m); the built-in robot's mask is still
    the plain disc of robot.reach."""
    d = with_model("ur5-rmp110")
    d["objects"][0]["position"] = [4.0, 2.58]
    low = Scene.from_json(d)
    d["tables"][0]["height"] = 1.0
    high = Scene.from_json(d)
    assert _mask(low, "deep").any() and not _mask(high, "deep").any()
    builtin = copy.deepcopy(REACH_SCENE)
    builtin["robot"] = dict(BASE["robot"])
    scene = Scene.from_json(builtin)
    frame = GridFrame.for_scene(scene)
    mask = _mask(scene, "near")
    rows, cols = mask.nonzero()
    xy = frame.to_world(rows, cols)
    d2 = ((xy[..., 0] - 3.5) ** 2 + (xy[..., 1] - 2.35) ** 2) ** 0.5
    assert d2.max() <= 1.0 and d2.max() > 0.95


def test_to_json_is_a_copy_that_callers_may_edit() -> None:
    """Descriptions are cached per process: editing one caller's JSON must not change the next's."""
    from s3o_compile.robot import load_robot

    first = load_robot("tiago").to_json()
    nested = next(k for k, v in first.items() if isinstance(v, dict))
    first[nested]["edited"] = True
    assert "edited" not in load_robot("tiago").to_json()[nested]
