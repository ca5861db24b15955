"""The base footprint: the base links' collision geometry projected to the floor.

Every collision shape of the named links (boxes, cylinders, spheres and meshes: binary STLs
read here as trimesh reads them, other files with trimesh) is placed in the base frame at the travel configuration, its points are projected
onto the floor plane and the convex hull of all of them is the footprint (simplified to 5 mm
and rounded to 1 mm so the polygon stays short and stable). The navigation map inflates
obstacles by the footprint's circumscribed radius about the base-frame origin, so a path on
the map is free at any heading.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from shapely.geometry import MultiPoint, Polygon

from s3o_compile.errors import InputError
from s3o_compile.robot.packages import resolve_uri
from s3o_compile.robot.urdf import Geometry, UrdfModel

_CIRCLE = 32  # points on a projected circle
SIMPLIFY_M = 0.005


def shape_points(shape: Geometry, packages: Mapping[str, Path], base: Path) -> np.ndarray:
    """(n, 3) points whose convex hull is the shape, in the link frame."""
    if shape.kind == "box":
        half = np.asarray(shape.size) / 2.0
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
        local = corners * half
    elif shape.kind in ("cylinder", "sphere"):
        t = np.linspace(0.0, 2.0 * math.pi, _CIRCLE, endpoint=False)
        ring = np.stack([shape.radius * np.cos(t), shape.radius * np.sin(t)], axis=1)
        if shape.kind == "cylinder":  # its axis is the link's z
            local = np.concatenate([np.c_[ring, np.full(_CIRCLE, z)] for z in (-shape.length / 2, shape.length / 2)])
        else:  # a sphere: three great circles bound its projection under any rotation
            zeros = np.zeros(_CIRCLE)
            local = np.concatenate([np.c_[ring, zeros], np.c_[ring[:, 0], zeros, ring[:, 1]], np.c_[zeros, ring]])
    else:
        local = mesh_points(resolve_uri(shape.filename, packages, base)) * np.asarray(shape.scale)
    homogeneous = np.c_[local, np.ones(len(local))]
    return (homogeneous @ shape.origin.T)[:, :3]


def mesh_points(path: Path) -> np.ndarray:
    """The convex-hull vertices of a mesh file (STL, DAE, OBJ ...): a binary STL by
    `stl_hull_points` (trimesh's own numbers without its ~0.45 s import), else via trimesh."""
    if not path.is_file():
        raise InputError(f"{path}: mesh file not found")
    fast = stl_hull_points(path)
    if fast is not None:
        return fast
    import trimesh

    try:
        loaded: Any = trimesh.load(str(path), force="mesh")
    except Exception as exc:  # trimesh raises many kinds on a bad file
        raise InputError(f"{path}: cannot read the mesh ({exc})") from None
    vertices = np.asarray(loaded.vertices, dtype=np.float64)
    if not len(vertices):
        raise InputError(f"{path}: the mesh has no vertices")
    try:
        return np.asarray(loaded.convex_hull.vertices, dtype=np.float64)
    except Exception:  # a degenerate (flat) mesh has no 3-D hull: its vertices bound it too
        return vertices


_STL_HEADER = np.dtype([("header", np.void, 80), ("face_count", "<u4")])
_STL_FACE = np.dtype([("normals", "<f4", (3,)), ("vertices", "<f4", (3, 3)), ("attributes", "<u2")])
_MERGE_DIGITS = 8  # trimesh's tol.merge = 1e-8: vertices equal to 8 decimals are one vertex
_HULL_OPTIONS = "QbB Pp Qt"  # trimesh.convex's default qhull options
_ZERO = float(np.finfo(np.float64).resolution * 100)  # trimesh's tol.zero: a face with |cross| <= this is dropped


def _first_rows(points: np.ndarray) -> np.ndarray:
    """Indices of the first of each group of points equal to 8 decimals, in order (trimesh's
    `merge_vertices` with `unique_rows(keep_order=True)`: exact integer rows, first kept)."""
    keys = (points * 10**_MERGE_DIGITS).round().astype(np.int64)
    return np.sort(np.unique(keys, axis=0, return_index=True)[1])


def stl_hull_points(path: Path) -> np.ndarray | None:
    """What `trimesh.load(path, force="mesh").convex_hull.vertices` returns for a binary STL,
    computed the way trimesh 5 does it, or None when the file is not a binary STL or qhull
    needs trimesh's retry (then trimesh itself is asked).

    trimesh reads the float32 corners as float64 (`exchange.stl`), merges the corners equal to
    8 decimals keeping each first one in file order (`grouping.merge_vertices`), takes scipy's
    qhull hull with `QbB Pp Qt` and keeps its vertices in index order; the hull mesh drops its
    faces of |cross| <= tol.zero and merges again over the vertices the kept faces use
    (`convex.convex_hull`). `tests/test_robot_footprint.py` compares this with trimesh on
    every STL of example-robot-data, bit for bit."""
    from scipy.spatial import ConvexHull, QhullError

    if path.suffix.lower() != ".stl":  # trimesh picks the reader by the extension
        return None
    data = path.read_bytes()
    if len(data) < _STL_HEADER.itemsize:
        return None
    count = int(np.frombuffer(data, dtype=_STL_HEADER, count=1)["face_count"][0])
    if count == 0 or len(data) - _STL_HEADER.itemsize != count * _STL_FACE.itemsize:
        return None  # ASCII STL, or not an STL: trimesh decides
    faces = np.frombuffer(data, dtype=_STL_FACE, offset=_STL_HEADER.itemsize)
    corners = np.asarray(faces["vertices"].reshape((-1, 3)), dtype=np.float64)
    if not np.isfinite(corners).all():
        return None
    vertices = corners[_first_rows(corners)]
    try:
        hull = ConvexHull(vertices, qhull_options=_HULL_OPTIONS)
    except (QhullError, ValueError):
        return None  # trimesh retries with other options
    vid = np.sort(hull.vertices)
    index = np.zeros(len(hull.points), dtype=np.int64)
    index[vid] = np.arange(len(vid))
    simplices = index[hull.simplices]
    points = hull.points[vid]
    triangles = points[simplices]
    edges = triangles[:, 1:, :] - triangles[:, :2, :]
    cross = np.cross(edges[:, 0], edges[:, 1])
    kept = simplices[np.sqrt(np.dot(cross * cross, [1.0] * 3)) > _ZERO]
    if not len(kept):
        return None
    used = np.zeros(len(points), dtype=bool)
    used[kept] = True
    points = points[used]
    return np.array(points[_first_rows(points)], dtype=np.float64)


def base_points(
    model: UrdfModel, frame: str, links: Sequence[str], config: dict[str, float], packages: Mapping[str, Path]
) -> np.ndarray:
    """(n, 3) points of the collision shapes of `links` in the base frame."""
    chunks = []
    for link in links:
        pose = model.link_pose(frame, link, config) if link != frame else np.eye(4)
        for shape in model.collisions.get(link, ()):
            points = shape_points(shape, packages, model.path.parent)
            chunks.append((np.c_[points, np.ones(len(points))] @ pose.T)[:, :3])
    if not chunks:
        raise InputError(f"none of the links {', '.join(links)} has collision geometry in {model.path.name}")
    return np.concatenate(chunks)


def footprint_polygon(points: np.ndarray) -> tuple[tuple[float, float], ...]:
    """Counter-clockwise convex hull of the points' floor projection, simplified and rounded to mm."""
    hull = MultiPoint([tuple(p) for p in np.round(points[:, :2], 6)]).convex_hull
    if not isinstance(hull, Polygon) or hull.area <= 0:
        raise InputError("the base's collision geometry has no area seen from above")
    simple = hull.simplify(SIMPLIFY_M, preserve_topology=True)
    ring = simple.exterior
    coords = list(ring.coords)[:-1]
    if not ring.is_ccw:
        coords.reverse()
    return tuple((round(x, 3) + 0.0, round(y, 3) + 0.0) for x, y in coords)


def circumscribed_radius(polygon: Sequence[tuple[float, float]]) -> float:
    """Largest distance of a footprint vertex from the base-frame origin, rounded up to mm."""
    return math.ceil(max(math.hypot(x, y) for x, y in polygon) * 1000.0 - 1e-9) / 1000.0
