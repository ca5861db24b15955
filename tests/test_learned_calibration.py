"""Calibration of a robot network's probabilities on held-back pick trials (issue 23):
the fits against known answers, the mapping's monotonicity, and that only weights carrying a
calibration are changed by it."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.learning import DEFAULT_ONNX, calibration
from s3o_compile.learning.dataset import Dataset


def binomial_picks(rng: np.random.Generator, truth, size: int = 20_000, trials: int = 4):
    """Network outputs `p` uniform in logit space and pick outcomes drawn at `truth(p)`."""
    p = 1.0 / (1.0 + np.exp(-rng.uniform(-7.0, 3.0, size)))
    n = np.full(size, trials)
    s = rng.binomial(n, truth(p))
    return p, n, s


def test_platt_recovers_the_logistic_map_the_outcomes_were_drawn_from():
    rng = np.random.default_rng(0)
    a, b = 1.6, -0.8

    def truth(p):
        return 1.0 / (1.0 + np.exp(-(a * np.log(p / (1 - p)) + b)))

    record = calibration.fit("platt", *binomial_picks(rng, truth))
    assert record["method"] == "platt"
    assert abs(record["a"] - a) < 0.05 and abs(record["b"] - b) < 0.1
    assert record["fitted_on"]["bce_after"] < record["fitted_on"]["bce_before"]
    # an already calibrated network keeps its probabilities (a = 1, b = 0 within noise)
    same = calibration.fit("platt", *binomial_picks(rng, lambda p: p))
    assert abs(same["a"] - 1.0) < 0.05 and abs(same["b"]) < 0.1


def test_isotonic_is_the_pooled_adjacent_violators_fit():
    # rates 1/2, 0, 1 at increasing outputs, equal weights: the first two pool to 1/4
    p = np.array([0.1, 0.2, 0.3])
    record = calibration.fit("isotonic", p, np.array([2, 2, 2]), np.array([1, 0, 2]))
    assert record["x"] == [0.1, 0.2, 0.3] and record["y"] == [0.25, 0.25, 1.0]
    got = calibration.apply(record, np.array([0.0, 0.15, 0.25, 0.3, 0.9]))
    np.testing.assert_allclose(got, [0.25, 0.25, 0.625, 1.0, 1.0])


def test_isotonic_lowers_an_overconfident_tail_and_stays_monotone():
    """A network that says 2-5 % where the robot never succeeds is mapped to ~0 there."""
    rng = np.random.default_rng(1)
    p, n, s = binomial_picks(rng, lambda p: np.where(p < 0.05, 0.0, p))
    record = calibration.fit("isotonic", p, n, s)
    x = np.asarray(record["x"])
    assert np.all(np.diff(x) > 0) and np.all(np.diff(record["y"]) >= 0)
    grid = np.linspace(0.0, 1.0, 2001)
    out = calibration.apply(record, grid)
    assert np.all(np.diff(out) >= 0)
    assert out[grid < 0.04].max() < 0.005  # the tail where no pick succeeds
    assert abs(calibration.apply(record, np.array([0.5]))[0] - 0.5) < 0.08  # the rest about as it was


def test_apply_without_a_calibration_is_the_identity_and_keeps_the_dtype():
    probs = np.random.default_rng(2).random((3, 8, 8)).astype(np.float32)
    assert calibration.apply(None, probs) is probs
    out = calibration.apply({"method": "platt", "a": 2.0, "b": 0.0}, probs)
    assert out.dtype == np.float32 and out.shape == probs.shape
    high, low = probs > 0.5, probs < 0.5
    assert np.all(out[high] >= probs[high]) and np.all(out[low] <= probs[low])  # a > 1 sharpens
    with pytest.raises(ValueError, match="both successes and failures"):
        calibration.fit("platt", np.array([0.1, 0.2]), np.array([3, 3]), np.array([0, 0]))
    with pytest.raises(ValueError, match="unknown method"):
        calibration.fit("beta", np.array([0.1, 0.2]), np.array([3, 3]), np.array([0, 3]))


def test_the_shipped_restaurant_network_has_no_calibration():
    """The built-in robot's network (and so every compiled file of the built-in robot) is untouched."""
    card = json.loads(DEFAULT_ONNX.with_name(DEFAULT_ONNX.name + ".json").read_text())
    assert "calibration" not in card["meta"]


