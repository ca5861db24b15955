"""Named robot profiles: what a goto and a pick cost in simulated seconds.

`kinematic` is the executor's original model (driven distance / speed, a constant per pick
attempt, free turning, no start-up, a blocked goal "arrives" where the base stopped). The
other profiles charge what a real base pays:

* every straight segment of the geodesic path is driven with a trapezoidal velocity profile
  (linear acceleration `linear_accel` up to `max_speed`, the same deceleration to rest);
* before each segment the base rotates in place to the segment's heading, and at the end to
  the goal yaw (trapezoidal in the angle: `max_angular_speed`, `angular_accel`); a final
  error within `yaw_goal_tolerance` is accepted without turning;
* each goto starts with `startup_s` of global planning and localisation settling;
* a pick moves the arm out of and back into its travel configuration joint by joint
  (base turn for the turret, lift, telescoping boom, wrist yaw), each joint trapezoidal at
  its own speed and acceleration;
* a place (tidy tasks) is the same arm motion as a pick, to the target point: out of the
  travel configuration to the release pose over the target and back (the release itself
  opens the gripper, which no joint limit here times); an unload moves the arm out to the
  nearest point of the drop-off table top and back, emptying the bin there (all objects at
  once, as the scene format says): one arm motion, whatever the bin holds. `kinematic`
  charges `manipulation_time_s` for each of them, the planner's δ per manipulation action;
* a blocked landing is recovered as a navigation stack does: poses within
  `xy_goal_tolerance` of the goal the base was sent to are tried, then the goto gives up
  (`goal unreachable`) after one in-place clearing rotation.

Every number below cites where it comes from; none is tuned to reproduce the paper.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

from s3o_exec.robot_model import HOME_LIFT, WRIST_STOW_YAW, RobotModel, arm_height


@dataclass(frozen=True)
class JointLimits:
    """Speed and acceleration of one joint (m/s and m/s^2, or rad/s and rad/s^2)."""

    speed: float
    accel: float


@dataclass(frozen=True)
class RobotProfile:
    """Time model of one robot; `None` speed/start-up = the scene's `robot.speed` / `gamma`."""

    name: str
    description: str
    kinematic: bool = False
    manipulation_time_s: float = 5.0  # kinematic only: constant per pick attempt
    max_speed: float | None = None
    linear_accel: float = math.inf
    max_angular_speed: float = math.inf
    angular_accel: float = math.inf
    startup_s: float | None = 0.0
    xy_goal_tolerance: float = 0.0
    yaw_goal_tolerance: float = 0.0
    recovery_rotation_rad: float = 0.0
    lift: JointLimits = field(default_factory=lambda: JointLimits(math.inf, math.inf))
    boom: JointLimits = field(default_factory=lambda: JointLimits(math.inf, math.inf))
    wrist: JointLimits = field(default_factory=lambda: JointLimits(math.inf, math.inf))

    def speed(self, scene_speed: float) -> float:
        return scene_speed if self.max_speed is None else self.max_speed

    def startup(self, gamma: float) -> float:
        return gamma if self.startup_s is None else self.startup_s

    def drive_time(self, length: float, scene_speed: float) -> float:
        """Rest-to-rest time of one straight segment."""
        return trapezoid(length, self.speed(scene_speed), self.linear_accel)

    def turn_time(self, angle: float) -> float:
        """Rest-to-rest time of an in-place rotation by `angle` (any sign)."""
        return trapezoid(abs(angle), self.max_angular_speed, self.angular_accel)

    def final_turn_time(self, angle: float) -> float:
        return 0.0 if abs(angle) <= self.yaw_goal_tolerance else self.turn_time(angle)

    def pick_motions(
        self, model: RobotModel, base: tuple[float, float, float], target: tuple[float, float], table_height: float
    ) -> dict[str, float]:
        """Seconds per joint motion of one pick attempt from `base` (out and back)."""
        seed = model.analytic_seed(base[2], target[0] - base[0], target[1] - base[1], arm_height(table_height))
        extension = sum(seed[j] for j in model.stage_joints)
        turn = self.turn_time(seed["turret"])  # Stretch has no turret: the base turns the arm
        return {
            "turn": 2 * turn,
            "lift": 2 * trapezoid(abs(seed["lift"] - HOME_LIFT), self.lift.speed, self.lift.accel),
            "boom": 2 * trapezoid(extension, self.boom.speed, self.boom.accel),
            "wrist": 2 * trapezoid(abs(WRIST_STOW_YAW - seed["wrist_yaw"]), self.wrist.speed, self.wrist.accel),
        }

    def pick_time(
        self, model: RobotModel, base: tuple[float, float, float], target: tuple[float, float], table_height: float
    ) -> float:
        if self.kinematic:
            return self.manipulation_time_s
        return float(sum(self.pick_motions(model, base, target, table_height).values()))

    def place_time(
        self, model: RobotModel, base: tuple[float, float, float], target: tuple[float, float], table_height: float
    ) -> float:
        """Seconds of one place attempt: the arm's motions out to the target and back."""
        return self.pick_time(model, base, target, table_height)

    def unload_time(
        self, model: RobotModel, base: tuple[float, float, float], point: tuple[float, float], table_height: float
    ) -> float:
        """Seconds of one unload: the arm's motions out to `point` on the drop-off table and back."""
        return self.pick_time(model, base, point, table_height)

    def to_json(self) -> dict[str, Any]:
        return {k: (None if isinstance(v, float) and math.isinf(v) else v) for k, v in asdict(self).items()}


