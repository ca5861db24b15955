"""DART execution: picks (reach, collision), sensing + replanning, landing noise, determinism."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from s3o_compile.scene import Scene
from s3o_compile.world.geodesic import Geodesic
from s3o_compile.world.maps import navigation_map
from s3o_exec.cli_exec import main
from s3o_exec.dart_world import DartWorld
from s3o_exec.executor import ExecConfig, Executor
from s3o_exec.profile import KINEMATIC
from s3o_exec.result import ExecutionResult
from s3o_ground.plan import GroundedStep
from tests.helpers import room_doc

KIN = ExecConfig(profile=KINEMATIC)  # the original time model: these tests pin its numbers


def scene_doc(chairs=(), sigma=0.0, objects=(("cup", [4.2, 3.0]),), start=(0.5, 3.0, 0.0)):
    return room_doc(
        objects,
        chairs,
        (((4.5, 3.0), (0.8, 0.8)),),
        size=(6.0, 6.0),
        start=start,
        name="t",
        chair_yaw=0.3,
        nav_noise_sigma=sigma,
    )


def plan_to(pose, obj="cup"):
    return [GroundedStep("goto", pose=pose), GroundedStep("pickup", object=obj)]


@pytest.mark.parametrize("fraction, expected", [(0.72, None), (0.98, None), (1.05, "out of reach")])
def test_reach_equals_robot_reach(fraction, expected):
    scene = Scene.from_json(scene_doc())
    world = DartWorld(scene)
    reach = scene.robot.reach
    for angle in (math.pi, 0.75 * math.pi, 1.25 * math.pi):  # approach from the table's free side
        base = (4.2 + fraction * reach * math.cos(angle), 3.0 + fraction * reach * math.sin(angle), 0.3)
        assert not world.base_collides(base[0], base[1])
        assert world.pick("cup", base).reason == expected
        if expected is None:  # the gripper really is at the grasp pose over the object
            grip = world.gripper_frame().translation()
            assert np.allclose(grip[:2], [4.2, 3.0], atol=1e-3)


def test_reachable_object_is_collected_and_carried():
    scene = Scene.from_json(scene_doc())
    result, trace = Executor(scene, KIN).run(plan_to((3.5, 3.0, 0.0)), seed=0)
    assert result.collected == ("cup",) and result.success and result.completion == 1.0
    assert result.failed == {}
    # straight free path 3.0 m at 0.4 m/s plus one 5 s pick
    assert result.navigation_time_s == pytest.approx(3.0 / 0.4)
    assert result.execution_time_s == pytest.approx(3.0 / 0.4 + 5.0)


def test_object_moves_with_robot():
    scene = Scene.from_json(scene_doc())
    ex = Executor(scene, KIN)
    ex.run(plan_to((3.5, 3.0, 0.0)) + [GroundedStep("goto", pose=(1.0, 1.0, 0.0))], seed=0)
    pos = ex.world.object_position("cup")
    assert math.hypot(pos[0] - 1.0, pos[1] - 1.0) < 0.5  # it left the table with the robot


def test_beyond_reach_fails_out_of_reach():
    scene = Scene.from_json(scene_doc())
    result, _ = Executor(scene, KIN).run(plan_to((2.9, 3.0, 0.0)), seed=0)  # 1.3 m from the cup
    assert result.failed == {"cup": "out of reach"} and result.completion == 0.0 and not result.success


def test_arm_over_chair_fails_with_collision():
    # chair between base and table (the base itself is free): the boom at table + 0.11 m hits it
    doc = scene_doc(chairs=[("c1", [3.85, 3.0])])
    doc["obstacles"][0]["yaw"] = 0.0
    doc["obstacles"][0]["size"] = [0.2, 0.45]
    scene = Scene.from_json(doc)
    world = DartWorld(scene)
    assert not world.base_collides(3.45, 3.0)
    assert world.pick("cup", (3.45, 3.0, 0.0)).reason == "collision"
    # a low stool (0.6 m) in the same place does not block the arm
    doc["obstacles"][0]["height"] = 0.6
    assert DartWorld(Scene.from_json(doc)).pick("cup", (3.45, 3.0, 0.0)).ok


def test_unmapped_chair_forces_replan_and_later_arrival():
    free = Scene.from_json(scene_doc())
    blocked = Scene.from_json(scene_doc(chairs=[("c1", [2.0, 3.0])]))
    plan = plan_to((3.5, 3.0, 0.0))
    r_free, _ = Executor(free, KIN).run(plan, seed=0)
    r_blocked, trace = Executor(blocked, KIN).run(plan, seed=0)
    assert r_free.replans == 0 and r_blocked.replans == 1
    assert r_blocked.success
    arrive = [e["t"] for e in r_blocked.events if e["event"] == "arrived"][0]
    assert arrive > [e["t"] for e in r_free.events if e["event"] == "arrived"][0]
    sensed = [e for e in r_blocked.events if e["event"] == "sensed"][0]
    assert sensed["obstacles"] == ["c1"]
    # sensed within range, before touching the chair
    chair = blocked.obstacles[0].footprint()
    from shapely.geometry import Point

    assert blocked.robot.radius < chair.distance(Point(sensed["at"])) <= 1.5
    # the detour is the geodesic around the chair on the map with the chair, from where it sensed it
    known = navigation_map(blocked).with_boxes(blocked, list(blocked.obstacles))
    expected = math.dist(blocked.robot.start[:2], sensed["at"]) + Geodesic(known).length(sensed["at"], (3.5, 3.0))
    assert r_blocked.navigation_time_s * 0.4 == pytest.approx(expected, rel=0.02)
    assert trace.sensed == ["c1"]


def test_sigma_zero_lands_exactly_on_goal():
    scene = Scene.from_json(scene_doc(sigma=0.0))
    result, _ = Executor(scene, KIN).run([GroundedStep("goto", pose=(2.0, 1.5, 0.7))], seed=5)
    assert [e["pose"] for e in result.events if e["event"] == "arrived"] == [[2.0, 1.5, 0.7]]


def test_landing_noise_statistics():
    scene = Scene.from_json(scene_doc(sigma=0.2))
    ex = Executor(scene, KIN)
    poses = []
    for seed in range(40):
        result, _ = ex.run([GroundedStep("goto", pose=(2.0, 1.5, 0.0))], seed=seed)
        poses.append([e["pose"] for e in result.events if e["event"] == "arrived"][0][:2])
    err = np.asarray(poses) - [2.0, 1.5]
    assert 0.1 < err.std() < 0.3 and np.abs(err.mean(axis=0)).max() < 0.12


def test_landing_in_collision_stops_at_last_free_pose():
    scene = Scene.from_json(scene_doc())
    # a goal inside the table: the map has no path to it, so it is unreachable on the map
    result, _ = Executor(scene, KIN).run(
        [GroundedStep("goto", pose=(1.0, 3.0, 0.0)), GroundedStep("goto", pose=(3.0, 3.0, 0.0))], seed=0
    )
    assert all(e["event"] != "blocked" for e in result.events)
    # a free goal whose landing would be in the table: choose sigma large and a goal next to it
    scene = Scene.from_json(scene_doc(sigma=0.3))
    ex = Executor(scene, KIN)
    for seed in range(30):
        result, trace = ex.run([GroundedStep("goto", pose=(3.78, 3.0, 0.0))], seed=seed)
        if any(e["event"] == "blocked" for e in result.events):
            x, y = trace.landings[-1]
            assert not ex.world.base_collides(x, y)
            break
    else:
        pytest.fail("no landing fell into the table in 30 seeds")


def test_deterministic_result_file(tmp_path):
    doc = scene_doc(chairs=[("c1", [2.0, 3.0])], sigma=0.15)
    (tmp_path / "scene.json").write_text(json.dumps(doc))
    plan = {
        "format": "s3o-plan/1",
        "steps": [{"action": "goto", "pose": [3.5, 3.0, 0.0], "location": "l1"}, {"action": "pickup", "object": "cup"}],
    }
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    outs = []
    for k in range(2):
        out = tmp_path / f"r{k}.json"
        assert (
            main(
                [
                    str(tmp_path / "plan.json"),
                    "--scene",
                    str(tmp_path / "scene.json"),
                    "--seed",
                    "3",
                    "--out",
                    str(out),
                    "--trace",
                    str(tmp_path / "t.png"),
                    "--profile",
                    "kinematic",
                ]
            )
            == 0
        )
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    doc_r = json.loads(outs[0])
    assert set(doc_r) == {
        "format",
        "collected",
        "failed",
        "completion",
        "success",
        "execution_time_s",
        "navigation_time_s",
        "replans",
        "events",
        "seed",
    }
    assert ExecutionResult.from_json(doc_r).seed == 3
    assert (tmp_path / "t.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    "steps, message",
    [
        (
            [{"action": "goto", "pose": [1, 1, 0]}, {"action": "pickup", "object": "x"}],
            "steps[1].object: no object 'x' in the scene",
        ),
        ([{"action": "goto", "pose": [9, 1, 0]}], "steps[0].pose:"),
        ([{"action": "goto", "pose": [1, 1]}], "steps[0].pose:"),
        ([{"action": "fly"}], "steps[0].action:"),
        ("nope", "steps:"),
    ],
)
def test_bad_plans_exit_2_naming_the_step(tmp_path, capsys, steps, message):
    (tmp_path / "scene.json").write_text(json.dumps(scene_doc()))
    (tmp_path / "plan.json").write_text(json.dumps({"steps": steps}))
    assert main([str(tmp_path / "plan.json"), "--scene", str(tmp_path / "scene.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
