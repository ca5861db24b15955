"""The open-path model behind every collect-only task (the visit order), relaxed and exact.

A collect-only plan is an open path from the start over the goal locations, legs at closure
cost (`s3o_compile.travel.closure`), plus a constant for the pickups. This module gives:

* `subtour_lp`: the linear relaxation with subtour cuts (each set of targets must be entered
  from outside), separated by max-flow, re-solved warm by HiGHS (`backends.cutrounds`). Its
  duals give a lower bound and, per leg, a rigorous bound on any path that uses the leg: if
  that exceeds an upper bound the leg is in no plan of cost <= that upper bound (reduced-cost
  fixing), which is what lets the ASP encoding prune most legs without losing an optimal plan
  (`backends.prune`);
* `exact_path`: the same model as a MILP (scipy `milp`, HiGHS branch-and-cut) with subtour
  cuts added lazily until the integer solution is one path; optimal when it returns proven
  (`backends.milp_backend`).

The upper bounds (local search) are in `backends.localsearch`.

Formulation (directed, so asymmetric matrices are fine): x[a, b] for a in nodes, b in
targets + the free end; every node leaves once, every target and the end are entered once.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

END = -1  # the free end of the open path, as a column index


@dataclass(frozen=True)
class PathLP:
    """The subtour relaxation's outcome. `bound` is a valid lower bound on every path's
    cost (rounded up); `forced[a, b]` a valid lower bound on every path using leg a -> b
    (b = END for ending at a)."""

    bound: int
    forced: dict[tuple[int, int], float]
    cuts: tuple[frozenset[int], ...]
    rounds: int
    x: dict[tuple[int, int], float]  # the relaxation's solution (often a path already)
    converged: bool = False  # no violated cut left (else stopped by rounds or budget)
    exact: float = 0.0  # `bound` before rounding: every path costs >= exact + its legs' (forced - exact)


def _arcs(nodes: list[int], start: int) -> list[tuple[int, int]]:
    return [(a, b) for a in nodes for b in [t for t in nodes if t != start] + [END] if a != b]


def path_cost(dist: np.ndarray, path: list[int]) -> int:
    """The summed leg costs of `path` (node indices into `dist`)."""
    return int(sum(int(dist[a, b]) for a, b in zip(path, path[1:])))


def _model(dist: np.ndarray, nodes: list[int], start: int) -> tuple[list[tuple[int, int]], np.ndarray, np.ndarray]:
    arcs = _arcs(nodes, start)
    cost = np.array([0.0 if b == END else float(dist[a, b]) for a, b in arcs])
    heads = [t for t in nodes if t != start] + [END]
    rows = {("out", a): k for k, a in enumerate(nodes)} | {("in", b): len(nodes) + k for k, b in enumerate(heads)}
    a_eq = np.zeros((len(rows), len(arcs)))
    for k, (a, b) in enumerate(arcs):
        a_eq[rows["out", a], k] = 1.0
        a_eq[rows["in", b], k] = 1.0
    return arcs, cost, a_eq


def _cut_row(arcs: list[tuple[int, int]], s: frozenset[int]) -> np.ndarray:
    """Coefficients of 'S is entered from outside' (>= 1)."""
    ends = np.array(arcs)
    members = np.array(sorted(s))
    return (np.isin(ends[:, 1], members) & ~np.isin(ends[:, 0], members)).astype(float)


def _unreached(x: np.ndarray, arcs: list[tuple[int, int]], nodes: list[int], start: int) -> list[frozenset[int]]:
    """The components of the targets the support of `x` does not reach from the start: each
    is entered with weight 0 (the cheap separation; max-flow only once the support is connected)."""
    succ: dict[int, list[int]] = {v: [] for v in nodes}
    for (a, b), v in zip(arcs, x):
        if b != END and v > 1e-9:
            succ[a].append(b)
    reach, todo = {start}, [start]
    while todo:
        for b in succ[todo.pop()]:
            if b not in reach:
                reach.add(b)
                todo.append(b)
    left = [v for v in nodes if v not in reach]
    near: dict[int, set[int]] = {v: set() for v in left}
    for v in left:
        for b in succ[v]:
            near[v].add(b)
            near[b].add(v)
    out: list[frozenset[int]] = []
    seen: set[int] = set()
    for v in left:
        if v in seen:
            continue
        comp, todo = {v}, [v]
        while todo:
            for b in near[todo.pop()]:
                if b not in comp:
                    comp.add(b)
                    todo.append(b)
        seen |= comp
        out.append(frozenset(comp))
    return sorted(out, key=lambda s: sorted(s))


def _separate(x: np.ndarray, arcs: list[tuple[int, int]], nodes: list[int], start: int) -> list[frozenset[int]]:
    """Target sets entered with weight < 1 in `x` (unreached components, else max-flow from
    the start to each target)."""
    cheap = _unreached(x, arcs, nodes, start)
    if cheap:
        return cheap
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import maximum_flow

    pos = {v: i for i, v in enumerate(nodes)}
    scale = 10**6
    rows, cols, caps = [], [], []
    for (a, b), v in zip(arcs, x):
        if b != END and v > 1e-9:
            rows.append(pos[a])
            cols.append(pos[b])
            caps.append(int(round(v * scale)))
    n = len(nodes)
    graph = csr_matrix((np.array(caps, dtype=np.int32), (rows, cols)), shape=(n, n))
    graph.sum_duplicates()
    found: set[frozenset[int]] = set()
    covered: set[int] = set()
    for t in nodes:
        if t == start or t in covered:
            continue
        res = maximum_flow(graph, pos[start], pos[t])
        if res.flow_value >= scale - 1000:
            continue
        residual = (graph - res.flow).tocsr()  # forward residual; flow is antisymmetric
        reach, todo = {pos[start]}, [pos[start]]
        while todo:
            u = todo.pop()
            lo, hi = residual.indptr[u], residual.indptr[u + 1]
            for v, c in zip(residual.indices[lo:hi], residual.data[lo:hi]):
                if c > 0 and v not in reach:
                    reach.add(int(v))
                    todo.append(int(v))
        cut = frozenset(nodes[i] for i in range(n) if i not in reach)
        found.add(cut)
        covered |= cut
    return sorted(found, key=lambda s: sorted(s))


def subtour_lp(
    dist: np.ndarray,
    nodes: list[int],
    start: int,
    max_rounds: int = 400,
    budget_s: float = float("inf"),
    wall_s: float = float("inf"),
) -> PathLP:
    """The subtour relaxation (cuts by max-flow until none is violated, `max_rounds`, or
    `budget_s` seconds of this process's CPU time (a loaded machine does not cut it short) or
    `wall_s` seconds of wall time (a timeout is still honoured); the duals of any round give valid bounds, only weaker ones)."""
    from s3o_compile.backends.cutrounds import CutLP

    arcs, cost, a_eq = _model(dist, nodes, start)
    lp = CutLP(cost, a_eq)  # re-solved warm from the previous round's basis
    cuts: list[frozenset[int]] = []  # in the last solved relaxation
    pending: list[frozenset[int]] = []  # found in it, added before the next round
    rounds, sol, converged = 0, None, False
    c0, w0 = time.process_time(), time.perf_counter()
    while rounds < max_rounds and (
        rounds == 0 or (time.process_time() - c0 < budget_s and time.perf_counter() - w0 < wall_s)
    ):
        rounds += 1
        if pending:
            lp.add_cuts(np.array([_cut_row(arcs, s) for s in pending]))
            cuts, pending = cuts + pending, []
        sol = lp.solve()
        if sol is None:
            break
        known = set(cuts)
        pending = [s for s in _separate(sol[0], arcs, nodes, start) if s not in known]
        if not pending:
            converged = True
            break
    if sol is None:  # cannot happen for a complete graph; stay valid anyway
        return PathLP(0, {arc: 0.0 for arc in arcs}, (), rounds, {})
    xs, y_eq, y_cut = sol
    # Rigorous for these duals whatever the solver's tolerances (y_cut >= 0): for any 0/1 path
    # x, c.x = y_eq.b_eq + y_cut.(cut rows . x) + rc.x >= y_eq.sum() + y_cut.sum() + rc.x.
    rc = cost - a_eq.T @ y_eq
    rows = lp.cut_matrix()
    if rows is not None:
        rc -= rows.T @ y_cut
    base = float(y_eq.sum() + y_cut.sum())
    neg = float(np.minimum(rc, 0.0).sum())  # x <= 1: negative reduced costs can only help
    lb = base + neg
    forced = {arc: lb + max(float(r), 0.0) for arc, r in zip(arcs, rc)}
    x = {arc: float(v) for arc, v in zip(arcs, xs)}
    return PathLP(int(np.ceil(lb - 1e-6)), forced, tuple(cuts), rounds, x, converged, lb)


def exact_path(
    dist: np.ndarray, nodes: list[int], start: int, timeout_s: float, cuts: tuple[frozenset[int], ...] = ()
) -> tuple[list[int] | None, bool, int]:
    """(path, proven optimal, lower bound): the MILP with lazy subtour cuts until one path
    comes out or the time is up (then the best path seen, not proven, or None)."""
    from scipy.optimize import Bounds, LinearConstraint, milp

    t0 = time.perf_counter()
    arcs, cost, a_eq = _model(dist, nodes, start)
    pool = list(cuts)
    lb = 0
    while True:
        left = timeout_s - (time.perf_counter() - t0)
        if left <= 0:
            return None, False, lb
        cons = [LinearConstraint(a_eq, 1.0, 1.0)]
        if pool:
            cons.append(LinearConstraint(np.array([_cut_row(arcs, s) for s in pool]), 1.0, np.inf))
        res = milp(
            cost,
            constraints=cons,
            integrality=np.ones(len(arcs)),
            bounds=Bounds(0, 1),
            options={"time_limit": max(0.01, left), "disp": False},
        )
        if res.x is None:
            return None, False, lb
        if getattr(res, "mip_dual_bound", None) is not None and np.isfinite(res.mip_dual_bound):
            lb = max(lb, int(np.ceil(res.mip_dual_bound - 1e-6)))
        succ = {a: b for (a, b), v in zip(arcs, res.x) if v > 0.5}
        path, here = [start], start
        while succ.get(here, END) != END and len(path) <= len(nodes):
            here = succ[here]
            path.append(here)
        missing = frozenset(nodes) - frozenset(path)
        if not missing:
            return path, res.status == 0, lb if res.status != 0 else path_cost(dist, path)
        if res.status != 0:  # out of time with subtours left
            return None, False, lb
        pool += _cycles(succ, missing)


def _cycles(succ: dict[int, int], missing: frozenset[int]) -> list[frozenset[int]]:
    """The subtours (cycles over targets the path from the start misses)."""
    out, seen = [], set()
    for v in sorted(missing):
        if v in seen:
            continue
        cyc, u = [], v
        while u not in seen and u != END:
            seen.add(u)
            cyc.append(u)
            u = succ[u]
        out.append(frozenset(cyc))
    return out
