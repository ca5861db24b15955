"""Compiled folders prove they are intact, and s3o-ground reads what s3o solve reads.

Every case goes through the real commands' main(argv): `s3o solve` (s3o_exec.cli) and
`s3o-ground` (s3o_ground.cli). Bad or altered files are exit 2 with one line naming the file.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.compiler import compile_scene
from s3o_compile.emit.rasters import FILE as RASTERS
from s3o_compile.emit.rasters import encode, read_rasters
from s3o_compile.scene import Scene
from s3o_compile.statespace import optimise
from s3o_exec.cli import main as s3o_main
from s3o_ground.cli import main as ground_main
from s3o_ground.context import GroundingContext
from tests import helpers

ROOT = Path(__file__).resolve().parents[1]
TWO_CUPS = ROOT / "examples" / "scenes" / "two-cups.json"


@pytest.fixture(scope="module")
def compiled(tmp_path_factory) -> Path:
    """two-cups compiled with the default (learned) model: 2 partitions."""
    return compile_scene(TWO_CUPS, tmp_path_factory.mktemp("domains"))


@pytest.fixture
def scene_dir(compiled: Path, tmp_path: Path) -> Path:
    """A private copy of the compiled folder that a test may damage."""
    return Path(shutil.copytree(compiled, tmp_path / compiled.name))


def one_error_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err and len(err.splitlines()) == 1, err
    assert "Traceback" not in err
    return err


def solve(*argv: str) -> int:
    return s3o_main(["solve", *argv])


def ground(folder: Path, out: Path, *extra: str) -> int:
    return ground_main(
        [
            str(folder),
            "--method",
            "s3o-grop*",
            "--backend",
            "exhaustive",
            "--iterations",
            "2",
            "--workers",
            "1",
            "--seed",
            "3",
            "--out",
            str(out),
            *extra,
        ]
    )


# -- the manifest's file table --------------------------------------------------------------
def test_manifest_records_every_file_with_its_hash_and_size(compiled: Path):
    manifest = json.loads((compiled / "manifest.json").read_text())
    on_disk = sorted(p.relative_to(compiled).as_posix() for p in compiled.rglob("*") if p.is_file())
    assert sorted(manifest["files"]) == [p for p in on_disk if p != "manifest.json"]
    for rel, rec in manifest["files"].items():
        data = (compiled / rel).read_bytes()
        assert rec == {"sha256": hashlib.sha256(data).hexdigest(), "size": len(data)}
    for k in ("k1", "k2"):
        assert {
            f"{k}/{n}"
            for n in (
                "domain.pddl",
                "problem.pddl",
                "domain.lp",
                "problem.lp",
                "names.json",
                "task.json",
                "partition.json",
                "partition.geojson",
            )
        } <= set(manifest["files"])
    assert {"scene.json", "overview.png", RASTERS} <= set(manifest["files"])
    assert (compiled / RASTERS).stat().st_size < 300_000


def test_compile_is_byte_identical_across_runs(compiled: Path, tmp_path: Path):
    again = compile_scene(TWO_CUPS, tmp_path / "a")
    files = sorted(p.relative_to(compiled) for p in compiled.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(again) for p in again.rglob("*") if p.is_file())
    for rel in files:
        assert (compiled / rel).read_bytes() == (again / rel).read_bytes(), rel


def test_rasters_round_trip_exactly_and_encode_deterministically(tmp_path: Path):
    rng = np.random.default_rng(5)
    heat = np.zeros((3, 40, 50), dtype=np.float32)
    heat[0, 5:20, 7:30] = np.round(rng.random((15, 23)) * 4096) / 4096  # quantised -> uint16
    heat[1, 30:40, 0:3] = rng.random((10, 3)).astype(np.float32)  # not quantised -> float32, lossless
    cells = np.full((40, 50), -1, dtype=np.int16)
    cells[10:30, 10:45] = rng.integers(0, 3, (20, 35))
    blob = encode(heat, cells)
    assert blob == encode(heat.copy(), cells.copy())
    path = tmp_path / RASTERS
    path.write_bytes(blob)
    back_heat, back_cells = read_rasters(path, 3, (40, 50))
    assert np.array_equal(back_heat, heat) and back_heat.dtype == np.float32
    assert np.array_equal(back_cells, cells)


def test_folder_context_equals_the_in_memory_one(compiled: Path):
    """The rasters the grounding reads are exactly the compiler's: heatmaps and regions."""
    loaded = GroundingContext.load(compiled)
    spaces = optimise(Scene.from_json(json.loads((compiled / "scene.json").read_text())))
    memory = GroundingContext.from_spaces(spaces)
    assert np.array_equal(loaded.heat, memory.heat)
    assert np.array_equal(loaded.free, memory.free) and loaded.start == memory.start
    assert [s.rank for s in loaded.spaces] == [s.rank for s in memory.spaces]
    for a, b in zip(loaded.spaces, memory.spaces):
        assert np.array_equal(a.labels, b.labels) and a.task == b.task and a.folder is not None


