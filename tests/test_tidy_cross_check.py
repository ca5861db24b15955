"""Compiled tidy scenes, every partition: clingo = Fast Downward seq-opt = the independent
reference search (tests/tidy_reference.py) on the optimal cost, every plan replayed by
plan_cost and (committed examples) validated by unified-planning; a capacity of c with n
collect goals makes the optimum unload at least ceil(n / c) - 1 times."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from s3o_compile.backends import PlanStatus, get_backend
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.compiler import compile_scene
from s3o_compile.errors import InfeasibleError
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.scene.tidy_goals import add_tidy_goals
from s3o_compile.task import plan_cost
from tests.tidy_reference import optimal_plan

ROOT = Path(__file__).resolve().parents[1]


def _cross_check(folder: Path, validate_up: bool = False) -> int:
    """Check every kN of a compiled folder; returns how many partitions were checked."""
    checked = 0
    for part in sorted(p for p in folder.iterdir() if p.is_dir() and p.name.startswith("k")):
        task = load_task_dir(part).task
        assert not task.collect_only
        ref = optimal_plan(task)
        assert ref is not None
        for name in ("clingo", "fd:seq-opt-lmcut"):
            plan = get_backend(name).solve(part, timeout_s=120)
            assert plan.status == PlanStatus.SOLVED_OPTIMAL, (part, name, plan.log)
            assert plan.cost == ref.cost == plan_cost(task, plan.steps), (part, name)
            collects = len(task.collected)
            cap = task.capacity
            if cap is not None and collects > cap:
                assert sum(s.action == "unload" for s in plan.steps) >= math.ceil(collects / cap) - 1
            if validate_up:
                from s3o_compile.backends.up_backend import validate

                valid, cost, why = validate(part, plan.steps)
                assert valid and cost == ref.cost, why
        checked += 1
    return checked


@pytest.mark.parametrize("scene", ["tidy-home", "bus-tables"])
def test_committed_tidy_examples_agree_on_every_partition(scene: str) -> None:
    assert _cross_check(ROOT / "domains" / scene, validate_up=True) >= 4


def _generated(seed: int) -> tuple[int, int | None, object]:
    plain = generate_restaurant(seed, (5, 6))
    n_place, capacity = 1 + seed % 2, (None, 2, 3)[seed % 3]
    return n_place, capacity, add_tidy_goals(plain, seed, n_place, capacity)


@pytest.mark.parametrize("seed", [*range(3), *(pytest.param(s, marks=pytest.mark.slow) for s in range(3, 20))])
def test_generated_tidy_scenes_agree_on_every_partition(seed: int, tmp_path: Path) -> None:
    _, _, scene = _generated(seed)
    try:
        folder = compile_scene(scene, tmp_path, k=2 if seed < 3 else None, feasibility="geometric")
    except InfeasibleError:  # a drawn drop-off or target no pose reaches: nothing to cross-check
        pytest.skip("infeasible by draw")
    assert _cross_check(folder) >= 1


@pytest.mark.parametrize("scene", ["tidy-home", "bus-tables"])
def test_ai_planning_parser_reads_every_tidy_partition(scene: str) -> None:
    """The committed tidy PDDL is read by the AI-Planning `pddl` parser too (its cost functions
    need `:numeric-fluents` there, added in memory only, as in tests/test_emit_parsers.py)."""
    parser = pytest.importorskip("pddl.parser.domain")
    from pddl.parser.problem import ProblemParser

    for part in sorted((ROOT / "domains" / scene).glob("k*")):
        text = (part / "domain.pddl").read_text()
        domain = parser.DomainParser()(text.replace(":action-costs)", ":action-costs :numeric-fluents)"))
        ProblemParser()((part / "problem.pddl").read_text())
        task = load_task_dir(part).task
        want = {"goto", "pickup"} | ({"pick", "place"} if task.places else set())
        want |= {"unload"} if task.capacity is not None else set()
        assert {a.name for a in domain.actions} == want
