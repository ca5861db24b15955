"""Issue 26 item 1: compiled-folder files are validated as what they claim to be.

The folders are corrupted and then *resealed* (the manifest's hash and size updated), so
that only the reader's own checks stand between the file and a traceback: every case is
exit 2 with one line naming the file and what is wrong, through the real commands.
"""

from __future__ import annotations

import hashlib
import io
import json
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.compiler import MANIFEST_FORMAT, compile_scene
from s3o_compile.emit.manifest import FORMAT
from s3o_compile.emit.rasters import FILE as RASTERS
from s3o_exec.cli import main as s3o_main
from s3o_ground.cli import main as ground_main

ROOT = Path(__file__).resolve().parents[1]
TWO_CUPS = ROOT / "examples" / "scenes" / "two-cups.json"


@pytest.fixture(scope="module")
def compiled(tmp_path_factory) -> Path:
    return compile_scene(TWO_CUPS, tmp_path_factory.mktemp("domains"), feasibility="geometric")


@pytest.fixture
def scene_dir(compiled: Path, tmp_path: Path) -> Path:
    return Path(shutil.copytree(compiled, tmp_path / compiled.name))


def reseal(folder: Path, rel: str) -> None:
    """Record the file's new hash and size in the manifest, as a careful forger would."""
    path = folder / "manifest.json"
    doc = json.loads(path.read_text())
    data = (folder / rel).read_bytes()
    doc["files"][rel] = {"sha256": hashlib.sha256(data).hexdigest(), "size": len(data)}
    path.write_text(json.dumps(doc))


def replace_member(folder: Path, name: str, payload: bytes) -> None:
    """rasters.npz with the member `name`.npy replaced by `payload`, resealed."""
    path = folder / RASTERS
    with zipfile.ZipFile(path) as zf:
        members = {info.filename: zf.read(info) for info in zf.infolist()}
    members[f"{name}.npy"] = payload
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_STORED) as zf:
        for member, data in members.items():
            zf.writestr(member, data)
    path.write_bytes(out.getvalue())
    reseal(folder, RASTERS)


