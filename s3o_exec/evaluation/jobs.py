"""One evaluation job: plan one task with one method, then execute the plan several times.

A job is a small frozen, picklable record; `run_job` is a pure function of it except for the
wall-clock columns (`TIMING_COLUMNS`). Seeds: the compiler and the TAMP search use
`plan_seed(seed, task)`, execution e uses `execution_seed(seed, task, e)`; both are shared by
all methods of a task (common random numbers: every method meets the same landing noise),
so a job's rows depend only on (settings, task, method). With `iterations` set the search is
exactly reproducible; with only a time budget the plan (and hence the rows) may differ run
to run. The search runs single-process inside the job (`workers=1`): the engine parallelises
over jobs, which is both faster and reproducible.
"""

from __future__ import annotations

import logging
import time
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from s3o_compile.errors import InfeasibleError
from s3o_compile.feasibility import DEFAULT_FEASIBILITY
from s3o_exec.evaluation.tasks import Task

log = logging.getLogger(__name__)

COLUMNS = (
    "task",
    "difficulty",
    "area_m2",
    "n_objects",
    "method",
    "execution",
    "execution_seed",
    "status",
    "completion",
    "success",
    "collected",
    "execution_time_s",
    "navigation_time_s",
    "replans",
    "partition_rank",
    "gotos",
    "expected_collected",
    "utility",
    "iterations",
    "backend",
    "feasibility",
    "planning_time_s",
    "compile_time_s",
    "profile",
    "mode",
    "regrounds",
    "skipped",
    "exec_planning_s",
)
# The columns of results written before robot profiles, and what their rows mean in the new ones.
LEGACY_COLUMNS = COLUMNS[: COLUMNS.index("profile")]
LEGACY_DEFAULTS = {
    "profile": "kinematic",
    "mode": "open-loop",
    "regrounds": "0",
    "skipped": "0",
    "exec_planning_s": "0",
}
TIMING_COLUMNS = ("planning_time_s", "compile_time_s")  # wall-clock: excluded from identity checks
KEY_COLUMNS = ("task", "method", "execution")


@dataclass(frozen=True)
class Settings:
    """Everything of an evaluation that changes results (written to config.json)."""

    seed: int = 0
    executions: int = 10
    iterations: int | None = 16
    budget_s: float | None = None
    feasibility: str = DEFAULT_FEASIBILITY
    backend: str = "exhaustive"
    n_plans: int = 5
    profile: str = "faithful"  # robot time model of the executions (s3o_exec.profile)
    closed_loop: bool = False
    replan_budget_s: float = 1.0  # closed loop only
    retries: int = 2  # closed loop only

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class Job:
    task: Task
    method: str
    settings: Settings

    @property
    def key(self) -> tuple[str, str]:
        return (self.task.name, self.method)


def _executor(scene: Any, profile: str) -> Any:
    from s3o_exec.executor import ExecConfig, Executor
    from s3o_exec.profile import get_profile

    return Executor(
        scene, ExecConfig(profile=get_profile(profile))
    )  # one per job: it memoises the maps grown by sensed chairs


def plan_seed(seed: int, task: int) -> int:
    return int(np.random.SeedSequence(seed, spawn_key=(task, 1)).generate_state(1)[0])


def execution_seed(seed: int, task: int, execution: int) -> int:
    return int(np.random.SeedSequence(seed, spawn_key=(task, 2, execution)).generate_state(1)[0])


def _fmt(value: Any) -> str:
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        return f"{round(value, 6):.6f}".rstrip("0").rstrip(".") if value == value else "nan"
    return "" if value is None else str(value)


def run_job(job: Job) -> list[dict[str, str]]:
    """The job's rows (one per execution, formatted as CSV strings, in execution order)."""
    from s3o_compile.statespace import optimise
    from s3o_exec.executor import parse_plan
    from s3o_ground.context import GroundingContext
    from s3o_ground.tamp import get_method, plan_tamp

    s, task = job.settings, job.task
    method = get_method(job.method)
    scene = task.scene()
    pseed = plan_seed(s.seed, task.index)
    t0 = time.monotonic()
    plan = None
    try:
        spaces = optimise(scene, mode=method.state_space, feasibility=s.feasibility, seed=pseed)
        ctx = GroundingContext.from_spaces(spaces)
        t_compile = time.monotonic() - t0
        plan, _ = plan_tamp(
            ctx,
            method,
            backend=s.backend,
            n_plans=s.n_plans,
            iterations=s.iterations,
            budget_s=s.budget_s,
            seed=pseed,
            workers=1,
        )
    except InfeasibleError as exc:
        log.warning("%s %s: no plan (%s)", task.name, job.method, exc)
        t_compile = time.monotonic() - t0
    t_plan = time.monotonic() - t0
    base = {
        "task": task.name,
        "difficulty": task.difficulty,
        "area_m2": task.area_m2,
        "n_objects": task.n_objects,
        "method": job.method,
        "iterations": plan.statistics["iterations"] if plan else 0,
        "backend": s.backend,
        "feasibility": s.feasibility,
        "planning_time_s": t_plan,
        "compile_time_s": t_compile,
        "profile": s.profile,
        "mode": "closed-loop" if s.closed_loop else "open-loop",
    }
    rows = []
    executor = _executor(scene, s.profile) if plan is not None else None
    steps = parse_plan(plan.to_json(), scene) if plan is not None else []
    for e in range(s.executions):
        eseed = execution_seed(s.seed, task.index, e)
        row: dict[str, Any] = {**base, "execution": e, "execution_seed": eseed}
        if plan is None or executor is None:
            row.update(
                status="no-plan",
                completion=0.0,
                success=False,
                collected=0,
                execution_time_s=0.0,
                navigation_time_s=0.0,
                replans=0,
                partition_rank=0,
                gotos=0,
                expected_collected=0.0,
                utility=float("nan"),
                regrounds=0,
                skipped=0,
                exec_planning_s=0.0,
            )
        else:
            replanner = None
            if s.closed_loop:
                from s3o_exec.closed_loop import ClosedLoop

                replanner = ClosedLoop(
                    ctx, plan.partition_rank, seed=eseed, budget_s=s.replan_budget_s, retries=s.retries
                )
            result, _ = executor.run(steps, seed=eseed, replanner=replanner)
            row.update(
                status="ok",
                completion=result.completion,
                success=result.success,
                collected=len(result.collected),
                execution_time_s=result.execution_time_s,
                navigation_time_s=result.navigation_time_s,
                replans=result.replans,
                partition_rank=plan.partition_rank,
                gotos=plan.gotos,
                expected_collected=plan.expected_collected,
                utility=plan.utility,
                regrounds=result.regrounds,
                skipped=len(result.skipped),
                exec_planning_s=result.planning_time_s,
            )
        rows.append({c: _fmt(row[c]) for c in COLUMNS})
    return rows
