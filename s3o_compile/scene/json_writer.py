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


def _line(value: list[Any] | tuple[Any, ...]) -> str | None:
    """The one-line text of a list of plain values (None when an item is a dict or a list)."""
    kinds = set(map(type, value))
    if len(kinds) == 1:  # fast paths (a travel row, a coordinate pair): the same text as `_leaf`
        kind = next(iter(kinds))
        if kind in _SAME:
            return "[" + ", ".join(map(_SAME[kind], value)) + "]"
        if kind is float and all(map(math.isfinite, value)):
            return "[" + ", ".join(map(float.__repr__, value)) + "]"
    if all(not isinstance(v, (dict, list, tuple)) for v in value):
        return "[" + ", ".join(map(_leaf, value)) + "]"
    return None


def _dump(value: Any, indent: str) -> str:
    inner = indent + "  "
    if isinstance(value, dict):
        if not value:
            return "{}"
        body = ",\n".join(f"{inner}{_ESCAPE(str(k))}: {_dump(value[k], inner)}" for k in sorted(value))
        return "{\n" + body + "\n" + indent + "}"
    if isinstance(value, (list, tuple)):
        line = _line(value)
        if line is not None:
            return line
        items = []
        for v in value:  # a list of coordinate pairs (a polygon ring): each pair straight to `_line`
            text = _line(v) if type(v) is list or type(v) is tuple else None
            items.append(inner + (text if text is not None else _dump(v, inner)))
        return "[\n" + ",\n".join(items) + "\n" + indent + "]"
    return _leaf(value)
