"""The committed solver-comparison suite (domains/bench): clingo and fd:seq-opt-lmcut prove the
same optimal cost as instances.json records, and every plan validates. A subset (collect
families up to 9 locations, the tidy and homes families up to 5) runs in `make test`; the
collect families up to 12 locations and the others up to 6 are marked slow."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend, task_files
from s3o_compile.backends.up_backend import read_pddl, validate
from s3o_compile.bench.suite import load_instance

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


COLLECT = ("synthetic", "restaurant")
SUBSET = [r for r in ROWS if r["family"] in COLLECT and r["locations"] <= 9][::3]
SUBSET += [r for r in ROWS if r["family"] not in COLLECT and r["locations"] <= 5 and r["proven_optimal"]][::2]


@pytest.mark.parametrize("row", SUBSET, ids=lambda r: r["instance"])
def test_suite_subset(row):
    _check(row)


@pytest.mark.slow
@pytest.mark.parametrize(
    "row", [r for r in ROWS if r["locations"] <= (12 if r["family"] in COLLECT else 6)], ids=lambda r: r["instance"]
)
def test_suite_up_to_12(row):
    _check(row)


def test_suite_files_are_ipc_layout():
    assert ROWS, "domains/bench/instances.json is missing"
    for fam in {r["family"] for r in ROWS}:
        assert (SUITE / fam / "domain.pddl").is_file() and (SUITE / fam / "domain.lp").is_file()
    for r in ROWS:
        for ext in (".pddl", ".lp", ".names.json", ".task.json"):
            assert (SUITE / f"{r['instance']}{ext}").is_file()
        assert r["best_known_cost"] <= r["upper_bound"]
        # unproven: the local-search bound, or a cheaper plan a comparison found (bench.bestknown)
        assert r["proven_optimal"] <= (r["best_known_by"] != "local-search")
        assert r["best_known_by"] != "local-search" or r["best_known_cost"] == r["upper_bound"]
    for fam in {r["family"] for r in ROWS}:
        rows = json.loads((SUITE / fam / "instances.json").read_text())["instances"]
        assert rows == [r for r in ROWS if r["family"] == fam]


def test_generate_is_deterministic_with_family_indexes(tmp_path):
    """`s3o bench generate` twice with one seed gives byte-identical suites; every family
    folder has its own instances.json (the family's rows of the top-level one), every row its
    seed, and a best known cost proven by FD and equal to the local-search bound here."""
    from s3o_compile.bench.suite import generate_suite

    for name in ("a", "b"):
        generate_suite(tmp_path / name, sizes=(3, 4), per_size=1, seed=7, families=("synthetic",), prove_s=20)
    files = sorted(p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(tmp_path / "b") for p in (tmp_path / "b").rglob("*") if p.is_file())
    assert all((tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes() for f in files)
    top = json.loads((tmp_path / "a" / "instances.json").read_text())
    fam = json.loads((tmp_path / "a" / "synthetic" / "instances.json").read_text())
    assert fam["instances"] == top["instances"] and len(top["instances"]) == 2
    seeds = [r["seed"] for r in top["instances"]]
    assert seeds == [7 * 100_003 + n * 101 for n in (3, 4)]
    for r in top["instances"]:
        assert r["proven_optimal"] and r["best_known_by"] == "fd:seq-opt-lmcut"
        assert r["best_known_cost"] == r["upper_bound"]
        assert (
            get_backend("clingo").solve(load_instance(tmp_path / "a", r["instance"]), 30).cost == r["best_known_cost"]
        )


@pytest.mark.parametrize(
    "row",
    [r for r in ROWS if r["family"] in COLLECT and r["proven_optimal"] and r["locations"] <= 12][::4],
    ids=lambda r: r["instance"],
)
def test_local_search_bound(row):  # collect families (the tidy bound: tests/test_bench_families.py)
    """The deterministic bound is a real plan's cost: at least the proven optimum, and the
    cost of clingo's optimal visit order by the same formula is exactly the optimum."""
    from s3o_compile.bench.bounds import local_search_order, order_cost

    task = load_instance(SUITE, row["instance"])
    order = local_search_order(task)
    assert sorted(order) == sorted({l for _, l in task.placement} - {task.start})
    assert order_cost(task, order) == row["upper_bound"] >= row["best_known_cost"]
    plan = get_backend("clingo").solve(task, 60)
    assert order_cost(task, list(plan.visit_order)) == plan.cost == row["best_known_cost"]


def _measured(backend: str) -> dict:
    import multiprocessing as mp

    from s3o_compile.bench.measure import run_one

    with mp.get_context("spawn").Pool(1, maxtasksperchild=1) as pool:  # a fresh process, as s3o bench run does
        return pool.apply(run_one, (SUITE, "synthetic/p07", backend, 60))


def test_measure_reports_the_solvers_own_memory():
    """FD's peak is that of its own processes (tens of MB; the Python worker that runs it is
    about as small since the fd backend imports no unified-planning, so the two are not
    ordered); clingo's (a forked child's) is its growth over what it inherited (a few MB here)."""
    fd, clingo = _measured("fd:seq-opt-lmcut"), _measured("clingo")
    assert fd["status"] == clingo["status"] == "solved-optimal" and fd["cost"] == clingo["cost"] == 2036
    assert fd["memory_source"] == "children" and fd["peak_process"] in ("downward", "python3", "python")
    assert 1 < fd["peak_memory_mb"] < 100 and fd["runner_peak_mb"] > 1
    assert fd["expanded"] > 0 and fd["cpu_time_s"] > 0
    assert clingo["memory_source"] == "forked-child" and clingo["peak_process"] == ""  # backends.forked
    assert 0 <= clingo["peak_memory_mb"] < clingo["runner_peak_mb"]
