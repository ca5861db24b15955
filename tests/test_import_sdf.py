"""`s3o scene import` of hand-made SDF worlds: state poses, nested poses, includes, meshes, round
tables and walls in an L-shaped room; expected numbers are computed by hand or with scipy."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from s3o_compile.scene import load_scene
from s3o_compile.world.maps import navigation_map
from s3o_compile.worlds.importer import import_document, import_scene
from s3o_compile.worlds.mapping import Mapping

ROOT = Path(__file__).resolve().parents[1]


def run(capsys: pytest.CaptureFixture[str], *argv: object) -> tuple[int, str, str]:
    """Exit code, stdout, stderr of `s3o ARGV` in this process."""
    from s3o_exec.cli import main

    capsys.readouterr()
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 2
    out, err = capsys.readouterr()
    return int(code), out, err


def link(geometry: str, pose: str = "0 0 0 0 0 0", collision_pose: str = "0 0 0 0 0 0", name: str = "link") -> str:
    return (
        f"<link name='{name}'><pose>{pose}</pose><collision name='c'><pose>{collision_pose}</pose>"
        f"<geometry>{geometry}</geometry></collision><visual name='v'><geometry>{geometry}</geometry></visual></link>"
    )


def box(x: float, y: float, z: float) -> str:
    return f"<box><size>{x} {y} {z}</size></box>"


def cylinder(radius: float, length: float) -> str:
    return f"<cylinder><radius>{radius}</radius><length>{length}</length></cylinder>"


def model(name: str, pose: str, *links: str, inner: str = "") -> str:
    return f"<model name='{name}'><static>1</static><pose>{pose}</pose>{''.join(links)}{inner}</model>"


def world(*models: str, state: str = "", version: str = "1.6", extra: str = "") -> str:
    ground = model("ground_plane", "0 0 0 0 0 0", link("<plane><normal>0 0 1</normal><size>100 100</size></plane>"))
    return (
        f"<?xml version='1.0'?><sdf version='{version}'><world name='default'>{ground}{''.join(models)}{extra}"
        f"{f'<state world_name={chr(39)}default{chr(39)}>{state}</state>' if state else ''}</world></sdf>"
    )


def mapping(start: Any = None, **roles: list[str]) -> Mapping:
    return replace(Mapping().with_patterns(roles), start=start)


def l_room(tmp_path: Path) -> Path:
    """An L-shaped room (a 6 x 6 m square without its 3 x 3 m north-east quarter), two round
    cafe tables (top + pedestal + foot: coaxial cylinders), a rotated rectangular table."""
    t = 0.1
    walls = [  # (name, centre x, centre y, length, yaw)
        ("wall_s", 3.0, 0.0, 6.0, 0.0),
        ("wall_w", 0.0, 3.0, 6.0, math.pi / 2),
        ("wall_n", 1.5, 6.0, 3.0, 0.0),
        ("wall_e", 6.0, 1.5, 3.0, math.pi / 2),
        ("wall_in_h", 4.5, 3.0, 3.0, 0.0),
        ("wall_in_v", 3.0, 4.5, 3.0, math.pi / 2),
    ]
    models = [
        model(n, f"{x} {y} 0 0 0 {yaw}", link(box(length, t, 2.0), "0 0 1 0 0 0")) for n, x, y, length, yaw in walls
    ]
    cafe = (
        link(cylinder(0.4, 0.04), "0 0 0.73 0 0 0", name="top")
        + link(cylinder(0.05, 0.7), "0 0 0.36 0 0 0", name="pedestal")
        + link(cylinder(0.25, 0.02), "0 0 0.01 0 0 0", name="foot")
    )
    models.append(model("cafe_1", "1.2 1.2 0 0 0 0", cafe))
    models.append(model("cafe_2", "4.5 1.5 0 0 0 0.3", cafe))
    models.append(model("desk", "1.5 4.5 0 0 0 0.5", link(box(1.2, 0.6, 0.75), "0 0 0.375 0 0 0")))
    path = tmp_path / "l_room.world"
    path.write_text(world(*models))
    return path


def test_l_shaped_room_round_tables_and_walls(tmp_path: Path) -> None:
    scene = import_scene(
        l_room(tmp_path),
        None,
        mapping(walls=["wall_*"], tables=["cafe_*", "desk"], start=(2.0, 2.0, 0.0)),
        name="l-room",
    )
    tables = {t.id: t for t in scene.tables}
    assert set(tables) == {"cafe_1", "cafe_2", "desk"}
    for tid, centre in (("cafe_1", (1.2, 1.2)), ("cafe_2", (4.5, 1.5))):
        assert tables[tid].is_round and tables[tid].radius == 0.4  # the largest of the coaxial cylinders
        assert tables[tid].center == centre and tables[tid].height == 0.75  # 0.73 + 0.02
    desk = tables["desk"]
    assert not desk.is_round and desk.size == (1.2, 0.6) and desk.yaw == 0.5 and desk.height == 0.75
    walls = {w.id: w for w in scene.walls}
    assert len(walls) == 6 and all(w.thickness == 0.1 and w.height == 2.0 for w in walls.values())
    assert sorted(walls["wall_n"].start + walls["wall_n"].end) == sorted((0.0, 6.0, 3.0, 6.0))
    assert {walls["wall_in_v"].start, walls["wall_in_v"].end} == {(3.0, 3.0), (3.0, 6.0)}
    # the workspace holds the walls with their thickness, nothing more
    assert scene.workspace.min == (-0.05, -0.05) and scene.workspace.max == (6.05, 6.05)
    # the room is L-shaped: the north-east quarter is walled off, so no path reaches it
    nav = navigation_map(scene, 0.05)
    for x, y, occupied in ((4.5, 3.0, True), (3.0, 4.5, True), (4.5, 4.5, False), (1.0, 5.0, False)):
        r, c = nav.frame.to_pixel(np.array([x, y]))
        assert bool(nav.occupied[int(r), int(c)]) is occupied, (x, y)


def test_state_poses_override_pose_and_nested_poses_compose(tmp_path: Path) -> None:
    # outer model at its <pose>; the state moves it; a nested model and a rotated link below
    inner = model("leg", "0.5 0 0 0 0 0.4", link(box(0.2, 0.1, 0.5), "0 0.1 0.25 0 0 0", "0.05 0 0 0 0 0"))
    outer = model("thing", "9 9 0 0 0 0", link(box(0.4, 0.4, 1.0), "0 0 0.5 0 0 0"), inner=inner)
    state = "<model name='thing'><pose>1 2 0 0 0 0.7</pose></model>"
    path = tmp_path / "w.world"
    path.write_text(world(outer, model("table", "5 5 0 0 0 0", link(box(1, 1, 1), "0 0 0.5 0 0 0")), state=state))
    doc, _ = import_document(path, None, mapping(obstacles=["thing"], tables=["table"], start=(3.0, 3.0, 0.0)))
    (thing,) = doc["obstacles"]
    # independent: corners of both boxes through scipy, in the model's yaw frame (0.7)
    world_T = _tf((1, 2, 0), (0, 0, 0.7))
    leg_box = world_T @ _tf((0.5, 0, 0), (0, 0, 0.4)) @ _tf((0, 0.1, 0.25), (0, 0, 0)) @ _tf((0.05, 0, 0), (0, 0, 0))
    body = world_T @ _tf((0, 0, 0.5), (0, 0, 0))
    pts = np.vstack([_box_corners(body, (0.4, 0.4, 1.0)), _box_corners(leg_box, (0.2, 0.1, 0.5))])
    c, s = math.cos(0.7), math.sin(0.7)
    u = c * (pts[:, 0] - 1) + s * (pts[:, 1] - 2)
    v = -s * (pts[:, 0] - 1) + c * (pts[:, 1] - 2)
    assert thing["size"] == [round(u.max() - u.min(), 3), round(v.max() - v.min(), 3)]
    mu, mv = (u.max() + u.min()) / 2, (v.max() + v.min()) / 2
    assert thing["center"] == [round(1 + c * mu - s * mv, 3), round(2 + s * mu + c * mv, 3)]
    assert thing["yaw"] == 0.7 and thing["height"] == 1.0 and thing["mapped"] is True


def test_link_state_poses_are_world_poses(tmp_path: Path) -> None:
    # Gazebo saves link poses in <state> in the world frame: the link's own pose is then unused
    m = model("t", "0 0 0 0 0 0", link(box(1, 0.5, 0.8), "0 0 0.4 0 0 0"))
    state = "<model name='t'><pose>2 3 0 0 0 0</pose><link name='link'><pose>2.5 3 0.4 0 0 0</pose></link></model>"
    path = tmp_path / "w.world"
    path.write_text(world(m, state=state))
    doc, _ = import_document(path, None, mapping(tables=["t"], start=(0.5, 0.5, 0.0)))
    assert doc["tables"][0]["center"] == [2.5, 3.0] and doc["tables"][0]["size"] == [1.0, 0.5]


def test_sdf_19_degrees_and_quaternions(tmp_path: Path) -> None:
    q = Rotation.from_euler("z", 30, degrees=True).as_quat()
    a = "<model name='a'><pose degrees='true'>1 1 0 0 0 30</pose>" + link(box(1, 0.5, 1), "0 0 0.5 0 0 0") + "</model>"
    b = (
        f"<model name='b'><pose rotation_format='quat_xyzw'>3 1 0 {q[0]} {q[1]} {q[2]} {q[3]}</pose>"
        + link(box(1, 0.5, 1), "0 0 0.5 0 0 0")
        + "</model>"
    )
    path = tmp_path / "w.sdf"
    path.write_text(world(a, b, version="1.9"))
    doc, _ = import_document(path, None, mapping(tables=["a", "b"], start=(2.0, 3.0, 0.0)))
    assert [t["yaw"] for t in doc["tables"]] == [round(math.radians(30), 6)] * 2


def _models_dir(tmp_path: Path) -> Path:
    """A Gazebo model folder: chair (an STL mesh, two SDF versions in model.config) and table."""
    import trimesh

    models = tmp_path / "models"
    chair = models / "chair"
    (chair / "meshes").mkdir(parents=True)
    mesh = trimesh.creation.box(extents=(0.5, 0.4, 0.9))
    mesh.apply_translation((0.1, 0.0, 0.45))  # a mesh whose origin is not its centre
    mesh.export(chair / "meshes" / "chair.stl")
    (chair / "model.config").write_text(
        "<?xml version='1.0'?><model><name>chair</name><sdf version='1.5'>old.sdf</sdf>"
        "<sdf version='1.6'>model.sdf</sdf><sdf version='1.11'>future.sdf</sdf></model>"
    )
    mesh_geom = "<mesh><uri>model://chair/meshes/chair.stl</uri><scale>1 1 1</scale></mesh>"
    (chair / "model.sdf").write_text(f"<sdf version='1.6'>{model('chair', '0 0 0 0 0 0', link(mesh_geom))}</sdf>")
    (chair / "old.sdf").write_text("<sdf version='1.5'><model name='wrong'/></sdf>")
    table = models / "cafe_table"
    table.mkdir()
    (table / "model.sdf").write_text(
        f"<sdf version='1.6'>{model('cafe_table', '0 0 0 0 0 0', link(cylinder(0.45, 0.8), '0 0 0.4 0 0 0'))}</sdf>"
    )
    return models


def test_includes_through_the_model_path_and_mesh_bounds(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    models = _models_dir(tmp_path)
    monkeypatch.setenv("GAZEBO_MODEL_PATH", f"/nonexistent:{models}")
    includes = (
        "<include><uri>model://cafe_table</uri><name>table_a</name><pose>1 1 0 0 0 0</pose></include>"
        "<include><uri>model://chair</uri><name>chair_a</name><pose>2 1 0 0 0 1.5707963</pose></include>"
        "<include><uri>model://chair</uri><name>chair_b</name></include>"
    )
    state = "<model name='chair_b'><pose>3 3 0 0 0 0</pose></model>"
    path = tmp_path / "w.world"
    path.write_text(world(extra=includes, state=state))
    doc, origins = import_document(path, None, mapping(tables=["table_*"], chairs=["chair_*"], start=(0.5, 3.0, 0.0)))
    assert doc["tables"] == [{"id": "table_a", "center": [1.0, 1.0], "radius": 0.45, "height": 0.8}]
    chair_a, chair_b = doc["obstacles"]
    # the mesh's box (0.5 x 0.4 x 0.9, centred 0.1 m ahead of the model origin) turned by the pose
    assert chair_a["size"] == [0.5, 0.4] and chair_a["center"] == [2.0, 1.1] and chair_a["mapped"] is False
    assert chair_b["center"] == [3.1, 3.0] and chair_b["height"] == 0.9  # the state pose, not the include's (none)
    assert origins == {("tables", 0): "table_a", ("obstacles", 0): "chair_a", ("obstacles", 1): "chair_b"}


def test_cli_import_is_deterministic_and_loads(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = l_room(tmp_path)
    argv = [
        "scene", "import", src, "--wall", "wall_*", "--table", "cafe_*", "--table", "desk",
        "--ignore", "ground_plane", "--start", "2,2,0", "--name", "l-room",
    ]  # fmt: skip
    code, out, err = run(capsys, *argv, "--out", tmp_path / "a.json")
    assert code == 0 and err == "" and out.startswith(f"wrote {tmp_path / 'a.json'}: l-room: valid s3o-scene/1")
    code, _, _ = run(capsys, *argv, "--out", tmp_path / "b.json")
    assert code == 0 and (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    text = (tmp_path / "a.json").read_text()
    assert text == load_scene(tmp_path / "a.json").dumps()  # written in the normal form
    assert json.loads(text)["objects"] == []


def test_mapping_file_and_command_line_patterns_add_up(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = l_room(tmp_path)
    mapping_file = tmp_path / "m.json"
    mapping_file.write_text(
        json.dumps({"format": "s3o-world-mapping/1", "walls": ["wall_*"], "tables": ["cafe_*"], "start": [2, 2, 0]})
    )
    code, _, err = run(capsys, "scene", "import", src, "--mapping", mapping_file, "--out", tmp_path / "o.json")
    assert code == 2 and err.strip() == (
        "error: mapping: model 'desk' matches no pattern; map it to tables, walls, obstacles, chairs or ignore "
        "(or --default ROLE)"
    )
    code, _, err = run(
        capsys, "scene", "import", src, "--mapping", mapping_file, "--obstacle", "desk", "--out", tmp_path / "o.json"
    )
    assert code == 0, err
    scene = load_scene(tmp_path / "o.json")
    assert [o.id for o in scene.file_obstacles] == ["desk"] and scene.file_obstacles[0].mapped


def _tf(xyz: tuple[float, ...], rpy: tuple[float, ...]) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = Rotation.from_euler("xyz", rpy).as_matrix()
    m[:3, 3] = xyz
    return m


def _box_corners(tf: np.ndarray, size: tuple[float, float, float]) -> np.ndarray:
    half = np.asarray(size) / 2
    local = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    return np.asarray(local @ tf[:3, :3].T + tf[:3, 3])


@pytest.mark.parametrize("kind", ["stl-binary", "stl-ascii", "obj", "ply", "dae"])
def test_mesh_bounds_agree_with_trimesh(tmp_path: Path, kind: str) -> None:
    """STL and OBJ are read with numpy, other formats through trimesh: all give trimesh's bounds."""
    import trimesh

    from s3o_compile.worlds.meshes import mesh_bounds

    mesh = trimesh.creation.cylinder(radius=0.3, height=0.8, sections=17)
    mesh.apply_transform(trimesh.transformations.euler_matrix(0.2, 0.1, 0.7))
    mesh.apply_translation((0.3, -0.2, 0.4))
    suffix, file_type = {"stl-binary": (".stl", "stl"), "stl-ascii": (".stl", "stl_ascii"),
                         "obj": (".obj", "obj"), "ply": (".ply", "ply"), "dae": (".dae", "dae")}[kind]  # fmt: skip
    path = tmp_path / f"m{suffix}"
    data = trimesh.exchange.export.export_mesh(mesh, None, file_type=file_type)
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    low, high = mesh_bounds(path)
    expected = trimesh.load(path, process=False).bounds
    assert np.allclose(low, expected[0], atol=1e-6) and np.allclose(high, expected[1], atol=1e-6)
    assert np.allclose(low, mesh.bounds[0], atol=1e-5) and np.allclose(high, mesh.bounds[1], atol=1e-5)


