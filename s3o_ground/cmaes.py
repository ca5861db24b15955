"""The one module that imports `cma`: a bounded, seeded, quiet CMA-ES ask/tell loop.

cma draws its samples from numpy's *global* RandomState, seeded by its `seed` option (seed 0
would mean "from the clock", so seeds are mapped to 1..2**31-1). The whole run happens
inside `maximise` with no other user of the global state in between, and the caller's
global state is saved before and restored after, so a run is a pure function of its
arguments and never disturbs anyone else's use of `np.random`.

cma is imported without the two optional modules it loads at import time only for plotting and
surrogate models (`matplotlib`, `scipy.stats`: 1.2 of its 1.6 s import on an idle core), neither
of which a run uses (`load_cma`); the plain runs are the same.

BLAS runs single-threaded inside a run (threadpoolctl, restored after): OpenBLAS would
otherwise start a thread per core for cma's matrix work, and on a machine whose cores the
grounding workers already fill, those threads only compete with them (an 84-dimensional run
of 200 samples: 0.6-1.3 s of CPU with OpenBLAS's threads, 0.17 s without, same result).
"""

from __future__ import annotations

import importlib.abc
import sys
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass
class Run:
    """The best sample of a run and, if asked for, every generation's population."""

    best_x: np.ndarray
    best_value: float
    evaluations: int
    history: list[np.ndarray] = field(default_factory=list)  # (popsize, N) per generation


# cma imports these at import time inside `try: ... except ImportError` (cma/s.py: pyplot for its
# interactive helpers; cma/fitness_models.py: scipy.stats.kendalltau, with its own fallback); its
# plotting functions import matplotlib again when called.
OPTIONAL = ("matplotlib", "scipy.stats")


class _Absent(importlib.abc.MetaPathFinder):
    """A finder that makes the `OPTIONAL` modules fail to import (while `load_cma` runs)."""

    def find_spec(self, fullname: str, path: object = None, target: object = None) -> None:
        if fullname in OPTIONAL or fullname.startswith("matplotlib."):
            raise ImportError(f"{fullname} is not needed by s3o's CMA-ES runs")
        return None


def load_cma() -> Any:
    """The cma module, imported (once per process) without the `OPTIONAL` modules unless
    something imported them already."""
    if "cma" in sys.modules:
        return sys.modules["cma"]
    finder = _Absent()
    sys.meta_path.insert(0, finder)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # cma warns that plotting is unavailable
            import cma
    finally:
        sys.meta_path.remove(finder)
    return cma


def preload() -> None:
    """Import cma now, e.g. before forking workers: they then share one import instead of
    each paying it inside its first, timed grounding."""
    load_cma()


_BLAS: Any = None  # this process's threadpoolctl controller, made once cma (and scipy's BLAS) is loaded


def _one_blas_thread() -> Any:
    """A context in which the loaded BLAS libraries use one thread (see the module docstring)."""
    global _BLAS
    if _BLAS is None:
        from threadpoolctl import ThreadpoolController

        _BLAS = ThreadpoolController()
    return _BLAS.limit(limits=1, user_api="blas")


def cma_seed(seed: int) -> int:
    return int(seed) % (2**31 - 1) + 1


def maximise(
    objective: Callable[[np.ndarray], np.ndarray],
    x0: np.ndarray,
    sigma0: float,
    lower: np.ndarray,
    upper: np.ndarray,
    popsize: int,
    generations: int,
    seed: int,
    record: bool = False,
) -> Run:
    """Maximise a population objective ((P, N) -> (P,)) for exactly `generations` generations.

    `objective` must return the value to maximise; the best sample seen is kept (not the
    final mean: with 200 samples the best sample is what the paper's GROP* uses).
    """
    problem = Problem(x0, lower, upper, seed)
    return maximise_many(lambda xs: [objective(xs[0])], [problem], sigma0, popsize, generations, record)[0]


@dataclass(frozen=True)
class Problem:
    """One run of `maximise_many`: its initial mean, bounds and seed."""

    x0: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    seed: int


def maximise_many(
    objective: Callable[[list[np.ndarray]], list[np.ndarray]],
    problems: list[Problem],
    sigma0: float,
    popsize: int,
    generations: int,
    record: bool = False,
) -> list[Run]:
    """Independent CMA-ES runs in lockstep: each generation asks every run for its population
    and evaluates them all in one call of `objective` (list of (P, N_k) -> list of (P,)), so
    that the caller can batch what the populations share (the geodesic queries of
    `utility.evaluate_many`). Each run draws from its own copy of numpy's global state,
    seeded by its own seed, so every run is exactly the run `maximise` would make alone."""
    cma = load_cma()  # lazily: `s3o --help` should not pay its import

    saved = np.random.get_state()
    runs: list[Any] = []
    states: list[Any] = []  # each run's numpy global state between its calls (`np.random.get_state()`)
    best = [(np.asarray(p.x0, dtype=float), -np.inf) for p in problems]
    counts, histories = [0] * len(problems), [[] for _ in problems]  # type: list[int], list[list[np.ndarray]]
    told: list[tuple[list[np.ndarray], list[float]] | None] = [None] * len(problems)

    def tell_and_ask(k: int) -> np.ndarray:
        """Run k's tell of its last generation (if any) and ask of the next, inside its own
        state: one swap of the global state per run and generation (each swap ~0.18 ms)."""
        np.random.set_state(states[k])
        last = told[k]
        if last is not None:
            runs[k].tell(*last)
        x = np.asarray(runs[k].ask(), dtype=float)
        states[k] = np.random.get_state()
        return x

    try:
        with warnings.catch_warnings(), _one_blas_thread():
            warnings.simplefilter("ignore")
            for p in problems:
                x0 = np.clip(np.asarray(p.x0, dtype=float), p.lower, p.upper)
                es = cma.CMAEvolutionStrategy(x0.tolist(), float(sigma0), cma_options(p, popsize, generations))
                es.inject([x0.tolist()], force=True)  # the initial mean itself is the first sample
                runs.append(es)
                states.append(np.random.get_state())  # what the constructor's seeding left
                best[len(runs) - 1] = (x0, -np.inf)
            for _ in range(generations):
                xs = [tell_and_ask(k) for k in range(len(runs))]
                values = [np.asarray(v, dtype=float) for v in objective(xs)]
                for k in range(len(runs)):
                    counts[k] += len(xs[k])
                    i = int(np.argmax(values[k]))
                    if values[k][i] > best[k][1]:
                        best[k] = (xs[k][i].copy(), float(values[k][i]))
                    if record:
                        histories[k].append(xs[k])
                    told[k] = (
                        list(xs[k]),
                        (-values[k]).tolist(),
                    )  # the last generation's tell would change nothing returned
    finally:
        np.random.set_state(saved)
    return [Run(b[0], b[1], c, h) for b, c, h in zip(best, counts, histories)]


def cma_options(p: Problem, popsize: int, generations: int) -> dict[str, Any]:
    """cma's options of one run: exactly `generations` generations, quiet, no early stop."""
    return {
        "seed": cma_seed(p.seed),
        "verbose": -9,
        "verb_log": 0,
        "verb_disp": 0,
        "popsize": int(popsize),
        "bounds": [list(map(float, p.lower)), list(map(float, p.upper))],
        "maxiter": int(generations),
        "tolfun": 0,
        "tolfunhist": 0,
        "tolx": 0,
        "tolflatfitness": generations + 1,
        "tolstagnation": 10 * generations,
        "CMA_stds": None,
    }