# -- s3o solve: altered compiled folders ----------------------------------------------------
def test_empty_problem_lp_is_an_altered_file(scene_dir: Path, capsys):
    (scene_dir / "k1" / "problem.lp").write_text("")
    assert solve(str(scene_dir / "k1")) == 2
    err = one_error_line(capsys)
    assert "k1/problem.lp" in err and "altered" in err
    assert solve(str(scene_dir)) == 2  # the scene folder too, before anything is solved
    assert "k1/problem.lp" in one_error_line(capsys)


def test_truncated_problem_lp_is_an_altered_file(scene_dir: Path, capsys):
    path = scene_dir / "k1" / "problem.lp"
    text = path.read_text()
    path.write_text(text[: text.index("at(")])  # cut at a fact boundary: still valid ASP
    assert solve(str(scene_dir / "k1"), "--backend", "clingo") == 2
    err = one_error_line(capsys)
    assert "problem.lp" in err and "altered" in err


def test_truncated_pddl_is_an_altered_file_not_a_solver_failure(scene_dir: Path, capsys):
    path = scene_dir / "k1" / "problem.pddl"
    path.write_bytes(path.read_bytes()[:-40])
    assert solve(str(scene_dir / "k1"), "--backend", "fd") == 2
    err = one_error_line(capsys)
    assert "k1/problem.pddl" in err and "altered" in err


def test_same_size_edit_is_caught_by_the_hash(scene_dir: Path, capsys):
    path = scene_dir / "k2" / "domain.lp"
    data = bytearray(path.read_bytes())
    i = data.index(b"visit")
    data[i : i + 5] = b"visiT"
    path.write_bytes(bytes(data))
    assert solve(str(scene_dir)) == 2
    err = one_error_line(capsys)
    assert "k2/domain.lp" in err and "sha256" in err


def test_deleted_k1_is_an_error_not_a_skip(scene_dir: Path, tmp_path: Path, capsys):
    shutil.rmtree(scene_dir / "k1")
    assert solve(str(scene_dir)) == 2
    err = one_error_line(capsys)
    assert "k1" in err and "missing" in err
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_error_line(capsys)
    assert "k1" in err and "missing" in err and not (tmp_path / "plan.json").exists()


def test_deleted_k1_without_manifest_is_an_error(scene_dir: Path, capsys):
    (scene_dir / "manifest.json").unlink()
    shutil.rmtree(scene_dir / "k1")
    assert solve(str(scene_dir)) == 2
    err = one_error_line(capsys)
    assert "k1" in err and "missing" in err


def test_task_json_a_folder(scene_dir: Path, tmp_path: Path, capsys):
    (scene_dir / "k1" / "task.json").unlink()
    (scene_dir / "k1" / "task.json").mkdir()
    for target in (scene_dir, scene_dir / "k1"):
        assert solve(str(target)) == 2
        err = one_error_line(capsys)
        assert "k1/task.json" in err and "folder" in err
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_error_line(capsys)
    assert "k1/task.json" in err and "folder" in err


@pytest.mark.parametrize(
    "content", ["", "[]", '{"format": "s3o-names/1"', '{"format": "s3o-names/1", "locations": [], "items": {}}']
)
def test_bad_names_json(scene_dir: Path, tmp_path: Path, capsys, content: str):
    (scene_dir / "k1" / "names.json").write_text(content)
    assert solve(str(scene_dir)) == 2  # compiled: the hash says altered
    err = one_error_line(capsys)
    assert "k1/names.json" in err and "altered" in err
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    assert "k1/names.json" in one_error_line(capsys)
    loose = Path(shutil.copytree(scene_dir / "k1", tmp_path / "loose"))  # hand-written: no manifest
    assert solve(str(loose)) == 2
    err = one_error_line(capsys)
    assert "loose/names.json" in err


def test_ground_checks_scene_level_files(scene_dir: Path, tmp_path: Path, capsys):
    raster = scene_dir / RASTERS
    raster.write_bytes(raster.read_bytes()[:100])
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_error_line(capsys)
    assert RASTERS in err and "altered" in err
    (scene_dir / RASTERS).unlink()
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_error_line(capsys)
    assert RASTERS in err and "missing" in err


def test_old_manifest_without_files_is_refused(scene_dir: Path, tmp_path: Path, capsys):
    path = scene_dir / "manifest.json"
    doc = json.loads(path.read_text())
    del doc["files"]
    path.write_text(json.dumps(doc))
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_error_line(capsys)
    assert "manifest.json" in err and "files" in err


