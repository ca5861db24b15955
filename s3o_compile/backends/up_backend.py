"""Any unified-planning engine (`up:<engine>`), UP's PDDL reader and UP's plan validator.

The only module that imports `unified_planning`; it is imported only for `up:<engine>`
backends and for `--validate` (the `fd` backend runs Fast Downward's driver without it, see
`fd_backend`).

Environment: everything here uses UP's *global* environment (`get_environment()`), with its
credits banner turned off once. unified-planning 1.3's `PDDLReader` (its `MinimizeActionCosts`)
and the grounder behind `SequentialPlanValidator` (its `InstantaneousAction`) build objects
without passing a private `Environment` through (upstream aiplan4eu/unified-planning#824,
merged, and #835, open), so a private one fails UP's own environment assertions. Earlier code
patched those two classes with `unittest.mock` while UP ran; the global environment needs no
patching and works with UP 1.3 and later alike.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import logging
import time
import warnings
from collections.abc import Hashable, Sequence
from typing import Any

from s3o_compile.backends import PlanStatus, SymbolicPlan, TaskLike, check_timeout
from s3o_compile.backends.plan_identity import plan_count, plan_key
from s3o_compile.backends.sas_plan import LEVEL
from s3o_compile.backends.taskfiles import TaskFiles, task_files
from s3o_compile.backends.topk import lawler_plans
from s3o_compile.task import Step, plan_cost

_log = logging.getLogger(__name__)
NO_LIMIT_S = 1e6  # longer timeouts are passed to UP as "no limit" (its engines convert them)


def make(kind: str, arg: str) -> Any:
    return UPEngineBackend(arg)


@functools.lru_cache(maxsize=1)
def environment() -> Any:
    """UP's global environment, credits banner off (a library must not print)."""
    from unified_planning.environment import get_environment

    env = get_environment()
    env.credits_stream = None
    return env


def read_pddl(tf: TaskFiles) -> Any:
    """The compiled PDDL as a UP problem."""
    from unified_planning.io import PDDLReader

    return PDDLReader(environment()).parse_problem(str(tf.path("domain.pddl")), str(tf.path("problem.pddl")))


def _up_timeout(timeout_s: float) -> float | None:
    return None if check_timeout(timeout_s) > NO_LIMIT_S else timeout_s


def _up_plan(problem: Any, tf: TaskFiles, steps: Sequence[Step]) -> Any:
    """The steps as a UP plan; each argument is looked up in the symbol table of its kind
    (goto: two locations, pickup/pick/place: an item and a location, unload: a location;
    a bounded bin's fill levels are tracked here), so an item id equal to a location
    id cannot be mistaken for it."""
    from unified_planning.plans import ActionInstance, SequentialPlan

    env = environment()
    locs, items = dict(tf.names.locations), dict(tf.names.items)
    kinds = {"goto": (locs, locs), "unload": (locs,)} | {a: (items, locs) for a in ("pickup", "pick", "place")}
    bin_levels = tf.task.capacity is not None
    after = dict(tf.task.after)
    actions, fill = [], 0
    for s in steps:
        action = problem.action(s.action)
        names = [table[a] for table, a in zip(kinds[s.action], s.args)]
        if bin_levels and s.action == "pickup":  # the fill-level objects of emit.pddl
            names, fill = names + [f"lvl{fill}", f"lvl{fill + 1}"], fill + 1
        elif s.action == "unload":
            names, fill = names + [f"lvl{fill}", "lvl0"], 0
        elif s.action == "place" and after:  # the object its target waits for (emit.pddl)
            names.append(items[after.get(s.args[0], s.args[0])])
        args = [env.expression_manager.ObjectExp(problem.object(n)) for n in names]
        actions.append(ActionInstance(action, args))
    return SequentialPlan(actions, environment=env)


def _steps(tf: TaskFiles, plan: Any) -> tuple[Step, ...]:
    """A UP plan's actions as steps in scene ids (fill levels and place's waited-for object dropped)."""
    out = []
    for a in plan.actions:
        args = [tf.names.scene_id(p.object().name) for p in a.actual_parameters if not LEVEL.fullmatch(p.object().name)]
        out.append(Step(a.action.name, tuple(args[:2] if a.action.name == "place" else args)))
    return tuple(out)


