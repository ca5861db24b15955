"""Grounding acceptance on hand-made and generated scenes: merged pickups, chair avoidance,
PETLON's blindness to feasibility, the utility against an independent computation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import LineString

from s3o_compile.backends import get_backend
from s3o_compile.scene import Scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace import optimise
from s3o_compile.world.geodesic import geodesic
from s3o_compile.world.maps import true_map
from s3o_ground.context import GroundingContext
from s3o_ground.sequence import from_plan
from s3o_ground.tamp import METHODS, plan_tamp
from s3o_ground.utility import LengthCache, SequenceObjective
from tests import helpers


def room(objects, obstacles=(), tables=(((4.0, 3.0), (1.6, 0.8)),), name="ground-room") -> Scene:
    return helpers.room(objects, obstacles, tables, name=name)


def context(scene: Scene, mode: str) -> GroundingContext:
    # The exact geometric Fea^m: these tests are about the grounding, not the perception.
    return GroundingContext.from_spaces(optimise(scene, mode=mode, feasibility="geometric"))


def run(ctx: GroundingContext, method: str, iterations: int = 2, seed: int = 0, **kw):
    return plan_tamp(
        ctx,
        method,
        backend="exhaustive",
        n_plans=kw.pop("n_plans", 4),
        iterations=iterations,
        seed=seed,
        workers=1,
        **kw,
    )


def test_two_close_objects_one_goto_where_voronoi_needs_two():
    scene = room([(3.8, 3.1), (4.2, 3.1)])
    ctx = context(scene, "s3o")
    plan, _ = run(ctx, "s3o-grop*", iterations=6)  # the merged and the split partition score within 1 %
    assert ctx.space(plan.partition_rank).partition.groups == (("cup-0", "cup-1"),)
    actions = [s.action for s in plan.steps]
    assert actions == ["goto", "pickup", "pickup"]
    assert plan.expected_collected > 1.3  # both picks are likely from the one pose (Fea^m <= 0.72 here)
    v_plan, _ = run(context(scene, "voronoi"), "v-grop*")
    assert [s.action for s in v_plan.steps] == ["goto", "pickup", "goto", "pickup"]
    assert plan.utility > v_plan.utility  # one goto less: gamma + travel saved


def test_object_behind_unmapped_chair_is_approached_from_its_free_side():
    chair = (4.0, 2.25)
    scene = room([(4.0, 2.8)], obstacles=[chair], tables=(((4.0, 3.0), (0.8, 0.8)),))
    ctx = context(scene, "s3o")
    plan, _ = run(ctx, "s3o-grop*", iterations=3)
    x, y, yaw = plan.steps[0].pose
    box = scene.obstacles[0].footprint()
    assert not LineString([(x, y), (4.0, 2.8)]).intersects(box.buffer(0.05))  # the arm does not pass the chair
    assert true_map(scene).is_free(np.array([x, y]))  # and the base does not stand in it
    assert plan.steps[1].feasibility > 0.5
    assert abs(math.remainder(yaw - math.atan2(2.8 - y, 4.0 - x), 2 * math.pi)) < 1e-6  # faces the object


def test_utility_matches_an_independent_computation():
    scene = generate_restaurant(3, 5)
    ctx = context(scene, "s3o")
    space = ctx.spaces[0]
    seq = from_plan(get_backend("exhaustive").solve(space.task, 10), space.task.start)
    obj = SequenceObjective(ctx, space, seq, LengthCache(ctx), {})
    rng = np.random.default_rng(1)
    x = obj.representative()[None] + rng.normal(0, 0.3, (200, obj.dimension))
    ev = obj.evaluate(x)
    geo, p = geodesic(ctx.nav), scene.params
    for row in rng.choice(200, 5, replace=False):
        poses = ev.poses[row]
        labels = [space.labels[tuple(int(v) for v in ctx.frame.to_pixel(q))] for q in poses]
        want = [next(i for i, l in enumerate(space.partition.locations) if l.id == v.location) for v in seq.visits]
        assert labels == want  # repaired into the right region: Sym(y) = l
        pts = [ctx.start] + [tuple(q) for q in poses]
        length = sum(geo.length(a, b) for a, b in zip(pts, pts[1:]))
        utility = -(length / scene.robot.speed + p.gamma * len(poses))
        for v, q in zip(seq.visits, poses):
            for o in v.objects:
                fea = float(ctx.frame.sample(ctx.heat[ctx.object_index(o)], np.array(q)))
                utility += p.lam * fea - p.delta
        assert ev.utility[row] == pytest.approx(utility, rel=1e-9, abs=1e-6)


def test_petlon_ignores_feasibility_on_generated_scenes():
    petlon, grop_star = [], []
    for seed in range(10):
        ctx = context(generate_restaurant(seed), "voronoi")
        petlon.append(run(ctx, "v-petlon", iterations=1, n_plans=2)[0].expected_collected)
        grop_star.append(run(ctx, "v-grop*", iterations=1, n_plans=2)[0].expected_collected)
    assert np.mean(petlon) < np.mean(grop_star) - 0.5
    assert sum(p < g for p, g in zip(petlon, grop_star)) >= 8


def test_methods_table_and_state_space_check():
    assert set(METHODS) == {"s3o-grop*", "s3o-grop", "v-grop*", "v-grop", "v-petlon", "s3o-random"}
    assert {m.name: (m.state_space, m.sampler) for m in METHODS.values()}["s3o-random"] == ("random", "grop*")
    from s3o_compile.errors import InputError

    with pytest.raises(InputError, match="--state-space voronoi"):
        run(context(room([(3.8, 3.1)]), "s3o"), "v-grop")


def test_grop_plans_on_a_scene():  # the sampling distribution itself: tests/test_samplers.py
    scene = room([(3.8, 3.1), (4.2, 3.1)])
    ctx = context(scene, "voronoi")
    plan, _ = run(ctx, "v-grop")
    assert [s.action for s in plan.steps] == ["goto", "pickup", "goto", "pickup"]
    picks = [s.feasibility for s in plan.steps if s.action == "pickup"]
    assert all(f > 0 for f in picks)  # drawn only where Fea^m is positive
    assert plan.expected_collected == pytest.approx(sum(picks))


def test_every_backend_gives_the_tamp_loop_the_same_plan():
    """The TAMP loop has no special case: exhaustive, clingo and FD go through get_backend and
    yield the same best grounded plan (same symbolic cost, same visits) on one scene."""
    ctx = context(generate_restaurant(2, 5), "s3o")
    plans = {
        b: plan_tamp(ctx, "s3o-grop*", backend=b, n_plans=1, iterations=1, seed=0, workers=1)[0]
        for b in ("exhaustive", "clingo", "fd")
    }
    costs = {b: p.symbolic_cost for b, p in plans.items()}
    assert len(set(costs.values())) == 1 and costs["exhaustive"] is not None
    assert len({tuple(str(s) for s in p.symbolic_plan) for p in plans.values()}) == 1
