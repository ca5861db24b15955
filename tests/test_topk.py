"""Top-k agreement: SymK's own top-k (`up:symk`), clingo's cost-level enumeration and the
Lawler partitioning around Fast Downward return the k best plans (distinct visit orders) at
the same costs, for k = 1, 5, 10, on small instances of the committed suite; every plan is
validated by unified-planning against the PDDL. Skipped only if up-symk is not installed."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend, task_files
from s3o_compile.bench.suite import load_instance

pytestmark = pytest.mark.skipif(importlib.util.find_spec("up_symk") is None, reason="up-symk is not installed")

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"
# 5 locations (24 visit orders) and 4 locations (6 visit orders: k = 10 exhausts them)
INSTANCES = {"synthetic/p04": 10, "restaurant/p02": 6}


@pytest.fixture(scope="module")
def fd_ten() -> dict:
    """FD-Lawler's 10 best per instance (the slowest of the three: one FD call per subspace)."""
    return {i: get_backend("fd:seq-opt-lmcut").plans(load_instance(SUITE, i), 10, 300) for i in INSTANCES}


@pytest.mark.parametrize("instance", sorted(INSTANCES))
@pytest.mark.parametrize("k", [1, 5, 10])
def test_k_best_agree_in_cost(fd_ten, instance, k):
    from s3o_compile.backends.up_backend import read_pddl, validate

    task = load_instance(SUITE, instance)
    got = {
        "clingo": get_backend("clingo").plans(task, k, 60),
        "up:symk": get_backend("up:symk").plans(task, k, 60),
        "fd-lawler": fd_ten[instance][:k] if k == 10 else get_backend("fd:seq-opt-lmcut").plans(task, k, 120),
    }
    costs = {b: [p.cost for p in ps] for b, ps in got.items()}
    assert len(costs["clingo"]) == min(k, INSTANCES[instance])
    assert costs["clingo"] == sorted(costs["clingo"])
    assert costs["up:symk"] == costs["clingo"] == costs["fd-lawler"], costs
    if k == 10:  # Lawler's first plans do not depend on k
        assert [p.cost for p in get_backend("fd:seq-opt-lmcut").plans(task, 1, 60)] == costs["clingo"][:1]
    with task_files(task) as tf:
        problem = read_pddl(tf)
        for b, ps in got.items():
            assert len({p.visit_order for p in ps}) == len(ps), f"{b} repeats a visit order"
            assert ps[0].status == SOLVED_OPTIMAL, b
            for p in ps:
                assert validate(tf.dir, p.steps, problem)[:2] == (True, p.cost), b


def test_symk_exhausts_a_tiny_task():
    """Two goal locations have exactly two visit orders: asking SymK for five returns two."""
    task = load_instance(SUITE, "synthetic/p01")
    got = get_backend("up:symk").plans(task, 5, 60)
    assert [p.cost for p in got] == [p.cost for p in get_backend("clingo").plans(task, 5, 60)]
    assert len(got) == 2 and got[0].cost == 745 < got[1].cost