def validate(task: TaskLike, steps: Sequence[Step], problem: Any = None) -> tuple[bool, int | None, str]:
    """UP's sequential plan validator on the compiled PDDL: (valid, recomputed cost, reason)."""
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.engines.plan_validator import SequentialPlanValidator

    with task_files(task) as tf:
        problem = problem if problem is not None else read_pddl(tf)
        try:
            plan = _up_plan(problem, tf, steps)
        except (KeyError, ValueError) as exc:
            return False, None, f"plan names an unknown action or object: {exc}"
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
                    result = planner.solve(problem, timeout=_up_timeout(timeout_s))
            for w in caught:
                _log.debug("%s: %s", self.name, w.message)
            elapsed = time.perf_counter() - t0
            log = "\n".join(str(m.message) for m in result.log_messages or [])[-2000:]
            if result.status in (S.SOLVED_OPTIMALLY, S.SOLVED_SATISFICING) and result.plan is not None:
                steps = _steps(tf, result.plan)
                status = PlanStatus.SOLVED_OPTIMAL if result.status == S.SOLVED_OPTIMALLY else PlanStatus.SOLVED
                try:
                    return SymbolicPlan(status, steps, plan_cost(tf.task, steps), elapsed, self.name, {}, log)
                except ValueError as exc:
                    return SymbolicPlan(
                        PlanStatus.ERROR, (), None, elapsed, self.name, {}, f"invalid plan from {self.name}: {exc}"
                    )
        # UNSOLVABLE_INCOMPLETELY is an incomplete engine giving up: it proves nothing
        status = {
            S.UNSOLVABLE_PROVEN: PlanStatus.UNSOLVABLE,
            S.UNSOLVABLE_INCOMPLETELY: PlanStatus.INCOMPLETE,
            S.TIMEOUT: PlanStatus.TIMEOUT,
            S.MEMOUT: PlanStatus.OUT_OF_MEMORY,
        }.get(result.status, PlanStatus.ERROR)
        return SymbolicPlan(status, (), None, elapsed, self.name, {}, log)

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]:
        check_timeout(timeout_s)
        with task_files(task) as tf:
            if self.engine == "symk":  # a top-k planner: its own enumeration, not Lawler's
                return _symk_plans(tf, n, timeout_s, self.name)
            return lawler_plans(tf, n, timeout_s, self.solve, self.name, False)


def _symk_plans(tf: TaskFiles, n: int, timeout_s: float, name: str) -> list[SymbolicPlan]:
    """SymK's top-k stream (`top_k` plan selector, every action sequence, cheapest first),
    read until n plans of our plan space are found (`plan_identity.plan_key`: the first plan of
    each identity is its cheapest), then SymK is stopped. Not SymK's `unordered` selector: one
    plan per action multiset hides identities (the optimal tidy plan followed by a useless
    goto has the action multiset of another event sequence's plan), and not SymK's own count
    of plans, which counts pickup orders and detours as different plans. Loopless plans only
    (`simple=true`, no state visited twice): every plan's cheapest version (legs by shortest
    walks, unloads of a non-empty bin) is loopless, and the stream holds fewer detours
    (tidy-place/p05, 20 plans: 293 action sequences instead of 418)."""
    from unified_planning.engines import PlanGenerationResultStatus as S

    t0 = time.perf_counter()
    problem = read_pddl(tf)
    n = max(1, plan_count(tf.task, n))  # a task with fewer plans: all of them
    config = "symk_bd(simple=true,plan_selection=top_k(num_plans=infinity,dump_plans=true))"
    status, raw = S.INTERMEDIATE, 0
    out: dict[Hashable, SymbolicPlan] = {}
    with warnings.catch_warnings(record=True):
        warnings.simplefilter("always")
        with environment().factory.AnytimePlanner(
            name="symk", params={"symk_anytime_search_config": config}
        ) as planner:
            left = max(0.01, t0 + timeout_s - time.perf_counter())
            with contextlib.closing(planner.get_solutions(problem, timeout=_up_timeout(left))) as stream:
                for result in stream:
                    status = result.status
                    if status != S.INTERMEDIATE or result.plan is None:
                        continue
                    raw += 1
                    steps = _steps(tf, result.plan)
                    key = plan_key(tf.task, steps)
                    if key is None or key in out:
                        continue
                    out[key] = SymbolicPlan(
                        PlanStatus.SOLVED, steps, plan_cost(tf.task, steps), time.perf_counter() - t0, name
                    )
                    if len(out) >= n:
                        break  # closing the stream stops SymK (UP terminates its process)
    if not out:
        return [
            SymbolicPlan(
                {S.TIMEOUT: PlanStatus.TIMEOUT, S.UNSOLVABLE_PROVEN: PlanStatus.UNSOLVABLE}.get(
                    status, PlanStatus.ERROR
                ),
                (),
                None,
                time.perf_counter() - t0,
                name,
                {"symk_plans": raw},
            )
        ]
    plans = list(out.values())
    best = plans[0].cost
    return [
        dataclasses.replace(
            p, status=PlanStatus.SOLVED_OPTIMAL if p.cost == best else PlanStatus.SOLVED, stats={"symk_plans": raw}
        )
        for p in plans
    ]