def trapezoid(distance: float, vmax: float, accel: float) -> float:
    """Time to cover `distance` from rest to rest at speed <= vmax, |acceleration| <= accel
    (a triangle profile when the distance is too short to reach vmax)."""
    if distance <= 0.0:
        return 0.0
    if math.isinf(accel):
        return distance / vmax
    if distance >= vmax * vmax / accel:
        return distance / vmax + vmax / accel
    return 2.0 * math.sqrt(distance / accel)


KINEMATIC = RobotProfile(
    name="kinematic",
    kinematic=True,
    description="the original model: distance / robot.speed, 5 s per pick attempt, free turning, no start-up, "
    "a blocked goal arrives where the base stopped (reproduces results made before profiles)",
)

FAITHFUL = RobotProfile(
    name="faithful",
    description="a Stretch-like base under a ROS navigation stack with the paper's speed and start-up",
    max_speed=None,  # the scene's robot.speed: the paper's v = 0.4 m/s (Sec. V)
    linear_accel=0.3,  # m/s^2: stretch_body robot_params (Stretch 3) base motion 'max' accel_m
    max_angular_speed=1.0,  # rad/s: ROS base_local_planner max_vel_theta default
    angular_accel=3.2,  # rad/s^2: ROS base_local_planner acc_lim_theta default
    startup_s=None,  # the scene's gamma: the paper's 20 s of navigation start-up per goto (Sec. V)
    xy_goal_tolerance=0.10,  # m: ROS base_local_planner xy_goal_tolerance default
    yaw_goal_tolerance=0.05,  # rad: ROS base_local_planner yaw_goal_tolerance default
    recovery_rotation_rad=2 * math.pi,  # ROS move_base rotate_recovery: one full turn in place
    lift=JointLimits(0.11, 0.2),  # stretch_body robot_params (Stretch 3) lift motion 'default' vel_m, accel_m
    boom=JointLimits(0.14, 0.14),  # stretch_body robot_params (Stretch 3) arm motion 'default' vel_m, accel_m
    wrist=JointLimits(2.0, 3.0),  # stretch_body robot_params (Stretch 3) wrist_yaw motion 'default' vel, accel
)

PROFILES: dict[str, RobotProfile] = {p.name: p for p in (FAITHFUL, KINEMATIC)}
DEFAULT_PROFILE = "faithful"


def get_profile(name: str) -> RobotProfile:
    from s3o_compile.errors import InputError

    if name not in PROFILES:
        raise InputError(f"--profile: unknown profile {name!r} (one of {', '.join(PROFILES)})")
    return PROFILES[name]


def describe() -> str:
    """The profiles and their parameters, for `--help`."""
    lines = ["robot profiles (--profile):"]
    for p in PROFILES.values():
        lines.append(f"  {p.name}{' (default)' if p.name == DEFAULT_PROFILE else ''}: {p.description}")
        if p.kinematic:
            lines.append(f"      speed robot.speed, {p.manipulation_time_s:g} s per pick")
            continue
        speed = "robot.speed" if p.max_speed is None else f"{p.max_speed:g} m/s"
        start = "gamma" if p.startup_s is None else f"{p.startup_s:g} s"
        lines.append(
            f"      speed {speed}, accel {p.linear_accel:g} m/s2, turn {p.max_angular_speed:g} rad/s "
            f"{p.angular_accel:g} rad/s2, start-up {start}, goal tolerance {p.xy_goal_tolerance:g} m "
            f"{p.yaw_goal_tolerance:g} rad"
        )
        lines.append(
            f"      lift {p.lift.speed:g} m/s {p.lift.accel:g} m/s2, boom {p.boom.speed:g} m/s "
            f"{p.boom.accel:g} m/s2, wrist {p.wrist.speed:g} rad/s {p.wrist.accel:g} rad/s2"
        )
    return "\n".join(lines)
