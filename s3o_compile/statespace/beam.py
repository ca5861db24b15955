"""The beam search over connected partitions, for scenes with too many to enumerate.

Merging search from the Voronoi partition (all singletons): each level merges two touching
groups of every beam member, the `width` best new partitions form the next beam, and it stops
when a level has nothing that would enter the `keep` best seen so far (merging only coarsens,
so further levels rarely recover). Scores are Eq. 1 sums: a partition's score is the
left-to-right float sum of its groups' scores in canonical order.

Bounded work per candidate, so that 500 objects compile in seconds: a level's partitions all
have the same number of groups (one fewer than the level before), so duplicates can only
occur within a level. A candidate is known there by a key, the XOR of its groups' hashes
(updated in O(1) per merge; bytes hashes, randomised per process, which changes only which
pairs get compared): on an equal key the two candidates' merged (non-singleton) groups are
compared, so an unequal pair that shares a key is still kept apart. Full partitions are
built only for the beam, the best, and the ties at their cut. A member's candidates are scored
together with numpy (`_merged_sums`), bit for bit the sum of the partition they stand for.
"""

from __future__ import annotations

import functools
import operator
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from s3o_compile.statespace.candidates import Grouping, Viable, bits, partition_sum, singletons

GroupScore = Callable[[int], float]  # the Eq. 1 score of one group (bitmask)


@dataclass(frozen=True)
class Beam:
    """What the search scored: how many partitions, the `keep` best (score descending, then
    groups) with their scores, and, when asked for, every partition with its score."""

    count: int
    best: tuple[tuple[Grouping, float], ...]
    scored: dict[Grouping, float] | None = None


def beam_search(
    neighbours: Sequence[int],
    group_score: GroupScore,
    width: int,
    keep: int = 5,
    viable: Viable | None = None,
    everything: bool = False,
) -> Beam:
    """Beam search (see module docstring); `everything` also returns every scored partition."""
    n = len(neighbours)
    first = singletons(n)
    values = np.array([group_score(g) for g in first], dtype=np.float64)
    first_score = partition_sum(values.tolist())
    best: list[tuple[Grouping, float]] = [(first, first_score)]
    scored = {first: first_score} if everything else None
    count = 1
    edges = _edges(neighbours)
    usable: dict[int, bool] = {}  # viable(union), asked once per union
    zobrist: dict[int, int] = {}  # a hash per group: a partition's key is the XOR over its groups
    beam = [_Member(first, np.arange(n), values, _key(zobrist, first), frozenset())]
    while beam:
        found: dict[int, int] = {}  # key -> row of the first partition with that key
        collided: dict[frozenset[int], int] = {}  # partitions whose key an unequal one took first
        origin: list[tuple[int, int, int]] = []  # (beam member, a, b) of each new partition
        sums: list[np.ndarray] = []
        for index, member in enumerate(beam):
            partition = member.groups
            rows: list[tuple[int, int, float]] = []
            for a, b in _touching_pairs(edges, member.owner, n):
                ga, gb = partition[a], partition[b]
                union = ga | gb
                if viable is not None:
                    ok = usable.get(union)
                    if ok is None:
                        ok = usable[union] = viable(union)
                    if not ok:
                        continue
                key = member.key ^ _hash(zobrist, ga) ^ _hash(zobrist, gb) ^ _hash(zobrist, union)
                first_row = found.get(key)
                if first_row is not None:  # the same partition, or (rarely) an equal key: compare
                    mine = _merged_set(member, ga, gb)
                    theirs = beam[origin[first_row][0]]
                    ta, tb = origin[first_row][1:]
                    if mine == _merged_set(theirs, theirs.groups[ta], theirs.groups[tb]) or mine in collided:
                        continue
                    collided[mine] = len(origin)
                else:
                    found[key] = len(origin)
                origin.append((index, a, b))
                rows.append((a, b, group_score(union)))
            if rows:
                sums.append(_merged_sums(member.values, rows))
        if not origin:
            break
        scores = np.concatenate(sums)
        count += len(origin)
        threshold = best[-1][1] if len(best) >= keep else -float("inf")
        top = _best_rows(scores, max(width, keep), functools.partial(_merged_row, beam, origin))
        if scored is not None:
            scored.update((_merged_row(beam, origin, row), float(scores[row])) for row in range(len(origin)))
        best = sorted(best + [(p, v) for _, p, v in top[:keep]], key=lambda ps: (-ps[1], ps[0]))[:keep]
        if top[0][2] <= threshold:
            break
        beam = [_child(beam[origin[row][0]], *origin[row][1:], group_score, zobrist) for row, _, _ in top[:width]]
    return Beam(count, tuple(best), scored)


