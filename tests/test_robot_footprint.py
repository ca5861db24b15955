"""The footprint's binary-STL reader (`footprint.stl_hull_points`) gives trimesh's numbers bit
for bit: the same convex-hull vertices in the same order, so footprints, robot scenes and
compiled folders do not change when a robot load skips trimesh's ~0.45 s import."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.robot.footprint import mesh_points, stl_hull_points
from s3o_compile.robot.packages import example_robot_data_dir

trimesh = pytest.importorskip("trimesh")
ERD = example_robot_data_dir() or Path("/nonexistent")
STLS = sorted(p for p in ERD.rglob("*") if p.suffix.lower() == ".stl")
BASES = ["tiago_description/meshes/pmb2/base/base_collision.stl", "pr2_description/meshes/base_v0/base_L.stl"]


def trimesh_points(path: Path) -> np.ndarray:
    """What `footprint.mesh_points` returned before the reader: trimesh's hull vertices."""
    return np.asarray(trimesh.load(str(path), force="mesh").convex_hull.vertices, dtype=np.float64)


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and bool(np.array_equal(a.view(np.uint64), b.view(np.uint64)))


def write_stl(path: Path, triangles: np.ndarray) -> Path:
    triangles = np.asarray(triangles, dtype="<f4").reshape(-1, 3, 3)
    body = b"".join(struct.pack("<3f", 0, 0, 0) + t.tobytes() + b"\0\0" for t in triangles)
    path.write_bytes(b"s3o test".ljust(80, b" ") + struct.pack("<I", len(triangles)) + body)
    return path


def cube(offset: float = 0.0) -> np.ndarray:
    box = trimesh.creation.box(extents=(0.4, 0.3, 0.2))
    return np.asarray(box.vertices[box.faces], dtype=np.float64) + offset


@pytest.mark.skipif(not STLS, reason="example-robot-data is not installed")
@pytest.mark.parametrize("name", BASES + [str(p.relative_to(ERD / "robots")) for p in STLS[::25]])
def test_reader_equals_trimesh_on_robot_meshes(name):
    path = ERD / "robots" / name
    fast = stl_hull_points(path)
    assert fast is not None  # binary STLs: the reader answers
    assert same_bits(fast, trimesh_points(path))
    assert same_bits(mesh_points(path), fast)


@pytest.mark.slow
@pytest.mark.skipif(not STLS, reason="example-robot-data is not installed")
def test_reader_equals_trimesh_on_every_example_robot_data_stl():
    answered = 0
    for path in STLS:
        fast = stl_hull_points(path)
        if fast is not None:
            answered += 1
            assert same_bits(fast, trimesh_points(path)), path
    assert answered >= len(STLS) - 5  # the ASCII ones go to trimesh


def naive_points(path: Path) -> np.ndarray:
    """A reader without trimesh's merge and face clean-up: what the test must tell apart."""
    from scipy.spatial import ConvexHull

    data = path.read_bytes()
    corners = np.frombuffer(data[84:], dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])["v"]
    hull = ConvexHull(np.asarray(corners.reshape(-1, 3), dtype=np.float64), qhull_options="QbB Pp Qt")
    return hull.points[np.sort(hull.vertices)]


def test_merged_corners_keep_trimesh_order(tmp_path):
    """Corners equal to 8 decimals are one vertex (the first one kept): a box corner at the
    origin met again 4e-9 m outside it is merged by trimesh, not by a plain hull."""
    tris = cube() + (0.2, 0.15, 0.1)  # a box from the origin (float32 holds 4e-9 near 0)
    at_origin = np.argwhere(np.abs(tris).sum(axis=2) < 1e-9)
    face, corner = at_origin[-1]  # the last of the origin's corners: merged into the first
    tris[face, corner] = (-4e-9, 0.0, 0.0)
    tris = np.concatenate([cube(0.05)[::-1] + 0.3, tris])
    path = write_stl(tmp_path / "merged.stl", tris)
    fast = stl_hull_points(path)
    assert fast is not None and same_bits(fast, trimesh_points(path))
    assert not same_bits(fast, naive_points(path))


@pytest.mark.filterwarnings(
    "ignore:invalid value encountered in divide:RuntimeWarning"
)  # trimesh: a flat mesh has no volume
def test_other_files_go_to_trimesh(tmp_path):
    ascii_stl = tmp_path / "box.stl"
    ascii_stl.write_bytes(trimesh.creation.box(extents=(0.3, 0.2, 0.1)).export(file_type="stl_ascii").encode())
    assert stl_hull_points(ascii_stl) is None
    assert same_bits(mesh_points(ascii_stl), trimesh_points(ascii_stl))
    flat = write_stl(tmp_path / "flat.stl", [[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0], [0, 1, 0]]])
    assert stl_hull_points(flat) is None  # qhull refuses a flat hull: trimesh's retry decides
    assert len(mesh_points(flat)) >= 3
    empty = write_stl(tmp_path / "empty.stl", np.zeros((0, 3, 3)))
    assert stl_hull_points(empty) is None
    renamed = tmp_path / "box.obj"  # binary STL bytes under another extension: trimesh's OBJ reader decides
    renamed.write_bytes(write_stl(tmp_path / "box2.stl", cube()).read_bytes())
    assert stl_hull_points(renamed) is None
