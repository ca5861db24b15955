"""Planner-file emitters: PDDL and ASP for one symbolic task, with the shared name map.

`emit_task` is the compiler's single entry point; every file is deterministic text.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from s3o_compile.task import Task

__all__ = ["emit_task", "NameMap", "domain_pddl", "problem_pddl", "domain_lp", "problem_lp", "FILES"]

FILES = ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp", "names.json", "task.json")
# Imported on first use: the emitters pull in numpy (metric) and the scene model (shapely),
# which readers of compiled folders (`s3o solve` with Fast Downward, emit.names, emit.manifest)
# never need; this keeps `s3o solve`'s start-up to the imports it uses.
_LAZY = {"NameMap": "names", "domain_pddl": "pddl", "problem_pddl": "pddl", "domain_lp": "asp", "problem_lp": "asp"}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def emit_task(task: Task, out_dir: Path, closed: bool = False) -> list[Path]:
    """Write the six planner files of `task` into the existing folder `out_dir` (`closed`:
    the travel matrix is known to satisfy the triangle inequality, `travel.closure`)."""
    from s3o_compile.emit.asp import domain_lp, problem_lp
    from s3o_compile.emit.names import NameMap
    from s3o_compile.emit.pddl import domain_pddl, problem_pddl
    from s3o_compile.scene import dump_json

    out_dir = Path(out_dir)
    names = NameMap.for_task(task)
    texts = {
        "domain.pddl": domain_pddl(task, names),
        "problem.pddl": problem_pddl(task, names),
        "domain.lp": domain_lp(task),
        "problem.lp": problem_lp(task, names, closed),
    }
    texts |= {"names.json": dump_json(names.to_json()), "task.json": dump_json(task.to_json())}
    paths = []
    for name in FILES:
        path = out_dir / name
        path.write_text(texts[name], encoding="utf-8")
        paths.append(path)
    return paths
