"""Execution with URDF robots (issue 22 item 3): the executor drives TIAGo / PR2 / UR5-RMP110 in
DART with their base footprint (a polygon: the heading matters), their arm paths planned on
what the robot knows and re-checked against the true world (an unmapped chair across the arm's
path fails the pick), manipulation times from the planned arm paths, and `--robot` on
`s3o run`, `s3o-exec` and `s3o eval` (one-line errors)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from s3o_compile.robot.packages import example_robot_data_dir  # noqa: E402

if example_robot_data_dir() is None:
    pytest.skip("the optional extra 'robots' (example-robot-data) is not installed", allow_module_level=True)

from s3o_compile.robot import load_robot  # noqa: E402
from s3o_compile.scene import Scene  # noqa: E402
from s3o_exec.executor import ExecConfig, Executor  # noqa: E402
from s3o_exec.profile import PROFILES  # noqa: E402
from s3o_exec.robot_choice import apply_robot  # noqa: E402
from s3o_ground.plan import GroundedStep  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
TWO_CUPS = ROOT / "examples" / "scenes" / "two-cups.json"


def room(
    obstacles: list[dict], objects: list[dict] | None = None, robot: str = "tiago", start=(1.0, 2.0, 0.0)
) -> Scene:
    """A 6 x 4 m room with one 0.75 m table at (4.5, 2), noise-free landing, `robot`."""
    doc = {
        "format": "s3o-scene/1",
        "name": "room",
        "workspace": {"min": [0.0, 0.0], "max": [6.0, 4.0]},
        "robot": {"start": list(start), "model": robot},
        "tables": [{"id": "t", "center": [4.5, 2.0], "size": [0.8, 1.2], "yaw": 0.0, "height": 0.75}],
        "objects": objects if objects is not None else [{"id": "cup", "position": [4.2, 2.0]}],
        "obstacles": obstacles,
        "params": {"nav_noise_sigma": 0.0},
    }
    return Scene.from_json(doc)


def pick_from(scene: Scene, pose: tuple[float, float, float], sensing: float = 1.5):
    steps = [GroundedStep("goto", pose=pose), GroundedStep("pickup", object="cup")]
    ex = Executor(scene, ExecConfig(profile=PROFILES["faithful"], sensing_range=sensing))
    return ex.run(steps, seed=0)[0]


def grasp_pose(scene: Scene) -> tuple[float, float, float]:
    """A base pose facing the cup from which the robot picks it in the chair-free world: the
    nearest of a few distances within its reach envelope where the pick succeeds."""
    env = scene.robot.description.envelope(0.75)
    near = max(env.r_min, scene.robot.radius + 0.12)  # the base clear of the table edge at x = 4.1
    for k in range(12):
        d = near + (env.r_max - near) * k / 12
        pose = (4.2 - d, 2.0, 0.0)
        if pick_from(scene, pose).collected == ("cup",):
            return pose
    raise AssertionError(f"{scene.robot.model} picks the cup from no distance in [{near:.2f}, {env.r_max:.2f}] m")


# -- the arm path against the true world ------------------------------------------------------


@pytest.mark.parametrize("robot", ["ur5-rmp110", "tiago", "pr2"])
def test_an_unmapped_chair_across_the_arm_path_fails_the_pick_and_moving_it_away_succeeds(robot: str) -> None:
    free = room([], robot=robot)
    pose = grasp_pose(free)
    assert pick_from(free, pose).collected == ("cup",)
    # a tall unmapped chair between the base front and the table edge: not touching the base,
    # across the arm's way to the cup; the robot does not sense it (sensing range 0)
    x_front = pose[0] + max(x for x, _ in free.robot.description.footprint)
    gap = 4.1 - x_front
    assert gap > 0.06
    chair = {"id": "chair", "center": [x_front + gap / 2, 2.0], "size": [gap - 0.04, 0.6], "yaw": 0.0, "height": 1.2}
    blocked = room([{**chair, "mapped": False}], robot=robot)
    result = pick_from(blocked, pose, sensing=0.0)
    assert result.collected == ()
    assert result.failed["cup"] in ("collision", "no arm path", "ik failure")
    moved = room([{**chair, "center": [1.0, 3.5], "mapped": False}], robot=robot)
    assert pick_from(moved, pose, sensing=0.0).collected == ("cup",)


@pytest.mark.parametrize("robot", ["ur5-rmp110", "tiago", "pr2"])
def test_pick_time_is_the_planned_arm_paths_duration(robot: str) -> None:
    scene = room([], robot=robot)
    pose = grasp_pose(scene)
    ex = Executor(scene, ExecConfig(profile=PROFILES["faithful"]))
    result, _ = ex.run([GroundedStep("goto", pose=pose), GroundedStep("pickup", object="cup")], seed=0)
    # the base may first turn the cup to its arm's bearing (a `turn` event with the new pose)
    before = [e for e in result.events if e["event"] in ("arrived", "turn")][-1]
    pickup = next(e for e in result.events if e["event"] == "pickup")
    assert pickup["ok"]
    ex.world.reset()
    outcome = ex.world.pick("cup", tuple(before["pose"]))
    assert outcome.ok and outcome.duration_s is not None and outcome.duration_s > 0
    assert pickup["t"] - before["t"] == pytest.approx(outcome.duration_s, abs=1e-9)
    # kinematic keeps its constant per attempt
    kin = Executor(scene, ExecConfig(profile=PROFILES["kinematic"]))
    r2, _ = kin.run([GroundedStep("goto", pose=pose), GroundedStep("pickup", object="cup")], seed=0)
    a2 = next(e for e in r2.events if e["event"] == "arrived")
    p2 = next(e for e in r2.events if e["event"] == "pickup")
    assert p2["t"] - a2["t"] == pytest.approx(PROFILES["kinematic"].manipulation_time_s)


# -- the base footprint is a polygon ----------------------------------------------------------


def test_the_footprint_polygon_decides_a_landing_that_a_radius_would_not() -> None:
    """PR2's square base fits between two unmapped posts heading along the gap, not turned by 45
    degrees (its corners stick out): the final turn to the goal yaw is checked, and the landing
    fails (`goal unreachable`) where a disc of the inscribed radius would have fitted."""
    desc = load_robot("pr2")
    half = max(abs(y) for _, y in desc.footprint)  # half-width of the square base
    corner = desc.footprint_radius
    assert corner > half + 0.08  # a square: the diagonal stands out
    inner = half + (corner - half) / 2  # posts' inner faces: between the half-width and the corner
    posts = [
        {"id": f"post-{k}", "center": [3.0, 2.0 + s * (inner + 0.05)], "size": [0.1, 0.1], "yaw": 0.0, "height": 1.5}
        for k, s in (("a", 1), ("b", -1))
    ]
    scene = room([{**p, "mapped": False} for p in posts], robot="pr2", objects=[{"id": "cup", "position": [4.2, 2.0]}])
    ex = Executor(scene, ExecConfig(profile=PROFILES["faithful"], sensing_range=0.0))
    straight, _ = ex.run([GroundedStep("goto", pose=(3.0, 2.0, 0.0))], seed=0)
    assert [e["event"] for e in straight.events][-1] == "arrived"
    turned, _ = ex.run([GroundedStep("goto", pose=(3.0, 2.0, math.pi / 4))], seed=0)
    events = [e["event"] for e in turned.events]
    assert "blocked" in events and events[-1] == "goal unreachable"
    # the same turn on open floor is fine
    open_floor, _ = ex.run([GroundedStep("goto", pose=(2.0, 1.0, math.pi / 4))], seed=0)
    assert [e["event"] for e in open_floor.events][-1] == "arrived"


@pytest.mark.parametrize(("gap", "sensed"), [(0.5, True), (1.15, False)])
def test_a_turn_in_place_at_a_path_corner_is_swept_against_unmapped_chairs(gap: float, sensed: bool) -> None:
    """PR2's square base turns by 90 degrees where it starts a leg; a post beside it, farther
    than the half-width (free at both headings) but nearer than the corner, is touched only at
    45 degrees on the way: the robot senses it before it turns and replans. A post beyond the
    corner's reach is not reported."""
    desc = load_robot("pr2")
    half = max(abs(y) for _, y in desc.footprint)
    corner = desc.footprint_radius
    face = half + gap * (corner - half)  # the post's face: between the half-width and the corner
    post = {"id": "post", "center": [2.0 + face + 0.05, 1.0], "size": [0.1, 0.1], "yaw": 0.0, "height": 1.5}
    scene = room([{**post, "mapped": False}], robot="pr2", start=(1.0, 1.0, 0.0))
    ex = Executor(scene, ExecConfig(profile=PROFILES["faithful"], sensing_range=1.5))
    steps = [GroundedStep("goto", pose=(2.0, 1.0, 0.0)), GroundedStep("goto", pose=(2.0, 3.0, math.pi / 2))]
    r, _ = ex.run(steps, seed=0)
    events = [e for e in r.events if e["event"] == "sensed"]
    assert bool(events) == sensed, r.events
    if sensed:
        assert events[0]["obstacles"] == ["post"] and events[0]["at"] == pytest.approx([2.0, 1.0])


