"""The CMA-ES wrapper's speed-ups (issue 27) change no run: cma imported without its optional
plotting and surrogate modules, and lockstep runs swapping numpy's global state once per run
and generation give exactly what cma's own loop gives for the same seed."""

from __future__ import annotations

import subprocess
import sys

import numpy as np

from s3o_ground import cmaes


def _plain(x0: np.ndarray, lower: np.ndarray, upper: np.ndarray, seed: int, f) -> tuple[np.ndarray, float, int]:
    """cma's ask/tell loop on its own, as its documentation writes it (global numpy state)."""
    cma = cmaes.load_cma()
    problem = cmaes.Problem(x0, lower, upper, seed)
    es = cma.CMAEvolutionStrategy(x0.tolist(), 0.5, cmaes.cma_options(problem, 10, 20))
    es.inject([x0.tolist()], force=True)
    best, value, n = x0, -np.inf, 0
    for _ in range(20):
        xs = np.asarray(es.ask(), dtype=float)
        v = f(xs)
        n += len(xs)
        i = int(np.argmax(v))
        if v[i] > value:
            best, value = xs[i].copy(), float(v[i])
        es.tell(list(xs), (-v).tolist())
    return best, value, n


def test_lockstep_runs_equal_cmas_own_loop() -> None:
    rng = np.random.default_rng(4)
    targets = [rng.uniform(-1, 1, d) for d in (4, 6, 10)]
    fs = [lambda xs, t=t: -np.sum((xs - t) ** 2, axis=1) - np.sin(5 * xs).sum(axis=1) for t in targets]
    problems = [
        cmaes.Problem(np.zeros(len(t)), -np.ones(len(t)), np.ones(len(t)), 11 + k) for k, t in enumerate(targets)
    ]
    np.random.seed(123)
    before = np.random.get_state()[1].copy()
    runs = cmaes.maximise_many(lambda xs: [f(x) for f, x in zip(fs, xs)], problems, 0.5, 10, 20)
    assert np.array_equal(np.random.get_state()[1], before)  # the caller's global state is left alone
    for run, p, f in zip(runs, problems, fs):
        best, value, n = _plain(p.x0, p.lower, p.upper, p.seed, f)
        assert np.array_equal(run.best_x, best) and run.best_value == value and run.evaluations == n


def test_cma_is_imported_without_matplotlib_and_scipy_stats() -> None:
    code = (
        "import sys; from s3o_ground.cmaes import load_cma; cma = load_cma(); "
        "print(hasattr(cma, 'CMAEvolutionStrategy'), 'matplotlib' in sys.modules, 'scipy.stats' in sys.modules); "
        "import matplotlib.pyplot, scipy.stats"  # still importable afterwards
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["True", "False", "False"]
