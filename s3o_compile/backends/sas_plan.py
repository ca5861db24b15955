"""Fast Downward's `sas_plan` format: one `(action args)` a line, `; cost = N (general cost)`.

Plans on disk use the PDDL symbols (so any PDDL tool can read them); in memory they use the
scene's ids, mapped through the partition's `names.json`.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence

from s3o_compile.emit.names import NameMap
from s3o_compile.task import ACTIONS, Step


def write_sas_plan(
    steps: Sequence[Step],
    cost: int | None,
    names: NameMap,
    bin_levels: bool = False,
    after: Mapping[str, str] | None = None,
) -> str:
    """The plan in PDDL symbols. `bin_levels`: the task's bin has a capacity, so pickup and
    unload carry the fill-level objects of `emit.pddl` (`lvlK`), tracked here. `after` (the
    task's `after` pairs, when it has any): place carries the object its target waits for
    (itself when none)."""
    lines, fill = [], 0
    for s in steps:
        if s.action == "goto":
            args = [names.loc(s.args[0]), names.loc(s.args[1])]
        elif s.action == "unload":
            args = [names.loc(s.args[0]), f"lvl{fill}", "lvl0"]
            fill = 0
        else:
            args = [names.item(s.args[0]), names.loc(s.args[1])]
            if s.action == "pickup" and bin_levels:
                args += [f"lvl{fill}", f"lvl{fill + 1}"]
                fill += 1
            elif s.action == "place" and after:
                args.append(names.item(after.get(s.args[0], s.args[0])))
        lines.append(f"({s.action} {' '.join(args)})")
    lines.append(f"; cost = {cost if cost is not None else '?'} (general cost)")
    return "\n".join(lines) + "\n"


LEVEL = re.compile(r"lvl\d+")


def read_sas_plan(text: str, names: NameMap) -> list[Step]:
    """Steps in scene ids (bin-level arguments and place's waited-for object dropped); ValueError on a line that is not an
    action of this task."""
    steps = []
    for k, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith(";"):
            continue
        if not (line.startswith("(") and line.endswith(")")):
            raise ValueError(f"sas_plan line {k}: not an action: {line!r}")
        words = line[1:-1].lower().split()
        if not words or words[0] not in ACTIONS:
            raise ValueError(f"sas_plan line {k}: unknown action {line!r}")
        args = [w for w in words[1:] if not LEVEL.fullmatch(w)]
        if words[0] == "place" and len(args) == 3:
            args = args[:2]  # the object its target waited for (`emit.pddl`, task.after)
        try:
            steps.append(Step(words[0], tuple(names.scene_id(w) for w in args)))
        except KeyError as exc:
            raise ValueError(f"sas_plan line {k}: unknown symbol {exc}") from exc
        except ValueError as exc:
            raise ValueError(f"sas_plan line {k}: {exc}") from None
    return steps
