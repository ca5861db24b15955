"""Lawler top-n when the first solve times out with a best plan: the plan comes back in the
task's own location names (not the subtask's v<i>), labelled timeout, and it replays."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from s3o_compile.backends import PlanStatus, get_backend, task_files
from s3o_compile.backends.topk import lawler_plans
from s3o_compile.bench.suite import load_instance
from s3o_compile.task import plan_cost

SUITE = Path(__file__).resolve().parent.parent / "domains" / "bench"


def test_a_timed_out_root_plan_is_renamed_to_the_task(tmp_path):
    task = load_instance(SUITE, "synthetic/p04")
    exact = get_backend("exhaustive")

    def times_out(sub, timeout_s):  # the exact plan of the subtask, as a solver's best-so-far
        return replace(exact.solve(sub, timeout_s), status=PlanStatus.TIMEOUT)

    with task_files(task) as tf:
        plans = lawler_plans(tf, 5, 60, times_out, "fake", optimal=False)
    assert len(plans) == 1 and plans[0].status == PlanStatus.TIMEOUT
    locations = {a for s in plans[0].steps for a in s.args} - {o for o, _ in task.placement}
    assert locations <= set(task.locations)
    assert plan_cost(task, plans[0].steps) == plans[0].cost == exact.solve(task, 60).cost
