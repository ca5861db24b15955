"""The budgeted search stops its workers cooperatively (issue 26 item 6): a stop event every
worker checks before each grounding, then close and join, never a terminate that may kill a
worker holding the result queue's lock. The stress run stops the budget many times (short
budgets, deadlines already passed, early convergence while other iterations still run, one and
two workers) in a child process with a generous timeout: a hang fails the test instead of
hanging the suite, and no worker process may outlive its search."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap

import pytest

from s3o_ground import tamp

STRESS = textwrap.dedent(
    """
    import math, multiprocessing, sys, time
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.statespace import optimise
    from s3o_ground import tamp
    from s3o_ground.context import GroundingContext

    ctx = GroundingContext.from_spaces(optimise(generate_restaurant(4), feasibility="geometric"))
    budgets = [None, 0.0, 0.02, 0.05, 0.1, 0.2]  # None: a deadline already passed
    runs = int(sys.argv[1])
    for r in range(runs):
        workers = 1 + r % 2
        b = budgets[(r // 2) % len(budgets)]
        kw = {"budget_s": 5.0, "deadline": time.monotonic() - 1.0} if b is None else {"budget_s": b}
        plan, _ = tamp.plan_tamp(
            ctx, "s3o-grop*", backend="exhaustive", n_plans=3, seed=r, workers=workers,
            patience=(r // 12) % 3, **kw,
        )
        assert plan.steps and math.isfinite(plan.utility), r
        assert plan.statistics["stopped"] in ("budget", "converged", "max_iterations"), plan.statistics
        left = multiprocessing.active_children()
        assert not left, (r, left)  # every worker joined
    print("ok", runs)
    """
)


def stress(runs: int, timeout_s: float) -> None:
    proc = subprocess.Popen(
        [sys.executable, "-c", STRESS, str(runs)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        cwd=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
    )
    try:
        out, err = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        pytest.fail(f"the budget-stop stress run of {runs} searches hung (no answer in {timeout_s:.0f} s)")
    assert proc.returncode == 0, err[-2000:]
    assert out.split() == ["ok", str(runs)]


def test_the_budget_stop_never_hangs_20_runs() -> None:
    stress(20, timeout_s=600)


@pytest.mark.slow
def test_the_budget_stop_never_hangs_240_runs() -> None:
    stress(240, timeout_s=1800)


def test_a_stopped_worker_grounds_nothing_more(monkeypatch) -> None:
    """Once the stop event is set, an iteration returns before grounding (cut, no candidate)."""
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.statespace import optimise
    from s3o_ground.context import GroundingContext

    ctx = GroundingContext.from_spaces(optimise(generate_restaurant(3), feasibility="geometric"))
    seqs = tamp.task_sequences(ctx, "exhaustive", 2, 60.0)
    worker = tamp.Worker(ctx, tamp.get_method("s3o-grop*"), seqs, 0)

    class Set:
        def is_set(self) -> bool:
            return True

        def set(self) -> None:  # the protocol's other half
            pass

    monkeypatch.setattr(tamp, "_STOP", Set())
    assert worker.iteration(3) is None and worker.cut
