"""DART's IK on the arm chain alone (`dart_world.ChainIK`) gives the same joints, to the bit, as
DART's IK on the whole robot did (the code before it), for random goals, seeds and base poses
of every shipped robot, converged or not."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("ompl")
from s3o_exec.dart_world import DartWorld  # noqa: E402
from s3o_exec.urdf_setup import grasp_rotations  # noqa: E402
from tests.trials_reference import bench_scene  # noqa: E402


@pytest.mark.parametrize("robot", ["tiago", "pr2", "ur5-rmp110"])
def test_chain_ik_equals_the_whole_robots_ik_to_the_bit(robot: str) -> None:
    world = DartWorld(bench_scene(robot))
    arm, desc = world.urdf_arm, world.description
    assert arm is not None and desc is not None
    rng = np.random.default_rng([20261224, len(robot)])
    converged = 0
    for t in range(600):
        if t % 40 == 0:
            world.set_base(rng.uniform(1, 3), rng.uniform(1, 3), rng.uniform(-3, 3))
        bx, by, byaw = world.base_pose()
        bearing, r = byaw + rng.uniform(-0.6, 0.6), rng.uniform(0.3, 1.1)
        pose = np.eye(4)
        pose[:3, :3] = grasp_rotations(desc.arm.approach_axis, desc.grasp.approach, bearing)[t % 4]
        pose[:3, 3] = (bx + r * math.cos(bearing), by + r * math.sin(bearing), rng.uniform(0.6, 1.1))
        seed = rng.uniform(arm.lower, arm.upper)
        whole = arm.whole_robot_ik(pose @ arm.grip_offset_inv, seed)  # as `solve` did before ChainIK
        chain = arm.chain.solve(pose @ arm.grip_offset_inv, seed, np.asarray(arm.skel.getPositions()))
        assert np.array_equal(whole, chain), t
        q, _ = arm.solve(pose, seed)
        converged += q is not None
    assert 30 < converged < 570  # both kinds of solve were compared


def test_random_arm_draws_what_rng_uniform_drew() -> None:
    world = DartWorld(bench_scene("pr2"))  # continuous joints: (-pi, pi) ranges
    arm = world.urdf_arm
    assert arm is not None
    for seed in range(300):
        a, b = np.random.default_rng([seed, 7]), np.random.default_rng([seed, 7])
        for _ in range(12):
            assert np.array_equal(arm.random_arm(a), b.uniform(arm.lower, arm.upper))
