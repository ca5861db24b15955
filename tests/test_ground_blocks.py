"""GROP* by blocks (s3o_ground.blocks): the switch point, the block layout, and a grounding of
a long home sequence checked against an independent recomputation of Eq. 2-3."""

from __future__ import annotations

import numpy as np
import pytest

from s3o_compile.scene.home import generate_home
from s3o_compile.statespace import optimise
from s3o_compile.task import Step, Task
from s3o_ground import blocks, tamp
from s3o_ground.context import GroundingContext
from s3o_ground.samplers import grop_star
from s3o_ground.sequence import from_steps
from s3o_ground.utility import LengthCache, SequenceObjective


def visit_all(task: Task) -> list[Step]:
    """A plan visiting every goal location in task.json's order, picking up all there."""
    steps, here = [], task.start
    for loc in task.locations:
        objects = [o for o, l in task.placement if l == loc]
        if objects:
            steps.append(Step("goto", (here, loc)))
            steps += [Step("pickup", (o, loc)) for o in objects]
            here = loc
    return steps


@pytest.fixture(scope="module")
def home() -> tuple[GroundingContext, SequenceObjective, SequenceObjective]:
    """A 24-object home; the objective of visiting every goal location in task.json's order,
    and of its first BLOCK_SWITCH_VISITS visits."""
    ctx = GroundingContext.from_spaces(optimise(generate_home(3, 24), feasibility="geometric"))
    space = ctx.spaces[0]
    task = space.task
    steps = visit_all(task)
    long = from_steps(steps, task.start)
    cut = next(
        i for i, s in enumerate(steps) if s.action == "goto" and sum(t.action == "goto" for t in steps[:i]) == 10
    )
    short = from_steps(steps[:cut], task.start)
    cache, regions = LengthCache(ctx), {}
    return (
        ctx,
        SequenceObjective(ctx, space, long, cache, regions),
        SequenceObjective(ctx, space, short, cache, regions),
    )


@pytest.mark.parametrize("visits", [1, 2, 3, 4, 10, 11, 25, 42])
def test_every_sweep_covers_every_visit_once(visits: int) -> None:
    layout = blocks.blocks(visits)
    per_sweep, sweeps, seen = [], [], 0
    for a, b in layout:
        assert 0 <= a < b <= visits and b - a <= blocks.BLOCK_VISITS
        per_sweep.append((a, b))
        seen += b - a
        if seen == visits:
            sweeps.append(per_sweep)
            per_sweep, seen = [], 0
    assert len(sweeps) == blocks.BLOCK_SWEEPS and not per_sweep
    for sweep in sweeps:
        assert [v for a, b in sweep for v in range(a, b)] == list(range(visits))
    if visits > blocks.BLOCK_VISITS:  # the second sweep joins visits the first one split
        assert {a for a, _ in sweeps[0]} != {a for a, _ in sweeps[1]}


def test_switch_point() -> None:
    assert not blocks.uses_blocks(blocks.BLOCK_SWITCH_VISITS)
    assert blocks.uses_blocks(blocks.BLOCK_SWITCH_VISITS + 1)
    assert blocks.BLOCK_SWITCH_VISITS >= 7  # every generated restaurant (5-7 objects) keeps the joint run


def test_short_sequence_keeps_the_joint_run(home) -> None:
    ctx, _, short = home
    assert len(short.sequence.visits) == blocks.BLOCK_SWITCH_VISITS
    p = ctx.scene.params
    g = grop_star(short, np.random.default_rng(0), p.population, p.generations)
    assert g.samples == p.samples_per_sequence  # the paper's 200, one CMA-ES


