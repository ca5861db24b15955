"""The one module that imports `cma`: a bounded, seeded, quiet CMA-ES ask/tell loop.

cma draws its samples from numpy's *global* RandomState, seeded by its `seed` option (seed 0
would mean "from the clock", so seeds are mapped to 1..2**31-1). The whole run happens
inside `maximise` with no other user of the global state in between, and the caller's
global state is saved before and restored after, so a run is a pure function of its
arguments and never disturbs anyone else's use of `np.random`.

BLAS runs single-threaded inside a run (threadpoolctl, restored after): OpenBLAS would
otherwise start a thread per core for cma's matrix work, and on a machine whose cores the
grounding workers already fill, those threads only compete with them (an 84-dimensional run
of 200 samples: 0.6-1.3 s of CPU with OpenBLAS's threads, 0.17 s without, same result).
"""

from __future__ import annotations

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


def preload() -> None:
    """Import cma now, e.g. before forking workers: they then share one import instead of
    each paying it inside its first, timed grounding."""
    import cma  # noqa: F401 - imported for its side effect: the module is then cached in sys.modules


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
    import cma  # lazily: it costs ~0.9 s (scipy.stats, matplotlib), which `s3o --help` should not pay

    x0 = np.clip(np.asarray(x0, dtype=float), lower, upper)
    opts = {
        "seed": cma_seed(seed),
        "verbose": -9,
        "verb_log": 0,
        "verb_disp": 0,
        "popsize": int(popsize),
        "bounds": [list(map(float, lower)), list(map(float, upper))],
        "maxiter": int(generations),
        "tolfun": 0,
        "tolfunhist": 0,
        "tolx": 0,
        "tolflatfitness": generations + 1,
        "tolstagnation": 10 * generations,
        "CMA_stds": None,
    }
    state = np.random.get_state()
    try:
        with warnings.catch_warnings(), _one_blas_thread():
            warnings.simplefilter("ignore")
            es = cma.CMAEvolutionStrategy(x0.tolist(), float(sigma0), opts)
            best_x, best_value, count, history = x0, -np.inf, 0, []
            es.inject([x0.tolist()], force=True)  # the initial mean itself is the first sample
            for _ in range(generations):
                xs = np.asarray(es.ask(), dtype=float)
                values = np.asarray(objective(xs), dtype=float)
                count += len(xs)
                i = int(np.argmax(values))
                if values[i] > best_value:
                    best_value, best_x = float(values[i]), xs[i].copy()
                if record:
                    history.append(xs)
                es.tell(list(xs), (-values).tolist())
    finally:
        np.random.set_state(state)
    return Run(best_x, best_value, count, history)
