"""Candidate state spaces: groupings of the objects into groups connected in the adjacency graph.

A group is a bitmask over site indices; a `Grouping` is the tuple of its groups sorted by
their lowest bit (so the same grouping always has the same key). It is the search's compact
form of a partition of the objects; `statespace.optimiser.Partition` is the full stage
boundary (locations, regions, scores) built from the kept ones. Every connected
partition is enumerated exactly while there are at most `limit` of them; past that a beam
search merges adjacent groups, best score first. The plain Voronoi partition (all
singletons) is a candidate in both cases.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

Viable = Callable[[int], bool]  # may a group (bitmask) be one location?
Grouping = tuple[int, ...]  # groups as bitmasks, sorted by lowest set bit

DEFAULT_LIMIT = 20_000
DEFAULT_BEAM_WIDTH = 48


def bits(mask: int) -> list[int]:
    """Indices of the set bits, ascending."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


def canonical(groups: Sequence[int]) -> Grouping:
    return tuple(sorted(groups, key=lambda g: g & -g))


def singletons(n: int) -> Grouping:
    return tuple(1 << i for i in range(n))


def connected_subsets(neighbours: Sequence[int], v: int, allowed: int) -> Iterator[int]:
    """Every connected subset of the graph induced on `allowed` that contains `v`, each once.

    The classic extension-set recursion: grow S by one candidate w of its extension set X,
    and forbid the candidates tried before w in the sibling branches.
    """

    def grow(s: int, ext: int, forbidden: int) -> Iterator[int]:
        yield s
        while ext:
            w = ext & -ext
            ext ^= w
            wi = w.bit_length() - 1
            new_ext = ext | (neighbours[wi] & allowed & ~(s | w | forbidden | ext))
            yield from grow(s | w, new_ext, forbidden)
            forbidden |= w

    start = 1 << v
    yield from grow(start, neighbours[v] & allowed & ~start, 0)


def _always(group: int) -> bool:
    return True


def connected_partitions(neighbours: Sequence[int], viable: Viable = _always) -> Iterator[Grouping]:
    """All partitions of the sites into connected, viable groups (each exactly once,
    deterministic order); singletons are always viable."""
    n = len(neighbours)

    def rec(remaining: int, groups: tuple[int, ...]) -> Iterator[Grouping]:
        if not remaining:
            yield canonical(groups)
            return
        low = remaining & -remaining
        for group in connected_subsets(neighbours, low.bit_length() - 1, remaining):
            if group != low and not viable(group):
                continue
            yield from rec(remaining & ~group, groups + (group,))

    yield from rec((1 << n) - 1, ())


def enumerate_exact(
    neighbours: Sequence[int], limit: int = DEFAULT_LIMIT, viable: Viable = _always
) -> list[Grouping] | None:
    """Every connected partition of viable groups, or None when there are more than `limit`."""
    out: list[Grouping] = []
    for partition in connected_partitions(neighbours, viable):
        out.append(partition)
        if len(out) > limit:
            return None
    return out


def beam_search(
    neighbours: Sequence[int],
    score: Callable[[Grouping], float],
    width: int = DEFAULT_BEAM_WIDTH,
    keep: int = 5,
    viable: Viable = _always,
) -> list[Grouping]:
    """Merging search from the Voronoi partition; returns every partition it scored.

    Each level merges two adjacent groups of every beam member; the `width` best new
    partitions form the next beam. It stops when a level has nothing that would enter the
    `keep` best seen so far (merging only ever coarsens, so further levels rarely recover).
    """
    first = singletons(len(neighbours))
    seen: dict[Grouping, float] = {first: score(first)}
    beam = [first]
    while beam:
        level: dict[Grouping, float] = {}
        for partition in beam:
            for a in range(len(partition)):
                reach = _group_neighbours(neighbours, partition[a])
                for b in range(a + 1, len(partition)):
                    union = partition[a] | partition[b]
                    if not reach & partition[b] or not viable(union):
                        continue
                    merged = canonical(partition[:a] + partition[a + 1 : b] + partition[b + 1 :] + (union,))
                    if merged not in seen and merged not in level:
                        level[merged] = score(merged)
        if not level:
            break
        best = sorted(seen.values(), reverse=True)[:keep]
        threshold = best[-1] if len(best) >= keep else -float("inf")
        ranked = sorted(level.items(), key=lambda kv: (-kv[1], kv[0]))
        seen.update(level)
        if ranked[0][1] <= threshold:
            break
        beam = [p for p, _ in ranked[:width]]
    return list(seen)


def _group_neighbours(neighbours: Sequence[int], group: int) -> int:
    out = 0
    for i in bits(group):
        out |= neighbours[i]
    return out & ~group