def npy(a: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.lib.format.write_array(buf, a, allow_pickle=False)
    return buf.getvalue()


def cells_of(folder: Path) -> np.ndarray:
    with np.load(folder / RASTERS) as npz:
        return npz["cells"]


def ground(folder: Path, out: Path) -> int:
    return ground_main([str(folder), "--method", "s3o-grop*", "--backend", "exhaustive", "--iterations", "2",
                        "--workers", "1", "--seed", "3", "--out", str(out)])  # fmt: skip


def one_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err and len(err.splitlines()) == 1 and "Traceback" not in err, err
    return err


def test_negative_cells_are_refused(scene_dir: Path, tmp_path: Path, capsys):
    cells = cells_of(scene_dir).copy()
    cells[0, 0] = -5
    replace_member(scene_dir, "cells", npy(cells))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_line(capsys)
    assert RASTERS in err and "cells: label -5 is negative" in err
    assert not (tmp_path / "plan.json").exists()


def test_cells_past_the_catalogue_are_refused(scene_dir: Path, tmp_path: Path, capsys):
    cells = cells_of(scene_dir).copy()
    cells[0, 0] = 99
    replace_member(scene_dir, "cells", npy(cells))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    assert "cells: label 99 is not a site" in one_line(capsys)


def test_nan_float_cells_are_refused(scene_dir: Path, tmp_path: Path, capsys):
    replace_member(scene_dir, "cells", npy(np.full(cells_of(scene_dir).shape, np.nan)))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_line(capsys)
    assert RASTERS in err and "cells: expected dtype int8 or int16, got float64" in err


def test_a_header_claiming_a_huge_array_is_refused_before_allocation(scene_dir: Path, tmp_path: Path, capsys):
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(buf, {"descr": "<f4", "fortran_order": False, "shape": (10**6, 10**6)})
    replace_member(scene_dir, "heat_000", buf.getvalue() + b"\0" * 64)
    assert ground(scene_dir, tmp_path / "plan.json") == 2  # not MemoryError: 3.6 TiB claimed
    err = one_line(capsys)
    assert RASTERS in err and "heat_000: shape (1000000, 1000000) does not fit the frame" in err


def test_truncated_member_data_is_refused(scene_dir: Path, tmp_path: Path, capsys):
    replace_member(scene_dir, "cells", npy(cells_of(scene_dir))[:-10])
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    assert "cells: truncated" in one_line(capsys)


def test_heat_of_the_wrong_dtype_is_refused(scene_dir: Path, tmp_path: Path, capsys):
    with np.load(scene_dir / RASTERS) as npz:
        heat = npz["heat_000"]
    replace_member(scene_dir, "heat_000", npy(heat.astype(np.float64)))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    assert "heat_000: expected dtype uint16 or float32, got float64" in one_line(capsys)


def test_manifest_of_another_format_version_is_refused(scene_dir: Path, tmp_path: Path, capsys):
    assert FORMAT == MANIFEST_FORMAT == "s3o-compile/1"  # the reader reads what the compiler writes
    path = scene_dir / "manifest.json"
    path.write_text(path.read_text().replace('"s3o-compile/1"', '"s3o-compile/2"'))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    assert "manifest.json: format: expected 's3o-compile/1', got 's3o-compile/2'" in one_line(capsys)
    assert s3o_main(["solve", str(scene_dir)]) == 2
    assert "got 's3o-compile/2'" in one_line(capsys)
    assert s3o_main(["solve", str(scene_dir / "k1")]) == 2  # one partition of it, too
    assert "got 's3o-compile/2'" in one_line(capsys)


def test_manifest_listing_a_partition_twice_is_refused(scene_dir: Path, tmp_path: Path, capsys):
    path = scene_dir / "manifest.json"
    doc = json.loads(path.read_text())
    doc["partitions"].append(doc["partitions"][0])
    path.write_text(json.dumps(doc))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    assert "manifest.json: partitions[2].dir: 'k1' is listed twice" in one_line(capsys)
    assert s3o_main(["solve", str(scene_dir)]) == 2
    assert "'k1' is listed twice" in one_line(capsys)


def test_manifest_partition_whose_rank_is_not_its_folder_is_refused(scene_dir: Path, tmp_path: Path, capsys):
    path = scene_dir / "manifest.json"
    doc = json.loads(path.read_text())
    doc["partitions"][1]["rank"] = 1
    path.write_text(json.dumps(doc))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    assert "partitions[1].rank: expected 2 (dir 'k2'), got 1" in one_line(capsys)


# -- property: rasters.npz members corrupted and resealed --------------------------------------
MEMBERS = ("cells", "heat_000", "heat_001", "heat_boxes", "cells_box", "shape")
DTYPES = ("int8", "int16", "int32", "int64", "uint16", "float32", "float64", "bool")


def _corrupt(folder: Path, member: str, how: str, value: float, shape: tuple[int, int]) -> None:
    with np.load(folder / RASTERS) as npz:
        a = npz[member].copy()
    at = int(abs(value)) if np.isfinite(value) else 0
    if how == "fill" and a.size:
        a.flat[at % a.size] = value if a.dtype.kind == "f" else int(max(-(2**7), min(2**7 - 1, np.nan_to_num(value))))
        replace_member(folder, member, npy(a))
    elif how == "dtype":
        replace_member(folder, member, npy(a.astype(DTYPES[at % len(DTYPES)])))
    elif how == "header":
        buf = io.BytesIO()
        np.lib.format.write_array_header_1_0(buf, {"descr": a.dtype.str, "fortran_order": False, "shape": shape})
        replace_member(folder, member, buf.getvalue() + a.tobytes())
    else:  # drop the member
        with zipfile.ZipFile(folder / RASTERS) as zf:
            members = {i.filename: zf.read(i) for i in zf.infolist() if i.filename != f"{member}.npy"}
        out = io.BytesIO()
        with zipfile.ZipFile(out, "w") as zf:
            for name, data in members.items():
                zf.writestr(name, data)
        (folder / RASTERS).write_bytes(out.getvalue())
        reseal(folder, RASTERS)


def test_property_resealed_rasters_are_read_or_refused_in_one_line(compiled: Path, tmp_path: Path, capsys):
    hypothesis = pytest.importorskip("hypothesis")
    st = hypothesis.strategies

    @hypothesis.settings(
        max_examples=30, deadline=None, derandomize=True, database=None,
        suppress_health_check=list(hypothesis.HealthCheck),
    )  # fmt: skip
    @hypothesis.given(
        member=st.sampled_from(MEMBERS),
        how=st.sampled_from(("fill", "dtype", "header", "drop")),
        value=st.one_of(st.integers(-(2**40), 2**40), st.floats(allow_infinity=True, allow_nan=True)),
        shape=st.tuples(st.integers(0, 10**7), st.integers(0, 10**7)),
    )
    def run(member: str, how: str, value: float, shape: tuple[int, int]) -> None:
        if how != "fill" and isinstance(value, float) and not np.isfinite(value):
            value = 0
        folder = Path(shutil.copytree(compiled, tmp_path / "scene"))
        try:
            _corrupt(folder, member, how, value, shape)
            code = ground(folder, tmp_path / "plan.json")
            err = capsys.readouterr().err.strip()
            assert code in (0, 2), err
            if code:
                assert len(err.splitlines()) == 1 and "Traceback" not in err and RASTERS in err, err
                assert not (tmp_path / "plan.json").exists()
        finally:
            shutil.rmtree(folder)
            (tmp_path / "plan.json").unlink(missing_ok=True)

    run()
