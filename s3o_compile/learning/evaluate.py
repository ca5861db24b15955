"""Metrics of a feasibility model against Monte-Carlo truth: AUC, MAE, top-1 partition.

* AUC for "truth >= 0.5" is the Mann-Whitney statistic (probability that a random positive
  scores above a random negative, ties counting one half), from one sort, with optional
  sample weights;
* MAE is the mean absolute difference of probabilities over the evaluated pixels;
* Brier is the mean squared difference: against an n-trial Monte-Carlo truth it equals the
  Brier score of the model on the truth's own trials less a constant (the trials' variance),
  a proper score, lowest for the true success probability. MAE is not: against a few trials
  per cell it is lowest for their median, 0 wherever success is rarer than 1 - 0.5^(1/n)
  (16 % for 4 trials), so a model that predicts less success than the robot achieves can
  have the lower MAE (docs/robots.md, the PR2);
* partition agreement runs `statespace.optimise` on two sets of heatmaps of the same scene
  and checks whether the top-ranked partitions group the objects the same way.

The evaluated pixels of an object are those within `reach + EVAL_SIGMAS * sigma` of it:
beyond, no landing comes within reach and every model is trivially 0 there, which would
only flatter the MAE. Even so most evaluated pixels are near 0, so the MAE is also given
over the "active" pixels where the truth or the prediction is at least `ACTIVE`.

Per furniture kind (`by_kind`): the same metrics over the objects standing on each kind of
surface (the table id without its `-N` suffix: `bar`, `mid`, `small` in restaurants;
`table`, `counter`, `shelf`, `coffee` in homes), with standard errors from a bootstrap over
objects (pixels of one object are not independent, objects are), and the paired
difference of two models on the same bootstrap draws. `through_wall_masks` splits the
pixels by whether the straight line to the object crosses a mapped obstacle (a wall in a
home): the trained restaurants have none, and that is where the learned model fails.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame

EVAL_SIGMAS = 3.0
ACTIVE = 0.05  # "active" pixels: truth or prediction at least this (the MAE there is not diluted by easy zeros)
BOOTSTRAP = 200  # resamples of the objects for the standard errors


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


def brier(pred: np.ndarray, truth: np.ndarray) -> float:
    """Mean squared difference of probabilities (see the module docstring: a proper score)."""
    return float(np.mean(np.square(np.asarray(pred, np.float64) - np.asarray(truth, np.float64))))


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
        "brier": brier(p, t),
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


def through_wall_masks(scene: Scene, frame: GridFrame, masks: np.ndarray) -> np.ndarray:
    """(n_objects, rows, cols) bool: masked pixels whose segment to the object crosses a
    mapped obstacle's footprint."""
    import shapely
    from shapely.ops import unary_union

    out = np.zeros_like(masks, dtype=bool)
    mapped = [shapely.Polygon(o.corners()) for o in scene.obstacles if o.mapped]  # round ones too
    if not mapped:
        return out
    walls = unary_union(mapped)
    centres = frame.centres()
    for i, obj in enumerate(scene.objects):
        pts = centres[masks[i]]
        ends = np.broadcast_to(np.asarray(obj.position, dtype=float), pts.shape)
        out[i][masks[i]] = shapely.intersects(shapely.linestrings(np.stack([pts, ends], axis=1)), walls)
    return out


def furniture_kind(table_id: str) -> str:
    """`shelf-2` -> `shelf`, `bar` -> `bar`: the kind of surface a generated table id names."""
    return re.sub(r"-\d+$", "", table_id)


def object_kinds(scene: Scene) -> list[str]:
    """The furniture kind under every object of `scene`, in `scene.objects` order."""
    return [furniture_kind(o.table) for o in scene.objects]


def truth_noise_mae(truth: np.ndarray, n_repeats: int) -> float:
    """About what a perfect model's MAE against `n_repeats`-trial truth would be: the mean of
    E|p_hat - p| ~ sqrt(2 / pi) * sd, with sd = sqrt(p_hat (1 - p_hat) / n) (0 where the
    truth is 0 or 1, so an underestimate)."""
    t = np.asarray(truth, dtype=np.float64)
    return float(np.mean(np.sqrt(2.0 / np.pi * t * (1.0 - t) / n_repeats))) if t.size else 0.0


