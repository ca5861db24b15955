"""A compiled partition folder as backends see it, and the plan arithmetic they share.

Backends read the emitted files, never the compiler's internals: `task.json` gives the
costs, `names.json` the symbol map. A `SymbolicTask` handed in directly is emitted to a
temporary folder first, so every backend always runs on exactly the files a user would.
"""
from __future__ import annotations

import contextlib
import json
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Sequence, Union

from s3o_compile.emit import emit_task, metric
from s3o_compile.emit.names import NameMap
from s3o_compile.errors import InputError
from s3o_compile.task import SymbolicTask

TaskLike = Union[Path, str, SymbolicTask]
REQUIRED = ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp", "names.json", "task.json")


@dataclass(frozen=True)
class TaskFiles:
    dir: Path
    task: SymbolicTask
    names: NameMap

    def path(self, name: str) -> Path:
        return self.dir / name


def load_task_dir(folder: Path) -> TaskFiles:
    folder = Path(folder).resolve()  # solvers may run in another working directory
    missing = [n for n in REQUIRED if not (folder / n).is_file()]
    if missing:
        raise InputError(f"{folder}: not a compiled partition folder (missing {', '.join(missing)})")
    try:
        task = SymbolicTask.from_json(json.loads((folder / "task.json").read_text()))
        names = NameMap.from_json(json.loads((folder / "names.json").read_text()))
    except (ValueError, KeyError, TypeError) as exc:
        raise InputError(f"{folder}: unreadable task.json/names.json ({exc})") from exc
    return TaskFiles(folder, task, names)


@contextlib.contextmanager
def task_files(task: TaskLike) -> Iterator[TaskFiles]:
    """The compiled files of `task` (a folder, or a SymbolicTask emitted to a temp folder)."""
    if isinstance(task, SymbolicTask):
        with tempfile.TemporaryDirectory(prefix="s3o-task-") as tmp:
            emit_task(task, Path(tmp))
            yield load_task_dir(Path(tmp))
    else:
        yield load_task_dir(Path(task))


def steps_for_order(tf: TaskFiles, order: Sequence[str]) -> tuple[tuple[str, ...], ...]:
    """The canonical plan visiting `order` (scene location ids): objects at the start first,
    each leg along the cheapest walk, pickups at a location in symbol order (as the ASP does)."""
    task, names = tf.task, tf.names
    index = {l: i for i, l in enumerate(task.locations)}
    _, nxt = metric.closure(task.travel)
    at: dict[str, list[str]] = {}
    for o, l in task.placement:
        at.setdefault(l, []).append(o)
    steps: list[tuple[str, ...]] = []
    here = task.start
    for loc in [task.start] + [l for l in order if l != task.start]:
        hops = metric.path(nxt, index[here], index[loc])
        steps += [("goto", task.locations[a], task.locations[b]) for a, b in zip(hops, hops[1:])]
        steps += [("pickup", o, loc) for o in sorted(at.get(loc, []), key=names.item)]
        here = loc
    return tuple(steps)


def replay(task: SymbolicTask, steps: Sequence[Sequence[str]]) -> int:
    """Simulate `steps` on `task` and return their cost; ValueError if a step is not
    applicable or the goal is not reached (an independent check of every backend)."""
    where = dict(task.placement)
    robot, held, cost = task.start, set(), 0
    for k, s in enumerate(steps):
        if s[0] == "goto" and len(s) == 3 and s[1] == robot and s[2] in task.locations:
            cost += task.cost(s[1], s[2])
            robot = s[2]
        elif s[0] == "pickup" and len(s) == 3 and where.get(s[1]) == s[2] == robot and s[1] not in held:
            held.add(s[1])
            cost += task.pickup_cost
        else:
            raise ValueError(f"step {k + 1} {s} is not applicable")
    if held != set(where):
        raise ValueError(f"goal not reached: {sorted(set(where) - held)} not in hand")
    return cost
