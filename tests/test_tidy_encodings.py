"""Tasks with place goals, a capacity, a drop-off (and without): the PDDL and ASP files are exact.

On seeded random tasks, clingo on `domain.lp problem.lp` alone, Fast Downward's optimal
`seq-opt-lmcut` on the PDDL, and an independent uniform-cost search over the action
semantics (`tests/tidy_reference.py`) find the same optimal cost; clingo's event sequence,
expanded into steps, and FD's plan both replay to that cost under the reference's rules.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.emit import asp, pddl
from s3o_compile.emit.names import NameMap
from s3o_compile.task import Task
from tests.tidy_reference import optimal_plan, replay

FD_DRIVER = (
    Path(importlib.util.find_spec("up_fast_downward").submodule_search_locations[0]) / "downward" / "fast-downward.py"
)


def random_tidy_task(seed: int) -> Task:
    """2-4 locations, 1-5 objects, some to place, capacity none or 1-3 with a drop-off."""
    rng = np.random.default_rng(seed)
    n_locs, n_objs = int(rng.integers(2, 5)), int(rng.integers(1, 6))
    n_place = int(rng.integers(0, n_objs + 1))
    capacity = [None, 1, 2, 3][int(rng.integers(4))]
    pts = rng.uniform(0, 10, size=(n_locs + 1, 2))
    d = np.hypot(pts[:, None, 0] - pts[None, :, 0], pts[:, None, 1] - pts[None, :, 1])
    travel = tuple(tuple(int(round(10 * (x / 0.4 + 20))) for x in row) for row in d)
    locs = ("start",) + tuple(f"l{i + 1}" for i in range(n_locs))
    objs = [f"obj-{i}" for i in range(n_objs)]
    placement = tuple((o, locs[1 + int(rng.integers(n_locs))]) for o in objs)
    places = tuple((o, locs[1 + int(rng.integers(n_locs))]) for o in objs[:n_place])
    drop = locs[1 + int(rng.integers(n_locs))] if capacity else None
    return Task(
        domain_name="s3o-tidy-test",
        scene_name="tidy-test",
        scene_sha256="0" * 64,
        rank=1,
        locations=locs,
        placement=placement,
        travel=travel,
        pickup_cost=50,
        representatives=tuple((float(x), float(y)) for x, y in pts),
        places=places,
        capacity=capacity,
        drop_off=drop,
    )


def solve_clingo(task: Task, folder: Path) -> tuple[int, list[tuple[str, ...]]]:
    names = NameMap.for_task(task)
    (folder / "domain.lp").write_text(asp.domain_lp(task))
    (folder / "problem.lp").write_text(asp.problem_lp(task, names))
    out = subprocess.run(
        [sys.executable, "-m", "clingo", "domain.lp", "problem.lp", "-t", "1"],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=120,
    ).stdout
    assert "OPTIMUM FOUND" in out, out
    answer = out.split("Answer:")[-1].splitlines()[1]
    cost = sum(int(c) for c in re.findall(r"Optimization: ([\d ]+)", out)[-1].split())
    if task.collect_only:  # the visit-order encoding: the objects of each location in turn
        ids = names.reverse()
        visits = sorted((int(n), ids[l]) for l, n in re.findall(r"visit\((\w+),(\d+)\)", answer))
        seq = [e for _, l in visits for e in task.events if e.entry == l]
        return cost, [(s.action, *s.args) for s in task.event_steps(seq, set())]
    by_term = {asp.event_term(e, names): e for e in task.events}
    order = sorted((int(n), t) for t, n in re.findall(r"order\(((?:[cd]\([a-z0-9_]+\))|s),(\d+)\)", answer))
    seq = [by_term[t] for _, t in order[1:]]
    position = {t: i for i, (_, t) in enumerate(order[1:])}
    unload_before = {
        position[b] for _, b in re.findall(r"unload\(((?:[cd]\([a-z0-9_]+\))|s),([cd]\([a-z0-9_]+\))\)", answer)
    }
    return cost, [(s.action, *s.args) for s in task.event_steps(seq, unload_before)]


def solve_fd(task: Task, folder: Path) -> tuple[int, list[tuple[str, ...]]]:
    names = NameMap.for_task(task)
    (folder / "domain.pddl").write_text(pddl.domain_pddl(task, names))
    (folder / "problem.pddl").write_text(pddl.problem_pddl(task, names))
    run = subprocess.run(
        [sys.executable, str(FD_DRIVER), "--alias", "seq-opt-lmcut", "domain.pddl", "problem.pddl"],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout[-2000:]
    ids = names.reverse()
    steps = []
    for line in (folder / "sas_plan").read_text().splitlines():
        if line.startswith(";"):
            continue
        act, *args = line.strip("()").split()
        steps.append((act, *(ids[a] for a in args if not a.startswith("lvl"))))
    cost = int(re.search(r"Plan cost: (\d+)", run.stdout).group(1))
    return cost, steps


@pytest.mark.parametrize("seed", [*range(12), *(pytest.param(s, marks=pytest.mark.slow) for s in range(12, 60))])
def test_clingo_fd_and_reference_agree(seed: int, tmp_path: Path) -> None:
    task = random_tidy_task(seed)
    ref = optimal_plan(task)
    assert ref is not None
    assert replay(task, list(ref.steps)) == ref.cost
    (tmp_path / "asp").mkdir()
    (tmp_path / "fd").mkdir()
    clingo_cost, clingo_steps = solve_clingo(task, tmp_path / "asp")
    fd_cost, fd_steps = solve_fd(task, tmp_path / "fd")
    assert clingo_cost == fd_cost == ref.cost
    assert replay(task, clingo_steps) == ref.cost
    assert replay(task, fd_steps) == ref.cost


@pytest.mark.parametrize("seed", range(6))
def test_capacity_forces_unloads(seed: int, tmp_path: Path) -> None:
    """n collect goals in a bin of capacity c: the optimal plan unloads >= ceil(n/c) - 1 times."""
    task = random_tidy_task(100 + seed)
    n = len(task.placement)
    task = dataclasses.replace(task, places=(), capacity=max(1, n // 2), drop_off=task.locations[1])
    clingo_cost, steps = solve_clingo(task, tmp_path)
    unloads = sum(1 for s in steps if s[0] == "unload")
    assert unloads >= math.ceil(n / task.capacity) - 1
    assert clingo_cost == optimal_plan(task).cost == replay(task, steps)


def test_one_location_serves_a_pick_and_its_place(tmp_path: Path) -> None:
    """The apple moved along its own table: pick and place from one location, no goto between."""
    task = random_tidy_task(7)
    loc = task.locations[1]
    task = dataclasses.replace(
        task, placement=(("apple", loc),), places=(("apple", loc),), capacity=None, drop_off=None
    )
    cost, steps = solve_clingo(task, tmp_path)
    assert steps == [("goto", "start", loc), ("pick", "apple", loc), ("place", "apple", loc)]
    assert cost == task.cost("start", loc) + 2 * task.pickup_cost


@pytest.mark.parametrize("seed", range(6))
def test_backends_solve_and_validate_tidy_folders(seed: int, tmp_path: Path) -> None:
    """Through the backends: clingo, Fast Downward and unified-planning's validator on the
    files emit_task writes for a tidy task; the costs are the reference optimum."""
    from s3o_compile.backends import PlanStatus, get_backend
    from s3o_compile.backends.up_backend import validate
    from s3o_compile.emit import emit_task
    from s3o_compile.task import plan_cost

    task = random_tidy_task(seed)
    assert Task.from_json(task.to_json()) == task
    emit_task(task, tmp_path)
    best = optimal_plan(task).cost
    for name in ("clingo", "fd:seq-opt-lmcut"):
        plan = get_backend(name).solve(tmp_path, timeout_s=60)
        assert plan.status == PlanStatus.SOLVED_OPTIMAL, (name, plan.log)
        assert plan.cost == best == plan_cost(task, plan.steps)
        valid, cost, why = validate(tmp_path, plan.steps)
        assert valid and cost == best, why
    levels = get_backend("clingo").plans(tmp_path, 3, timeout_s=60)
    costs = [p.cost for p in levels]
    assert costs == sorted(costs) and costs[0] == best
    assert len({p.steps for p in levels}) == len(levels)
