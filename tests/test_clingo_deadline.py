"""clingo on homes and against the clock: the forked child (`backends.forked`) keeps what it
reported when it is killed, clingo's timeout covers grounding (a deadline passing while a tidy
task grounds comes back as a timeout, stopped while grounding), a timeout after a model returns
that model labelled timeout, and on committed home instances clingo's plan (through the child,
with and without the solve-time bounds) is the optimum that milp and FD prove, valid against
the PDDL with its cost recomputed. The deadlines pass when the tests say so (`tests.clocks`),
not when a fast or slow machine gets there."""

from __future__ import annotations

import json
import math
import os
import select
import time
from pathlib import Path

import pytest

from s3o_compile.backends import PlanStatus, forked, get_backend
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.backends.up_backend import read_pddl, validate
from s3o_compile.bench.measure import instance_folder
from s3o_compile.task import plan_cost
from tests.clocks import StallingClock, replace_clock

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"


def test_forked_keeps_the_events_sent_before_the_kill(monkeypatch):
    """The deadline passes once the child has written both events and before the parent has
    read either (the parent's first look at its clock waits for the child's word on a pipe of
    its own, then finds the deadline passed: issue 28, no race with the machine's speed), so
    both come from the pipe after the kill."""
    got: list[object] = []
    ready_r, ready_w = os.pipe()

    def work(emit):
        emit(("model", 1))
        emit(("model", 2))
        os.write(ready_w, b"!")
        time.sleep(3600)

    def clock() -> float:
        assert select.select([ready_r], [], [], 600)[0], "the child never wrote its events"
        return math.inf

    replace_clock(monkeypatch, forked, clock, "perf_counter")
    try:
        ending = forked.run(work, 0.0, got.append)
    finally:
        os.close(ready_r), os.close(ready_w)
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


def stall_at(monkeypatch, event: tuple) -> StallingClock:
    """The deadline of the next clingo call passes as soon as its child reports `event`: the
    parent's clock stalls then (`tests.clocks`), whatever the timeout and the machine's speed."""
    clock = replace_clock(monkeypatch, forked, StallingClock(stalled=False), "perf_counter")
    real_run = forked.run

    def run(work, deadline, on_event):
        def seen(e):
            on_event(e)
            if e[: len(event)] == event:
                clock.stall()

        return real_run(work, deadline, seen)

    monkeypatch.setattr(forked, "run", run)
    return clock


def test_clingo_timeout_covers_grounding(tmp_path, monkeypatch):
    """tidy-both/p19 (30 locations, 44 objects) grounds for about 7 CPU s (400 MB): a deadline
    that passes while clingo grounds kills its process there (the kill is all that can stop
    grounding), and the call comes back as a timeout (never unsolvable) naming the phase. The
    deadline passes when the child says it grounds (issue 28: at a real 0.5 s timeout a loaded
    machine could still be loading the files); `s3o solve --timeout 0.5` on this instance with
    the real clock: tests/test_backends_cli.py."""
    folder = instance_folder(SUITE, "tidy-both/p19", tmp_path)
    stall_at(monkeypatch, ("phase", "grounding"))
    plan = get_backend("clingo").solve(folder, 60)
    assert plan.status == PlanStatus.TIMEOUT and not plan.ok and not plan.steps
    assert plan.stats["stopped_while"] == "grounding" and plan.stats["models"] == 0
    assert plan.log == "clingo's process was stopped at the deadline while grounding"


def test_clingo_timeout_after_a_model_returns_it_labelled_not_optimal(tmp_path, monkeypatch):
    """homes/p17 (45 locations): the relaxation's lower bound (12454) is below the proven
    optimum (12459, instances.json), so no model can prove itself by meeting it. The deadline
    passes as soon as clingo's first model arrives, and the child freezes after sending it (so
    it cannot finish the proof first however fast it is): the call returns that model, a real
    plan of the task at least as dear as the optimum, labelled timeout."""
    instance = "homes/p17"
    (row,) = [r for r in json.loads((SUITE / "instances.json").read_text())["instances"] if r["instance"] == instance]
    assert row["proven_optimal"]
    folder = instance_folder(SUITE, instance, tmp_path)
    stall_at(monkeypatch, ("model",))
    stalled_run = forked.run

    def run(work, deadline, on_event):
        def frozen_after_a_model(emit):
            def send(e):
                emit(e)
                if e[0] == "model":
                    time.sleep(3600)  # in clingo's model callback: its search stops here

            work(send)

        return stalled_run(frozen_after_a_model, deadline, on_event)

    monkeypatch.setattr(forked, "run", run)
    plan = get_backend("clingo").solve(folder, 20)
    assert plan.status == PlanStatus.TIMEOUT and not plan.ok
    assert plan.stats["stopped_while"] == "solving" and plan.stats["models"] == 1
    assert plan.stats["lower_bound"] < row["best_known_cost"] <= plan.cost <= plan.stats["upper_bound"]
    assert plan.cost == plan_cost(load_task_dir(folder).task, plan.steps)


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
