"""Backends cross-checked: clingo and FD agree on optimal costs, every plan validates with
UP's validator, top-n plans are distinct and cheapest-first, timeouts are timeouts."""
from __future__ import annotations

import time

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, TIMEOUT, BackendUnavailable, SymbolicPlan, UnknownBackend, get_backend, task_files
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.backends.taskfiles import replay
from s3o_compile.backends.up_backend import read_pddl, validate

from tests.helpers import brute_force, visit_order_costs


def _check_valid(task, plans: list[SymbolicPlan]) -> None:
    with task_files(task) as tf:
        problem = read_pddl(tf)
        for p in plans:
            ok, cost, reason = validate(tf.dir, p.steps, problem)
            assert ok, reason
            assert cost == p.cost == replay(task, p.steps)


@pytest.mark.parametrize("n,seed", [(2, 0), (3, 1), (5, 2), (6, 3), (8, 4)])
def test_fd_and_clingo_agree_on_optimal_cost(n, seed):
    task = synthetic_task(n, seed)
    a = get_backend("clingo").solve(task, 30)
    b = get_backend("fd").solve(task, 30)
    assert a.status == b.status == SOLVED_OPTIMAL
    assert a.cost == b.cost == brute_force(task)
    _check_valid(task, [a, b])


@pytest.mark.parametrize("backend", ["clingo", "fd"])
def test_plans_distinct_valid_nondecreasing(backend):
    task = synthetic_task(6, 7)
    plans = get_backend(backend).plans(task, 6, 60)
    assert len(plans) == 6
    costs = [p.cost for p in plans]
    assert costs == sorted(costs) and costs[0] == brute_force(task)
    assert len({p.steps for p in plans}) == 6
    _check_valid(task, plans)
    assert costs == visit_order_costs(task)[:6]  # the n cheapest visit orders, computed independently


def test_top_n_agrees_between_backends():
    task = synthetic_task(5, 11)
    a = [p.cost for p in get_backend("clingo").plans(task, 4, 60)]
    b = [p.cost for p in get_backend("fd").plans(task, 4, 60)]
    assert a == b


@pytest.mark.parametrize("backend", ["clingo", "fd"])
def test_tiny_timeout_is_timeout(backend):
    task = synthetic_task(40, 1)
    t0 = time.perf_counter()
    plan = get_backend(backend).solve(task, 0.2)
    assert time.perf_counter() - t0 < 1.2 + 0.2
    assert plan.status == TIMEOUT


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
    assert SymbolicPlan.from_json(plan.to_json()).steps == plan.steps
