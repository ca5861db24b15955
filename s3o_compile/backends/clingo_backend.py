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
without waiting for the proof. Every solve call is asynchronous, so a deadline is honoured within
the solver's reaction time (milliseconds) and reported as `timeout`, never `unsolvable`.

Waits are chunked (at most `MAX_WAIT_S` per `SolveHandle.wait` call): clingo converts the wait
time to a C++ duration, and 1e10 s or `inf` overflowed it, so the wait returned at once and an
unlimited solve was cancelled within 3 ms as a "timeout" with a worse plan. Every model's
steps are replayed against `task.json` (`plan_cost`) and must cost what clingo's optimisation
says, so an empty or foreign `problem.lp` cannot pass for a plan.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import clingo

from s3o_compile.backends import PlanStatus, SymbolicPlan, TaskLike, check_timeout, prune
from s3o_compile.backends.taskfiles import TaskFiles, steps_for_order, task_files
from s3o_compile.errors import InputError
from s3o_compile.task import Step, plan_cost

DEFAULT_OPTIONS = ("--opt-strategy=bb", "--opt-mode=optN", "--models=0", "--parallel-mode=1")
# The full plan cost, exactly as the encoding's #minimize statements add it up.
COST = (
    "#sum { R,A,B : next(A,B), regret(A,B,R) ; R,A,end : last(A), end_regret(A,R) ; "
    "K,bound : bound(K) ; D,O,pick : at(O,_), pickup_cost(D) }"
)
# The same for tidy tasks' event-sequence encoding (s3o_compile.emit.tidy_asp).
TIDY_COST = (
    "#sum { R,A,B : next(A,B), regret(A,B,R) ; R,A,end : last(A), end_regret(A,R) ; "
    "X,A,B,unload : unload(A,B), unload_extra(A,B,X) ; K,bound : bound(K) ; "
    "D,E,manipulate : event(E), manipulation_cost(E,D) }"
)
Model = tuple[int, Sequence["clingo.Symbol"]]
BOUNDS_SHARE = (
    0.25  # of the timeout, as CPU seconds, at most for the relaxation's cut rounds (then its bounds as they are)
)
MAX_WAIT_S = 3600.0  # longest single wait; clingo's duration conversion overflows near 1e10 s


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
        with task_files(task) as tf:
            bounded = n <= 1 and prune.applies(tf)
            options = self.options + (("--heuristic=Domain",) if bounded else ())
            return _Session(tf, options, bounded).run(max(1, n), timeout_s)


