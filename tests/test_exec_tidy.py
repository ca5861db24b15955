"""DART execution of tidy plans: carrying in the hand, placing by IK, refusals, unloading,
per-goal outcomes and completion (hand-written scenes and s3o-plan/1 steps)."""

from __future__ import annotations

import copy
import json
import math
from typing import Any

import numpy as np
import pytest
from shapely.geometry import Point

from s3o_compile.errors import InputError
from s3o_compile.scene import Scene
from s3o_exec.cli_exec import main
from s3o_exec.dart_world import GRASP_OFFSET, PLACE_HOVER
from s3o_exec.executor import ExecConfig, Executor
from s3o_exec.manipulation import drop_point
from s3o_exec.profile import FAITHFUL, KINEMATIC, trapezoid
from s3o_exec.result import GOAL_OUTCOMES, ExecutionResult
from s3o_exec.robot_model import HAND_LENGTH, HOME_LIFT, OBJECT_HEIGHT, WRIST_STOW_YAW, arm_height
from s3o_ground.plan import read_steps

KIN = ExecConfig(profile=KINEMATIC)  # 5 s per manipulation attempt: times are easy to predict
TABLE_H = 0.75
TARGET = (5.8, 2.9)  # the apple's place target on t2
L1 = [2.1, 2.2, math.pi / 2]  # below t1: can-a and the apple within reach
L2 = [6.0, 2.2, math.pi / 2]  # below t2: can-b and the target within reach
FAR = [2.1, 1.2, math.pi / 2]  # 1.8 m from the apple: out of reach

DOC: dict[str, Any] = {
    "format": "s3o-scene/1",
    "name": "tidy-t",
    "workspace": {"min": [0, 0], "max": [8, 6]},
    "robot": {"start": [0.8, 0.8, 0.0], "capacity": 1},
    "tables": [
        {"id": "t1", "center": [2.0, 3.0], "size": [1.0, 0.8], "yaw": 0.0, "height": TABLE_H},
        {"id": "t2", "center": [6.0, 3.0], "size": [1.0, 0.8], "yaw": 0.0, "height": TABLE_H},
    ],
    "obstacles": [
        {"id": "chair", "center": [7.0, 5.0], "size": [0.45, 0.45], "yaw": 0.0, "height": 0.9, "mapped": True}
    ],
    "objects": [
        {"id": "apple", "position": [2.3, 3.0]},
        {"id": "can-a", "position": [1.9, 2.9]},
        {"id": "can-b", "position": [6.2, 2.8]},
    ],
    "goal": {"collect": ["can-a", "can-b"], "place": [{"object": "apple", "at": list(TARGET)}]},
    "drop_off": "t2",
    "params": {"nav_noise_sigma": 0.0},
}


def goto(pose: list[float], loc: str) -> dict[str, Any]:
    return {"action": "goto", "pose": pose, "to": loc}


def act(action: str, obj: str | None = None, loc: str = "l1") -> dict[str, Any]:
    return {"action": action, "location": loc} | ({} if obj is None else {"object": obj})


FULL = [
    goto(L1, "l1"),
    act("pickup", "can-a"),
    act("pick", "apple"),
    goto(L2, "l2"),
    act("place", "apple", "l2"),
    act("unload", loc="l2"),
    act("pickup", "can-b", "l2"),
]


@pytest.fixture(scope="module")
def scene() -> Scene:
    return Scene.from_json(DOC)


@pytest.fixture(scope="module")
def kin(scene: Scene) -> Executor:
    return Executor(scene, KIN)


@pytest.fixture(scope="module")
def full_run(scene: Scene, kin: Executor) -> tuple[ExecutionResult, np.ndarray, np.ndarray]:
    """The whole tidy plan, kinematic profile; also where DART left the apple and can-a."""
    result, _ = kin.run(read_steps({"steps": FULL}, scene), seed=0)
    return result, kin.world.object_position("apple"), kin.world.object_position("can-a")


def run(ex: Executor, steps: list[dict[str, Any]], seed: int = 0) -> ExecutionResult:
    return ex.run(read_steps({"steps": steps}, ex.scene), seed=seed)[0]


