"""Fast Downward, any unified-planning engine, and UP's plan validator.

The only module that imports `unified_planning` and `up_fast_downward`. The `fd` backend
runs the Fast Downward driver shipped inside up-fast-downward directly on the compiled PDDL
files (a subprocess in its own session, killed at the deadline), which keeps the per-call
overhead to the driver itself: UP's PDDL parser costs about a second on 16 locations and is
only needed by `up:<engine>` backends and by validation. All UP objects live in a private
`Environment` with the credits banner off; UP's global environment is never touched.
"""
from __future__ import annotations

import contextlib
import functools
import importlib.resources
import os
import logging
import re
import signal
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path
from typing import Any, Iterator, Sequence
from unittest import mock

from s3o_compile.backends import ERROR, SOLVED, SOLVED_OPTIMAL, TIMEOUT, UNSOLVABLE, SymbolicPlan, TaskLike
from s3o_compile.backends.sas_plan import read_sas_plan
from s3o_compile.backends.taskfiles import TaskFiles, replay, task_files
from s3o_compile.backends.topk import lawler_plans

_log = logging.getLogger(__name__)

ADMISSIBLE = ("lmcut", "blind", "hmax", "ipdb", "cegar", "merge_and_shrink", "cpdbs", "operatorcounting", "zopdbs")
FD_UNSOLVABLE = (10, 11, 12)  # translate / search proved unsolvable, or search space exhausted


def make(kind: str, arg: str) -> Any:
    if kind == "fd":
        return FastDownwardBackend(arg or "seq-opt-lmcut")
    return UPEngineBackend(arg)


@functools.lru_cache(maxsize=1)
def _driver() -> Path:
    import up_fast_downward  # noqa: F401 - the package that ships the driver

    return Path(str(importlib.resources.files("up_fast_downward").joinpath("downward/fast-downward.py")))


def is_optimal_config(config: str) -> bool:
    """Whether an FD alias or search string guarantees optimal plans."""
    if not config.startswith("astar("):
        return config.startswith("seq-opt")
    return any(h in config for h in ADMISSIBLE)


class FastDownwardBackend:
    """`fd:<alias>` (any FD alias) or `fd:<search string>` such as `fd:astar(lmcut())`."""

    def __init__(self, config: str = "seq-opt-lmcut") -> None:
        self.config = config
        self.name = f"fd:{config}"
        self.optimal = is_optimal_config(config)

    def available(self) -> bool:
        try:
            return _driver().is_file()
        except ImportError:
            return False

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan:
        with task_files(task) as tf:
            return self._run(tf, timeout_s)

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]:
        with task_files(task) as tf:
            return lawler_plans(tf, n, timeout_s, self.solve, self.name, self.optimal)

    def _command(self, tf: TaskFiles, plan_file: Path) -> list[str]:
        cmd = [sys.executable, str(_driver()), "--plan-file", str(plan_file), "--log-level", "warning"]
        if "(" in self.config:
            return cmd + [str(tf.path("domain.pddl")), str(tf.path("problem.pddl")), "--search", self.config]
        return cmd + ["--alias", self.config, str(tf.path("domain.pddl")), str(tf.path("problem.pddl"))]

    def _run(self, tf: TaskFiles, timeout_s: float) -> SymbolicPlan:
        t0 = time.perf_counter()
        with tempfile.TemporaryDirectory(prefix="s3o-fd-") as tmp:
            plan_file = Path(tmp) / "sas_plan"
            proc = subprocess.Popen(self._command(tf, plan_file), cwd=tmp, stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True, start_new_session=True)
            try:
                log, _ = proc.communicate(timeout=max(0.01, timeout_s))
                timed_out = False
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(proc.pid, signal.SIGKILL)
                log, _ = proc.communicate()
                timed_out = True
            elapsed = time.perf_counter() - t0
            files = sorted(Path(tmp).glob("sas_plan*"), key=lambda p: int(p.suffix[1:] or 0) if p.suffix[1:].isdigit() else 0)
            steps = read_sas_plan(files[-1].read_text(), tf.names) if files else None
        stats = {"exit_code": proc.returncode, "expanded": _last_int(log, r"Expanded (\d+) state")}
        tail = "\n".join(log.strip().splitlines()[-20:])
        if steps is not None:
            try:
                cost = replay(tf.task, steps)
            except ValueError as exc:
                return SymbolicPlan(ERROR, tuple(steps), None, elapsed, self.name, stats, f"invalid plan from FD: {exc}\n{tail}")
            status = SOLVED_OPTIMAL if self.optimal and not timed_out and proc.returncode == 0 else SOLVED
            if timed_out and self.optimal:
                status = TIMEOUT
            return SymbolicPlan(status, tuple(steps), cost, elapsed, self.name, stats, tail)
        if timed_out or proc.returncode in (23, 22, 24):
            return SymbolicPlan(TIMEOUT, (), None, elapsed, self.name, stats, tail)
        if proc.returncode in FD_UNSOLVABLE:
            return SymbolicPlan(UNSOLVABLE, (), None, elapsed, self.name, stats, tail)
        return SymbolicPlan(ERROR, (), None, elapsed, self.name, stats, tail)


def _last_int(text: str, pattern: str) -> int | None:
    found = re.findall(pattern, text)
    return int(found[-1]) if found else None


# --- unified-planning: private environment, PDDL reading, engines, validation ---------------

