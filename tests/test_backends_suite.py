"""The committed solver-comparison suite (domains/bench): clingo and fd:seq-opt-lmcut prove the
same optimal cost as instances.json records, and every plan validates. A subset (up to 9
locations) runs in `make test`; the whole suite up to 12 locations is marked slow."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend, task_files
from s3o_compile.bench.suite import load_instance
from s3o_compile.backends.up_backend import read_pddl, validate

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"
ROWS = json.loads((SUITE / "instances.json").read_text())["instances"] if (SUITE / "instances.json").is_file() else []


def _check(row: dict) -> None:
    task = load_instance(SUITE, row["instance"])
    plans = [get_backend(b).solve(task, 60) for b in ("clingo", "fd:seq-opt-lmcut")]
    assert [p.status for p in plans] == [SOLVED_OPTIMAL, SOLVED_OPTIMAL]
    assert plans[0].cost == plans[1].cost == row["best_known_cost"]
    with task_files(task) as tf:
        problem = read_pddl(tf)
        for p in plans:
            assert validate(tf.dir, p.steps, problem)[:2] == (True, p.cost)


@pytest.mark.parametrize("row", [r for r in ROWS if r["locations"] <= 9][::3], ids=lambda r: r["instance"])
def test_suite_subset(row):
    _check(row)


@pytest.mark.slow
@pytest.mark.parametrize("row", [r for r in ROWS if r["locations"] <= 12], ids=lambda r: r["instance"])
def test_suite_up_to_12(row):
    _check(row)


def test_suite_files_are_ipc_layout():
    assert ROWS, "domains/bench/instances.json is missing"
    for fam in {r["family"] for r in ROWS}:
        assert (SUITE / fam / "domain.pddl").is_file() and (SUITE / fam / "domain.lp").is_file()
    for r in ROWS:
        for ext in (".pddl", ".lp", ".names.json", ".task.json"):
            assert (SUITE / f"{r['instance']}{ext}").is_file()
