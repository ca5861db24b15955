"""Motion-level samplers: base positions for every visit of one task-level sequence.

* GROP* (the paper's contribution): one CMA-ES over all visits' (x, y) jointly, started at
  the locations' representative poses, sigma0 = 0.5 m, bounds = each region's bounding box,
  `params.generations` generations of `params.population` samples; the objective is the
  utility with repair penalty (see `utility`); the best repaired sample is kept. A sequence
  of more than `blocks.BLOCK_SWITCH_VISITS` (10) visits is grounded by CMA-ES per block of
  a few consecutive visits with the others fixed instead (`blocks`: the joint run's fixed
  200 samples do not scale with the dimension).
* GROP: the same budget of samples, each visit's position drawn independently from its
  region in proportion to the joint feasibility of the objects picked there (and the targets
  placed there); best by utility.
* PETLON: positions drawn uniformly among free navigation-map positions (reachable from the
  start) within reach of every object picked (and target placed) at the visit; no feasibility in the choice:
  the best sample is the one of least navigation cost.

`refine` (budget mode's GROP*, `tamp`): a steepest-ascent climb from a grounding over moves of
one visit to a neighbouring pixel of its region. CMA-ES's 200 samples end a few centimetres
from the local optimum (restarts agree there, so the stopping rule cannot see it: 1 % of the
utility on some restaurants); a few batched steps of a few ms close it.

All randomness comes from the `numpy.random.Generator` passed in.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from s3o_compile.statespace.sites import site_position
from s3o_ground.blocks import grop_star_blocks, uses_blocks
from s3o_ground.cmaes import Problem, maximise, maximise_many
from s3o_ground.utility import PopulationUtility, SequenceObjective, evaluate_many

SIGMA0 = 0.5  # metres, as in the paper and the authors' code
REFINE_STEPS = 200  # `refine`: most moves (each one visit by one pixel)
_NEIGHBOURS = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]
SAMPLERS = ("grop*", "grop", "petlon")


@dataclass
class Grounding:
    """The chosen base positions of one sequence and their evaluation."""

    pixels: np.ndarray  # (V,) flat pixel index per visit
    poses: np.ndarray  # (V, 2)
    utility: float
    feasibility: np.ndarray  # (n_picks,)
    length: float  # navigation length, metres
    samples: int
    history: list[np.ndarray] = field(default_factory=list)  # GROP*: repaired poses (P, V, 2) per generation


def _pick(ev: PopulationUtility, row: int, samples: int) -> Grounding:
    return Grounding(
        ev.pixels[row].copy(),
        ev.poses[row].copy(),
        float(ev.utility[row]),
        ev.feasibility[row].copy(),
        float(ev.length[row]),
        samples,
    )


def grop_star(
    obj: SequenceObjective, rng: np.random.Generator, population: int, generations: int, record: bool = False
) -> Grounding:
    if uses_blocks(len(obj.sequence.visits)):
        ev, row, samples, trace = grop_star_blocks(obj, rng, population, generations, SIGMA0, record)
        picked = _pick(ev, row, samples)
        picked.history = trace
        return picked
    best: list[Grounding] = []
    history: list[np.ndarray] = []

    def objective(xs: np.ndarray) -> np.ndarray:
        ev = obj.evaluate(xs)
        i = int(np.argmax(ev.utility))
        if not best or ev.utility[i] > best[0].utility:
            best[:] = [_pick(ev, i, 0)]
        if record:
            history.append(ev.poses.copy())
        return ev.penalised

    seed = int(rng.integers(0, 2**31 - 1))
    # The representative poses are the first sample: the search can only improve on them.
    run = maximise(objective, obj.representative(), SIGMA0, obj.lower, obj.upper, population, generations, seed)
    out = best[0]
    out.samples, out.history = run.evaluations, history
    return out


def grop_star_many(
    objectives: list[SequenceObjective], rngs: list[np.random.Generator], population: int, generations: int
) -> list[Grounding]:
    """`grop_star` of several joint (not block) sequences at once: their CMA-ES runs in
    lockstep (`cmaes.maximise_many`), each generation's populations evaluated in one batch
    (`utility.evaluate_many`). Each result is the one `grop_star` gives alone with that rng."""
    best: list[Grounding | None] = [None] * len(objectives)

    def objective(xs: list[np.ndarray]) -> list[np.ndarray]:
        evs = evaluate_many(objectives, xs)
        for k, ev in enumerate(evs):
            i = int(np.argmax(ev.utility))
            if best[k] is None or ev.utility[i] > best[k].utility:  # type: ignore[union-attr]
                best[k] = _pick(ev, i, 0)
        return [ev.penalised for ev in evs]

    problems = [
        Problem(o.representative(), o.lower, o.upper, int(rng.integers(0, 2**31 - 1)))
        for o, rng in zip(objectives, rngs)
    ]
    runs = maximise_many(objective, problems, SIGMA0, population, generations)
    out = []
    for g, run in zip(best, runs):
        assert g is not None
        g.samples = run.evaluations
        out.append(g)
    return out


def refine(obj: SequenceObjective, g: Grounding, steps: int = REFINE_STEPS) -> Grounding:
    """`g` climbed to a local optimum of the utility over single-visit moves to one of the 8
    neighbouring pixels inside the visit's region (steepest ascent, each step's candidates in
    one batch; ties to the first candidate, so deterministic). Counts its evaluations as samples."""
    frame = obj.ctx.frame
    masks = [r.mask.ravel() for r in obj.regions]
    offsets = np.array(_NEIGHBOURS)
    pix, utility = np.asarray(g.pixels, dtype=np.int64), g.utility
    found: tuple[PopulationUtility, int] | None = None
    evaluated = 0
    for _ in range(steps):
        rows, cols = np.divmod(pix, frame.cols)
        r, c = rows[:, None] + offsets[None, :, 0], cols[:, None] + offsets[None, :, 1]
        ok = (r >= 0) & (r < frame.rows) & (c >= 0) & (c < frame.cols)
        flat = np.where(ok, r * frame.cols + c, 0)
        ok &= np.array([m[f] for m, f in zip(masks, flat)])
        visit, k = np.nonzero(ok)
        if not len(visit):
            break
        cands = np.repeat(pix[None], len(visit), axis=0)
        cands[np.arange(len(visit)), visit] = flat[visit, k]
        ev = obj.evaluate_pixels(cands)
        evaluated += len(cands)
        i = int(np.argmax(ev.utility))
        if ev.utility[i] <= utility:
            break
        pix, utility, found = cands[i], float(ev.utility[i]), (ev, i)
    if found is None:
        g.samples += evaluated
        return g
    out = _pick(found[0], found[1], g.samples + evaluated)
    out.history = g.history
    return out


def draw_indices(rng: np.random.Generator, weights: np.ndarray, n: int) -> np.ndarray:
    """n flat indices drawn in proportion to `weights` (uniform over the support if all 0)."""
    flat = weights.ravel().astype(float)
    support = np.flatnonzero(flat > 0)
    p = flat[support]
    return support[rng.choice(len(support), size=n, p=p / p.sum())]


def grop(obj: SequenceObjective, rng: np.random.Generator, samples: int) -> Grounding:
    ctx = obj.ctx
    cols = []
    for visit, reg in zip(obj.sequence.visits, obj.regions):
        joint = reg.mask.astype(float)
        for site in visit.sites:
            joint = joint * ctx.heat[ctx.site_index(site)]
        cols.append(draw_indices(rng, joint if joint.max() > 0 else reg.mask.astype(float), samples))
    ev = obj.evaluate_pixels(np.stack(cols, axis=1).astype(np.int64))
    return _pick(ev, int(np.argmax(ev.utility)), samples)


def petlon(obj: SequenceObjective, rng: np.random.Generator, samples: int) -> Grounding:
    ctx = obj.ctx
    centres = ctx.frame.centres()
    reach = ctx.scene.robot.reach
    cols = []
    for visit, reg in zip(obj.sequence.visits, obj.regions):
        ok = ctx.free.copy()
        for site in visit.sites:
            x, y = site_position(ctx.scene, site)
            ok &= (centres[..., 0] - x) ** 2 + (centres[..., 1] - y) ** 2 <= reach * reach
        cols.append(draw_indices(rng, ok if ok.any() else reg.mask, samples))
    pix = np.stack(cols, axis=1).astype(np.int64)
    cost = obj.evaluate_pixels(pix, with_feasibility=False)
    row = int(np.argmax(cost.utility))  # least navigation cost
    ev = obj.evaluate_pixels(pix[row : row + 1])
    out = _pick(ev, 0, samples)
    return out


def ground(sampler: str, obj: SequenceObjective, rng: np.random.Generator, record: bool = False) -> Grounding:
    """Ground one sequence with the named sampler and the scene's sample budget."""
    p = obj.ctx.scene.params
    if sampler == "grop*":
        return grop_star(obj, rng, p.population, p.generations, record)
    if sampler == "grop":
        return grop(obj, rng, p.samples_per_sequence)
    if sampler == "petlon":
        return petlon(obj, rng, p.samples_per_sequence)
    raise ValueError(f"unknown sampler {sampler!r} (one of {', '.join(SAMPLERS)})")


def ground_many(sampler: str, objectives: list[SequenceObjective], rngs: list[np.random.Generator]) -> list[Grounding]:
    """`ground` of each objective with its rng; GROP*'s joint runs go in lockstep
    (`grop_star_many`), everything else one by one. The same results as one by one."""
    p = objectives[0].ctx.scene.params if objectives else None
    joint = [k for k, o in enumerate(objectives) if sampler == "grop*" and not uses_blocks(len(o.sequence.visits))]
    out: dict[int, Grounding] = {}
    if p is not None and len(joint) > 1:
        done = grop_star_many([objectives[k] for k in joint], [rngs[k] for k in joint], p.population, p.generations)
        out.update(zip(joint, done))
    for k, (o, rng) in enumerate(zip(objectives, rngs)):
        if k not in out:
            out[k] = ground(sampler, o, rng)
    return [out[k] for k in range(len(objectives))]
