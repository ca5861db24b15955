"""Top-k agreement: SymK's own top-k (`up:symk`), clingo's cost-level enumeration and the
Lawler partitioning around Fast Downward return the k best plans (distinct plans of our plan
space, `backends.plan_identity`) at the same costs, for k = 1, 5, 10, on small instances of
the committed suite, collect and tidy; tidy lists are also checked against a brute-force
enumeration of the plan space. Every plan is validated by unified-planning against the PDDL.
Skipped only if up-symk is not installed (`make test` installs it)."""

from __future__ import annotations

import importlib.util
import itertools
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend, task_files
from s3o_compile.backends.plan_identity import plan_count, plan_key
from s3o_compile.bench.suite import load_instance
from s3o_compile.task import Task, plan_cost

pytestmark = pytest.mark.skipif(importlib.util.find_spec("up_symk") is None, reason="up-symk is not installed")

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"
# synthetic/p04: 5 locations (24 visit orders); restaurant/p02: 4 locations (6 visit orders:
# k = 10 exhausts them); tidy-place/p05: place goals (600 plans; SymK's third plan once cost
# 2202 here, clingo's 2019); tidy-capacity/p03: a bin of 3 for 4 collects (126 plans; clingo
# once listed plans that unload an empty bin, which SymK cannot see)
INSTANCES = ("synthetic/p04", "restaurant/p02", "tidy-place/p05", "tidy-capacity/p03")
# The limit of every solve here: these tests are about plans, not time. SymK used 21-28 s of
# the 60 s it had on a machine at load 10 (issue 28); a solve returns when it is done, so a wide
# margin costs nothing.
PLENTY_S = 600.0


def tidy_plan_costs(task: Task) -> list[int]:
    """Every plan of a tidy task's space by brute force (event orders x unload sets, replayed
    by plan_cost, one per plan_key), cheapest first."""
    assert not task.collect_only
    evs = list(task.events)
    best: dict[object, int] = {}
    gaps = range(len(evs)) if task.drop_off is not None else range(0)
    for order in itertools.permutations(evs):
        for r in range(len(gaps) + 1):
            for unloads in itertools.combinations(gaps, r):
                steps = task.event_steps(order, set(unloads))
                try:
                    cost = plan_cost(task, steps)
                except ValueError:  # over the bin's capacity
                    continue
                key = plan_key(task, steps)
                if key is not None and cost < best.get(key, cost + 1):
                    best[key] = cost
    return sorted(best.values())


@pytest.fixture(scope="module")
def fd_ten() -> dict:
    """FD-Lawler's 10 best per instance (the slowest of the three: one FD call per subspace)."""
    return {i: get_backend("fd:seq-opt-lmcut").plans(load_instance(SUITE, i), 10, PLENTY_S) for i in INSTANCES}


@pytest.mark.parametrize("instance", INSTANCES)
@pytest.mark.parametrize("k", [1, pytest.param(5, marks=pytest.mark.slow), 10])  # 5: between the ends, make test-slow
def test_k_best_agree_in_cost(fd_ten, instance, k):
    from s3o_compile.backends.up_backend import read_pddl, validate

    task = load_instance(SUITE, instance)
    got = {
        "clingo": get_backend("clingo").plans(task, k, PLENTY_S),
        "up:symk": get_backend("up:symk").plans(task, k, PLENTY_S),
        "fd-lawler": fd_ten[instance][:k] if k == 10 else get_backend("fd:seq-opt-lmcut").plans(task, k, PLENTY_S),
    }
    costs = {b: [p.cost for p in ps] for b, ps in got.items()}
    assert len(costs["clingo"]) == plan_count(task, k)
    assert costs["clingo"] == sorted(costs["clingo"])
    assert costs["up:symk"] == costs["clingo"], costs
    # Lawler's partitioning is by visit order: a tidy task gets its one best plan
    assert costs["fd-lawler"] == (costs["clingo"] if task.collect_only else costs["clingo"][:1]), costs
    if not task.collect_only:
        assert costs["clingo"] == tidy_plan_costs(task)[:k]
    if k == 10:  # Lawler's first plans do not depend on k
        assert [p.cost for p in get_backend("fd:seq-opt-lmcut").plans(task, 1, PLENTY_S)] == costs["clingo"][:1]
    with task_files(task) as tf:
        problem = read_pddl(tf)
        for b, ps in got.items():
            keys = [plan_key(task, p.steps) for p in ps]
            assert None not in keys and len(set(keys)) == len(ps), f"{b} repeats a plan or leaves the plan space"
            assert ps[0].status == SOLVED_OPTIMAL, b
            for p in ps:
                assert validate(tf.dir, p.steps, problem)[:2] == (True, p.cost), b


def test_symk_exhausts_a_tiny_task():
    """Two goal locations have exactly two visit orders: asking SymK for five returns two."""
    task = load_instance(SUITE, "synthetic/p01")
    got = get_backend("up:symk").plans(task, 5, PLENTY_S)
    assert [p.cost for p in got] == [p.cost for p in get_backend("clingo").plans(task, 5, PLENTY_S)]
    assert len(got) == 2 and got[0].cost == 745 < got[1].cost


def test_symk_exhausts_a_tiny_tidy_task():
    """tidy-capacity/p01 has four plans: SymK asked for ten returns those four, at clingo's
    and the brute force's costs (plan_count stops the stream: SymK itself never runs out)."""
    task = load_instance(SUITE, "tidy-capacity/p01")
    got = [p.cost for p in get_backend("up:symk").plans(task, 10, PLENTY_S)]
    assert got == [p.cost for p in get_backend("clingo").plans(task, 10, PLENTY_S)] == tidy_plan_costs(task)
    assert len(got) == plan_count(task, 10) == 4


@pytest.mark.parametrize("instance", ["tidy-place/p03", "tidy-capacity/p03", "tidy-both/p01", "tidy-both/p03"])
def test_tidy_plan_space_is_counted(instance):
    """plan_count's DP = the brute force = clingo's exhaustive enumeration, plan for plan."""
    task = load_instance(SUITE, instance)
    every = get_backend("clingo").plans(task, 10_000, PLENTY_S)
    assert len({plan_key(task, p.steps) for p in every}) == len(every) == plan_count(task, 10_000)
    assert [p.cost for p in every] == tidy_plan_costs(task)