# -- hand-written partition folders (no manifest) ---------------------------------------------
@pytest.fixture
def loose(compiled: Path, tmp_path: Path) -> Path:
    return Path(shutil.copytree(compiled / "k1", tmp_path / "mine"))


def test_hand_written_folder_still_solves(loose: Path, tmp_path: Path, capsys):
    assert solve(str(loose), "--validate", "--out", str(tmp_path / "plan")) == 0
    assert capsys.readouterr().out.startswith("mine plan 1: solved-optimal cost 737 ")
    assert (tmp_path / "plan").read_text().endswith("; cost = 737 (general cost)\n")


@pytest.mark.parametrize("backend", ["clingo", "fd"])
def test_hand_written_truncated_pddl_is_bad_input(loose: Path, capsys, backend: str):
    path = loose / "problem.pddl"
    path.write_text(path.read_text()[:-40])
    assert solve(str(loose), "--backend", backend) == 2
    err = one_error_line(capsys)
    assert "mine/problem.pddl" in err and "truncated" in err


def test_hand_written_pddl_without_goal_is_bad_input(loose: Path, capsys):
    path = loose / "problem.pddl"
    text = path.read_text()
    start = text.index("(:goal")
    depth, end = 0, start
    for end in range(start, len(text)):
        depth += {"(": 1, ")": -1}.get(text[end], 0)
        if depth == 0:
            break
    path.write_text(text[:start] + text[end + 1 :])
    assert solve(str(loose), "--backend", "fd") == 2
    err = one_error_line(capsys)
    assert "problem.pddl" in err and ":goal" in err


def test_hand_written_empty_problem_lp_is_bad_input(loose: Path, capsys):
    (loose / "problem.lp").write_text("\n")
    assert solve(str(loose)) == 2
    err = one_error_line(capsys)
    assert "mine/problem.lp" in err and "empty" in err


def test_hand_written_asp_parse_error_is_bad_input(loose: Path, capsys):
    path = loose / "problem.lp"
    path.write_text(path.read_text() + "\nat(o_cup_1,\n")
    assert solve(str(loose), "--backend", "clingo") == 2
    err = one_error_line(capsys)
    assert "mine/problem.lp" in err


def test_hand_written_non_integer_cost_is_bad_input(loose: Path, capsys):
    path = loose / "task.json"
    doc = json.loads(path.read_text())
    doc["travel"][0][1] = 28.9
    path.write_text(json.dumps(doc))
    assert solve(str(loose)) == 2
    err = one_error_line(capsys)
    assert "task.json" in err and "travel[0][1]" in err


# -- object ids equal to location ids --------------------------------------------------------
def test_object_ids_equal_to_location_ids_solve_and_validate(tmp_path: Path, capsys):
    pytest.importorskip("unified_planning")
    doc = helpers.doc()
    for obj, new in zip(doc["objects"], ("l1", "start", "l2")):
        obj["id"] = new
    folder = compile_scene(Scene.from_json(doc), tmp_path, feasibility="geometric")
    task = json.loads((folder / "k1" / "task.json").read_text())
    assert {"l1", "start"} <= set(task["locations"]) and {"l1", "start"} <= {o for o, _ in task["placement"]}
    costs = {}
    for backend in ("clingo", "fd"):
        out = tmp_path / f"{backend}.sas_plan"
        assert solve(str(folder / "k1"), "--backend", backend, "--validate", "--out", str(out)) == 0, (
            capsys.readouterr().err
        )
        line = capsys.readouterr().out.strip()
        assert "solved-optimal" in line
        costs[backend] = int(line.split(" cost ")[1].split()[0])
        plan = out.read_text()
        assert "(pickup o_l1 " in plan and "(pickup o_start " in plan
    assert costs["clingo"] == costs["fd"]


