"""Solver timeouts in the TAMP loop's symbolic stage (issue 14): the best plan so far is
grounded and labelled, a partition without one is skipped, and budget mode splits the time."""

from __future__ import annotations

import dataclasses

import pytest

from s3o_compile.backends import PlanStatus, get_backend
from s3o_compile.errors import SolverError
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace import optimise
from s3o_ground import tamp
from s3o_ground.context import GroundingContext
from tests.clocks import FrozenClock, replace_clock


class Scripted:
    """A backend that answers each partition (by rank) with `status`, keeping the exhaustive
    plan's steps only where `keep` says so, and records the timeouts it was given."""

    def __init__(self, outcome: dict[int, tuple[PlanStatus, bool]]) -> None:
        self.outcome, self.timeouts, self.real = outcome, [], get_backend("exhaustive")

    def plans(self, task, n, timeout_s):
        self.timeouts.append(timeout_s)
        rank = task.rank
        plan = self.real.plans(task, 1, 60.0)[0]
        status, keep = self.outcome[rank]
        return [dataclasses.replace(plan, status=status, steps=plan.steps if keep else ())]


@pytest.fixture(scope="module")
def ctx() -> GroundingContext:
    return GroundingContext.from_spaces(optimise(generate_restaurant(0, 5), feasibility="geometric"))


def _with(monkeypatch, backend: Scripted) -> None:
    monkeypatch.setattr(tamp, "get_backend", lambda name: backend)


def test_timeouts_give_best_so_far_or_skip(ctx, monkeypatch) -> None:
    ranks = [s.rank for s in ctx.spaces]
    assert len(ranks) >= 3
    outcome = {r: (PlanStatus.SOLVED_OPTIMAL, True) for r in ranks}
    outcome[ranks[0]] = (PlanStatus.TIMEOUT, True)  # best plan so far
    outcome[ranks[1]] = (PlanStatus.TIMEOUT, False)  # nothing found in time
    _with(monkeypatch, Scripted(outcome))
    unproven: list[int] = []
    seqs = tamp.task_sequences(ctx, "scripted", 1, 5.0, unproven=unproven)
    assert len(seqs[ranks[0]]) == 1 and seqs[ranks[1]] == [] and len(seqs[ranks[2]]) == 1
    assert unproven == [ranks[0]]
    plan, _ = tamp.plan_tamp(ctx, "s3o-grop*", backend="scripted", n_plans=1, iterations=2, workers=1)
    assert plan.statistics["symbolic_timeouts"] == [f"k{ranks[0]}"]


def test_only_timeouts_without_plans_is_a_solver_failure(ctx, monkeypatch) -> None:
    _with(monkeypatch, Scripted({s.rank: (PlanStatus.TIMEOUT, False) for s in ctx.spaces}))
    with pytest.raises(SolverError, match="timeout"):
        tamp.task_sequences(ctx, "scripted", 1, 5.0)


def test_an_error_still_stops_the_run(ctx, monkeypatch) -> None:
    outcome = {s.rank: (PlanStatus.SOLVED_OPTIMAL, True) for s in ctx.spaces}
    outcome[ctx.spaces[-1].rank] = (PlanStatus.ERROR, False)
    _with(monkeypatch, Scripted(outcome))
    with pytest.raises(SolverError, match="error"):
        tamp.task_sequences(ctx, "scripted", 1, 5.0)


def test_budget_mode_splits_the_time_left(ctx, monkeypatch) -> None:
    """The clock is frozen (`tests.clocks`: no time passes between the deadline and the shares,
    however slow the machine), so the shares are exact: 100 s are left at every call."""
    backend = Scripted({s.rank: (PlanStatus.SOLVED_OPTIMAL, True) for s in ctx.spaces})
    _with(monkeypatch, backend)
    clock = replace_clock(monkeypatch, tamp, FrozenClock(), "monotonic")
    tamp.task_sequences(ctx, "scripted", 1, 1000.0, deadline=clock() + 100.0)
    n = len(ctx.spaces)
    assert n >= 3 and clock.readings > 1  # task_sequences read this clock
    first, *rest = backend.timeouts
    assert first == tamp.SYMBOLIC_SHARE * 100.0 == 50.0  # no plan yet: the whole share (half of the time left)
    # then the share split over the partitions left
    assert rest == [pytest.approx(tamp.SYMBOLIC_SHARE * 100.0 / (n - i)) for i in range(1, n)]
    backend.timeouts.clear()
    tamp.task_sequences(ctx, "scripted", 1, 7.0)  # iterations mode: the given timeout, every call
    assert backend.timeouts == [7.0] * n
