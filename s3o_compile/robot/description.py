"""`s3o-robot/1` robot files: what the planner needs to know about a URDF mobile manipulator.

A robot file names its URDF (a `package://` URI or a path relative to the file), the base
frame and the links whose collision geometry makes the footprint, the arm chain (root and
tip links, the gripper frame in the tip, the approach axis), the joints the planner moves
and the travel configuration of every joint, the grasp approach with its tolerances, and
the base and joint speed limits (docs/robots.md). `read_robot` checks every name against
the URDF, so a wrong link or joint is one line naming the field, exit 2.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.errors import InputError, SceneError
from s3o_compile.io import jsonread as jr
from s3o_compile.robot import derived
from s3o_compile.robot.footprint import base_points, circumscribed_radius, footprint_polygon
from s3o_compile.robot.packages import resolve_packages, resolve_uri
from s3o_compile.robot.urdf import Joint, UrdfModel, load_urdf, transform

FORMAT = "s3o-robot/1"
APPROACHES = ("top-down", "side")
NAME_PATTERN = r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}"
DEFAULT_HEIGHTS = (0.5, 0.75, 1.0)
_LENGTH = jr.bounded(0.0, 10.0, low_open=True)
_RATE = jr.bounded(0.0, 1000.0, low_open=True)
_OFFSET = jr.bounded(-10.0, 10.0)


@dataclass(frozen=True)
class JointLimit:
    """Position, velocity (URDF `<limit>`) and acceleration (robot file) of a planned joint."""

    name: str
    kind: str
    lower: float
    upper: float
    velocity: float
    acceleration: float

    def to_json(self) -> dict[str, Any]:
        def num(v: float) -> float | None:
            return v if math.isfinite(v) else None

        return {
            "name": self.name,
            "kind": self.kind,
            "lower": num(self.lower),
            "upper": num(self.upper),
            "velocity": num(self.velocity),
            "acceleration": self.acceleration,
        }


@dataclass(frozen=True)
class BaseSpec:
    """The mobile base: its frame (origin = base centre on the floor, x forward), footprint and limits."""

    frame: str
    links: tuple[str, ...]
    footprint: tuple[tuple[float, float], ...]
    radius: float  # circumscribed radius of the footprint about the frame origin
    height: float  # top of the base links' collision geometry
    max_speed: float  # m/s
    max_acceleration: float  # m/s^2
    max_yaw_rate: float  # rad/s
    max_yaw_acceleration: float  # rad/s^2
    speed: float  # the planning speed a scene gets by default (the paper's v)
    sources: str = ""


@dataclass(frozen=True)
class ArmSpec:
    """The arm chain: root and tip links, the gripper frame in the tip, the planned joints."""

    root_link: str
    tip_link: str
    gripper_offset: tuple[float, float, float, float, float, float]  # xyz + rpy in the tip link
    approach_axis: tuple[float, float, float]  # unit vector in the gripper frame, towards the object
    joints: tuple[str, ...]

    @property
    def gripper_transform(self) -> np.ndarray:
        return transform(self.gripper_offset[:3], self.gripper_offset[3:])


@dataclass(frozen=True)
class GraspSpec:
    """How the gripper meets an object: top-down (approach axis down) or side (horizontal)."""

    approach: str
    angle_tolerance: float  # rad
    height_tolerance: float  # m
    height_above_table: float  # m: gripper frame above the table top when grasping


@dataclass(frozen=True)
class EnvelopeSpec:
    table_heights: tuple[float, ...] = DEFAULT_HEIGHTS
    samples: int = 500
    seed: int = 0


@dataclass(frozen=True, eq=False)
class RobotDescription:
    """A parsed, checked robot file (compare by identity: one per file, cached by `load_robot`)."""

    name: str
    source: str  # the robot file, absolute
    urdf: Path
    packages: dict[str, Path]
    srdf: Path | None
    base: BaseSpec
    arm: ArmSpec
    travel: dict[str, float]  # every moving joint not at 0 in the travel configuration
    limits: tuple[JointLimit, ...]
    grasp: GraspSpec
    envelope_spec: EnvelopeSpec
    document: dict[str, Any] = field(repr=False)  # the file's normal form
    model: UrdfModel = field(repr=False)
    derived_key: str | None = None  # the content hash of the cached derivations (`derived`); None: not cached
    _derived: dict[str, Any] = field(default_factory=dict, repr=False)  # the cached derivations read at load
    _envelopes: dict[float, Any] = field(default_factory=dict, repr=False)

    # R3's names for the base (aliases).
    @property
    def footprint(self) -> tuple[tuple[float, float], ...]:
        return self.base.footprint

    @property
    def footprint_radius(self) -> float:
        return self.base.radius

    @property
    def radius(self) -> float:
        return self.base.radius

    @property
    def max_speed(self) -> float:
        return self.base.max_speed

    @property
    def linear_accel(self) -> float:
        return self.base.max_acceleration

    @property
    def max_angular_speed(self) -> float:
        return self.base.max_yaw_rate

    @property
    def angular_accel(self) -> float:
        return self.base.max_yaw_acceleration

    @property
    def dof(self) -> int:
        """Degrees of freedom the planner moves: the arm joints plus the base's x, y, yaw."""
        return len(self.arm.joints) + 3

    def configuration(self, **overrides: float) -> dict[str, float]:
        """The travel configuration of every moving joint (0 clamped into limits unless named)."""
        out = {j.name: j.clamp(0.0) for j in self.model.joints.values() if j.moves}
        out.update(self.travel)
        out.update(overrides)
        return out

    def envelope(self, table_height: float) -> Any:
        """The reach envelope (`s3o_compile.robot.envelope.ReachEnvelope`) at this table height
        (mm-rounded key; computed once per description and height)."""
        from s3o_compile.robot.envelope import reach_envelope

        key = round(float(table_height), 3)
        if key not in self._envelopes:
            found = derived.envelope_from(self._derived, key) if self.derived_key else None
            if found is None:
                found = reach_envelope(self, key)
                if self.derived_key:
                    self._derived.update(derived.write(self.name, self.derived_key, **derived.envelope_entry(found)))
            self._envelopes[key] = found
        return self._envelopes[key]

    @property
    def reach(self) -> float:
        """The largest r_max over the reference table heights (the scene's `robot.reach`)."""
        return max(self.envelope(h).r_max for h in self.envelope_spec.table_heights)

    def to_json(self) -> dict[str, Any]:
        """A deep copy: descriptions are cached per process, so a caller's edits must not leak."""
        return copy.deepcopy(self.document)