# -- s3o-ground reads the compiled files, never perception -----------------------------------------
def test_ground_does_not_import_torch_and_gives_the_in_memory_plan(compiled: Path, tmp_path: Path):
    out = tmp_path / "plan.json"
    code = (
        "import sys\n"
        "from s3o_ground.cli import main\n"
        f"rc = main([{str(compiled)!r}, '--method', 's3o-grop*', '--backend', 'clingo', '--iterations', '2',"
        f" '--workers', '1', '--seed', '3', '--out', {str(out)!r}])\n"
        "heavy = sorted(m for m in ('torch', 's3o_compile.feasibility.learned', 's3o_compile.learning.fcn') if m in sys.modules)\n"
        "print(rc, ','.join(heavy) or '-')\n"
    )
    run = subprocess.run(
        [sys.executable, "-c", code], check=False, capture_output=True, text=True, cwd=ROOT, timeout=600
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.split()[-2:] == ["0", "-"], run.stdout

    from s3o_ground.tamp import plan_tamp

    spaces = optimise(Scene.from_json(json.loads((compiled / "scene.json").read_text())))
    memory, _ = plan_tamp(
        GroundingContext.from_spaces(spaces), "s3o-grop*", backend="clingo", iterations=2, seed=3, workers=1
    )
    assert out.read_text() == memory.dumps()


def test_foreign_manifest_above_a_hand_written_folder_is_ignored(loose: Path, tmp_path: Path, capsys):
    (loose.parent / "manifest.json").write_text('{"format": "webapp/2", "name": "not ours"}')
    assert solve(str(loose), "--out", str(tmp_path / "plan")) == 0
    assert capsys.readouterr().out.startswith("mine plan 1: solved-optimal cost 737 ")
    (loose.parent / "manifest.json").write_text('{"format": "s3o-compile/1", "partitions": [{"dir": "mine"}]}')
    assert solve(str(loose), "--out", str(tmp_path / "plan")) == 2  # ours, but without its file table
    err = one_error_line(capsys)
    assert "manifest.json" in err and "files" in err


def test_only_the_files_a_command_reads_are_checked(scene_dir: Path, tmp_path: Path, capsys):
    (scene_dir / "k1" / "partition.geojson").write_text("{}")  # read by neither command
    (scene_dir / "overview.png").unlink()
    assert solve(str(scene_dir), "--out", str(tmp_path / "plans")) == 0
    capsys.readouterr()
    assert ground(scene_dir, tmp_path / "plan.json") == 0
    (scene_dir / "k2" / "partition.json").write_text("{}")  # read by s3o-ground only
    assert solve(str(scene_dir), "--out", str(tmp_path / "plans")) == 0
    capsys.readouterr()
    assert ground(scene_dir, tmp_path / "plan.json") == 2
    err = one_error_line(capsys)
    assert "k2/partition.json" in err and "altered" in err


# -- property: any single damaged file that a command reads is named, exit 2 ----------------------
SOLVE_READS = ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp", "names.json", "task.json")
GROUND_READS = ("scene.json", RASTERS) + tuple(
    f"{k}/{n}" for k in ("k1", "k2") for n in SOLVE_READS + ("partition.json",)
)


def _damage(path: Path, how: str, at: int) -> None:
    data = path.read_bytes()
    if how == "delete":
        path.unlink()
    elif how == "folder":
        path.unlink()
        path.mkdir()
    elif how == "empty":
        path.write_bytes(b"")
    elif how == "truncate":
        path.write_bytes(data[: at % len(data)])
    elif how == "flip":
        i = at % len(data)
        path.write_bytes(data[:i] + bytes([data[i] ^ 0x20]) + data[i + 1 :])
    else:  # append
        path.write_bytes(data + b"\n")


def _check_damage(compiled: Path, work: Path, rel: str, how: str, at: int, capsys) -> None:
    folder = Path(shutil.copytree(compiled, work / "scene"))
    try:
        _damage(folder / rel, how, at)
        if rel.split("/")[-1] in SOLVE_READS:
            assert solve(str(folder), "--out", str(work / "plans")) == 2
            assert rel in one_error_line(capsys)
        assert ground(folder, work / "plan.json") == 2
        assert rel in one_error_line(capsys)
        assert not (work / "plan.json").exists() and not (work / "plans").exists()
    finally:
        shutil.rmtree(folder)


def test_property_every_damaged_file_is_named(compiled: Path, tmp_path: Path, capsys):
    hypothesis = pytest.importorskip("hypothesis")
    st = hypothesis.strategies

    @hypothesis.settings(
        max_examples=40,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=list(hypothesis.HealthCheck),
    )
    @hypothesis.given(
        rel=st.sampled_from(GROUND_READS),
        how=st.sampled_from(("delete", "folder", "empty", "truncate", "flip", "append")),
        at=st.integers(0, 10**6),
    )
    def run(rel: str, how: str, at: int) -> None:
        _check_damage(compiled, tmp_path, rel, how, at, capsys)

    run()


@pytest.mark.parametrize("keep", [0.25, 0.5, 0.75, 0.95])
def test_hand_written_pddl_cut_anywhere_is_bad_input_naming_it(loose: Path, capsys, keep: float):
    for name in ("domain.pddl", "problem.pddl"):
        path = loose / name
        whole = path.read_bytes()
        path.write_bytes(whole[: int(len(whole) * keep)])
        assert solve(str(loose), "--backend", "fd") == 2
        assert f"mine/{name}" in one_error_line(capsys)
        path.write_bytes(whole)
