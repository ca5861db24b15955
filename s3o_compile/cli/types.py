"""argparse `type=` validators shared by every command: a bad number is a usage error (exit 2,
one line naming the option) before any work starts, never an overflow or a hang later.

Documented ranges (the README's Commands section, "Options are checked like scene fields"):

- seeds: integers 0 <= seed < 2**32 (numpy's `default_rng` accepts them all; a negative seed
  is an error);
- counts (--k, --n, --plans, --iterations, --workers, ...): integers 1 <= n <= MAX_COUNT;
- times (--timeout, --budget): finite seconds, 0 < t <= MAX_SECONDS (one day); a timeout of
  `inf` would be handed to a solver as an instant deadline or never end;
- durations that may be zero (--manipulation-time): finite, 0 <= t <= MAX_SECONDS;
- lengths (--sensing-range, --resolution): finite metres in the ranges their option states.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from pathlib import Path

from s3o_compile.errors import InputError

MAX_SEED = 2**32 - 1
MAX_COUNT = 1_000_000
MAX_SECONDS = 86_400.0  # one day


def _int(text: str) -> int:
    try:
        return int(str(text).strip(), 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
    return value


def seed(text: str) -> int:
    """A random seed: 0 <= seed < 2**32."""
    value = _int(text)
    if not 0 <= value <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"must be an integer in [0, {MAX_SEED}], got {text!r}")
    return value


seed.__name__ = "seed"


def count(minimum: int = 1, maximum: int = MAX_COUNT) -> Callable[[str], int]:
    """An integer in [minimum, maximum]."""

    def convert(text: str) -> int:
        value = _int(text)
        if not minimum <= value <= maximum:
            raise argparse.ArgumentTypeError(f"must be an integer in [{minimum}, {maximum}], got {text!r}")
        return value

    convert.__name__ = "count"
    return convert


def seconds(allow_zero: bool = False, maximum: float = MAX_SECONDS) -> Callable[[str], float]:
    """Finite seconds in (0, maximum], or [0, maximum] with `allow_zero`."""

    def convert(text: str) -> float:
        value = _float(text)
        low_ok = value >= 0 if allow_zero else value > 0
        if not low_ok or value > maximum:
            bracket = "[0" if allow_zero else "(0"
            raise argparse.ArgumentTypeError(f"must be seconds in {bracket}, {maximum:g}], got {text!r}")
        return value

    convert.__name__ = "seconds"
    return convert


def metres(low: float, high: float, allow_low: bool = True) -> Callable[[str], float]:
    """Finite metres in [low, high] ((low, high] without `allow_low`)."""

    def convert(text: str) -> float:
        value = _float(text)
        if not (value >= low if allow_low else value > low) or value > high:
            raise argparse.ArgumentTypeError(
                f"must be metres in {'[' if allow_low else '('}{low:g}, {high:g}], got {text!r}"
            )
        return value

    convert.__name__ = "metres"
    return convert


def positive_float(maximum: float) -> Callable[[str], float]:
    """A finite number in (0, maximum]."""

    def convert(text: str) -> float:
        value = _float(text)
        if not 0 < value <= maximum:
            raise argparse.ArgumentTypeError(f"must be a number in (0, {maximum:g}], got {text!r}")
        return value

    convert.__name__ = "number"
    return convert


def output_file(text: str) -> Path:
    """An output file name: refused early if it is a link, a folder or a special file."""
    from s3o_compile.io.output import check_file_target

    if text == "-":
        return Path(text)
    try:
        return check_file_target(Path(text), text)
    except InputError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


output_file.__name__ = "output file"


def output_folder(text: str) -> Path:
    """An output folder name: refused early if it exists and is not a folder."""
    import os
    import stat

    path = Path(text)
    try:
        st = os.stat(path)  # a link to a folder is fine: the outputs go inside it
    except OSError:
        return path
    if not stat.S_ISDIR(st.st_mode):
        raise argparse.ArgumentTypeError(f"{text}: exists and is not a folder")
    return path


output_folder.__name__ = "output folder"