def test_training_with_calibrate_stores_the_fit_and_the_learned_model_applies_it(tmp_path: Path):
    pytest.importorskip("torch")
    from s3o_compile.feasibility.learned import LearnedFeasibility
    from s3o_compile.learning.fcn import load_weights
    from s3o_exec.perception_train import train_and_save

    rng = np.random.default_rng(3)
    n_crops, pixels = 10, 16
    trials = rng.integers(0, 3, (n_crops, pixels, pixels)).astype(np.uint8)
    successes = (rng.random(trials.shape) < 0.2).astype(np.uint8) * trials
    data = Dataset(
        rng.integers(0, 255, (n_crops, pixels, pixels, 3)).astype(np.uint8),
        trials,
        successes,
        np.repeat(np.arange(5), 2).astype(np.int64),
        np.tile(np.arange(2), 5).astype(np.int16),
        {"size_m": 1.0, "pixels": pixels, "resolution": 0.0625},
    )
    args = argparse.Namespace(
        epochs=1, batch_size=4, lr=1e-3, train_seed=0, threads=1, val_fraction=0.4, init=None, calibrate="platt"
    )
    train_and_save([data], args, tmp_path / "cal.pt")
    _, meta = load_weights(tmp_path / "cal.pt")
    record = meta["calibration"]
    assert record["method"] == "platt" and record["fitted_on"]["val_scene_seeds"] == [3, 4]
    val = np.isin(data.scene_seed, [3, 4])
    assert record["fitted_on"]["trials"] == int(trials[val].sum())  # fitted on the validation scenes only

    x = np.random.default_rng(4).random((2, 5, pixels, pixels)).astype(np.float32)
    model = LearnedFeasibility(tmp_path / "cal.pt")
    model.load()
    calibrated = model.predict(x)
    model.meta.pop("calibration")  # the same network without its calibration
    raw = model.predict(x)
    assert not np.allclose(calibrated, raw)
    np.testing.assert_allclose(calibrated, calibration.apply(record, raw), rtol=1e-6, atol=1e-7)
    args.val_fraction = 0.0
    from s3o_compile.errors import InputError

    with pytest.raises(InputError, match="--calibrate: needs validation scenes"):
        train_and_save([data], args, tmp_path / "none.pt")


def test_brier_is_proper_against_few_trial_truth_and_mae_is_not():
    """Cells whose robot succeeds 10 % of the time, truth of 4 trials each: the true rate has
    the lowest Brier score, while MAE prefers 0 (the 4-trial median), the reason a model that
    under-predicts success can beat a calibrated one on MAE (docs/robots.md)."""
    from s3o_compile.learning.evaluate import brier, compare, mae

    rng = np.random.default_rng(5)
    truth = rng.binomial(4, 0.1, 200_000) / 4.0
    scores = {q: (mae(np.full_like(truth, q), truth), brier(np.full_like(truth, q), truth)) for q in (0.0, 0.05, 0.1)}
    assert scores[0.0][0] < scores[0.05][0] < scores[0.1][0]  # MAE: lowest for predicting no success
    assert scores[0.1][1] < scores[0.05][1] < scores[0.0][1]  # Brier: lowest for the true rate
    # Brier = the Brier score on the truth's own trials less their variance t (1 - t), averaged over cells
    trials = np.stack([rng.random(50) < 0.3 for _ in range(4)], axis=1)
    t = trials.mean(axis=1)
    p = rng.random(50)
    on_trials = np.mean((p[:, None] - trials) ** 2)
    assert brier(p, t) == pytest.approx(on_trials - np.mean(t * (1 - t)), abs=1e-12)
    got = compare([p.reshape(1, 5, 10)], [t.reshape(1, 5, 10)], [np.ones((1, 5, 10), bool)])
    assert got["brier"] == pytest.approx(brier(p, t)) and got["mae"] == pytest.approx(mae(p, t))
