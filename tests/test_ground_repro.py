"""Reproducibility, CMA-ES hygiene, the plan file and the CLIs (s3o-ground, s3o run)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.compiler import compile_scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_ground.cli import main
from s3o_ground.cmaes import maximise
from s3o_ground.plan import GroundedPlan


@pytest.fixture(scope="module")
def compiled(tmp_path_factory) -> Path:
    return compile_scene(generate_restaurant(4, 5), tmp_path_factory.mktemp("domains"))


def test_cmaes_is_seeded_and_leaves_the_global_rng_alone():
    def f(xs):
        return -((xs - 0.3) ** 2).sum(axis=1)

    np.random.seed(123)
    before = np.random.get_state()[1].copy()
    a = maximise(f, np.zeros(4), 0.5, -np.ones(4), np.ones(4), 10, 20, seed=7, record=True)
    b = maximise(f, np.zeros(4), 0.5, -np.ones(4), np.ones(4), 10, 20, seed=7)
    assert (np.random.get_state()[1] == before).all()
    assert a.best_value == b.best_value and (a.best_x == b.best_x).all()
    assert a.evaluations == 200 and len(a.history) == 20
    assert (a.history[0][0] == 0).all()  # the initial mean is the first sample
    assert a.best_value > -1e-2


def test_byte_identical_plan_across_runs_and_worker_counts(compiled: Path, tmp_path: Path):
    outs = []
    for i, workers in enumerate((1, 2, 1)):
        out = tmp_path / f"plan{i}.json"
        code = main(
            [
                str(compiled),
                "--method",
                "s3o-grop*",
                "--backend",
                "exhaustive",
                "--plans",
                "3",
                "--iterations",
                "4",
                "--seed",
                "11",
                "--workers",
                str(workers),
                "--out",
                str(out),
            ]
        )
        assert code == 0
        outs.append(out.read_bytes())
    assert outs[0] == outs[1] == outs[2]
    doc = json.loads(outs[0])
    assert "timing" not in doc and doc["statistics"]["iterations"] == 4
    assert doc["statistics"]["samples"] == 4 * 3 * 200
    plan = GroundedPlan.from_json(doc)
    assert plan.dumps().encode() == outs[0]
    other = tmp_path / "other.json"
    main(
        [
            str(compiled),
            "--method",
            "s3o-grop*",
            "--backend",
            "exhaustive",
            "--plans",
            "3",
            "--iterations",
            "4",
            "--seed",
            "12",
            "--workers",
            "1",
            "--out",
            str(other),
        ]
    )
    assert other.read_bytes() != outs[0]


def test_plan_file_contents(compiled: Path, tmp_path: Path):
    out, fig = tmp_path / "plan.json", tmp_path / "samples.png"
    assert (
        main(
            [
                str(compiled),
                "--method",
                "s3o-grop*",
                "--backend",
                "exhaustive",
                "--budget",
                "1",
                "--workers",
                "1",
                "--out",
                str(out),
                "--trace-samples",
                str(fig),
            ]
        )
        == 0
    )
    doc = json.loads(out.read_text())
    assert doc["format"] == "s3o-plan/1" and doc["timing"]["total_s"] > 0
    scene = json.loads((compiled / "scene.json").read_text())
    picked = [s["object"] for s in doc["steps"] if s["action"] == "pickup"]
    assert sorted(picked) == sorted(scene["goal"]["collect"])
    fea = [s["feasibility"] for s in doc["steps"] if s["action"] == "pickup"]
    assert doc["expected_collected"] == pytest.approx(sum(fea), abs=1e-5)
    gotos = [s for s in doc["steps"] if s["action"] == "goto"]
    assert gotos[0]["from"] == "start" and all(len(g["pose"]) == 3 for g in gotos)
    assert fig.stat().st_size > 1000


def test_cli_errors(compiled: Path, tmp_path: Path, capsys):
    out = tmp_path / "p.json"
    assert main([str(tmp_path / "nope"), "--method", "s3o-grop*", "--out", str(out)]) == 2
    assert "manifest.json" in capsys.readouterr().err
    assert (
        main([str(compiled), "--method", "v-grop*", "--backend", "exhaustive", "--iterations", "1", "--out", str(out)])
        == 2
    )
    assert "--state-space voronoi" in capsys.readouterr().err
    assert main([str(compiled), "--method", "s3o-grop*", "--iterations", "0", "--out", str(out)]) == 2
    assert main([str(compiled), "--method", "magic", "--out", str(out)]) == 2  # usage errors are a return value too
    assert not out.exists()


def test_s3o_run_end_to_end(tmp_path: Path, capsys):
    from s3o_exec.cli import main as s3o

    scene = tmp_path / "scene.json"
    scene.write_text(generate_restaurant(2, 5).dumps())
    code = s3o(
        [
            "run",
            str(scene),
            "--method",
            "v-grop*",
            "--backend",
            "exhaustive",
            "--plans",
            "2",
            "--iterations",
            "1",
            "--workers",
            "1",
            "--out",
            str(tmp_path / "run"),
        ]
    )
    assert code == 0
    line = capsys.readouterr().out.strip()
    assert "v-grop*: completion" in line and "planning" in line
    run = tmp_path / "run"
    assert sorted(p.name for p in (run / "domains").iterdir()) == ["restaurant-0002"]
    assert (run / "domains" / "restaurant-0002" / "manifest.json").is_file()
    result = json.loads((run / "result.json").read_text())
    assert result["format"] == "s3o-result/1" and (run / "trace.png").is_file()
    plan = json.loads((run / "plan.json").read_text())
    assert plan["state_space"] == "voronoi"
