"""A linear programme that grows by cut rows, re-solved warm (`relaxation.subtour_lp`'s rounds).

Why: the subtour relaxation of a 45-location home needs about 100 cut rounds; solving each
round from scratch with `scipy.optimize.linprog` took 7.8 s of CPU, re-solving HiGHS from the
previous basis (dual simplex) 1.3 s, which is what lets the bounds converge within a
solve-time budget. `linprog` keeps no model between calls, so the rounds use HiGHS's own
Python API (`highspy`). Rows: `A_eq x = 1`, then cuts `row . x >= 1`; 0 <= x <= 1.
"""

from __future__ import annotations

import highspy
import numpy as np
from scipy.sparse import csr_matrix, vstack


class CutLP:
    """min cost.x s.t. a_eq x = 1, cut rows x >= 1, 0 <= x <= 1; `solve` after `add_cuts`."""

    def __init__(self, cost: np.ndarray, a_eq: np.ndarray) -> None:
        self.a_eq = csr_matrix(a_eq)
        self.cuts: list[csr_matrix] = []
        self.h = highspy.Highs()
        self.h.setOptionValue("output_flag", False)
        n = len(cost)
        none = np.zeros(0, dtype=np.int32)
        self.h.addCols(n, cost, np.zeros(n), np.ones(n), 0, np.zeros(n, dtype=np.int32), none, np.zeros(0))
        self._add_rows(self.a_eq, 1.0, 1.0)

    def _add_rows(self, m: csr_matrix, lo: float, hi: float) -> None:
        k = m.shape[0]
        self.h.addRows(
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
        self._add_rows(m, 1.0, highspy.kHighsInf)

    def solve(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """(x, duals of the equalities, duals of the cuts clipped to >= 0), or None if the
        solver gives no optimum. Any such duals give a valid bound (`relaxation.subtour_lp`)."""
        self.h.run()
        if self.h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
            return None
        sol = self.h.getSolution()
        y = np.array(sol.row_dual)
        ne = self.a_eq.shape[0]
        return np.array(sol.col_value), y[:ne], np.maximum(y[ne:], 0.0)

    def cut_matrix(self) -> csr_matrix | None:
        return vstack(self.cuts).tocsr() if self.cuts else None
