"""The DART adapter: the only module of the project that imports `dartpy`.

It builds one `World` from a scene (walls, tables and obstacles as boxes of their height,
objects as small cylinders on the table tops, the robot from `robot_model`'s URDF) and
answers the executor's questions by kinematic playback: set joint positions, then query
explicit FCL collision groups (robot vs world; `world.checkCollision()` would report the
furniture touching the floor). A World cannot be pickled and DART is not thread-safe, so
every worker process builds its own `DartWorld`.

Objects leave the collision world when the robot takes them: a collected object rides in the
bin on the base, a gripped one (`grip`, tidy tasks) hangs under the gripper and is itself
collision-checked (`carried_collides`, `place`) until `release` puts it back on a table top.

A URDF robot (the scene's `robot.model`, `s3o_compile.robot`) is loaded as it ships with
DartLoader, mounted on a planar base joint (`UrdfArm`). Its picks, places and unloads solve DART's
IK for the gripper frame over the planned joints and plan a joint path from the travel
configuration with OMPL's RRT-Connect (`arm_motion`), on the world the robot knows, then re-check
that path at a fine step against the true world (an unmapped chair across it fails the pick).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import dartpy as dart
import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.robot.envelope import grasp_configurations
from s3o_compile.robot.urdf import transform
from s3o_compile.scene import Box, Scene
from s3o_compile.world.geometry import rotation_matrix
from s3o_exec import arm_motion
from s3o_exec.reach_bound import ReachBound, reach_bound
from s3o_exec.robot_model import BASE_HEIGHT, OBJECT_HEIGHT, OBJECT_RADIUS, RobotModel, arm_height, grasp_height
from s3o_exec.self_collision import SEED as SELF_COLLISION_SEED
from s3o_exec.self_collision import pair_key, pair_list
from s3o_exec.urdf_setup import (
    PLANAR_JOINT,
    chain_only,
    grasp_rotation_near,
    grasp_rotations,
    mount_on_planar_base,
    rotation_angle,
    srdf_disabled_pairs,
)

if TYPE_CHECKING:
    from s3o_compile.robot import RobotDescription

logger = logging.getLogger(__name__)

DartHandle = Any  # a dartpy skeleton, body node or collision group: dartpy ships no type information

WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.0
IK_TOLERANCE = 1e-3  # metres (position) and radians (orientation) of an accepted grasp
IK_MAX_ITERATIONS = 100
BASE_BODIES = ("base", "mast")
PLACE_HOVER = 0.005  # m: a placed object is released this far above the table top (checked free there)
ARM_BODIES = ("carriage", "wrist", "hand", "gripper")  # plus the boom stages


@dataclass(frozen=True)
class PickOutcome:
    """DART's verdict on one pick attempt; `reason` is None on success. URDF robots add the
    arm motion's seconds out and back (`duration_s`) and its planned joint path."""

    reason: str | None
    ik_error: float
    duration_s: float | None = None
    path: tuple[tuple[float, ...], ...] = ()

    @property
    def ok(self) -> bool:
        return self.reason is None


def _isometry(xyz: tuple[float, float, float], yaw: float = 0.0, flip: bool = False) -> dart.math.Isometry3:
    rot = np.eye(3)
    rot[:2, :2] = rotation_matrix(yaw)
    if flip:  # z pointing down: the gripper's approach direction
        rot = rot @ np.diag([1.0, -1.0, -1.0])
    tf = dart.math.Isometry3()
    tf.set_rotation(rot)
    tf.set_translation(np.asarray(xyz, dtype=float))
    return tf


