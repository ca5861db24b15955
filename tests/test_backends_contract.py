"""One shape per idea in the solve stage: the plan-step type and its two JSON forms, the one
plan-cost function, the status enum, Fast Downward's named exit codes (12 is not a proof of
unsolvability), the strict step reader of the grounding stage."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import pytest

from s3o_compile.backends import (
    PlanStatus,
    SymbolicPlan,
    get_backend,
    returncodes,
    task_files,
)
from s3o_compile.backends.fd_backend import FastDownwardBackend, driver
from s3o_compile.backends.returncodes import FDExitCode
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.errors import ExitCode, InputError
from s3o_compile.task import Step, plan_cost
from s3o_ground.sequence import from_steps


def test_step_text_and_json_round_trip():
    for step in (Step("goto", ("start", "l1")), Step("pickup", ("cup-1", "l1")), Step("goto", ("l_2", "A-b"))):
        assert Step.parse(str(step)) == step
        assert Step.from_json(step.to_json()) == step
    assert str(Step("pickup", ("cup-1", "l1"))) == "pickup(cup-1, l1)"
    assert Step("goto", ("start", "l1")).to_json() == {"action": "goto", "args": ["start", "l1"]}


@pytest.mark.parametrize(
    "text",
    [
        "goto(start,l1)",
        "goto start l1",
        "(goto start l1)",
        "goto(start, l1) ",
        "fly(a, b)",
        "goto(a)",
        "pickup(a, b, c)",
        "GOTO(a, b)",
        "",
        None,
        ["goto", "a", "b"],
        {"action": "goto", "args": ["a", "b"]},
    ],
)
def test_step_parser_accepts_one_shape_only(text):
    with pytest.raises(ValueError, match="not a plan step"):
        Step.parse(text)


@pytest.mark.parametrize(
    "doc",
    [
        {"action": "goto", "args": ["a"]},
        {"name": "goto", "args": ["a", "b"]},
        {"action": "goto", "args": ["a", "b"], "x": 1},
        {"action": "goto", "args": "ab"},
        ["goto", "a", "b"],
        "goto(a, b)",
    ],
)
def test_step_json_reader_is_strict(doc):
    with pytest.raises(ValueError, match="not a plan step"):
        Step.from_json(doc)


def test_symbolic_plan_rejects_tuples_and_unknown_statuses():
    with pytest.raises(TypeError):
        SymbolicPlan(PlanStatus.SOLVED, (("goto", "start", "l1"),))  # type: ignore[arg-type]  # the wrong type under test
    with pytest.raises(ValueError):
        SymbolicPlan("nearly-solved")  # type: ignore[arg-type]  # the wrong type under test
    assert SymbolicPlan("solved").status is PlanStatus.SOLVED


def test_plan_cost_is_the_replay_of_the_steps():
    task = synthetic_task(4, 3)
    plan = get_backend("exhaustive").solve(task, 10)
    by_hand = sum(task.cost(s.args[0], s.args[1]) for s in plan.steps if s.action == "goto")
    by_hand += task.pickup_cost * sum(s.action == "pickup" for s in plan.steps)
    assert plan_cost(task, plan.steps) == by_hand == plan.cost
    with pytest.raises(ValueError, match="goal not reached"):
        plan_cost(task, plan.steps[:-1])
    with pytest.raises(ValueError, match="not applicable"):
        plan_cost(task, (Step("goto", ("l1", "start")),) + plan.steps)


def test_grounding_reads_steps_strictly():
    steps = (Step("goto", ("start", "l1")), Step("pickup", ("cup-1", "l1")))
    seq = from_steps(steps, "start", 7)
    assert seq.steps == steps and [v.location for v in seq.visits] == ["l1"] and seq.picked == ("cup-1",)
    with pytest.raises(TypeError):
        from_steps(["goto(start, l1)"], "start")  # type: ignore[list-item]  # the wrong type under test
    with pytest.raises(InputError, match="away from the robot"):
        from_steps((Step("goto", ("l2", "l1")),), "start")


def test_status_exit_codes():
    assert PlanStatus.SOLVED.exit_code == PlanStatus.SOLVED_OPTIMAL.exit_code == ExitCode.OK
    assert PlanStatus.UNSOLVABLE.exit_code == ExitCode.NO_PLAN
    for s in (
        PlanStatus.INCOMPLETE,
        PlanStatus.TIMEOUT,
        PlanStatus.ERROR,
        PlanStatus.OUT_OF_MEMORY,
        PlanStatus.NO_PLAN_WITHIN_BOUND,
    ):
        assert s.exit_code == ExitCode.SOLVER_FAILURE and not s.ok


def test_fd_exit_codes_are_the_drivers_own():
    """Every name and number of the shipped driver's returncodes.py, read from the file."""
    path = driver()
    assert path is not None
    shipped = {}
    for line in (path.parent / "driver" / "returncodes.py").read_text().splitlines():
        name, eq, value = line.partition(" = ")
        if eq and name.isupper() and value.strip().isdigit():
            shipped[name] = int(value)
    assert shipped == {c.name: c.value for c in FDExitCode}


