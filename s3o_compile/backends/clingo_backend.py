"""The clingo backend: the compiled `domain.lp` + `problem.lp` through clingo's Python API.

The only module that imports `clingo`. Optimisation is branch-and-bound on the regret
weights of the encoding (see `s3o_compile.emit.asp`; measured faster than the core-guided
strategies on these tasks). `plans(n)` enumerates the optimal models of one cost level,
then adds `#sum(cost) > previous level` as a new program part and solves again (multi-shot,
no `#include <incmode>`). For one plan of a collect-only task of `prune.MIN_TARGETS` goal
locations or more, the session first computes bounds (`backends.prune`: the subtour
relaxation and a local-search path) and adds them as a program part: the legs no plan within
the upper bound can use are forbidden (reduced-cost fixing, exact for the optimum), and the
local-search path is the domain heuristic's first choice, so the first model is that path
and a timeout returns at least it; a model whose cost meets the lower bound is optimal
without waiting for the proof (the search stops there).

The timeout is a wall-clock promise for the whole call, grounding included: the bounds are
computed here within shares of the timeout (`BOUNDS_SHARE`, `PATH_WALL_SHARE`), then clingo
loads, grounds and solves in a forked child (`backends.forked`) that reports every better model
as it finds it; at the deadline the child is killed and the best model so far (or the
local-search path, if clingo had none yet) comes back labelled `timeout`, never `unsolvable`.
Inside the child every solve call is asynchronous and stops a little before the kill, so a
normal timeout still reports clingo's statistics.

Waits are chunked (at most `MAX_WAIT_S` per `SolveHandle.wait` call): clingo converts the wait
time to a C++ duration, and 1e10 s or `inf` overflowed it, so the wait returned at once and an
unlimited solve was cancelled within 3 ms as a "timeout" with a worse plan. Every model's
steps are replayed against `task.json` (`plan_cost`) and must cost what clingo's optimisation
says, so an empty or foreign `problem.lp` cannot pass for a plan.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any

import clingo

from s3o_compile.backends import PlanStatus, SymbolicPlan, TaskLike, check_timeout, forked, prune
from s3o_compile.backends.taskfiles import TaskFiles, steps_for_order, task_files
from s3o_compile.errors import InputError
from s3o_compile.task import plan_cost

DEFAULT_OPTIONS = ("--opt-strategy=bb", "--opt-mode=optN", "--models=0", "--parallel-mode=1")
# The full plan cost, exactly as the encoding's #minimize statements add it up.
COST = (
    "#sum { R,A,B : next(A,B), regret(A,B,R) ; R,A,end : last(A), end_regret(A,R) ; "
    "K,bound : bound(K) ; D,O,pick : at(O,_), pickup_cost(D) }"
)
# The same for the event-sequence encoding (place goals or a capacity; s3o_compile.emit.asp).
EVENT_COST = (
    "#sum { R,A,B : next(A,B), regret(A,B,R) ; R,A,end : last(A), end_regret(A,R) ; "
    "X,A,B,unload : unload(A,B), unload_extra(A,B,X) ; K,bound : bound(K) ; "
    "D,E,manipulate : event(E), manipulation_cost(E,D) }"
)
# Top-n of an event-sequence task: an unload empties a non-empty bin. Unloading an empty one is the PDDL
# no-op unload(l, lvl0, lvl0) (Fast Downward's translator drops it, so SymK never lists such a
# plan): it only adds a dearer copy of the same events to the list (`backends.plan_identity`).
NONEMPTY_UNLOAD = "nonempty_trip(T) :- trip(E,T), pickup(E).\n:- unload(A,B), trip(A,T), not nonempty_trip(T).\n"
Model = tuple[int, list[str]]  # (optimisation value, shown atoms as text)
BOUNDS_SHARE = (
    0.25  # of the timeout, as CPU seconds, at most for the relaxation's cut rounds (then its bounds as they are)
)
BOUNDS_WALL_SHARE = 0.3  # of the timeout, in wall time, at most for those rounds (a loaded machine)
PATH_WALL_SHARE = 0.5  # of the timeout, in wall time, by which the local search stops its kicks
MAX_WAIT_S = 3600.0  # longest single wait; clingo's duration conversion overflows near 1e10 s
CHILD_MARGIN_S = 0.2  # the child stops its search this much (at most 5 % of the timeout) before the kill


def make(kind: str, arg: str) -> ClingoBackend:
    return ClingoBackend(tuple(arg.split()) if arg else ())


class ClingoBackend:
    """clingo with the project's encoding; `extra_options` are appended to the defaults."""

    def __init__(self, extra_options: tuple[str, ...] = ()) -> None:
        self.options = DEFAULT_OPTIONS + tuple(extra_options)
        self.name = "clingo"

    def available(self) -> bool:
        return True

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan:
        return self.plans(task, 1, timeout_s)[0]

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]:
        check_timeout(timeout_s)
        t0 = time.perf_counter()
        with task_files(task) as tf:
            bounded = n <= 1 and prune.applies(tf)
            options = self.options + (("--heuristic=Domain",) if bounded else ())
            bounds = None
            if bounded:
                bounds = prune.prune(
                    tf,
                    BOUNDS_SHARE * timeout_s,
                    wall_s=BOUNDS_WALL_SHARE * timeout_s,
                    deadline=t0 + PATH_WALL_SHARE * timeout_s,
                )
            return _Call(tf, options, bounds, t0).run(max(1, n), t0 + timeout_s)


