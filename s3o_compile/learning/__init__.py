"""Learned motion-level feasibility: an FCN over overhead-image crops, trained on DART trials.

`dataset` (crops, input channels, labels, files; numpy), `fcn` (the network, training and
weight files; the project's one torch module), `export` (the one-off ONNX export of the
shipped weights), `learned` (`LearnedFeasibility`, the
compiler's `learned` feasibility model) and `evaluate` (AUC, MAE, partition agreement).
Data generation with DART lives in `s3o_exec.perception_data`, since s3o_compile never
imports the simulator.
"""

from __future__ import annotations

from pathlib import Path

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"
DEFAULT_WEIGHTS = WEIGHTS_DIR / "fcn.pt"
# The same network exported once to ONNX (`python -m s3o_compile.learning.export`), run by
# OpenCV's dnn module so that compiling never imports torch; `fcn.onnx.json` holds the meta.
DEFAULT_ONNX = WEIGHTS_DIR / "fcn.onnx"
# The same network trained on generated restaurants plus homes (model card, "Homes"), for
# scenes with mapped obstacles (walls): `learned-home`, and what `learned` picks for them.
HOME_WEIGHTS = WEIGHTS_DIR / "fcn-home.pt"
HOME_ONNX = WEIGHTS_DIR / "fcn-home.onnx"

__all__ = ["DEFAULT_ONNX", "DEFAULT_WEIGHTS", "HOME_ONNX", "HOME_WEIGHTS", "WEIGHTS_DIR"]
