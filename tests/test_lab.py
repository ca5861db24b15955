"""The Downward Lab experiment (benchmarks/lab) end to end on a 4-instance suite: Lab builds,
runs (with its own limits), parses, fetches and reports, and its parsed coverage, cost and
proven optimality agree with `s3o bench run` on the same runs. Skipped without `lab`."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("lab")
pytest.importorskip("downward")

# noqa: E402 below: the imports follow the importorskip calls, which must run first
from benchmarks.lab.experiment import algorithm_name, build_experiment  # noqa: E402
from s3o_compile.bench.run import run_suite  # noqa: E402
from s3o_compile.bench.suite import generate_suite  # noqa: E402

BACKENDS = ("clingo", "fd:seq-opt-lmcut")


@pytest.fixture(scope="module")
def suite(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("suite")
    generate_suite(out, sizes=(3, 5), per_size=2, seed=3, families=("synthetic",), prove_s=20)
    return out


def test_lab_agrees_with_bench_run(suite, tmp_path):
    rows = run_suite(suite, BACKENDS, timeout=30, jobs=2, out=tmp_path / "bench")
    exp = build_experiment(suite, BACKENDS, tmp_path / "lab", time_limit=30, processes=2)
    for step in exp.steps:
        step()
    props = json.loads((tmp_path / "lab-eval" / "properties").read_text())
    assert len(props) == len(rows) == 4 * len(BACKENDS)
    lab = {(p["backend"], p["instance"]): p for p in props.values()}
    best = {
        r["instance"]: r["best_known_cost"] for r in json.loads((suite / "instances.json").read_text())["instances"]
    }
    for r in rows:
        p = lab[r["backend"], r["instance"]]
        assert p["coverage"] == int(r["status"] in ("solved-optimal", "solved")) == 1
        assert p["cost"] == r["cost"] == best[r["instance"]]
        assert p["proven_optimal"] == r["optimal"] == 1
        assert p["status"] == r["status"]
        assert p["cost_ratio"] == 1.0
        assert p["exit_code"] == 0 and p["lab_wall_clock_time"] > 0
        assert p["memory_source"] == r["memory_source"] == ("forked-child" if r["backend"] == "clingo" else "children")
        if r["backend"].startswith("fd:"):
            assert p["expansions"] == r["expanded"] > 0
    for fmt in ("html", "md"):
        text = (tmp_path / "lab-eval" / f"s3o-lab.{fmt}").read_text()
        assert all(algorithm_name(b) in text for b in BACKENDS) and "coverage" in text


def test_killed_run_counts_as_unsolved(suite, tmp_path):
    """A run Lab kills (here: a memory limit no Python process fits in) is parsed as not covered."""
    exp = build_experiment(
        suite, ["clingo"], tmp_path / "lab", time_limit=30, memory_limit=32, instances=["synthetic/p01"]
    )
    for step in exp.steps:
        step()
    (p,) = json.loads((tmp_path / "lab-eval" / "properties").read_text()).values()
    assert p["coverage"] == 0 and p["exit_code"] != 0 and p["error"].startswith("killed")
