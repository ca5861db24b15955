"""A linear programme that grows by cut rows, re-solved warm (`relaxation.subtour_lp`'s rounds).

Why: the subtour relaxation of a 45-location home needs about 100 cut rounds; solving each
round from scratch with `scipy.optimize.linprog` took 7.8 s of CPU, re-solving HiGHS from the
previous basis (dual simplex) 1.3 s, which is what lets the bounds converge within a
solve-time budget. scipy ships HiGHS's own bindings (`scipy.optimize._highspy._core._Highs`,
scipy >= 1.15); where they are missing, rounds fall back to `linprog` from scratch (same
optimum, slower). Rows: `A_eq x = 1`, then cuts `row . x >= 1`; 0 <= x <= 1.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.sparse import csr_matrix, vstack


def _highs() -> Any:
    try:
        from scipy.optimize._highspy import _core  # private, hence the fallback

        return _core if hasattr(_core, "_Highs") else None
    except ImportError:
        return None


class CutLP:
    """min cost.x s.t. a_eq x = 1, cut rows x >= 1, 0 <= x <= 1; `solve` after `add_cuts`."""

    def __init__(self, cost: np.ndarray, a_eq: np.ndarray) -> None:
        self.cost = cost
        self.a_eq = csr_matrix(a_eq)
        self.cuts: list[csr_matrix] = []
        self.core = _highs()
        self.h: Any = None
        if self.core is not None:
            h = self.core._Highs()
            h.setOptionValue("output_flag", False)
            n = len(cost)
            none = np.zeros(0, dtype=np.int32)
            h.addCols(n, cost, np.zeros(n), np.ones(n), 0, np.zeros(n, dtype=np.int32), none, np.zeros(0))
            self._add_rows(h, self.a_eq, 1.0, 1.0)
            self.h = h

    def _add_rows(self, h: Any, m: csr_matrix, lo: float, hi: float) -> None:
        k = m.shape[0]
        h.addRows(
            k,
            np.full(k, lo),
            np.full(k, hi),
            m.nnz,
            m.indptr[:-1].astype(np.int32),
            m.indices.astype(np.int32),
            m.data.astype(float),
        )

    def add_cuts(self, rows: np.ndarray) -> None:
        m = csr_matrix(rows)
        self.cuts.append(m)
        if self.h is not None:
            self._add_rows(self.h, m, 1.0, self.core.kHighsInf)

    def solve(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """(x, duals of the equalities, duals of the cuts clipped to >= 0), or None if the
        solver gives no optimum. Any such duals give a valid bound (`relaxation.subtour_lp`)."""
        ne = self.a_eq.shape[0]
        if self.h is not None:
            self.h.run()
            if self.h.getModelStatus() != self.core.HighsModelStatus.kOptimal:
                return None
            sol = self.h.getSolution()
            y = np.array(sol.row_dual)
            return np.array(sol.col_value), y[:ne], np.maximum(y[ne:], 0.0)
        from scipy.optimize import linprog

        a_ub = -vstack(self.cuts).tocsr() if self.cuts else None
        b_ub = -np.ones(a_ub.shape[0]) if a_ub is not None else None
        res = linprog(self.cost, A_ub=a_ub, b_ub=b_ub, A_eq=self.a_eq, b_eq=np.ones(ne), bounds=(0, 1), method="highs")
        if res.status != 0:
            return None
        y_ub = np.array(res.ineqlin.marginals) if a_ub is not None else np.zeros(0)
        return np.array(res.x), np.array(res.eqlin.marginals), np.maximum(-y_ub, 0.0)

    def cut_matrix(self) -> csr_matrix | None:
        return vstack(self.cuts).tocsr() if self.cuts else None