class _Call:
    """One call: clingo runs in a forked child (`backends.forked`) killed at the deadline,
    so grounding is inside the timeout too; the parent keeps every event and decodes here.
    Without a deadline (`inf`) or without fork, the same search runs in this process."""

    def __init__(self, tf: TaskFiles, options: tuple[str, ...], bounds: prune.Pruning | None, t0: float) -> None:
        self.tf, self.options, self.bounds, self.t0 = tf, options, bounds, t0
        self.levels: list[tuple[list[Model], float]] = []
        self.incumbent: Model | None = None
        self.models = 0
        self.first_model_s: float | None = None  # when clingo's first model arrived (from the call's start)
        self.phase = "starting"
        self.unsat = False
        self.stats: dict[str, Any] = {}
        self.log = ""

    def event(self, e: tuple[Any, ...]) -> None:
        kind = e[0]
        if kind == "phase":
            self.phase = e[1]
        elif kind == "model":
            self.incumbent, self.models = (e[1], e[2]), self.models + 1
            if self.first_model_s is None:
                self.first_model_s = round(time.perf_counter() - self.t0, 4)
        elif kind == "level":
            self.levels.append((e[1], e[2]))
        elif kind == "unsat":
            self.unsat = True
        elif kind == "done":
            self.stats, self.log = e[1], e[2]

    def run(self, n: int, deadline: float) -> list[SymbolicPlan]:
        program = None if self.bounds is None else _bounds_program(self.bounds, self.tf)
        lb = None if self.bounds is None else self.bounds.lower_bound
        if deadline == float("inf") or not forked.available():
            _search(self.tf, self.options, program, lb, n, deadline, self.event)
            return self._result(n)
        margin = min(CHILD_MARGIN_S, 0.05 * (deadline - self.t0))
        ending = forked.run(
            lambda emit: _search(self.tf, self.options, program, lb, n, deadline - margin, emit), deadline, self.event
        )
        if ending.how == "raised" and ending.error_type == "InputError":
            raise InputError(ending.message)
        if ending.how == "deadline":
            self.log = f"clingo's process was stopped at the deadline while {self.phase}"
            self.stats = {"models": self.models, "stopped_while": self.phase}
        elif ending.how != "done":
            why = f"{ending.error_type}: {ending.message}" if ending.how == "raised" else "it ended without a result"
            return [self._failure(f"clingo's process failed while {self.phase} ({why})")]
        return self._result(n)

    def _result(self, n: int) -> list[SymbolicPlan]:
        out: list[SymbolicPlan] = []
        for i, (models, at) in enumerate(self.levels):
            status = PlanStatus.SOLVED_OPTIMAL if i == 0 else PlanStatus.SOLVED
            out += [self._plan(m, status, at - self.t0) for m in models]
        if out:
            return out[:n]
        elapsed = time.perf_counter() - self.t0
        if self.unsat:
            return [SymbolicPlan(PlanStatus.UNSOLVABLE, (), None, elapsed, "clingo", self._stats(), self.log)]
        if self.incumbent is not None:
            met = self.bounds is not None and self.incumbent[0] <= self.bounds.lower_bound
            return [self._plan(self.incumbent, PlanStatus.SOLVED_OPTIMAL if met else PlanStatus.TIMEOUT, elapsed)]
        return [
            self._bound_plan(elapsed)
            or SymbolicPlan(PlanStatus.TIMEOUT, (), None, elapsed, "clingo", self._stats(), self.log)
        ]

    def _failure(self, why: str) -> SymbolicPlan:
        elapsed = time.perf_counter() - self.t0
        plan = self._plan(self.incumbent, PlanStatus.ERROR, elapsed) if self.incumbent else None
        return SymbolicPlan(
            PlanStatus.ERROR,
            plan.steps if plan else (),
            plan.cost if plan else None,
            elapsed,
            "clingo",
            self._stats(),
            why,
        )

    def _plan(self, model: Model, status: PlanStatus, elapsed: float) -> SymbolicPlan:
        cost, shown = model
        task = self.tf.task
        try:
            if task.collect_only:  # the visit-order encoding
                symbols = [clingo.parse_term(s) for s in shown]
                visits = sorted((s.arguments[1].number, s.arguments[0].name) for s in symbols if s.name == "visit")
                order = [self.tf.names.scene_id(loc) for n, loc in visits if n > 0]
                # one goto per leg is the cheapest walk iff it costs what clingo's optimisation
                # (closure costs) says; only otherwise route legs through the closure (numpy)
                steps = steps_for_order(self.tf, order, direct=True)
                if plan_cost(task, steps) != cost:
                    steps = steps_for_order(self.tf, order)
            else:  # the event encoding's numpy-backed decoder (start-up of collect solves)
                from s3o_compile.emit.asp import model_steps

                steps = tuple(model_steps(task, self.tf.names, shown))
            replayed = plan_cost(task, steps)
        except (ValueError, RuntimeError) as exc:
            return SymbolicPlan(
                PlanStatus.ERROR, (), None, elapsed, "clingo", self._stats(), f"clingo's model is not a plan: {exc}"
            )
        if replayed != cost:
            return SymbolicPlan(
                PlanStatus.ERROR,
                steps,
                replayed,
                elapsed,
                "clingo",
                self._stats(),
                f"clingo's optimisation value {cost} is not the plan's cost {replayed}",
            )
        return SymbolicPlan(status, steps, cost, elapsed, "clingo", self._stats(), self.log)

    def _bound_plan(self, elapsed: float) -> SymbolicPlan | None:
        """Out of time before clingo's first model: the upper bound's path, if there is one."""
        if self.bounds is None:
            return None
        order = list(self.bounds.order)
        steps = steps_for_order(self.tf, order, direct=True)
        return SymbolicPlan(
            PlanStatus.TIMEOUT, steps, plan_cost(self.tf.task, steps), elapsed, "clingo", self._stats(), self.log
        )

    def _stats(self) -> dict[str, Any]:
        first = {} if self.first_model_s is None else {"first_model_s": self.first_model_s}
        if self.bounds is None:
            return first | self.stats
        b = self.bounds
        bounds = {"lower_bound": b.lower_bound, "upper_bound": b.upper_bound, "pruned_legs": len(b.beyond)}
        return bounds | first | self.stats


