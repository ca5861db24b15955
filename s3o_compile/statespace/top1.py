"""The object groups of S3O's best partition under given heatmaps: how the learned model's
heatmaps are judged by what they make S3O choose (perception evaluation, issue 6)."""

from __future__ import annotations

import numpy as np

from s3o_compile.errors import InfeasibleError
from s3o_compile.learning.evaluate import FixedHeatmaps
from s3o_compile.scene import Scene
from s3o_compile.statespace.optimiser import optimise


def top1_groups(scene: Scene, heat: np.ndarray, resolution: float) -> tuple[tuple[str, ...], ...] | None:
    """The object groups of S3O's best partition under these heatmaps (None: nothing feasible)."""
    try:
        spaces = optimise(scene, k=1, feasibility=FixedHeatmaps(heat), resolution=resolution)
    except InfeasibleError:
        return None
    return tuple(sorted(tuple(sorted(loc.objects)) for loc in spaces.partitions[0].locations))
