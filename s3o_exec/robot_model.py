"""The simulated mobile manipulator: dimensions and its URDF text (no dartpy here).

The robot is a Stretch-like design chosen so that DART reproduces the compiler's geometric
feasibility rules exactly:

* a cylindrical base of `robot.radius` on a planar joint (x, y, yaw) -> "base footprint free";
* a turret (revolute, z) carrying a mast with a lift (prismatic, z) and a horizontal
  telescoping boom (`n` prismatic stages that nest inside the fixed boom when retracted),
  so the arm's top-down footprint is exactly the straight segment from the base centre to
  the gripper -> "straight arm approach";
* the boom travels `ARM_CLEARANCE` above the target table top, i.e. in the band
  (table top, chair top) for the paper's 0.75 m tables and 0.9 m chairs: it clears the table
  and the objects on it but hits any chair it crosses -> "the approach must not cross an
  obstacle footprint";
* the fully extended boom puts the gripper exactly `robot.reach` from the base centre, with
  the gripper pointing down (wrist yaw, pitch, roll are revolute) -> "object within reach".

Four revolute joints (turret, wrist yaw, wrist pitch, wrist roll), all with limits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from s3o_compile.scene import Robot
from s3o_compile.world.arm import ARM_CLEARANCE, BOOM_SECTION  # shared with the geometric Fea^m

BASE_HEIGHT = 0.35  # base cylinder from the floor up to here
MAST_TOP = 1.7  # fixed mast on the turret
MAST_RADIUS = 0.04
LIFT_RANGE = (0.40, 1.60)  # boom centre height above the floor
BOOM_FIXED_MAX = 0.25  # longest fixed boom part (from the turret axis); shorter on small bases
OBJECT_RADIUS = 0.03
OBJECT_HEIGHT = 0.06  # objects are small cylinders, well below the boom bottom
GRASP_ABOVE = 0.01  # gripper frame this far above the object top
HAND_LENGTH = ARM_CLEARANCE - OBJECT_HEIGHT - GRASP_ABOVE  # wrist -> gripper frame
BASE_SHRINK = 1e-3  # collision radius = radius - this, so touching a map border is free
HOME_LIFT = 1.0  # boom centre height while travelling (the DART world's home configuration)
WRIST_STOW_YAW = math.pi / 2  # wrist folded in while travelling: its joint limit (Stretch stows it folded too)


def arm_height(table_height: float) -> float:
    """Height of the boom centre when picking from a table of this height."""
    return table_height + ARM_CLEARANCE


def arm_band(table_height: float) -> tuple[float, float]:
    """(bottom, top) of the boom when picking from a table of this height: an obstacle
    crossed by the approach blocks the arm iff its top is above `bottom`."""
    z = arm_height(table_height)
    return (z - BOOM_SECTION / 2.0, z + BOOM_SECTION / 2.0)


def grasp_height(table_height: float) -> float:
    """Height of the gripper frame when grasping an object on a table of this height."""
    return table_height + OBJECT_HEIGHT + GRASP_ABOVE


@dataclass(frozen=True)
class RobotModel:
    """Dimensions of the manipulator derived from the scene's robot parameters."""

    radius: float
    reach: float
    boom_fixed: float  # fixed boom length; inside the base disc, so any object off the base is reachable
    stages: int  # telescoping boom stages, each no longer than the fixed part (they nest in it)
    stage_length: float  # each stage's length = its travel

    @classmethod
    def from_robot(cls, robot: Robot) -> RobotModel:
        fixed = min(BOOM_FIXED_MAX, 0.8 * robot.radius, 0.5 * robot.reach)
        travel = robot.reach - fixed
        stages = max(1, math.ceil(travel / fixed - 1e-9))
        return cls(robot.radius, robot.reach, fixed, stages, travel / stages)

    @property
    def max_reach(self) -> float:
        """Largest horizontal base-centre -> gripper distance (= `robot.reach`)."""
        return self.boom_fixed + self.stages * self.stage_length

    @property
    def stage_joints(self) -> tuple[str, ...]:
        return tuple(f"boom_{k}" for k in range(1, self.stages + 1))

    @property
    def arm_joints(self) -> tuple[str, ...]:
        """The joints IK may move (the base stays fixed)."""
        return ("turret", "lift", *self.stage_joints, "wrist_yaw", "wrist_pitch", "wrist_roll")

    def analytic_seed(self, base_yaw: float, dx: float, dy: float, z_arm: float) -> dict[str, float]:
        """Arm joint values that put the gripper over (dx, dy) relative to the base centre,
        boom at `z_arm`; the extension is clamped to the joint limits (beyond reach the
        seed falls short and IK has to fail)."""
        d = math.hypot(dx, dy)
        turret = _wrap(math.atan2(dy, dx) - base_yaw)
        per_stage = min(max(d - self.boom_fixed, 0.0), self.stages * self.stage_length) / self.stages
        seed = {"turret": turret, "lift": min(max(z_arm, LIFT_RANGE[0]), LIFT_RANGE[1])}
        seed.update({j: per_stage for j in self.stage_joints})
        seed.update({"wrist_yaw": 0.0, "wrist_pitch": 0.0, "wrist_roll": 0.0})
        return seed

    def urdf(self) -> str:
        """The URDF text; DART loads it with a fixed root so `odom` is the world frame."""
        r_col = self.radius - BASE_SHRINK
        s = BOOM_SECTION
        parts = [
            '<?xml version="1.0"?>',
            '<robot name="s3o_manipulator">',
            _link("odom", None, mass=1.0),
            _link("base", _cylinder(r_col, BASE_HEIGHT, (0, 0, BASE_HEIGHT / 2)), mass=30.0),
            _joint("base_planar", "planar", "odom", "base", axis=(0, 0, 1)),
            _link(
                "mast", _cylinder(MAST_RADIUS, MAST_TOP - BASE_HEIGHT, (0, 0, (MAST_TOP + BASE_HEIGHT) / 2)), mass=3.0
            ),
            _joint("turret", "revolute", "base", "mast", axis=(0, 0, 1), limits=(-math.pi, math.pi)),
            _link(
                "carriage",
                _box((self.boom_fixed + MAST_RADIUS, s, s), ((self.boom_fixed - MAST_RADIUS) / 2, 0, 0)),
                mass=1.0,
            ),
            _joint("lift", "prismatic", "mast", "carriage", axis=(0, 0, 1), limits=LIFT_RANGE),
        ]
        parent, tip = "carriage", self.boom_fixed
        for k, name in enumerate(self.stage_joints, start=1):
            link = f"stage_{k}"
            parts.append(
                _link(link, _box((self.stage_length, s * 0.9, s * 0.9), (-self.stage_length / 2, 0, 0)), mass=0.3)
            )
            parts.append(
                _joint(
                    name, "prismatic", parent, link, axis=(1, 0, 0), limits=(0.0, self.stage_length), xyz=(tip, 0, 0)
                )
            )
            parent, tip = link, 0.0
        parts += [
            _link("wrist", _box((s, s, s), (0, 0, 0)), mass=0.1),
            _joint("wrist_yaw", "revolute", parent, "wrist", axis=(0, 0, 1), limits=(-math.pi / 2, math.pi / 2)),
            _link("hand", _box((s * 0.8, s * 0.8, HAND_LENGTH), (0, 0, -HAND_LENGTH / 2)), mass=0.1),
            _joint("wrist_pitch", "revolute", "wrist", "hand", axis=(0, 1, 0), limits=(-math.pi / 2, math.pi / 2)),
            # The gripper frame points down (z towards the object) at the hand's lower end.
            _link("gripper", _box((s * 0.6, s * 0.6, 0.005), (0, 0, -0.0025)), mass=0.05),
            _joint(
                "wrist_roll",
                "revolute",
                "hand",
                "gripper",
                axis=(0, 0, 1),
                limits=(-math.pi, math.pi),
                xyz=(0, 0, -HAND_LENGTH),
                rpy=(math.pi, 0, 0),
            ),
            "</robot>",
        ]
        return "\n".join(parts) + "\n"


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def _f(values: tuple[float, ...]) -> str:
    return " ".join(f"{v:.9g}" for v in values)


