"""Issue 26 item 3: the candidate search has no recursion depth limit and bounded work.

A valid scene of 1,200 objects on one table used to end in RecursionError: the connected
partitions were enumerated by recursion, one level per group (and per member of a group).
"""

from __future__ import annotations

import sys

from s3o_compile.statespace.candidates import (
    connected_partitions,
    connected_subsets,
    enumerate_exact,
    singletons,
)


def path_graph(n: int) -> list[int]:
    """Sites 0 - 1 - ... - n-1 in a row (objects along one long table)."""
    return [(1 << (i - 1) if i else 0) | (1 << (i + 1) if i + 1 < n else 0) for i in range(n)]


def test_partitions_of_thousands_of_sites_need_no_recursion():
    n = 3 * sys.getrecursionlimit()
    first = next(connected_partitions(path_graph(n)))
    assert first == singletons(n)


def test_a_subset_of_thousands_of_members_needs_no_recursion():
    n = 3 * sys.getrecursionlimit()
    subsets = connected_subsets(path_graph(n), 0, (1 << n) - 1)
    for _ in range(n):  # {0}, {0, 1}, ..., the whole path: n levels deep
        last = next(subsets)
    assert last == (1 << n) - 1


def test_exact_enumeration_of_a_large_scene_gives_up_at_once():
    """1,200 sites in a row have more than 2**600 connected partitions: a matching of 600
    adjacent pairs proves the limit is exceeded without enumerating limit + 1 of them."""
    calls = []

    def viable(group: int) -> bool:
        calls.append(group)
        return True

    assert enumerate_exact(path_graph(1200), limit=20_000, viable=viable) is None
    assert len(calls) <= 20  # a matching of 15 pairs is proof enough


def test_exact_enumeration_still_counts_small_graphs_exactly():
    for n in range(1, 12):  # a path of n sites has 2**(n-1) connected partitions
        found = enumerate_exact(path_graph(n), limit=2 ** (n - 1))
        assert found is not None and len(found) == len(set(found)) == 2 ** (n - 1)
        assert enumerate_exact(path_graph(n), limit=2 ** (n - 1) - 1) is None