# -- --robot on the commands ------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv",
    [
        ["run", str(TWO_CUPS), "--method", "s3o-grop*", "--iterations", "1", "--robot", "no-such-robot"],
        ["eval", "--tasks", "1", "--robot", "no-such-robot"],
        ["run", str(TWO_CUPS), "--method", "s3o-grop*", "--iterations", "1", "--robot", "missing/robot.json"],
    ],
)
def test_a_bad_robot_is_one_error_line(argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from s3o_exec.cli import main

    code = main([*argv, "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and err.startswith("error: --robot: "), err
    assert not (tmp_path / "out").exists()


def test_exec_robot_option_overrides_the_scene(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from s3o_exec.cli_exec import main

    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"steps": [{"action": "goto", "pose": [1.0, 1.6, 0.0]}]}))
    assert main([str(plan), "--scene", str(TWO_CUPS), "--robot", "nope", "--out", str(tmp_path / "r.json")]) == 2
    assert "--robot:" in capsys.readouterr().err
    assert main([str(plan), "--scene", str(TWO_CUPS), "--robot", "tiago", "--out", str(tmp_path / "r.json")]) == 0
    line = capsys.readouterr().out
    assert line.startswith("two-cups (tiago): ")


def test_apply_robot_changes_only_the_robot() -> None:
    from s3o_compile.scene import load_scene

    scene = load_scene(TWO_CUPS)
    assert apply_robot(scene, None) is scene
    tiago = apply_robot(scene, "tiago")
    assert tiago.robot.model == "tiago" and tiago.robot.description is not None
    assert tiago.robot.reach == pytest.approx(tiago.robot.description.reach)
    assert (tiago.tables, tiago.objects, tiago.obstacles, tiago.robot.start) == (
        scene.tables,
        scene.objects,
        scene.obstacles,
        scene.robot.start,
    )


# -- tidy tasks and the closed loop -----------------------------------------------------------


@pytest.mark.parametrize("robot", ["ur5-rmp110", "tiago", "pr2"])
def test_a_gripped_object_rides_on_the_tip_link_and_is_placed(robot: str) -> None:
    scene = room([], robot=robot)
    pose = grasp_pose(scene)
    doc = scene.to_json()
    doc["goal"] = {"place": [{"object": "cup", "at": [4.2, 2.3]}]}
    tidy = Scene.from_json(doc)
    ex = Executor(tidy, ExecConfig(profile=PROFILES["faithful"]))
    steps = [
        GroundedStep("goto", pose=pose),
        GroundedStep("pick", object="cup"),
        GroundedStep("goto", pose=(pose[0], 2.3, 0.0)),
        GroundedStep("place", object="cup"),
    ]
    result, _ = ex.run(steps[:2], seed=0)
    assert ex.world.gripped == "cup"
    # in the travel configuration the cup hangs at the gripper, off its table and above the base
    held = ex.world.object_position("cup")
    assert math.hypot(held[0] - 4.2, held[1] - 2.0) > 0.05 or held[2] > 0.75 + 0.1
    result, _ = ex.run(steps, seed=0)
    assert result.goals == {"cup": "placed"}
    assert result.place_error_m["cup"] <= tidy.robot.place_tolerance
    place = next(e for e in result.events if e["event"] == "place")
    arrived = [e for e in result.events if e["event"] == "arrived"][-1]
    assert place["t"] > arrived["t"]  # the place's arm path is timed


def test_closed_loop_runs_with_a_urdf_robot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from s3o_exec.cli import main

    out = tmp_path / "run"
    argv = ["run", str(TWO_CUPS), "--robot", "ur5-rmp110", "--method", "s3o-grop*", "--iterations", "3"]
    assert main([*argv, "--seed", "3", "--closed-loop", "--out", str(out)]) == 0
    line = capsys.readouterr().out
    assert line.startswith("two-cups (ur5-rmp110) s3o-grop*: ") and "closed loop" in line
    result = json.loads((out / "result.json").read_text())
    assert result["mode"] == "closed-loop"
    compiled = json.loads((out / "domains" / "two-cups" / "scene.json").read_text())
    assert compiled["robot"]["model"] == "ur5-rmp110"
    assert json.loads((out / "domains" / "two-cups" / "manifest.json").read_text())["feasibility"] == "geometric"


def test_eval_runs_every_task_with_the_robot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from s3o_exec.cli import main

    out = tmp_path / "ev"
    argv = ["eval", "--tasks", "1", "--methods", "s3o-grop*", "--executions", "1", "--iterations", "1"]
    assert main([*argv, "--robot", "ur5-rmp110", "--workers", "1", "--no-progress", "--out", str(out)]) == 0
    settings = json.loads((out / "config.json").read_text())["settings"]
    assert settings["robot"] == "ur5-rmp110" and settings["feasibility"] == "geometric"
    rows = (out / "results.csv").read_text().splitlines()
    assert len(rows) == 2 and ",ok," in rows[1]
    assert "URDF robot `ur5-rmp110`" in (out / "report.md").read_text()
    # an evaluation of the built-in robot keeps its config.json (no robot key)
    from s3o_exec.evaluation.jobs import Settings

    assert "robot" not in Settings().to_json()


def test_the_base_turns_the_target_to_its_arms_bearing_before_a_pick() -> None:
    """PR2's right arm reaches 0.92 m only to its right: from a base facing the cup DART's IK
    fails; the executor first turns the base (a timed `turn` event) so that the cup lies at the
    envelope's bearing for 0.92 m, and the pick succeeds."""
    from s3o_exec.dart_world import DartWorld

    scene = room([], robot="pr2")
    pose = (4.2 - 0.92, 2.0, 0.0)
    assert DartWorld(scene).pick("cup", pose).reason == "ik failure"
    result = pick_from(scene, pose)
    assert result.collected == ("cup",)
    turn = next(e for e in result.events if e["event"] == "turn")
    arrived = next(e for e in result.events if e["event"] == "arrived")
    bearing = load_robot("pr2").envelope(0.75).bearing_for(4.2 - pose[0])
    assert turn["ok"] and turn["pose"][2] == pytest.approx(-bearing)  # the cup dead ahead at (4.2, 2.0)
    assert turn["t"] > arrived["t"]