class DartWorld:
    """A scene in DART with the robot; answers collision and pick queries."""

    def __init__(
        self,
        scene: Scene,
        model: RobotModel | None = None,
        description: RobotDescription | None = None,
        seed: int = 0,
    ) -> None:
        self.scene = scene
        self.model = model or RobotModel.from_robot(scene.robot)
        self.description = description or _scene_description(scene)
        self.seed = seed  # with each attempt's inputs, the seed of its IK restarts and RRT-Connect
        self.world = dart.simulation.World()
        self._detector = dart.collision.FCLCollisionDetector()
        self._option = dart.collision.CollisionOption(True, 1)
        # URDF robots' arm-vs-world queries ask yes/no first: a hit there is a hit (never once a
        # miss of the query with contact points in 19,200 measured configurations in restaurants)
        # and costs a fraction of one with contact points (~1 ms for a mesh arm in a table);
        # a "no" is confirmed with contact points, which finds contacts the yes/no query misses.
        # The built-in robot's queries stay as they were.
        self._quick = dart.collision.CollisionOption(False, 1) if self.description is not None else None
        self._result = dart.collision.CollisionResult()
        self._urdf: UrdfArm | None = None
        if self.description is None:
            self._build_robot()
        else:
            self._build_urdf_robot(self.description)
        self._build_room()
        self._build_objects()
        self._initial = {oid: np.array(skel.getPositions()) for oid, skel in self._object_skel.items()}
        self._carried: list[str] = []  # out of the collision world: in the bin, in the hand or unloaded
        self._bin: list[str] = []  # riding in the bin on the base
        self.gripped: str | None = None  # hanging under the gripper (tidy tasks)
        self._arm_world: dict[str, DartHandle] = {}
        self._warm: dict[tuple[int, int, int], WarmCell] = {}  # `warm_seeds` per grid cell
        self._bound: ReachBound | None = None
        if self.description is not None:
            self._bound = reach_bound(self.description, URDF_IK_TOLERANCE)
        self._grip_pose = np.eye(4)  # URDF robots: the gripped object's pose in the gripper frame
        self._grip_rise = 0.0  # URDF robots: its centre's height above its table top when gripped
        self._grip_arm = np.zeros(0)  # URDF robots: the planned joints when it was gripped (a place's IK seed)
        self._held_vs_robot: DartHandle = None  # URDF robots: the links the gripped object is checked against

    @property
    def urdf(self) -> bool:
        """Is the robot a URDF robot (else the built-in one)?"""
        return self._urdf is not None

    @property
    def urdf_arm(self) -> UrdfArm | None:
        """The URDF robot's DART side (None for the built-in robot)."""
        return self._urdf

    @property
    def detector(self) -> DartHandle:
        return self._detector

    def travel_arm(self) -> tuple[float, ...]:
        """A URDF robot's planned joints in the travel configuration (`arm.joints` order)."""
        assert self._urdf is not None, "URDF robots only"
        return tuple(float(v) for v in self._urdf.travel_arm())

    def set_arm(self, q: np.ndarray) -> None:
        """A URDF robot's planned joints to `q` (base where it is); a gripped object follows."""
        assert self._urdf is not None, "URDF robots only"
        self._urdf.set_arm(np.asarray(q, dtype=float))
        self._update_carried()

    def arm_collides(self, q: np.ndarray, ignore: str = "") -> bool:
        """Does a URDF robot with its planned joints at `q` (base where it is) touch the true
        world (the object `ignore` excepted), itself, or does its gripped object? The arm stays at `q`."""
        assert self._urdf is not None, "URDF robots only"
        return not self._validity(self._world_group(ignore, ()))(np.asarray(q, dtype=float))

    def self_collides(self, q: np.ndarray) -> bool:
        """Does a URDF robot with its planned joints at `q` touch itself (the filtered pairs)?"""
        assert self._urdf is not None, "URDF robots only"
        self._urdf.set_arm(np.asarray(q, dtype=float))
        return self._urdf.self_hit()

    def reset(self) -> None:
        """Objects back on their tables, nothing carried, the base at the scene's start, arm in travel."""
        for oid, q in self._initial.items():
            self._object_skel[oid].setPositions(q)
        self._carried, self._bin, self.gripped = [], [], None
        self.set_base(*self.scene.robot.start)

    # -- construction ------------------------------------------------------------------
    def _build_urdf_robot(self, desc: RobotDescription) -> None:
        self._urdf = UrdfArm(desc, self._detector)
        self.robot = self._urdf.skel
        self.world.addSkeleton(self.robot)
        self._home = self._urdf.travel

    def _build_robot(self) -> None:
        loader = dart.utils.DartLoader()
        options = dart.utils.DartLoaderOptions()
        options.mDefaultRootJointType = dart.utils.DartLoaderRootJointType.FIXED
        loader.setOptions(options)
        self.robot = loader.parseSkeletonString(self.model.urdf(), "")
        self.robot.setName("robot")
        self.world.addSkeleton(self.robot)
        self._home = np.zeros(self.robot.getNumDofs())
        self._dof = {self.robot.getDof(i).getName(): i for i in range(self.robot.getNumDofs())}
        self._home[self._dof["lift"]] = 1.0
        self._arm_idx = [self._dof[j] for j in self.model.arm_joints]
        self._gripper = self.robot.getBodyNode("gripper")
        self._target, self._ik = _make_ik(self._gripper, self._arm_idx, "grasp_target", IK_MAX_ITERATIONS, 1e-9)
        self._base_group = self._group([self.robot.getBodyNode(n) for n in BASE_BODIES])
        arm = [self.robot.getBodyNode(n) for n in ARM_BODIES]
        arm += [self.robot.getBodyNode(f"stage_{k}") for k in range(1, self.model.stages + 1)]
        self._arm_group = self._group(arm)
        self.robot.setPositions(self._home)

    def _box_body(
        self,
        skel: dart.dynamics.Skeleton,
        box: Box | None,
        name: str,
        size: tuple[float, float, float],
        xyz: tuple[float, float, float],
        yaw: float,
    ) -> DartHandle:
        joint, body = skel.createWeldJointAndBodyNodePair(None)
        body.setName(name)
        radius = box.radius if box is not None else None  # a round table or obstacle: a cylinder
        if radius is not None:
            node = body.createShapeNode(dart.dynamics.CylinderShape(radius, size[2]))
        else:
            node = body.createShapeNode(dart.dynamics.BoxShape(np.asarray(size, dtype=float)))
        node.createCollisionAspect()
        node.createVisualAspect()
        joint.setTransformFromParentBodyNode(_isometry(xyz, yaw))
        return body

    def _build_room(self) -> None:
        ws = self.scene.workspace
        room = dart.dynamics.Skeleton("room")
        (x0, y0), (x1, y1) = ws.min, ws.max
        t, h = WALL_THICKNESS, WALL_HEIGHT
        walls = [
            ("wall_s", (ws.width + 2 * t, t, h), ((x0 + x1) / 2, y0 - t / 2, h / 2)),
            ("wall_n", (ws.width + 2 * t, t, h), ((x0 + x1) / 2, y1 + t / 2, h / 2)),
            ("wall_w", (t, ws.depth, h), (x0 - t / 2, (y0 + y1) / 2, h / 2)),
            ("wall_e", (t, ws.depth, h), (x1 + t / 2, (y0 + y1) / 2, h / 2)),
        ]
        bodies = [self._box_body(room, None, n, s, p, 0.0) for n, s, p in walls]
        self._obstacle_body: dict[str, DartHandle] = {}
        for box in list(self.scene.tables) + list(self.scene.obstacles):
            body = self._box_body(
                room,
                box,
                box.id,
                (box.size[0], box.size[1], box.height),
                (box.center[0], box.center[1], box.height / 2),
                box.yaw,
            )
            bodies.append(body)
            self._obstacle_body[box.id] = body
        self.world.addSkeleton(room)
        self._static_group = self._group(bodies)
        self._single: dict[str, DartHandle] = {bid: self._group([b]) for bid, b in self._obstacle_body.items()}

    def _build_objects(self) -> None:
        self._object_skel: dict[str, DartHandle] = {}
        self._object_group: dict[str, DartHandle] = {}
        for obj in self.scene.objects:
            skel = dart.dynamics.Skeleton(f"object_{obj.id}")
            joint, body = skel.createFreeJointAndBodyNodePair(None)
            body.setName(obj.id)
            height = obj.height or OBJECT_HEIGHT  # the scene's own footprint and height where it gives them
            if obj.size is not None:
                shape = dart.dynamics.BoxShape(np.array([obj.size[0], obj.size[1], height]))
            else:
                shape = dart.dynamics.CylinderShape(obj.radius or OBJECT_RADIUS, height)
            node = body.createShapeNode(shape)
            node.createCollisionAspect()
            node.createVisualAspect()
            z = self.scene.table(obj.table).height + height / 2
            skel.setPositions(
                dart.dynamics.FreeJoint.convertToPositions(_isometry((obj.position[0], obj.position[1], z), obj.yaw))
            )
            self.world.addSkeleton(skel)
            self._object_skel[obj.id] = skel
            self._object_group[obj.id] = self._group([body])

    def _group(self, bodies: list) -> DartHandle:
        group = self._detector.createCollisionGroup()
        for body in bodies:
            group.addShapeFramesOf(body)
        return group

    def _collide(self, a: DartHandle, b: DartHandle, quick: bool = True) -> bool:
        # The result must be cleared: with maxNumContacts=1 a full result makes FCL stop
        # before testing anything, and the query silently reports no collision.
        self._result.clear()
        if quick and self._quick is not None and a.collide(b, self._quick, self._result):
            return True
        self._result.clear()
        return bool(a.collide(b, self._option, self._result))

    # -- base --------------------------------------------------------------------------
    def set_base(self, x: float, y: float, yaw: float) -> None:
        """Place the base (arm retracted); carried objects follow."""
        if self._urdf is not None:
            self._urdf.set_base((x, y, yaw))
            self._update_carried()
            return
        q = self._home.copy()
        q[0], q[1], q[2] = x, y, yaw
        self.robot.setPositions(q)
        self._update_carried()

    def base_pose(self) -> tuple[float, float, float]:
        if self._urdf is not None:
            return self._urdf.base_pose()
        q = self.robot.getPositions()
        return (float(q[0]), float(q[1]), float(q[2]))

    def gripper_frame(self) -> DartHandle:
        """The gripper's world transform now (built-in robot: z down, the approach direction)."""
        if self._urdf is not None:
            return _iso(self._urdf.gripper())
        return self._gripper.getWorldTransform()

    def base_collides(self, x: float, y: float, yaw: float | None = None) -> bool:
        """Would the base at (x, y) touch a wall, table or obstacle of the true world? A URDF
        robot checks all its links (arm as it is, in travel while driving) at heading `yaw`
        (None: the current one); the built-in robot's cylinder ignores the heading."""
        self._place_base_only(x, y, yaw)
        if self._urdf is not None:
            return self._collide(self._urdf.all_group, self._static_group)
        return self._collide(self._base_group, self._static_group)

    def base_hits(self, x: float, y: float, box_ids: tuple[str, ...], yaw: float | None = None) -> list[str]:
        """The obstacles among `box_ids` that the base at (x, y) would touch."""
        self._place_base_only(x, y, yaw)
        group = self._base_group if self._urdf is None else self._urdf.all_group
        return [bid for bid in box_ids if self._collide(group, self._single[bid])]

    def _place_base_only(self, x: float, y: float, yaw: float | None = None) -> None:
        if self._urdf is not None:
            ix, iy, iyaw = self._urdf.base_idx
            self.robot.setPosition(ix, x)
            self.robot.setPosition(iy, y)
            if yaw is not None:
                self.robot.setPosition(iyaw, yaw)
            return
        self.robot.setPosition(0, x)
        self.robot.setPosition(1, y)

    # -- pickup ------------------------------------------------------------------------
    def pick(
        self, object_id: str, base: tuple[float, float, float] | None = None, unknown: Collection[str] = ()
    ) -> PickOutcome:
        """IK of the arm only (base fixed) to the grasp pose above the object, then a
        collision check of the arm against the world with the target excepted. Leaves the
        arm in the solved configuration; call `attach` to carry the object. A URDF robot
        plans its arm path on the world less the obstacles `unknown` (`_urdf_move`)."""
        if self._urdf is not None:
            if base is not None:
                self.set_base(*base)
            obj = self.scene.object(object_id)
            table_h = self.scene.table(obj.table).height
            return self._urdf_move(obj.position, table_h, object_id, unknown)
        if base is not None:
            q = self._home.copy()
            q[0], q[1], q[2] = base
            self.robot.setPositions(q)
        obj = self.scene.object(object_id)
        reason, err = self._solve_arm(obj.position, self.scene.table(obj.table).height)
        if reason is not None:
            return PickOutcome(reason, err)
        if self._collide(self._arm_group, self._arm_world_group(object_id)):
            return PickOutcome("collision", err)
        return PickOutcome(None, err)

    def _solve_arm(self, xy: tuple[float, float], table_h: float, hover: float = 0.0) -> tuple[str | None, float]:
        """IK of the arm (base fixed) to the gripper pose over `xy` on a table of height
        `table_h`, `hover` above the grasp height; (failure reason or None, IK error)."""
        bx, by, byaw = self.base_pose()
        dx, dy = xy[0] - bx, xy[1] - by
        approach = math.atan2(dy, dx)
        for joint, value in self.model.analytic_seed(byaw, dx, dy, arm_height(table_h) + hover).items():
            self.robot.setPosition(self._dof[joint], value)
        goal = (xy[0], xy[1], grasp_height(table_h) + hover)
        self._target.setTransform(_isometry(goal, approach, flip=True))
        self._ik.solveAndApply(True)
        err = self._grasp_error(goal, approach)
        if err > IK_TOLERANCE:
            beyond = math.hypot(dx, dy) > self.model.max_reach + IK_TOLERANCE
            return ("out of reach" if beyond else "ik failure"), err
        return None, err

    # -- tidy tasks: the gripped object, placing, unloading -----------------------------
    def place(
        self,
        at: tuple[float, float],
        table_h: float,
        base: tuple[float, float, float] | None = None,
        unknown: Collection[str] = (),
    ) -> PickOutcome:
        """IK of the arm to release the gripped object over `at` (`PLACE_HOVER` above the
        table top), then collision checks of the arm and of the carried object against the
        world. Leaves the arm there; call `release` to let the object go."""
        assert self.gripped is not None, "place needs a gripped object"
        if base is not None:
            self._set_home(base)
        if self._urdf is not None:
            return self._urdf_move(at, table_h, "", unknown, place=True)
        reason, err = self._solve_arm(at, table_h, PLACE_HOVER)
        self._update_carried()
        if reason is not None:
            return PickOutcome(reason, err)
        world = self._arm_world_group("")
        if self._collide(self._arm_group, world):
            return PickOutcome("collision", err)
        if self._collide(self._object_group[self.gripped], world):
            return PickOutcome("object collision", err)
        return PickOutcome(None, err)

    def reach(self, xy: tuple[float, float], table_h: float, unknown: Collection[str] = ()) -> PickOutcome:
        """IK of the arm to the gripper pose over `xy` and its collision check (an unload)."""
        if self._urdf is not None:
            return self._urdf_move(xy, table_h, "", unknown)
        reason, err = self._solve_arm(xy, table_h)
        if reason is not None:
            return PickOutcome(reason, err)
        if self._collide(self._arm_group, self._arm_world_group("")):
            return PickOutcome("collision", err)
        return PickOutcome(None, err)

    def grip(self, object_id: str) -> None:
        """Grasped into the hand: the object moves with the gripper, checked by `carried_collides`."""
        self._carried.append(object_id)
        self.gripped = object_id
        if self._urdf is not None:  # attached to the tip link where it is now
            pose = self._object_pose(object_id)
            self._grip_pose = np.linalg.inv(self._urdf.gripper()) @ pose
            self._grip_rise = float(pose[2, 3]) - self.scene.table(self.scene.object(object_id).table).height
            self._grip_arm = self._urdf.arm()
            self._held_vs_robot = self._held_robot_group(object_id)
        self._update_carried()

    def release(self, table_h: float) -> tuple[float, float]:
        """Let the gripped object go: it rests on the table top under the gripper and is part
        of the collision world again; returns where it rests (x, y)."""
        assert self.gripped is not None, "release needs a gripped object"
        oid, self.gripped = self.gripped, None
        self._carried.remove(oid)
        if self._urdf is not None:
            x, y = (float(v) for v in self._object_pose(oid)[:2, 3])
            self._set_object(oid, (x, y, table_h + self._grip_rise))
            return x, y
        x, y = (float(v) for v in self._gripper.getWorldTransform().translation()[:2])
        self._set_object(oid, (x, y, table_h + OBJECT_HEIGHT / 2))
        return x, y

    def unload(self, xy: tuple[float, float], table_h: float) -> list[str]:
        """Empty the bin onto the table top at `xy`; the objects stay out of the collision
        world (they are delivered). Returns them in bin order."""
        out, self._bin = self._bin, []
        for oid in out:
            self._set_object(oid, (xy[0], xy[1], table_h + OBJECT_HEIGHT / 2))
        return out

    def carried_collides(self, x: float, y: float, yaw: float) -> bool:
        """Would the gripped object, with the base at (x, y, yaw) and the arm in its travel
        configuration, touch the world? False when nothing is gripped."""
        if self.gripped is None:
            return False
        self._set_home((x, y, yaw))
        self._update_carried()
        if self._urdf is not None and self._collide(self._object_group[self.gripped], self._held_vs_robot):
            return True
        return self._collide(self._object_group[self.gripped], self._arm_world_group(""))

    def _set_home(self, base: tuple[float, float, float]) -> None:
        if self._urdf is not None:
            self._urdf.set_base(base)
            return
        q = self._home.copy()
        q[0], q[1], q[2] = base
        self.robot.setPositions(q)

    def _set_object(self, object_id: str, xyz: tuple[float, float, float]) -> None:
        self._object_skel[object_id].setPositions(dart.dynamics.FreeJoint.convertToPositions(_isometry(xyz)))

    def _grasp_error(self, goal: tuple[float, float, float], approach: float) -> float:
        tf = self._gripper.getWorldTransform()
        lin = float(np.linalg.norm(tf.translation() - np.asarray(goal)))
        want = _isometry(goal, approach, flip=True).rotation()
        cos_angle = (np.trace(want.T @ tf.rotation()) - 1.0) / 2.0
        return max(lin, math.acos(min(1.0, max(-1.0, cos_angle))))

    def _arm_world_group(self, target: str) -> DartHandle:
        """Static world plus the objects still on the tables, the target excepted."""
        key = target + "|" + ",".join(sorted(self._carried))
        group = self._arm_world.get(key)
        if group is None:
            group = self._detector.createCollisionGroup()
            group.addShapeFramesOf(self.world.getSkeleton("room"))
            for oid, skel in self._object_skel.items():
                if oid != target and oid not in self._carried:
                    group.addShapeFramesOf(skel)
            self._arm_world[key] = group
        return group

    def attach(self, object_id: str) -> None:
        """Collected: the object rides in the bin on the base and leaves the collision world."""
        self._carried.append(object_id)
        self._bin.append(object_id)
        self._update_carried()

    def retract(self) -> None:
        """Back to the travel configuration at the current base pose."""
        self.set_base(*self.base_pose())

    def _update_carried(self) -> None:
        """Carried objects follow the robot: the gripped one under the gripper, the bin's on
        the base top behind the mast (visual only: neither is in the collision world)."""
        if self.gripped is not None and self._urdf is not None:
            pose = self._urdf.gripper() @ self._grip_pose
            self._object_skel[self.gripped].setPositions(dart.dynamics.FreeJoint.convertToPositions(_iso(pose)))
        elif self.gripped is not None:
            grip = self._gripper.getWorldTransform()
            below = _isometry((0.0, 0.0, GRASP_OFFSET))
            self._object_skel[self.gripped].setPositions(
                dart.dynamics.FreeJoint.convertToPositions(grip.multiply(below))
            )
        if self._bin:
            x, y, yaw = self.base_pose()
            back = self.model.radius / 2 if self.description is None else self.description.base.radius / 2
            top = BASE_HEIGHT if self.description is None else self.description.base.height
            spot = (x - back * math.cos(yaw), y - back * math.sin(yaw), top + OBJECT_HEIGHT / 2)
            for oid in self._bin:
                self._set_object(oid, spot)

    def object_position(self, object_id: str) -> np.ndarray:
        return np.asarray(self._object_skel[object_id].getBodyNode(0).getWorldTransform().translation())

    # -- batched trials ----------------------------------------------------------------
    def pick_trials(self, object_id: str, landings: np.ndarray) -> np.ndarray:
        """Success of a pick from each landing position (M, 2): base free in the true world,
        then `pick`. Objects farther than the kinematic reach skip IK (it cannot converge:
        the boom's joint limits end at `max_reach`), which keeps a batch cheap. A URDF robot
        heads so that the object lies where its reach envelope says the arm reaches
        (`ReachEnvelope.bearing_for`) and skips objects beyond the envelope."""
        obj = np.asarray(self.scene.object(object_id).position)
        ok = np.zeros(len(landings), dtype=bool)
        limit = self.model.max_reach + IK_TOLERANCE
        if self.description is not None:
            table_h = self.scene.table(self.scene.object(object_id).table).height
            limit = self.description.envelope(table_h).r_max + REACH_MARGIN
        for i, (x, y) in enumerate(np.asarray(landings, dtype=float)):
            dx, dy = obj[0] - x, obj[1] - y
            yaw = math.atan2(dy, dx)
            if math.hypot(dx, dy) > limit:
                continue
            if self.description is not None:  # the heading that puts the object where the arm reaches
                bearing = self.description.envelope(table_h).bearing_for(math.hypot(dx, dy))
                yaw = yaw - (bearing or 0.0)
                self.set_base(x, y, yaw)  # the whole robot is checked: the arm back in travel first
            if self.base_collides(x, y, yaw):  # the built-in base ignores yaw
                continue
            if self.description is not None and not self.grasp_reachable_any_roll((obj[0], obj[1]), table_h):
                continue  # proven: no IK solution, so no pick
            ok[i] = self.pick(object_id, (x, y, yaw)).ok
        return ok

    # -- URDF robots: IK, RRT-Connect, the fine re-check -------------------------------
    def _urdf_move(
        self, xy: tuple[float, float], table_h: float, target: str, unknown: Collection[str], place: bool = False
    ) -> PickOutcome:
        """Move a URDF robot's arm from its travel configuration to the gripper pose over `xy`
        (a pick of `target`, a place of the gripped object with `place`, else an unload): IK
        and RRT-Connect on the world less `unknown`, then the path re-checked against the
        true world. The arm stays at the goal on success, in travel otherwise."""
        arm = self._urdf
        assert arm is not None and self.description is not None
        bx, by, byaw = arm.base_pose()
        start = arm.travel_arm()
        distance = math.hypot(xy[0] - bx, xy[1] - by)
        envelope = self.description.envelope(table_h)
        if not envelope.r_min - REACH_MARGIN <= distance <= envelope.r_max + REACH_MARGIN:
            return PickOutcome("out of reach", abs(distance - envelope.r_max), 0.0)
        rng = self._attempt_rng(bx, by, byaw, xy[0], xy[1], table_h)
        known = self._validity(self._world_group(target, unknown))
        if not known(start):  # the travel configuration itself touches the world (or the held object does)
            arm.set_arm(start)
            self._update_carried()
            return PickOutcome("collision", 0.0, 0.0)
        goal, err, collided = None, math.inf, False
        cell = None if place else self.warm_cell(xy, table_h)  # a rotation's seed solved when reached
        for k, pose in enumerate(self.goal_poses(xy, table_h, math.atan2(xy[1] - by, xy[0] - bx), place)):
            warm = None if cell is None else cell.seed(k)
            seeds = ([] if warm is None else [warm]) + [start] + ([self._grip_arm] if place else [])
            seeds += [arm.random_arm(rng) for _ in range(URDF_IK_RESTARTS)]
            for seed in seeds:
                q, e = arm.solve(pose, seed)
                err = min(err, e)
                if q is None:
                    continue
                if known(q):
                    goal, err = q, e
                    break
                collided = True
            if goal is not None:
                break
        if goal is None and not place:
            goal, err, collided = self._envelope_goal(xy, table_h, known, err, collided)
        if goal is None:
            arm.set_arm(start)
            self._update_carried()
            if not collided:
                return PickOutcome("out of reach" if distance > envelope.r_max else "ik failure", err, 0.0)
            return PickOutcome("collision", err, 0.0)
        true = self._validity(self._world_group(target, ())) if unknown else known
        for path in arm_motion.plan(start, goal, arm.lower, arm.upper, known, int(rng.integers(1, 2**31 - 1))):
            # One fine pass against the true world: a state the robot's world accepts is an
            # unknown obstacle across the path (the pick fails); one it rejects is the
            # shortcut grazing a known obstacle (try RRT-Connect's own path).
            hit = arm_motion.first_invalid(path, true)
            if hit is None:
                arm.set_arm(goal)
                self._update_carried()
                return PickOutcome(None, err, self._both_ways(path), _path_tuple(path))
            if known(arm_motion.densify(path)[hit]):
                out = arm_motion.until(path, hit)
                arm.set_arm(start)
                self._update_carried()
                return PickOutcome("collision", err, self._both_ways(out), _path_tuple(out))
        arm.set_arm(start)
        self._update_carried()
        return PickOutcome("no arm path", err, 0.0)

    def warm_seeds(self, xy: tuple[float, float], table_h: float) -> dict[int, np.ndarray]:
        """IK seeds for a grasp over `xy` from the base where it is: {grasp rotation index: the
        planned joints of a self-collision-free grasp at the nearest cell of a base-relative
        grid (`WARM_CELL` m, `WARM_TURN` rad)}. A cell's solution depends only on the robot,
        the table height, the cell and the world's seed (solved once, at the cell's centre,
        from travel and seeded restarts), never on earlier queries; a seed only adds a first
        try, so a grasp found before is still found."""
        cell = self.warm_cell(xy, table_h)
        return {k: q for k in range(cell.rotations) if (q := cell.seed(k)) is not None}

    def warm_cell(self, xy: tuple[float, float], table_h: float) -> WarmCell:
        """The cell of `warm_seeds` for a grasp over `xy` from the base where it is; its rotations
        are solved one at a time when first asked for (`WarmCell.seed`), with the same seeds and
        the same result as all at once."""
        arm = self._urdf
        assert arm is not None and self.description is not None
        bx, by, byaw = arm.base_pose()
        r = math.hypot(xy[0] - bx, xy[1] - by)
        turn = math.atan2(xy[1] - by, xy[0] - bx) - byaw
        turn = math.atan2(math.sin(turn), math.cos(turn))
        key = (round(table_h * 1000), round(r / WARM_CELL), round(turn / WARM_TURN))
        found = self._warm.get(key)
        if found is None:
            rc, tc = key[1] * WARM_CELL, key[2] * WARM_TURN
            centre = (rc * math.cos(tc), rc * math.sin(tc))  # in the base frame: solved at base (0, 0, 0)
            rng = np.random.default_rng([self.seed % (2**32), key[0], key[1] % (2**32), key[2] % (2**32)])
            poses = self.goal_poses(centre, table_h, tc, False)
            # every rotation's restarts drawn now, in rotation order: the draws of solving them all in turn
            seeds = [[arm.travel_arm()] + [arm.random_arm(rng) for _ in range(URDF_IK_RESTARTS)] for _ in poses]
            found = self._warm[key] = WarmCell(arm, poses, seeds, self._bound)
        return found

    def grasp_reachable(self, poses: list[np.ndarray]) -> list[bool]:
        """Can a URDF robot's arm, base where it is, put its gripper at each of `poses` (4x4,
        world) at all? False is proven (`reach_bound`): DART's IK cannot solve it."""
        if self._bound is None or self._urdf is None:
            return [True] * len(poses)
        root_inv = self._urdf.root_inverse()
        return [self._bound.reachable(root_inv, pose) for pose in poses]

    def grasp_reachable_any_roll(self, xy: tuple[float, float], table_h: float) -> bool:
        """Can any grasp a pick of an object over `xy` tries (every roll of the approach, the
        envelope's second-chance seeds included) be reached from the base where it is? False
        is proven: the pick would find no IK solution."""
        if self._bound is None or self._urdf is None or self.description is None:
            return True
        bx, by, _ = self._urdf.base_pose()
        grasp = self.description.grasp
        bearing = math.atan2(xy[1] - by, xy[0] - bx)
        d = (
            np.array([math.cos(bearing), math.sin(bearing), 0.0])
            if grasp.approach == "side"
            else np.array([0, 0, -1.0])
        )
        position = np.array([xy[0], xy[1], table_h + grasp.height_above_table])
        axis = np.asarray(self.description.arm.approach_axis, dtype=float)
        return self._bound.reachable_any_roll(self._urdf.root_inverse(), position, d, axis)

    def _envelope_goal(
        self, xy: tuple[float, float], table_h: float, known: Callable[[np.ndarray], bool], err: float, collided: bool
    ) -> tuple[np.ndarray | None, float, bool]:
        """The second chance of a pick or reach whose IK restarts found nothing free: the reach
        envelope's own grasp configurations for this target (`grasp_configurations`, numpy,
        about 0.2 s) as seeds, each refined by DART's IK at the grasp rotation nearest to its
        roll. (goal or None, least IK error, whether a solution collided)."""
        arm = self._urdf
        assert arm is not None and self.description is not None
        bx, by, byaw = arm.base_pose()
        c, s = math.cos(byaw), math.sin(byaw)
        dx, dy = xy[0] - bx, xy[1] - by
        local = (c * dx + s * dy, -s * dx + c * dy)  # the target in the base frame
        grasp = self.description.grasp
        bearing = math.atan2(dy, dx)
        for seed in grasp_configurations(self.description, table_h, local):
            arm.set_arm(seed)
            pose = np.eye(4)
            pose[:3, :3] = grasp_rotation_near(
                self.description.arm.approach_axis, grasp.approach, bearing, arm.gripper()[:3, :3]
            )
            pose[:3, 3] = (xy[0], xy[1], table_h + grasp.height_above_table)
            q, e = arm.solve(pose, seed)
            err = min(err, e)
            if q is None:
                continue
            if known(q):
                return q, e, collided
            collided = True
        return None, err, collided

    def _both_ways(self, path: np.ndarray) -> float:
        """Seconds out along `path` and back (the arm's joint limits)."""
        arm = self._urdf
        assert arm is not None
        return 2.0 * arm_motion.duration(path, arm.velocity, arm.acceleration)

    def goal_poses(self, xy: tuple[float, float], table_h: float, bearing: float, place: bool) -> list[np.ndarray]:
        """Gripper poses (4x4) for the grasp approach over `xy`, best first; a place puts the
        gripped object's centre over `xy` (upright, `PLACE_HOVER` above where it rested)."""
        assert self.description is not None
        grasp = self.description.grasp
        out = []
        for rot in grasp_rotations(self.description.arm.approach_axis, grasp.approach, bearing):
            pose = np.eye(4)
            pose[:3, :3] = rot
            if place:
                up = rot @ self._grip_pose[:3, 2]  # the held object's axis: it must stand upright
                if math.acos(min(1.0, float(up[2]))) > max(grasp.angle_tolerance, 1e-3):
                    continue
                centre = np.array([xy[0], xy[1], table_h + self._grip_rise + PLACE_HOVER])
                pose[:3, 3] = centre - rot @ self._grip_pose[:3, 3]
            else:
                pose[:3, 3] = (xy[0], xy[1], table_h + grasp.height_above_table)
            out.append(pose)
        return out

    def _validity(self, world: DartHandle) -> Callable[[np.ndarray], bool]:
        """The state validity checker of the planned joints: arm links against `world`, the
        filtered self-collision pairs, and the gripped object against `world` and the links
        not rigid with the gripper."""
        arm = self._urdf
        assert arm is not None
        held = None if self.gripped is None else self._object_group[self.gripped]

        def valid(q: np.ndarray) -> bool:
            arm.set_arm(q)
            if self._collide(arm.arm_group, world):
                return False
            if arm.self_hit():
                return False
            if held is not None:
                self._update_carried()
                return not (self._collide(held, world) or self._collide(held, self._held_vs_robot))
            return True

        return valid

    def _world_group(self, target: str, unknown: Collection[str]) -> DartHandle:
        """Static world and the objects on the tables (the target excepted), less the
        obstacles `unknown` (what the robot's map lacks)."""
        missing = sorted(set(unknown) & set(self._obstacle_body))
        if not missing:
            return self._arm_world_group(target)
        key = target + "|" + ",".join(sorted(self._carried)) + "|" + ",".join(missing)
        group = self._arm_world.get(key)
        if group is None:
            group = self._detector.createCollisionGroup()
            group.addShapeFramesOf(self.world.getSkeleton("room"))
            for bid in missing:
                group.removeShapeFramesOf(self._obstacle_body[bid])
            for oid, skel in self._object_skel.items():
                if oid != target and oid not in self._carried:
                    group.addShapeFramesOf(skel)
            self._arm_world[key] = group
        return group

    def _held_robot_group(self, object_id: str) -> DartHandle:
        """The robot's links the gripped object is checked against: those not rigid with the
        gripper, less those it touches in the travel configuration (it is part of the robot
        now: the self-collision rule without an SRDF)."""
        arm = self._urdf
        assert arm is not None
        grasp = arm.arm()
        arm.set_arm(arm.travel_arm())
        self._update_carried()
        group = self._detector.createCollisionGroup()
        group.addShapeFramesOf(self._object_skel[object_id])
        group.addShapeFramesOf(arm.skel)
        touching = {name for pair in _touching_pairs(group) if object_id in pair for name in pair} - {object_id}
        bodies = [arm.skel.getBodyNode(i) for i in range(arm.skel.getNumBodyNodes())]
        tip = arm.signature[arm.tip.getName()]
        kept = [
            b
            for b in bodies
            if arm.signature[b.getName()] != tip
            and b.getName() not in touching
            and any(n.hasCollisionAspect() for n in b.getShapeNodes())
        ]
        arm.set_arm(grasp)
        self._update_carried()
        return _group_of(self._detector, kept)

    def _attempt_rng(self, *values: float) -> np.random.Generator:
        """The generator of one arm attempt: from the world's seed and the attempt's inputs
        (base pose, target), so an attempt draws the same whatever came before it."""
        keys = [int(round(v * 1e4)) % (2**32) for v in values]
        return np.random.default_rng([self.seed % (2**32), *keys])

    def _object_pose(self, object_id: str) -> np.ndarray:
        return np.asarray(self._object_skel[object_id].getBodyNode(0).getWorldTransform().matrix())


