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


def closure(travel: Sequence[Sequence[int]], known_closed: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(dist, via): all-pairs shortest costs and, for each pair, the first hop's index.

    `known_closed`: the caller knows the matrix is `m[np.ix_(at, at)]` of an `m` that
    `is_closed` accepted (indices may repeat; the compiler checks all of a scene's poses
    once, not every partition's): each of its triangles is one of m's, so Floyd-Warshall
    would change nothing and the check is skipped."""
    d = np.array(travel, dtype=np.int64)
    n = d.shape[0]
    if d.shape != (n, n) or (d < 0).any():
        raise ValueError("travel must be a square matrix of non-negative integers")
    nxt = np.tile(np.arange(n), (n, 1))
    if known_closed or _is_closed(d):
        return d, nxt
    for k in range(n):  # Floyd-Warshall, vectorised over (i, j)
        cand = d[:, k : k + 1] + d[k : k + 1, :]
        better = cand < d
        d = np.where(better, cand, d)
        nxt = np.where(better, nxt[:, k : k + 1], nxt)
    return d, nxt


def is_closed(travel: np.ndarray) -> bool:
    """Whether the closure of this square non-negative integer matrix is the matrix itself
    (then every `m[np.ix_(at, at)]`'s is too: `closure(..., known_closed=True)`)."""
    d = np.asarray(travel, dtype=np.int64)
    return d.ndim == 2 and d.shape[0] == d.shape[1] and not (d < 0).any() and _is_closed(d)


def _is_closed(d: np.ndarray) -> bool:
    """True when the Floyd-Warshall loop below would change nothing (the usual case: geodesic
    lengths + gamma satisfy the triangle inequality): the off-diagonal entries are their own
    shortest paths (scipy's compiled Floyd-Warshall, exact in float64 for these integers) and
    no cycle i -> k -> i undercuts d[i, i]. Checking this costs a fraction of the n numpy
    passes, which were cubic in Python-dispatched steps (seconds for ~450 locations)."""
    n = d.shape[0]
    off = ~np.eye(n, dtype=bool)
    if n < 2 or (d[off] == 0).any() or d.max(initial=0) >= 2**52:  # csgraph reads 0 as no edge
        return n < 2
    from scipy.sparse.csgraph import floyd_warshall  # heavy import; only emitters need it

    shortest = floyd_warshall(d.astype(float), directed=True)
    if not (shortest[off] == d[off]).all():
        return False
    loops = np.where(off, d + d.T, np.iinfo(np.int64).max).min(axis=1)
    return bool((loops >= np.diagonal(d)).all())


def satisfies_triangle(travel: Sequence[Sequence[int]]) -> bool:
    d, _ = closure(travel)
    return bool((d == np.array(travel, dtype=np.int64)).all())


def path(nxt: np.ndarray, i: int, j: int) -> list[int]:
    """Location indices of the cheapest walk i -> j (both ends included)."""
    out = [i]
    while out[-1] != j:
        out.append(int(nxt[out[-1], j]))
    return out


HIGHS_NODES = 128  # regrets: up to this many nodes the duals are HiGHS's dual simplex vertex (every committed scene)


def regrets(dist: np.ndarray, nodes: list[int], start: int) -> tuple[dict[tuple[int, int], int], dict[int, int], int]:
    """`regret_table` as dicts: (edge regret keyed by the location pair, end regret per node, bound)."""
    table, end, bound = regret_table(dist, nodes, start)
    pos = np.asarray(nodes, dtype=np.int64)
    va, vb = np.nonzero(table >= 0)  # row-major: the (a-major) order of the pairs
    edge = dict(zip(zip(pos[va].tolist(), pos[vb].tolist()), table[va, vb].tolist()))
    return edge, dict(zip(pos.tolist(), end.tolist())), bound


def regret_table(dist: np.ndarray, nodes: list[int], start: int) -> tuple[np.ndarray, np.ndarray, int]:
    """Reduced costs of the open-path problem over `nodes` (start first), from integral
    optimal duals of its assignment relaxation (every node leaves once, to a target or to a
    free end; every target is entered once). Any plan's cost = bound + the regrets of its
    edges (+ its last node's end regret), every regret >= 0, and the bound is the
    assignment lower bound: this is what makes core-guided optimisation converge quickly.

    The duals: up to `HIGHS_NODES` nodes HiGHS's (dual simplex on the LP), beyond that
    `assignment_duals` (an optimal assignment, then shortest-path potentials), equally
    optimal and integral, in a fraction of the time (HiGHS took ~1.3 s per partition at
    ~440 locations, mostly presolve).

    Returns (table, end, bound): table[p, q] the regret of the edge nodes[p] -> nodes[q]
    (-1 where there is no edge: p == q or nodes[q] is the start), end[p] the end regret of
    nodes[p], and the bound."""
    # Variables (a, b) for a in nodes, b in cols (a != b), a-major; built as arrays, since
    # a few hundred nodes make ~10^5 variables (a dense A_eq of them took seconds and GBs).
    targets = [b for b in nodes if b != start]
    cols = targets + [-1]  # -1 = the free end
    n_out, n_in = len(nodes), len(cols)
    ia = np.repeat(np.arange(n_out), n_in)
    ib = np.tile(np.arange(n_in), n_out)
    va = np.asarray(nodes, dtype=np.int64)[ia]
    vb = np.asarray(cols, dtype=np.int64)[ib]
    keep = va != vb
    ia, ib, va, vb = ia[keep], ib[keep], va[keep], vb[keep]
    free = vb == -1
    icost = np.zeros(len(va), dtype=np.int64)
    if len(va):
        icost[~free] = np.asarray(dist, dtype=np.int64)[va[~free], vb[~free]]
    y = np.zeros(n_out + n_in)
    if len(va) and n_out > HIGHS_NODES:
        y = assignment_duals(icost, ia, ib, n_out)
    elif len(va):
        y = highs_duals(icost, ia, ib, n_out, n_in)
    y_out = y[:n_out].astype(np.int64)
    y_in = y[n_out:].astype(np.int64)
    reg = icost - y_out[ia] - y_in[ib]
    if (reg < 0).any():  # not a dual solution: fall back to no reduction
        y_out, y_in, reg = np.zeros_like(y_out), np.zeros_like(y_in), icost
    move = ~free
    position = {v: p for p, v in enumerate(nodes)}
    col = np.array([position[b] if b != -1 else -1 for b in cols], dtype=np.int64)
    table = np.full((n_out, n_out), -1, dtype=np.int64)
    table[ia[move], col[ib[move]]] = reg[move]
    end = np.zeros(n_out, dtype=np.int64)
    end[ia[free]] = reg[free]
    return table, end, int(y_out.sum()) + int(y_in.sum())


def highs_duals(icost: np.ndarray, ia: np.ndarray, ib: np.ndarray, n_out: int, n_in: int) -> np.ndarray:
    """The assignment LP's row duals (out rows, then in rows) from HiGHS, zeros when not integral."""
    from scipy.optimize import linprog  # scipy is heavy to import; only the ASP writer needs it
    from scipy.sparse import csc_matrix

    m = len(icost)
    rows_idx = np.empty(2 * m, dtype=np.int64)
    rows_idx[0::2], rows_idx[1::2] = ia, n_out + ib  # column k: its "out" row, then its "in" row
    a_eq = csc_matrix((np.ones(2 * m), rows_idx, np.arange(0, 2 * m + 1, 2)), shape=(n_out + n_in, m))
    res = linprog(icost.astype(float), A_eq=a_eq, b_eq=np.ones(n_out + n_in), bounds=(0, None), method="highs-ds")
    if res.status == 0 and np.allclose(res.eqlin.marginals, np.round(res.eqlin.marginals)):
        return np.asarray(np.round(res.eqlin.marginals))
    return np.zeros(n_out + n_in)


def assignment_duals(icost: np.ndarray, ia: np.ndarray, ib: np.ndarray, n: int) -> np.ndarray:
    """Optimal integral duals (y_out, y_in) of the n x n assignment problem whose allowed
    pairs (ia, ib) cost icost: an optimal assignment M (scipy's linear_sum_assignment), then
    y_out as shortest-path potentials of the constraints y_out[a] - y_out[a'] <= c[a, M(a')]
    - c[a', M(a')] (Bellman-Ford from 0, vectorised; no negative cycle since M is optimal)
    and y_in[M(a')] = c[a', M(a')] - y_out[a']: dual feasible, tight on M, so optimal. Zeros
    when there is no complete assignment."""
    from scipy.optimize import linear_sum_assignment

    cost = np.full((n, n), np.inf)
    cost[ia, ib] = icost
    try:
        rows, cols = linear_sum_assignment(cost)
    except ValueError:  # infeasible
        return np.zeros(2 * n)
    match = np.empty(n, dtype=np.int64)
    match[rows] = cols  # M(a') (a square problem: every row is assigned)
    tight = cost[np.arange(n), match]  # c[a', M(a')]
    weight = cost[:, match].T - tight[:, None]  # weight[a', a] = c[a, M(a')] - c[a', M(a')]
    np.fill_diagonal(weight, np.inf)
    y_out = np.zeros(n)
    for _ in range(n + 1):
        relaxed = np.minimum(y_out, (y_out[:, None] + weight).min(axis=0))
        if (relaxed == y_out).all():
            break
        y_out = relaxed
    y_in = np.empty(n)
    y_in[match] = tight - y_out
    return np.concatenate([y_out, y_in])