def events(result: ExecutionResult, kind: str) -> list[dict[str, Any]]:
    return [e for e in result.events if e["event"] == kind]


def test_place_within_tolerance_succeeds_and_reports_the_error(full_run):
    result, apple, _ = full_run
    assert result.placed == ("apple",)
    assert result.goals == {"apple": "placed", "can-a": "collected", "can-b": "collected"}
    assert result.success and result.completion == 1.0
    # the apple rests on t2's top at the target (independent: DART's own object pose)
    assert apple[2] == pytest.approx(TABLE_H + OBJECT_HEIGHT / 2)
    error = math.hypot(apple[0] - TARGET[0], apple[1] - TARGET[1])
    assert error <= DOC["robot"].get("place_tolerance", 0.10)
    assert result.place_error_m == {"apple": pytest.approx(error, abs=1e-6)}
    (place,) = events(result, "place")
    assert place["ok"] and place["within"] and place["error_m"] == pytest.approx(error, abs=1e-6)


def test_kinematic_times_count_every_manipulation(full_run):
    result, _, _ = full_run
    # 5 manipulations of 5 s each (pickup, pick, place, unload, pickup) plus driving
    assert result.execution_time_s == pytest.approx(result.navigation_time_s + 5 * 5.0)


def test_unload_empties_the_bin_onto_the_drop_off(full_run, scene):
    result, _, can_a = full_run
    (unload,) = events(result, "unload")
    assert unload["ok"] and unload["objects"] == ["can-a"]
    assert [e["bin"] for e in events(result, "pickup")] == [1, 1]  # capacity 1: emptied in between
    assert result.collected == ("can-a", "can-b")  # unloaded objects still count as collected
    point = drop_point(scene.table("t2"), (L2[0], L2[1]))
    assert scene.table("t2").footprint().buffer(-0.04).contains(Point(point))
    assert np.allclose(can_a, [point[0], point[1], TABLE_H + OBJECT_HEIGHT / 2])


def test_pickup_refused_when_the_bin_is_full(kin):
    result = run(kin, [goto(L1, "l1"), act("pickup", "can-a"), goto(L2, "l2"), act("pickup", "can-b", "l2")])
    last = events(result, "pickup")[-1]
    assert last == {"t": last["t"], "step": 3, "event": "pickup", "object": "can-b", "ok": False, "reason": "bin full"}
    assert last["t"] == events(result, "arrived")[-1]["t"]  # refused: no arm motion, no time
    assert result.failed == {"can-b": "bin full"}
    assert result.goals == {"apple": "unplanned", "can-a": "collected", "can-b": "refused"}
    assert result.completion == pytest.approx(1 / 3)


def test_pick_and_pickup_refused_when_the_gripper_is_full(kin):
    result = run(kin, [goto(L1, "l1"), act("pick", "apple"), act("pickup", "can-a"), act("unload")])
    (pickup,) = events(result, "pickup")
    assert pickup["reason"] == "gripper full" and not pickup["ok"]
    (unload,) = events(result, "unload")
    assert unload["reason"] == "gripper full"
    assert result.goals == {"apple": "held", "can-a": "refused", "can-b": "unplanned"}
    assert result.execution_time_s == pytest.approx(result.navigation_time_s + 5.0)  # only the pick moved the arm


def test_carried_object_moves_with_the_hand(kin):
    run(kin, [goto(L1, "l1"), act("pick", "apple"), goto(L2, "l2")])
    world = kin.world
    assert world.gripped == "apple"
    grip = world.gripper_frame()
    apple = world.object_position("apple")
    # under the gripper frame (z down) by GRASP_OFFSET, i.e. straight below it in the travel pose
    assert np.allclose(apple, grip.translation() + grip.rotation() @ np.array([0.0, 0.0, GRASP_OFFSET]))
    assert math.hypot(apple[0] - L2[0], apple[1] - L2[1]) < kin.scene.robot.radius  # it left t1 with the base
    assert apple[2] == pytest.approx(HOME_LIFT - HAND_LENGTH - GRASP_OFFSET)  # boom at HOME_LIFT, hand down
    world.set_base(4.0, 1.0, 0.0)  # moving the base moves it
    assert math.hypot(*(world.object_position("apple")[:2] - np.array([4.0, 1.0]))) < kin.scene.robot.radius