def _path_tuple(path: np.ndarray) -> tuple[tuple[float, ...], ...]:
    return tuple(tuple(float(v) for v in q) for q in path)


def _scene_description(scene: Scene) -> RobotDescription | None:
    """The URDF robot the scene names (`robot.model`), or None for the built-in robot."""
    robot = scene.robot
    desc = getattr(robot, "description", None)
    if desc is not None:
        return desc
    name = getattr(robot, "model", None)
    if name is None:
        return None
    from s3o_compile.robot import load_robot

    return load_robot(name)


GRASP_OFFSET = OBJECT_HEIGHT / 2 + 0.01  # object centre below the gripper frame (z down)


# -- URDF robots ---------------------------------------------------------------------------
URDF_IK_TOLERANCE = 1e-3  # m and rad: an accepted IK solution (the tests check 5 mm, 1 degree by FK)
URDF_IK_ITERATIONS = 100
URDF_IK_RESTARTS = 3  # random restarts per grasp rotation after the travel-configuration seed
WARM_CELL = 0.02  # m: the radial cell of `warm_seeds`' base-relative grid
WARM_TURN = 0.05  # rad: its bearing cell
REACH_MARGIN = 0.05  # m beyond the reach envelope where IK is still tried (the envelope is sampled)


def _iso(matrix: np.ndarray) -> dart.math.Isometry3:
    return dart.math.Isometry3(np.asarray(matrix, dtype=float))


