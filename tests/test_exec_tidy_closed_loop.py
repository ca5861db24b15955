"""Closed loop on tidy plans: a failed pick is retried as pick-then-place, a failed place is
retried first (the gripper blocks everything else) and the refused unload and pickup after
it are redone; byte-identical for the same seed."""

from __future__ import annotations

import math
from typing import Any

import pytest

from s3o_compile.scene import Scene
from s3o_compile.statespace import optimise
from s3o_exec.closed_loop import ClosedLoop
from s3o_exec.executor import ExecConfig, Executor
from s3o_exec.profile import KINEMATIC
from s3o_ground.context import GroundingContext
from s3o_ground.plan import read_steps
from tests.test_exec_tidy import DOC, FAR, L1, L2, act, goto

FAR_FROM_TARGET = [6.0, 1.4, math.pi / 2]  # 1.5 m from the apple's target: a place out of reach


@pytest.fixture(scope="module")
def setup() -> tuple[Scene, GroundingContext, int, dict[str, str], Executor]:
    scene = Scene.from_json(DOC)
    ctx = GroundingContext.from_spaces(optimise(scene, mode="s3o", feasibility="geometric", seed=0))
    rank = ctx.spaces[0].rank
    where = {o: loc.id for loc in ctx.space(rank).partition.locations for o in loc.objects}
    return scene, ctx, rank, where, Executor(scene, ExecConfig(profile=KINEMATIC))


def plan(where: dict[str, str], first: list[float], second: list[float]) -> list[dict[str, Any]]:
    la, lp, lb = where["apple"], where["place:apple"], where["can-b"]
    return [
        goto(first, la),
        act("pickup", "can-a", la),
        act("pick", "apple", la),
        goto(second, lp),
        act("place", "apple", lp),
        act("unload", loc=lp),
        act("pickup", "can-b", lb),
    ]


def regrounds(result) -> list[dict[str, Any]]:
    return [e for e in result.events if e["event"] == "reground"]


def test_failed_pick_is_retried_with_its_place(setup):
    scene, ctx, rank, where, ex = setup
    steps = read_steps({"steps": plan(where, FAR, L2)}, scene)
    open_loop, _ = ex.run(steps, seed=0)
    assert open_loop.goals["apple"] == "failed" and open_loop.failed["apple"] == "out of reach"
    closed, _ = ex.run(steps, seed=0, replanner=ClosedLoop(ctx, rank, seed=0))
    assert closed.mode == "closed-loop" and closed.goals == {
        "apple": "placed",
        "can-a": "collected",
        "can-b": "collected",
    }
    first = regrounds(closed)[0]
    assert first["retry"] == ["can-a", "apple"]
    # the retried pick is followed by its place before anything else is picked
    after = [e for e in closed.events if e["t"] >= first["t"] and e["event"] in ("pickup", "pick", "place")]
    kinds = [(e["event"], e["object"]) for e in after]
    assert kinds.index(("pick", "apple")) + 1 == kinds.index(("place", "apple"))
    assert closed.completion == 1.0 > open_loop.completion


def test_failed_place_is_retried_first_and_the_refusals_after_it_redone(setup):
    scene, ctx, rank, where, ex = setup
    steps = read_steps({"steps": plan(where, L1, FAR_FROM_TARGET)}, scene)
    open_loop, _ = ex.run(steps, seed=0)
    assert open_loop.goals == {"apple": "failed", "can-a": "collected", "can-b": "refused"}
    closed, _ = ex.run(steps, seed=0, replanner=ClosedLoop(ctx, rank, seed=0))
    (reground,) = regrounds(closed)
    assert reground["retry"] == ["apple", "unload", "can-b"]
    assert closed.goals == {"apple": "placed", "can-a": "collected", "can-b": "collected"}
    unloads = [e for e in closed.events if e["event"] == "unload"]
    assert [e["ok"] for e in unloads] == [False, True] and unloads[1]["objects"] == ["can-a"]
    assert closed.planning_time_s > 0 and closed.regrounds == 1


def test_no_retries_leaves_the_open_loop_outcome(setup):
    scene, ctx, rank, where, ex = setup
    steps = read_steps({"steps": plan(where, L1, FAR_FROM_TARGET)}, scene)
    none, _ = ex.run(steps, seed=0, replanner=ClosedLoop(ctx, rank, seed=0, retries=0))
    assert none.goals == {"apple": "failed", "can-a": "collected", "can-b": "refused"} and none.regrounds == 0


def test_closed_loop_tidy_is_byte_identical_for_the_same_seed(setup):
    scene, ctx, rank, where, ex = setup
    steps = read_steps({"steps": plan(where, FAR, L2)}, scene)
    a, b = (
        Executor(scene, ExecConfig(profile=KINEMATIC)).run(steps, 3, ClosedLoop(ctx, rank, seed=3))[0] for _ in "ab"
    )
    assert a.dumps() == b.dumps()
