"""Strict reading of JSON documents with errors that name the JSON path: the one JSON reader
of every s3o command (scene, plan, compiled files).

Python's `json` accepts NaN, Infinity and duplicate keys; a scene file must not, because
a typo or a bad export should fail loudly rather than plan on garbage. Limits, all checked
before or instead of anything that could overflow or recurse:

- size: at most MAX_BYTES (64 MiB) per document (a 5,000-table scene is about 1 MB);
- nesting: at most MAX_DEPTH (64) levels of lists/objects, counted on the text before
  `json` recurses (no RecursionError ever escapes);
- numbers: every float finite (`1e400` is infinite in Python and rejected), every integer
  within float range (|n| < 1.8e308), each error naming the JSON path of the number;
- the ranges of individual fields are given by the converters below (`bounded`, `integer`,
  `angle`), which the readers of each format use.
"""

from __future__ import annotations

import json
import math
import os
import re
import stat
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, Protocol, TypeVar, cast

from s3o_compile.errors import InputError, SceneError

MAX_BYTES = 64 * 2**20
MAX_DEPTH = 64
_FLOAT_MAX = 1.7976931348623157e308
_STRINGS = re.compile(r'"[^"\\]*(?:\\.[^"\\]*)*"')
_NON_BRACKETS = re.compile(r"[^\[\]{}]+")
_SQUARE = str.maketrans("{}", "[]")


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            raise ValueError(f"duplicate key {key!r}")
        result[key] = value
    return result


def nesting_depth(text: str, limit: int = MAX_DEPTH) -> int:
    """Deepest nesting of lists/objects in JSON text (brackets inside strings ignored), or
    `limit + 1` if deeper. Strings and non-brackets are cut by regex, then each pass deletes
    the innermost bracket pairs: C string operations only, a few ms for a 1 MB document."""
    brackets = _NON_BRACKETS.sub("", _STRINGS.sub("", text)).translate(_SQUARE)
    if "[" * (limit + 1) in brackets:  # the usual attack, found without any pass
        return limit + 1
    depth = 0
    while "[]" in brackets:
        depth += 1
        if depth > limit:
            return depth
        brackets = brackets.replace("[]", "")
    return depth


def _json_path(parts: list[str | int]) -> str:
    out = ""
    for part in parts:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else part)
    return out or "(document)"


def _bad_number(value: Any) -> str | None:
    if type(value) is float:
        return None if value - value == 0.0 else "number too large (not a finite float)"
    if type(value) is int and not -_FLOAT_MAX <= value <= _FLOAT_MAX:
        return "integer too large (beyond float range)"
    return None


def check_numbers(document: Any, source: str = "") -> None:
    """Reject non-finite floats and integers beyond float range, naming their JSON path (a
    fast pass over the values; the path is worked out only when something is wrong)."""
    stack: list[Any] = [document]
    bad = False
    while stack:
        value = stack.pop()
        kind_ = type(value)
        if kind_ is dict:
            stack.extend(value.values())
        elif kind_ is list:
            stack.extend(value)
        elif (kind_ is float or kind_ is int) and _bad_number(value):
            bad = True
            break
    if not bad:
        return
    paths: list[tuple[Any, list[str | int]]] = [(document, [])]
    while paths:
        value, where = paths.pop()
        if isinstance(value, dict):
            paths.extend((v, [*where, k]) for k, v in value.items())
        elif isinstance(value, list):
            paths.extend((v, [*where, i]) for i, v in enumerate(value))
        elif (reason := _bad_number(value)) is not None:
            raise SceneError(_json_path(where), reason)


def parse_json_text(text: str, source: str) -> Any:
    """Parse JSON text strictly; errors name the source (a file name) and the position."""
    if len(text) > MAX_BYTES:
        raise InputError(f"{source}: larger than the {MAX_BYTES // 2**20} MiB limit of a JSON document")
    if not text.strip():
        raise InputError(f"{source}: empty file, expected a JSON document")
    if nesting_depth(text) > MAX_DEPTH:
        raise InputError(f"{source}: nested deeper than {MAX_DEPTH} levels")
    try:
        document = json.loads(text, parse_constant=_reject_constant, object_pairs_hook=_no_duplicates)
    except json.JSONDecodeError as exc:
        raise InputError(f"{source}: not valid JSON ({exc.msg} at line {exc.lineno} column {exc.colno})") from None
    except ValueError as exc:
        raise InputError(f"{source}: not valid JSON ({exc})") from None
    except RecursionError:  # unreachable after the depth check; kept so that it can never escape
        raise InputError(f"{source}: nested too deeply") from None
    check_numbers(document, source)
    return document


