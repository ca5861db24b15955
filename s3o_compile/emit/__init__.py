"""Planner-file emitters: PDDL and ASP for one symbolic task, with the shared name map.

`emit_task` is the compiler's single entry point; every file is deterministic text.
"""
from __future__ import annotations

from pathlib import Path

from s3o_compile.emit.asp import domain_lp, problem_lp
from s3o_compile.emit.names import NameMap
from s3o_compile.emit.pddl import domain_pddl, problem_pddl
from s3o_compile.scene import dump_json
from s3o_compile.task import SymbolicTask

__all__ = ["emit_task", "NameMap", "domain_pddl", "problem_pddl", "domain_lp", "problem_lp", "FILES"]

FILES = ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp", "names.json", "task.json")


def emit_task(task: SymbolicTask, out_dir: Path) -> list[Path]:
    """Write the six planner files of `task` into the existing folder `out_dir`."""
    out_dir = Path(out_dir)
    names = NameMap.for_task(task)
    texts = {
        "domain.pddl": domain_pddl(task, names), "problem.pddl": problem_pddl(task, names),
        "domain.lp": domain_lp(task), "problem.lp": problem_lp(task, names),
        "names.json": dump_json(names.to_json()), "task.json": dump_json(task.to_json()),
    }
    paths = []
    for name in FILES:
        path = out_dir / name
        path.write_text(texts[name], encoding="utf-8")
        paths.append(path)
    return paths