@pytest.mark.parametrize(
    "code,want",
    [
        (FDExitCode.TRANSLATE_UNSOLVABLE, PlanStatus.UNSOLVABLE),
        (FDExitCode.SEARCH_UNSOLVABLE, PlanStatus.UNSOLVABLE),
        (FDExitCode.SEARCH_UNSOLVED_INCOMPLETE, PlanStatus.INCOMPLETE),
        (FDExitCode.SEARCH_UNSOLVABLE_WITHIN_BOUND, PlanStatus.NO_PLAN_WITHIN_BOUND),
        (FDExitCode.SEARCH_OUT_OF_TIME, PlanStatus.TIMEOUT),
        (FDExitCode.TRANSLATE_OUT_OF_TIME, PlanStatus.TIMEOUT),
        (FDExitCode.SEARCH_OUT_OF_MEMORY, PlanStatus.OUT_OF_MEMORY),
        (FDExitCode.SEARCH_CRITICAL_ERROR, PlanStatus.ERROR),
        (FDExitCode.TRANSLATE_CRITICAL_ERROR, PlanStatus.ERROR),
        (99, PlanStatus.ERROR),
        (-9, PlanStatus.ERROR),
    ],
)
def test_fd_exit_code_without_plan(code, want):
    assert returncodes.status(int(code), plan_found=False, optimal_config=True, killed=False) is want


def test_fd_code_12_is_never_unsolvable():
    for optimal in (True, False):
        got = returncodes.status(12, plan_found=False, optimal_config=optimal, killed=False)
        assert got is PlanStatus.INCOMPLETE and got.exit_code != ExitCode.NO_PLAN


def test_fd_plan_statuses():
    st = returncodes.status
    assert st(0, True, True, False) is PlanStatus.SOLVED_OPTIMAL
    assert st(0, True, False, False) is PlanStatus.SOLVED  # satisficing: a plan, not a proof
    assert st(2, True, True, False) is PlanStatus.SOLVED  # plan found, then out of time
    assert st(None, True, True, True) is PlanStatus.TIMEOUT  # killed at our deadline with an incumbent
    assert st(None, False, True, True) is PlanStatus.TIMEOUT


def test_fd_incomplete_search_that_gives_up_is_not_unsolvable():
    """Real runs: enforced hill-climbing is incomplete; with a cost bound no plan meets it gives
    up with exit 12 (SEARCH_UNSOLVED_INCOMPLETE), and the backend says `unsolved-incomplete`
    (exit code 4), not "no plan exists"; complete A* with the same bound proves exactly that
    much (13, no-plan-within-bound) and the unbounded task is solved."""
    task = synthetic_task(3, 0)
    ehc = FastDownwardBackend("ehc(ff(), bound=1)").solve(task, 60)
    assert ehc.stats["exit_code"] == 12 and ehc.status is PlanStatus.INCOMPLETE, ehc.log
    assert ehc.status.exit_code == ExitCode.SOLVER_FAILURE
    astar = FastDownwardBackend("astar(blind(), bound=1)").solve(task, 60)
    assert astar.stats["exit_code"] == 13 and astar.status is PlanStatus.NO_PLAN_WITHIN_BOUND
    assert FastDownwardBackend("ehc(ff())").solve(task, 60).ok


def test_fd_bad_alias_is_bad_input():
    with pytest.raises(InputError, match="--backend fd:no-such-alias.*DRIVER_INPUT_ERROR"):
        get_backend("fd:no-such-alias").solve(synthetic_task(3, 0), 30)


@pytest.mark.parametrize("backend, allowed", [("fd", ()), ("clingo", ("clingo",))])
def test_solve_of_a_folder_imports_neither_up_nor_numpy(tmp_path: Path, backend, allowed):
    """`s3o solve` start-up: FD's driver runs as a subprocess, so solving a compiled folder needs
    neither unified-planning (2 s of imports) nor numpy/shapely (the emitters); clingo's plan is
    built with one goto per leg when that costs what clingo proved (the triangle inequality
    holds on compiled tasks), so it needs only clingo."""
    from s3o_compile.emit import emit_task

    emit_task(synthetic_task(4, 0), tmp_path)
    heavy = tuple(m for m in ("unified_planning", "up_fast_downward", "clingo", "numpy", "shapely") if m not in allowed)
    code = (
        "import sys; from s3o_compile.backends import get_backend;"
        f"p = get_backend({backend!r}).solve({str(tmp_path)!r}, 30); assert p.ok, p;"
        f"bad = [m for m in sys.modules if m.split('.')[0] in {heavy!r}];"
        "assert not bad, bad"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 0, out.stderr[-800:]


def test_fd_leaves_no_files_in_the_partition_folder(tmp_path: Path):
    with task_files(synthetic_task(3, 1)) as tf:
        before = sorted(p.name for p in tf.dir.iterdir())
        assert get_backend("fd").solve(tf.dir, 30).ok
        assert sorted(p.name for p in tf.dir.iterdir()) == before


def test_replace_keeps_enum():
    plan = get_backend("exhaustive").solve(synthetic_task(3, 2), 10)
    assert dataclasses.replace(plan, status="solved").status is PlanStatus.SOLVED


def test_triangle_violation_routes_clingo_and_exhaustive_legs():
    """When a direct goto is dearer than a detour, clingo's one-goto-per-leg plan does not cost
    what it proved, so its legs are routed through the closure; all backends agree."""
    from s3o_compile.task import Task

    t = synthetic_task(4, 1, n_objects=3)
    travel = [list(r) for r in t.travel]
    travel[0][1] = travel[0][2] + travel[2][1] + 50  # start->loc01 is cheaper via loc02
    bad = Task(
        t.domain_name,
        t.scene_name,
        t.scene_sha256,
        1,
        t.locations,
        t.placement,
        tuple(map(tuple, travel)),
        t.pickup_cost,
        t.representatives,
        t.params,
    )
    plans = {b: get_backend(b).solve(bad, 60) for b in ("clingo", "fd", "exhaustive")}
    assert {p.status for p in plans.values()} == {PlanStatus.SOLVED_OPTIMAL}
    assert len({p.cost for p in plans.values()}) == 1
    for p in plans.values():
        assert plan_cost(bad, p.steps) == p.cost
    assert Step("goto", ("start", t.locations[1])) not in plans["clingo"].steps  # never the dear direct leg