def read_json_file(path: str | Path) -> Any:
    """Read and strictly parse a JSON file; a missing, special, oversized or binary file is
    an InputError (a FIFO is refused before it is opened: reading it would block)."""
    path = Path(path)
    try:
        st = os.stat(path)
        if stat.S_ISDIR(st.st_mode):
            raise InputError(f"{path}: is a folder, expected a JSON file")
        if not stat.S_ISREG(st.st_mode):
            raise InputError(f"{path}: not a regular file (FIFO, device or socket)")
        if st.st_size > MAX_BYTES:
            raise InputError(f"{path}: larger than the {MAX_BYTES // 2**20} MiB limit of a JSON document")
        with open(path, "rb") as handle:
            data = handle.read(MAX_BYTES + 1)
        text = data.decode("utf-8")
    except (FileNotFoundError, NotADirectoryError):
        raise InputError(f"{path}: no such file") from None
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

    def get(
        self,
        key: str,
        convert: Callable[[Any, str], Any],
        default: Any = ...,
    ) -> Any:
        """Return value[key] converted; `default=...` means the key is required."""
        self.used.add(key)
        if key not in self.value:
            if default is ...:
                raise SceneError(self.sub(key), "required field is missing")
            return default
        return convert(self.value[key], self.sub(key))

    def object(self, key: str, default_empty: bool = False) -> Reader:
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
    if type(value) is float and value - value == 0.0:  # the common case, first and fast
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SceneError(path, f"expected a number, got {kind(value)}")
    try:
        x = float(value)
    except OverflowError:
        raise SceneError(path, "integer too large (beyond float range)") from None
    if not math.isfinite(x):
        raise SceneError(path, "must be a finite number")
    return x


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


_T_co = TypeVar("_T_co", covariant=True)


class Ranged(Protocol[_T_co]):
    """A converter that also states its range as JSON Schema keywords (`json_schema`): the
    reader is the source of truth and a test keeps the shipped schema in step."""

    json_schema: dict[str, Any]

    def __call__(self, value: Any, path: str, /) -> _T_co: ...


def bounded(low: float, high: float, low_open: bool = False) -> Ranged[float]:
    """A finite number in [low, high] ((low, high] with `low_open`): the documented range of
    a field whose extreme but finite values would overflow later (costs, rasters, times)."""

    def convert(value: Any, path: str) -> float:
        x = number(value, path)
        if (x <= low if low_open else x < low) or x > high:
            raise SceneError(path, f"must be in {'(' if low_open else '['}{low:g}, {high:g}], got {x:g}")
        return x

    ranged = cast("Ranged[float]", convert)
    ranged.json_schema = {"type": "number", "exclusiveMinimum" if low_open else "minimum": low, "maximum": high}
    return ranged


def integer(low: int, high: int, strict: bool = False) -> Ranged[int]:
    """A whole number in [low, high] (5.0 counts as 5; 5.5, 1e400 and true do not). `strict`:
    a JSON integer only (5.0 refused too), for fields the format types as integers."""

    def convert(value: Any, path: str) -> int:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SceneError(path, f"expected a whole number, got {kind(value)}")
        if strict and isinstance(value, float):
            raise SceneError(path, f"expected an integer, got {value!r} (write it without a decimal point)")
        if isinstance(value, float) and not (math.isfinite(value) and value.is_integer()):
            raise SceneError(path, f"expected a whole number, got {value:g}")
        if not low <= value <= high:
            shown = f"{value:g}" if isinstance(value, float) or abs(value) < 10**15 else f"{str(value)[:12]}..."
            raise SceneError(path, f"must be a whole number in [{low}, {high}], got {shown}")
        return int(value)

    ranged = cast("Ranged[int]", convert)
    ranged.json_schema = {"type": "integer", "minimum": low, "maximum": high}
    return ranged


def positive_int(value: Any, path: str) -> int:
    return integer(1, 2**53)(value, path)


PLAN_ANGLE_SLACK = 1e-5  # s3o-plan/1 rounds to 6 decimals: round(pi, 6) > pi is pi, not -pi


def normalise_angle(theta: float, slack: float = 0.0) -> float:
    """The same direction in (-pi, pi]; values already in range (or within `slack` of it,
    for formats that round) are returned unchanged, so normalising never moves them."""
    if -math.pi - slack < theta <= math.pi + slack:
        return theta
    wrapped = math.remainder(theta, 2.0 * math.pi)
    return math.pi if wrapped <= -math.pi else wrapped


def angle(value: Any, path: str) -> float:
    """A finite angle in radians, normalised to (-pi, pi] (1e155 rad is a direction, not an overflow)."""
    return normalise_angle(number(value, path))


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
