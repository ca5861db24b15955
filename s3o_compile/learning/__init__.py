"""Learned motion-level feasibility: an FCN over overhead-image crops, trained on DART trials.

`dataset` (crops, input channels, labels, files; numpy), `fcn` (the network, training and
weight files; the project's one torch module), `learned` (`LearnedFeasibility`, the
compiler's `learned` feasibility model) and `evaluate` (AUC, MAE, partition agreement).
Data generation with DART lives in `s3o_exec.perception_data`, since s3o_compile never
imports the simulator.
"""
from __future__ import annotations

from pathlib import Path

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"
DEFAULT_WEIGHTS = WEIGHTS_DIR / "fcn.pt"

__all__ = ["DEFAULT_WEIGHTS", "WEIGHTS_DIR"]
