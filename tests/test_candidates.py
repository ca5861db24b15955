"""Connected set partitions: exact enumeration against brute force, limit, beam search."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from s3o_compile.statespace.beam import beam_search
from s3o_compile.statespace.candidates import (
    bits,
    canonical,
    connected_partitions,
    connected_subsets,
    enumerate_exact,
    singletons,
)


def masks(adj: np.ndarray) -> tuple[int, ...]:
    return tuple(sum(1 << int(j) for j in np.flatnonzero(row)) for row in adj)


def random_graph(n: int, p: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    a = np.triu(rng.random((n, n)) < p, 1)
    return a | a.T


def is_connected(group: list[int], adj: np.ndarray) -> bool:
    seen, todo = {group[0]}, [group[0]]
    while todo:
        v = todo.pop()
        for w in group:
            if adj[v, w] and w not in seen:
                seen.add(w)
                todo.append(w)
    return len(seen) == len(group)


def set_partitions(items: list[int]):
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for part in set_partitions(rest):
        yield [[first]] + part
        for i in range(len(part)):
            yield part[:i] + [[first] + part[i]] + part[i + 1 :]


def brute(adj: np.ndarray) -> set[tuple[int, ...]]:
    out = set()
    for part in set_partitions(list(range(len(adj)))):
        if all(is_connected(g, adj) for g in part):
            out.add(canonical([sum(1 << i for i in g) for g in part]))
    return out


@pytest.mark.parametrize("n,p,seed", [(n, p, s) for n in range(1, 8) for p in (0.3, 0.6) for s in range(3)])
def test_connected_partitions_match_brute_force(n, p, seed):
    adj = random_graph(n, p, seed)
    found = list(connected_partitions(masks(adj)))
    assert len(found) == len(set(found))  # each exactly once
    assert set(found) == brute(adj)
    assert singletons(n) in found


def test_counts_on_known_graphs():
    bell = [1, 2, 5, 15, 52, 203, 877]
    for n in range(1, 8):
        full = ~np.eye(n, dtype=bool)
        assert len(list(connected_partitions(masks(full)))) == bell[n - 1]
        path = np.zeros((n, n), dtype=bool)
        path[np.arange(n - 1), np.arange(1, n)] = True
        assert len(list(connected_partitions(masks(path | path.T)))) == 2 ** (n - 1)


def test_connected_subsets_match_brute_force():
    adj = random_graph(7, 0.4, 11)
    nb = masks(adj)
    allowed = 0b1111011
    for v in bits(allowed):
        got = list(connected_subsets(nb, v, allowed))
        want = {
            sum(1 << i for i in c)
            for r in range(1, 8)
            for c in itertools.combinations(bits(allowed), r)
            if v in c and is_connected(list(c), adj)
        }
        assert len(got) == len(set(got)) and set(got) == want


def test_limit_switches_off_exact():
    full = masks(~np.eye(8, dtype=bool))  # Bell(8) = 4140
    assert enumerate_exact(full, limit=4140) is not None
    assert enumerate_exact(full, limit=4139) is None


def test_beam_search_finds_the_best_and_stays_connected():
    adj = random_graph(8, 0.5, 3)
    nb = masks(adj)
    rng = np.random.default_rng(0)
    value = {}

    def group_score(g):
        return value.setdefault(g, float(rng.random()) * len(bits(g)))

    def score(partition):  # additive over groups, like Eq. 1
        total = 0.0
        for g in partition:
            total += group_score(g)
        return total

    everything = brute(adj)
    found = beam_search(nb, group_score, width=10_000, keep=len(everything), everything=True)
    seen = found.scored
    assert seen is not None and found.count == len(seen)
    assert [p for p, _ in found.best] == sorted(seen, key=lambda p: (-seen[p], p))  # keep = all: all, ranked
    assert all(seen[p] == score(p) for p in seen)  # the beam's sums are the partitions' own, bit for bit
    assert singletons(8) in seen
    assert set(seen) <= everything
    assert len(seen) == len(set(seen))
    best = max(everything, key=lambda p: (score(p), p))  # the brute-force optimum
    assert best in seen and max(score(p) for p in seen) == score(best)
    assert set(seen) == everything  # a beam this wide with keep = all never stops early
