"""S3O over manipulation sites: tidy scenes compile with place targets and the drop-off as
Voronoi sites, into tasks the tidy emitters write and the backends solve optimally."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.compiler import compile_scene, symbolic_tasks
from s3o_compile.errors import InfeasibleError
from s3o_compile.feasibility.geometric import GeometricFeasibility
from s3o_compile.scene import Scene, load_scene
from s3o_compile.statespace import optimise
from s3o_compile.statespace.sites import catalogue, site_row
from s3o_compile.world.maps import GridFrame

ROOT = Path(__file__).resolve().parents[1]
TIDY_HOME = ROOT / "examples" / "scenes" / "tidy-home.json"


def _tidy_doc(**changes: object) -> dict:
    doc = json.loads(TIDY_HOME.read_text())
    doc.update(changes)
    return doc


def test_tidy_home_best_state_space_serves_two_cans_and_the_apple_pick_and_place_from_one_location():
    spaces = optimise(load_scene(TIDY_HOME))
    best = spaces.partitions[0]
    groups = {frozenset(g) for g in best.groups}
    assert frozenset({"can-green", "can-red", "apple", "place:apple"}) in groups
    (task, *_) = symbolic_tasks(spaces)
    assert task.places and task.capacity is None
    assert task.location_of("apple") == task.target_of("apple") == task.location_of("can-red")
    assert dict(spaces.site_models) == {
        "can-green": "learned",
        "can-red": "learned",
        "can-blue": "learned",
        "apple": "learned",
        "place:apple": "geometric",
    }


def test_site_ids_never_collide_with_objects_and_follow_the_catalogue():
    scene = Scene.from_json(_tidy_doc(drop_off="counter", robot={"start": [0.6, 0.6, 0.0], "capacity": 1}))
    ids = [s.id for s in catalogue(scene)]
    assert ids == ["can-green", "can-red", "apple", "can-blue", "place:apple", "drop-off:counter"]
    assert len(set(ids)) == len(ids)
    assert site_row(scene, "drop-off:counter") == 5


def test_place_target_heatmap_is_a_pick_from_the_target_point():
    """Moving an object onto its target point and picking it there gives the target's heatmap."""
    scene = load_scene(TIDY_HOME)
    frame = GridFrame.for_scene(scene, 0.05)
    model = GeometricFeasibility()
    moved = _tidy_doc()
    moved["objects"][2]["position"] = [2.85, 3.3]
    del moved["goal"]["place"]
    pick_there = model.heatmaps(Scene.from_json(moved), frame)[2]
    assert np.array_equal(model.point_heatmap(scene, frame, (2.85, 3.3), "dining"), pick_there)


def test_drop_off_heatmap_reaches_the_nearest_edge_of_the_table():
    scene = Scene.from_json(_tidy_doc(drop_off="counter", robot={"start": [0.6, 0.6, 0.0], "capacity": 1}))
    frame = GridFrame.for_scene(scene, 0.05)
    heat = GeometricFeasibility().table_heatmap(scene, frame, "counter")
    # the counter spans x 6.1-6.9, y 1.2-3.2: a pose 0.5 m west of its long side is served ...
    assert float(frame.sample(heat, np.array([5.6, 2.2]))) > 0.5
    # ... one farther than reach plus the blur's 4 sigmas from every edge point is not
    assert float(frame.sample(heat, np.array([4.3, 2.2]))) == 0.0


def test_a_needed_drop_off_is_a_site_and_the_task_unloads():
    from s3o_compile.backends import get_backend
    from s3o_compile.task import plan_cost

    scene = Scene.from_json(_tidy_doc(drop_off="counter", robot={"start": [0.6, 0.6, 0.0], "capacity": 2}))
    spaces = optimise(scene, k=2, feasibility="geometric")
    assert all("drop-off:counter" in p.sites for p in spaces.partitions)
    for task in symbolic_tasks(spaces):
        assert task.capacity == 2
        assert task.drop_off == next(
            l.id for l in spaces.partitions[task.rank - 1].locations if "drop-off:counter" in l.objects
        )
        plan = get_backend("clingo").solve(task, 60)
        assert plan.cost == plan_cost(task, plan.steps)
        assert sum(s.action == "unload" for s in plan.steps) >= 1  # 3 collects, capacity 2


def test_an_unneeded_drop_off_is_no_site():
    scene = Scene.from_json(_tidy_doc(drop_off="counter", robot={"start": [0.6, 0.6, 0.0], "capacity": 3}))
    spaces = optimise(scene, k=1, feasibility="geometric")
    assert not any(s.startswith("drop-off:") for s in spaces.partitions[0].sites)
    (task,) = symbolic_tasks(spaces)
    assert task.capacity == 3 and task.drop_off is None


def test_an_unreachable_target_makes_its_object_infeasible(caplog):
    doc = _tidy_doc()
    # walled in: chairs around the dining table's east end, where the new target lies
    doc["goal"]["place"] = [{"object": "apple", "at": [3.05, 3.6]}]
    doc["tables"][0]["size"] = [1.4, 0.8]
    doc["obstacles"] += [
        {"id": "wall-e", "center": [3.45, 3.6], "size": [0.3, 1.6], "yaw": 0.0, "height": 1.2},
        {"id": "wall-n", "center": [2.9, 4.25], "size": [0.9, 0.3], "yaw": 0.0, "height": 1.2},
        {"id": "wall-s", "center": [2.9, 2.95], "size": [0.9, 0.3], "yaw": 0.0, "height": 1.2},
    ]
    spaces = optimise(Scene.from_json(doc), k=1, feasibility="geometric")
    assert "apple" in spaces.infeasible_objects
    assert "apple" not in spaces.partitions[0].sites and "place:apple" not in spaces.partitions[0].sites
    assert "reaches the target of apple" in caplog.text


def test_an_unreachable_needed_drop_off_is_infeasible():
    doc = _tidy_doc(drop_off="counter", robot={"start": [0.6, 0.6, 0.0], "capacity": 1})
    doc["obstacles"] += [  # screens around the counter (the wall is on its east side)
        {"id": "screen-w", "center": [5.95, 2.2], "size": [0.2, 2.8], "yaw": 0.0, "height": 1.5},
        {"id": "screen-n", "center": [6.45, 3.45], "size": [1.0, 0.2], "yaw": 0.0, "height": 1.5},
        {"id": "screen-s", "center": [6.45, 0.95], "size": [1.0, 0.2], "yaw": 0.0, "height": 1.5},
    ]
    with pytest.raises(InfeasibleError, match="drop_off"):
        optimise(Scene.from_json(doc), k=1, feasibility="geometric")


def test_tidy_manifest_names_the_model_of_every_site(tmp_path: Path):
    folder = compile_scene(TIDY_HOME, tmp_path, k=1)
    m = json.loads((folder / "manifest.json").read_text())
    assert m["site_feasibility"]["place:apple"] == "geometric" and m["site_feasibility"]["apple"] == "learned"
    task = json.loads((folder / "k1" / "task.json").read_text())
    assert task["tidy"]["places"] == [["apple", task["placement"][-1][1]]]
