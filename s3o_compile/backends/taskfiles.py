"""A compiled partition folder as backends see it, and the plan arithmetic they share.

Backends read the emitted files, never the compiler's internals: `task.json` gives the
costs, `names.json` the symbol map. A `Task` handed in directly is emitted to a
temporary folder first, so every backend always runs on exactly the files a user would.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from s3o_compile.emit import emit_task
from s3o_compile.emit.manifest import verify_partition
from s3o_compile.emit.names import NameMap
from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.record import Record
from s3o_compile.task import Step, Task, plan_cost

REQUIRED = ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp", "names.json", "task.json")


class TaskFiles(Record):
    dir: Path
    task: Task
    names: NameMap

    def path(self, name: str) -> Path:
        return self.dir / name


TaskLike = Path | str | Task | TaskFiles  # a folder, a task to emit, or a folder already loaded


def load_task_dir(folder: Path, also: Sequence[str] = ()) -> TaskFiles:
    """The partition folder `folder`, checked before any solver sees it.

    A folder inside a compiled scene folder (its manifest lists it) must match the
    manifest's sizes and hashes file by file (the six planner files and the caller's
    `also`); a hand-written folder without a manifest is checked for complete planner files
    instead (non-empty, balanced PDDL with its required sections). Either way `task.json` and `names.json` are validated field by field and must
    agree. Every problem is an InputError naming the file (exit 2).
    """
    shown = Path(folder)
    folder = shown.resolve()  # solvers may run in another working directory
    if not folder.is_dir():
        raise InputError(f"{shown}: no such folder")
    for name in REQUIRED:
        if (folder / name).is_dir():
            raise InputError(f"{shown / name}: is a folder, expected a file")
    missing = [n for n in REQUIRED if not (folder / n).is_file()]
    if missing:
        raise InputError(
            f"{shown / missing[0]}: missing; not a compiled partition folder (missing {', '.join(missing)})"
        )
    if not verify_partition(folder, REQUIRED + tuple(also)):
        check_planner_files(folder)
    task = read_task(folder / "task.json")
    names = read_names(folder / "names.json")
    if set(dict(names.locations)) != set(task.locations) or set(dict(names.items)) != set(task.goal):
        raise InputError(f"{folder / 'names.json'}: its locations and items differ from task.json's")
    return TaskFiles(folder, task, names)


def read_names(path: Path) -> NameMap:
    """`names.json` as a NameMap; InputError naming the file (empty, `[]`, malformed)."""
    try:
        return NameMap.from_json(read_json_file(path))
    except ValueError as exc:
        raise InputError(f"{path}: {exc}") from None


def read_task(path: Path) -> Task:
    """`task.json` as a Task, every field checked (whole non-negative costs, a square
    travel matrix over the locations, placements at known locations)."""
    d = read_json_file(path)
    if not isinstance(d, dict):
        raise InputError(f"{path}: expected an object, got {type(d).__name__}")

    def bad(field: str, why: str) -> InputError:
        return InputError(f"{path}: {field}: {why}")

    def whole(v: Any) -> bool:
        return isinstance(v, int) and not isinstance(v, bool) and 0 <= v < 2**53

    for key in ("domain_name", "scene_name", "scene_sha256"):
        if not isinstance(d.get(key), str):
            raise bad(key, "expected a string")
    locs = d.get("locations")
    if (
        not isinstance(locs, list)
        or not locs
        or not all(isinstance(l, str) and l for l in locs)
        or len(set(locs)) != len(locs)
    ):
        raise bad("locations", "expected a non-empty list of distinct ids")
    n = len(locs)
    travel = d.get("travel")
    if not isinstance(travel, list) or len(travel) != n:
        raise bad("travel", f"expected {n} rows (one per location)")
    for i, row in enumerate(travel):
        if not isinstance(row, list) or len(row) != n:
            raise bad(f"travel[{i}]", f"expected {n} costs")
        for j, c in enumerate(row):
            if not whole(c):
                raise bad(f"travel[{i}][{j}]", f"expected a whole number >= 0, got {c!r}")
    if not whole(d.get("pickup_cost")):
        raise bad("pickup_cost", f"expected a whole number >= 0, got {d.get('pickup_cost')!r}")
    if not whole(d.get("rank")) or d["rank"] < 1:
        raise bad("rank", f"expected a whole number >= 1, got {d.get('rank')!r}")
    placement = d.get("placement")
    if not isinstance(placement, list):
        raise bad("placement", "expected a list of [object, location] pairs")
    for i, pair in enumerate(placement):
        if (
            not (isinstance(pair, list) and len(pair) == 2 and all(isinstance(x, str) for x in pair))
            or pair[1] not in locs
        ):
            raise bad(f"placement[{i}]", f"expected [object id, one of the locations], got {pair!r}")
    if len({p[0] for p in placement}) != len(placement):
        raise bad("placement", "an object is placed twice")
    reps = d.get("representatives")
    if (
        not isinstance(reps, list)
        or len(reps) != n
        or not all(
            isinstance(r, list)
            and len(r) == 2
            and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in r)
            for r in reps
        )
    ):
        raise bad("representatives", f"expected {n} [x, y] pairs of numbers")
    if not isinstance(d.get("params", {}), dict):
        raise bad("params", "expected an object")
    if "tidy" in d:
        _check_tidy(d["tidy"], locs, {p[0] for p in placement}, bad)
    try:
        return Task.from_json(d)
    except (ValueError, KeyError, TypeError) as exc:
        raise InputError(f"{path}: {exc}") from None


def _check_tidy(t: Any, locs: list[str], objects: set[str], bad: Callable[[str, str], InputError]) -> None:
    """task.json's `tidy` block: place targets at known locations for placed goal objects, a
    whole capacity >= 1 or null, a known drop-off location or null, and (only when some place
    target is occupied) `after`: [placed object, another goal object] pairs."""
    if not isinstance(t, dict) or set(t) - {"after"} != {"places", "capacity", "drop_off"}:
        raise bad("tidy", "expected an object with places, capacity and drop_off (and after)")
    places = t["places"]
    if not isinstance(places, list):
        raise bad("tidy.places", "expected a list of [object, location] pairs")
    for i, pair in enumerate(places):
        if not (isinstance(pair, list) and len(pair) == 2 and pair[0] in objects and pair[1] in locs):
            raise bad(f"tidy.places[{i}]", f"expected [goal object, one of the locations], got {pair!r}")
    cap = t["capacity"]
    if cap is not None and not (isinstance(cap, int) and not isinstance(cap, bool) and 1 <= cap < 2**31):
        raise bad("tidy.capacity", f"expected a whole number >= 1 or null, got {cap!r}")
    if t["drop_off"] is not None and t["drop_off"] not in locs:
        raise bad("tidy.drop_off", f"expected one of the locations or null, got {t['drop_off']!r}")
    placed = {p[0] for p in places}
    after = t.get("after", [])
    if not isinstance(after, list) or "after" in t and not after:
        raise bad("tidy.after", "expected a non-empty list of [placed object, goal object] pairs")
    for i, pair in enumerate(after):
        if not (isinstance(pair, list) and len(pair) == 2 and pair[0] in placed and pair[1] in objects):
            raise bad(f"tidy.after[{i}]", f"expected [placed object, another goal object], got {pair!r}")
        if pair[0] == pair[1]:
            raise bad(f"tidy.after[{i}]", f"an object cannot wait for itself, got {pair!r}")


_PDDL = {"domain.pddl": ("domain", (":predicates", ":action")), "problem.pddl": ("problem", (":init", ":goal"))}


def check_planner_files(folder: Path) -> None:
    """For a hand-written partition folder: every planner file non-empty, each PDDL file one
    balanced `(define (domain|problem ...) ...)` form with its required sections, so that a
    truncated file is reported as bad input naming it, not as a solver failure."""
    for name in ("domain.lp", "problem.lp", "domain.pddl", "problem.pddl"):
        path = folder / name
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError(f"{path}: cannot read ({exc})") from None
        if not text.strip():
            raise InputError(f"{path}: empty file")
        if name in _PDDL:
            check_pddl_text(text, str(path), *_PDDL[name])


def check_pddl_text(text: str, shown: str, kind: str, sections: Sequence[str]) -> None:
    """InputError unless `text` is one balanced `(define ({kind} ...) ...)` form with `sections`."""
    code = re.sub(r";[^\n]*", "", text).lower()
    depth, forms = 0, 0
    for line_no, line in enumerate(code.split("\n"), 1):
        for ch in line:
            if ch == "(":
                if depth == 0:
                    forms += 1
                depth += 1
            elif ch == ")":
                depth -= 1
                if depth < 0:
                    raise InputError(f"{shown}: unbalanced ')' at line {line_no}")
    if depth:
        raise InputError(f"{shown}: truncated: {depth} unclosed '(' at the end of the file")
    if forms == 0:
        raise InputError(f"{shown}: truncated or not PDDL: no (define ({kind} ...) ...) form, only comments")
    if forms != 1 or not re.match(rf"\s*\(\s*define\s*\(\s*{kind}\s", code):
        raise InputError(f"{shown}: expected a single (define ({kind} ...) ...) form")
    for section in sections:
        if not re.search(rf"\(\s*{re.escape(section)}[\s()]", code):
            raise InputError(f"{shown}: no ({section} ...) section")


TASK_DIR_PREFIX = "s3o-task-"  # then the owning pid: a folder whose process is gone is removed
_swept: set[str] = set()  # the temporary folders this process has swept already


def clean_stale_task_dirs() -> None:
    """Remove the `s3o-task-<pid>-*` folders in the temporary folder whose process is gone (a
    SIGKILLed solve leaves its folder; SIGTERM and SIGINT remove it on the way out). Once per
    process and temporary folder."""
    import shutil
    import tempfile

    root = tempfile.gettempdir()
    if root in _swept:
        return
    _swept.add(root)
    try:
        entries = list(os.scandir(root))
    except OSError:
        return
    for entry in entries:
        head = entry.name[len(TASK_DIR_PREFIX) :].split("-", 1)[0]
        if not entry.name.startswith(TASK_DIR_PREFIX) or not head.isdigit() or int(head) == os.getpid():
            continue
        try:
            os.kill(int(head), 0)
            continue  # alive (or another user's process)
        except ProcessLookupError:
            pass
        except (PermissionError, OverflowError):
            continue
        if entry.is_dir(follow_symlinks=False):
            shutil.rmtree(entry.path, ignore_errors=True)


@contextlib.contextmanager
def task_files(task: TaskLike) -> Iterator[TaskFiles]:
    """The compiled files of `task` (a folder, or a Task emitted to a temp folder); a
    `TaskFiles` is already loaded and checked (`s3o solve` checks every folder before solving
    any), so it is used as it is instead of being read and hashed a second time."""
    if isinstance(task, TaskFiles):
        yield task
    elif isinstance(task, Task):
        import tempfile  # only here: `s3o solve` of a folder needs no temporary folder for it

        clean_stale_task_dirs()
        with tempfile.TemporaryDirectory(prefix=f"{TASK_DIR_PREFIX}{os.getpid()}-") as tmp:
            emit_task(task, Path(tmp))
            yield load_task_dir(Path(tmp))
    else:
        yield load_task_dir(Path(task))


def steps_for_order(
    tf: TaskFiles, order: Sequence[str], pickup_key: Callable[[str], Any] | None = None, direct: bool = False
) -> tuple[Step, ...]:
    """The canonical plan visiting `order` (scene location ids): objects at the start first,
    each leg along the cheapest walk, pickups at a location in symbol order (as the ASP does)
    unless `pickup_key` orders them. `direct`: one goto per leg instead (no closure, no numpy);
    it is the cheapest walk exactly when its plan_cost equals the closure cost of the order."""
    task, key = tf.task, pickup_key or tf.names.item
    index = {l: i for i, l in enumerate(task.locations)}
    if not direct:
        from s3o_compile import travel  # numpy: imported only when a leg may need routing

        _, nxt = travel.closure(task.travel)
    at: dict[str, list[str]] = {}
    for o, l in task.placement:
        at.setdefault(l, []).append(o)
    steps: list[Step] = []
    here = task.start
    for loc in [task.start] + [l for l in order if l != task.start]:
        if direct:
            hops = [index[here]] if here == loc else [index[here], index[loc]]
        else:
            hops = travel.path(nxt, index[here], index[loc])
        steps += [Step("goto", (task.locations[a], task.locations[b])) for a, b in zip(hops, hops[1:])]
        steps += [Step("pickup", (o, loc)) for o in sorted(at.get(loc, []), key=key)]
        here = loc
    return tuple(steps)


replay = plan_cost  # the one plan-cost function is s3o_compile.task.plan_cost (this name is kept for callers)
