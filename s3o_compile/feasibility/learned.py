"""`learned`: the compiler's feasibility protocol answered by the trained FCN.

For a scene: render the overhead image at the training resolution, crop it around every
object, run one batched forward pass, and resample each crop's probabilities onto the
requested grid (bilinear, `cv2.remap`; 0 outside the crop, which spans more than reach plus
four landing-noise sigmas). The network knows only the robot and noise it was trained
with (recorded in the weights' meta); other values are logged as a warning.
"""
from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from s3o_compile.world.maps import GridFrame
from s3o_compile.scene import Scene
from s3o_compile.learning import DEFAULT_WEIGHTS
from s3o_compile.learning.dataset import crop_images, model_inputs

log = logging.getLogger(__name__)
_TOLERANCE = 1e-6


class LearnedFeasibility:
    """Fea^m from the shipped (or a given) FCN weight file; loads torch on first use.

    `name` is an instance attribute on purpose: the registry treats an entry-point target
    that already satisfies the protocol as an instance, and a class attribute would make the
    class itself pass that check."""

    name: str

    def __init__(self, weights: str | Path | None = None) -> None:
        self.name = "learned"
        self.weights = Path(weights) if weights is not None else DEFAULT_WEIGHTS
        self._model: Any = None
        self.meta: dict[str, Any] = {}

    def _load(self) -> Any:
        if self._model is None:
            from s3o_compile.learning.fcn import load_weights

            self._model, self.meta = load_weights(self.weights)
        return self._model

    def crop_probabilities(self, scene: Scene) -> np.ndarray:
        """(n_objects, P, P) float32: the network's output on each object's crop."""
        from s3o_compile.learning.fcn import predict

        model = self._load()
        self._check_robot(scene)
        crops = crop_images(scene, int(self.meta["pixels"]), float(self.meta["size_m"]), float(self.meta["resolution"]))
        return predict(model, model_inputs(crops, float(self.meta["size_m"])))

    def heatmaps(self, scene: Scene, frame: GridFrame) -> np.ndarray:
        heat = np.zeros((len(scene.objects),) + frame.shape, dtype=np.float32)
        if not scene.objects:
            return heat
        probs = self.crop_probabilities(scene)
        for i, obj in enumerate(scene.objects):
            _paste_crop(heat[i], frame, probs[i], obj.position, float(self.meta["size_m"]))
        # Quantise to 1/4096: float32 convolutions may differ in their last bits between CPU
        # instruction sets, and compiled files must not change with the machine.
        return np.clip(np.round(heat * QUANTUM) / QUANTUM, 0.0, 1.0).astype(np.float32)

    def _check_robot(self, scene: Scene) -> None:
        trained = self.meta.get("robot", {})
        now = {"reach": scene.robot.reach, "radius": scene.robot.radius, "nav_noise_sigma": scene.params.nav_noise_sigma}
        off = [k for k, v in now.items() if k in trained and abs(float(trained[k]) - v) > _TOLERANCE]
        if off:
            log.warning("%s: learned feasibility was trained for %s, scene has %s", scene.name,
                        {k: trained[k] for k in off}, {k: now[k] for k in off})


QUANTUM = 4096.0


def _paste_crop(out: np.ndarray, frame: GridFrame, prob: np.ndarray, center: tuple[float, float], size_m: float) -> None:
    """Resample a crop's probabilities (P, P) onto the frame's pixel centres near `center`."""
    pixels = prob.shape[0]
    s = size_m / pixels
    half = size_m / 2.0
    r_lo, c_lo = frame.to_pixel(np.array([center[0] - half, center[1] + half]))
    r_hi, c_hi = frame.to_pixel(np.array([center[0] + half, center[1] - half]))
    r0, r1 = max(int(r_lo), 0), min(int(r_hi) + 1, frame.rows)
    c0, c1 = max(int(c_lo), 0), min(int(c_hi) + 1, frame.cols)
    if r0 >= r1 or c0 >= c1:
        return
    xs = frame.x_min + (np.arange(c0, c1) + 0.5) * frame.resolution
    ys = frame.y_max - (np.arange(r0, r1) + 0.5) * frame.resolution
    # crop coordinates whose integer values are pixel centres (OpenCV's convention)
    u = ((xs - center[0]) / s + pixels / 2.0 - 0.5).astype(np.float32)
    v = ((center[1] - ys) / s + pixels / 2.0 - 0.5).astype(np.float32)
    map_x = np.broadcast_to(u[None, :], (len(v), len(u))).copy()
    map_y = np.broadcast_to(v[:, None], (len(v), len(u))).copy()
    window = cv2.remap(prob.astype(np.float32), map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0.0)
    inside = (np.abs(xs[None, :] - center[0]) <= half) & (np.abs(ys[:, None] - center[1]) <= half)
    out[r0:r1, c0:c1] = np.where(inside, window, 0.0)

