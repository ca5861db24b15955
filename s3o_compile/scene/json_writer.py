"""The project's one JSON writer (`dump_json`): every file it writes is byte-stable.

Kept apart from the scene model because every stage writes through it, not only scenes.
"""

from __future__ import annotations

import json
from typing import Any


def dump_json(document: Any) -> str:
    """The project's one JSON writer: sorted keys, deterministic, newline-terminated; lists
    of plain values stay on one line so that coordinates read as `[x, y]`."""
    return _dump(document, "") + "\n"


def _dump(value: Any, indent: str) -> str:
    inner = indent + "  "
    if isinstance(value, dict):
        if not value:
            return "{}"
        body = ",\n".join(f"{inner}{json.dumps(str(k))}: {_dump(value[k], inner)}" for k in sorted(value))
        return "{\n" + body + "\n" + indent + "}"
    if isinstance(value, (list, tuple)):
        if all(not isinstance(v, (dict, list, tuple)) for v in value):
            return "[" + ", ".join(json.dumps(v, allow_nan=False) for v in value) + "]"
        return "[\n" + ",\n".join(inner + _dump(v, inner) for v in value) + "\n" + indent + "]"
    return json.dumps(value, allow_nan=False)