class UrdfArm:
    """A URDF robot in DART on a planar base: its travel configuration, the planned joints,
    DART's IK for the gripper frame and the robot-side collision groups.

    Self-collision is checked between the links whose relative pose a planned joint changes,
    less adjacent links (parent and child, through links without collision geometry) and less
    the SRDF's `disable_collisions` pairs where the robot ships one, otherwise less the pairs
    already in contact in the travel configuration."""

    def __init__(self, desc: RobotDescription, detector: DartHandle) -> None:
        self.desc = desc
        urdf = Path(desc.urdf).resolve()
        self._urdf_text = mount_on_planar_base(urdf.read_text())
        skel = urdf_loader(desc.packages).parseSkeletonString(self._urdf_text, urdf.as_uri())
        if skel is None:
            raise InputError(f"robot.model: DART could not load {urdf}")
        skel.setName("robot")
        skel.enableSelfCollisionCheck()  # else DART's filter skips every pair of the skeleton
        skel.enableAdjacentBodyCheck()  # adjacency is filtered here, through links without geometry
        self.skel = skel
        planar = skel.getJoint(PLANAR_JOINT)
        self.base_idx = [planar.getIndexInSkeleton(k) for k in range(3)]
        self.travel = np.clip(np.zeros(skel.getNumDofs()), skel.getPositionLowerLimits(), skel.getPositionUpperLimits())
        for joint, value in desc.travel.items():
            self.travel[skel.getJoint(joint).getIndexInSkeleton(0)] = value
        self.idx = [skel.getJoint(j).getIndexInSkeleton(0) for j in desc.arm.joints]
        lim = {limit.name: limit for limit in desc.limits}
        finite = [math.isfinite(lim[j].lower) and math.isfinite(lim[j].upper) for j in desc.arm.joints]
        self.lower = np.array([lim[j].lower if f else -math.pi for j, f in zip(desc.arm.joints, finite)])
        self.upper = np.array([lim[j].upper if f else math.pi for j, f in zip(desc.arm.joints, finite)])
        self.velocity = np.array([lim[j].velocity for j in desc.arm.joints])
        self.acceleration = np.array([lim[j].acceleration for j in desc.arm.joints])
        self.continuous = np.array([lim[j].kind == "continuous" for j in desc.arm.joints])
        self._wraps = bool(self.continuous.any())
        self._low, self._high = self.lower - 1e-9, self.upper + 1e-9  # a solution's limits, as accepted
        self._span = self.upper - self.lower
        self.tip = skel.getBodyNode(desc.arm.tip_link)
        self.root = skel.getBodyNode(desc.arm.root_link)
        offset = desc.arm.gripper_offset
        self.grip_offset = transform(offset[:3], offset[3:])  # gripper frame in the tip link
        self.grip_offset_inv = np.linalg.inv(self.grip_offset)
        self.chain = ChainIK(desc, urdf, skel, self.travel)
        self._whole_ik: tuple[DartHandle, DartHandle] | None = None  # `whole_robot_ik`, made when first used
        self._build_groups(detector)
        skel.setPositions(self.travel)

    def _build_groups(self, detector: DartHandle) -> None:
        skel, moved = self.skel, set(self.desc.arm.joints)
        bodies = [skel.getBodyNode(i) for i in range(skel.getNumBodyNodes())]
        shaped = [b for b in bodies if any(s.hasCollisionAspect() for s in b.getShapeNodes())]
        signature: dict[str, frozenset[str]] = {}
        for body in bodies:  # parents come before children in DART's body order
            parent, joint = body.getParentBodyNode(), body.getParentJoint().getName()
            above = signature[parent.getName()] if parent is not None else frozenset()
            signature[body.getName()] = above | ({joint} if joint in moved else set())
        self.signature = signature
        skel.setPositions(self.travel)
        self.container = _containers(shaped, signature)
        self.all_group = _group_of(detector, shaped)  # the whole robot: base and travel checks
        # The moving links against the world; a link inside a box rigid with it adds nothing.
        moving = [b for b in shaped if signature[b.getName()]]
        self.arm_group = _group_of(detector, [b for b in moving if b.getName() not in self.container])
        self.moving_group = _group_of(detector, moving)  # every moving link: to verify `arm_group` by
        tip_sig = signature[self.tip.getName()]
        self.body_group = _group_of(detector, [b for b in shaped if signature[b.getName()] != tip_sig])
        names = {b.getName() for b in shaped}
        skip = {frozenset((b.getName(), a)) for b in shaped if (a := _shaped_parent(b, names)) is not None}
        if self.desc.srdf is not None:
            skip |= srdf_disabled_pairs(Path(self.desc.srdf))
        pairs = [
            (a, b)
            for i, a in enumerate(shaped)
            for b in shaped[i + 1 :]
            if signature[a.getName()] != signature[b.getName()] and frozenset((a.getName(), b.getName())) not in skip
        ]
        self.skel.setPositions(self.travel)
        touching_names = _touching_pairs(self.all_group)
        touching = [(a, b) for a, b in pairs if frozenset((a.getName(), b.getName())) in touching_names]
        if touching and self.desc.srdf is not None:
            logger.info(
                "%s: %d link pairs touch in the travel configuration beyond the SRDF (not checked)",
                self.desc.name,
                len(touching),
            )
        candidates = [(a.getName(), b.getName()) for a, b in pairs if (a, b) not in touching]
        self.candidate_pairs = candidates
        self._detector = detector
        self._full: tuple[DartHandle, DartHandle, DartHandle] | None = None
        self.self_group, self.self_option, self._filter = self._self_check(candidates)
        key = pair_key(
            self._urdf_text,
            Path(self.desc.srdf).read_text() if self.desc.srdf is not None else "",
            self.desc.arm.joints,
            zip(self.lower, self.upper),
            self.travel,
            candidates,
        )
        listed = pair_list(self.desc.name, key, candidates, self._count_contacts)
        self.pair_list = listed
        kept = [(a, b) for a, b in candidates if (a, b) in listed.kept or (b, a) in listed.kept]
        kept = _implied_dropped(kept, self.container)
        self._full = (self.self_group, self.self_option, self._filter)
        self.checked_pairs = kept
        self.self_pairs = len(kept)
        self.self_group, self.self_option, self._filter = self._self_check(kept)
        self._self_result = dart.collision.CollisionResult()

    def self_hit(self) -> bool:
        """Self-collision of the robot as it stands (the checked pairs). With contact points
        only: most self queries find nothing, where a yes/no query first would only add its cost."""
        self._self_result.clear()
        return bool(self.self_group.collide(self.self_option, self._self_result))

    def _self_check(self, pairs: list[tuple[str, str]]) -> tuple[DartHandle, DartHandle, DartHandle]:
        """A collision group of the links in `pairs` and an option whose filter lets only those
        pairs through (group, option, filter: the option holds the filter by reference)."""
        skel = self.skel
        keep = {frozenset(p) for p in pairs}
        members = [skel.getBodyNode(n) for n in sorted({n for p in pairs for n in p})]
        filt = dart.collision.BodyNodeCollisionFilter()
        for i, a in enumerate(members):
            for b in members[i + 1 :]:
                if frozenset((a.getName(), b.getName())) not in keep:
                    filt.addBodyNodePairToBlackList(a, b)
        return _group_of(self._detector, members), dart.collision.CollisionOption(True, 1, filt), filt

    def _count_contacts(self, samples: int) -> dict[tuple[str, str], int]:
        """Per candidate pair, in how many of `samples` seeded uniform configurations of the
        planned joints (the rest at travel) it touches: the full filter, every pair reported."""
        rng = np.random.default_rng(SELF_COLLISION_SEED)
        counts: dict[frozenset[str], int] = {}
        for q in rng.uniform(self.lower, self.upper, size=(samples, len(self.idx))):
            self.set_arm(q)
            for pair in _touching_pairs(self.self_group, self._filter):
                counts[pair] = counts.get(pair, 0) + 1
        self.skel.setPositions(self.travel)
        out = {(a, b): counts.get(frozenset((a, b)), 0) for a, b in self.candidate_pairs}
        return out

    def self_collides(self, q: np.ndarray, full: bool = False) -> bool:
        """Self-collision at planned joints `q`: the sampled pair list, or with `full` every
        candidate pair (adjacent, SRDF and travel-contact pairs excluded) queried with contact
        points only: the check as it was before the pair list and the yes/no queries, kept to
        verify them."""
        self.set_arm(q)
        if not full or self._full is None:
            return self.self_hit()
        return bool(self._full[0].collide(self._full[1], dart.collision.CollisionResult()))

    def set_base(self, base: tuple[float, float, float]) -> None:
        """The base at `base`, every joint at its travel value."""
        q = self.travel.copy()
        q[self.base_idx] = base
        self.skel.setPositions(q)

    def set_arm(self, q: np.ndarray) -> None:
        self.skel.setPositions(self.idx, q)

    def arm(self) -> np.ndarray:
        return np.asarray(self.skel.getPositions()[self.idx], dtype=float)

    def travel_arm(self) -> np.ndarray:
        return self.travel[self.idx].copy()

    def whole_robot_ik(self, tip_goal: np.ndarray, seed: np.ndarray) -> np.ndarray:
        """The planned joints DART's IK reaches from `seed` for the tip link at `tip_goal` (4x4) on
        the whole robot, as `solve` did before `ChainIK`: kept to verify it (the arm ends there)."""
        if self._whole_ik is None:
            self._whole_ik = _make_ik(self.tip, self.idx, "s3o_whole_tip_target", URDF_IK_ITERATIONS, 1e-10)
        target, ik = self._whole_ik
        target.setTransform(_iso(tip_goal))
        self.set_arm(seed)
        ik.solveAndApply(True)
        return self.arm()

    def random_arm(self, rng: np.random.Generator) -> np.ndarray:
        """`rng.uniform(lower, upper)` to the bit (numpy's own formula, low + (high - low) * a
        uniform double; a test compares them), without its argument handling (~16 -> 2 µs)."""
        return self.lower + self._span * rng.random(len(self.lower))

    def base_pose(self) -> tuple[float, float, float]:
        q = self.skel.getPositions()
        return (float(q[self.base_idx[0]]), float(q[self.base_idx[1]]), float(q[self.base_idx[2]]))

    def root_inverse(self) -> np.ndarray:
        """The inverse of the arm root link's world transform (4x4): world points into the root frame."""
        m = np.asarray(self.root.getWorldTransform().matrix())
        out = np.eye(4)
        out[:3, :3] = m[:3, :3].T
        out[:3, 3] = -m[:3, :3].T @ m[:3, 3]
        return out

    def gripper(self) -> np.ndarray:
        """The gripper frame's world transform (4x4)."""
        return np.asarray(self.tip.getWorldTransform().matrix()) @ self.grip_offset

    def solve(self, goal: np.ndarray, seed: np.ndarray) -> tuple[np.ndarray | None, float]:
        """DART IK of the planned joints for the gripper frame at `goal` (4x4) from `seed`:
        (the solution if within `URDF_IK_TOLERANCE` and the joint limits, else None; its error)."""
        q = self.chain.solve(goal @ self.grip_offset_inv, seed, np.asarray(self.skel.getPositions()))
        if self._wraps:  # continuous joints into (-pi, pi]
            q[self.continuous] = np.arctan2(np.sin(q[self.continuous]), np.cos(q[self.continuous]))
        self.set_arm(q)
        err = _pose_error(self.gripper(), goal)
        inside = bool((q >= self._low).all() and (q <= self._high).all())
        return (q if err <= URDF_IK_TOLERANCE and inside else None), err


