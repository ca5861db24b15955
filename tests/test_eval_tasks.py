"""Evaluation tasks, difficulty and the results store, against independent computations."""

from __future__ import annotations

import numpy as np
import pytest

from s3o_compile.errors import InputError
from s3o_compile.statespace.voronoi import reachable_free
from s3o_compile.world.maps import GridFrame, true_map
from s3o_exec.dart_world import DartWorld
from s3o_exec.evaluation.jobs import COLUMNS, execution_seed, plan_seed
from s3o_exec.evaluation.store import HEADER, ResultStore, identity, read_rows
from s3o_exec.evaluation.tasks import TIERS, make_tasks, pick_area, scene_seed, tiers


def test_tiers_are_equal_thirds_by_area() -> None:
    areas = [5.0, 1.0, 3.0, 2.0, 4.0, 6.0, 0.5]
    labels = tiers(areas)
    assert [labels.count(t) for t in TIERS] == [3, 2, 2]
    easy = [a for a, t in zip(areas, labels) if t == "Easy"]
    hard = [a for a, t in zip(areas, labels) if t == "Difficult"]
    assert min(easy) > max(hard) and sorted(hard) == [0.5, 1.0]
    assert tiers([1.0, 1.0, 1.0]) == ["Easy", "Moderate", "Difficult"]  # ties: by index


def test_tasks_are_deterministic_and_tiered() -> None:
    a, b = make_tasks(4, seed=7), make_tasks(4, seed=7)
    assert a == b
    assert len({t.scene_seed for t in a}) == 4 and a[0].scene_seed == scene_seed(7, 0)
    assert make_tasks(4, seed=8)[0].scene_seed != a[0].scene_seed
    assert [t.difficulty for t in a] == tiers([t.area_m2 for t in a])
    assert all(5 <= t.n_objects <= 7 and t.scene().name == t.name for t in a)
    # common random numbers: seeds depend on the task and execution, not on the method
    assert plan_seed(0, 1) != plan_seed(0, 2) and execution_seed(0, 1, 0) != execution_seed(0, 1, 1)


def test_pick_area_matches_dart_pick_verdicts() -> None:
    """The geometric ground truth against DART's own verdict (base free, IK, arm collision)
    at every start-connected pixel centre within reach of each object."""
    scene = make_tasks(1, seed=11)[0].scene()
    res = 0.05
    frame = GridFrame.for_scene(scene, res)
    reachable = reachable_free(true_map(scene, res), scene.robot.start[:2])
    centres = frame.centres()
    world = DartWorld(scene)
    pixels = 0
    for obj in scene.goal_objects:
        near = reachable & (
            np.hypot(centres[..., 0] - obj.position[0], centres[..., 1] - obj.position[1]) <= scene.robot.reach + 0.1
        )
        ok = world.pick_trials(obj.id, centres[near])
        pixels += int(ok.sum())
    dart_area = pixels * res * res
    assert pick_area(scene, res) == pytest.approx(dart_area, rel=0.06)
    assert 0 < pick_area(scene, res) <= len(scene.goal) * np.pi * scene.robot.reach**2


def _rows(task: str, method: str, n: int) -> list[dict[str, str]]:
    return [{c: "0" for c in COLUMNS} | {"task": task, "method": method, "execution": str(e)} for e in range(n)]


def test_store_drops_partial_lines_and_incomplete_jobs(tmp_path) -> None:
    path = tmp_path / "results.csv"
    store = ResultStore(path, executions=2)
    store.append(_rows("task001", "v-grop", 2))
    store.append(_rows("task000", "v-grop", 2))
    with open(path, "a", encoding="utf-8") as f:
        f.write(",".join(_rows("task002", "v-grop", 1)[0].values()) + "\n")  # one of two rows
        f.write("task003,Easy,1")  # a torn last line
    again = ResultStore(path, executions=2)
    assert again.done == {("task000", "v-grop"), ("task001", "v-grop")}
    assert len(read_rows(path)) == 4 and path.read_text().endswith("\n")
    again.finalize()
    assert [r["task"] for r in read_rows(path)] == ["task000", "task000", "task001", "task001"]
    assert identity(read_rows(path)) == identity(_rows("task001", "v-grop", 2) + _rows("task000", "v-grop", 2))
    with pytest.raises(ValueError):
        again.append(_rows("task004", "v-grop", 1))


def test_store_refuses_other_columns(tmp_path) -> None:
    path = tmp_path / "results.csv"
    path.write_text("task,method\nx,y\n")
    with pytest.raises(InputError, match="header"):
        ResultStore(path, executions=1)
    assert HEADER.startswith("task,difficulty,")
