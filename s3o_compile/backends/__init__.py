"""Symbolic backends behind one interface: clingo, Fast Downward, any unified-planning engine.

A backend solves a compiled partition folder (`domain.pddl`, `problem.pddl`, `domain.lp`,
`problem.lp`, `names.json`, `task.json`) or a `SymbolicTask` (emitted to a temporary folder
first) and returns `SymbolicPlan`s whose steps use the scene's own ids. Backends are found by
name (`clingo`, `fd`, `fd:<alias>`, `up:<engine>`) and imported lazily, so that a missing
solver package only matters when it is asked for.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from s3o_compile.errors import InputError, SolverError
from s3o_compile.backends.taskfiles import TaskFiles, TaskLike, task_files

__all__ = [
    "SymbolicBackend", "SymbolicPlan", "Step", "STATUSES", "SOLVED_OPTIMAL", "SOLVED", "UNSOLVABLE",
    "NO_PLAN_WITHIN_BOUND", "TIMEOUT", "ERROR", "BackendUnavailable", "UnknownBackend", "get_backend", "backend_names",
    "TaskFiles", "TaskLike", "task_files",
]

SOLVED_OPTIMAL, SOLVED, UNSOLVABLE = "solved-optimal", "solved", "unsolvable"
NO_PLAN_WITHIN_BOUND, TIMEOUT, ERROR = "no-plan-within-bound", "timeout", "error"
STATUSES = (SOLVED_OPTIMAL, SOLVED, UNSOLVABLE, NO_PLAN_WITHIN_BOUND, TIMEOUT, ERROR)

Step = tuple[str, ...]  # ("goto", from, to) or ("pickup", object, location), scene ids


@dataclass(frozen=True)
class SymbolicPlan:
    """One task-level plan (or the reason there is none). `cost` is the plan's PDDL cost
    (integer tenths of a second); a `timeout` plan may carry the best plan found so far."""

    status: str
    steps: tuple[Step, ...] = ()
    cost: int | None = None
    wall_time_s: float = 0.0
    backend: str = ""
    stats: dict[str, Any] = field(default_factory=dict)
    log: str = ""

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"unknown plan status {self.status!r}")

    @property
    def ok(self) -> bool:
        return self.status in (SOLVED_OPTIMAL, SOLVED)

    @property
    def visit_order(self) -> tuple[str, ...]:
        """Locations in the order of their first pickup (what determines a plan here)."""
        seen: list[str] = []
        for s in self.steps:
            if s[0] == "pickup" and s[2] not in seen:
                seen.append(s[2])
        return tuple(seen)

    def to_json(self) -> dict[str, Any]:
        return {
            "format": "s3o-symbolic-plan/1", "status": self.status, "backend": self.backend,
            "steps": [{"action": s[0], "args": list(s[1:])} for s in self.steps],
            "cost": self.cost, "wall_time_s": round(self.wall_time_s, 4), "stats": self.stats, "log": self.log,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "SymbolicPlan":
        return cls(
            status=d["status"], steps=tuple((s["action"], *s["args"]) for s in d["steps"]),
            cost=d.get("cost"), wall_time_s=float(d.get("wall_time_s", 0.0)), backend=d.get("backend", ""),
            stats=dict(d.get("stats", {})), log=d.get("log", ""),
        )


@runtime_checkable
class SymbolicBackend(Protocol):
    """What every backend offers; `task` is a partition folder or a `SymbolicTask`."""

    name: str

    def available(self) -> bool: ...

    def solve(self, task: TaskLike, timeout_s: float = 60.0) -> SymbolicPlan: ...

    def plans(self, task: TaskLike, n: int, timeout_s: float = 60.0) -> list[SymbolicPlan]: ...


class BackendUnavailable(SolverError):
    """The named backend is unknown, or its solver package is not installed."""


class UnknownBackend(InputError):
    """The backend name is not one of `backend_names()` (bad input, exit code 2)."""


_INSTALL = {"clingo": "pip install clingo", "fd": "pip install up-fast-downward unified-planning",
            "up": "pip install unified-planning and the engine's package (e.g. up-symk, up-enhsp)"}


def backend_names() -> tuple[str, ...]:
    return ("clingo", "fd", "fd:<alias>", "up:<engine>")


def get_backend(name: str) -> SymbolicBackend:
    """The backend called `name`; raises BackendUnavailable naming what to install."""
    kind, _, arg = name.partition(":")
    modules = {"clingo": "clingo_backend", "fd": "up_backend", "up": "up_backend"}
    if kind not in modules or (kind == "up" and not arg):
        raise UnknownBackend(f"--backend: unknown backend {name!r} (choose from {', '.join(backend_names())})")
    try:
        module = importlib.import_module(f"{__name__}.{modules[kind]}")
        backend = module.make(kind, arg)
    except ImportError as exc:
        raise BackendUnavailable(f"backend {name!r} is not installed ({exc}); install it: {_INSTALL[kind]}") from exc
    if not backend.available():
        raise BackendUnavailable(f"backend {name!r} is not available; install it: {_INSTALL[kind]}")
    return backend
