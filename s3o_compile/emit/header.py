"""The header comment every emitted planner file starts with (scene hash, rank, parameters)."""

from __future__ import annotations

import json
from typing import Any


def header_lines(task: Any, what: str, extra: tuple[str, ...] = ()) -> list[str]:
    """Comment lines (without the comment marker) identifying the file's origin."""
    params = ", ".join(f"{k}={json.dumps(v, sort_keys=True)}" for k, v in sorted(task.params))
    lines = [
        f"{what} written by s3o (s3o_compile.emit)",
        f"scene: {task.scene_name}  sha256: {task.scene_sha256}",
        f"partition rank: {task.rank}  locations: {len(task.locations)}  goal objects: {len(task.goal)}",
        f"costs: integer tenths of a second; pickup cost {task.pickup_cost}",
    ]
    if params:
        lines.append(f"parameters: {params}")
    return lines + list(extra)


def comment(lines: list[str], marker: str) -> str:
    return "".join(f"{marker} {line}".rstrip() + "\n" for line in lines)
