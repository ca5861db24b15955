"""URDF robots' reduced collision checks (the sampled "never in collision" pair list, links
inside a box rigid with them, a yes/no arm-vs-world query before the one with contact points)
give the same verdicts as the full checks with contact points only, on configurations
drawn independently of the sampling; the pair lists ship for the three robots and are cached
by content key otherwise."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from s3o_exec import self_collision
from s3o_exec.self_collision import PairList, pair_list
from tests.test_urdf_kinematics import ROBOTS, facing, world_of

CONFIGS = 1500


@pytest.mark.parametrize("name", ROBOTS)
def test_reduced_checks_agree_with_the_full_checks(name: str) -> None:
    world = world_of(name)
    arm = world.urdf_arm
    assert arm is not None
    assert arm.self_pairs < len(arm.candidate_pairs)  # the pair list removes pairs
    rng = np.random.default_rng(20261224)  # not the sampling's seed
    self_hits = 0
    for q in rng.uniform(arm.lower, arm.upper, size=(CONFIGS, len(arm.idx))):
        full = arm.self_collides(q, full=True)
        assert arm.self_collides(q) == full, q
        self_hits += full
    assert 0 < self_hits < CONFIGS  # both verdicts occur
    # Arm against the world (the table in front): the moving links less those inside a box.
    world.set_base(*facing("cup-1", 0.55))
    table = world._world_group("", ())
    world_hits = 0
    for q in rng.uniform(arm.lower, arm.upper, size=(CONFIGS, len(arm.idx))):
        arm.set_arm(q)
        full = world._collide(arm.moving_group, table, quick=False)  # contact points only, every moving link
        assert world._collide(arm.arm_group, table) == full, q
        world_hits += full
    assert 0 < world_hits < CONFIGS


def test_tiago_hand_links_inside_the_safety_box_are_not_checked() -> None:
    arm = world_of("tiago").urdf_arm
    assert arm is not None
    assert arm.container["hand_palm_link"] == "hand_safety_box"
    assert arm.container["hand_index_flex_1_link"] == "hand_safety_box"
    assert "hand_index_flex_3_link" not in arm.container  # the fingertip sticks out of the box
    checked = {n for p in arm.checked_pairs for n in p}
    assert "hand_palm_link" not in checked and "hand_safety_box" in checked


@pytest.mark.parametrize("name", ROBOTS)
def test_shipped_pair_lists_apply_to_the_shipped_robots(name: str, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("S3O_CACHE", str(tmp_path))
    arm = world_of(name).urdf_arm
    assert arm is not None
    assert self_collision.stored(name, arm.pair_list.key) is not None, "re-sample: see s3o_exec/self_collision.py"
    assert not (tmp_path / "self-collision").exists()  # nothing was sampled


def test_pair_lists_are_cached_by_key(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("S3O_CACHE", str(tmp_path))
    calls = []
    candidates = [("a", "b"), ("a", "c"), ("b", "c")]

    def count(samples: int) -> dict:
        calls.append(samples)
        return {("a", "b"): 0, ("a", "c"): 3, ("b", "c"): samples}

    key = self_collision.pair_key("<robot/>", "", ["j"], [(-1.0, 1.0)], [0.0], candidates, samples=10)
    first = pair_list("fake", key, candidates, count, samples=10)
    assert first.kept == {("a", "c"): 3, ("b", "c"): 10} and first.always == [("b", "c")]
    path = self_collision.cache_path("fake", key)
    assert json.loads(path.read_text())["never"] == 1
    assert pair_list("fake", key, candidates, count, samples=10) == first and calls == [10]  # a hit
    other = self_collision.pair_key("<robot/>", "", ["j"], [(-1.0, 2.0)], [0.0], candidates, samples=10)
    assert other != key  # another joint limit is another key
    path.write_text("{damaged")
    assert self_collision.stored("fake", key) is None  # a damaged file is a miss
    assert isinstance(pair_list("fake", key, candidates, count, samples=10), PairList) and calls == [10, 10]
