"""`s3o eval --plans-dir`: a companion run (another robot profile, the closed loop) executes the
plans a first run stored, and its rows equal those of a run that plans again."""

from __future__ import annotations

import dataclasses
import json

import pytest

from s3o_exec.evaluation.jobs import TIMING_COLUMNS, Job, Settings, run_job
from s3o_exec.evaluation.tasks import make_tasks

SETTINGS = Settings(seed=3, executions=2, iterations=1, n_plans=2, feasibility="geometric")


def _without_timing(rows):
    return [{k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows]


@pytest.fixture(scope="module")
def task():
    return make_tasks(1, seed=3, objects=(5, 5))[0]


def test_companion_runs_execute_the_stored_plan(task, tmp_path):
    store = str(tmp_path / "plans")
    first = run_job(Job(task, "s3o-grop", SETTINGS, store))
    files = sorted(p.name for p in (tmp_path / "plans").iterdir())
    assert files == [f"{task.name}_s3o-grop.json"]
    assert _without_timing(first) == _without_timing(
        run_job(Job(task, "s3o-grop", SETTINGS))
    )  # storing changes nothing
    for companion in (
        dataclasses.replace(SETTINGS, profile="kinematic"),
        dataclasses.replace(SETTINGS, closed_loop=True),
    ):
        reused = run_job(Job(task, "s3o-grop", companion, store))
        fresh = run_job(Job(task, "s3o-grop", companion))
        assert _without_timing(reused) == _without_timing(fresh)
        assert [r["planning_time_s"] for r in reused] == [r["planning_time_s"] for r in first]  # the stored plan's


def test_a_plan_stored_with_other_planning_settings_is_refused(task, tmp_path):
    store = str(tmp_path / "plans")
    run_job(Job(task, "s3o-grop", SETTINGS, store))
    path = tmp_path / "plans" / f"{task.name}_s3o-grop.json"
    doc = json.loads(path.read_text())
    doc["settings"]["n_plans"] = 7
    path.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="other settings"):
        run_job(Job(task, "s3o-grop", SETTINGS, store))


def test_a_plans_dir_that_is_a_file_is_one_line_and_exit_2(tmp_path, capsys):
    from s3o_exec.cli import main

    (tmp_path / "plans").write_text("not a folder")
    with pytest.raises(SystemExit) as exc:
        main(["eval", "--out", str(tmp_path / "ev"), "--plans-dir", str(tmp_path / "plans")])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--plans-dir" in err and "not a folder" in err
    assert not (tmp_path / "ev").exists()
