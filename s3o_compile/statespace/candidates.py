"""Candidate state spaces: groupings of the objects into groups connected in the adjacency graph.

A group is a bitmask over site indices; a `Grouping` is the tuple of its groups sorted by
their lowest bit (so the same grouping always has the same key). It is the search's compact
form of a partition of the objects; `statespace.optimiser.Partition` is the full stage
boundary (locations, regions, scores) built from the kept ones. Every connected
partition is enumerated exactly while there are at most `limit` of them; past that a beam
search (`statespace.beam`) merges adjacent groups, best score first. The plain Voronoi partition (all
singletons) is a candidate in both cases.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence

Viable = Callable[[int], bool]  # may a group (bitmask) be one location?
Grouping = tuple[int, ...]  # groups as bitmasks, sorted by lowest set bit

DEFAULT_LIMIT = 20_000
DEFAULT_BEAM_WIDTH = 48  # statespace.beam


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


def partition_sum(values: Iterable[float]) -> float:
    """A partition's score from its groups' scores in canonical order: the plain left-to-right
    float sum (no compensation, whatever the Python version), which `statespace.beam`
    reproduces bit for bit."""
    total = 0.0
    for v in values:
        total += v
    return total


def singletons(n: int) -> Grouping:
    return tuple(1 << i for i in range(n))


def connected_subsets(neighbours: Sequence[int], v: int, allowed: int) -> Iterator[int]:
    """Every connected subset of the graph induced on `allowed` that contains `v`, each once.

    The classic extension-set search: grow S by one candidate w of its extension set X,
    and forbid the candidates tried before w in the sibling branches. Depth first with an
    explicit stack (a subset may have thousands of members: no recursion limit applies),
    in the order of the recursive formulation.
    """
    start = 1 << v
    yield start
    stack = [[start, neighbours[v] & allowed & ~start, 0]]  # [S, X, forbidden] per level
    while stack:
        top = stack[-1]
        s, ext, forbidden = top
        if not ext:
            stack.pop()
            continue
        w = ext & -ext
        ext ^= w
        top[1], top[2] = ext, forbidden | w  # the siblings after w may not take it
        grown = s | w
        yield grown
        new_ext = ext | (neighbours[w.bit_length() - 1] & allowed & ~(grown | forbidden | ext))
        stack.append([grown, new_ext, forbidden])


def _always(group: int) -> bool:
    return True


def connected_partitions(neighbours: Sequence[int], viable: Viable = _always) -> Iterator[Grouping]:
    """All partitions of the sites into connected, viable groups (each exactly once,
    deterministic order); singletons are always viable.

    Depth first over "the group of the lowest unassigned site", with an explicit stack (one
    level per group, so a thousand singletons are a thousand levels: no recursion). Each
    group holds the lowest site left when it is chosen, so the groups come out in canonical
    order already.
    """
    full = (1 << len(neighbours)) - 1
    if not full:
        yield ()
        return

    def level(remaining: int) -> Iterator[int]:
        low = remaining & -remaining
        return connected_subsets(neighbours, low.bit_length() - 1, remaining)

    stack: list[tuple[int, Grouping, Iterator[int]]] = [(full, (), level(full))]
    while stack:
        remaining, groups, options = stack[-1]
        group = next(options, 0)
        if not group:
            stack.pop()
            continue
        if group & (group - 1) and not viable(group):
            continue
        rest, chosen = remaining & ~group, groups + (group,)
        if rest:
            stack.append((rest, chosen, level(rest)))
        else:
            yield chosen


def enumerate_exact(
    neighbours: Sequence[int], limit: int = DEFAULT_LIMIT, viable: Viable = _always
) -> list[Grouping] | None:
    """Every connected partition of viable groups, or None when there are more than `limit`
    (decided at once when a matching of viable pairs proves it, see `_matching_size`)."""
    if 2 ** _matching_size(neighbours, limit.bit_length() + 1, viable) > limit:
        return None
    out: list[Grouping] = []
    for partition in connected_partitions(neighbours, viable):
        out.append(partition)
        if len(out) > limit:
            return None
    return out


def _matching_size(neighbours: Sequence[int], enough: int, viable: Viable) -> int:
    """Size of a greedy matching of viable adjacent pairs, stopping at `enough` pairs.

    Each subset of a matching, its pairs merged and every other site alone, is a distinct
    connected partition of viable groups, so there are at least 2**size of them: a large
    scene is known to exceed the exact limit without enumerating limit + 1 partitions.
    """
    used = size = 0
    for v, near in enumerate(neighbours):
        if used >> v & 1:
            continue
        for w in bits(near & ~used & -(2 << v)):  # unmatched neighbours w > v
            pair = 1 << v | 1 << w
            if viable(pair):
                used |= pair
                size += 1
                break
        if size >= enough:
            break
    return size