class ChainIK:
    """DART's IK of the gripper on a copy of the robot reduced to its arm chain (`chain_only`:
    the links from the root to the tip, on the same planar base): the same joints and bodies, so
    the same numbers to the bit as on the whole robot (a test compares them), but an IK
    iteration no longer updates the links hanging off the chain (TIAGo's ~40 hand links:
    ~10 % of an IK solve). The other joints of the chain follow the whole robot's at each solve."""

    def __init__(self, desc: RobotDescription, urdf: Path, whole: DartHandle, travel: np.ndarray) -> None:
        text = mount_on_planar_base(chain_only(urdf.read_text(), desc.arm.tip_link))
        skel = urdf_loader(desc.packages).parseSkeletonString(text, urdf.as_uri())
        if skel is None:
            raise InputError(f"robot.model: DART could not load the arm chain of {urdf}")
        self.skel = skel
        names = [skel.getDof(i).getName() for i in range(skel.getNumDofs())]
        self.idx = [skel.getJoint(j).getIndexInSkeleton(0) for j in desc.arm.joints]
        self.other = [i for i in range(len(names)) if i not in self.idx]
        self.other_whole = [whole.getDof(names[i]).getIndexInSkeleton() for i in self.other]
        skel.setPositions(travel[[whole.getDof(n).getIndexInSkeleton() for n in names]])
        self.target, self.ik = _make_ik(
            skel.getBodyNode(desc.arm.tip_link), self.idx, "s3o_tip_target", URDF_IK_ITERATIONS, 1e-10
        )

    def solve(self, tip_goal: np.ndarray, seed: np.ndarray, whole_positions: np.ndarray) -> np.ndarray:
        """The planned joints DART's IK reaches from `seed` for the tip link at `tip_goal` (4x4), the
        rest of the chain (base, unplanned joints) as in `whole_positions` (the whole robot's)."""
        self.skel.setPositions(self.other, whole_positions[self.other_whole])
        self.target.setTransform(_iso(tip_goal))
        self.skel.setPositions(self.idx, np.asarray(seed, dtype=float))
        self.ik.solveAndApply(True)
        return np.asarray(self.skel.getPositions()[self.idx], dtype=float)


