"""Strict reading of JSON documents with errors that name the JSON path.

Python's `json` accepts NaN, Infinity and duplicate keys; a scene file must not, because
a typo or a bad export should fail loudly rather than plan on garbage.
"""
from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any, Callable, Mapping

from s3o_compile.errors import InputError, SceneError


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            raise ValueError(f"duplicate key {key!r}")
        result[key] = value
    return result


def parse_json_text(text: str, source: str) -> Any:
    """Parse JSON text strictly; errors name the source (a file name) and the position."""
    if not text.strip():
        raise InputError(f"{source}: empty file, expected a JSON document")
    try:
        return json.loads(text, parse_constant=_reject_constant, object_pairs_hook=_no_duplicates)
    except json.JSONDecodeError as exc:
        raise InputError(f"{source}: not valid JSON ({exc.msg} at line {exc.lineno} column {exc.colno})") from None
    except ValueError as exc:
        raise InputError(f"{source}: not valid JSON ({exc})") from None


def read_json_file(path: str | Path) -> Any:
    """Read and strictly parse a JSON file; a missing or binary file is an InputError."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a folder, expected a JSON file") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text file") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    return parse_json_text(text, str(path))


class Reader:
    """Typed access to one JSON object, tracking its path for error messages."""

    def __init__(self, value: Any, path: str) -> None:
        if not isinstance(value, Mapping):
            raise SceneError(path or "(document)", f"expected an object, got {kind(value)}")
        self.value = value
        self.path = path
        self.used: set[str] = set()

    def sub(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def has(self, key: str) -> bool:
        return key in self.value

    def get(self, key: str, convert: Callable[[Any, str], Any], default: Any = ..., ) -> Any:
        """Return value[key] converted; `default=...` means the key is required."""
        self.used.add(key)
        if key not in self.value:
            if default is ...:
                raise SceneError(self.sub(key), "required field is missing")
            return default
        return convert(self.value[key], self.sub(key))

    def object(self, key: str, default_empty: bool = False) -> "Reader":
        self.used.add(key)
        if key not in self.value:
            if default_empty:
                return Reader({}, self.sub(key))
            raise SceneError(self.sub(key), "required field is missing")
        return Reader(self.value[key], self.sub(key))

    def finish(self) -> None:
        """Reject keys that were never read: unknown keys are typos."""
        for key in sorted(set(self.value) - self.used):
            raise SceneError(self.sub(key), "unknown key")


def kind(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    return "an object"


def number(value: Any, path: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SceneError(path, f"expected a number, got {kind(value)}")
    if not math.isfinite(value):
        raise SceneError(path, "must be a finite number")
    return float(value)


def positive(value: Any, path: str) -> float:
    x = number(value, path)
    if x <= 0:
        raise SceneError(path, f"must be > 0, got {x:g}")
    return x


def non_negative(value: Any, path: str) -> float:
    x = number(value, path)
    if x < 0:
        raise SceneError(path, f"must be >= 0, got {x:g}")
    return x


def positive_int(value: Any, path: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or float(value) != int(value):
        raise SceneError(path, f"expected a whole number, got {kind(value) if not isinstance(value, (int, float)) or isinstance(value, bool) else value}")
    if int(value) < 1:
        raise SceneError(path, f"must be >= 1, got {int(value)}")
    return int(value)


def boolean(value: Any, path: str) -> bool:
    if not isinstance(value, bool):
        raise SceneError(path, f"expected true or false, got {kind(value)}")
    return value


def vector(length: int, element: Callable[[Any, str], float] = number) -> Callable[[Any, str], tuple[float, ...]]:
    def convert(value: Any, path: str) -> tuple[float, ...]:
        if not isinstance(value, list):
            raise SceneError(path, f"expected a list of {length} numbers, got {kind(value)}")
        if len(value) != length:
            raise SceneError(path, f"expected {length} numbers, got {len(value)}")
        return tuple(element(v, f"{path}[{i}]") for i, v in enumerate(value))

    return convert


def matching(pattern: str, what: str) -> Callable[[Any, str], str]:
    regex = re.compile(pattern)

    def convert(value: Any, path: str) -> str:
        if not isinstance(value, str):
            raise SceneError(path, f"expected a string, got {kind(value)}")
        if not regex.fullmatch(value):
            raise SceneError(path, f"{value!r} is not a valid {what} (must match {pattern})")
        return value

    return convert


def items(reader: Reader, key: str, required: bool) -> list[tuple[Any, str]]:
    """The elements of the list value[key] with their paths."""
    reader.used.add(key)
    path = reader.sub(key)
    if key not in reader.value:
        if required:
            raise SceneError(path, "required field is missing")
        return []
    value = reader.value[key]
    if not isinstance(value, list):
        raise SceneError(path, f"expected a list, got {kind(value)}")
    return [(v, f"{path}[{i}]") for i, v in enumerate(value)]
