"""Eq. 1 group terms against a direct pixel-by-pixel computation."""

from __future__ import annotations

import numpy as np
import pytest

from s3o_compile.statespace.scoring import GroupScorer
from s3o_compile.statespace.voronoi import Cells, adjacency
from s3o_compile.world.maps import GridFrame


def make_cells(labels: np.ndarray, n: int) -> Cells:
    frame = GridFrame(0.0, 0.0, 0.1, *labels.shape)
    flat = labels.ravel()
    pixels = tuple(np.flatnonzero(flat == i) for i in range(n))
    return Cells(frame, tuple(f"o{i}" for i in range(n)), labels.astype(np.int16), pixels, adjacency(labels, n))


@pytest.fixture
def setup():
    rng = np.random.default_rng(5)
    labels = np.full((6, 8), -1)
    labels[:, :3] = 0
    labels[:, 3:6] = 1
    labels[:3, 6:] = 2
    heat = rng.random((3, 6, 8))
    return make_cells(labels, 3), heat, labels


def direct(heat, labels, members):
    region = [(r, c) for r in range(labels.shape[0]) for c in range(labels.shape[1]) if labels[r, c] in members]
    w = {p: np.prod([heat[m][p] for m in members]) for p in region}
    total = sum(w.values())
    return [sum(w[p] * heat[m][p] for p in region) / total for m in members], max(
        region, key=lambda p: (w[p], -p[0] * 99 - p[1])
    )


def test_exact_terms_match_direct_sums(setup):
    cells, heat, labels = setup
    scorer = GroupScorer(cells, heat, np.ones(labels.shape, bool))
    for mask, members in ((0b001, [0]), (0b011, [0, 1]), (0b111, [0, 1, 2]), (0b110, [1, 2])):
        g = scorer.group(mask)
        want, rep = direct(heat, labels, members)
        np.testing.assert_allclose(g.terms, want, rtol=1e-12)
        assert divmod(g.representative, labels.shape[1]) == rep
    # singleton = feasibility-weighted mean sum F^2 / sum F
    f = heat[0][labels == 0]
    assert scorer.group(1).terms[0] == pytest.approx((f * f).sum() / f.sum())
    assert scorer.partition_score((0b011, 0b100)) == pytest.approx(
        sum(scorer.group(0b011).terms) + scorer.group(0b100).terms[0]
    )


def test_zero_joint_feasibility_scores_zero(setup):
    cells, heat, labels = setup
    heat = heat.copy()
    heat[0][labels != 0] = 0.0
    heat[1][labels != 1] = 0.0  # disjoint support: no pose serves both
    g = GroupScorer(cells, heat, np.ones(labels.shape, bool)).group(0b011)
    assert g.terms == (0.0, 0.0) and g.joint_max == 0.0


def test_representative_ties_take_smallest_pixel():
    labels = np.zeros((4, 4), int)
    heat = np.zeros((1, 4, 4))
    heat[0, 2, 1] = heat[0, 1, 3] = 0.7
    g = GroupScorer(make_cells(labels, 1), heat, np.ones((4, 4), bool)).group(1)
    assert g.representative == 1 * 4 + 3


def test_sampled_is_seeded_order_free_and_close_to_exact(setup):
    cells, heat, labels = setup
    free = np.ones(labels.shape, bool)
    a = GroupScorer(cells, heat, free, "sampled", samples=20_000, seed=3)
    b = GroupScorer(cells, heat, free, "sampled", samples=20_000, seed=3)
    b.group(0b111)  # different evaluation order
    assert a.group(0b011).terms == b.group(0b011).terms
    exact = GroupScorer(cells, heat, free).group(0b011).terms
    np.testing.assert_allclose(a.group(0b011).terms, exact, atol=0.02)
    with pytest.raises(ValueError):
        GroupScorer(cells, heat, free, "nope")