class WarmCell:
    """One cell of `DartWorld.warm_seeds`' grid: per grasp rotation, the first of its seeds
    (travel, then the restarts drawn when the cell was made) whose IK solution at the cell's
    pose is free of self-collision, solved when first asked for, at base (0, 0, 0)."""

    def __init__(
        self, arm: UrdfArm, poses: list[np.ndarray], seeds: list[list[np.ndarray]], bound: ReachBound | None
    ) -> None:
        self._arm, self._poses, self._seeds, self._bound = arm, poses, seeds, bound
        self._found: dict[int, np.ndarray | None] = {}

    @property
    def rotations(self) -> int:
        return len(self._poses)

    def seed(self, k: int) -> np.ndarray | None:
        """Rotation k's solution (None: none of its seeds gave one)."""
        if k not in self._found:
            arm = self._arm
            now = np.array(arm.skel.getPositions())
            arm.set_base((0.0, 0.0, 0.0))  # solved in the base frame: the same joints for any query
            self._found[k] = None
            reachable = self._bound is None or self._bound.reachable(arm.root_inverse(), self._poses[k])
            for seed in self._seeds[k] if reachable else ():  # out of reach (proven): no seed solves it
                q, _ = arm.solve(self._poses[k], seed)
                if q is not None and not arm.self_collides(q):
                    self._found[k] = q
                    break
            arm.skel.setPositions(now)
        return self._found[k]


