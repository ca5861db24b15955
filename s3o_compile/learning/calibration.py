"""Post-hoc calibration of a network's probabilities on held-back pick trials.

A network trained by BCE on a robot's picks is calibrated on the crops it was fitted to, not
necessarily on scenes it never saw: fine-tuned on a few hundred crops, it keeps small
probabilities wherever the picks it saw were rare, also where a robot never succeeds.
Calibration maps its output through a monotone function fitted to the trial outcomes of the
validation scenes that training held out (`s3o perception train` holds out each dataset's
last scenes), i.e. to data the weights were not fitted to:

* `platt` (Platt 1999): p' = sigmoid(a * logit(p) + b), `a` and `b` by maximum binomial
  likelihood; strictly increasing, so it never changes how cells rank (AUC);
* `isotonic` (Zadrozny & Elkan 2002): the non-decreasing step function of least weighted
  squared error (the pool-adjacent-violators fit, `scipy.optimize.isotonic_regression`),
  interpolated linearly between the ends of its steps; it may tie cells the network ranked.

The fit is stored in the weights' meta as `calibration` (method, parameters, what it was
fitted on) and applied by `LearnedFeasibility` to every forward pass; weights without it
(the shipped restaurant and home networks) are used as they are.
"""

from __future__ import annotations

from typing import Any

import numpy as np

METHODS = ("platt", "isotonic")
_EPS = 1e-6


def sampled_pixels(probs: np.ndarray, trials: np.ndarray, successes: np.ndarray) -> tuple[np.ndarray, ...]:
    """Flat (p, n, s) over the pixels that hold at least one trial."""
    n = np.asarray(trials, dtype=np.float64).ravel()
    keep = n > 0
    p = np.asarray(probs, dtype=np.float64).ravel()[keep]
    s = np.asarray(successes, dtype=np.float64).ravel()[keep]
    return p, n[keep], s


def fit(method: str, probs: np.ndarray, trials: np.ndarray, successes: np.ndarray) -> dict[str, Any]:
    """The calibration record of `method` fitted to the pick outcomes (`trials`, `successes`
    per pixel) at the network's probabilities `probs` (same shape)."""
    p, n, s = sampled_pixels(probs, trials, successes)
    if not n.size or s.sum() <= 0 or s.sum() >= n.sum():
        raise ValueError("calibration: the trials need both successes and failures")
    fitted = {"platt": _fit_platt, "isotonic": _fit_isotonic}
    if method not in fitted:
        raise ValueError(f"calibration: unknown method {method!r} (one of {', '.join(METHODS)})")
    record = fitted[method](p, n, s)
    after = apply(record, p)
    record["fitted_on"] = {
        "pixels": int(n.size),
        "trials": int(n.sum()),
        "successes": int(s.sum()),
        "bce_before": round(_bce(p, n, s), 6),
        "bce_after": round(_bce(after, n, s), 6),
    }
    return record


def apply(calibration: dict[str, Any] | None, probs: np.ndarray) -> np.ndarray:
    """`probs` mapped through the calibration (unchanged without one), same shape and dtype."""
    probs = np.asarray(probs)
    if not calibration:
        return probs
    p = probs.astype(np.float64)
    if calibration["method"] == "platt":
        z = _logit(p)
        out = 1.0 / (1.0 + np.exp(-(float(calibration["a"]) * z + float(calibration["b"]))))
    elif calibration["method"] == "isotonic":
        out = np.interp(p, np.asarray(calibration["x"], float), np.asarray(calibration["y"], float))
    else:
        raise ValueError(f"calibration: unknown method {calibration['method']!r}")
    return np.clip(out, 0.0, 1.0).astype(probs.dtype)


def _logit(p: np.ndarray) -> np.ndarray:
    p = np.clip(p, _EPS, 1.0 - _EPS)
    return np.log(p) - np.log1p(-p)


def _bce(p: np.ndarray, n: np.ndarray, s: np.ndarray) -> float:
    q = np.clip(p, _EPS, 1.0 - _EPS)
    return float(-(s * np.log(q) + (n - s) * np.log1p(-q)).sum() / n.sum())


def _fit_platt(p: np.ndarray, n: np.ndarray, s: np.ndarray) -> dict[str, Any]:
    """Newton's method on the binomial log-likelihood of (a, b): convex, a few steps."""
    z = _logit(p)
    theta = np.array([1.0, 0.0])
    for _ in range(100):
        q = 1.0 / (1.0 + np.exp(-(theta[0] * z + theta[1])))
        r = s - n * q  # d loglik / d eta
        grad = np.array([(r * z).sum(), r.sum()])
        w = n * q * (1.0 - q)
        hess = np.array([[(w * z * z).sum(), (w * z).sum()], [(w * z).sum(), w.sum()]]) + 1e-9 * np.eye(2)
        step = np.linalg.solve(hess, grad)
        theta = theta + step
        if np.abs(step).max() < 1e-10:
            break
    return {"method": "platt", "a": round(float(theta[0]), 6), "b": round(float(theta[1]), 6)}


def _fit_isotonic(p: np.ndarray, n: np.ndarray, s: np.ndarray) -> dict[str, Any]:
    from scipy.optimize import isotonic_regression

    # one point per distinct probability (ties pooled), so no step splits equal inputs
    values, inverse = np.unique(p, return_inverse=True)
    trials = np.bincount(inverse, weights=n)
    rate = np.bincount(inverse, weights=s) / trials
    res = isotonic_regression(rate, weights=trials, increasing=True)
    starts = np.asarray(res.blocks[:-1])
    ends = np.asarray(res.blocks[1:]) - 1
    level = np.asarray(res.x)[starts]
    # knots at both ends of every step (one where a step holds a single input)
    x = np.round(np.stack([values[starts], values[ends]], axis=1).ravel(), 7)
    y = np.round(np.repeat(level, 2), 7)
    keep = np.r_[True, np.diff(x) > 0]  # np.interp needs increasing knots
    return {"method": "isotonic", "x": x[keep].tolist(), "y": y[keep].tolist()}


__all__ = ["METHODS", "apply", "fit", "sampled_pixels"]
