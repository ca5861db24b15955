"""Motion-level feasibility Fea^m(y, o): the protocol every model implements, and its registry.

A model turns a scene into one heatmap per object over a `GridFrame`: the probability that
the robot, sent to base centre y, lands (with the scene's navigation noise) and picks the
object up. The compiler only ever sees this protocol, so the geometric model, the learned
FCN (`s3o_compile.learning`) and the DART Monte-Carlo model (`s3o_exec.trials`) are
interchangeable. Models other than the built-in `geometric` are plug-ins declared under the
entry-point group `s3o.feasibility`, so that s3o_compile never imports s3o_exec.
"""
from __future__ import annotations

import logging
from importlib.metadata import entry_points
from typing import Any, Protocol, runtime_checkable

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.world.maps import GridFrame
from s3o_compile.scene import Scene

log = logging.getLogger(__name__)

ENTRY_POINT_GROUP = "s3o.feasibility"
BUILTIN = ("geometric",)
# The learned FCN meets the quality bar of issue 6 (AUC 0.9987, MAE 0.011 against DART
# Monte-Carlo truth on 20 held-out scenes; see perception/weights/MODEL_CARD.md).
DEFAULT_FEASIBILITY = "learned"


@runtime_checkable
class FeasibilityModel(Protocol):
    """Fea^m for every object of a scene at once."""

    name: str

    def heatmaps(self, scene: Scene, frame: GridFrame) -> np.ndarray:
        """float32 (n_objects, rows, cols) in [0, 1], objects in `scene.objects` order."""
        ...


def _plugins() -> dict[str, Any]:
    return {ep.name: ep for ep in entry_points(group=ENTRY_POINT_GROUP)}


def available_feasibility() -> list[str]:
    """Names of the installed models (built-in and plug-ins), sorted."""
    return sorted(set(BUILTIN) | set(_plugins()))


def get_feasibility(name: str) -> FeasibilityModel:
    """The model registered under `name`; an `InputError` naming the installed ones otherwise.

    A plug-in entry point may name an instance or a class / factory taking no arguments.
    """
    if name == "geometric":
        from s3o_compile.feasibility.geometric import GeometricFeasibility

        return GeometricFeasibility()
    plugin = _plugins().get(name)
    if plugin is None:
        raise InputError(f"--feasibility: unknown model {name!r} (installed: {', '.join(available_feasibility())})")
    try:
        loaded = plugin.load()
    except ImportError as exc:
        raise InputError(f"--feasibility: model {name!r} is declared but cannot be imported: {exc}") from exc
    # A class satisfies the protocol's attribute check too (class attributes), so test for
    # classes and factories first and only then for a ready instance.
    model = loaded() if isinstance(loaded, type) or not isinstance(loaded, FeasibilityModel) else loaded
    if not isinstance(model, FeasibilityModel):
        raise InputError(f"--feasibility: entry point {name!r} does not provide a FeasibilityModel")
    return model


def check_heatmaps(heat: np.ndarray, scene: Scene, frame: GridFrame, name: str) -> np.ndarray:
    """Validate a model's output (shape, range) so a faulty plug-in fails loudly, not subtly."""
    expected = (len(scene.objects),) + frame.shape
    heat = np.asarray(heat)
    if heat.shape != expected:
        raise ValueError(f"feasibility model {name!r} returned shape {heat.shape}, expected {expected}")
    heat = heat.astype(np.float32, copy=False)
    if not np.isfinite(heat).all() or heat.min(initial=0.0) < -1e-6 or heat.max(initial=0.0) > 1 + 1e-6:
        raise ValueError(f"feasibility model {name!r} returned values outside [0, 1]")
    return np.clip(heat, 0.0, 1.0)


__all__ = ["FeasibilityModel", "available_feasibility", "get_feasibility", "check_heatmaps", "ENTRY_POINT_GROUP"]
