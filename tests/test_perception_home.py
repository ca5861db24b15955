"""Perception on homes (issue 14 item 5): `s3o perception evaluate --kind home` against an
independent recomputation of its metrics, home datasets, and the out-of-range warning."""

from __future__ import annotations

import json
import logging

import numpy as np
import pytest
from shapely.geometry import LineString, Polygon

from s3o_compile.cli.common import Parser, run_command
from s3o_compile.feasibility.geometric import GeometricFeasibility
from s3o_compile.feasibility.learned import LearnedFeasibility, restaurant_range, untrained_furniture
from s3o_compile.learning.evaluate import compare, compare_by_kind, furniture_kind
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.scene.home import generate_home
from s3o_compile.world.geometry import box_corners
from s3o_compile.world.maps import GridFrame
from s3o_exec import cli_perception
from s3o_exec.perception_data import SceneSpec, build_dataset

SEED, OBJECTS, ROOMS, RES, REPEATS = 1, 4, 2, 0.25, 3  # seed 1: 42 pixels see their object through a wall


def _run(argv: list[str]) -> int:
    parser = Parser(prog="s3o")
    cli_perception.register(parser.add_subparsers(dest="command", required=True, parser_class=Parser))
    args = parser.parse_args(argv)
    return run_command(args.handler, args)


def _brute_auc(scores: np.ndarray, labels: np.ndarray) -> float:
    pos, neg = scores[labels], scores[~labels]
    wins = (pos[:, None] > neg[None, :]).sum() + 0.5 * (pos[:, None] == neg[None, :]).sum()
    return float(wins / (len(pos) * len(neg)))


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("home-eval")
    argv = ["perception", "evaluate", "--kind", "home", "--objects", str(OBJECTS), "--rooms", str(ROOMS)]
    argv += ["--scenes", "1", "--first-seed", str(SEED), "--repeats", str(REPEATS), "--resolution", str(RES)]
    argv += ["--workers", "1", "--no-top1", "--truth-cache", str(tmp / "truth"), "--out", str(tmp / "r.json")]
    assert _run(argv) == 0
    (truth_file,) = (tmp / "truth").glob("truth-home-*.npz")
    with np.load(truth_file) as z:
        truth = z["heat"]
    return json.loads((tmp / "r.json").read_text()), truth


def test_home_evaluation_matches_an_independent_count(evaluated, capsys) -> None:
    report, truth = evaluated
    scene = generate_home(SEED, OBJECTS, ROOMS)
    frame = GridFrame.for_scene(scene, RES)
    assert truth.shape == (OBJECTS,) + frame.shape and report["scenes"]["kind"] == "home"
    centres = frame.centres()
    radius = scene.robot.reach + 3 * scene.params.nav_noise_sigma
    masks = [np.hypot(*(centres - np.array(o.position)).transpose(2, 0, 1)) <= radius for o in scene.objects]
    kinds = [o.table.rsplit("-", 1)[0] for o in scene.objects]
    assert sorted(report["surfaces"]) == sorted(set(kinds)) == ["coffee", "counter", "shelf", "table"]
    heat = {
        "learned": LearnedFeasibility().heatmaps(scene, frame),
        "geometric": GeometricFeasibility().heatmaps(scene, frame),
    }
    for kind in ["all", *set(kinds)]:
        idx = [i for i, k in enumerate(kinds) if kind in ("all", k)]
        t = np.concatenate([truth[i][masks[i]] for i in idx]).astype(np.float64)
        entry = report["by_kind"][kind]
        assert entry["objects"] == len(idx) and entry["pixels"] == t.size
        for name, h in heat.items():
            p = np.concatenate([h[i][masks[i]] for i in idx]).astype(np.float64)
            got = entry["models"][name]
            assert got["mae"] == pytest.approx(np.abs(p - t).mean(), abs=1e-9)
            if (t >= 0.5).any() and (t < 0.5).any():
                assert got["auc"] == pytest.approx(_brute_auc(p, t >= 0.5), abs=1e-9)
        diff = entry["models"]["learned"]["mae"] - entry["models"]["geometric"]["mae"]
        assert entry["models"]["learned"]["mae_minus_geometric"] == pytest.approx(diff, abs=1e-12)
    # pixels whose straight line to the object crosses a wall, counted one segment at a time
    walls = [Polygon(box_corners(o.center, o.size, o.yaw)) for o in scene.obstacles if o.mapped]
    through = sum(
        any(LineString([tuple(c), o.position]).intersects(w) for w in walls)
        for i, o in enumerate(scene.objects)
        for c in centres[masks[i]]
    )
    assert report["by_wall"]["through"]["learned"]["pixels"] == through > 0
    assert report["by_wall"]["clear"]["geometric"]["pixels"] == report["by_kind"]["all"]["pixels"] - through
    overall = report["models"]["learned"]
    assert overall["mae"] == pytest.approx(report["by_kind"]["all"]["models"]["learned"]["mae"], abs=1e-12)
    assert report["by_kind"]["all"]["models"]["learned"]["mae_se"] > 0  # 4 objects resampled
    assert "top1_agreement" not in overall
    table = cli_perception.kind_table(report)
    assert all(f"| {k} |" in table for k in kinds) and "MAE learned - geometric" in table


