"""Reachability maps (`s3o robot calibrate`): deterministic for any worker count, cached by
content hash, in agreement with the executor's own DART picks at held-out poses, and the
geometric model on the map agreeing with Monte-Carlo trials on simple scenes."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("ompl")
from s3o_compile.robot import load_robot  # noqa: E402
from s3o_compile.robot.reachability import (  # noqa: E402
    DEFAULT,
    CalibrationParams,
    ReachabilityMap,
    calibration_key,
    clear_cache,
    find_map,
    stored_map,
)
from s3o_exec.calibrate import calibrate, measure  # noqa: E402

SMALL = CalibrationParams(ring_m=0.15, r_limit=1.2, bearing_step_deg=45.0, bearing_limit_deg=45.0, samples=2)
ROBOT = "ur5-rmp110"  # the fastest arm to solve


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("S3O_CACHE", str(tmp_path / "cache"))
    clear_cache()
    yield tmp_path / "cache"
    clear_cache()


@pytest.mark.slow
def test_calibration_is_deterministic_for_any_worker_count(cache: Path) -> None:
    desc = load_robot(ROBOT)
    one = measure(desc, 0.75, SMALL, workers=1)
    two = measure(desc, 0.75, SMALL, workers=2)
    assert one.trials is not None and one.successes is not None and two.successes is not None
    assert np.array_equal(one.successes, two.successes) and np.array_equal(one.trials, two.trials)
    assert one.successes.sum() > 0 and (one.successes < one.trials).any()  # some reach, not everywhere
    other = measure(desc, 0.75, CalibrationParams(**{**SMALL.to_json(), "seed": 1}), workers=1)
    assert other.key != one.key


def test_cache_hit_and_miss_by_content_hash(cache: Path, tmp_path: Path) -> None:
    desc = load_robot(ROBOT)
    first, stored = calibrate(desc, 0.75, SMALL)
    assert not stored and len(list((cache / "reachability").glob("*.json"))) == 1
    again, stored = calibrate(desc, 0.75, SMALL)
    assert stored and np.array_equal(again.successes, first.successes)
    assert calibrate(desc, 0.9, SMALL)[1] is False  # another height: another key
    # The same robot with one byte of its file changed is another robot: a miss.
    robots = Path(desc.source).parent
    copy = tmp_path / "ur5-copy.json"
    doc = json.loads(Path(desc.source).read_text())
    doc["notes"] = doc.get("notes", "") + " (copy)"
    copy.write_text(json.dumps(doc))
    shutil.copy(robots / "ur5-rmp110.urdf", tmp_path / "ur5-rmp110.urdf")
    for srdf in robots.glob("*.srdf"):
        shutil.copy(srdf, tmp_path / srdf.name)
    edited = load_robot(copy)
    assert calibration_key(edited, 0.75, SMALL) != calibration_key(desc, 0.75, SMALL)
    assert stored_map(edited, 0.75, SMALL) is None
    # A damaged cache file is a miss, never an error.
    path = next((cache / "reachability").glob("ur5-rmp110-h750-*.json"))
    path.write_text("{")
    assert stored_map(desc, 0.75, SMALL) is None


def test_shipped_maps_exist_for_the_shipped_robots(cache: Path) -> None:
    for name in ("tiago", "pr2", "ur5-rmp110"):
        desc = load_robot(name)
        for h in (0.75, 1.0):
            m = stored_map(desc, h, DEFAULT)
            assert m is not None, f"{name} at {h} m: no shipped map (run s3o robot calibrate {name})"
            assert not m.empty and 0.2 < m.r_min < m.r_max < 1.4
        blend = find_map(desc, 0.8)  # between calibrated heights: a blend
        assert blend is not None and not blend.empty


def test_the_map_agrees_with_the_executors_picks_at_held_out_poses(cache: Path) -> None:
    """Independent check: R2's `DartWorld.pick` (IK, collision, arm path) from random base
    poses facing a cup near a table's edge, against the shipped map's share at that distance."""
    from s3o_exec.dart_world import DartWorld
    from tests.test_robot_exec import room

    desc = load_robot(ROBOT)
    m = stored_map(desc, 0.75, DEFAULT)
    assert m is not None
    scene = room([], robot=ROBOT)
    world = DartWorld(scene)
    rng = np.random.default_rng(7)
    agree = checked = 0
    cup = np.array(scene.object("cup").position)
    for _ in range(40):
        d = float(rng.uniform(0.3, 1.2))
        off = float(rng.uniform(-0.4, 0.4))  # the cup off the base's approach line
        share = float(m.facing(d))
        if 0.2 < share < 0.8:
            continue  # the map itself is unsure there
        x, y = cup[0] - d * math.cos(off), cup[1] - d * math.sin(off)
        yaw = math.atan2(cup[1] - y, cup[0] - x)
        if world.base_collides(x, y, yaw):
            continue
        ok = world.pick("cup", (x, y, yaw)).ok
        world.retract()
        checked += 1
        agree += ok == (share >= 0.8)
    assert checked >= 15 and agree / checked >= 0.85, (agree, checked)


def test_geometric_on_the_map_and_monte_carlo_agree_on_simple_scenes(cache: Path) -> None:
    """A cup 0.75 m ahead is reachable by both models (the base disc clear of the table edge
    0.1 m before the cup), one 1.3 m ahead by neither."""
    from s3o_compile.feasibility.geometric import GeometricFeasibility
    from s3o_compile.world.maps import GridFrame
    from s3o_exec.trials import monte_carlo_feasibility
    from tests.test_robot_exec import room

    scene = room([], robot=ROBOT)
    frame = GridFrame.for_scene(scene)
    heat = GeometricFeasibility().heatmaps(scene, frame)[0]
    cup = np.array(scene.object("cup").position)
    for d, expect in ((0.75, True), (1.3, False)):
        base = np.array([[cup[0] - d, cup[1]]])
        r, c = (int(v) for v in frame.to_pixel(base[0]))
        geometric = float(heat[r, c])
        mc = float(monte_carlo_feasibility(scene, "cup", base, n_repeats=6, seed=0)[0])
        assert (geometric > 0.5) == expect and (mc > 0.5) == expect, (d, geometric, mc)


def test_the_geometric_model_reads_the_map_at_the_bearing_the_executor_turns_to(cache: Path) -> None:
    """The PR2's right arm reaches 0.8-1.0 m only to its right, and the executor and the
    Monte-Carlo trials turn the base (`bearing_for`) before a pick: the model's profile is the
    map's share at that bearing (not straight ahead), and DART's picks with that turn agree."""
    from s3o_compile.feasibility.geometric import arm_reach
    from s3o_exec.dart_world import DartWorld
    from tests.test_robot_exec import room

    desc = load_robot("pr2")
    m = stored_map(desc, 0.75, DEFAULT)
    assert m is not None
    envelope = desc.envelope(0.75)
    profile = m.along(envelope.bearing_for)
    for d in m.centres:
        b = envelope.bearing_for(float(d))
        assert float(profile(d)) == pytest.approx(float(m.at(float(d), 0.0 if b is None else b)))
    assert m.along(lambda d: None).share.tolist() == m.facing(m.centres).tolist()
    assert profile.r_max > m.r_max + 0.1  # sideways the arm reaches farther than straight ahead
    scene = room([], robot="pr2")
    arm = arm_reach(scene, 0.75)
    assert (arm.r_min, arm.r_max) == (profile.r_min, profile.r_max) and arm.weight is not None
    world = DartWorld(scene)
    rng = np.random.default_rng(11)
    cup = np.array(scene.object("cup").position)
    agree = checked = 0
    for _ in range(40):
        d = float(rng.uniform(0.3, 1.2))
        off = float(rng.uniform(-0.4, 0.4))
        share = float(profile(d))
        if 0.2 < share < 0.8:
            continue
        xy = (cup[0] - d * math.cos(off), cup[1] - d * math.sin(off))
        if world.base_collides(xy[0], xy[1], math.atan2(cup[1] - xy[1], cup[0] - xy[0])):
            continue
        ok = bool(world.pick_trials("cup", np.array([xy]))[0])
        checked += 1
        agree += ok == (share >= 0.8)
    assert checked >= 15 and agree / checked >= 0.8, (agree, checked)


def test_the_built_in_robots_map_is_its_reach_disc() -> None:
    disk = ReachabilityMap.disk(0.8, 0.75)
    assert disk.facing(0.5) == 1.0 and disk.facing(1.0) == 0.0 and disk.r_max == pytest.approx(0.8)


@pytest.mark.parametrize(
    "args, field",
    [
        (["nope"], "nope"),
        (["tiago", "--table-height", "0"], "--table-height"),
        (["tiago", "--workers", "0"], "--workers"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args: list[str], field: str) -> None:
    run = subprocess.run(
        [sys.executable, "-m", "s3o_exec.cli", "robot", "calibrate", *args], capture_output=True, text=True
    )
    lines = run.stderr.strip().splitlines()
    assert run.returncode == 2 and len(lines) == 1 and field in lines[0] and "Traceback" not in run.stderr


def test_calibrate_summary_names_the_turned_reach_the_geometric_model_reads() -> None:
    """The PR2's right arm reaches ~1 m only where the base turns the cup to its right; the
    printed reach must be that one (the map along `bearing_for`), straight ahead beside it."""
    from s3o_compile.robot import load_robot
    from s3o_compile.robot.reachability import stored_map
    from s3o_exec.cli_robot import reach_summary

    desc = load_robot("pr2")
    m = stored_map(desc, 0.75)
    assert m is not None
    turned = m.along(desc.envelope(0.75).bearing_for)
    text = reach_summary(m, desc.envelope(0.75).bearing_for)
    assert text.startswith(f"reach {turned.r_min:.2f}-{turned.r_max:.2f} m")
    assert f"straight ahead {m.r_min:.2f}-{m.r_max:.2f} m" in text
    assert turned.r_max > m.r_max + 0.1