def test_carried_object_is_collision_checked(kin):
    run(kin, [goto(L1, "l1"), act("pick", "apple")])
    world = kin.world
    # in the travel pose the apple hangs 0.89-0.95 m high, above the 0.75 m tables but not
    # the 0.9 m chair: base 0.25 m short of the chair's edge, hand towards it or away
    assert world.carried_collides(7.0, 4.525, math.pi / 2)
    assert not world.carried_collides(7.0, 4.525, -math.pi / 2)
    assert not world.carried_collides(2.0, 2.35, math.pi / 2)  # over t1's top: clear


def test_collision_of_the_carried_object_fails_the_place():
    # a mug that stays 5 cm from the target (tolerance 4 cm: a valid scene): the released
    # apple (r = 3 cm) would overlap it, while the hand above the mug's top is clear
    doc = copy.deepcopy(DOC)
    doc["robot"]["place_tolerance"] = 0.04
    doc["objects"].append({"id": "mug", "position": [TARGET[0] + 0.05, TARGET[1]]})
    doc["goal"]["collect"] = ["can-a", "can-b"]
    ex = Executor(Scene.from_json(doc), KIN)
    result = run(ex, FULL[:5])
    (place,) = events(result, "place")
    assert place["ok"] is False and place["reason"] == "object collision"
    assert result.failed == {"apple": "object collision"} and result.goals["apple"] == "failed"
    assert ex.world.gripped == "apple"  # still in the hand
    # without the mug the same steps place it (the collision was the carried object's)
    assert run(Executor(Scene.from_json(DOC), KIN), FULL[:5]).goals["apple"] == "placed"


def test_failed_pick_skips_its_place(kin):
    result = run(kin, [goto(FAR, "l1"), act("pick", "apple"), goto(L2, "l2"), act("place", "apple", "l2")])
    (place,) = events(result, "place")
    assert place["reason"] == "skipped" and not place["ok"]
    assert result.failed == {"apple": "out of reach"} and result.goals["apple"] == "failed"
    assert result.execution_time_s == pytest.approx(result.navigation_time_s + 5.0)  # the place did not run


def test_out_of_reach_place_keeps_the_object_and_counts_completion(kin):
    result = run(kin, [goto(L1, "l1"), act("pick", "apple"), act("pickup", "can-a"), goto(FAR, "l2")])
    assert result.completion == 0.0
    result = run(
        kin,
        [goto(L1, "l1"), act("pickup", "can-a"), act("pick", "apple"), goto(FAR, "l2"), act("place", "apple", "l2")],
    )
    assert result.failed == {"apple": "out of reach"}
    assert result.goals == {"apple": "failed", "can-a": "collected", "can-b": "unplanned"}
    assert result.completion == pytest.approx(1 / 3) and not result.success  # place goals count


def test_unreachable_goal_skips_every_manipulation():
    ex = Executor(Scene.from_json(DOC), ExecConfig(profile=FAITHFUL))
    inside = [2.0, 3.0, 0.0]  # the middle of t1: no free path ends there
    result = run(ex, [goto(inside, "l1"), act("pickup", "can-a"), act("pick", "apple"), goto(L2, "l2"), act("unload")])
    assert result.skipped == ("can-a", "apple")
    assert result.goals == {"apple": "skipped", "can-a": "skipped", "can-b": "unplanned"}
    assert [e["reason"] for e in result.events if e.get("reason") == "skipped"] == ["skipped", "skipped"]
    assert events(result, "unload")[0]["ok"]  # the second goto is reached: the (empty) bin is unloaded