def urdf_loader(packages: Mapping[str, Path]) -> DartHandle:
    """A DartLoader that resolves `package://` URIs from `packages` and fixes the root to the world."""
    loader = dart.utils.DartLoader()
    for name, where in packages.items():
        loader.addPackageDirectory(name, str(where))
    options = dart.utils.DartLoaderOptions()
    options.mDefaultRootJointType = dart.utils.DartLoaderRootJointType.FIXED
    loader.setOptions(options)
    return loader


def _make_ik(
    body: DartHandle, dofs: list[int], name: str, iterations: int, tolerance: float
) -> tuple[DartHandle, DartHandle]:
    """DART's IK of `body` over the skeleton's `dofs` towards a new world-fixed target frame."""
    target = dart.dynamics.SimpleFrame(dart.dynamics.Frame.World(), name)
    ik = body.getOrCreateIK()
    ik.setDofs(dofs)
    ik.setTarget(target)
    solver = ik.getSolver()
    solver.setNumMaxIterations(iterations)
    solver.setTolerance(tolerance)
    return target, ik


def _group_of(detector: DartHandle, bodies: list) -> DartHandle:
    group = detector.createCollisionGroup()
    for body in bodies:
        group.addShapeFramesOf(body)
    return group


def _shaped_parent(body: DartHandle, shaped: set[str]) -> str | None:
    """The nearest ancestor with collision geometry: the link adjacent to `body`."""
    parent = body.getParentBodyNode()
    while parent is not None and parent.getName() not in shaped:
        parent = parent.getParentBodyNode()
    return None if parent is None else parent.getName()


