"""The compiler end to end: merging on hand-made scenes, layout, determinism, CLI behaviour."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import shapely
from shapely.geometry import LineString, shape

from s3o_compile.cli.compile import main
from s3o_compile.scene import Scene
from s3o_compile.statespace import Partition, optimise
from s3o_compile.task import Task
from tests.helpers import room_doc

EXAMPLES = Path(__file__).resolve().parents[1] / "examples" / "scenes"


def room(objects, obstacles=(), table=((3.0, 2.0), (1.2, 0.6)), name="merge-room") -> dict:
    return room_doc(objects, obstacles, (table,), size=(6.0, 4.0), start=(0.6, 0.6, 0.0), name=name)


# cup-0's own side of the table is walled in by chairs; the east side serves both cups
WALLED = room(
    [(2.75, 2.0), (3.25, 2.0)], [((2.35, 2.55), (1.1, 0.3)), ((2.35, 1.45), (1.1, 0.3)), ((1.65, 2.0), (0.3, 1.4))]
)
# cells touch above and below the table's middle, but chairs stand exactly there
APART = room(
    [(2.3, 2.0), (3.7, 2.0)], [((3.0, 2.85), (0.45, 0.45)), ((3.0, 1.15), (0.45, 0.45))], table=((3.0, 2.0), (2.4, 0.6))
)


# The hand-made rooms below test the optimiser's logic, so they use the exact geometric
# Fea^m; the learned default is checked on a clear-cut case at the end.
def test_shared_feasible_pose_merges_first():
    result = optimise(Scene.from_json(WALLED), feasibility="geometric")
    best, second = result.partitions[:2]
    assert best.groups == (("cup-0", "cup-1"),)
    assert second.groups == (("cup-0",), ("cup-1",))
    assert best.score > second.score + 0.05
    assert best.probability > second.probability and math.isclose(best.probability + second.probability, 1.0)


def test_no_pose_for_both_means_no_merge():
    result = optimise(Scene.from_json(APART), feasibility="geometric")
    assert result.cells.adjacency[0, 1]  # the merge is a geometric possibility...
    assert all(len(g) == 1 for p in result.partitions for g in p.groups)  # ...but no pose serves both
    free = optimise(
        Scene.from_json(room([(2.3, 2.0), (3.7, 2.0)], table=((3.0, 2.0), (2.4, 0.6)))), feasibility="geometric"
    )
    assert [p.groups for p in free.partitions] == [(("cup-0",), ("cup-1",)), (("cup-0", "cup-1"),)]


def test_default_learned_model_merges_close_and_never_far_objects():
    close = optimise(Scene.from_json(room([(2.8, 1.85), (3.2, 1.85)])))
    assert close.feasibility == "learned"
    assert close.partitions[0].groups == (("cup-0", "cup-1"),)
    far = optimise(Scene.from_json(room([(1.9, 2.0), (4.1, 2.0)], table=((3.0, 2.0), (2.6, 0.6)))))
    assert all(len(g) == 1 for p in far.partitions for g in p.groups)  # 2.2 m apart > 2 x reach


def test_modes_and_beam():
    scene = Scene.from_json(json.loads((EXAMPLES / "restaurant-0001.json").read_text()))
    exact = optimise(scene, k=3)
    assert exact.search == "exact" and len(exact.partitions) == 3
    voronoi = optimise(scene, mode="voronoi")
    assert len(voronoi.partitions) == 1 and all(len(g) == 1 for g in voronoi.partitions[0].groups)
    r1, r2 = optimise(scene, mode="random", k=3, seed=4), optimise(scene, mode="random", k=3, seed=4)
    assert [p.groups for p in r1.partitions] == [p.groups for p in r2.partitions]
    assert all(p.probability == pytest.approx(1 / 3) for p in r1.partitions)
    beam = optimise(scene, k=3, limit=1)
    assert beam.search == "beam" and beam.partitions[0].score == pytest.approx(exact.partitions[0].score)
    sampled = optimise(scene, k=3, score_method="sampled", seed=1)
    assert [p.score for p in sampled.partitions] == [
        p.score for p in optimise(scene, k=3, score_method="sampled", seed=1).partitions
    ]


def tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture
def scene_file(tmp_path: Path) -> Path:
    path = tmp_path / "walled.json"
    path.write_text(json.dumps(WALLED))
    return path


def test_layout_manifest_and_files(tmp_path: Path, scene_file: Path):
    assert main([str(scene_file), "--out", str(tmp_path / "out")]) == 0
    folder = tmp_path / "out" / "merge-room"
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["format"] == "s3o-compile/1" and manifest["search"] == "exact"
    assert manifest["candidates_total"] == 2 and manifest["infeasible_objects"] == []
    scene = Scene.from_json(json.loads((folder / "scene.json").read_text()))
    assert (folder / "overview.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for entry in manifest["partitions"]:
        k = folder / entry["dir"]
        assert {
            "domain.pddl",
            "problem.pddl",
            "domain.lp",
            "problem.lp",
            "names.json",
            "task.json",
            "partition.json",
            "partition.geojson",
        } <= {p.name for p in k.iterdir()}
        part = Partition.from_json(json.loads((k / "partition.json").read_text()))
        assert part.score == entry["score"] and [l.id for l in part.locations] == [l["id"] for l in entry["locations"]]
        task = Task.from_json(json.loads((k / "task.json").read_text()))
        assert task.locations == ("start",) + tuple(l.id for l in part.locations)
        assert sorted(task.goal) == ["cup-0", "cup-1"] and task.pickup_cost == 50
        # travel: geodesic >= straight line, equal where the straight segment is free
        tables = shapely.union_all([t.footprint() for t in scene.tables]).buffer(scene.robot.radius)
        for i, a in enumerate(task.representatives):
            for j, b in enumerate(task.representatives):
                straight = round(10 * (math.dist(a, b) / scene.robot.speed + scene.params.gamma))
                assert task.travel[i][j] >= straight - 1
                if not LineString([a, b]).buffer(0.06).intersects(tables):
                    assert abs(task.travel[i][j] - straight) <= 1
        geo = json.loads((k / "partition.geojson").read_text())
        regions = [f for f in geo["features"] if f["properties"]["kind"] == "location"]
        labels = part.region_labels(scene)
        for li, (f, loc) in enumerate(zip(regions, part.locations)):
            assert shape(f["geometry"]).area == pytest.approx(loc.area_m2, abs=1e-6)
            assert loc.area_m2 == pytest.approx((labels == li).sum() * 0.05**2)


def test_deterministic_and_force(tmp_path: Path, scene_file: Path, capsys):
    for out in ("a", "b"):
        assert main([str(scene_file), "--out", str(tmp_path / out), "--state-space", "random", "--seed", "3"]) == 0
    assert tree(tmp_path / "a" / "merge-room") == tree(tmp_path / "b" / "merge-room")
    assert main([str(scene_file), "--out", str(tmp_path / "a")]) == 2
    assert "already exists" in capsys.readouterr().err
    assert main([str(scene_file), "--out", str(tmp_path / "a"), "--force", "--k", "1"]) == 0
    assert sorted(p.name for p in (tmp_path / "a" / "merge-room").glob("k*")) == ["k1"]


def test_bad_input_exit_2(tmp_path: Path, capsys):
    doc = dict(WALLED)
    doc["objects"] = [{"id": "cup-0", "position": [5.5, 3.5]}]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    assert main([str(bad), "--out", str(tmp_path / "out")]) == 2
    assert "objects[0].position" in capsys.readouterr().err
    assert main([str(bad), "--out", str(tmp_path / "out"), "--k", "0"]) == 2
    assert main([str(bad), "--out", str(tmp_path / "out"), "--state-space", "nope"]) == 2
    assert not (tmp_path / "out").exists()  # nothing is written for bad input, not even the folder


def test_unreachable_objects(tmp_path: Path, caplog):
    """The centrepiece stands 1.2 m from every edge of its table: no base pose reaches it."""
    doc = json.loads((EXAMPLES / "unreachable.json").read_text())
    path = tmp_path / "some.json"
    path.write_text(json.dumps(doc))
    for feasibility in ("geometric", "learned"):
        assert optimise(Scene.from_json(doc), feasibility=feasibility).infeasible_objects == ("centrepiece",)
    caplog.clear()
    assert main([str(path), "--out", str(tmp_path / "out")]) == 0
    assert any("centrepiece" in r.getMessage() and r.levelname == "WARNING" for r in caplog.records)
    folder = tmp_path / "out" / "unreachable"
    assert json.loads((folder / "manifest.json").read_text())["infeasible_objects"] == ["centrepiece"]
    goal = Task.from_json(json.loads((folder / "k1" / "task.json").read_text())).goal
    assert sorted(goal) == ["cup-1", "cup-2", "glass"]
    assert "o_centrepiece" not in (folder / "k1" / "problem.pddl").read_text().split("(:goal")[1]

    doc["objects"] = [doc["objects"][0]]
    doc["goal"] = {"collect": ["centrepiece"]}
    path.write_text(json.dumps(doc))
    assert main([str(path), "--out", str(tmp_path / "none")]) == 3
    assert not (tmp_path / "none" / "unreachable").exists()


def test_example_scenes_compile(tmp_path: Path):
    for path in sorted(EXAMPLES.glob("*.json")):
        assert main([str(path), "--out", str(tmp_path)]) == 0


def test_committed_domains_are_fresh(tmp_path: Path):
    """`domains/` holds the compiled example scenes; rerun `make gallery` when this fails."""
    domains = EXAMPLES.parents[1] / "domains"
    checked = 0
    for path in sorted(EXAMPLES.glob("*.json")):
        committed = domains / path.stem
        assert (committed / "manifest.json").exists(), f"domains/{path.stem} is missing: run `make gallery`"
        assert main([str(path), "--out", str(tmp_path)]) == 0
        fresh = tree(tmp_path / path.stem)
        assert fresh == tree(committed), f"domains/{path.stem} is stale: run `make gallery`"
        checked += 1
    assert checked >= 3
