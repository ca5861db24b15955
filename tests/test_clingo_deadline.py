"""clingo on homes and against the clock: the forked child (`backends.forked`) keeps what it
reported when it is killed, clingo's timeout covers grounding (a tidy task whose grounding
alone takes seconds comes back at a 0.5 s timeout, stopped while grounding), and on committed home instances
clingo's plan (through the child, with and without the solve-time bounds) is the optimum
that milp and FD prove, valid against the PDDL with its cost recomputed."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from s3o_compile.backends import PlanStatus, forked, get_backend
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.backends.up_backend import read_pddl, validate
from s3o_compile.bench.measure import instance_folder
from s3o_compile.task import plan_cost

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"


def test_forked_keeps_the_events_sent_before_the_kill():
    got: list[object] = []

    def work(emit):
        emit(("model", 1))
        emit(("model", 2))
        time.sleep(3600)

    ending = forked.run(work, time.perf_counter() + 0.5, got.append)
    assert ending.how == "deadline" and got == [("model", 1), ("model", 2)]


def test_forked_reports_returns_exceptions_and_deaths():
    got: list[object] = []
    assert forked.run(lambda emit: emit("x"), float("inf"), got.append).how == "done" and got == ["x"]

    def fail(emit):
        raise ValueError("field: bad")

    ending = forked.run(fail, float("inf"), got.append)
    assert (ending.how, ending.error_type, ending.message) == ("raised", "ValueError", "field: bad")
    assert forked.run(lambda emit: os._exit(3), float("inf"), got.append).how == "died"
    event = ("level", [(1701, ["visit(a,1)"])], 2.5, {"models": 3, "solve_time_s": 0.01}, None, True)
    got.clear()
    assert forked.run(lambda emit: emit(event), float("inf"), got.append).how == "done" and got == [event]
    ending = forked.run(lambda emit: emit(object()), float("inf"), got.append)  # marshal: built-in values only
    assert (ending.how, ending.error_type) == ("raised", "ValueError")


def test_clingo_timeout_covers_grounding(tmp_path):
    """tidy-both/p19 (30 locations, 44 objects) grounds for about 7 CPU s (400 MB): the call must
    come back at its timeout as a timeout (never unsolvable), with the phase it stopped in."""
    folder = instance_folder(SUITE, "tidy-both/p19", tmp_path)
    plan = get_backend("clingo").solve(folder, 0.5)  # grounding alone takes about 7 CPU s
    assert plan.status == PlanStatus.TIMEOUT and not plan.ok
    assert plan.stats["stopped_while"] == "grounding"


@pytest.mark.parametrize(
    "instance", ["homes/p06", "homes/p11", pytest.param("homes/p15", marks=pytest.mark.slow)]
)  # 8 locations; 16 and 35 (with the bounds)
def test_clingo_on_homes_agrees_with_milp_and_fd(instance, tmp_path):
    folder = instance_folder(SUITE, instance, tmp_path)
    task = load_task_dir(folder).task
    plans = {b: get_backend(b).solve(folder, 120) for b in ("clingo", "milp", "fd:seq-opt-lmcut")}
    assert {p.status for p in plans.values()} == {PlanStatus.SOLVED_OPTIMAL}
    assert len({p.cost for p in plans.values()}) == 1
    clingo = plans["clingo"]
    assert ("lower_bound" in clingo.stats) == (instance != "homes/p06")
    ok, cost, reason = validate(folder, clingo.steps, read_pddl(load_task_dir(folder)))
    assert ok, reason
    assert cost == clingo.cost == plan_cost(task, clingo.steps)


@pytest.mark.slow
def test_clingo_proves_a_45_location_home_as_milp_does(tmp_path):
    """homes/p17: the relaxation leaves a gap (12454 vs 12459); the reduced-cost budget lets
    clingo's branch-and-bound close it (before: no proof in 60 s)."""
    folder = instance_folder(SUITE, "homes/p17", tmp_path)
    a, b = get_backend("clingo").solve(folder, 120), get_backend("milp").solve(folder, 120)
    assert a.status == b.status == PlanStatus.SOLVED_OPTIMAL
    assert a.cost == b.cost == plan_cost(load_task_dir(folder).task, a.steps)
    assert a.stats["lower_bound"] < a.cost
