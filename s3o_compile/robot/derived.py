"""What loading a robot file derives, cached by content hash: the base footprint and the
reach envelopes.

Every load of a URDF robot needs its footprint (the base links' collision shapes: meshes are
read with trimesh, whose import alone is ~0.45 s) and, for the scene's `robot.reach`, the
reach envelopes at the file's reference table heights (~0.2 s of sampling each). Both are
pure functions of the robot file, its URDF, the base links' mesh files and the code that
derives them, so they are kept in `$S3O_CACHE/robots/` (default the XDG cache folder), keyed
by the sha256 of exactly those: the robot file's content, the URDF's and meshes' bytes, the source of the
deriving modules and the versions of the libraries they call. An edited file, a changed
derivation or another library version is a different key, never a stale answer; a damaged
cache file is a miss. Writes are atomic (`s3o_compile.io.output`), so concurrent processes
at worst compute the same numbers twice. The cached numbers are the computed ones exactly
(floats written with repr), so a cached load gives the same scene, hash and compiled files.

The shipped robots' derivations are shipped too (`derived.json` next to this module, written by
`python -m s3o_compile.robot.ship_derived`), so that their first load on a machine computes
nothing either. A shipped entry is used only when its full key equals the one computed at load
from the files actually found - the very check a cache file passes - so an edited robot file, an
updated example-robot-data, changed deriving code or another library version computes instead;
a robot file of one's own (another name, so another document) never matches one.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import logging
import os
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

from s3o_compile.errors import InputError
from s3o_compile.robot.envelope import ReachEnvelope

log = logging.getLogger(__name__)

FORMAT = "s3o-robot-derived/1"
_CODE = ("description.py", "envelope.py", "footprint.py", "urdf.py", "packages.py", "derived.py")
_LIBRARIES = ("numpy", "scipy", "shapely", "trimesh")
SHIPPED = Path(__file__).with_name("derived.json")
_use_shipped = True  # off only inside `computed_only`


def _library(name: str) -> str:
    try:
        return version(name)
    except PackageNotFoundError:
        return "absent"


def libraries() -> dict[str, str]:
    """The versions of the libraries the derivations call (part of the key)."""
    return {name: _library(name) for name in _LIBRARIES}


def derivation_key(document: Any, files: Iterable[Path]) -> str:
    """The sha256 of the robot file's decoded document, the files' bytes (URDF, base meshes,
    in order), the deriving modules' source and the libraries' versions. OSError when a file
    cannot be read."""
    digest = hashlib.sha256(FORMAT.encode())
    digest.update(json.dumps(document, sort_keys=True, allow_nan=True).encode())
    here = Path(__file__).parent
    for path in [*files, *(here / name for name in _CODE)]:
        data = Path(path).read_bytes()
        digest.update(f"\n{len(data)}\n".encode())
        digest.update(data)
    digest.update(json.dumps(libraries(), sort_keys=True).encode())
    return digest.hexdigest()


def cache_path(robot: str, key: str) -> Path:
    from s3o_compile.robot.reachability import cache_dir

    return cache_dir() / "robots" / f"{robot}-{key[:24]}.json"


def _valid(doc: Any, robot: str, key: str) -> bool:
    return isinstance(doc, dict) and doc.get("format") == FORMAT and doc.get("key") == key and doc.get("robot") == robot


@functools.cache
def _shipped() -> dict[str, dict[str, Any]]:
    """The shipped derivations by key ({} when the file is absent or damaged)."""
    try:
        data = json.loads(SHIPPED.read_text(encoding="utf-8"))
        return {str(doc["key"]): doc for doc in data["robots"].values() if isinstance(doc, dict) and "key" in doc}
    except (OSError, ValueError, TypeError, KeyError, AttributeError):
        return {}


def forget_shipped() -> None:
    """Read the shipped file again on next use (after writing it)."""
    _shipped.cache_clear()


def shipped(robot: str, key: str) -> dict[str, Any]:
    """The shipped derivations of this key ({} unless its full key and robot match)."""
    doc = _shipped().get(key) if _use_shipped else None
    return copy.deepcopy(doc) if doc is not None and _valid(doc, robot, key) else {}


def read(robot: str, key: str) -> dict[str, Any]:
    """The cached derivations of this key, else the shipped ones ({} on a miss; a damaged
    cache file is one)."""
    path = cache_path(robot, key)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        doc = None
    return doc if _valid(doc, robot, key) else shipped(robot, key)


@contextmanager
def computed_only(cache: Path) -> Iterator[None]:
    """Loads inside compute everything: `cache` (an empty folder) as `$S3O_CACHE`, no shipped
    entries (to write or check the shipped file). The caller clears `load_robot`'s memo of
    descriptions (`s3o_compile.robot.clear_cache`) before a load inside."""
    global _use_shipped
    before, was = os.environ.get("S3O_CACHE"), _use_shipped
    os.environ["S3O_CACHE"], _use_shipped = str(cache), False
    try:
        yield
    finally:
        _use_shipped = was
        if before is None:
            os.environ.pop("S3O_CACHE", None)
        else:
            os.environ["S3O_CACHE"] = before


def write(robot: str, key: str, **entries: Any) -> dict[str, Any]:
    """Add `entries` to the cached derivations of this key and return them all (best effort:
    a read-only or full cache folder only costs the next load the computation)."""
    from s3o_compile.io.output import write_text_atomic

    doc = read(robot, key) or {"format": FORMAT, "key": key, "robot": robot}
    for name, value in entries.items():
        if isinstance(value, dict) and isinstance(doc.get(name), dict):
            doc[name] = {**doc[name], **value}
        else:
            doc[name] = value
    path = cache_path(robot, key)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(path, json.dumps(doc, sort_keys=True, indent=1) + "\n")
    except (OSError, InputError) as exc:  # the cache is an optimisation: never fail a load on it
        log.debug("robot cache not written (%s): %s", path, exc)
    return doc


def footprint_from(doc: dict[str, Any]) -> tuple[tuple[tuple[float, float], ...], float] | None:
    """(footprint polygon, base height) from cached derivations, None when absent or malformed."""
    entry: Any = doc.get("footprint")
    try:
        polygon = tuple((float(x), float(y)) for x, y in entry["polygon"])
        height = float(entry["height"])
    except (TypeError, KeyError, ValueError):
        return None
    return (polygon, height) if len(polygon) >= 3 else None


def footprint_entry(polygon: tuple[tuple[float, float], ...], height: float) -> dict[str, Any]:
    return {"footprint": {"polygon": [list(p) for p in polygon], "height": height}}


def height_key(table_height: float) -> str:
    return f"{round(float(table_height), 3):.3f}"


def envelope_from(doc: dict[str, Any], table_height: float) -> ReachEnvelope | None:
    """The cached envelope at this (mm-rounded) table height, None when absent or malformed."""
    entry: Any = (doc.get("envelopes") or {}).get(height_key(table_height))
    try:
        return ReachEnvelope(
            table_height=float(entry["table_height"]),
            grasp_height=float(entry["grasp_height"]),
            r_min=float(entry["r_min"]),
            r_max=float(entry["r_max"]),
            bearing_min=float(entry["bearing_min"]),
            bearing_max=float(entry["bearing_max"]),
            radii=tuple(float(v) for v in entry["radii"]),
            fraction=tuple(float(v) for v in entry["fraction"]),
            samples=int(entry["samples"]),
            sectors=tuple(int(v) for v in entry["sectors"]),
        )
    except (TypeError, KeyError, ValueError):
        return None


def envelope_entry(envelope: ReachEnvelope) -> dict[str, Any]:
    fields = ("table_height", "grasp_height", "r_min", "r_max", "bearing_min", "bearing_max", "samples")
    body: dict[str, Any] = {name: getattr(envelope, name) for name in fields}
    body |= {"radii": list(envelope.radii), "fraction": list(envelope.fraction), "sectors": list(envelope.sectors)}
    return {"envelopes": {height_key(envelope.table_height): body}}
