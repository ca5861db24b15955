"""Issue 26 item 7: format rules that mean something, each refused with one line naming the field.

Through the real `s3o scene check` / `s3o scene generate` (exit 2, one line on stderr).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from s3o_compile.errors import InputError
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.scene.rules import PLACE_EDGE_MIN_M
from s3o_exec.cli import main as s3o_main
from tests import helpers


def check(tmp_path: Path, doc: dict, capsys) -> tuple[int, str]:
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(doc))
    code = s3o_main(["scene", "check", str(path)])
    err = capsys.readouterr().err.strip()
    if code:
        assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    return code, err


def tidy(at: tuple[float, float], **robot) -> dict:
    """helpers.BASE with cup-2 placed at `at` (t1: centre (4, 3), 1.6 x 0.8 m, so x in [3.2, 4.8])."""
    doc = helpers.doc()
    doc["goal"] = {"place": [{"object": "cup-2", "at": list(at)}]}
    doc["robot"].update(robot)
    return doc


def test_capacity_must_be_a_json_integer(tmp_path: Path, capsys):
    code, err = check(tmp_path, tidy((4.0, 3.1), capacity=5.0), capsys)
    assert code == 2
    assert err == "error: robot.capacity: expected an integer, got 5.0 (write it without a decimal point)"
    assert check(tmp_path, tidy((4.0, 3.1), capacity=5), capsys)[0] == 0


@pytest.mark.parametrize("tolerance", [1e-300, 5e-324, 0.0009])
def test_place_tolerance_below_a_millimetre_is_refused(tmp_path: Path, capsys, tolerance: float):
    code, err = check(tmp_path, tidy((4.0, 3.1), place_tolerance=tolerance), capsys)
    assert code == 2
    assert err == f"error: robot.place_tolerance: must be in [0.001, 10], got {tolerance:g}"


def test_place_tolerance_of_a_millimetre_is_accepted(tmp_path: Path, capsys):
    assert check(tmp_path, tidy((4.0, 3.1), place_tolerance=0.001), capsys)[0] == 0


@pytest.mark.parametrize("at", [(4.8, 3.0), (3.2, 2.9), (4.0, 3.4), (4.0, 2.6 + PLACE_EDGE_MIN_M / 2)])
def test_place_target_on_a_table_edge_is_refused(tmp_path: Path, capsys, at):
    """The executor counts a placed object only when the table top covers where it rests, and
    it releases within 1 mm of the target: on the edge (or within 1 cm of it) it is always missed."""
    code, err = check(tmp_path, tidy(at), capsys)
    assert code == 2
    assert err.startswith("error: goal.place[0].at: the target of 'cup-2' is ")
    assert "from the edge of table 't1'; it must be at least 1 cm inside" in err


def test_place_target_a_centimetre_inside_is_accepted(tmp_path: Path, capsys):
    assert check(tmp_path, tidy((4.8 - PLACE_EDGE_MIN_M, 3.0)), capsys)[0] == 0
    assert Scene.from_json(tidy((4.8 - PLACE_EDGE_MIN_M, 3.0))).places[0].table == "t1"


@pytest.mark.parametrize("kind", ["restaurant", "home"])
@pytest.mark.parametrize("name", [".", "..", "a/b", "../x", ""])
def test_generate_names_the_name_option(tmp_path: Path, capsys, kind: str, name: str):
    out = tmp_path / "s.json"
    code = s3o_main(["scene", "generate", "--kind", kind, "--seed", "1", "--name", name, "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert err.startswith("error: --name: expected a scene name matching ") and f"got {name!r}" in err
    assert "n_objects" not in err and not out.exists()


def test_generator_names_its_name_argument():
    with pytest.raises(InputError, match=r"^name: expected a scene name"):
        generate_restaurant(1, name="a/b")