# -- reading ---------------------------------------------------------------------------------


def _string(value: Any, path: str) -> str:
    if not isinstance(value, str) or not value:
        raise SceneError(path, f"expected a non-empty string, got {jr.kind(value)}")
    return value


def _strings(reader: jr.Reader, key: str, required: bool = True) -> tuple[str, ...]:
    return tuple(_string(v, p) for v, p in jr.items(reader, key, required=required))


def _link(model: UrdfModel, name: str, path: str) -> str:
    if name not in model.links:
        raise SceneError(path, f"{name!r} is not a link of {model.path.name}")
    return name


def _joint(model: UrdfModel, name: str, path: str) -> Joint:
    joint = model.joints.get(name)
    if joint is None:
        raise SceneError(path, f"{name!r} is not a joint of {model.path.name}")
    if not joint.moves:
        raise SceneError(path, f"{name!r} is a {joint.kind} joint of {model.path.name}, not one that moves")
    return joint


def _unit(value: Any, path: str) -> tuple[float, float, float]:
    x, y, z = jr.vector(3)(value, path)
    norm = math.sqrt(x * x + y * y + z * z)
    if norm < 1e-9:
        raise SceneError(path, "must not be the zero vector")
    return (x / norm, y / norm, z / norm)


def read_robot(document: Any, source: Path) -> RobotDescription:
    """Parse and check a decoded robot file (`source`: its path; relative names resolve
    against its folder)."""
    base_dir = source.parent
    root = jr.Reader(document, "")
    fmt = root.get("format", lambda v, p: v)
    if fmt != FORMAT:
        raise SceneError("format", f"expected {FORMAT!r}, got {fmt!r}")
    name = root.get("name", jr.matching(NAME_PATTERN, "robot name"))
    pk = root.object("packages", default_empty=True)
    raw_packages = {key: pk.get(key, _string) for key in sorted(pk.value)}
    pk.finish()
    packages = resolve_packages(raw_packages, base_dir)
    urdf_ref = root.get("urdf", _string)
    try:
        urdf = resolve_uri(urdf_ref, packages, base_dir)
    except InputError as exc:
        raise SceneError("urdf", str(exc)) from None
    if not urdf.is_file():
        raise SceneError("urdf", f"{urdf_ref!r}: no such file ({urdf})")
    srdf_ref = root.get("srdf", lambda v, p: None if v is None else _string(v, p), None)
    srdf = None
    if srdf_ref is not None:
        srdf = resolve_uri(srdf_ref, packages, base_dir)
        if not srdf.is_file():
            raise SceneError("srdf", f"{srdf_ref!r}: no such file ({srdf})")
    try:
        model = load_urdf(urdf)
    except InputError as exc:
        raise SceneError("urdf", str(exc)) from None

    travel_reader = root.object("travel", default_empty=True)
    travel: dict[str, float] = {}
    for key in sorted(travel_reader.value):
        path = travel_reader.sub(key)
        joint = _joint(model, key, path)
        value = travel_reader.get(key, jr.number)
        if not joint.lower - 1e-9 <= value <= joint.upper + 1e-9:
            raise SceneError(path, f"{value:g} is outside the joint's limits [{joint.lower:g}, {joint.upper:g}]")
        travel[key] = value
    travel_reader.finish()
    config = {j.name: j.clamp(0.0) for j in model.joints.values() if j.moves} | travel

    br = root.object("base")
    frame = _link(model, br.get("frame", _string), br.sub("frame"))
    links = _strings(br, "links")
    if not links:
        raise SceneError(br.sub("links"), "at least one link is required")
    for i, link in enumerate(links):
        _link(model, link, f"{br.sub('links')}[{i}]")
        if link != frame and model.path_joints(frame, link) is None:
            raise SceneError(
                f"{br.sub('links')}[{i}]", f"{link!r} is not below base.frame {frame!r} in {model.path.name}"
            )
    key = _derivation_key(document, urdf, model, links, packages)
    cached = derived.read(name, key) if key else {}
    hit = derived.footprint_from(cached)
    if hit is None:
        try:
            points = base_points(model, frame, links, config, packages)
            polygon = footprint_polygon(points)
        except InputError as exc:
            raise SceneError(br.sub("links"), str(exc)) from None
        top = round(float(points[:, 2].max()), 3)
        if key:
            cached = derived.write(name, key, **derived.footprint_entry(polygon, top))
    else:
        polygon, top = hit
    base = BaseSpec(
        frame=frame,
        links=links,
        footprint=polygon,
        radius=circumscribed_radius(polygon),
        height=top,
        max_speed=br.get("max_speed", _RATE),
        max_acceleration=br.get("max_acceleration", _RATE),
        max_yaw_rate=br.get("max_yaw_rate", _RATE),
        max_yaw_acceleration=br.get("max_yaw_acceleration", _RATE),
        speed=br.get("speed", jr.bounded(1e-3, 100.0), 0.4),
        sources=br.get("sources", _string, ""),
    )
    br.finish()

    ar = root.object("arm")
    root_link = _link(model, ar.get("root_link", _string), ar.sub("root_link"))
    if root_link != frame and model.path_joints(frame, root_link) is None:
        raise SceneError(ar.sub("root_link"), f"{root_link!r} is not below base.frame {frame!r} in {model.path.name}")
    tip_link = _link(model, ar.get("tip_link", _string), ar.sub("tip_link"))
    chain = model.path_joints(root_link, tip_link)
    if chain is None or tip_link == root_link:
        raise SceneError(
            ar.sub("tip_link"), f"{tip_link!r} is not below arm.root_link {root_link!r} in {model.path.name}"
        )
    offset = ar.get("gripper_offset", jr.vector(6, _OFFSET), (0.0,) * 6)
    approach_axis = ar.get("approach_axis", _unit)
    joint_names = _strings(ar, "joints")
    if not joint_names:
        raise SceneError(ar.sub("joints"), "at least one joint is required")
    on_chain = {j.name for j in chain}
    for i, joint_name in enumerate(joint_names):
        path = f"{ar.sub('joints')}[{i}]"
        _joint(model, joint_name, path)
        if joint_name not in on_chain:
            raise SceneError(path, f"{joint_name!r} is not on the chain {root_link} -> {tip_link}")
        if joint_name in joint_names[:i]:
            raise SceneError(path, f"{joint_name!r} is named twice")
    order = [j.name for j in chain]
    joint_names = tuple(sorted(joint_names, key=order.index))
    acceleration = ar.get("acceleration", _RATE)
    scale = ar.get("velocity_scale", jr.bounded(0.0, 1.0, low_open=True), 1.0)
    limits = []
    for joint_name in joint_names:
        joint = model.joints[joint_name]
        if not math.isfinite(joint.velocity):
            raise SceneError(ar.sub("joints"), f"{joint_name!r} has no <limit velocity> in {model.path.name}")
        limits.append(
            JointLimit(joint_name, joint.kind, joint.lower, joint.upper, joint.velocity * scale, acceleration)
        )
    arm = ArmSpec(root_link, tip_link, offset, approach_axis, joint_names)
    ar.finish()

    gr = root.object("grasp")
    approach = gr.get("approach", _string)
    if approach not in APPROACHES:
        raise SceneError(gr.sub("approach"), f"expected one of {', '.join(APPROACHES)}, got {approach!r}")
    grasp = GraspSpec(
        approach=approach,
        angle_tolerance=math.radians(gr.get("angle_tolerance_deg", jr.bounded(0.0, 90.0, low_open=True), 10.0)),
        height_tolerance=gr.get("height_tolerance", jr.bounded(0.0, 0.5, low_open=True), 0.01),
        height_above_table=gr.get("height_above_table", jr.bounded(0.0, 1.0), 0.07),
    )
    gr.finish()

    er = root.object("envelope", default_empty=True)
    heights = tuple(jr.bounded(0.05, 3.0)(v, p) for v, p in jr.items(er, "table_heights", required=False))
    spec = EnvelopeSpec(
        table_heights=heights or DEFAULT_HEIGHTS,
        samples=er.get("samples", jr.integer(100, 200_000), 500),
        seed=er.get("seed", jr.integer(0, 2**32 - 1), 0),
    )
    er.finish()
    notes = root.get("notes", _string, "")
    root.finish()

    normal = {
        "format": FORMAT,
        "name": name,
        "urdf": urdf_ref,
        "srdf": srdf_ref,
        "packages": raw_packages,
        "base": {
            "frame": frame,
            "links": list(links),
            "max_speed": base.max_speed,
            "max_acceleration": base.max_acceleration,
            "max_yaw_rate": base.max_yaw_rate,
            "max_yaw_acceleration": base.max_yaw_acceleration,
            "speed": base.speed,
            "sources": base.sources,
        },
        "arm": {
            "root_link": root_link,
            "tip_link": tip_link,
            "gripper_offset": list(offset),
            "approach_axis": list(approach_axis),
            "joints": list(joint_names),
            "acceleration": acceleration,
            "velocity_scale": scale,
        },
        "travel": dict(travel),
        "grasp": {
            "approach": approach,
            "angle_tolerance_deg": round(math.degrees(grasp.angle_tolerance), 9),
            "height_tolerance": grasp.height_tolerance,
            "height_above_table": grasp.height_above_table,
        },
        "envelope": {"table_heights": list(spec.table_heights), "samples": spec.samples, "seed": spec.seed},
        "notes": notes,
    }
    return RobotDescription(
        name=name,
        source=str(source),
        urdf=urdf,
        packages=packages,
        srdf=srdf,
        base=base,
        arm=arm,
        travel=travel,
        limits=tuple(limits),
        grasp=grasp,
        envelope_spec=spec,
        document=normal,
        model=model,
        derived_key=key,
        _derived=cached,
    )


def _derivation_key(
    document: Any, urdf: Path, model: UrdfModel, links: tuple[str, ...], packages: dict[str, Path]
) -> str | None:
    """The content hash the derived numbers are cached under (`derived`): the robot file's
    document, its URDF and the base links' mesh files; None when a file cannot be read (the
    footprint's own error then names a missing mesh)."""
    files = [urdf]
    for link in links:
        for shape in model.collisions.get(link, ()):
            if shape.kind not in ("box", "cylinder", "sphere"):
                try:
                    mesh = resolve_uri(shape.filename, packages, model.path.parent)
                except InputError:
                    return None
                if not mesh.is_file():
                    return None
                files.append(mesh)
    try:
        return derived.derivation_key(document, files)
    except (OSError, TypeError, ValueError):
        return None
