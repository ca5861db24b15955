"""The shipped robots' derivations (`s3o_compile/robot/derived.json`): equal to what a load
computes, used on a cold cache only under the full content key, never for a changed file or a
robot file of one's own."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pytest

from s3o_compile.robot import ROBOTS_DIR, clear_cache, derived, load_robot, shipped_robots
from s3o_compile.robot import description as description_module
from s3o_compile.robot import envelope as envelope_module
from s3o_compile.robot.ship_derived import derivations

# sha256 of the shipped derivations without their keys (footprints, heights, envelopes, repr
# floats): they feed every robot scene and compiled robot folder, so a change of the numbers -
# not only of the code - must be seen. Equal to the cache files session 9's code wrote.
NUMBERS = "530452435fc4914df3736f440e40122cecdd5389301b4821067c0efc708e8e82"
REGENERATE = "python -m s3o_compile.robot.ship_derived"


def numbers_digest(docs: dict[str, dict]) -> str:
    bare = {name: {k: v for k, v in doc.items() if k != "key"} for name, doc in docs.items()}
    return hashlib.sha256(json.dumps(bare, sort_keys=True).encode()).hexdigest()


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("S3O_CACHE", str(tmp_path / "cache"))
    clear_cache()
    yield tmp_path / "cache"
    clear_cache()


class Computed:
    """Counts the derivations a load computes (footprint points, envelopes)."""

    def __init__(self, monkeypatch) -> None:
        self.footprints = self.envelopes = 0
        base_points, reach_envelope = description_module.base_points, envelope_module.reach_envelope

        def counted_base_points(*args, **kwargs):
            self.footprints += 1
            return base_points(*args, **kwargs)

        def counted_envelope(*args, **kwargs):
            self.envelopes += 1
            return reach_envelope(*args, **kwargs)

        monkeypatch.setattr(description_module, "base_points", counted_base_points)
        monkeypatch.setattr(envelope_module, "reach_envelope", counted_envelope)


def test_shipped_entries_are_current_and_equal_to_computed():
    made_with = json.loads(derived.SHIPPED.read_text())["libraries"]
    if made_with != derived.libraries():  # every key differs: loads compute, as for any robot file
        pytest.skip(f"derived.json was computed with {made_with}, installed: {derived.libraries()}")
    docs = {}
    for name in shipped_robots():
        doc = derivations(name)  # computed afresh: no cache, no shipped entry
        assert set(doc["envelopes"]) == {derived.height_key(h) for h in load_robot(name).envelope_spec.table_heights}
        assert derived.shipped(name, doc["key"]) == doc, f"{name}: shipped derivations stale, run {REGENERATE}"
        docs[name] = doc
    assert numbers_digest(docs) == NUMBERS, "the derived numbers changed (robot scenes and compiled folders with them)"


def test_a_cold_load_of_a_shipped_robot_computes_nothing(cache, monkeypatch):
    computed = Computed(monkeypatch)
    robot = load_robot("tiago")
    doc = derived.shipped("tiago", robot.derived_key)
    assert doc, "no shipped entry under tiago's key"
    assert robot.reach == max(e["r_max"] for e in doc["envelopes"].values())
    assert [list(p) for p in robot.footprint] == doc["footprint"]["polygon"]
    assert (computed.footprints, computed.envelopes) == (0, 0)
    assert not (cache / "robots").exists()  # nothing computed, nothing written
    robot.envelope(0.82)  # a height not shipped: computed and cached beside the shipped ones
    assert computed.envelopes == 1 and len(list((cache / "robots").glob("tiago-*.json"))) == 1


def copy_ur5(folder: Path, name: str | None = None, urdf_extra: str = "") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    doc = json.loads((ROBOTS_DIR / "ur5-rmp110.json").read_text())
    if name:
        doc["name"] = name
    (folder / "robot.json").write_text(json.dumps(doc))
    urdf = (ROBOTS_DIR / "ur5-rmp110.urdf").read_text()
    (folder / "ur5-rmp110.urdf").write_text(urdf.replace("<robot ", f"{urdf_extra}<robot ", 1))
    return folder / "robot.json"


def test_a_changed_urdf_or_another_name_misses_the_shipped_entry(cache, monkeypatch, tmp_path):
    shipped = load_robot("ur5-rmp110")
    computed = Computed(monkeypatch)
    same = load_robot(copy_ur5(tmp_path / "same"))  # the same bytes elsewhere: the same derivations
    assert same.derived_key == shipped.derived_key and same.reach == shipped.reach
    assert (computed.footprints, computed.envelopes) == (0, 0)
    for folder, kwargs in (("comment", {"urdf_extra": "<!-- edited -->\n"}), ("mine", {"name": "my-ur5"})):
        before = computed.envelopes
        robot = load_robot(copy_ur5(tmp_path / folder, **kwargs))
        assert robot.derived_key != shipped.derived_key and not derived.shipped(robot.name, robot.derived_key)
        assert robot.reach == shipped.reach and robot.footprint == shipped.footprint  # computed: same geometry
        assert computed.envelopes == before + len(robot.envelope_spec.table_heights)
    assert computed.footprints == 2


def test_a_damaged_or_foreign_shipped_file_is_not_used(cache, monkeypatch, tmp_path):
    key = load_robot("tiago").derived_key
    good = json.loads(derived.SHIPPED.read_text())
    entry = good["robots"]["tiago"]
    variants = {
        "damaged": "{not json",
        "other key": json.dumps({"robots": {"tiago": entry | {"key": "0" * 64}}}),
        "other robot": json.dumps({"robots": {"tiago": entry | {"robot": "pr2"}}}),
        "other format": json.dumps({"robots": {"tiago": entry | {"format": "s3o-robot-derived/0"}}}),
        "no robots": json.dumps({"format": "x"}),
    }
    for name, text in variants.items():
        (tmp_path / "derived.json").write_text(text)
        monkeypatch.setattr(derived, "SHIPPED", tmp_path / "derived.json")
        derived.forget_shipped()
        assert derived.shipped("tiago", key) == {}, name
    shutil.copy(ROBOTS_DIR.parent / "derived.json", tmp_path / "derived.json")
    derived.forget_shipped()
    assert derived.shipped("tiago", key) == entry
    monkeypatch.undo()
    derived.forget_shipped()
