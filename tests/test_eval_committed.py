"""The committed reproduction (examples/evaluation) matches a rerun of its jobs, and the CLI's
rerun/report paths work on it."""

from __future__ import annotations

from pathlib import Path

import pytest

from s3o_exec.cli import main
from s3o_exec.evaluation import runner
from s3o_exec.evaluation.store import read_rows

COMMITTED = Path(__file__).resolve().parent.parent / "examples" / "evaluation"
pytestmark = pytest.mark.skipif(not (COMMITTED / "results.csv").exists(), reason="no committed evaluation")


def test_committed_folder_is_consistent() -> None:
    ev, tasks = runner.load(COMMITTED)
    rows = read_rows(COMMITTED / "results.csv")
    by_job: dict[tuple[str, str], int] = {}
    for r in rows:
        by_job[(r["task"], r["method"])] = by_job.get((r["task"], r["method"]), 0) + 1
    assert set(by_job.values()) == {ev.settings.executions}
    assert ev.settings.iterations is not None  # reruns are exact only with --iterations
    tiers = {t.name: t.difficulty for t in tasks}
    assert all(tiers[r["task"]] == r["difficulty"] for r in rows)
    assert (COMMITTED / "report.md").exists() and (COMMITTED / "fig5.png").exists()


def test_one_committed_job_reruns_identically(capsys: pytest.CaptureFixture[str]) -> None:
    cheapest = sorted(
        k for k in {(r["task"], r["method"]) for r in read_rows(COMMITTED / "results.csv")} if k[1] == "v-grop"
    )
    if not cheapest:
        pytest.skip("no v-grop job in the committed results")
    task, method = cheapest[0]
    assert main(["eval", "--out", str(COMMITTED), "--jobs", f"{task}/{method}"]) == 0
    assert "1/1 rerun jobs match" in capsys.readouterr().out


@pytest.mark.slow
def test_five_committed_jobs_rerun_identically() -> None:
    keys = runner.choose_jobs(COMMITTED, 5, seed=0)
    results = runner.rerun(COMMITTED, keys)
    assert [r["match"] for r in results] == [True] * 5, [r for r in results if not r["match"]]


@pytest.mark.slow
@pytest.mark.parametrize("companion", ["kinematic", "closed-loop"])
def test_committed_companion_jobs_rerun_identically(companion: str) -> None:
    """The companions executed the main run's stored plans (`--plans-dir`); a rerun plans again."""
    keys = runner.choose_jobs(COMMITTED / companion, 2, seed=0)
    results = runner.rerun(COMMITTED / companion, keys)
    assert [r["match"] for r in results] == [True] * 2, [r for r in results if not r["match"]]


def test_rerun_and_bad_options_fail_cleanly(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["eval", "--out", str(tmp_path), "--rerun", "2"]) == 2
    assert "no config.json" in capsys.readouterr().err
    assert main(["eval", "--out", str(tmp_path), "--methods", "s3o-grop*,nope"]) == 2
    assert "--methods" in capsys.readouterr().err
    assert main(["eval", "--out", str(COMMITTED), "--jobs", "task000"]) == 2
