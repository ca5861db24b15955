"""Re-grounding the rest of a task from the robot's current pose on its updated map.

The closed-loop executor calls `reground` after a failure: the remaining visits keep their
symbolic order and their compiled regions (`Sym` of the plan's state space), but the regions
lose the pixels the updated map blocks or cuts off from the robot, legs are measured on the
updated map from where the robot stands, and one GROP* CMA-ES (`samplers.grop_star`, the
planner's own objective of Eq. 2-3) gives every visit a new pose within a fixed number of
generations. Deterministic given `seed`. A visit is a
`s3o_ground.sequence.Visit` (places are scored at their `place:<object>` site).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from s3o_compile.statespace.sites import site_position
from s3o_compile.statespace.voronoi import reachable_free
from s3o_compile.world.maps import OccupancyMap, snap_to_free
from s3o_ground.assemble import facing_yaw
from s3o_ground.context import GroundingContext
from s3o_ground.samplers import grop_star
from s3o_ground.sequence import TaskSequence, Visit
from s3o_ground.utility import LengthCache, SequenceObjective


@dataclass(frozen=True)
class Regrounding:
    """New poses of the remaining visits and what the planner expects of them."""

    poses: tuple[tuple[float, float, float], ...]  # (x, y, yaw facing the visit's objects)
    feasibility: tuple[tuple[float, ...], ...]  # Fea^m of each visit's pickups at its pose
    legs_m: tuple[float, ...]  # geodesic length of each visit's leg on the updated map
    utility: float
    samples: int

    def visit_utility(self, i: int, speed: float, gamma: float, delta: float, lam: float) -> float:
        """Eq. 2-3 of visit i alone: its goto and its pickups."""
        return -(self.legs_m[i] / speed + gamma) + sum(lam * f - delta for f in self.feasibility[i])


def reground(
    ctx: GroundingContext,
    rank: int,
    visits: Sequence[Visit],
    start: tuple[float, float],
    occupancy: OccupancyMap,
    seed: int,
    generations: int,
) -> Regrounding:
    """Ground `visits` (at location ids of state space `rank`) from `start` on `occupancy`,
    with `generations` GROP* generations."""
    if occupancy.frame.shape != ctx.frame.shape:
        raise ValueError("the updated map must share the compiled grid")
    free = reachable_free(occupancy, start)
    here = snap_to_free(ctx.frame, free, start)
    space = ctx.space(rank)
    local_space = dataclasses.replace(space, labels=np.where(free, space.labels, -1).astype(space.labels.dtype))
    local = dataclasses.replace(ctx, nav=occupancy, free=free, start=here)
    sequence = TaskSequence(tuple(visits), steps=())
    cache = LengthCache(local)
    objective = SequenceObjective(local, local_space, sequence, cache, {})
    rng = np.random.default_rng(seed)
    g = grop_star(objective, rng, ctx.scene.params.population, max(1, int(generations)))
    keys = np.concatenate([[cache.start_key], g.pixels]).astype(np.int64)
    legs = cache.lengths(keys[:-1], keys[1:])
    poses, fea, k = [], [], 0
    prev = np.asarray(here, dtype=float)
    for visit, xy in zip(sequence.visits, g.poses):
        heading = float(math.atan2(xy[1] - prev[1], xy[0] - prev[0]))
        poses.append(
            (float(xy[0]), float(xy[1]), facing_yaw(xy, [site_position(ctx.scene, s) for s in visit.sites], heading))
        )
        fea.append(tuple(float(f) for f in g.feasibility[k : k + len(visit.objects)]))
        k += len(visit.objects)
        prev = xy
    return Regrounding(tuple(poses), tuple(fea), tuple(float(v) for v in legs), float(g.utility), g.samples)
