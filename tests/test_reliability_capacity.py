"""A bin capacity at or above the number of collect goals is no limit (issue 26 item 3): the
PDDL's fill-level chain stops at the number of collect goals, so `robot.capacity` 1,000,000 no
longer writes 1,000,001 level objects (202 MB, Fast Downward timing out); the optimal cost is
the one of a capacity exactly that number, for clingo and Fast Downward alike."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.emit import emit_task

ROOT = Path(__file__).resolve().parent.parent
PARTITION = ROOT / "domains" / "bus-tables" / "k1"  # 7 collect goals, capacity 3, drop-off


def levels(folder: Path) -> int:
    return (folder / "problem.pddl").read_text().count(" - level")


def solvers() -> list[str]:
    return [b for b in ("clingo", "fd:seq-opt-lmcut") if get_backend(b).available()]


@pytest.mark.parametrize("capacity", [3, 7, 8, 1_000_000])
def test_levels_stop_at_the_number_of_collect_goals(tmp_path: Path, capacity: int) -> None:
    task = dataclasses.replace(load_task_dir(PARTITION).task, capacity=capacity)
    n = len(task.collected)
    assert n == 7
    emit_task(task, tmp_path)
    assert levels(tmp_path) == min(capacity, n) + 1
    assert (tmp_path / "problem.pddl").stat().st_size < 20_000


def test_a_huge_capacity_costs_what_an_exact_one_costs(tmp_path: Path) -> None:
    task = load_task_dir(PARTITION).task
    costs = {}
    for capacity in (len(task.collected), 1_000_000):
        folder = tmp_path / str(capacity)
        folder.mkdir()
        emit_task(dataclasses.replace(task, capacity=capacity), folder)
        for b in solvers():
            plan = get_backend(b).solve(folder, 120)
            assert plan.status == SOLVED_OPTIMAL, (b, capacity, plan.log)
            costs[b, capacity] = plan.cost
    assert solvers() and len(set(costs.values())) == 1, costs
    committed = {b: get_backend(b).solve(PARTITION, 120).cost for b in solvers()}
    assert all(c <= committed[b] for (b, _), c in costs.items())  # capacity 3 can only cost more
