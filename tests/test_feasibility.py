"""Geometric Fea^m against independent shapely / scipy computations; the model registry."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage
from shapely.geometry import LineString

from s3o_compile.errors import InputError
from s3o_compile.feasibility import FeasibilityModel, available_feasibility, get_feasibility
from s3o_compile.feasibility.geometric import GeometricFeasibility
from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame, true_map


def room(sigma: float = 0.0, chair=(3.0, 3.05)) -> Scene:
    return Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "fea-room",
            "workspace": {"min": [0.0, 0.0], "max": [6.0, 4.4]},
            "robot": {"start": [0.6, 0.6, 0.0]},
            "tables": [{"id": "t1", "center": [3.0, 2.2], "size": [1.2, 0.8], "yaw": 0.0, "height": 0.75}],
            "obstacles": [{"id": "chair", "center": list(chair), "size": [0.45, 0.45], "yaw": 0.3, "height": 0.9}],
            "objects": [{"id": "cup", "position": [3.0, 2.45]}, {"id": "far", "position": [3.5, 1.9]}],
            "params": {"nav_noise_sigma": sigma},
        }
    )


def independent_mask(scene: Scene, frame: GridFrame, position) -> np.ndarray:
    blocked = true_map(scene, frame.resolution).blocked
    centres = frame.centres()
    near = np.hypot(centres[..., 0] - position[0], centres[..., 1] - position[1]) <= scene.robot.reach
    out = np.zeros(frame.shape, bool)
    chairs = [o.footprint() for o in scene.obstacles]
    for r, c in zip(*np.nonzero(near & ~blocked)):
        seg = LineString([tuple(centres[r, c]), tuple(position)])
        out[r, c] = not any(seg.intersects(p) for p in chairs)
    return out


def test_noise_free_heatmap_is_the_independent_success_mask():
    scene = room(sigma=0.0)
    frame = GridFrame.for_scene(scene)
    heat = GeometricFeasibility().heatmaps(scene, frame)
    assert heat.dtype == np.float32 and heat.shape == (2,) + frame.shape
    for i, obj in enumerate(scene.objects):
        want = independent_mask(scene, frame, obj.position)
        assert want.sum() > 50
        np.testing.assert_array_equal(heat[i] > 0.5, want)
        assert set(np.unique(heat[i])) <= {0.0, 1.0}


def test_chair_casts_a_shadow_but_the_table_does_not():
    scene = room(sigma=0.0)
    frame = GridFrame.for_scene(scene)
    heat = GeometricFeasibility().heatmaps(scene, frame)[0]
    # north of the cup, beside the chair: the segment to the cup crosses the chair
    behind = frame.sample(heat, np.array([[3.0, 3.35], [3.1, 3.4]]))
    assert (behind == 0).all()
    # south of the table: the arm reaches over the table top (0.45 + 0.4 + 0.1 < reach)
    assert frame.sample(heat, np.array([[3.0, 1.5]]))[0] == 1.0
    # without the chair the north side is feasible
    open_scene = room(sigma=0.0, chair=(0.5, 3.9))
    assert GeometricFeasibility().heatmaps(open_scene, frame)[0][frame.to_pixel(np.array([3.0, 3.35]))] == 1.0


def test_noise_is_a_gaussian_blur_of_the_mask():
    scene = room(sigma=0.177)
    frame = GridFrame.for_scene(scene)
    heat = GeometricFeasibility().heatmaps(scene, frame)
    assert 0.0 <= heat.min() and heat.max() <= 1.0
    for i, obj in enumerate(scene.objects):
        mask = independent_mask(scene, frame, obj.position).astype(float)
        want = ndimage.gaussian_filter(mask, 0.177 / frame.resolution, mode="constant", truncate=4.0)
        np.testing.assert_allclose(heat[i], want, atol=2e-3)
        assert heat[i].max() < 1.0  # noise always costs something


def test_registry_and_unknown_model():
    model = get_feasibility("geometric")
    assert isinstance(model, FeasibilityModel) and model.name == "geometric"
    assert "geometric" in available_feasibility()
    with pytest.raises(InputError, match="available: .*geometric"):
        get_feasibility("no-such-model")


def test_plugin_entry_point(monkeypatch):
    import s3o_compile.feasibility as fea

    class Flat:
        name = "flat"

        def heatmaps(self, scene, frame):
            return np.full((len(scene.objects),) + frame.shape, 0.5, np.float32)

    class EP:
        name = "flat"

        def load(self):
            return Flat

    monkeypatch.setattr(fea, "_plugins", lambda: {"flat": EP()})
    assert get_feasibility("flat").name == "flat"
    assert "flat" in available_feasibility()
