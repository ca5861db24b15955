"""The `milp` backend and the open-path bounds behind it (`backends.relaxation`,
`backends.localsearch`): cross-checked against the brute-force oracle, the exhaustive
backend and clingo; bounds checked against the optimum they bound; timeouts are labelled,
tidy tasks refused."""

from __future__ import annotations

import dataclasses

import pytest

from s3o_compile import travel
from s3o_compile.backends import PlanStatus, get_backend, localsearch, relaxation
from s3o_compile.bench.synthetic import synthetic_task, synthetic_tidy_task
from s3o_compile.errors import InputError
from s3o_compile.task import plan_cost
from tests.helpers import brute_force, visit_order_costs


@pytest.mark.parametrize("n,seed", [(2, 0), (3, 1), (5, 2), (7, 3), (9, 4), (9, 5)])
def test_milp_is_optimal_and_agrees_with_brute_force(n, seed):
    task = synthetic_task(n, seed)
    plan = get_backend("milp").solve(task, 60)
    assert plan.status == PlanStatus.SOLVED_OPTIMAL
    assert plan.cost == plan_cost(task, plan.steps) == brute_force(task)


def test_milp_agrees_with_clingo_beyond_exhaustive():
    task = synthetic_task(14, 3)
    a, b = get_backend("milp").solve(task, 60), get_backend("clingo").solve(task, 60)
    assert a.status == b.status == PlanStatus.SOLVED_OPTIMAL
    assert a.cost == b.cost == plan_cost(task, a.steps)


def test_milp_top_n_are_the_cheapest_visit_orders():
    task = synthetic_task(6, 7)
    plans = get_backend("milp").plans(task, 5, 60)
    assert [p.cost for p in plans] == visit_order_costs(task)[:5]
    assert len({p.steps for p in plans}) == 5


def test_milp_routes_legs_when_the_triangle_inequality_fails():
    t = synthetic_task(4, 1, n_objects=3)
    matrix = [list(r) for r in t.travel]
    matrix[0][1] = matrix[0][2] + matrix[2][1] + 50  # start->loc01 is cheaper via loc02
    bad = dataclasses.replace(t, travel=tuple(map(tuple, matrix)))
    a, b = get_backend("milp").solve(bad, 60), get_backend("exhaustive").solve(bad, 60)
    assert a.status == PlanStatus.SOLVED_OPTIMAL and a.cost == b.cost == plan_cost(bad, a.steps)


def test_milp_timeout_gives_the_best_plan_known_not_labelled_optimal(monkeypatch):
    task = synthetic_task(12, 0)
    monkeypatch.setattr(relaxation, "exact_path", lambda *a, **k: (None, False, 0))  # as if out of time
    plan = get_backend("milp").solve(task, 60)
    assert plan.status == PlanStatus.TIMEOUT and not plan.ok
    assert plan.steps and plan.cost == plan_cost(task, plan.steps)


def test_milp_refuses_tidy_tasks_and_arguments():
    with pytest.raises(InputError, match="place goals or a capacity"):
        get_backend("milp").solve(synthetic_tidy_task(5, 0, 6, 2, 3), 10)
    with pytest.raises(InputError, match="unknown backend"):
        get_backend("milp:x")


@pytest.mark.parametrize("n,seed", [(8, 0), (9, 1), (9, 2)])  # brute force: (n-1)! orders
def test_relaxation_bounds_the_optimum_and_fixing_keeps_every_optimal_leg(n, seed):
    """The subtour relaxation's bound is below the optimum, and every leg of an optimal path
    passes the reduced-cost test at the optimum (so pruning above an upper bound is exact)."""
    task = synthetic_task(n, seed)
    dist, _ = travel.closure(task.travel)
    nodes = list(range(n))
    opt_path, proven, _ = relaxation.exact_path(dist, nodes, 0, 60)
    assert proven
    opt = relaxation.path_cost(dist, opt_path)
    picks = task.pickup_cost * len(task.placement)
    assert opt + picks == brute_force(task)
    lp = relaxation.subtour_lp(dist, nodes, 0)
    assert lp.bound <= opt
    legs = list(zip(opt_path, opt_path[1:])) + [(opt_path[-1], relaxation.END)]
    assert all(lp.forced[leg] <= opt + 1e-6 for leg in legs)
    heur = localsearch.heuristic_path(dist, nodes, 0, lp)
    assert sorted(heur) == nodes and heur[0] == 0 and relaxation.path_cost(dist, heur) >= opt


@pytest.mark.parametrize("n,seed", [(15, 0), (17, 1), (19, 2)])
def test_clingo_with_bounds_agrees_with_milp(n, seed):
    """From prune.MIN_TARGETS goal locations clingo forbids the legs the relaxation rules out
    above the local-search cost; it must still find the optimum the MILP proves."""
    from s3o_compile.backends import prune

    task = synthetic_task(n, seed)
    assert n - 1 >= prune.MIN_TARGETS
    a, b = get_backend("clingo").solve(task, 120), get_backend("milp").solve(task, 120)
    assert a.status == b.status == PlanStatus.SOLVED_OPTIMAL
    assert a.cost == b.cost == plan_cost(task, a.steps)
    assert a.stats["lower_bound"] <= a.cost <= a.stats["upper_bound"] and a.stats["pruned_legs"] > 0


def test_fd_on_goto_restricted_pddl_agrees_with_milp():
    """From prune.MIN_TARGETS goal locations FD gets goto limited to the legs the relaxation
    keeps (a static leg precondition); it must still prove the MILP's optimum."""
    task = synthetic_task(15, 0)
    a, b = get_backend("fd:seq-opt-lmcut").solve(task, 120), get_backend("milp").solve(task, 120)
    assert a.status == b.status == PlanStatus.SOLVED_OPTIMAL
    assert a.cost == b.cost == plan_cost(task, a.steps) and a.stats["pruned_legs"] > 0


def test_restrict_gotos_keeps_the_files_parseable_and_the_optimal_plan_valid(tmp_path):
    from s3o_compile.backends import task_files
    from s3o_compile.backends.up_backend import read_pddl, validate
    from s3o_compile.emit.pddl import restrict_gotos

    task = synthetic_task(5, 2)
    plan = get_backend("exhaustive").solve(task, 10)
    with task_files(task) as tf:
        legs = {(tf.names.loc(s.args[0]), tf.names.loc(s.args[1])) for s in plan.steps if s.action == "goto"}
        syms = [tf.names.loc(l) for l in task.locations]
        banned = [(a, b) for a in syms for b in syms if a != b and (a, b) not in legs][:6]
        dom, prob = restrict_gotos(tf.path("domain.pddl").read_text(), tf.path("problem.pddl").read_text(), banned)
        assert "(leg ?from ?to)" in dom and all(f"(leg {a} {b})" not in prob for a, b in banned)
        (tmp_path / "k1").mkdir()
        for name in ("names.json", "task.json", "domain.lp", "problem.lp"):
            (tmp_path / "k1" / name).write_text(tf.path(name).read_text())
        (tmp_path / "k1" / "domain.pddl").write_text(dom)
        (tmp_path / "k1" / "problem.pddl").write_text(prob)
    with task_files(tmp_path / "k1") as tf2:
        ok, cost, reason = validate(tf2.dir, plan.steps, read_pddl(tf2))
        assert ok and cost == plan.cost, reason
