"""Tidy goals that depend on each other (issue 26 item 2): a place target standing where
another goal object is (collected, or placed elsewhere) is free only once that object has left.
The compiler finds the pairs (`Task.after`); the replay, the PDDL (STRIPS: Fast Downward's LM-cut
applies) and the ASP all require the order, so every backend plans it; the grounding and DART
follow it. A set of place goals waiting for each other in a cycle has no order (the gripper
holds one object): exit 3, one line naming the objects. Tasks without such a pair keep their
bytes."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.cli.compile import main as compile_main
from s3o_compile.compiler import compile_scene, place_dependencies
from s3o_compile.emit import emit_task
from s3o_compile.scene import Scene
from s3o_compile.task import Step, plan_cost

ROOT = Path(__file__).resolve().parent.parent
TIDY_HOME = ROOT / "examples" / "scenes" / "tidy-home.json"
BACKENDS = ("clingo", "fd:seq-opt-lmcut", "up:fast-downward-opt")


def scene_doc(name: str, collect: list[str], places: list[tuple[str, list[float]]]) -> dict:
    doc = json.loads(TIDY_HOME.read_text())
    doc["name"] = name
    doc["goal"] = {"collect": collect, "place": [{"object": o, "at": at} for o, at in places]}
    return doc


# apple's target is where can-red stands (2.3, 3.3); can-red goes to the side table
ORDER = scene_doc("tidy-order", ["can-green", "can-blue"], [("apple", [2.3, 3.3]), ("can-red", [4.45, 0.6])])
# apple to can-red's spot and can-red to apple's (2.55, 3.45): no order frees either
SWAP = scene_doc("tidy-swap", ["can-green", "can-blue"], [("apple", [2.3, 3.3]), ("can-red", [2.55, 3.45])])


@pytest.fixture(scope="module")
def order_folder(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("order")
    return compile_scene(Scene.from_json(ORDER), out, feasibility="geometric", seed=0)


def test_the_compiler_finds_the_occupied_target() -> None:
    assert place_dependencies(Scene.from_json(ORDER)) == (("apple", "can-red"),)
    assert place_dependencies(Scene.from_json(json.loads(TIDY_HOME.read_text()))) == ()


def test_every_backend_plans_the_freeing_order(order_folder: Path) -> None:
    from s3o_compile.backends.up_backend import validate

    for k in sorted(order_folder.glob("k*")):
        task = load_task_dir(k).task
        assert task.after == (("apple", "can-red"),)
        assert "(clears o_apple o_can_red)" in (k / "problem.pddl").read_text()
        costs = set()
        for b in BACKENDS:
            plan = get_backend(b).solve(k, 120)
            assert plan.status == SOLVED_OPTIMAL, (k.name, b, plan.log[-500:])
            moves = [str(s) for s in plan.steps if s.action != "goto"]
            picked = next(i for i, s in enumerate(moves) if s.startswith("pick(can-red"))
            placed = next(i for i, s in enumerate(moves) if s.startswith("place(apple"))
            assert picked < placed, (b, moves)
            assert plan_cost(task, plan.steps) == plan.cost
            ok, cost, why = validate(k, plan.steps)
            assert ok and cost == plan.cost, why
            costs.add(plan.cost)
        assert len(costs) == 1, (k.name, costs)


def test_without_the_dependency_the_optimum_places_first_and_the_replay_refuses_it(order_folder, tmp_path) -> None:
    """What the issue saw: the unconstrained optimum places the apple onto can-red."""
    task = load_task_dir(order_folder / "k1").task
    free = dataclasses.replace(task, after=())
    emit_task(free, tmp_path)
    plan = get_backend("clingo").solve(tmp_path, 120)
    moves = [s for s in plan.steps if s.action != "goto"]
    assert [str(s) for s in moves].index("pick(can-red, l1)") > next(
        i for i, s in enumerate(moves) if s.action == "place" and s.args[0] == "apple"
    )
    with pytest.raises(ValueError, match=r"place\(apple, l3\) is not applicable"):
        plan_cost(task, plan.steps)
    assert plan.cost < get_backend("clingo").solve(order_folder / "k1", 120).cost


def test_the_replay_needs_the_blocker_gone() -> None:
    task = dataclasses.replace(load_task_dir(ROOT / "domains" / "tidy-home" / "k1").task, after=(("apple", "can-red"),))
    steps = task.event_steps(
        [e for e in task.events if e.obj == "apple"] + [e for e in task.events if e.obj != "apple"], set()
    )
    with pytest.raises(ValueError, match="place"):
        plan_cost(task, steps)
    good = task.event_steps(sorted(task.events, key=lambda e: e.obj == "apple"), set())
    assert plan_cost(task, good) > 0


def test_a_cycle_of_place_goals_is_exit_3_with_one_line(tmp_path: Path, capsys) -> None:
    path = tmp_path / "swap.json"
    path.write_text(json.dumps(SWAP))
    assert compile_main([str(path), "--out", str(tmp_path / "out")]) == 3
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    assert err.startswith("error: tidy-swap: place goals apple, can-red wait for each other (")
    assert "no order frees their targets" in err
    assert not (tmp_path / "out").exists()


def test_a_target_on_two_objects_is_exit_2_with_one_line(tmp_path: Path, capsys) -> None:
    doc = json.loads(TIDY_HOME.read_text())
    doc["objects"] = [o for o in doc["objects"] if o["id"] != "can-red"] + [{"id": "can-red", "position": [2.62, 3.3]}]
    doc["name"] = "tidy-two"
    doc["goal"]["place"] = [{"object": "can-blue", "at": [2.58, 3.37]}]  # 4-5 cm from apple and can-red
    doc["goal"]["collect"] = ["can-green", "can-red", "apple"]
    path = tmp_path / "two.json"
    path.write_text(json.dumps(doc))
    assert compile_main([str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "at most one other object" in err and "apple, can-red" in err, err


def test_tasks_without_a_dependency_keep_their_bytes(tmp_path: Path) -> None:
    for k in sorted((ROOT / "domains" / "tidy-home").glob("k*")):
        task = load_task_dir(k).task
        assert task.after == () and "after" not in json.loads((k / "task.json").read_text())["tidy"]
        emit_task(task, tmp_path)
        for name in ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp"):
            assert (tmp_path / name).read_bytes() == (k / name).read_bytes(), (k.name, name)


def test_dart_runs_the_order_and_places_both(tmp_path: Path, capsys) -> None:
    from s3o_exec.cli import main

    path = tmp_path / "order.json"
    path.write_text(json.dumps(ORDER))
    out = tmp_path / "run"
    cmd = [
        "run",
        str(path),
        "--method",
        "s3o-grop*",
        "--iterations",
        "2",
        "--workers",
        "1",
        "--feasibility",
        "geometric",
    ]
    assert main([*cmd, "--out", str(out)]) == 0
    result = json.loads((out / "result.json").read_text())
    assert result["completion"] == 1.0 and sorted(result["placed"]) == ["apple", "can-red"], result.get("goals")
    steps = [Step.parse(s) for s in json.loads((out / "plan.json").read_text())["symbolic_plan"]["steps"]]
    moves = [str(s) for s in steps if s.action != "goto"]
    assert min(i for i, s in enumerate(moves) if "can-red" in s) < min(
        i for i, s in enumerate(moves) if "place(apple" in s
    )
