"""Deterministic local search: upper bounds on visit orders and event sequences.

`heuristic_path` is the solve-time upper bound (`backends.prune`, `backends.milp_backend`):
nearest neighbour (and, given a converged relaxation, following its heaviest legs), then 2-opt
and or-opt to a local optimum, then seeded double-bridge kicks. `nearest_neighbour` and
`improve` are the one search over any sequence and cost, behind the suite's committed bounds
(`bench.bounds`, visit orders and event sequences). Integer arithmetic and a fixed move order:
the same task gives the same path on every machine.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, TypeVar

import numpy as np

from s3o_compile.backends.relaxation import path_cost

if TYPE_CHECKING:
    from s3o_compile.backends.relaxation import PathLP

T = TypeVar("T")


def heuristic_path(
    dist: np.ndarray,
    nodes: list[int],
    start: int,
    lp: PathLP | None = None,
    kicks: int = 40,
    deadline: float = float("inf"),
) -> list[int]:
    """A start-first path over `nodes` at a 2-opt / or-opt local optimum: from nearest
    neighbour and, given the relaxation, from following its heaviest legs; then iterated local
    search (`kicks` double-bridge moves from a seeded generator, kept when cheaper), so the
    same task always gives the same path unless the kicks reach `deadline` (a
    `time.perf_counter` instant) first."""
    paths = [local_search(dist, greedy_path(dist, nodes, start))]
    if lp is not None and lp.x and lp.converged:  # a budget-cut relaxation would make the path depend on load
        paths.append(local_search(dist, greedy_path(dist, nodes, start, lp.x)))
    best = min(paths, key=lambda p: (path_cost(dist, p), p))
    rng = np.random.default_rng(len(nodes))
    cost = path_cost(dist, best)
    for _ in range(kicks if len(best) >= 8 else 0):
        if time.perf_counter() >= deadline:
            break
        a, b, c = sorted(int(v) for v in rng.choice(np.arange(1, len(best)), size=3, replace=False))
        cand = local_search(dist, best[:a] + best[b:c] + best[a:b] + best[c:])  # double bridge
        if path_cost(dist, cand) < cost:
            best, cost = cand, path_cost(dist, cand)
    return best


def greedy_path(
    dist: np.ndarray, nodes: list[int], start: int, x: dict[tuple[int, int], float] | None = None
) -> list[int]:
    """Nearest neighbour from `start` over `nodes`, preferring the legs the relaxation `x` uses
    most, if given (ties by index)."""
    x = x or {}
    left = sorted(n for n in nodes if n != start)
    path, here = [start], start
    while left:
        nxt = min(left, key=lambda j: (-round(x.get((here, j), 0.0), 6), int(dist[here, j]), j))
        path.append(nxt)
        left.remove(nxt)
        here = nxt
    return path


def local_search(dist: np.ndarray, path: list[int]) -> list[int]:
    """2-opt and or-opt (segments of 1-3, either direction) to a local optimum: vectorised
    move gains where the matrix is symmetric (every move's gain is then a few entries)."""
    if (dist == dist.T).all():
        return _local_search_symmetric(dist, path)
    return first_improvement_search(dist, path)


def _local_search_symmetric(dist: np.ndarray, path: list[int]) -> list[int]:
    n = len(path)
    if n < 3:
        return list(path)
    z = np.zeros((dist.shape[0] + 1, dist.shape[0] + 1), dtype=np.int64)  # last index: the free end
    z[:-1, :-1] = dist
    end = dist.shape[0]
    p = np.array(list(path) + [end])
    i, j = np.triu_indices(n, 1)  # reverse p[i..j], 1 <= i < j <= n-1
    keep = i >= 1
    i, j = i[keep], j[keep]
    improved = True
    while improved:
        improved = False
        while True:  # best-improvement 2-opt
            gain = z[p[i - 1], p[j]] + z[p[i], p[j + 1]] - z[p[i - 1], p[i]] - z[p[j], p[j + 1]]
            k = int(np.argmin(gain))
            if gain[k] >= 0:
                break
            a, b = int(i[k]), int(j[k])
            p[a : b + 1] = p[a : b + 1][::-1].copy()
            improved = True
        for size in (1, 2, 3):  # or-opt, first improvement in a fixed order
            a = 1
            while a + size <= n:
                seg = p[a : a + size]
                rest = np.concatenate([p[:a], p[a + size :]])  # still ends with the free end
                removed = z[p[a - 1], seg[0]] + z[seg[-1], p[a + size]] - z[p[a - 1], p[a + size]]
                left, right = rest[:-1], rest[1:]  # insert between left[k] and right[k]
                base = z[left, right]
                fwd = z[left, seg[0]] + z[seg[-1], right] - base
                bwd = z[left, seg[-1]] + z[seg[0], right] - base
                gains = np.stack([fwd, bwd], axis=1).ravel() - removed
                k = int(np.argmin(gains))
                if gains[k] < 0:
                    pos, rev = divmod(k, 2)
                    part = seg[::-1] if rev else seg
                    p = np.concatenate([rest[: pos + 1], part, rest[pos + 1 :]])
                    improved = True
                a += 1
    return [int(v) for v in p[:-1]]


def first_improvement_search(dist: np.ndarray, path: list[int]) -> list[int]:
    """`improve` on the path after its start (any matrix). On a symmetric one it can reach
    another optimum than `local_search`'s vectorised best-improvement 2-opt."""
    start = path[0]
    return [start] + improve(path[1:], lambda seq: path_cost(dist, [start] + seq))


def nearest_neighbour(items: Sequence[T], cost: Callable[[list[T]], int]) -> list[T]:
    """The order that appends, each time, the item whose addition costs least (ties: the
    earlier item)."""
    left, order = list(items), list[T]()
    while left:
        nxt = min(left, key=lambda e: cost(order + [e]))
        order.append(nxt)
        left.remove(nxt)
    return order


def improve(order: list[T], cost: Callable[[list[T]], int]) -> list[T]:
    """2-opt (reverse a segment), then or-opt (move a segment of 1-3 anywhere, either
    direction), first improvement in a fixed move order, repeated to a local optimum of
    `cost`: the one local search behind the suite's bounds (`bench.bounds`: visit orders and
    event sequences alike) and, on asymmetric matrices, behind `heuristic_path`."""
    best, improved = cost(order), True
    while improved:
        improved = False
        n = len(order)
        for i in range(n - 1):
            for j in range(i + 1, n):
                cand = order[:i] + order[i : j + 1][::-1] + order[j + 1 :]
                c = cost(cand)
                if c < best:
                    order, best, improved = cand, c, True
        for size in (1, 2, 3):
            for i in range(len(order) - size + 1):
                seg, rest = order[i : i + size], order[:i] + order[i + size :]
                moved = False
                for k in range(len(rest) + 1):
                    for s in (seg, seg[::-1]):
                        cand = rest[:k] + s + rest[k:]
                        c = cost(cand)
                        if c < best:
                            order, best, improved, moved = cand, c, True, True
                            break
                    if moved:
                        break
    return order
