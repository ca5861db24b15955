"""Metrics of a feasibility model against Monte-Carlo truth: AUC, MAE, top-1 partition.

* AUC for "truth >= 0.5" is the Mann-Whitney statistic (probability that a random positive
  scores above a random negative, ties counting one half), from one sort, with optional
  sample weights;
* MAE is the mean absolute difference of probabilities over the evaluated pixels;
* partition agreement runs `statespace.optimise` on two sets of heatmaps of the same scene
  and checks whether the top-ranked partitions group the objects the same way.

The evaluated pixels of an object are those within `reach + EVAL_SIGMAS * sigma` of it:
beyond, no landing comes within reach and every model is trivially 0 there, which would
only flatter the MAE. Even so most evaluated pixels are near 0, so the MAE is also given
over the "active" pixels where the truth or the prediction is at least `ACTIVE`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame

EVAL_SIGMAS = 3.0
ACTIVE = 0.05  # "active" pixels: truth or prediction at least this (the MAE there is not diluted by easy zeros)


def auc(scores: np.ndarray, labels: np.ndarray, weights: np.ndarray | None = None) -> float:
    """Weighted ROC AUC of `scores` for boolean `labels`; NaN without both classes."""
    scores = np.asarray(scores, dtype=np.float64).ravel()
    labels = np.asarray(labels, dtype=bool).ravel()
    w = np.ones_like(scores) if weights is None else np.asarray(weights, dtype=np.float64).ravel()
    keep = w > 0
    scores, labels, w = scores[keep], labels[keep], w[keep]
    wp, wn = w[labels].sum(), w[~labels].sum()
    if wp <= 0 or wn <= 0:
        return float("nan")
    order = np.argsort(scores, kind="stable")
    s, lab, ww = scores[order], labels[order], w[order]
    # for each tie group of equal scores: the negative weight strictly below it plus half its own
    starts = np.flatnonzero(np.r_[True, s[1:] != s[:-1]])
    sizes = np.diff(np.r_[starts, len(s)])
    neg_group = np.add.reduceat(np.where(lab, 0.0, ww), starts)
    neg_before = np.r_[0.0, np.cumsum(neg_group)[:-1]]
    below = np.repeat(neg_before + neg_group / 2.0, sizes)
    return float((ww[lab] * below[lab]).sum() / (wp * wn))


def mae(pred: np.ndarray, truth: np.ndarray) -> float:
    return float(np.mean(np.abs(np.asarray(pred, np.float64) - np.asarray(truth, np.float64))))


def eval_masks(scene: Scene, frame: GridFrame, sigmas: float = EVAL_SIGMAS) -> np.ndarray:
    """(n_objects, rows, cols) bool: the evaluated pixels around each object."""
    centres = frame.centres()
    radius = scene.robot.reach + sigmas * scene.params.nav_noise_sigma
    out = np.zeros((len(scene.objects),) + frame.shape, dtype=bool)
    for i, o in enumerate(scene.objects):
        out[i] = np.hypot(centres[..., 0] - o.position[0], centres[..., 1] - o.position[1]) <= radius
    return out


def compare(pred: Sequence[np.ndarray], truth: Sequence[np.ndarray], masks: Sequence[np.ndarray]) -> dict[str, float]:
    """AUC (truth >= 0.5) and MAE over the masked pixels of all given heatmap stacks."""
    p = np.concatenate([np.asarray(a)[m] for a, m in zip(pred, masks)])
    t = np.concatenate([np.asarray(a)[m] for a, m in zip(truth, masks)])
    active = (p >= ACTIVE) | (t >= ACTIVE)
    return {
        "auc": auc(p, t >= 0.5),
        "mae": mae(p, t),
        "mae_active": mae(p[active], t[active]) if active.any() else 0.0,
        "pixels": int(p.size),
        "active_pixels": int(active.sum()),
        "positive_fraction": float(np.mean(t >= 0.5)),
    }


class FixedHeatmaps:
    """A FeasibilityModel that returns precomputed heatmaps (to feed `optimise` any model's
    or the Monte-Carlo truth's output on the same frame)."""

    def __init__(self, heat: np.ndarray, name: str = "fixed") -> None:
        self.heat = np.asarray(heat, dtype=np.float32)
        self.name = name

    def heatmaps(self, scene: Scene, frame: GridFrame) -> np.ndarray:
        if self.heat.shape != (len(scene.objects),) + frame.shape:
            raise ValueError(f"FixedHeatmaps: stored shape {self.heat.shape} does not fit the frame {frame.shape}")
        return self.heat


def agreement(a: Sequence[Any], b: Sequence[Any]) -> float:
    """Fraction of positions where two lists of top-1 partitions agree."""
    if not a:
        return float("nan")
    return float(np.mean([x == y for x, y in zip(a, b)]))