def test_bootstrap_errors_vanish_for_identical_objects() -> None:
    """Copies of one object: every resample gives the same metrics, so the s.e. is 0; a single
    object has no s.e. at all."""
    rng = np.random.default_rng(0)
    t = rng.random((3, 5, 5))
    t[:] = t[0]
    p = np.clip(t + 0.1, 0, 1)
    masks = [np.ones_like(t, dtype=bool)]
    out = compare_by_kind({"a": [p], "b": [t]}, [t], masks, [["x", "x", "x"]], 10, baseline="b")
    a = out["x"]["models"]["a"]
    assert a["mae"] == pytest.approx(compare([p], [t], masks)["mae"]) and a["mae_se"] == pytest.approx(0.0)
    assert a["mae_minus_b"] == pytest.approx(a["mae"]) and out["x"]["models"]["b"]["mae"] == 0.0
    one = compare_by_kind({"a": [p[:1]]}, [t[:1]], [masks[0][:1]], [["x"]], 10)
    assert np.isnan(one["x"]["models"]["a"]["mae_se"])


def test_bad_scene_options_exit_2(tmp_path, capsys) -> None:
    base = ["perception", "evaluate", "--scenes", "1", "--out", str(tmp_path / "r.json")]
    assert _run([*base, "--rooms", "2"]) == 2
    assert "--rooms: only for --kind home" in capsys.readouterr().err
    assert _run([*base, "--kind", "home", "--rooms", "1-9"]) == 2
    assert "--rooms" in capsys.readouterr().err
    assert _run([*base, "--kind", "home", "--objects", "many"]) == 2
    assert "--objects" in capsys.readouterr().err
    assert not (tmp_path / "r.json").exists()


def test_home_datasets_record_the_heights_they_cover() -> None:
    data = build_dataset([SEED], 20, seed=0, spec=SceneSpec("home", (OBJECTS, OBJECTS), (ROOMS, ROOMS)))
    assert len(data) == OBJECTS and data.card["scenes"]["generator"].endswith("generate_home")
    scene = generate_home(SEED, OBJECTS, ROOMS)
    seen = data.card["trained_on"]
    assert seen["surface_heights"] == [min(t.height for t in scene.tables), max(t.height for t in scene.tables)]
    assert seen["obstacle_heights"][1] == 2.0  # the walls
    assert untrained_furniture(scene, seen) == ({}, {})


def test_learned_model_warns_once_about_furniture_it_was_not_trained_on(caplog) -> None:
    home = generate_home(SEED, OBJECTS, ROOMS)
    frame = GridFrame.for_scene(home, 0.2)
    model = LearnedFeasibility()
    with caplog.at_level(logging.WARNING, logger="s3o_compile.feasibility.learned"):
        model.heatmaps(home, frame)
        model.heatmaps(home, frame)  # the same kinds again: no second warning
    records = [r for r in caplog.records if r.name == "s3o_compile.feasibility.learned"]
    assert len(records) == 1
    text = records[0].getMessage()
    assert home.name in text and "generated restaurants" in text and "surfaces 0.75-1 m" in text
    assert "coffee 0.45 m" in text and "shelf " in text and "wall 2 m" in text
    assert "table " not in text and "counter" not in text  # 0.75 m and 0.9 m: within the range
    assert "as accurate as the geometric model away from walls" in text  # home furniture: measured
    assert "picks through wall obstacles" in text and "--feasibility learned (it runs learned-home" in text
    caplog.clear()
    restaurant = generate_restaurant(3)
    with caplog.at_level(logging.WARNING, logger="s3o_compile.feasibility.learned"):
        model.heatmaps(restaurant, GridFrame.for_scene(restaurant, 0.2))
    assert not [r for r in caplog.records if r.name == "s3o_compile.feasibility.learned"]
    assert untrained_furniture(restaurant, restaurant_range()) == ({}, {})
    low = restaurant.to_json()
    low["tables"][0]["height"] = 0.3  # below every measured surface
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="s3o_compile.feasibility.learned"):
        LearnedFeasibility().heatmaps(Scene.from_json(low), GridFrame.for_scene(restaurant, 0.2))
    (record,) = [r for r in caplog.records if r.name == "s3o_compile.feasibility.learned"]
    assert (
        f"{furniture_kind(low['tables'][0]['id'])} 0.3 m" in record.getMessage()
        and "not measured" in record.getMessage()
    )
    model = LearnedFeasibility()
    model.load()
    model.meta["trained_on"] = {"surface_heights": [0.4, 1.5], "obstacle_heights": [0.2, 2.0]}
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="s3o_compile.feasibility.learned"):
        model.heatmaps(home, frame)
    assert not [r for r in caplog.records if r.name == "s3o_compile.feasibility.learned"]
