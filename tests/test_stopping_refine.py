"""Budget mode's refinement of GROP* groundings (`samplers.refine`, issue 27): it never lowers
the utility, ends at a local optimum inside the regions, is deterministic, and iterations mode
(the evaluation's) does not use it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace import optimise
from s3o_ground import tamp
from s3o_ground.context import GroundingContext
from s3o_ground.samplers import ground, refine


@pytest.fixture(scope="module")
def ctx() -> GroundingContext:
    return GroundingContext.from_spaces(optimise(generate_restaurant(4), feasibility="geometric"))


@pytest.fixture(scope="module")
def worker(ctx) -> tamp.Worker:
    return tamp.Worker(ctx, tamp.get_method("s3o-grop*"), tamp.task_sequences(ctx, "exhaustive", 3, 60.0), 7)


def _neighbours(ctx: GroundingContext, obj, pix: np.ndarray) -> list[np.ndarray]:
    out = []
    for i, p in enumerate(pix):
        r0, c0 = divmod(int(p), ctx.frame.cols)
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                r, c = r0 + dr, c0 + dc
                if (dr or dc) and 0 <= r < ctx.frame.rows and 0 <= c < ctx.frame.cols:
                    if obj.regions[i].mask[r, c]:
                        q = pix.copy()
                        q[i] = r * ctx.frame.cols + c
                        out.append(q)
    return out


def test_refine_climbs_to_a_local_optimum_inside_the_regions(ctx, worker) -> None:
    gains = []
    for space in ctx.spaces:
        for j in range(len(worker.sequences[space.rank])):
            obj = worker.objective(space, j)
            g = ground("grop*", obj, worker.rng(0, space, j, 0))
            before, samples = g.utility, g.samples
            r = refine(obj, g)
            assert r.utility >= before and r.samples > samples
            for i, p in enumerate(r.pixels):
                assert obj.regions[i].mask.ravel()[p]
            ev = obj.evaluate_pixels(np.array([r.pixels]))
            assert ev.utility[0] == pytest.approx(r.utility)
            assert np.allclose(ev.poses[0], r.poses) and ev.length[0] == pytest.approx(r.length)
            others = obj.evaluate_pixels(np.array(_neighbours(ctx, obj, np.asarray(r.pixels)))).utility
            assert others.max() <= r.utility + 1e-9  # no single-visit move to a neighbour is better
            again = refine(obj, ground("grop*", obj, worker.rng(0, space, j, 0)))
            assert np.array_equal(again.pixels, r.pixels)
            gains.append(r.utility - before)
    assert max(gains) > 0  # CMA-ES's 200 samples stop short of the local optimum somewhere


def test_budget_mode_refines_and_iterations_mode_does_not(ctx) -> None:
    by_iterations, _ = tamp.plan_tamp(ctx, "s3o-grop*", backend="exhaustive", n_plans=3, iterations=2, workers=1)
    w = tamp.Worker(ctx, tamp.get_method("s3o-grop*"), tamp.task_sequences(ctx, "exhaustive", 3, 60.0), 0)
    space = ctx.space(by_iterations.partition_rank)
    best = max(
        ground("grop*", w.objective(space, j), w.rng(i, space, j)).utility
        for i in range(2)
        for j in range(len(w.sequences[space.rank]))
    )
    assert by_iterations.utility <= best + 1e-6  # the paper's GROP*, unrefined
    budget, _ = tamp.plan_tamp(
        ctx, "s3o-grop*", backend="exhaustive", n_plans=3, budget_s=math.inf, workers=1, tolerance=None, patience=3
    )
    assert budget.statistics["samples"] > 200 * budget.statistics["sequences"]  # the refinement's evaluations
