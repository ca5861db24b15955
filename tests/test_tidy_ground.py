"""Grounding tidy tasks: s3o-ground on the compiled tidy-home writes an s3o-plan/1 whose
symbolic plan (pickup/pick/place) validates and whose utility counts a place like a pick
(-delta + lambda * Fea^m of the target site) and an unload as -delta."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.emit.rasters import read_rasters
from s3o_compile.scene import Scene, load_scene
from s3o_compile.statespace import optimise
from s3o_compile.task import Step, plan_cost
from s3o_compile.world.geodesic import geodesic
from s3o_compile.world.maps import GridFrame
from s3o_ground.cli import main as ground_main
from s3o_ground.context import GroundingContext
from s3o_ground.plan import GroundedPlan
from s3o_ground.sequence import from_steps
from s3o_ground.tamp import plan_tamp
from s3o_ground.utility import LengthCache, SequenceObjective

ROOT = Path(__file__).resolve().parents[1]
COMPILED = ROOT / "domains" / "tidy-home"


def test_s3o_ground_on_tidy_home_writes_a_valid_tidy_plan(tmp_path: Path):
    out = tmp_path / "plan.json"
    assert (
        ground_main([str(COMPILED), "--method", "s3o-grop*", "--iterations", "3", "--plans", "2", "--out", str(out)])
        == 0
    )
    plan = GroundedPlan.from_json(json.loads(out.read_text()))
    ctx = GroundingContext.load(COMPILED)
    task = ctx.space(plan.partition_rank).task
    assert plan.symbolic_cost == plan_cost(task, plan.symbolic_plan)  # the replay accepts it
    actions = [s.action for s in plan.symbolic_plan]
    assert {"pickup", "pick", "place"} <= set(actions)
    grounded = [s.action for s in plan.steps]
    assert grounded == [s.action for s in plan.symbolic_plan]  # one grounded step per symbolic step
    # in the best state space the cans and the apple's pick and place share a location: then
    # one pose serves all four manipulations
    first = [s.action for s in plan.steps[: grounded.index("goto", 1)]] if grounded.count("goto") > 1 else grounded
    if plan.partition_rank == 1:
        assert first[0] == "goto" and sorted(first[1:]) == ["pick", "pickup", "pickup", "place"]
    assert GroundedPlan.from_json(plan.to_json()) == plan


def test_tidy_utility_matches_an_independent_computation():
    """For one fixed pose set: travel from the geodesic, -delta per manipulation (unloads
    included), lambda * Fea^m per pickup/pick at the object's heatmap and per place at the
    target's, read straight from rasters.npz by catalogue row."""
    ctx = GroundingContext.load(COMPILED)
    scene = ctx.scene
    space = ctx.space(1)
    heat, _ = read_rasters(COMPILED / "rasters.npz", len(scene.objects) + len(scene.places), ctx.frame.shape)
    row = {o.id: i for i, o in enumerate(scene.objects)} | {
        f"place:{p.object}": len(scene.objects) + i for i, p in enumerate(scene.places)
    }
    steps = [Step.parse(t) for t in _a_plan(space.task)]
    seq = from_steps(steps, space.task.start)
    obj = SequenceObjective(ctx, space, seq, LengthCache(ctx), {})
    ev = obj.evaluate(obj.representative()[None])
    poses = ev.poses[0]
    p = scene.params
    geo = geodesic(ctx.nav)
    pts = [ctx.start] + [tuple(q) for q in poses]
    utility = -sum(geo.length(a, b) for a, b in zip(pts, pts[1:])) / scene.robot.speed - p.gamma * len(poses)
    visit = -1
    for s in steps:
        if s.action == "goto":
            visit += 1
            continue
        utility -= p.delta
        if s.action in ("pickup", "pick"):
            utility += p.lam * float(ctx.frame.sample(heat[row[s.args[0]]], np.array(poses[visit])))
        elif s.action == "place":
            utility += p.lam * float(ctx.frame.sample(heat[row["place:" + s.args[0]]], np.array(poses[visit])))
    assert ev.utility[0] == pytest.approx(utility, rel=1e-9, abs=1e-6)


def _a_plan(task) -> list[str]:
    from s3o_compile.backends import get_backend

    return [str(s) for s in get_backend("clingo").solve(task, 30).steps]


def test_unload_costs_delta_and_a_delivery_needs_both_its_pick_and_place():
    doc = json.loads((ROOT / "examples" / "scenes" / "tidy-home.json").read_text())
    doc["robot"]["capacity"] = 1
    doc["drop_off"] = "counter"
    ctx = GroundingContext.from_spaces(optimise(Scene.from_json(doc), k=1, feasibility="geometric"))
    plan, grounding = plan_tamp(ctx, "s3o-grop*", backend="clingo", n_plans=1, iterations=1, workers=1)
    task = ctx.space(plan.partition_rank).task
    assert plan.symbolic_cost == plan_cost(task, plan.symbolic_plan)
    unloads = [s for s in plan.steps if s.action == "unload"]
    assert len(unloads) == 2  # three pickups into a bin of one
    assert all(set(s.to_json()) == {"action", "location"} for s in unloads)
    fea = {(s.action, s.object): s.feasibility for s in plan.steps if s.feasibility is not None}
    pickups = sum(f for (a, _), f in fea.items() if a == "pickup")
    assert plan.expected_collected == pytest.approx(pickups + fea["pick", "apple"] * fea["place", "apple"], abs=1e-6)
    n_manip = sum(s.action != "goto" for s in plan.steps)
    assert plan.estimated_execution_time_s == pytest.approx(
        plan.navigation_length_m / ctx.scene.robot.speed + ctx.scene.params.delta * n_manip, abs=1e-5
    )


def test_context_loads_the_place_heatmaps_the_compiler_scored():
    ctx = GroundingContext.load(COMPILED)
    fresh = optimise(load_scene(COMPILED / "scene.json"), k=1)
    assert ctx.heat.shape[0] == len(ctx.scene.objects) + 1 == fresh.heat.shape[0]
    row = ctx.site_index("place:apple")
    assert np.abs(ctx.heat[row] - fresh.heat[row]).max() < 1e-6
    assert isinstance(ctx.frame, GridFrame)
