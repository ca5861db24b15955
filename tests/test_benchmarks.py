"""The one benchmark harness: every registered benchmark builds its command line (shared
options and its own), and the cheapest real run writes its table and JSON (no timing asserts:
the figures are the benchmarks' business)."""

from __future__ import annotations

import json

import pytest

from benchmarks import harness
from benchmarks.__main__ import main
from s3o_compile.scene import dump_json


@pytest.mark.parametrize("name", harness.available())
def test_every_benchmark_has_the_shared_options(name, capsys):
    module = harness.load(name)
    assert callable(module.run)
    text = harness.parser(name, module).format_help()
    assert "--out" in text and "--quick" in text
    args = harness.parse(name, module, ["--quick"])
    assert args.out == harness.RESULTS / "quick" / f"{name}.json"
    for key, value in getattr(module, "QUICK", {}).items():
        assert getattr(args, key) == value


def test_explicit_options_win_over_quick():
    module = harness.load("maps")
    args = harness.parse("maps", module, ["--quick", "--queries", "7"])
    assert args.queries == 7 and args.seeds == module.QUICK["seeds"] and args.repeats == 1


def test_unknown_benchmark_is_refused(capsys):
    assert main(["no-such-benchmark"]) == 2
    assert "available:" in capsys.readouterr().err


def test_span():
    assert harness.span("3") == [3] and harness.span("0-2,5") == [0, 1, 2, 5] and harness.span("") == []


def test_a_solver_benchmark_runs_through_the_suite_runner(tmp_path, capsys):
    out = tmp_path / "solvers.json"
    argv = ["solvers", "--quick", "--instances", "synthetic/p01", "--backends", "clingo", "--out", str(out)]
    assert main(argv) == 0
    doc = json.loads(out.read_text())
    assert out.read_text() == dump_json(doc)  # sorted keys, the project's writer
    assert set(doc["machine"]) == {"cpus", "load_1min", "platform", "python"}
    (row,) = doc["rows"]
    best = next(
        r
        for r in json.loads((harness.ROOT / "domains/bench/instances.json").read_text())["instances"]
        if r["instance"] == "synthetic/p01"
    )
    assert row["backend"] == "clingo" and row["status"] == "solved-optimal"
    assert row["cost"] == best["best_known_cost"] and row["gap_pct"] == 0.0
    assert "| synthetic/p01 | 3 | clingo |" in capsys.readouterr().out
