"""The project's one JSON writer (`dump_json`): every file it writes is byte-stable.

Kept apart from the scene model because every stage writes through it, not only scenes.
"""

from __future__ import annotations

import json
import math
from typing import Any


def dump_json(document: Any) -> str:
    """The project's one JSON writer: sorted keys, deterministic, newline-terminated; lists
    of plain values stay on one line so that coordinates read as `[x, y]`."""
    return _dump(document, "") + "\n"


_ESCAPE = json.encoder.encode_basestring_ascii  # what json.dumps applies to a str
_CONSTANTS = {True: "true", False: "false", None: "null"}


def _leaf(value: Any) -> str:
    """json.dumps(value, allow_nan=False) with fast paths for the exact built-in types
    (files of 10^5 numbers spent most of their time in json.dumps' per-call set-up)."""
    kind = type(value)
    if kind is str:
        return _ESCAPE(value)
    if kind is int:
        return int.__repr__(value)
    if kind is float and math.isfinite(value):
        return float.__repr__(value)
    if kind is bool or value is None:
        return _CONSTANTS[value]
    return json.dumps(value, allow_nan=False)


# a list whose items all have one of these exact types is one line, each item as `_leaf` writes it
_SAME: dict[type, Any] = {int: int.__repr__, str: _ESCAPE}


def _dump(value: Any, indent: str) -> str:
    inner = indent + "  "
    if isinstance(value, dict):
        if not value:
            return "{}"
        body = ",\n".join(f"{inner}{_ESCAPE(str(k))}: {_dump(value[k], inner)}" for k in sorted(value))
        return "{\n" + body + "\n" + indent + "}"
    if isinstance(value, (list, tuple)):
        kinds = set(map(type, value))
        if len(kinds) == 1:  # fast paths (a travel row, a coordinate pair): the same text as `_leaf`
            kind = next(iter(kinds))
            if kind in _SAME:
                return "[" + ", ".join(map(_SAME[kind], value)) + "]"
            if kind is float and all(map(math.isfinite, value)):
                return "[" + ", ".join(map(float.__repr__, value)) + "]"
        if all(not isinstance(v, (dict, list, tuple)) for v in value):
            return "[" + ", ".join(map(_leaf, value)) + "]"
        return "[\n" + ",\n".join(inner + _dump(v, inner) for v in value) + "\n" + indent + "]"
    return _leaf(value)