def _containers(shaped: list, signature: Mapping[str, frozenset[str]]) -> dict[str, str]:
    """{link: the link whose one collision box holds all of its collision shapes}, among links
    rigid with each other (same planned-joint signature: no planned joint moves one against the
    other). A contained link touches nothing its box does not touch, so its pairs are implied by
    the box's (TIAGo's `hand_safety_box` holds the Hey5 hand's ~40 finger links). Each shape is
    bounded by the corners of its bounding box in its own frame (shapes with a mesh scale other
    than 1 are never contained: DART's mesh bounds may not include it)."""
    boxes = {}
    for body in shaped:
        nodes = [n for n in body.getShapeNodes() if n.hasCollisionAspect()]
        if len(nodes) == 1 and nodes[0].getShape().getType() == "BoxShape":
            half = np.asarray(nodes[0].getShape().getSize(), dtype=float) / 2
            boxes[body.getName()] = (np.linalg.inv(np.asarray(nodes[0].getWorldTransform().matrix())), half)
    inside: dict[str, list[str]] = {}
    for body in shaped:
        points = _shape_corners(body)
        if points is None:
            continue
        name = body.getName()
        inside[name] = [
            holder
            for holder, (inverse, half) in sorted(boxes.items())
            if holder != name
            and signature[holder] == signature[name]
            and bool(np.all(np.abs((points @ inverse.T)[:, :3]) <= half + 1e-9))
        ]
    holders = {b for b in boxes if not inside.get(b)}  # boxes inside no other box
    out = {}
    for name, found in inside.items():
        top = [h for h in found if h in holders]
        if top:
            out[name] = top[0]
    return out


def _shape_corners(body: DartHandle) -> np.ndarray | None:
    """World points (K, 4) whose convex hull holds every collision shape of `body`: the corners
    of each shape's bounding box in its own frame (None: a shape with a mesh scale, or none)."""
    corners = []
    for node in body.getShapeNodes():
        if not node.hasCollisionAspect():
            continue
        shape = node.getShape()
        if hasattr(shape, "getScale") and not np.allclose(np.asarray(shape.getScale()), 1.0):
            return None
        box = shape.getBoundingBox()
        lo, hi = np.asarray(box.getMin(), dtype=float), np.asarray(box.getMax(), dtype=float)
        local = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        corners.append(local @ np.asarray(node.getWorldTransform().matrix()).T)
    return np.vstack(corners) if corners else None


def _implied_dropped(pairs: list[tuple[str, str]], container: Mapping[str, str]) -> list[tuple[str, str]]:
    """`pairs` less those implied by another checked pair: (a, x) goes when a's box `container[a]`
    is checked against x (a box is never contained, so the implication ends in a kept pair)."""
    checked = {frozenset(p) for p in pairs}

    def implied(a: str, x: str) -> bool:
        holder = container.get(a)
        return holder is not None and holder != x and frozenset((holder, x)) in checked

    return [(a, b) for a, b in pairs if not (implied(a, b) or implied(b, a))]


def _touching_pairs(group: DartHandle, pairs: DartHandle = None) -> set[frozenset[str]]:
    """The body pairs of `group` in contact now (one self-collision query, every pair reported;
    only those a filter `pairs` lets through)."""
    option = (
        dart.collision.CollisionOption(True, 1_000_000)
        if pairs is None
        else dart.collision.CollisionOption(True, 1_000_000, pairs)
    )
    option.maxNumContactsPerPair = 1
    result = dart.collision.CollisionResult()
    group.collide(option, result)
    out = set()
    for contact in result.getContacts():
        a = contact.collisionObject1.getShapeFrame().asShapeNode().getBodyNodePtr().getName()
        b = contact.collisionObject2.getShapeFrame().asShapeNode().getBodyNodePtr().getName()
        out.add(frozenset((a, b)))
    return out


def _pose_error(actual: np.ndarray, goal: np.ndarray) -> float:
    """max(position error in m, rotation error in rad) of a 4x4 pose."""
    lin = float(np.linalg.norm(actual[:3, 3] - goal[:3, 3]))
    return max(lin, rotation_angle(actual[:3, :3], goal[:3, :3]))
