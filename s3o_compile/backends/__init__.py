"""Symbolic backends behind one interface: clingo, Fast Downward, any unified-planning engine,
and `exhaustive` (every visit order, for small tasks).

A backend solves a compiled partition folder (`domain.pddl`, `problem.pddl`, `domain.lp`,
`problem.lp`, `names.json`, `task.json`) or a `Task` (emitted to a temporary folder
first) and returns `SymbolicPlan`s whose steps use the scene's own ids. Backends are found by
name (`clingo`, `fd`, `fd:<alias>`, `up:<engine>`, `exhaustive`, `milp`: collect-only tasks as
an exact MILP) and imported lazily, so that
a missing solver package only matters when it is asked for, and `fd` and `clingo` never import
unified-planning. Every plan's cost is `s3o_compile.task.plan_cost` of its steps.
"""

from __future__ import annotations

import enum
import importlib
from typing import Any, Protocol, runtime_checkable

from s3o_compile.backends.taskfiles import TaskFiles, TaskLike, task_files
from s3o_compile.errors import ExitCode, InputError, SolverError
from s3o_compile.record import Record, field
from s3o_compile.task import Step

__all__ = [
    "SymbolicBackend",
    "SymbolicPlan",
    "Step",
    "PlanStatus",
    "BackendUnavailable",
    "UnknownBackend",
    "get_backend",
    "backend_names",
    "check_timeout",
    "TaskFiles",
    "TaskLike",
    "task_files",
    "SOLVED_OPTIMAL",
    "SOLVED",
    "UNSOLVABLE",
    "NO_PLAN_WITHIN_BOUND",
    "TIMEOUT",
    "ERROR",
]


class PlanStatus(enum.StrEnum):
    """What a solve call established. The values are the strings of the JSON files and of
    `s3o solve`'s output; only `unsolvable` claims a proof that no plan exists."""

    SOLVED_OPTIMAL = "solved-optimal"  # a plan, proven optimal (or of the proven-optimal cost level)
    SOLVED = "solved"  # a plan, optimality not proven
    UNSOLVABLE = "unsolvable"  # proven: no plan exists
    NO_PLAN_WITHIN_BOUND = "no-plan-within-bound"  # proven: no plan within the cost bound
    INCOMPLETE = "unsolved-incomplete"  # an incomplete search gave up: nothing is proven
    TIMEOUT = "timeout"  # out of time (a plan, if any, is the best found so far)
    OUT_OF_MEMORY = "out-of-memory"
    ERROR = "error"  # the solver failed, or its plan did not replay

    @property
    def ok(self) -> bool:
        return self in (PlanStatus.SOLVED_OPTIMAL, PlanStatus.SOLVED)

    @property
    def exit_code(self) -> ExitCode:
        """The command's exit code for this outcome (`s3o_compile.errors.ExitCode`)."""
        if self.ok:
            return ExitCode.OK
        return ExitCode.NO_PLAN if self is PlanStatus.UNSOLVABLE else ExitCode.SOLVER_FAILURE


# Short names of the members, for callers that compare statuses.
SOLVED_OPTIMAL, SOLVED, UNSOLVABLE = PlanStatus.SOLVED_OPTIMAL, PlanStatus.SOLVED, PlanStatus.UNSOLVABLE
NO_PLAN_WITHIN_BOUND, TIMEOUT, ERROR = PlanStatus.NO_PLAN_WITHIN_BOUND, PlanStatus.TIMEOUT, PlanStatus.ERROR


class SymbolicPlan(Record):
    """One task-level plan (or the reason there is none). `cost` is the plan's PDDL cost
    (integer tenths of a second); a `timeout` plan may carry the best plan found so far."""

    status: PlanStatus
    steps: tuple[Step, ...] = ()
    cost: int | None = None
    wall_time_s: float = 0.0
    backend: str = ""
    stats: dict[str, Any] = field(default_factory=dict)
    log: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", PlanStatus(self.status))  # ValueError on an unknown status
        object.__setattr__(self, "steps", tuple(self.steps))
        if not all(isinstance(s, Step) for s in self.steps):
            raise TypeError("SymbolicPlan.steps must be Step objects")

    @property
    def ok(self) -> bool:
        return self.status.ok

    @property
    def visit_order(self) -> tuple[str, ...]:
        """Locations in the order of their first manipulation (what determines a collect-only
        plan; a tidy plan may come back to a location, which this lists once)."""
        seen: list[str] = []
        for s in self.steps:
            if s.action != "goto" and s.args[-1] not in seen:
                seen.append(s.args[-1])
        return tuple(seen)

    def to_json(self) -> dict[str, Any]:
        return {
            "format": "s3o-symbolic-plan/1",
            "status": self.status.value,
            "backend": self.backend,
            "steps": [s.to_json() for s in self.steps],
            "cost": self.cost,
            "wall_time_s": round(self.wall_time_s, 4),
            "stats": self.stats,
            "log": self.log,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> SymbolicPlan:
        return cls(
            status=PlanStatus(d["status"]),
            steps=tuple(Step.from_json(s) for s in d["steps"]),
            cost=d.get("cost"),
            wall_time_s=float(d.get("wall_time_s", 0.0)),
            backend=d.get("backend", ""),
            stats=dict(d.get("stats", {})),
            log=d.get("log", ""),
        )


def check_timeout(timeout_s: float) -> float:
    """A positive number of seconds (`inf` = no limit); InputError naming `--timeout` for
    zero, negative, NaN or non-numbers. Backends wait in bounded chunks, so any positive value
    is safe however large."""
    if isinstance(timeout_s, bool) or not isinstance(timeout_s, (int, float)) or not timeout_s > 0:
        raise InputError(f"--timeout: must be a positive number of seconds, got {timeout_s!r}")
    return float(timeout_s)


@runtime_checkable
class SymbolicBackend(Protocol):
    """What every backend offers; `task` is a partition folder or a `Task`."""

    name: str

    def available(self) -> bool: ...

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan: ...

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]: ...


class BackendUnavailable(SolverError):
    """The named backend is unknown, or its solver package is not installed."""


class UnknownBackend(InputError):
    """The backend name is not one of `backend_names()` (bad input, exit code 2)."""


_INSTALL = {
    "clingo": "pip install clingo",
    "fd": "pip install up-fast-downward",
    "exhaustive": "",
    "milp": "pip install scipy",
    "up": "pip install unified-planning and the engine's package (e.g. up-symk, up-enhsp)",
}


def backend_names() -> tuple[str, ...]:
    return ("clingo", "fd", "fd:<alias>", "up:<engine>", "exhaustive", "milp")


def get_backend(name: str) -> SymbolicBackend:
    """The backend called `name`; raises BackendUnavailable naming what to install."""
    kind, _, arg = name.partition(":")
    modules = {
        "clingo": "clingo_backend",
        "fd": "fd_backend",
        "up": "up_backend",
        "exhaustive": "exhaustive",
        "milp": "milp_backend",
    }
    if kind not in modules or (kind == "up" and not arg) or (kind in ("exhaustive", "milp") and arg):
        raise UnknownBackend(f"--backend: unknown backend {name!r} (choose from {', '.join(backend_names())})")
    try:
        module = importlib.import_module(f"{__name__}.{modules[kind]}")
        backend = module.make(kind, arg)
    except ImportError as exc:
        raise BackendUnavailable(f"backend {name!r} is not installed ({exc}); install it: {_INSTALL[kind]}") from exc
    if not backend.available():
        raise BackendUnavailable(f"backend {name!r} is not available; install it: {_INSTALL[kind]}")
    return backend
