"""Bad input to `s3o scene import`: every case exits 2 with one line naming the file, model or key,
and writes nothing."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from s3o_compile.worlds.rosmap import read_ros_map
from s3o_compile.worlds.sdf import MAX_MODELS
from tests.test_import_sdf import box, cylinder, link, model, run, world

TABLE = model("table", "1 1 0 0 0 0", link(box(1, 1, 1), "0 0 0.5 0 0 0"))
ARGS = ("--table", "table", "--ignore", "ground_plane", "--start", "3,3,0")


def check_bad(tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[object], expected: str) -> None:
    out = tmp_path / "out" / "scene.json"
    out.parent.mkdir(exist_ok=True)
    code, stdout, err = run(capsys, "scene", "import", *argv, "--out", out)
    assert code == 2, (stdout, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "Traceback" not in err, err
    assert expected in lines[0], lines[0]
    assert list(out.parent.iterdir()) == []  # nothing written, no temporary left


def sdf(tmp_path: Path, text: str, name: str = "w.world") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            "<sdf version='1.6'><world name='w'><model name='a'></world></sdf>",
            "line 1, column 54: malformed XML (mismatched tag)",
        ),
        ("", "malformed XML (no element found)"),
        ("<sdf version='2.0'><world name='w'/></sdf>", "sdf version '2.0' is not read (1.4 to 1.9)"),
        ("<sdf version='1.6'><model name='m'/></sdf>", "no <world> element"),
        ("<robot name='r'/>", "the root element is <robot>, not <sdf>"),
        ("<?xml version='1.0'?><!DOCTYPE x [<!ENTITY a 'aaaa'>]><sdf version='1.6'/>", "document type declaration"),
    ],
)
def test_malformed_worlds(tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, expected: str) -> None:
    check_bad(tmp_path, capsys, [sdf(tmp_path, text), *ARGS], expected)


def test_bad_pose_and_unknown_geometry(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad_pose = model("table", "1 1 zero 0 0 0", link(box(1, 1, 1)))
    check_bad(tmp_path, capsys, [sdf(tmp_path, world(bad_pose)), *ARGS], "pose: expected numbers, got '1 1 zero 0 0 0'")
    heightmap = model("table", "1 1 0 0 0 0", link("<heightmap><uri>h.png</uri></heightmap>"))
    check_bad(
        tmp_path, capsys, [sdf(tmp_path, world(heightmap)), *ARGS],
        "model 'table': geometry <heightmap> is not imported",
    )  # fmt: skip
    # an ignored model's geometry is never read
    code, _, err = run(
        capsys, "scene", "import", sdf(tmp_path, world(heightmap, TABLE.replace("'table'", "'t2'"))), "--table", "t2",
        "--ignore", "ground_plane", "--ignore", "table", "--start", "3,3,0", "--out", tmp_path / "ok.json",
    )  # fmt: skip
    assert code == 0, err


def test_missing_model_files_and_meshes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    models = tmp_path / "models"
    (models / "chair").mkdir(parents=True)
    mesh = "<mesh><uri>model://chair/meshes/chair.dae</uri></mesh>"
    (models / "chair" / "model.sdf").write_text(f"<sdf version='1.6'>{model('chair', '0 0 0 0 0 0', link(mesh))}</sdf>")
    include = "<include><uri>model://sofa</uri></include>"
    check_bad(
        tmp_path, capsys, [sdf(tmp_path, world(TABLE, extra=include)), *ARGS, "--model-path", models],
        "<include> 'model://sofa': model 'sofa' not found in the model path",
    )  # fmt: skip
    include = "<include><uri>model://chair</uri><name>chair_2</name><pose>3 1 0 0 0 0</pose></include>"
    check_bad(
        tmp_path, capsys, [sdf(tmp_path, world(TABLE, extra=include)), *ARGS, "--chair", "chair_*", "--model-path", models],
        "model 'chair_2': mesh 'model://chair/meshes/chair.dae' not found",
    )  # fmt: skip
    (models / "chair" / "meshes").mkdir()
    (models / "chair" / "meshes" / "chair.dae").write_text("not a mesh")
    check_bad(
        tmp_path, capsys, [sdf(tmp_path, world(TABLE, extra=include)), *ARGS, "--chair", "chair_*", "--model-path", models],
        "chair.dae: cannot read the mesh",
    )  # fmt: skip
    loop = tmp_path / "loop"
    loop.mkdir()
    (loop / "model.sdf").write_text(
        "<sdf version='1.6'><model name='l'><include><uri>model://loop</uri></include></model></sdf>"
    )
    check_bad(
        tmp_path, capsys, [sdf(tmp_path, world(TABLE, extra="<include><uri>model://loop</uri></include>")), *ARGS,
                           "--obstacle", "l", "--model-path", tmp_path],
        "includes itself",
    )  # fmt: skip


def test_mapping_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = sdf(tmp_path, world(TABLE, model("cafe", "3 1 0 0 0 0", link(cylinder(0.4, 0.7), "0 0 0.35 0 0 0"))))
    check_bad(tmp_path, capsys, [src, *ARGS], "model 'cafe' matches no pattern")
    check_bad(
        tmp_path,
        capsys,
        [src, *ARGS, "--table", "caf*", "--wall", "c*"],
        "model 'cafe' matches tables ('caf*') and walls ('c*')",
    )
    check_bad(
        tmp_path, capsys, [src, *ARGS, "--table", "cafe", "--chair", "sofa*"], "chairs[0]: 'sofa*' matches no model"
    )
    check_bad(tmp_path, capsys, [src, "--table", "*", "--ignore", "ground_plane"], "start: required")
    check_bad(
        tmp_path,
        capsys,
        [src, *ARGS, "--table", "cafe", "--start", "1,x"],
        "--start: expected X,Y[,YAW] or a model name",
    )
    check_bad(tmp_path, capsys, [src, *ARGS, "--table", "cafe", "--start", "1,1,0"], "robot.start")
    far = sdf(tmp_path, world(TABLE, model("aux", "20 0 0 0 0 0", link(box(13.5, 0.4, 1), "0 0 0.5 0 0 0"))))
    check_bad(tmp_path, capsys, [far, *ARGS, "--wall", "aux", "--table", "aux2*"], "'aux2*' matches no model")
    mapping = tmp_path / "m.json"
    mapping.write_text(json.dumps({"format": "s3o-world-mapping/1", "tabels": ["*"]}))
    check_bad(tmp_path, capsys, [src, "--mapping", mapping], "m.json: tabels: unknown key")


def write_yaml(tmp_path: Path, text: str, image: bool = True) -> Path:
    if image:
        cv2.imwrite(str(tmp_path / "m.pgm"), np.full((20, 20), 254, np.uint8))
    path = tmp_path / "m.yaml"
    path.write_text(text)
    return path


GOOD = "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (GOOD.replace("image: m.pgm\n", ""), "m.yaml: image: required"),
        (GOOD.replace("m.pgm", "missing.pgm"), "m.yaml: image: "),
        (
            GOOD.replace("free_thresh: 0.196", "free_thresh: 0.7"),
            "free_thresh: must be below occupied_thresh (0.7 >= 0.65)",
        ),
        (GOOD.replace("occupied_thresh: 0.65", "occupied_thresh: 1.5"), "occupied_thresh: must be in [0, 1], got 1.5"),
        (GOOD.replace("free_thresh: 0.196", "free_thresh: low"), "free_thresh: expected a finite number, got 'low'"),
        (GOOD.replace("resolution: 0.1", "resolution: 1e400"), "resolution: expected a finite number, got '1e400'"),
        (GOOD.replace("origin: [0, 0, 0]", "origin: [0, x, 0]"), "origin: expected [x, y, yaw], got [0, 'x', 0]"),
        (GOOD.replace("negate: 0", "negate: 2"), "negate: must be 0 or 1"),
        (GOOD + "mode: fancy\n", "mode: must be one of trinary, scale, raw"),
        (GOOD.replace("origin: [0, 0, 0]", "origin: [0, 0, 0.5]"), "a rotated map"),
        (GOOD.replace("resolution: 0.1", "resolution: -1"), "resolution: must be in"),
        (GOOD + "colour: red\n", "colour: unknown key"),
        ("image: [unclosed\n", "malformed YAML"),
    ],
)
def test_bad_map_yaml(tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, expected: str) -> None:
    check_bad(tmp_path, capsys, [write_yaml(tmp_path, text), "--start", "1,1,0"], expected)


def test_huge_inputs_are_bounded(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    many = "".join(f"<model name='m{i}'/>" for i in range(MAX_MODELS + 1))
    check_bad(tmp_path, capsys, [sdf(tmp_path, world(extra=many)), "--default", "ignore", "--start", "0,0,0"],
              f"more than {MAX_MODELS} models")  # fmt: skip
    (tmp_path / "m.pgm").write_bytes(b"P5\n6000 6000\n255\n")  # the header alone: never decoded
    yaml_path = write_yaml(tmp_path, GOOD, image=False)
    check_bad(tmp_path, capsys, [yaml_path, "--start", "1,1,0"], "image: 6000 x 6000 cells; maps are read up to")


def test_a_model_off_the_map_is_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cv2.imwrite(str(tmp_path / "m.pgm"), np.full((50, 50), 254, np.uint8))
    (tmp_path / "m.yaml").write_text(GOOD)
    aux = model("table_cube_3", "20 0 0 0 0 0", link(box(13.5, 0.4, 1), "0 0 0.5 0 0 0"))
    check_bad(
        tmp_path, capsys, [sdf(tmp_path, world(TABLE, aux)), "--map", tmp_path / "m.yaml", *ARGS, "--table", "table_cube_3"],
        "model 'table_cube_3' (tables[1].center)",
    )  # fmt: skip


def test_deep_nesting_and_scaled_state(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    deep = "<model name='m'>" * 3000 + "</model>" * 3000
    check_bad(
        tmp_path,
        capsys,
        [sdf(tmp_path, world(TABLE, extra=deep)), *ARGS, "--obstacle", "m"],
        "nested more than 16 deep",
    )
    state = "<model name='s'>" * 3000 + "</model>" * 3000
    check_bad(tmp_path, capsys, [sdf(tmp_path, world(TABLE, state=state)), *ARGS], "nested more than 16 deep")
    scaled = "<model name='table'><pose>1 1 0 0 0 0</pose><scale>2 2 1</scale></model>"
    check_bad(tmp_path, capsys, [sdf(tmp_path, world(TABLE, state=scaled)), *ARGS], "<scale> 2 2 1 is not supported")


def test_exponent_numbers_read_as_map_server_reads_them(tmp_path: Path) -> None:
    """PyYAML reads `1e-1` as a string (YAML 1.1); map_server's yaml-cpp reads it as 0.1."""
    cv2.imwrite(str(tmp_path / "m.pgm"), np.full((20, 30), 254, np.uint8))
    plain = read_ros_map(write_yaml(tmp_path, GOOD, image=False))
    text = GOOD.replace("resolution: 0.1", "resolution: 1e-1").replace("origin: [0, 0, 0]", "origin: [0e0, -0E1, 0]")
    exponent = read_ros_map(
        write_yaml(tmp_path, text.replace("free_thresh: 0.196", "free_thresh: 1.96e-1"), image=False)
    )
    assert (exponent.resolution, exponent.free_thresh) == (plain.resolution, plain.free_thresh) == (0.1, 0.196)
    assert exponent.origin == plain.origin == (0.0, 0.0, 0.0)