def test_faithful_place_time_follows_the_arm_motions(scene):
    ex = Executor(scene, ExecConfig(profile=FAITHFUL))
    result = run(ex, FULL[:5])
    before, place = [e for e in result.events if e["event"] in ("arrived", "place")][-2:]
    # independent: the joint motions of reaching TARGET from L2 (no turret, lift to the
    # table's arm height, boom out to the target's distance less the fixed boom, wrist unfolded)
    model = ex.world.model
    d = math.hypot(TARGET[0] - L2[0], TARGET[1] - L2[1])
    turret = math.atan2(TARGET[1] - L2[1], TARGET[0] - L2[0]) - L2[2]
    p = FAITHFUL
    expected = 2 * (
        p.turn_time(turret)
        + trapezoid(abs(arm_height(TABLE_H) - HOME_LIFT), p.lift.speed, p.lift.accel)
        + trapezoid(d - model.boom_fixed, p.boom.speed, p.boom.accel)
        + trapezoid(WRIST_STOW_YAW, p.wrist.speed, p.wrist.accel)
    )
    assert place["t"] - before["t"] == pytest.approx(expected, abs=1e-5)
    assert PLACE_HOVER < OBJECT_HEIGHT / 2  # the release drop is small next to the object


def test_same_seed_gives_byte_identical_results():
    doc = copy.deepcopy(DOC)
    doc["params"]["nav_noise_sigma"] = 0.1
    ex = Executor(Scene.from_json(doc), ExecConfig(profile=FAITHFUL))
    steps = read_steps({"steps": FULL}, ex.scene)
    a, b, c = (ex.run(steps, seed=s)[0].dumps() for s in (5, 5, 6))
    assert a == b and a != c
    back = ExecutionResult.from_json(json.loads(a))
    assert back.dumps() == a and set(back.goals.values()) <= set(GOAL_OUTCOMES)


def test_collect_only_results_have_no_tidy_keys():
    doc = copy.deepcopy(DOC)
    doc.pop("drop_off")
    doc["robot"].pop("capacity")
    doc["goal"] = {"collect": ["can-a", "apple"]}
    ex = Executor(Scene.from_json(doc), KIN)
    result = run(ex, [goto(L1, "l1"), {"action": "pickup", "object": "can-a"}, {"action": "pickup", "object": "apple"}])
    legacy = "format collected failed completion success execution_time_s navigation_time_s replans events seed"
    assert set(result.to_json()) == set(legacy.split())  # the document of before tidy tasks
    assert result.collected == ("can-a", "apple") and result.goals is None


@pytest.mark.parametrize(
    "step, message",
    [
        (act("place", "can-a"), "steps[1].object: 'can-a' has no place goal"),
        (act("pick", "can-b"), "steps[1].object: 'can-b' has no place goal"),
        (act("pickup", "apple"), "steps[1].object: 'apple' has a place goal"),
        (act("pickup", "nope"), "steps[1].object: no object 'nope'"),
        ({"action": "pickup", "object": "apple"}, "steps[1].object: 'apple' has a place goal"),
        ({"action": "drop"}, "steps[1].action: expected 'goto', 'pickup', 'pick', 'place' or 'unload', got \"drop\""),
    ],
)
def test_malformed_tidy_steps_are_input_errors(scene, step, message):
    with pytest.raises(InputError, match=message.replace("[", r"\[").replace("]", r"\]")):
        read_steps({"steps": [goto(L1, "l1"), step]}, scene)


def test_unload_needs_a_drop_off():
    doc = copy.deepcopy(DOC)
    doc.pop("drop_off")
    doc["robot"].pop("capacity")
    with pytest.raises(InputError, match=r"steps\[1\].action: unload needs a drop_off"):
        read_steps({"steps": [goto(L1, "l1"), act("unload")]}, Scene.from_json(doc))


def test_cli_runs_a_tidy_plan(tmp_path, capsys):
    (tmp_path / "scene.json").write_text(json.dumps(DOC))
    (tmp_path / "plan.json").write_text(json.dumps({"format": "s3o-plan/1", "steps": FULL}))
    out = tmp_path / "result.json"
    code = main([str(tmp_path / "plan.json"), "--scene", str(tmp_path / "scene.json"), "--out", str(out)])
    assert code == 0
    doc = json.loads(out.read_text())
    assert doc["placed"] == ["apple"] and doc["completion"] == 1.0
    assert "placed 1/1" in capsys.readouterr().out