def _search(
    tf: TaskFiles,
    options: tuple[str, ...],
    program: str | None,
    lower_bound: int | None,
    n: int,
    deadline: float,
    emit: Callable[[tuple[Any, ...]], None],
) -> None:
    """Load, ground and solve, reporting as it goes: `phase`, each better first-level
    `model`, each proven `level` (its models and the instant), `unsat`, then `done` (statistics,
    log). Every later level is a new program part `#sum(cost) > previous level` (multi-shot)."""
    messages: list[str] = []
    ctl = clingo.Control(list(options), logger=lambda code, msg: messages.append(msg.strip()))
    emit(("phase", "loading"))
    for name in ("domain.lp", "problem.lp"):
        try:
            ctl.load(str(tf.path(name)))
        except RuntimeError as exc:
            raise InputError(f"{tf.path(name)}: clingo cannot parse it ({_log(messages) or exc})") from None
    parts: list[tuple[str, Sequence[clingo.Symbol]]] = [("base", [])]
    if program is not None:
        ctl.add("bounds", [], program)
        parts.append(("bounds", []))
    if n > 1 and not tf.task.collect_only:
        ctl.add("nonempty_unload", [], NONEMPTY_UNLOAD)
        parts.append(("nonempty_unload", []))
    emit(("phase", "grounding"))
    try:
        ctl.ground(parts)
    except RuntimeError as exc:
        raise InputError(f"{tf.dir}: clingo cannot ground domain.lp + problem.lp ({_log(messages) or exc})") from None
    emit(("phase", "solving"))
    found = 0
    while found < n:
        first = found == 0
        proven, timed_out = _solve_level(
            ctl, n - found, deadline, emit if first else None, lower_bound if first else None
        )
        if not proven:
            if not timed_out and first:
                emit(("unsat",))
            break
        emit(("level", proven, time.perf_counter()))
        found += len(proven)
        if timed_out:
            break
        part = f"level{found}"  # every further plan costs more than this level
        cost_sum = COST if tf.task.collect_only else EVENT_COST
        ctl.add(part, [], f":- {cost_sum} <= {proven[0][0]}.")
        emit(("phase", "grounding"))
        ctl.ground([(part, [])])
        emit(("phase", "solving"))
    emit(("done", _clingo_stats(ctl), _log(messages)))


