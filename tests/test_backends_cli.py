"""`s3o solve` and `s3o bench` through their argparse front ends (exit codes, files)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from s3o_compile.backends import forked
from s3o_compile.backends.sas_plan import read_sas_plan
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.bench.measure import instance_folder
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.cli import bench as cli_bench
from s3o_compile.cli import solve as cli_solve
from s3o_compile.cli.common import Parser, run_command
from s3o_compile.emit import emit_task
from s3o_compile.task import plan_cost
from tests.clocks import StallingClock, replace_clock

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"
P19 = "tidy-both/p19"  # 30 locations, 44 objects: its optimum unproven


def run(argv: list[str]) -> int:
    parser = Parser(prog="s3o")
    sub = parser.add_subparsers()
    cli_solve.register(sub)
    cli_bench.register(sub)
    args = parser.parse_args(argv)
    return run_command(args.handler, args)


@pytest.fixture()
def scene_dir(tmp_path):
    for k in (1, 2):
        (tmp_path / f"k{k}").mkdir()
        emit_task(synthetic_task(5, k), tmp_path / f"k{k}")
    return tmp_path


def test_solve_scene_folder_writes_sas_plans(scene_dir, tmp_path, capsys, monkeypatch):
    out = tmp_path / "plans"
    assert run(["solve", str(scene_dir), "--validate", "--out", str(out)]) == 0
    assert "k2 plan 1: solved-optimal" in capsys.readouterr().out
    for k in ("k1", "k2"):
        tf = load_task_dir(scene_dir / k)
        text = (out / f"{k}.sas_plan").read_text()
        steps = read_sas_plan(text, tf.names)
        assert text.splitlines()[-1] == f"; cost = {plan_cost(tf.task, steps)} (general cost)"


@pytest.mark.parametrize("backend", ["clingo", "fd", "exhaustive"])
def test_solve_never_writes_into_the_input_folder(scene_dir, tmp_path_factory, monkeypatch, backend):
    """Without --out the plan goes to the current folder, as Fast Downward's driver does."""
    before = sorted(p.relative_to(scene_dir) for p in scene_dir.rglob("*"))
    cwd = tmp_path_factory.mktemp("cwd")
    monkeypatch.chdir(cwd)
    assert run(["solve", str(scene_dir / "k1"), "--backend", backend]) == 0
    assert sorted(p.relative_to(scene_dir) for p in scene_dir.rglob("*")) == before
    assert (cwd / "sas_plan").is_file()


def test_solve_n_plans_with_fd(scene_dir, tmp_path):
    out = tmp_path / "plan"
    assert run(["solve", str(scene_dir / "k1"), "--backend", "fd", "--n", "2", "--out", str(out)]) == 0
    assert (tmp_path / "plan.1").is_file() and (tmp_path / "plan.2").is_file()


def test_solve_errors(scene_dir, tmp_path, capsys):
    assert run(["solve", str(tmp_path / "nope")]) == 2
    assert run(["solve", str(scene_dir), "--backend", "cplex"]) == 2
    assert run(["solve", str(scene_dir), "--backend", "up:no-such-engine"]) == 4
    assert "install" in capsys.readouterr().err


def test_solve_timeout_exit_4(tmp_path, capsys, monkeypatch):
    """A timeout is exit 4, one `timeout` line per plan and the best plan known written. The
    deadline passes because the test stalls the clock clingo's process is killed by (issue 28:
    clingo proved the 40-location task this test had within 0.2 s on an idle machine), on 60
    locations whose relaxation leaves a gap, so nothing could be proven before the kill."""
    task = synthetic_task(60, 1)
    part, out = tmp_path / "k1", tmp_path / "plan"
    part.mkdir()
    emit_task(task, part)
    clock = replace_clock(monkeypatch, forked, StallingClock(), "perf_counter")
    assert run(["solve", str(part), "--timeout", "30", "--out", str(out)]) == 4
    assert clock.readings > 0
    std = capsys.readouterr()
    line = re.fullmatch(r"k1 plan 1: timeout cost (\d+) time [0-9.]+s backend clingo\n", std.out)
    assert line and std.err == "error: clingo: a solve timed out or failed (see the lines above)\n"
    tf = load_task_dir(part)
    assert plan_cost(tf.task, read_sas_plan(out.read_text(), tf.names)) == int(line[1])


def test_solve_timeout_on_a_task_no_solver_finishes(tmp_path, capsys):
    """The real clock: tidy-both/p19 (30 locations, 44 objects) grounds for about 7 CPU s, and
    no solver has proven its optimum (instances.json: best known by the local search), so 0.5 s
    runs out on any machine, idle or loaded: exit 4, a `timeout` line, no plan file."""
    (row,) = [r for r in json.loads((SUITE / "instances.json").read_text())["instances"] if r["instance"] == P19]
    assert not row["proven_optimal"]
    part, plans = tmp_path / "p19", tmp_path / "plans"
    part.mkdir(), plans.mkdir()
    instance_folder(SUITE, P19, part)
    assert run(["solve", str(part), "--timeout", "0.5", "--out", str(plans / "plan")]) == 4
    assert re.fullmatch(r"p19 plan 1: timeout cost - time [0-9.]+s backend clingo\n", capsys.readouterr().out)
    assert list(plans.iterdir()) == []


def test_bench_generate_is_byte_identical_and_runs(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for d in (a, b):
        assert run(["bench", "generate", "--out", str(d), "--sizes", "3,4", "--per-size", "1", "--prove", "60"]) == 0
    for f in sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file()):
        assert (a / f).read_bytes() == (b / f).read_bytes(), f
    meta = json.loads((a / "instances.json").read_text())
    assert [r["proven_optimal"] for r in meta["instances"]] == [True, True]
    assert run(["bench", "run", str(a), "--backends", "clingo", "--timeout", "10"]) == 0
    rows = (a / "results.csv").read_text().splitlines()
    assert len(rows) == 3 and (a / "report.md").is_file() and (a / "time.png").is_file()


def test_relative_partition_folder_works_for_every_backend(tmp_path, monkeypatch):
    """FD runs in its own temporary working directory: relative paths must still resolve."""
    from s3o_compile.backends import get_backend

    monkeypatch.chdir(Path(__file__).resolve().parents[1])
    costs = {name: get_backend(name).solve("domains/two-cups/k1", 30).cost for name in ("clingo", "fd:seq-opt-lmcut")}
    assert costs["clingo"] == costs["fd:seq-opt-lmcut"] and costs["clingo"] is not None


def test_any_installed_up_engine_solves_the_compiled_pddl(capfd):
    """`up:<engine>` goes through UP's OneshotPlanner (here the installed fast-downward
    engine) on the same PDDL; its plan validates and matches clingo's optimal cost."""
    from s3o_compile.backends import get_backend
    from s3o_compile.backends.up_backend import read_pddl, validate

    folder = Path(__file__).resolve().parents[1] / "domains" / "two-cups" / "k1"
    up = get_backend("up:fast-downward").solve(folder, 60)
    assert up.ok and up.cost == get_backend("clingo").solve(folder, 60).cost
    tf = load_task_dir(folder)
    ok, cost, reason = validate(tf.dir, up.steps, read_pddl(tf))
    assert ok and cost == up.cost, reason
    assert capfd.readouterr().err == ""  # UP's warnings go to the log, not the terminal
