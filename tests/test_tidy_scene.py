"""Tidy-task keys of `s3o-scene/1` (goal.place, robot.capacity, robot.place_tolerance,
drop_off): every rule of the spec is one line naming the field and exit 2; scenes without
the keys keep their normal form; tidy scenes compile."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import pytest

from s3o_compile.cli.compile import main as compile_main
from s3o_compile.scene import Scene
from s3o_exec.cli import main

TIDY = Path(__file__).resolve().parents[1] / "examples" / "scenes" / "tidy-home.json"
BASE: dict[str, Any] = json.loads(TIDY.read_text())


def test_the_tidy_home_example_is_valid_and_round_trips():
    scene = Scene.from_json(BASE)
    assert scene.goal == ("can-green", "can-red", "can-blue")
    assert [(p.object, p.at, p.table) for p in scene.places] == [("apple", (2.85, 3.3), "dining")]
    assert scene.is_tidy and scene.robot.place_tolerance == 0.10
    assert Scene.from_json(scene.to_json()) == scene
    normal = scene.to_json()
    assert normal["goal"]["place"] == [{"object": "apple", "at": [2.85, 3.3]}]
    assert normal["robot"]["place_tolerance"] == 0.10 and "capacity" not in normal["robot"]


def test_collect_goals_default_to_every_object_not_placed():
    d = copy.deepcopy(BASE)
    del d["goal"]["collect"]
    assert Scene.from_json(d).goal == ("can-green", "can-red", "can-blue")


def test_scenes_without_tidy_keys_keep_their_normal_form():
    d = copy.deepcopy(BASE)
    d["goal"] = {"collect": ["can-green", "can-red", "can-blue", "apple"]}
    normal = Scene.from_json(d).to_json()
    assert "drop_off" not in normal and "place" not in normal["goal"]
    assert set(normal["robot"]) == {"start", "radius", "reach", "speed"}
    assert not Scene.from_json(d).is_tidy


def _with(**changes: Any) -> dict[str, Any]:
    d = copy.deepcopy(BASE)
    for path, value in changes.items():
        node = d
        keys = path.split(".")
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
    return d


PLACE = {"object": "apple", "at": [6.45, 1.6]}
INVALID = [
    ("unknown object", _with(**{"goal.place": [{"object": "pear", "at": [6.45, 1.6]}]}), "goal.place[0].object"),
    ("placed twice", _with(**{"goal.place": [PLACE, {"object": "apple", "at": [6.5, 2.6]}]}), "goal.place[1].object"),
    (
        "collected and placed",
        _with(**{"goal.place": [{"object": "can-red", "at": [6.45, 1.6]}]}),
        "goal.place[0].object",
    ),
    ("target on no table", _with(**{"goal.place": [{"object": "apple", "at": [1.0, 1.0]}]}), "goal.place[0].at"),
    (
        "targets too close",
        _with(
            **{
                "goal.collect": ["can-green", "can-blue"],
                "goal.place": [PLACE, {"object": "can-red", "at": [6.45, 1.65]}],
            }
        ),
        "goal.place[1].at",
    ),
    (
        "target on an object not moved",
        _with(**{"goal.collect": ["can-green", "can-red"], "goal.place": [{"object": "apple", "at": [4.62, 0.47]}]}),
        "goal.place[0].at",
    ),
    ("capacity zero", _with(**{"robot.capacity": 0}), "robot.capacity"),
    ("capacity fractional", _with(**{"robot.capacity": 2.5}), "robot.capacity"),
    ("tolerance negative", _with(**{"robot.place_tolerance": -0.1}), "robot.place_tolerance"),
    ("drop-off not a table", _with(drop_off="chair-1"), "drop_off"),
    ("capacity without drop-off", _with(**{"robot.capacity": 2}), "drop_off"),
    ("place goal with an unknown key", _with(**{"goal.place": [{**PLACE, "on": "counter"}]}), "goal.place[0].on"),
    ("place goal without a target", _with(**{"goal.place": [{"object": "apple"}]}), "goal.place[0].at"),
]


@pytest.mark.parametrize("what,doc,path", INVALID, ids=[c[0] for c in INVALID])
def test_every_tidy_rule_is_one_line_naming_the_field(what, doc, path, tmp_path, capsys):
    file = tmp_path / "scene.json"
    file.write_text(json.dumps(doc))
    assert main(["scene", "check", str(file)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {path}:"), err


def test_a_capacity_with_a_drop_off_is_valid():
    scene = Scene.from_json(_with(**{"robot.capacity": 2}, drop_off="counter"))
    assert scene.robot.capacity == 2 and scene.drop_off == "counter"
    assert Scene.from_json(scene.to_json()) == scene


def test_the_compiler_compiles_tidy_scenes(tmp_path, capsys):
    """Tidy scenes compile (tests/test_tidy_compile.py checks what they compile to)."""
    out = tmp_path / "out"
    assert compile_main([str(TIDY), "--out", str(out)]) == 0
    assert (out / "tidy-home" / "k1" / "task.json").is_file()
