"""A proven bound on where a URDF arm can put its gripper: grasps beyond it skip DART's IK.

The origin W of the last planned revolute joint is rigid with the gripper (the joint turns
about an axis through it; TIAGo's wrist centre, where its last three axes meet), so a gripper
pose T puts W at T·w exactly, w being W in the gripper frame. W is at most L from the origin A
of the first planned revolute joint, L the sum of the joint-origin offsets between them (plus the
travel of any prismatic joint there): each joint between rotates or shifts the rest of the
chain, and a sum of rotated offsets is never longer than the sum of their lengths. A is fixed
in the arm's root frame, or moves on a segment with one planned prismatic joint before it
(TIAGo's torso lift). So a gripper pose whose W lies farther than L from that segment cannot be
reached by any configuration, and DART's IK cannot return a solution within its tolerance: an
accepted solution's pose is within `tolerance` (m and rad) of the goal, which moves W by at most
tolerance * (1 + |w|), added to L with a safety margin. Chains of another shape get no bound.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from s3o_compile.robot import RobotDescription
from s3o_compile.robot.urdf import motion

SAFETY_M = 0.001  # m beyond the tolerance's own allowance (floating point is ~1e-12 m of it)
_ROTATING = ("revolute", "continuous")


@dataclass(frozen=True)
class ReachBound:
    """W's reach in the arm root frame: within `radius` of the segment `a0`-`a1`."""

    w: np.ndarray  # W in the gripper frame
    a0: np.ndarray  # A's segment in the arm root frame (a0 = a1 without a prismatic joint before A)
    a1: np.ndarray
    chain_length: float  # L
    radius: float  # L + the tolerance's allowance + SAFETY_M

    @cached_property
    def _a0(self) -> tuple[float, float, float]:
        return (float(self.a0[0]), float(self.a0[1]), float(self.a0[2]))

    @cached_property
    def _d(self) -> tuple[float, float, float]:
        d = self.a1 - self.a0
        return (float(d[0]), float(d[1]), float(d[2]))

    def distance(self, point: np.ndarray) -> float:
        """Distance (m) of a point of the arm root frame from A's segment."""
        x, y, z = (float(v) for v in point)
        (a, b, c), (u, v, w) = self._a0, self._d
        span = u * u + v * v + w * w
        t = 0.0 if span == 0.0 else min(1.0, max(0.0, ((x - a) * u + (y - b) * v + (z - c) * w) / span))
        return math.sqrt((x - a - t * u) ** 2 + (y - b - t * v) ** 2 + (z - c - t * w) ** 2)

    def reachable(self, root_inv: np.ndarray, pose: np.ndarray) -> bool:
        """Can any configuration put the gripper at `pose` (4x4, world) within the IK tolerance,
        the arm root's inverse world transform being `root_inv`? False is proven; True is not.
        (The margin makes the floating point of this test immaterial.)"""
        to_root = root_inv @ pose  # the gripper in the arm root frame
        return self.distance(to_root[:3, :3] @ self.w + to_root[:3, 3]) <= self.radius

    def reachable_any_roll(
        self, root_inv: np.ndarray, position: np.ndarray, approach: np.ndarray, axis: np.ndarray
    ) -> bool:
        """Can any gripper pose at `position` whose approach axis (`axis`, gripper frame) points
        along `approach` (world) be reached, at any roll about that axis? W is then on a circle of
        radius |w off the axis| about position + (w . axis) approach."""
        axis = axis / np.linalg.norm(axis)
        along = float(self.w @ axis)
        off = float(np.linalg.norm(self.w - along * axis))
        centre = np.asarray(position, dtype=float) + along * np.asarray(approach, dtype=float)
        return self.distance(root_inv[:3, :3] @ centre + root_inv[:3, 3]) <= self.radius + off


def reach_bound(desc: RobotDescription, tolerance: float) -> ReachBound | None:
    """The bound of `desc`'s arm for IK solutions within `tolerance`; None when its chain has no
    planned revolute joint, ends in a planned prismatic one, or has more than one planned
    prismatic joint before its first planned revolute one."""
    arm = desc.arm
    joints = desc.model.path_joints(arm.root_link, arm.tip_link)
    if joints is None:
        return None
    planned = set(arm.joints)
    config = desc.configuration()
    moving = [i for i, j in enumerate(joints) if j.name in planned and j.moves]
    rotating = [i for i in moving if joints[i].kind in _ROTATING]
    if not rotating or joints[moving[-1]].kind not in _ROTATING:
        return None
    first, last = rotating[0], moving[-1]
    before = [i for i in moving if i < first]  # planned joints before A: prismatic ones
    if len(before) > 1:
        return None

    def held(i: int) -> np.ndarray:
        return motion(joints[i], config.get(joints[i].name, 0.0))

    # W in the gripper frame: the child link of the last planned joint has W at its origin
    after = np.eye(4)
    for i in range(last + 1, len(joints)):
        after = after @ joints[i].origin @ held(i)
    w = np.linalg.inv(after @ arm.gripper_transform) @ np.array([0.0, 0.0, 0.0, 1.0])

    def a_at(value: float | None) -> np.ndarray:
        pose = np.eye(4)
        for i in range(first):
            step = motion(joints[i], value) if value is not None and i in before else held(i)
            pose = pose @ joints[i].origin @ step
        return (pose @ joints[first].origin)[:3, 3]

    if before:
        lo, hi = joints[before[0]].lower, joints[before[0]].upper
        if not (math.isfinite(lo) and math.isfinite(hi)):
            return None
        a0, a1 = a_at(lo), a_at(hi)
    else:
        a0 = a1 = a_at(None)
    length = 0.0
    for i in range(first + 1, last + 1):
        length += float(np.linalg.norm(joints[i].origin[:3, 3]))
        j = joints[i]
        if j.kind == "prismatic" and i != last:  # it shifts the rest of the chain along its axis
            if j.name in planned:
                if not (math.isfinite(j.lower) and math.isfinite(j.upper)):
                    return None
                length += max(abs(j.lower), abs(j.upper)) * float(np.linalg.norm(j.axis))
            else:
                length += abs(config.get(j.name, 0.0)) * float(np.linalg.norm(j.axis))
    allowance = tolerance * (1.0 + float(np.linalg.norm(w[:3])))
    return ReachBound(w[:3], a0, a1, length, length + allowance + SAFETY_M)
