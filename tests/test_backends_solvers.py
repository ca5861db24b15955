"""Backends cross-checked: clingo, FD and the exhaustive backend agree on optimal costs, every
plan validates with UP's validator, top-n plans are distinct and cheapest-first, timeouts are
timeouts, and a huge or infinite timeout means "no limit" (not an instant timeout)."""

from __future__ import annotations

import math

import pytest

from s3o_compile.backends import (
    BackendUnavailable,
    PlanStatus,
    SymbolicPlan,
    UnknownBackend,
    fd_backend,
    forked,
    get_backend,
    task_files,
)
from s3o_compile.backends.up_backend import read_pddl, validate
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.errors import InputError
from s3o_compile.task import plan_cost
from tests.clocks import StallingClock, replace_clock
from tests.helpers import brute_force, visit_order_costs

SOLVED_OPTIMAL, TIMEOUT = PlanStatus.SOLVED_OPTIMAL, PlanStatus.TIMEOUT
# A limit for tests about plans, not time: top-n with FD (one call per subspace) took 5 s of
# its 60 on a loaded machine; a solve returns when it is done, so a wide margin costs nothing.
PLENTY_S = 600.0


def _check_valid(task, plans: list[SymbolicPlan]) -> None:
    with task_files(task) as tf:
        problem = read_pddl(tf)
        for p in plans:
            ok, cost, reason = validate(tf.dir, p.steps, problem)
            assert ok, reason
            assert cost == p.cost == plan_cost(task, p.steps)


@pytest.mark.parametrize("n,seed", [(2, 0), (3, 1), (5, 2), (6, 3), (8, 4)])
def test_fd_clingo_and_exhaustive_agree_on_optimal_cost(n, seed):
    task = synthetic_task(n, seed)
    a = get_backend("clingo").solve(task, 30)
    b = get_backend("fd").solve(task, 30)
    c = get_backend("exhaustive").solve(task, 30)
    assert a.status == b.status == c.status == SOLVED_OPTIMAL
    assert a.cost == b.cost == c.cost == brute_force(task)
    _check_valid(task, [a, b, c])


@pytest.mark.parametrize("backend", ["clingo", "fd", "exhaustive"])
def test_plans_distinct_valid_nondecreasing(backend):
    task = synthetic_task(6, 7)
    plans = get_backend(backend).plans(task, 6, PLENTY_S)
    assert len(plans) == 6
    costs = [p.cost for p in plans]
    assert costs == sorted(costs) and costs[0] == brute_force(task)
    assert len({p.steps for p in plans}) == 6
    _check_valid(task, plans)
    assert costs == visit_order_costs(task)[:6]  # the n cheapest visit orders, computed independently


def test_top_n_agrees_between_backends():
    task = synthetic_task(5, 11)
    a = [p.cost for p in get_backend("clingo").plans(task, 4, PLENTY_S)]
    b = [p.cost for p in get_backend("fd").plans(task, 4, PLENTY_S)]
    c = [p.cost for p in get_backend("exhaustive").plans(task, 4, PLENTY_S)]
    assert a == b == c


# The clock each backend kills its solver's process by (issue 28: a deadline in a test passes
# because the test stalls that clock, not because the machine is slow or loaded).
KILL_CLOCKS = {"clingo": (forked, "perf_counter"), "fd": (fd_backend, "monotonic")}


@pytest.mark.parametrize("backend", ["clingo", "fd"])
def test_tiny_timeout_is_timeout(backend, monkeypatch):
    """The deadline passes at once (the clock the backend kills its solver's process by jumps a
    day per reading; the timeout itself is generous), so the solver is killed before it has a
    plan and the call returns the local-search path, the best plan known, labelled timeout. 60
    locations: the relaxation leaves a gap (lower bound 17591 at most, every path of the local
    search 17626 or more), so no plan here could have been labelled optimal."""
    task = synthetic_task(60, 1)
    module, name = KILL_CLOCKS[backend]
    clock = replace_clock(monkeypatch, module, StallingClock(), name)
    plan = get_backend(backend).solve(task, 30)
    assert clock.readings > 0  # the kill went by this clock, not by the 30 s
    assert plan.status == TIMEOUT and not plan.ok
    assert plan.steps and plan.cost == plan_cost(task, plan.steps) == plan.stats["upper_bound"]
    assert plan.stats["lower_bound"] < plan.cost


@pytest.mark.parametrize("timeout", [math.inf, 1e10, 1e308])
@pytest.mark.parametrize("backend", ["clingo", "fd"])
def test_huge_timeout_means_no_limit(backend, timeout):
    """Regression (issue 16): clingo's SolveHandle.wait(1e10 or inf) overflowed its duration and
    returned at once, so the solve was cancelled within 3 ms and reported as a timeout with a
    worse plan; FD's wait overflowed on 1e308. Both must prove the optimum (the exhaustive
    backend's cost, an independent enumeration of every visit order)."""
    task = synthetic_task(8, 4)
    plan = get_backend(backend).solve(task, timeout)
    assert plan.status == SOLVED_OPTIMAL and plan.cost == get_backend("exhaustive").solve(task, 60).cost


@pytest.mark.parametrize("backend", ["clingo", "fd", "exhaustive"])
@pytest.mark.parametrize("timeout", [0, -1.0, math.nan])
def test_non_positive_timeout_is_bad_input(backend, timeout):
    with pytest.raises(InputError, match="--timeout"):
        get_backend(backend).solve(synthetic_task(3, 0), timeout)


def test_satisficing_fd_is_not_optimal():
    plan = get_backend("fd:lama-first").solve(synthetic_task(6, 2), 30)
    assert plan.status == "solved" and plan.cost >= brute_force(synthetic_task(6, 2))


def test_unknown_backend_names_what_to_install():
    with pytest.raises(UnknownBackend, match="unknown backend"):
        get_backend("gurobi")
    with pytest.raises(BackendUnavailable, match="install"):
        get_backend("up:no-such-engine")


def test_plan_json_roundtrip():
    plan = get_backend("clingo").solve(synthetic_task(4, 0), 10)
    doc = plan.to_json()
    back = SymbolicPlan.from_json(doc)
    assert back.steps == plan.steps and back.status is PlanStatus.SOLVED_OPTIMAL and back.to_json() == doc
    assert doc["status"] == "solved-optimal" and type(doc["status"]) is str  # JSON keeps the plain strings
    assert doc["steps"][0] == {"action": "goto", "args": [doc["steps"][0]["args"][0], doc["steps"][0]["args"][1]]}


def test_exhaustive_refuses_large_tasks():
    assert get_backend("exhaustive").solve(synthetic_task(10, 0), 10).ok  # 9 goal locations: the limit
    with pytest.raises(InputError, match="exhaustive.*10 goal locations is too many"):
        get_backend("exhaustive").solve(synthetic_task(11, 0), 10)