def _solve_level(
    ctl: clingo.Control,
    want: int,
    deadline: float,
    emit: Callable[[tuple[Any, ...]], None] | None,
    lower_bound: int | None,
) -> tuple[list[Model], bool]:
    """Solve the current program: (proven optimal models, timed out). Each better model goes
    to `emit`; one that meets `lower_bound` is optimal at once (the search stops there)."""
    proven: list[Model] = []
    best: list[Model | None] = [None]

    def on_model(m: clingo.Model) -> bool:
        item = (int(m.cost[0]) if m.cost else 0, [str(s) for s in m.symbols(shown=True)])
        best[0] = item
        if emit is not None:
            emit(("model", *item))
        if m.optimality_proven or (lower_bound is not None and item[0] <= lower_bound):
            proven.append(item)
        return len(proven) < want and not (lower_bound is not None and item[0] <= lower_bound)

    timed_out = False
    with ctl.solve(on_model=on_model, async_=True) as handle:
        if not _wait(handle, deadline):
            handle.cancel()
            timed_out = True
        result = handle.get()
    if not timed_out and not result.unsatisfiable and not proven and best[0] is not None:
        proven.append(best[0])  # search exhausted: the last model is optimal
    return proven, timed_out and len(proven) < want


def _clingo_stats(ctl: clingo.Control) -> dict[str, Any]:
    s = ctl.statistics
    try:
        summ, solv = s["summary"], s["solving"]["solvers"]
        return {
            "models": int(summ["models"]["enumerated"]),
            "choices": int(solv["choices"]),
            "conflicts": int(solv["conflicts"]),
            "solve_time_s": round(float(summ["times"]["solve"]), 4),
        }
    except (KeyError, TypeError):
        return {}


def _log(messages: list[str]) -> str:
    return "\n".join(messages[-20:])


def _bounds_program(b: prune.Pruning, tf: TaskFiles) -> str:
    """Forbidden legs (`beyond/2`, `end` for ending there), the reduced-cost budget (no plan
    within the upper bound spends more than `slack` on its legs' reduced costs, `prune`), and
    the local-search path as the domain heuristic's preferred successors."""
    loc = tf.names.loc
    facts = [f"beyond({loc(a)},{'end' if z is None else loc(z)})." for a, z in b.beyond]
    facts += [f"reduced({loc(a)},{'end' if z is None else loc(z)},{w})." for a, z, w in b.reduced]
    path = [tf.task.start, *b.order]
    facts += [f"tour({loc(a)},{loc(z)})." for a, z in zip(path, path[1:])]
    rules = (
        ":- next(A,B), beyond(A,B).\n:- last(A), beyond(A,end).\n"
        "#heuristic next(A,B) : tour(A,B). [2,true]\n#defined beyond/2.\n#defined tour/2.\n#defined reduced/3.\n"
    )
    if b.slack >= 0:
        rules += f":- #sum {{ W,A,B : next(A,B), reduced(A,B,W) ; W,A,end : last(A), reduced(A,end,W) }} > {b.slack}.\n"
    return "\n".join(facts) + "\n" + rules


def _wait(handle: clingo.SolveHandle, deadline: float) -> bool:
    """Whether the solve finished before `deadline` (perf_counter seconds, `inf` = never)."""
    while True:
        left = deadline - time.perf_counter()
        if not left > 0:
            return bool(handle.wait(0))
        if handle.wait(min(left, MAX_WAIT_S)):
            return True