def _metrics(p: np.ndarray, t: np.ndarray) -> tuple[float, float, float]:
    return auc(p, t >= 0.5), mae(p, t), brier(p, t)


def compare_by_kind(
    preds: Mapping[str, Sequence[np.ndarray]],
    truth: Sequence[np.ndarray],
    masks: Sequence[np.ndarray],
    kinds: Sequence[Sequence[str]],
    n_repeats: int,
    baseline: str | None = None,
    resamples: int = BOOTSTRAP,
    seed: int = 0,
) -> dict[str, dict[str, Any]]:
    """Per furniture kind (and `all`): objects, pixels, positives, each model's AUC and MAE with
    bootstrap standard errors, and (given a `baseline` model) every other model's paired
    difference to it. `preds[name][s]`, `truth[s]`, `masks[s]` are a scene's stacks,
    `kinds[s]` its objects' furniture kinds."""
    # one flat pixel vector per object: the unit the bootstrap resamples
    per_obj_t: list[np.ndarray] = []
    per_obj_p: dict[str, list[np.ndarray]] = {name: [] for name in preds}
    obj_kind: list[str] = []
    for s, (t, m) in enumerate(zip(truth, masks)):
        for i in range(len(m)):
            per_obj_t.append(np.asarray(t[i], np.float64)[m[i]])
            obj_kind.append(kinds[s][i])
            for name in preds:
                per_obj_p[name].append(np.asarray(preds[name][s][i], np.float64)[m[i]])
    rng = np.random.default_rng(seed)
    out: dict[str, dict[str, Any]] = {}
    for kind in ["all", *sorted(set(obj_kind))]:
        idx = np.array([j for j, k in enumerate(obj_kind) if kind in ("all", k)], dtype=np.int64)
        t_all = np.concatenate([per_obj_t[j] for j in idx]) if len(idx) else np.zeros(0)
        entry: dict[str, Any] = {
            "objects": int(len(idx)),
            "pixels": int(t_all.size),
            "positive_fraction": float(np.mean(t_all >= 0.5)) if t_all.size else 0.0,
            "truth_noise_mae": truth_noise_mae(t_all, n_repeats),
            "models": {},
        }
        draws = [rng.choice(idx, size=len(idx)) for _ in range(resamples if len(idx) > 1 else 0)]
        boot: dict[str, np.ndarray] = {}
        for name in preds:
            p_all = np.concatenate([per_obj_p[name][j] for j in idx]) if len(idx) else np.zeros(0)
            a, e, b = _metrics(p_all, t_all)
            boot[name] = np.array(
                [
                    _metrics(np.concatenate([per_obj_p[name][j] for j in d]), np.concatenate([per_obj_t[j] for j in d]))
                    for d in draws
                ]
            ).reshape(-1, 3)
            entry["models"][name] = {
                "auc": a,
                "mae": e,
                "brier": b,
                "auc_se": _se(boot[name][:, 0]),
                "mae_se": _se(boot[name][:, 1]),
                "brier_se": _se(boot[name][:, 2]),
            }
        if baseline is not None and baseline in preds:
            base = entry["models"][baseline]
            for name in preds:
                if name == baseline:
                    continue
                m = entry["models"][name]
                diff = boot[name] - boot[baseline]
                m[f"auc_minus_{baseline}"] = m["auc"] - base["auc"]
                m[f"auc_minus_{baseline}_se"] = _se(diff[:, 0])
                m[f"mae_minus_{baseline}"] = m["mae"] - base["mae"]
                m[f"mae_minus_{baseline}_se"] = _se(diff[:, 1])
                m[f"brier_minus_{baseline}"] = m["brier"] - base["brier"]
                m[f"brier_minus_{baseline}_se"] = _se(diff[:, 2])
        out[kind] = entry
    return out


def _se(values: np.ndarray) -> float:
    """Standard deviation of bootstrap replicates (NaN ones, from draws without both classes, left out)."""
    v = np.asarray(values, dtype=np.float64)
    v = v[np.isfinite(v)]
    return float(np.std(v, ddof=1)) if len(v) > 1 else float("nan")
