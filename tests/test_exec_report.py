"""The evaluation report's companions (closed-loop/ and kinematic/ beside an evaluation):
paired differences computed task by task, and the robot profile stated in the set-up."""

from __future__ import annotations

import csv
import io
import json
import shutil
from pathlib import Path

import pytest

from s3o_exec.evaluation.jobs import COLUMNS
from s3o_exec.evaluation.report import write_report
from s3o_exec.evaluation.store import read_rows
from s3o_exec.evaluation.tables import paired_difference

COMMITTED = Path(__file__).resolve().parent.parent / "examples" / "evaluation"
pytestmark = pytest.mark.skipif(not (COMMITTED / "results.csv").exists(), reason="no committed evaluation")


def _write(folder: Path, rows: list[dict[str, str]], settings: dict) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(COMMITTED / "tasks.json", folder / "tasks.json")
    cfg = json.loads((COMMITTED / "config.json").read_text())
    cfg["settings"].update(settings)
    (folder / "config.json").write_text(json.dumps(cfg))
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    (folder / "results.csv").write_text(buf.getvalue())


@pytest.mark.parametrize(
    ("folder", "profile", "mode"),
    [
        ("", "faithful", "open-loop"),
        ("kinematic", "kinematic", "open-loop"),
        ("closed-loop", "faithful", "closed-loop"),
    ],
)
def test_committed_folders_say_their_profile_and_mode(folder: str, profile: str, mode: str) -> None:
    rows = read_rows(COMMITTED / folder / "results.csv")
    assert {r["profile"] for r in rows} == {profile} and {r["mode"] for r in rows} == {mode}
    settings = json.loads((COMMITTED / folder / "config.json").read_text())["settings"]
    assert settings["profile"] == profile and settings["closed_loop"] == (mode == "closed-loop")


def test_companion_sections_pair_by_task(tmp_path: Path) -> None:
    rows = [r for r in read_rows(COMMITTED / "results.csv") if r["method"] in ("s3o-grop*", "v-grop*")]
    _write(tmp_path, rows, {"profile": "faithful"})
    # closed loop: s3o-grop* completes 0.1 more of every execution, v-grop* the same
    closed = [
        {
            **r,
            "mode": "closed-loop",
            "completion": str(float(r["completion"]) + (0.1 if r["method"] == "s3o-grop*" else 0.0)),
        }
        for r in rows
    ]
    _write(tmp_path / "closed-loop", closed, {"profile": "faithful", "closed_loop": True})
    _write(tmp_path / "kinematic", rows, {"profile": "kinematic"})
    assert paired_difference(closed, rows, "s3o-grop*", "s3o-grop*", "completion") == ["+0.100 ± 0.000 *"] * 3
    assert paired_difference(closed, rows, "v-grop*", "v-grop*", "completion") == ["+0.000 ± 0.000"] * 3
    text = write_report(tmp_path).read_text()
    assert "robot profile `faithful`, open loop" in text
    assert "## Closed loop" in text and "## The same tasks under the kinematic profile" in text
    assert "| S3O-GROP* | +0.100 ± 0.000 * | +0.100 ± 0.000 * | +0.100 ± 0.000 * |" in text
    assert "time + γ·gotos" not in text  # the faithful profile already charges a start-up per goto


def test_a_kinematic_run_refuses_the_faithful_folder(capsys: pytest.CaptureFixture[str]) -> None:
    from s3o_exec.cli import main

    before = (COMMITTED / "runs.jsonl").read_bytes()
    assert main(["eval", "--out", str(COMMITTED), "--profile", "kinematic", "--no-progress", "--max-jobs", "0"]) == 2
    assert "profile" in capsys.readouterr().err  # the stored settings say faithful: no silent mixing
    assert (COMMITTED / "runs.jsonl").read_bytes() == before


def test_closed_loop_job_rows_are_deterministic() -> None:
    from s3o_exec.closed_loop import SECONDS_PER_GENERATION
    from s3o_exec.evaluation.jobs import Job, Settings, run_job
    from s3o_exec.evaluation.tasks import make_tasks

    task = make_tasks(1, seed=3, objects=(5, 5))[0]
    s = Settings(
        seed=3, executions=2, iterations=1, n_plans=1, feasibility="geometric", closed_loop=True, replan_budget_s=0.25
    )
    rows = run_job(Job(task, "s3o-grop*", s))
    again = run_job(Job(task, "s3o-grop*", s))
    strip = [{k: v for k, v in r.items() if k not in ("planning_time_s", "compile_time_s")} for r in rows]
    assert strip == [{k: v for k, v in r.items() if k not in ("planning_time_s", "compile_time_s")} for r in again]
    for r in rows:
        assert r["mode"] == "closed-loop" and r["profile"] == "faithful"
        assert float(r["exec_planning_s"]) == pytest.approx(int(r["regrounds"]) * 5 * SECONDS_PER_GENERATION)
    open_rows = run_job(Job(task, "s3o-grop*", Settings(**{**s.to_json(), "closed_loop": False})))
    assert {r["mode"] for r in open_rows} == {"open-loop"} and {r["regrounds"] for r in open_rows} == {"0"}