@dataclass(frozen=True)
class _Member:
    """A beam member: its groups, each site's group index, its group scores, its key."""

    groups: Grouping
    owner: np.ndarray
    values: np.ndarray
    key: int
    merged: frozenset[int]  # its non-singleton groups: what identifies it within its level


def _hash(zobrist: dict[int, int], group: int) -> int:
    found = zobrist.get(group)
    if found is None:
        found = zobrist[group] = hash(group.to_bytes((group.bit_length() + 7) // 8, "little"))
    return found


def _key(zobrist: dict[int, int], partition: Grouping) -> int:
    return functools.reduce(operator.xor, (_hash(zobrist, g) for g in partition), 0)


def _child(parent: _Member, a: int, b: int, group_score: GroupScore, zobrist: dict[int, int]) -> _Member:
    """The member made by merging groups a < b of `parent`: the union takes a's place (its
    score a's value), b's entry is dropped, the sites of b and the later groups renumbered."""
    ga, gb = parent.groups[a], parent.groups[b]
    owner = parent.owner.copy()
    owner[owner == b] = a
    owner[owner > b] -= 1
    values = np.delete(parent.values, b)
    values[a] = group_score(ga | gb)
    key = parent.key ^ _hash(zobrist, ga) ^ _hash(zobrist, gb) ^ _hash(zobrist, ga | gb)
    return _Member(_merged(parent.groups, a, b), owner, values, key, _merged_set(parent, ga, gb))


def _merged_set(member: _Member, ga: int, gb: int) -> frozenset[int]:
    return member.merged.difference((ga, gb)).union((ga | gb,))


def _merged(p: Grouping, a: int, b: int) -> Grouping:
    return p[:a] + (p[a] | p[b],) + p[a + 1 : b] + p[b + 1 :]  # b > a: the union keeps a's place


def _merged_row(beam: list[_Member], origin: list[tuple[int, int, int]], row: int) -> Grouping:
    index, a, b = origin[row]
    return _merged(beam[index].groups, a, b)


def _merged_sums(values: np.ndarray, rows: list[tuple[int, int, float]]) -> np.ndarray:
    """Per (a, b, union score): the left-to-right sum of `values` with values[a] replaced by
    the union's score and values[b] by 0.0, which is exactly the float sum over the merged
    partition's groups in canonical order (adding 0.0 changes no sum)."""
    a = np.array([r[0] for r in rows])
    b = np.array([r[1] for r in rows])
    grid = np.tile(values, (len(rows), 1))
    at = np.arange(len(rows))
    grid[at, a] = [r[2] for r in rows]
    grid[at, b] = 0.0
    return np.add.accumulate(grid, axis=1)[:, -1]  # accumulate: sequential by definition


def _best_rows(scores: np.ndarray, n: int, build: Callable[[int], Grouping]) -> list[tuple[int, Grouping, float]]:
    """The n best rows as (row, partition, score), by score descending then partition: only
    the rows at or above the n-th best score are built (ties at the cut decided by partition)."""
    if len(scores) > n:
        cut = np.partition(scores, len(scores) - n)[len(scores) - n]
        rows = np.flatnonzero(scores >= cut)
    else:
        rows = np.arange(len(scores))
    ranked = sorted(((int(r), build(int(r)), float(scores[r])) for r in rows), key=lambda rps: (-rps[2], rps[1]))
    return ranked[:n]


def _edges(neighbours: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """The directed edges (i, j) of the site graph, j in neighbours[i], as two index arrays."""
    src, dst = [], []
    for i, near in enumerate(neighbours):
        for j in bits(near & ~(1 << i)):
            src.append(i)
            dst.append(j)
    return np.array(src, dtype=np.int64), np.array(dst, dtype=np.int64)


def _touching_pairs(edges: tuple[np.ndarray, np.ndarray], owner: np.ndarray, n: int) -> list[tuple[int, int]]:
    """Index pairs a < b of groups such that a site of group a has a neighbour in group b,
    ascending (the order in which a scan of every pair would meet them)."""
    a, b = owner[edges[0]], owner[edges[1]]
    code = np.unique(a[a < b] * n + b[a < b])
    return list(zip((code // n).tolist(), (code % n).tolist()))
