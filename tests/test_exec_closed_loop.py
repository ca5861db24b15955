"""Closed loop: a chair on the planned pose fails the object open loop and is recovered by
re-grounding; failed picks are retried while their expected utility is positive; results
are byte-identical for the same seed."""

from __future__ import annotations

import json

import pytest

from s3o_compile.scene import Scene
from s3o_compile.statespace import optimise
from s3o_exec.cli_exec import main
from s3o_exec.closed_loop import SECONDS_PER_GENERATION, ClosedLoop
from s3o_exec.executor import ExecConfig, Executor
from s3o_exec.profile import KINEMATIC
from s3o_ground.context import GroundingContext
from s3o_ground.plan import GroundedStep


def scene_doc(chairs=(("c1", [3.5, 3.0]),), lam=150.0) -> dict:
    return {
        "format": "s3o-scene/1",
        "name": "blocked",
        "workspace": {"min": [0, 0], "max": [6, 6]},
        "robot": {"start": [0.5, 3.0, 0.0]},
        "tables": [{"id": "t1", "center": [4.5, 3.0], "size": [0.8, 0.8], "yaw": 0.0, "height": 0.75}],
        "obstacles": [{"id": c, "center": p, "size": [0.45, 0.45], "yaw": 0.0, "height": 0.9} for c, p in chairs],
        "objects": [{"id": "cup", "position": [4.2, 3.0]}],
        "params": {"nav_noise_sigma": 0.05, "lambda": lam},
    }


def context(scene: Scene) -> tuple[GroundingContext, int, str]:
    ctx = GroundingContext.from_spaces(optimise(scene, mode="s3o", feasibility="geometric", seed=0))
    rank = ctx.spaces[0].rank
    loc = next(l.id for l in ctx.space(rank).partition.locations if "cup" in l.objects)
    return ctx, rank, loc


def test_closed_loop_recovers_a_chair_on_the_planned_pose() -> None:
    scene = Scene.from_json(scene_doc())
    ctx, rank, loc = context(scene)
    plan = [
        GroundedStep("goto", pose=(3.5, 3.0, 0.0), location=loc),
        GroundedStep("pickup", object="cup", location=loc),
    ]
    ex = Executor(scene)
    open_loop, _ = ex.run(plan, seed=1)
    assert open_loop.completion == 0.0 and open_loop.failed == {"cup": "skipped"} and open_loop.mode == "open-loop"
    closed, _ = ex.run(plan, seed=1, replanner=ClosedLoop(ctx, rank, seed=1))
    assert closed.completion == 1.0 and closed.mode == "closed-loop" and closed.regrounds == 1
    events = [e["event"] for e in closed.events]
    assert events.index("sensed") < events.index("pose blocked") < events.index("reground")
    reground = next(e for e in closed.events if e["event"] == "reground")
    new_pose = reground["poses"][0]
    assert not ex.world.base_collides(new_pose[0], new_pose[1])  # off the chair
    # planning time is reported and counted on the robot's clock
    assert closed.planning_time_s == pytest.approx(20 * SECONDS_PER_GENERATION)
    blocked = next(e for e in closed.events if e["event"] == "pose blocked")
    assert reground["t"] - blocked["t"] == pytest.approx(closed.planning_time_s)
    # same seed, fresh executor and replanner: byte-identical
    again, _ = Executor(scene).run(plan, seed=1, replanner=ClosedLoop(ctx, rank, seed=1))
    assert again.dumps() == closed.dumps()


def test_failed_pick_is_retried_while_worth_it() -> None:
    scene = Scene.from_json(scene_doc(chairs=()))
    ctx, rank, loc = context(scene)
    plan = [
        GroundedStep("goto", pose=(2.9, 3.0, 0.0), location=loc),
        GroundedStep("pickup", object="cup", location=loc),
    ]  # 1.3 m away
    ex = Executor(scene)
    open_loop, _ = ex.run(plan, seed=0)
    assert open_loop.failed == {"cup": "out of reach"}
    closed, _ = ex.run(plan, seed=0, replanner=ClosedLoop(ctx, rank, seed=0))
    assert closed.collected == ("cup",) and closed.regrounds == 1
    assert [e["event"] for e in closed.events].count("pickup") == 2
    none, _ = ex.run(plan, seed=0, replanner=ClosedLoop(ctx, rank, seed=0, retries=0))
    assert none.failed == {"cup": "out of reach"} and none.regrounds == 0
    # with lambda = 10 a retry earns at most 10 - delta and costs gamma = 20 s: not worth it
    cheap = Scene.from_json(scene_doc(chairs=(), lam=10.0))
    ctx2, rank2, loc2 = context(cheap)
    plan2 = [
        GroundedStep("goto", pose=(2.9, 3.0, 0.0), location=loc2),
        GroundedStep("pickup", object="cup", location=loc2),
    ]
    given_up, _ = Executor(cheap).run(plan2, seed=0, replanner=ClosedLoop(ctx2, rank2, seed=0))
    assert given_up.failed == {"cup": "out of reach"}
    assert next(e for e in given_up.events if e["event"] == "reground")["given_up"] == ["cup"]
    assert [e["event"] for e in given_up.events].count("pickup") == 1


def test_closed_loop_with_the_kinematic_profile_retries_too() -> None:
    scene = Scene.from_json(scene_doc(chairs=()))
    ctx, rank, loc = context(scene)
    plan = [
        GroundedStep("goto", pose=(2.9, 3.0, 0.0), location=loc),
        GroundedStep("pickup", object="cup", location=loc),
    ]
    r, _ = Executor(scene, ExecConfig(profile=KINEMATIC)).run(plan, seed=0, replanner=ClosedLoop(ctx, rank, seed=0))
    assert r.collected == ("cup",) and r.profile == "kinematic" and r.mode == "closed-loop"


def test_cli_closed_loop_is_deterministic(tmp_path) -> None:
    from s3o_compile.compiler import compile_scene

    scene = Scene.from_json(scene_doc())
    (tmp_path / "scene.json").write_text(json.dumps(scene_doc()))
    folder = compile_scene(scene, tmp_path / "domains", state_space="s3o", feasibility="geometric", seed=0, force=True)
    ctx, rank, loc = context(scene)
    plan = {
        "format": "s3o-plan/1",
        "partition_rank": rank,
        "steps": [
            {"action": "goto", "to": loc, "pose": [3.5, 3.0, 0.0]},
            {"action": "pickup", "object": "cup", "location": loc},
        ],
    }
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    outs = []
    for k in range(2):
        out = tmp_path / f"r{k}.json"
        assert (
            main(
                [
                    str(tmp_path / "plan.json"),
                    "--scene",
                    str(tmp_path / "scene.json"),
                    "--closed-loop",
                    "--domains",
                    str(folder),
                    "--seed",
                    "4",
                    "--replan-budget",
                    "0.5",
                    "--out",
                    str(out),
                ]
            )
            == 0
        )
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    doc = json.loads(outs[0])
    assert doc["mode"] == "closed-loop" and doc["completion"] == 1.0
    assert doc["planning_time_s"] == pytest.approx(10 * SECONDS_PER_GENERATION)  # 0.5 s budget: 10 generations
