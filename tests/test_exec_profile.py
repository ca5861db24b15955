"""The faithful time model against closed-form computations written out here, and the
navigation-stack failure rules (goal unreachable -> no pick attempt)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from s3o_compile.scene import Scene
from s3o_compile.world.geodesic import geodesic
from s3o_compile.world.maps import navigation_map
from s3o_exec.cli_exec import main
from s3o_exec.dart_world import DartWorld
from s3o_exec.executor import ExecConfig, Executor
from s3o_exec.profile import FAITHFUL, KINEMATIC, PROFILES
from s3o_exec.result import ExecutionResult
from s3o_ground.plan import GroundedStep

# The faithful profile's sourced numbers, restated (a change of default must change this test).
V, A = 0.4, 0.3  # m/s (the paper's v = robot.speed), m/s^2 (stretch_body base max accel)
W, ALPHA = 1.0, 3.2  # rad/s, rad/s^2 (ROS base_local_planner max_vel_theta, acc_lim_theta)
GAMMA = 20.0  # s per goto (the paper's gamma)
FAITH = ExecConfig(profile=FAITHFUL)


def rest_to_rest(d: float, vmax: float, acc: float) -> float:
    """Accelerate at `acc`, cruise at `vmax`, decelerate: the area under the speed curve is d."""
    t_ramp = vmax / acc
    if acc * t_ramp * t_ramp >= d:  # the two ramps alone cover d: triangle, peak speed sqrt(d*acc)
        return 2 * math.sqrt(d / acc)
    return 2 * t_ramp + (d - acc * t_ramp * t_ramp) / vmax


def scene(tables=None, objects=(("cup", [4.2, 3.0]),), start=(0.5, 3.0, 0.0), chairs=(), sigma=0.0) -> Scene:
    return Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "t",
            "workspace": {"min": [0, 0], "max": [6, 6]},
            "robot": {"start": list(start)},
            "tables": tables or [{"id": "t1", "center": [4.5, 3.0], "size": [0.8, 0.8], "yaw": 0.0, "height": 0.75}],
            "obstacles": [
                {"id": cid, "center": list(c), "size": [0.45, 0.45], "yaw": 0.0, "height": 0.9} for cid, c in chairs
            ],
            "objects": [{"id": oid, "position": p} for oid, p in objects],
            "params": {"nav_noise_sigma": sigma},
        }
    )


def test_rest_to_rest_reference_is_right() -> None:
    # integrate the speed profile numerically for both shapes
    for d in (0.1, 3.0):
        t_end = rest_to_rest(d, V, A)
        ts = np.linspace(0.0, t_end, 200_001)
        v = np.minimum.reduce([A * ts, np.full_like(ts, V), A * (t_end - ts)])
        assert np.trapezoid(v, ts) == pytest.approx(d, rel=1e-4)


def test_straight_goto_accelerates_and_brakes() -> None:
    r, _ = Executor(scene(), FAITH).run([GroundedStep("goto", pose=(3.5, 3.0, 0.0))], seed=0)
    assert r.navigation_time_s == pytest.approx(GAMMA + rest_to_rest(3.0, V, A), abs=1e-6)
    assert r.execution_time_s == pytest.approx(r.navigation_time_s)
    # a short goto never reaches v: a triangle profile
    r, _ = Executor(scene(), FAITH).run([GroundedStep("goto", pose=(0.6, 3.0, 0.0))], seed=0)
    assert r.navigation_time_s == pytest.approx(GAMMA + 2 * math.sqrt(0.1 / A), abs=1e-6)
    assert r.profile == "faithful" and r.mode == "open-loop"


def test_goto_with_one_corner_turns_in_place_twice() -> None:
    tables = [{"id": "bar", "center": [2.0, 3.5], "size": [4.0, 0.4], "yaw": 0.0, "height": 0.75}]
    s = scene(tables=tables, objects=(("cup", [2.0, 3.5]),), start=(1.0, 2.5, 0.0))
    path = geodesic(navigation_map(s)).path(np.array([1.0, 2.5]), np.array([5.0, 5.0]))
    assert len(path) == 4  # one corner, round the bar's east end: its chamfer's two ends
    legs = np.diff(path, axis=0)
    headings = np.concatenate([[0.0], np.arctan2(legs[:, 1], legs[:, 0])])
    final = 1.5  # goal yaw (beyond the yaw goal tolerance of the last leg's heading, ~1.23)
    expected = GAMMA + rest_to_rest(abs(final - headings[-1]), W, ALPHA)
    for turn, leg in zip(np.diff(headings), legs):
        expected += rest_to_rest(abs(turn), W, ALPHA) + rest_to_rest(math.hypot(*leg), V, A)
    r, _ = Executor(s, FAITH).run([GroundedStep("goto", pose=(5.0, 5.0, final))], seed=0)
    assert r.navigation_time_s == pytest.approx(expected, abs=1e-3)  # the corner is a 5 cm waypoint: heading to 1e-3
    # the kinematic profile charges the driven length only
    rk, _ = Executor(s, ExecConfig(profile=KINEMATIC)).run([GroundedStep("goto", pose=(5.0, 5.0, final))], seed=0)
    length = float(np.hypot(*legs.T).sum())
    assert rk.navigation_time_s == pytest.approx(length / V, rel=1e-6)


def test_rotation_to_the_final_yaw() -> None:
    r, _ = Executor(scene(), FAITH).run([GroundedStep("goto", pose=(0.5, 3.0, math.pi / 2))], seed=0)
    assert r.navigation_time_s == pytest.approx(GAMMA + (math.pi / 2) / W + W / ALPHA, abs=1e-6)
    # within the yaw goal tolerance (0.05 rad) the base does not turn
    r, _ = Executor(scene(), FAITH).run([GroundedStep("goto", pose=(0.5, 3.0, 0.04))], seed=0)
    assert r.navigation_time_s == pytest.approx(GAMMA, abs=1e-9)


def test_pick_time_follows_the_arm_joints() -> None:
    s = scene()
    r, _ = Executor(s, FAITH).run(
        [GroundedStep("goto", pose=(3.5, 3.0, 0.0)), GroundedStep("pickup", object="cup")], seed=0
    )
    assert r.collected == ("cup",)
    # base at (3.5, 3.0) facing the cup 0.7 m away on a 0.75 m table; the robot model: lift
    # travels at 1.0 m and picks at table + 0.11 m, the boom's fixed part is 0.8 * radius =
    # 0.24 m so the stages extend 0.46 m, the wrist unfolds pi/2; no base turn (turret 0).
    # stretch_body defaults: lift 0.11 m/s, 0.2 m/s^2; arm 0.14 m/s, 0.14 m/s^2; wrist yaw 2 rad/s, 3 rad/s^2.
    arm = 2 * (
        rest_to_rest(1.0 - 0.86, 0.11, 0.2) + rest_to_rest(0.7 - 0.24, 0.14, 0.14) + rest_to_rest(math.pi / 2, 2.0, 3.0)
    )
    assert r.execution_time_s - r.navigation_time_s == pytest.approx(arm, abs=1e-6)
    # from a base turned away by 90 degrees the base also turns the arm out and back
    r2, _ = Executor(s, FAITH).run(
        [GroundedStep("goto", pose=(3.5, 3.0, math.pi / 2)), GroundedStep("pickup", object="cup")], seed=0
    )
    turn = 2 * rest_to_rest(math.pi / 2, W, ALPHA)
    assert r2.execution_time_s - r2.navigation_time_s == pytest.approx(arm + turn, abs=1e-6)


def test_unreachable_goal_skips_the_pick(monkeypatch: pytest.MonkeyPatch) -> None:
    # an unmapped chair stands on the planned pose: once sensed, the goal is inside it
    s = scene(chairs=[("c1", [3.5, 3.0])])
    calls: list[str] = []
    original = DartWorld.pick

    def counting(self, object_id, base=None):
        calls.append(object_id)
        return original(self, object_id, base)

    monkeypatch.setattr(DartWorld, "pick", counting)
    plan = [GroundedStep("goto", pose=(3.5, 3.0, 0.0)), GroundedStep("pickup", object="cup")]
    r, trace = Executor(s, FAITH).run(plan, seed=0)
    assert calls == []  # no pick attempted from wherever the base stopped
    assert trace.unreachable == [(3.5, 3.0)]  # drawn as a red cross
    assert r.failed == {"cup": "skipped"} and r.skipped == ("cup",) and r.completion == 0.0
    events = [e["event"] for e in r.events]
    assert "goal unreachable" in events and "arrived" not in events
    pick = [e for e in r.events if e["event"] == "pickup"][0]
    assert pick["reason"] == "skipped" and pick["t"] == r.execution_time_s  # no time charged for the skipped pick
    # the original model tries the pick from where the base stopped
    rk, _ = Executor(s, ExecConfig(profile=KINEMATIC)).run(plan, seed=0)
    assert calls == ["cup"] and rk.failed["cup"] != "skipped"


def test_blocked_landing_within_tolerance_is_recovered_or_given_up() -> None:
    s = scene(sigma=0.3)
    ex = Executor(s, FAITH)
    outcomes = set()
    for seed in range(40):
        r, trace = ex.run([GroundedStep("goto", pose=(3.78, 3.0, 0.0))], seed=seed)
        events = [e["event"] for e in r.events]
        if "blocked" not in events:
            continue
        landing = np.asarray([3.78, 3.0]) + np.random.default_rng(seed).normal(0.0, 1.0, 2) * 0.3
        x, y = trace.landings[-1]
        assert not ex.world.base_collides(x, y)
        if "goal unreachable" in events:
            outcomes.add("gave up")
            assert math.hypot(x - landing[0], y - landing[1]) > FAITHFUL.xy_goal_tolerance
        else:
            outcomes.add("arrived")
            assert math.hypot(x - landing[0], y - landing[1]) <= FAITHFUL.xy_goal_tolerance + 1e-9
    assert outcomes  # some landing fell into the table


def test_cli_profiles_in_help_and_result(tmp_path, capsys) -> None:
    assert main(["--help"]) == 0
    text = capsys.readouterr().out
    for name in PROFILES:
        assert name in text
    assert "3.2 rad/s2" in text and "0.11 m/s" in text
    doc = {
        "format": "s3o-scene/1",
        "name": "t",
        "workspace": {"min": [0, 0], "max": [6, 6]},
        "robot": {"start": [0.5, 3.0, 0.0]},
        "tables": [{"id": "t1", "center": [4.5, 3.0], "size": [0.8, 0.8], "yaw": 0.0, "height": 0.75}],
        "objects": [{"id": "cup", "position": [4.2, 3.0]}],
        "params": {"nav_noise_sigma": 0.0},
    }
    (tmp_path / "scene.json").write_text(json.dumps(doc))
    (tmp_path / "plan.json").write_text(
        json.dumps({"steps": [{"action": "goto", "pose": [3.5, 3.0, 0.0]}, {"action": "pickup", "object": "cup"}]})
    )
    out = tmp_path / "r.json"
    assert main([str(tmp_path / "plan.json"), "--scene", str(tmp_path / "scene.json"), "--out", str(out)]) == 0
    r = ExecutionResult.from_json(json.loads(out.read_text()))
    assert r.profile == "faithful" and r.execution_time_s > GAMMA + rest_to_rest(3.0, V, A)
    assert main([str(tmp_path / "plan.json"), "--scene", str(tmp_path / "scene.json"), "--profile", "nope"]) == 2
    assert "--profile" in capsys.readouterr().err
    assert main([str(tmp_path / "plan.json"), "--scene", str(tmp_path / "scene.json"), "--closed-loop"]) == 2
    assert "--domains" in capsys.readouterr().err


def test_manipulation_time_only_with_the_kinematic_profile(tmp_path, capsys) -> None:
    doc = {
        "format": "s3o-scene/1",
        "name": "t",
        "workspace": {"min": [0, 0], "max": [6, 6]},
        "robot": {"start": [0.5, 3.0, 0.0]},
        "tables": [{"id": "t1", "center": [4.5, 3.0], "size": [0.8, 0.8], "yaw": 0.0, "height": 0.75}],
        "objects": [{"id": "cup", "position": [4.2, 3.0]}],
        "params": {"nav_noise_sigma": 0.0},
    }
    (tmp_path / "scene.json").write_text(json.dumps(doc))
    (tmp_path / "plan.json").write_text(
        json.dumps({"steps": [{"action": "goto", "pose": [3.5, 3.0, 0.0]}, {"action": "pickup", "object": "cup"}]})
    )
    args = [str(tmp_path / "plan.json"), "--scene", str(tmp_path / "scene.json"), "--manipulation-time", "2"]
    assert main(args) == 2
    assert "--manipulation-time" in capsys.readouterr().err
    out = tmp_path / "r.json"
    assert main(args + ["--profile", "kinematic", "--out", str(out)]) == 0
    assert json.loads(out.read_text())["execution_time_s"] == pytest.approx(3.0 / V + 2.0)
