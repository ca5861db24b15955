"""GROP's feasibility-proportional sampling, against the distribution it should draw from."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from s3o_ground.samplers import draw_indices, grop
from s3o_ground.utility import PopulationUtility


def test_draw_is_proportional_to_the_weights_and_never_leaves_their_support():
    weights = np.array([[0.0, 0.1, 0.2], [0.3, 0.0, 0.4]])
    n = 40_000
    freq = np.bincount(draw_indices(np.random.default_rng(0), weights, n), minlength=weights.size) / n
    assert freq[0] == 0 and freq[4] == 0
    assert np.allclose(freq, weights.ravel() / weights.sum(), atol=0.01)  # binomial s.d. <= 0.0025


def test_grop_draws_each_visit_in_proportion_to_the_joint_feasibility_of_its_objects():
    rng = np.random.default_rng(1)
    heat = rng.random((3, 4, 5)).astype(np.float32)  # 3 objects on a 4 x 5 grid
    heat[1, 0, :] = 0.0  # object b can never be picked from the top row
    region_a = np.zeros((4, 5), dtype=bool)
    region_a[:, :2] = True
    region_bc = ~region_a
    ids = ["a", "b", "c"]
    drawn = []

    def evaluate_pixels(pix: np.ndarray) -> PopulationUtility:
        drawn.append(pix)
        p, v = pix.shape
        return PopulationUtility(np.zeros(p), np.zeros(p), pix, np.zeros((p, v, 2)), np.zeros((p, 3)), np.zeros(p))

    ctx = SimpleNamespace(heat=heat, object_index=ids.index, site_index=ids.index)
    visits = [SimpleNamespace(objects=("a",), sites=("a",)), SimpleNamespace(objects=("b", "c"), sites=("b", "c"))]
    obj = SimpleNamespace(
        ctx=ctx,
        sequence=SimpleNamespace(visits=visits),
        regions=[SimpleNamespace(mask=region_a), SimpleNamespace(mask=region_bc)],
        evaluate_pixels=evaluate_pixels,
    )
    n = 60_000
    grop(obj, np.random.default_rng(2), n)
    (pix,) = drawn
    assert pix.shape == (n, 2)
    for visit, want in enumerate([heat[0] * region_a, heat[1] * heat[2] * region_bc]):
        freq = np.bincount(pix[:, visit], minlength=want.size) / n
        assert not freq[want.ravel() == 0].any()
        assert np.allclose(freq, want.ravel() / want.sum(), atol=0.008)  # s.d. <= 0.002
