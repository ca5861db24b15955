"""A machine-independent upper bound for a suite instance: deterministic local search.

A plan of this family is a visit order of the goal locations (an open path from the start,
legs at closure cost, plus one pickup per object), so a good tour heuristic gives a best
known cost where no solver proves the optimum within the budget. Nearest neighbour, then
2-opt and or-opt (segments of 1-3 moved anywhere, reversed or not) to a local optimum:
integer arithmetic and a fixed move order, so the same instance gives the same bound on
every machine (unlike an incumbent found under a time limit).
"""

from __future__ import annotations

import numpy as np

from s3o_compile.emit import metric
from s3o_compile.task import SymbolicTask


def order_cost(task: SymbolicTask, order: list[str]) -> int:
    """The cost of the canonical plan visiting `order` (closure legs + every pickup)."""
    dist, _ = metric.closure(task.travel)
    index = {l: i for i, l in enumerate(task.locations)}
    path = [index[task.start]] + [index[l] for l in order]
    return int(sum(dist[a, b] for a, b in zip(path, path[1:]))) + task.pickup_cost * len(task.placement)


def _length(dist: np.ndarray, path: list[int]) -> int:
    return int(sum(dist[a, b] for a, b in zip(path, path[1:])))


def local_search_order(task: SymbolicTask) -> list[str]:
    """A visit order at a 2-opt / or-opt local optimum (deterministic)."""
    dist, _ = metric.closure(task.travel)
    index = {l: i for i, l in enumerate(task.locations)}
    goals = sorted({l for _, l in task.placement} - {task.start}, key=index.__getitem__)
    here, left, path = index[task.start], [index[g] for g in goals], [index[task.start]]
    while left:  # nearest neighbour, ties by index
        nxt = min(left, key=lambda j: (dist[here, j], j))
        path.append(nxt)
        left.remove(nxt)
        here = nxt
    best = _length(dist, path)
    improved = True
    while improved:
        improved = False
        n = len(path)
        for i in range(1, n - 1):  # 2-opt: reverse path[i..j] (the start stays first)
            for j in range(i + 1, n):
                cand = path[:i] + path[i : j + 1][::-1] + path[j + 1 :]
                c = _length(dist, cand)
                if c < best:
                    path, best, improved = cand, c, True
        for size in (1, 2, 3):  # or-opt: move a segment elsewhere, either direction
            for i in range(1, len(path) - size + 1):
                seg, rest = path[i : i + size], path[:i] + path[i + size :]
                for k in range(1, len(rest) + 1):
                    for s in (seg, seg[::-1]):
                        cand = rest[:k] + s + rest[k:]
                        c = _length(dist, cand)
                        if c < best:
                            path, best, improved = cand, c, True
                            break
                    else:
                        continue
                    break
    return [task.locations[i] for i in path[1:]]