@functools.lru_cache(maxsize=1)
def environment() -> Any:
    from unified_planning.environment import Environment

    env = Environment()
    env.credits_stream = None
    return env


@contextlib.contextmanager
def _bound_to_private_env() -> Iterator[None]:
    """UP 1.3 builds some objects without passing the environment through, so they land in
    the global one and fail an assertion: `MinimizeActionCosts` in the PDDL reader and
    `InstantaneousAction` in the grounder the plan validator uses. While UP runs here those
    two classes are swapped for subclasses bound to the private environment."""
    import unified_planning.engines.compilers.utils as cutils
    import unified_planning.model.metrics as metrics

    costs_cls, action_cls = _bound_classes()
    with mock.patch.object(metrics, "MinimizeActionCosts", costs_cls), mock.patch.object(cutils, "InstantaneousAction", action_cls):
        yield


@functools.lru_cache(maxsize=1)
def _bound_classes() -> tuple[type, type]:
    """The two subclasses, made once (isinstance checks compare against the patched name)."""
    from unified_planning.model import InstantaneousAction, MinimizeActionCosts

    env = environment()

    class _Costs(MinimizeActionCosts):  # type: ignore[misc]
        def __init__(self, costs: Any, default: Any = None, environment: Any = None) -> None:
            super().__init__(costs, default, environment or env)

    class _AnyAction(type(InstantaneousAction)):  # type: ignore[misc]
        def __instancecheck__(cls, obj: Any) -> bool:  # the grounder's isinstance test must pass plain actions
            return isinstance(obj, InstantaneousAction)

    class _Action(InstantaneousAction, metaclass=_AnyAction):  # type: ignore[misc]
        def __init__(self, _name: str, _parameters: Any = None, _env: Any = None, **kwargs: Any) -> None:
            super().__init__(_name, _parameters, _env or env, **kwargs)

    return _Costs, _Action


def read_pddl(tf: TaskFiles) -> Any:
    """The compiled PDDL as a UP problem in the private environment."""
    from unified_planning.io import PDDLReader

    with _bound_to_private_env():
        return PDDLReader(environment()).parse_problem(str(tf.path("domain.pddl")), str(tf.path("problem.pddl")))


def _up_plan(problem: Any, tf: TaskFiles, steps: Sequence[Sequence[str]]) -> Any:
    from unified_planning.plans import ActionInstance, SequentialPlan

    env = environment()
    sym = {**dict(tf.names.locations), **dict(tf.names.items)}
    actions = []
    for s in steps:
        action = problem.action(s[0])
        args = [env.expression_manager.ObjectExp(problem.object(sym[a])) for a in s[1:]]
        actions.append(ActionInstance(action, args))
    return SequentialPlan(actions, environment=env)


def validate(task: TaskLike, steps: Sequence[Sequence[str]], problem: Any = None) -> tuple[bool, int | None, str]:
    """UP's sequential plan validator on the compiled PDDL: (valid, recomputed cost, reason)."""
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.engines.plan_validator import SequentialPlanValidator

    with task_files(task) as tf:
        problem = problem if problem is not None else read_pddl(tf)
        try:
            plan = _up_plan(problem, tf, steps)
        except (KeyError, ValueError) as exc:
            return False, None, f"plan names an unknown action or object: {exc}"
        with _bound_to_private_env():
            result = SequentialPlanValidator(environment=environment()).validate(problem, plan)
    if result.status != ValidationResultStatus.VALID:
        return False, None, result.reason.name if result.reason is not None else "invalid"
    values = list((result.metric_evaluations or {}).values())
    return True, (int(values[0]) if values else None), "valid"


class UPEngineBackend:
    """`up:<engine>`: any OneshotPlanner engine installed in the UP environment."""

    def __init__(self, engine: str) -> None:
        self.engine = engine
        self.name = f"up:{engine}"

    def available(self) -> bool:
        try:
            return self.engine in environment().factory.engines
        except ImportError:
            return False

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan:
        from unified_planning.engines import PlanGenerationResultStatus as S

        t0 = time.perf_counter()
        with task_files(task) as tf:
            problem = read_pddl(tf)
            # UP warns through `warnings` (e.g. "cannot establish whether ... can solve this
            # problem"); a library must not print, so the warnings go to the log instead.
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                with environment().factory.OneshotPlanner(name=self.engine) as planner:
                    result = planner.solve(problem, timeout=timeout_s)
            for w in caught:
                _log.debug("%s: %s", self.name, w.message)
            elapsed = time.perf_counter() - t0
            log = "\n".join(str(m.message) for m in result.log_messages or [])[-2000:]
            if result.status in (S.SOLVED_OPTIMALLY, S.SOLVED_SATISFICING) and result.plan is not None:
                steps = tuple((a.action.name, *(tf.names.scene_id(p.object().name) for p in a.actual_parameters))
                              for a in result.plan.actions)
                status = SOLVED_OPTIMAL if result.status == S.SOLVED_OPTIMALLY else SOLVED
                return SymbolicPlan(status, steps, replay(tf.task, steps), elapsed, self.name, {}, log)
        status = {S.UNSOLVABLE_PROVEN: UNSOLVABLE, S.UNSOLVABLE_INCOMPLETELY: UNSOLVABLE, S.TIMEOUT: TIMEOUT}.get(result.status, ERROR)
        return SymbolicPlan(status, (), None, elapsed, self.name, {}, log)

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]:
        with task_files(task) as tf:
            return lawler_plans(tf, n, timeout_s, self.solve, self.name, False)

