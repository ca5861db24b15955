"""GROP* at scale: CMA-ES per block of consecutive visits, the other visits' poses fixed.

The paper's GROP* runs one CMA-ES over the (x, y) of every visit with a fixed budget of
`params.samples_per_sequence` samples (200). That is right for its 5-7-object restaurants,
but the search space grows with the visits while the budget does not: at 40 visits (an
80-dimensional CMA-ES with 10 samples per generation) the run hardly leaves the
representative poses. A sequence with more than `BLOCK_SWITCH_VISITS` visits is therefore
grounded by block coordinate ascent instead:

* start from the representative poses, repaired into their regions (the joint run's first
  sample too);
* sweep over blocks of `BLOCK_VISITS` consecutive visits; per block, one CMA-ES with the
  paper's constants (sigma0 = 0.5 m, `params.population` x `params.generations` samples,
  bounds = the block's regions) over the block's (x, y) while every other visit keeps its
  pose, on the same objective (the whole plan's utility with repair penalty: the legs into
  and out of the block are what couples it to its neighbours);
* after each block the best whole plan so far becomes the fixed poses of the next block, so
  the utility never decreases;
* `BLOCK_SWEEPS` sweeps, each later sweep with its block boundaries shifted by half a block,
  so that two visits split by a boundary in one sweep share a block in the next.

At this size the choice of state space matters far more than the grounding (60-object home,
seed 1: the kept partitions' representative plans differ by up to 225, a block grounding
adds 0.5-1.5 to its start), and one grounding costs seconds, so a short budget grounds only a
few of the partitions the TAMP loop draws. `first_pass` therefore orders the first
iterations: every state space with a plan once, best representative plan first; later
iterations draw by probability as in the paper.

The sample budget is thus the paper's per block and sweep: about
`BLOCK_SWEEPS * ceil(V / BLOCK_VISITS) * samples_per_sequence` for V visits. Sequences of at
most `BLOCK_SWITCH_VISITS` visits (every generated restaurant: 5-7 objects) keep the joint
run of `samplers.grop_star`, byte-identical to before. All randomness comes from the
generator passed in (one seed drawn from it, one CMA-ES seed per block spawned from that).
"""

from __future__ import annotations

import numpy as np

from s3o_ground.cmaes import maximise
from s3o_ground.utility import PopulationUtility, SequenceObjective

BLOCK_SWITCH_VISITS = 10  # more visits than this: block coordinate ascent (restaurants have <= 7)
BLOCK_VISITS = 3  # visits per block: a 6-dimensional CMA-ES, well served by 200 samples
BLOCK_SWEEPS = 2  # passes over the sequence (the second with boundaries shifted)


def uses_blocks(visits: int) -> bool:
    """Whether GROP* grounds a sequence of this many visits by blocks."""
    return visits > BLOCK_SWITCH_VISITS


def first_pass(objectives: list[list[SequenceObjective]]) -> list[int]:
    """Indices of the state spaces (objectives: their plans' objectives, in space order) that
    the first iterations ground, best representative-pose utility first (ties: lower index).
    The TAMP loop asks only when some plan uses blocks (otherwise: the paper's loop)."""
    start = {
        i: max(float(o.evaluate(o.representative()[None]).utility[0]) for o in objs)
        for i, objs in enumerate(objectives)
        if objs
    }
    return sorted(start, key=lambda i: (-start[i], i))


def blocks(visits: int, size: int = BLOCK_VISITS, sweeps: int = BLOCK_SWEEPS) -> list[tuple[int, int]]:
    """The (first, end) visit ranges of every block, in the order they are optimised."""
    out: list[tuple[int, int]] = []
    for sweep in range(sweeps):
        shift = (sweep * (size // 2 or 1)) % size if size > 1 else 0
        cuts = [0, *range(shift or size, visits, size), visits]
        out += [(a, b) for a, b in zip(cuts, cuts[1:]) if b > a]
    return out


def grop_star_blocks(
    obj: SequenceObjective,
    rng: np.random.Generator,
    population: int,
    generations: int,
    sigma0: float,
    record: bool = False,
    size: int = BLOCK_VISITS,
    sweeps: int = BLOCK_SWEEPS,
) -> tuple[PopulationUtility, int, int, list[np.ndarray]]:
    """Block coordinate ascent (module docstring). Returns the one-row evaluation of the
    best plan, its row (0), the number of samples and, if `record`, the repaired poses
    (P, V, 2) of every generation of every block."""
    seeds = np.random.SeedSequence(int(rng.integers(0, 2**31 - 1)))
    current = obj.evaluate(obj.representative()[None])
    best_x = current.poses[0].reshape(-1).copy()
    samples, history = 1, []
    for a, b in blocks(len(obj.sequence.visits), size, sweeps):
        cols = slice(2 * a, 2 * b)
        fixed = best_x.copy()
        fixed_pixels = current.pixels[0].copy()

        def objective(xs: np.ndarray, a: int = a, b: int = b, fixed_pixels: np.ndarray = fixed_pixels) -> np.ndarray:
            # Only the block's visits are repaired: the fixed ones are repaired pixel centres
            # already (repair would return their pixels at distance 0: the same evaluation).
            nonlocal current
            pix = np.tile(fixed_pixels, (len(xs), 1))
            dist = np.zeros(pix.shape)
            pix[:, a:b], dist[:, a:b] = obj.repair(xs, a)
            ev = obj.evaluate_pixels(pix, dist)
            i = int(np.argmax(ev.utility))
            if ev.utility[i] > current.utility[0]:
                current = _row(ev, i)
            if record:
                history.append(ev.poses.copy())
            return ev.penalised

        seed = int(seeds.spawn(1)[0].generate_state(1)[0])
        run = maximise(objective, fixed[cols], sigma0, obj.lower[cols], obj.upper[cols], population, generations, seed)
        samples += run.evaluations
        best_x = current.poses[0].reshape(-1).copy()
    return current, 0, samples, history


def _row(ev: PopulationUtility, i: int) -> PopulationUtility:
    """Row i of a population evaluation, as a one-row evaluation (copies)."""
    return PopulationUtility(
        ev.utility[i : i + 1].copy(),
        ev.penalised[i : i + 1].copy(),
        ev.pixels[i : i + 1].copy(),
        ev.poses[i : i + 1].copy(),
        ev.feasibility[i : i + 1].copy(),
        ev.length[i : i + 1].copy(),
    )
