"""The robot's derived numbers (footprint, reach envelopes) cached by content hash
(`s3o_compile.robot.derived`): a load from the cache gives exactly what computing gives, a
changed input is another key, a damaged or unwritable cache is only a miss."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from s3o_compile.robot import clear_cache, derived, load_robot
from s3o_compile.robot.envelope import reach_envelope
from s3o_compile.scene import Scene


def fresh(name: str):
    clear_cache()
    return load_robot(name)


def numbers(robot) -> dict:
    """Everything a scene and the geometric model read from a description."""
    return {
        "footprint": robot.footprint,
        "radius": robot.radius,
        "height": robot.base.height,
        "reach": robot.reach,
        "envelopes": [robot.envelope(h) for h in (*robot.envelope_spec.table_heights, 0.82)],
    }


@pytest.fixture
def cache(tmp_path):
    """A fresh `$S3O_CACHE` and no shipped derivations (tests/test_robot_shipped_derived.py):
    a first load computes, a second reads the cache."""
    with derived.computed_only(tmp_path / "cache"):
        clear_cache()
        yield tmp_path / "cache"
    clear_cache()


@pytest.mark.parametrize("name", ["tiago", "ur5-rmp110"])  # a mesh base (STL) and a box base
def test_cached_load_equals_computed(name, cache):
    cold = numbers(fresh(name))
    files = list((cache / "robots").glob(f"{name}-*.json"))
    assert len(files) == 1
    doc = json.loads(files[0].read_text())
    assert doc["key"] == fresh(name).derived_key and set(doc["envelopes"]) == {"0.500", "0.750", "0.820", "1.000"}
    warm_robot = fresh(name)
    warm = numbers(warm_robot)
    assert warm == cold  # dataclass equality: every field of every envelope, floats exactly
    # and both equal a computation that never saw a cache
    for env in warm["envelopes"]:
        assert env == reach_envelope(warm_robot, env.table_height)


def test_scene_of_a_cached_robot_is_unchanged(cache):
    table = {"id": "bar", "center": [3.0, 3.0], "size": [1.2, 0.6], "yaw": 0.3, "height": 0.9}
    doc = {"format": "s3o-scene/1", "name": "cached", "workspace": {"min": [0.0, 0.0], "max": [5.0, 5.0]}}
    doc |= {"robot": {"start": [1.0, 1.0, 0.5], "model": "tiago"}, "tables": [table]}
    doc |= {"objects": [{"id": "mug", "position": [3.1, 3.0]}, {"id": "jar", "position": [2.7, 2.95]}]}
    clear_cache()
    cold = Scene.from_json(doc)
    clear_cache()
    warm = Scene.from_json(doc)
    assert (cold.sha256(), cold.dumps(), cold.robot.radius, cold.robot.reach) == (
        warm.sha256(),
        warm.dumps(),
        warm.robot.radius,
        warm.robot.reach,
    )


def test_edited_robot_file_is_another_key(cache, tmp_path):
    robot = fresh("ur5-rmp110")
    folder = tmp_path / "mine"
    shutil.copytree(Path(robot.source).parent, folder)
    path = folder / "ur5-rmp110.json"
    before = load_robot(path)
    assert before.derived_key == robot.derived_key  # same bytes, same key (the key is content, not path)
    doc = json.loads(path.read_text())
    doc["envelope"] = {**doc.get("envelope", {}), "samples": 300}
    path.write_text(json.dumps(doc))
    clear_cache()
    edited = load_robot(path)
    assert edited.derived_key != robot.derived_key
    assert edited.envelope(0.75) == reach_envelope(edited, 0.75) != robot.envelope(0.75)


def test_damaged_cache_is_a_miss(cache):
    cold = numbers(fresh("ur5-rmp110"))
    (path,) = (cache / "robots").glob("ur5-rmp110-*.json")
    for text in ("{", '{"format": "s3o-robot-derived/1"}', json.dumps({"format": "x"}), "[]"):
        path.write_text(text)
        assert numbers(fresh("ur5-rmp110")) == cold
    doc = json.loads(path.read_text())  # rewritten whole by the last load
    doc["envelopes"]["0.750"]["r_max"] = "far"
    doc["footprint"]["polygon"] = [[0, 0]]
    path.write_text(json.dumps(doc))
    assert numbers(fresh("ur5-rmp110")) == cold


def test_unwritable_cache_still_loads(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with derived.computed_only(blocker):  # computed, and the write fails
        try:
            robot = fresh("ur5-rmp110")
            assert robot.reach > 0 and robot.radius > 0
        finally:
            clear_cache()


def test_key_covers_the_files_and_the_code(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    a.write_bytes(b"one")
    b.write_bytes(b"two")
    doc = {"name": "x", "envelope": {"samples": 500}}
    keys = {derived.derivation_key(doc, [a]), derived.derivation_key(doc, [b]), derived.derivation_key(doc, [a, b])}
    keys.add(derived.derivation_key({**doc, "name": "y"}, [a]))
    assert len(keys) == 4
    assert derived.derivation_key(doc, [a]) == derived.derivation_key(dict(reversed(doc.items())), [a])
