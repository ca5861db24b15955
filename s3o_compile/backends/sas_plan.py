"""Fast Downward's `sas_plan` format: one `(action args)` a line, `; cost = N (general cost)`.

Plans on disk use the PDDL symbols (so any PDDL tool can read them); in memory they use the
scene's ids, mapped through the partition's `names.json`.
"""
from __future__ import annotations

from collections.abc import Sequence

from s3o_compile.emit.names import NameMap
from s3o_compile.task import Step


def write_sas_plan(steps: Sequence[Step], cost: int | None, names: NameMap) -> str:
    lines = []
    for s in steps:
        args = [names.loc(s.args[0]), names.loc(s.args[1])] if s.action == "goto" else [names.item(s.args[0]), names.loc(s.args[1])]
        lines.append(f"({s.action} {' '.join(args)})")
    lines.append(f"; cost = {cost if cost is not None else '?'} (general cost)")
    return "\n".join(lines) + "\n"


def read_sas_plan(text: str, names: NameMap) -> list[Step]:
    """Steps in scene ids; ValueError on a line that is not an action of this task."""
    steps = []
    for k, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith(";"):
            continue
        if not (line.startswith("(") and line.endswith(")")):
            raise ValueError(f"sas_plan line {k}: not an action: {line!r}")
        words = line[1:-1].lower().split()
        if not words or words[0] not in ("goto", "pickup") or len(words) != 3:
            raise ValueError(f"sas_plan line {k}: unknown action {line!r}")
        try:
            steps.append(Step(words[0], tuple(names.scene_id(w) for w in words[1:])))
        except KeyError as exc:
            raise ValueError(f"sas_plan line {k}: unknown symbol {exc}") from exc
    return steps