def test_file_uris_relative_meshes_stdout_and_start_model(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import trimesh

    folder = tmp_path / "parts"
    folder.mkdir()
    trimesh.creation.box(extents=(0.4, 0.3, 0.8)).export(folder / "stool.obj")
    stool = model(
        "stool", "0 0 0 0 0 0", link("<mesh><uri>stool.obj</uri><scale>2 1 1</scale></mesh>", "0 0 0.4 0 0 0")
    )
    (folder / "stool.sdf").write_text(f"<sdf version='1.5'>{stool}</sdf>")
    include = f"<include><uri>file://{folder / 'stool.sdf'}</uri><pose>2 2 0 0 0 0</pose></include>"
    base = model("base", "4 1 0 0 0 0.5", link(box(0.5, 0.5, 0.3), "0 0 0.15 0 0 0"))
    src = tmp_path / "w.sdf"
    src.write_text(world(TABLE_XML, base, extra=include, version="1.5"))
    code, out, err = run(
        capsys, "scene", "import", src, "--table", "t", "--chair", "stool", "--ignore", "ground_plane",
        "--start", "base", "--out", "-",
    )  # fmt: skip
    assert code == 0, err
    doc = json.loads(out)
    assert doc["robot"]["start"] == [4.0, 1.0, 0.5]  # the start model's pose; the model itself is not imported
    (stool_box,) = doc["obstacles"]
    assert stool_box["size"] == [0.8, 0.3] and stool_box["center"] == [2.0, 2.0] and stool_box["height"] == 0.8


TABLE_XML = model("t", "1 1 0 0 0 0", link(box(1, 1, 0.7), "0 0 0.35 0 0 0"))
