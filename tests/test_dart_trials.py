"""Trial runner and Monte-Carlo feasibility: determinism across processes, agreement with
the compiler's geometric model on clearly feasible / infeasible cells."""

from __future__ import annotations

import numpy as np
from scipy.ndimage import binary_erosion

from s3o_compile.feasibility.geometric import GeometricFeasibility
from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame
from s3o_exec.trials import monte_carlo_feasibility, trials

from .test_dart_exec import scene_doc


def _scene(sigma=0.0):
    return Scene.from_json(scene_doc(chairs=[("c1", [3.6, 3.45]), ("c2", [4.5, 2.3])], sigma=sigma))


def test_counts_identical_across_runs_and_worker_processes():
    scene = _scene(sigma=0.177)
    bases = np.column_stack([np.linspace(3.0, 3.8, 12), np.linspace(2.2, 3.8, 12)])
    one = trials(scene, "cup", bases, 8, seed=11)
    again = trials(scene, "cup", bases, 8, seed=11)
    two = trials(scene, "cup", bases, 8, seed=11, workers=2)
    assert one.dtype.kind == "i" and one.shape == (12,)
    assert np.array_equal(one, again) and np.array_equal(one, two)
    assert 0 < one.sum() < 12 * 8


def test_agrees_with_geometric_model_on_clear_cells():
    scene = _scene(sigma=0.0)
    frame = GridFrame.for_scene(scene, 0.05)
    mask = GeometricFeasibility().success_mask(scene, frame, scene.object("cup").position)
    clear_in = binary_erosion(mask, iterations=2)  # two pixels away from any boundary
    clear_out = binary_erosion(~mask, iterations=2)
    centres = frame.centres()
    near = np.hypot(centres[..., 0] - 4.2, centres[..., 1] - 3.0) <= 1.3
    pts_in, pts_out = centres[clear_in & near], centres[clear_out & near]
    assert len(pts_in) > 50 and len(pts_out) > 200
    p_in = monte_carlo_feasibility(scene, "cup", pts_in, 1, seed=0)
    p_out = monte_carlo_feasibility(scene, "cup", pts_out, 1, seed=0)
    assert p_in.min() == 1.0 and p_out.max() == 0.0


def test_noise_blurs_success_like_the_geometric_heatmap():
    scene = _scene(sigma=0.177)
    frame = GridFrame.for_scene(scene, 0.05)
    heat = GeometricFeasibility().heatmaps(scene, frame)[0]
    rows, cols = np.nonzero(heat > 0.05)
    pick = np.linspace(0, len(rows) - 1, 40).astype(int)
    pts = frame.to_world(rows[pick], cols[pick])
    p = monte_carlo_feasibility(scene, "cup", pts, 200, seed=1)
    # 200 repeats: binomial s.d. <= 0.035; allow the rasterisation of both models on top
    assert np.abs(p - heat[rows[pick], cols[pick]]).mean() < 0.05