def test_long_sequence_by_blocks(home) -> None:
    ctx, long, _ = home
    visits = len(long.sequence.visits)
    assert visits > blocks.BLOCK_SWITCH_VISITS
    p = ctx.scene.params
    g = grop_star(long, np.random.default_rng(5), p.population, p.generations)
    again = grop_star(long, np.random.default_rng(5), p.population, p.generations)
    assert np.array_equal(g.pixels, again.pixels) and g.utility == again.utility  # seeded
    assert g.samples == 1 + len(blocks.blocks(visits)) * p.samples_per_sequence
    representative = long.evaluate(long.representative()[None]).utility[0]
    assert g.utility >= representative  # block ascent never loses the starting plan
    # Eq. 2-3 recomputed from the geodesic and the heatmaps, not through the objective
    pts = np.vstack([ctx.start, g.poses])
    length = float(ctx.geodesic.lengths(pts[:-1], pts[1:]).sum())
    rows, cols = ctx.frame.to_pixel(g.poses)
    fea = [
        float(ctx.heat[ctx.site_index(o), rows[i], cols[i]])
        for i, v in enumerate(long.sequence.visits)
        for o in v.objects
    ]
    expected = -(length / ctx.scene.robot.speed + p.gamma * visits + p.delta * len(fea)) + p.lam * sum(fea)
    assert g.utility == pytest.approx(expected, abs=1e-6)
    assert g.length == pytest.approx(length, abs=1e-9)
    # every pose is in its location's region
    for pix, region in zip(g.pixels, long.regions):
        assert region.mask.ravel()[pix]


def test_block_repair_equals_the_whole_sequence_repair(home) -> None:
    """blocks repairs only the block's visits (first = a): the same pixels and distances as
    repairing every visit, and a fixed visit's repaired pose repairs to itself at distance 0."""
    _, long, _ = home
    rng = np.random.default_rng(1)
    x = rng.uniform(long.lower, long.upper, size=(12, long.dimension))
    pix, dist = long.repair(x)
    for a, b in blocks.blocks(len(long.sequence.visits)):
        sub_pix, sub_dist = long.repair(x[:, 2 * a : 2 * b], a)
        assert np.array_equal(sub_pix, pix[:, a:b]) and np.array_equal(sub_dist, dist[:, a:b])
    again = long.repair(long.evaluate(x).poses.reshape(len(x), -1))
    assert np.array_equal(again[0], pix) and not again[1].any()


def test_cmaes_runs_blas_on_one_thread_and_restores_it() -> None:
    from threadpoolctl import threadpool_info

    from s3o_ground.cmaes import maximise

    def blas_threads() -> list[int]:
        return [int(i["num_threads"]) for i in threadpool_info() if i["user_api"] == "blas"]

    before, inside = blas_threads(), []

    def f(xs: np.ndarray) -> np.ndarray:
        inside.append(blas_threads())
        return -((xs - 0.3) ** 2).sum(axis=1)

    maximise(f, np.zeros(3), 0.5, -np.ones(3), np.ones(3), 6, 2, seed=1)
    assert inside and all(t and set(t) == {1} for t in inside)
    assert blas_threads() == before


def test_first_pass_grounds_the_best_starting_partition_first(home, monkeypatch) -> None:
    """At block scale the first iterations take every state space once, best representative
    plan first (blocks.first_pass); plan_tamp's first iteration grounds that space."""
    ctx, _, _ = home
    seqs = {s.rank: [from_steps(visit_all(s.task), s.task.start)] for s in ctx.spaces}
    cache, regions = LengthCache(ctx), {}
    objs = [[SequenceObjective(ctx, s, seqs[s.rank][0], cache, regions)] for s in ctx.spaces]
    order = blocks.first_pass(objs)
    assert sorted(order) == list(range(len(ctx.spaces))) and len(order) > 1
    starts = [float(o.evaluate(o.representative()[None]).utility[0]) for (o,) in objs]
    assert [starts[i] for i in order] == sorted(starts, reverse=True)
    monkeypatch.setattr(tamp, "task_sequences", lambda *a, **k: seqs)
    # seed 1: iteration 0 would draw k4 (index 3), not the best start (index 4)
    plan, _ = tamp.plan_tamp(ctx, "s3o-grop*", iterations=1, workers=1, n_plans=1, seed=1)
    assert plan.partition_rank == ctx.spaces[order[0]].rank
    assert plan.utility >= starts[order[0]]
