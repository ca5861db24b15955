"""Shortest-path closure of a travel matrix, so visit-order encodings stay exact.

A plan of this domain family is determined by the order in which it first picks at each
goal location: between two such visits the cheapest walk costs the closure distance. When
the travel matrix already satisfies the triangle inequality (geodesic length + a constant
gamma does, up to rounding) the closure is the matrix itself and every leg is one goto;
otherwise a leg is routed through other locations and `legs` says which.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def closure(travel: Sequence[Sequence[int]]) -> tuple[np.ndarray, np.ndarray]:
    """(dist, via): all-pairs shortest costs and, for each pair, the first hop's index."""
    d = np.array(travel, dtype=np.int64)
    n = d.shape[0]
    if d.shape != (n, n) or (d < 0).any():
        raise ValueError("travel must be a square matrix of non-negative integers")
    nxt = np.tile(np.arange(n), (n, 1))
    for k in range(n):  # Floyd-Warshall, vectorised over (i, j)
        cand = d[:, k : k + 1] + d[k : k + 1, :]
        better = cand < d
        d = np.where(better, cand, d)
        nxt = np.where(better, nxt[:, k : k + 1], nxt)
    return d, nxt


def satisfies_triangle(travel: Sequence[Sequence[int]]) -> bool:
    d, _ = closure(travel)
    return bool((d == np.array(travel, dtype=np.int64)).all())


def path(nxt: np.ndarray, i: int, j: int) -> list[int]:
    """Location indices of the cheapest walk i -> j (both ends included)."""
    out = [i]
    while out[-1] != j:
        out.append(int(nxt[out[-1], j]))
    return out


def regrets(dist: np.ndarray, nodes: list[int], start: int) -> tuple[dict[tuple[int, int], int], dict[int, int], int]:
    """Reduced costs of the open-path problem over `nodes` (start first), from integral
    optimal duals of its assignment relaxation (every node leaves once, to a target or to a
    free end; every target is entered once). Any plan's cost = bound + the regrets of its
    edges (+ its last node's end regret), every regret >= 0, and the bound is the
    assignment lower bound: this is what makes core-guided optimisation converge quickly.

    Returns (edge regret, end regret per node, bound)."""
    from scipy.optimize import linprog  # scipy is heavy to import; only the ASP writer needs it

    targets = [b for b in nodes if b != start]
    cols = targets + [-1]  # -1 = the free end
    var = [(a, b) for a in nodes for b in cols if a != b]
    cost = np.array([0 if b == -1 else dist[a, b] for a, b in var], dtype=float)
    rows = {("out", a): k for k, a in enumerate(nodes)}
    rows.update({("in", b): len(nodes) + k for k, b in enumerate(cols)})
    a_eq = np.zeros((len(rows), len(var)))
    for k, (a, b) in enumerate(var):
        a_eq[rows["out", a], k] = 1
        a_eq[rows["in", b], k] = 1
    y = np.zeros(len(rows))
    if var:
        res = linprog(cost, A_eq=a_eq, b_eq=np.ones(len(rows)), bounds=(0, None), method="highs-ds")
        if res.status == 0 and np.allclose(res.eqlin.marginals, np.round(res.eqlin.marginals)):
            y = np.round(res.eqlin.marginals)
    out = {a: int(y[rows["out", a]]) for a in nodes}
    inn = {b: int(y[rows["in", b]]) for b in cols}
    reg = {(a, b): int(c) - out[a] - inn[b] for (a, b), c in zip(var, cost)}
    if any(r < 0 for r in reg.values()):  # not a dual solution: fall back to no reduction
        out, inn = {a: 0 for a in nodes}, {b: 0 for b in cols}
        reg = {(a, b): int(c) for (a, b), c in zip(var, cost)}
    edge = {k: r for k, r in reg.items() if k[1] != -1}
    end = {a: r for (a, b), r in reg.items() if b == -1}
    return edge, end, sum(out.values()) + sum(inn.values())