class _Session:
    def __init__(self, tf: TaskFiles, options: tuple[str, ...], bounded: bool = False) -> None:
        self.tf = tf
        self.bounded = bounded
        self.bounds: prune.Pruning | None = None
        self.messages: list[str] = []
        self.ctl = clingo.Control(list(options), logger=lambda code, msg: self.messages.append(msg.strip()))
        for name in ("domain.lp", "problem.lp"):
            try:
                self.ctl.load(str(tf.path(name)))
            except RuntimeError as exc:
                raise InputError(f"{tf.path(name)}: clingo cannot parse it ({self._log() or exc})") from None

    def run(self, n: int, timeout_s: float) -> list[SymbolicPlan]:
        t0 = time.perf_counter()
        deadline = t0 + timeout_s
        parts: list[tuple[str, Sequence[clingo.Symbol]]] = [("base", [])]
        if self.bounded:
            self.bounds = prune.prune(self.tf, BOUNDS_SHARE * timeout_s)
            if self.bounds is not None:
                self.ctl.add("bounds", [], _bounds_program(self.bounds, self.tf))
                parts.append(("bounds", []))
        try:
            self.ctl.ground(parts)
        except RuntimeError as exc:
            raise InputError(
                f"{self.tf.dir}: clingo cannot ground domain.lp + problem.lp ({self._log() or exc})"
            ) from None
        out: list[SymbolicPlan] = []
        while len(out) < n:
            proven, incumbent, timed_out = self._solve_level(n - len(out), deadline)
            if not proven and incumbent and self.bounds and incumbent[0] <= self.bounds.lower_bound:
                proven, timed_out = [incumbent], False  # meets the relaxation's lower bound
            elapsed = time.perf_counter() - t0
            if proven:
                status = PlanStatus.SOLVED_OPTIMAL if not out else PlanStatus.SOLVED
                out += [self._plan(m, status, elapsed) for m in proven]
                if timed_out:
                    break
                part = f"level{len(out)}"  # every further plan costs more than this level
                cost_sum = COST if self.tf.task.tidy is None else TIDY_COST
                self.ctl.add(part, [], f":- {cost_sum} <= {proven[0][0]}.")
                self.ctl.ground([(part, [])])
                continue
            if not out:  # nothing proven at the first level: unsolvable or out of time
                if timed_out:
                    out.append(
                        self._plan(incumbent, PlanStatus.TIMEOUT, elapsed)
                        if incumbent
                        else self._bound_plan(elapsed)
                        or SymbolicPlan(PlanStatus.TIMEOUT, (), None, elapsed, "clingo", self._stats(), self._log())
                    )
                else:
                    out.append(
                        SymbolicPlan(PlanStatus.UNSOLVABLE, (), None, elapsed, "clingo", self._stats(), self._log())
                    )
            break
        return out[:n]

    def _solve_level(self, want: int, deadline: float) -> tuple[list[Model], Model | None, bool]:
        """Solve the current program: (proven optimal models, best incumbent, timed out)."""
        proven: list[Model] = []
        best: list[Model | None] = [None]

        def on_model(m: clingo.Model) -> bool:
            item = (int(m.cost[0]) if m.cost else 0, m.symbols(shown=True))
            best[0] = item
            if m.optimality_proven:
                proven.append(item)
            return len(proven) < want

        timed_out = False
        with self.ctl.solve(on_model=on_model, async_=True) as handle:
            if not _wait(handle, deadline):
                handle.cancel()
                timed_out = True
            result = handle.get()
        if not timed_out and not result.unsatisfiable and not proven and best[0] is not None:
            proven.append(best[0])  # search exhausted: the last model is optimal
        return proven, best[0], timed_out and len(proven) < want

    def _plan(self, model: Model, status: PlanStatus, elapsed: float) -> SymbolicPlan:
        cost, symbols = model
        task = self.tf.task
        try:
            if task.tidy is None:
                visits = sorted((s.arguments[1].number, s.arguments[0].name) for s in symbols if s.name == "visit")
                order = [self.tf.names.scene_id(loc) for n, loc in visits if n > 0]
                # one goto per leg is the cheapest walk iff it costs what clingo's optimisation
                # (closure costs) says; only otherwise route legs through the closure (numpy)
                steps = steps_for_order(self.tf, order, direct=True)
                if plan_cost(task, steps) != cost:
                    steps = steps_for_order(self.tf, order)
            else:  # numpy-backed decoder, imported only for tidy tasks (start-up of collect solves)
                from s3o_compile.emit.tidy_asp import model_steps

                raw = model_steps(task, task.tidy, self.tf.names, (str(s) for s in symbols))
                steps = tuple(Step(a, tuple(rest)) for a, *rest in raw)
            replayed = plan_cost(task, steps)
        except ValueError as exc:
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
        return SymbolicPlan(status, steps, cost, elapsed, "clingo", self._stats(), self._log())

    def _bound_plan(self, elapsed: float) -> SymbolicPlan | None:
        """Out of time before clingo's first model: the upper bound's path, if there is one."""
        if self.bounds is None:
            return None
        order = list(self.bounds.order)
        steps = steps_for_order(self.tf, order, direct=True)
        return SymbolicPlan(
            PlanStatus.TIMEOUT, steps, plan_cost(self.tf.task, steps), elapsed, "clingo", self._stats(), self._log()
        )

    def _stats(self) -> dict[str, Any]:
        s = self.ctl.statistics
        extra: dict[str, Any] = {}
        if self.bounds is not None:
            b = self.bounds
            extra = {"lower_bound": b.lower_bound, "upper_bound": b.upper_bound, "pruned_legs": len(b.beyond)}
        try:
            summ, solv = s["summary"], s["solving"]["solvers"]
            return extra | {
                "models": int(summ["models"]["enumerated"]),
                "choices": int(solv["choices"]),
                "conflicts": int(solv["conflicts"]),
                "solve_time_s": round(float(summ["times"]["solve"]), 4),
            }
        except (KeyError, TypeError):
            return extra

    def _log(self) -> str:
        return "\n".join(self.messages[-20:])


def _bounds_program(b: prune.Pruning, tf: TaskFiles) -> str:
    """Forbidden legs (`beyond/2`, `end` for ending there) and the local-search path as the
    domain heuristic's preferred successors."""
    loc = tf.names.loc
    facts = [f"beyond({loc(a)},{'end' if z is None else loc(z)})." for a, z in b.beyond]
    path = [tf.task.start, *b.order]
    facts += [f"tour({loc(a)},{loc(z)})." for a, z in zip(path, path[1:])]
    rules = (
        ":- next(A,B), beyond(A,B).\n:- last(A), beyond(A,end).\n"
        "#heuristic next(A,B) : tour(A,B). [2,true]\n#defined beyond/2.\n#defined tour/2.\n"
    )
    return "\n".join(facts) + "\n" + rules


def _wait(handle: clingo.SolveHandle, deadline: float) -> bool:
    """Whether the solve finished before `deadline` (perf_counter seconds, `inf` = never)."""
    while True:
        left = deadline - time.perf_counter()
        if not left > 0:
            return bool(handle.wait(0))
        if handle.wait(min(left, MAX_WAIT_S)):
            return True
