"""Beam search quality: on scenes small enough for exact enumeration, the beam (forced by
`limit=0`) must find the exact top-K state spaces. Measured recall (benchmarks/bench_homes.py,
K = 5, width 48, geometric Fea^m): 1.0 on every restaurant and small home tried."""

from __future__ import annotations

import numpy as np
import pytest

from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.scene.home import generate_home
from s3o_compile.statespace.beam import beam_search
from s3o_compile.statespace.candidates import enumerate_exact
from s3o_compile.statespace.optimiser import optimise


def beam_recall(scene, k: int = 5) -> tuple[float, int, int]:
    """(share of the exact top-K found by the beam's top-K, exact candidates, beam candidates)."""
    exact = optimise(scene, k=k, feasibility="geometric")
    assert exact.search == "exact"
    beam = optimise(scene, k=k, feasibility="geometric", limit=0)
    assert beam.search == "beam"
    top = {p.groups for p in exact.partitions}
    found = {p.groups for p in beam.partitions}
    # Ties at the K-th score may swap equal-score partitions: compare the score lists too.
    assert np.allclose([p.score for p in beam.partitions], [p.score for p in exact.partitions], rtol=0, atol=1e-9)
    return len(top & found) / len(top), exact.candidates_total, beam.candidates_total


SCENES = [("restaurant", s, None) for s in range(8)] + [("home", s, 10) for s in range(6)] + [("home", 9, 20)]


@pytest.mark.parametrize("kind, seed, objects", SCENES)
def test_beam_finds_the_exact_top_k(kind: str, seed: int, objects: int | None) -> None:
    scene = generate_restaurant(seed) if kind == "restaurant" else generate_home(seed, objects, rooms=(2, 3))
    recall, n_exact, n_beam = beam_recall(scene)
    assert recall == 1.0
    assert n_beam <= n_exact  # the beam scores a subset of what exact enumeration ranks


def test_beam_misses_what_a_non_additive_score_hides() -> None:
    """The recall test can fail: on a path of 4 sites where only the full merge scores well
    and every partial merge scores worse than singletons, the beam stops at the first level."""
    neighbours = [0b0010, 0b0101, 0b1010, 0b0100]
    full = 0b1111

    def score(partition: tuple[int, ...]) -> float:
        return 10.0 if partition == (full,) else -float(sum(bin(g).count("1") > 1 for g in partition))

    def group_score(g: int) -> float:  # the same score, group by group
        return 10.0 if g == full else -float(bin(g).count("1") > 1)

    exact = enumerate_exact(neighbours)
    assert exact is not None and max(exact, key=score) == (full,)
    scored = beam_search(neighbours, group_score, width=48, keep=1, everything=True).scored
    assert scored is not None and (full,) not in scored
