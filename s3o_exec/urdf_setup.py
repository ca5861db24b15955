"""URDF text and grasp geometry for DART's URDF robots (no dartpy here: `dart_world` uses it).

A robot file's URDF is loaded as it ships, with three changes made on its text: the visual
elements go (nothing renders them, and their meshes would double the load time), and its root
link is mounted on a planar joint (x, y, yaw) under a new world-fixed link, so the base is
driven like the built-in robot's. The SRDF's `disable_collisions` pairs filter self-collision
where a robot ships one. The grasp targets are rotations that turn the gripper's approach axis
down (top-down) or towards the object (side) at a few rolls about it.
"""

from __future__ import annotations

import functools
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

ODOM_LINK = "s3o_odom"
PLANAR_JOINT = "s3o_base_planar"
_VISUAL = re.compile(r"<visual\b[^>]*/>|<visual\b.*?</visual>", re.DOTALL)


def root_link(urdf_text: str) -> str:
    """The URDF's root: the one link that is no joint's child."""
    tree = ET.fromstring(urdf_text)
    links = [link.get("name", "") for link in tree.iter("link")]
    children = {child.get("link") for joint in tree.iter("joint") for child in joint.iter("child")}
    roots = [name for name in links if name not in children]
    if len(roots) != 1:
        raise ValueError(f"urdf: expected one root link, found {len(roots)}")
    return roots[0]


def mount_on_planar_base(urdf_text: str) -> str:
    """The URDF without visuals and with its root link on a planar joint (x, y, yaw) under
    `ODOM_LINK`, which DART loads as fixed to the world. Links without an `<inertial>`
    (frames) get a tiny one, as do massless ones: DART warns on stderr about each otherwise."""
    root = root_link(urdf_text)
    text = _ZERO_MASS.sub('<mass value="0.001"/>', _LINK.sub(_with_inertial, _VISUAL.sub("", urdf_text)))
    mount = (
        f'<link name="{ODOM_LINK}">{_INERTIAL}</link>'
        f'<joint name="{PLANAR_JOINT}" type="planar"><parent link="{ODOM_LINK}"/>'
        f'<child link="{root}"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>'
    )
    end = text.rindex("</robot>")
    return text[:end] + mount + text[end:]


def chain_only(urdf_text: str, tip_link: str) -> str:
    """The URDF reduced to the links and joints from its root down to `tip_link`, without
    collision geometry: an IK of the tip needs nothing else (`dart_world.ChainIK`)."""
    tree = ET.fromstring(urdf_text)

    def end(joint: ET.Element, tag: str) -> str:
        element = joint.find(tag)
        return "" if element is None else element.get("link", "")

    parent = {end(j, "child"): j for j in tree.findall("joint")}
    keep, link = set(), tip_link
    while link not in keep:
        keep.add(link)
        joint = parent.get(link)
        if joint is None:
            break
        link = end(joint, "parent")
    for element in list(tree):
        kept = element.get("name") in keep if element.tag == "link" else end(element, "child") in keep
        if element.tag not in ("link", "joint") or not kept:  # materials, transmissions, gazebo tags go too
            tree.remove(element)
    for link_element in tree.findall("link"):
        for collision in link_element.findall("collision"):
            link_element.remove(collision)
    return ET.tostring(tree, encoding="unicode")


_ZERO_MASS = re.compile(r'<mass\s+value="0(\.0*)?"\s*/>')
_LINK = re.compile(r"<link\b([^>]*?)(/>|>(.*?)</link>)", re.DOTALL)
_INERTIAL = (
    '<inertial><mass value="0.001"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>'
)


def _with_inertial(match: re.Match[str]) -> str:
    body = match.group(3) or ""
    if "<inertial" in body:
        return match.group(0)
    return f"<link{match.group(1)}>{_INERTIAL}{body}</link>"


def srdf_disabled_pairs(path: Path) -> set[frozenset[str]]:
    """The link pairs an SRDF excludes from self-collision (`disable_collisions`)."""
    tree = ET.parse(path).getroot()
    return {
        frozenset((d.get("link1", ""), d.get("link2", "")))
        for d in tree.iter("disable_collisions")
        if d.get("link1") and d.get("link2")
    }


def _perpendicular(axis: np.ndarray) -> np.ndarray:
    """A fixed unit vector perpendicular to `axis` (the gripper frame's least aligned axis, made orthogonal)."""
    e = np.eye(3)[int(np.argmin(np.abs(axis)))]
    c = e - axis * float(axis @ e)
    return c / np.linalg.norm(c)


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """u x v of two 3-vectors (np.cross's arithmetic, without its overhead: grasp trials call it often)."""
    return np.array([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]])


@functools.cache
def _local_frame(approach_axis: tuple[float, float, float]) -> np.ndarray:
    """The gripper-frame basis (approach axis, a fixed perpendicular, their cross product) as columns."""
    a = np.asarray(approach_axis, dtype=float)
    a /= np.linalg.norm(a)
    c = _perpendicular(a)
    local = np.column_stack([a, c, _cross(a, c)])
    local.setflags(write=False)
    return local


def grasp_rotations(approach_axis: tuple[float, float, float], approach: str, bearing: float) -> list[np.ndarray]:
    """World rotations of the gripper frame for a grasp, best first: the approach axis (in
    the gripper frame) points down (`top-down`) or along `bearing` (`side`, horizontal),
    at rolls about it; the first roll lines the gripper's side axis up with the bearing."""
    local_t = _local_frame(tuple(float(v) for v in approach_axis)).T
    out = []
    if approach == "side":
        d = np.array([math.cos(bearing), math.sin(bearing), 0.0])
        up = np.array([0.0, 0.0, 1.0])
        sides = [up, -up, _cross(up, d), -_cross(up, d)]
    else:
        d = np.array([0.0, 0.0, -1.0])
        sides = [np.array([math.cos(bearing + r), math.sin(bearing + r), 0.0]) for r in _ROLLS]
    for w in sides:
        out.append(np.column_stack([d, w, _cross(d, w)]) @ local_t)
    return out


def grasp_rotation_near(
    approach_axis: tuple[float, float, float], approach: str, bearing: float, rotation: np.ndarray
) -> np.ndarray:
    """The grasp rotation (approach axis exactly as `grasp_rotations` wants it) whose roll
    about that axis is the nearest to `rotation`'s: the target for an IK seed that already
    grasps nearly right."""
    a = np.asarray(approach_axis, dtype=float)
    a /= np.linalg.norm(a)
    c = _perpendicular(a)
    local = np.column_stack([a, c, np.cross(a, c)])
    if approach == "side":
        d = np.array([math.cos(bearing), math.sin(bearing), 0.0])
    else:
        d = np.array([0.0, 0.0, -1.0])
    w = rotation @ c
    w = w - d * float(w @ d)
    if np.linalg.norm(w) < 1e-9:  # the side axis along the approach: any roll
        w = _perpendicular(d)
    w /= np.linalg.norm(w)
    return np.column_stack([d, w, np.cross(d, w)]) @ local.T


_ROLLS = (0.0, math.pi / 2, -math.pi / 2, math.pi, math.pi / 4, -math.pi / 4, 3 * math.pi / 4, -3 * math.pi / 4)


def rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    """The angle (rad) of the rotation between two rotation matrices."""
    cos_angle = (float(np.trace(a.T @ b)) - 1.0) / 2.0
    return math.acos(min(1.0, max(-1.0, cos_angle)))
