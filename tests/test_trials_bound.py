"""The reach bound that lets trials skip hopeless IK (`s3o_exec.reach_bound`) holds for every
configuration DART can put the arm in, is near the arm's real reach, and proves far grasps
out; the Monte-Carlo heatmaps on one pool for all objects equal the per-object computation."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("ompl")
from s3o_compile.world.maps import GridFrame  # noqa: E402
from s3o_exec.dart_world import URDF_IK_TOLERANCE, DartWorld  # noqa: E402
from s3o_exec.reach_bound import reach_bound  # noqa: E402
from s3o_exec.trials import MonteCarloFeasibility, monte_carlo_feasibility  # noqa: E402
from s3o_exec.urdf_setup import grasp_rotations  # noqa: E402
from tests.trials_reference import bench_scene  # noqa: E402


@pytest.mark.parametrize("robot, tight", [("tiago", 0.97), ("pr2", 0.97), ("ur5-rmp110", 0.75)])
def test_bound_holds_for_sampled_configurations(robot: str, tight: float) -> None:
    world = DartWorld(bench_scene(robot))
    arm, desc = world.urdf_arm, world.description
    assert arm is not None and desc is not None
    bound = reach_bound(desc, URDF_IK_TOLERANCE)
    assert bound is not None
    world.set_base(1.3, 0.7, 0.4)
    root_inv = arm.root_inverse()
    axis = np.asarray(desc.arm.approach_axis, dtype=float)
    rng = np.random.default_rng(20261224)
    worst = 0.0
    for q in rng.uniform(arm.lower, arm.upper, (1500, len(arm.lower))):
        arm.set_arm(q)
        pose = arm.gripper()  # DART's forward kinematics: where this configuration puts the gripper
        assert world.grasp_reachable([pose]) == [True]
        assert bound.reachable_any_roll(root_inv, pose[:3, 3], pose[:3, :3] @ axis, axis)
        w = root_inv[:3, :3] @ (pose[:3, :3] @ bound.w + pose[:3, 3]) + root_inv[:3, 3]
        worst = max(worst, bound.distance(w) / bound.chain_length)
    assert tight < worst <= 1.0  # the sum of the offsets is near the real reach: the bound is not vacuous


def test_far_grasps_are_proven_out_and_near_ones_are_not() -> None:
    world = DartWorld(bench_scene("tiago"))
    desc = world.description
    assert desc is not None
    world.set_base(3.0, 2.0, 0.0)
    for d, expected in ((0.6, True), (1.0, True), (1.3, False), (2.0, False)):
        xy = (3.0 + d, 2.0)
        poses = []
        for rot in grasp_rotations(desc.arm.approach_axis, desc.grasp.approach, 0.0):
            pose = np.eye(4)
            pose[:3, :3] = rot
            pose[:3, 3] = (xy[0], xy[1], 0.85)
            poses.append(pose)
        assert world.grasp_reachable(poses) == [expected] * len(poses), d
        assert world.grasp_reachable_any_roll(xy, 0.75) is expected, d


@pytest.mark.parametrize("paths, repeats", [(False, 3), pytest.param(True, 1, marks=pytest.mark.slow)])
def test_heatmaps_on_one_pool_equal_the_per_object_trials(paths: bool, repeats: int) -> None:
    scene = bench_scene("tiago")
    doc = scene.to_json()
    doc["objects"] = [{"id": "cup", "position": [4.2, 2.0]}, {"id": "mug", "position": [4.2, 1.6]}]
    doc["params"] = {"nav_noise_sigma": 0.1}
    scene = type(scene).from_json(doc)
    frame = GridFrame.for_scene(scene, 0.2 if not paths else 0.3)
    model = MonteCarloFeasibility(n_repeats=repeats, seed=5, paths=paths)
    heat = model.heatmaps(scene, frame)
    centres = frame.centres()
    window = scene.robot.reach + 4.0 * 0.1
    for i, obj in enumerate(scene.objects):
        near = np.hypot(centres[..., 0] - obj.position[0], centres[..., 1] - obj.position[1]) <= window
        rows, cols = np.nonzero(near)
        p = monte_carlo_feasibility(scene, obj.id, centres[rows, cols], repeats, 5 + i, paths=paths)
        expected = np.zeros(frame.shape, dtype=np.float32)
        expected[rows, cols] = p
        assert np.array_equal(heat[i], expected)
        assert 0 < np.count_nonzero(heat[i]) < len(rows) and not math.isnan(float(heat[i].sum()))
    two = MonteCarloFeasibility(n_repeats=repeats, seed=5, paths=paths, workers=2).heatmaps(scene, frame)
    assert np.array_equal(two, heat)
