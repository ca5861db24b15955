"""`s3o eval --kind home` (issue 14, item 6): home tasks, their JSON, the kind-dependent
defaults, and (slow) one home job end to end through the command."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

from s3o_compile.scene.home import generate_home
from s3o_exec.evaluation import runner
from s3o_exec.evaluation.tasks import Task, make_tasks, scene_seed


def test_home_tasks_are_generated_homes() -> None:
    tasks = make_tasks(1, seed=4, objects=(12, 14), kind="home")
    for t in tasks:
        assert t.kind == "home" and 12 <= t.n_objects <= 14
        scene = t.scene()
        assert scene.to_json() == generate_home(scene_seed(4, t.index), (12, 14), name=t.name).to_json()
        assert any(o.height >= 2.0 for o in scene.obstacles if o.mapped)  # walls: a home, not a restaurant
        assert Task.from_json(json.loads(json.dumps(t.to_json()))) == t
        assert t.to_json()["kind"] == "home"


def test_restaurant_json_and_config_unchanged() -> None:
    """Evaluations written before homes existed (no `kind` key) read and resume as restaurants."""
    t = make_tasks(1, seed=3, objects=(5, 5))[0]
    assert "kind" not in t.to_json() and t.kind == "restaurant"
    assert "kind" not in runner.Experiment(1, (5, 5), ("s3o-grop*",)).config()
    assert runner.Experiment(1, (10, 10), ("s3o-grop*",), kind="home").config()["kind"] == "home"


def test_kind_defaults() -> None:
    from s3o_exec.cli import build_parser
    from s3o_exec.cli_eval import EVAL_PLANS, HOME_BACKEND, HOME_PLANS, apply_defaults

    parser = build_parser()
    home = parser.parse_args(["eval", "--kind", "home"])
    apply_defaults(home)
    assert (home.objects, home.backend, home.plans) == ((10, 60), HOME_BACKEND, HOME_PLANS)
    default = parser.parse_args(["eval"])
    apply_defaults(default)
    assert (default.objects, default.backend, default.plans) == ((5, 7), "exhaustive", EVAL_PLANS)
    mine = parser.parse_args(["eval", "--kind", "home", "--objects", "20", "--backend", "clingo", "--plans", "3"])
    apply_defaults(mine)
    assert (mine.objects, mine.backend, mine.plans) == ((20, 20), "clingo", 3)


@pytest.mark.slow
def test_eval_home_end_to_end(tmp_path: Path) -> None:
    out = tmp_path / "ev"
    argv = [sys.executable, "-m", "s3o_exec.cli", "eval", "--kind", "home", "--objects", "12", "--tasks", "1"]
    argv += ["--methods", "s3o-grop*", "--executions", "1", "--iterations", "1", "--workers", "1"]
    argv += ["--out", str(out), "--no-progress"]
    proc = subprocess.run(argv, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert len(rows) == 1 and rows[0]["status"] == "ok" and rows[0]["backend"] == "fd:lama-first"
    assert int(rows[0]["n_objects"]) == 12 and 0 < float(rows[0]["completion"]) <= 1
    assert json.loads((out / "config.json").read_text())["kind"] == "home"
    assert "generated homes" in (out / "report.md").read_text()
