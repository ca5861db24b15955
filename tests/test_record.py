"""s3o_compile.record.Record behaves as the frozen dataclasses it replaced (constructor,
equality, hash, repr, frozenness, pickling, and the dataclasses API for callers that use it)."""

from __future__ import annotations

import copy
import dataclasses
import pickle

import pytest

from s3o_compile.backends import PlanStatus, SymbolicPlan
from s3o_compile.record import Record, field
from s3o_compile.task import Event, Step, Task


def _task() -> Task:
    return Task(
        "d", "s", "0" * 64, 1, ("start", "l1"), (("cup", "l1"),), ((0, 5), (5, 0)), 50, ((0.0, 0.0), (1.0, 0.0))
    )


class _Point(Record):
    x: int
    y: int = 0
    tags: list[str] = field(default_factory=list)


def test_constructor_defaults_and_factories() -> None:
    a, b = _Point(1), _Point(x=1, y=0)
    assert a == b and repr(a) == "_Point(x=1, y=0, tags=[])"
    assert hash(Step("goto", ("a", "b"))) == hash(Step(action="goto", args=("a", "b")))
    assert a.tags is not b.tags  # one list per instance
    with pytest.raises(TypeError):
        _Point()
    with pytest.raises(TypeError):
        _Point(1, x=2)
    with pytest.raises(TypeError):
        _Point(1, 2, [], 4)
    assert _Point(1) != _Point(2) and _Point(1) != (1, 0, [])


def test_frozen_and_post_init() -> None:
    s = Step("goto", ("a", "b"))
    with pytest.raises(AttributeError):
        s.action = "pickup"  # type: ignore[misc]
    with pytest.raises(ValueError):
        Step("goto", ("a",))
    with pytest.raises(ValueError):
        dataclasses.replace(_task(), capacity=0)
    match s:
        case Step(action, args):
            assert (action, args) == ("goto", ("a", "b"))


def test_the_dataclasses_api_still_works() -> None:
    plan = SymbolicPlan("solved", (Step("goto", ("a", "b")),), 3)
    assert dataclasses.is_dataclass(plan)
    assert [f.name for f in dataclasses.fields(SymbolicPlan)][:3] == ["status", "steps", "cost"]
    again = dataclasses.replace(plan, status="solved-optimal")
    assert again.status is PlanStatus.SOLVED_OPTIMAL and again.steps == plan.steps and again.stats == {}
    assert dataclasses.asdict(Event("pickup", "cup", "l1", "l1")) == {
        "kind": "pickup",
        "obj": "cup",
        "entry": "l1",
        "exit": "l1",
    }
    assert pickle.loads(pickle.dumps(plan)) == plan == copy.deepcopy(plan)