def _cylinder(radius: float, length: float, xyz: tuple[float, float, float]) -> str:
    return f'<origin xyz="{_f(xyz)}"/><geometry><cylinder radius="{radius:.9g}" length="{length:.9g}"/></geometry>'


def _box(size: tuple[float, float, float], xyz: tuple[float, float, float]) -> str:
    return f'<origin xyz="{_f(xyz)}"/><geometry><box size="{_f(size)}"/></geometry>'


def _link(name: str, shape: str | None, mass: float) -> str:
    inertial = f'<inertial><mass value="{mass}"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
    if shape is None:
        return f'<link name="{name}">{inertial}</link>'
    return f'<link name="{name}">{inertial}<visual>{shape}</visual><collision>{shape}</collision></link>'


def _joint(
    name: str,
    kind: str,
    parent: str,
    child: str,
    axis: tuple[float, float, float],
    limits: tuple[float, float] | None = None,
    xyz: tuple[float, float, float] = (0, 0, 0),
    rpy: tuple[float, float, float] = (0, 0, 0),
) -> str:
    limit = (
        "" if limits is None else f'<limit lower="{limits[0]:.9g}" upper="{limits[1]:.9g}" effort="100" velocity="1"/>'
    )
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{_f(xyz)}" rpy="{_f(rpy)}"/><axis xyz="{_f(axis)}"/>{limit}</joint>'
    )
