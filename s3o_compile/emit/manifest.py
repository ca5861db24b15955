"""The file table of a compiled scene folder: what the compiler wrote, so readers can prove it intact.

`manifest.json` lists every file of the folder but itself (`scene.json`, `overview.png`,
`rasters.npz`, every `kN/` file) under `files` as `{"sha256": hex, "size": bytes}`, keyed by
its `/`-separated path relative to the scene folder. `s3o solve` and `s3o-ground` check the
files they read against it before using them, so a truncated, emptied or edited file is an
InputError naming that file (exit 2), never a wrong plan or a "solver failed". A partition
folder without a manifest above it (written by hand) is not checked.
"""

from __future__ import annotations

import re
import stat
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import read_json_file

MANIFEST = "manifest.json"
FORMAT_PREFIX = "s3o-compile/"  # the compiler's manifests, of any version
FORMAT = FORMAT_PREFIX + "1"  # the one version this code reads (compiler.MANIFEST_FORMAT writes it)
_HEX = re.compile(r"[0-9a-f]{64}\Z")

try:  # CPython's built-in SHA-256: `import hashlib` loads OpenSSL, 12 M instructions of `s3o solve`
    from _sha256 import sha256  # type: ignore[import-not-found]  # (callgrind) for a few KB; same digests
except ImportError:  # another interpreter
    from hashlib import sha256


def file_record(path: Path) -> dict[str, Any]:
    """{"sha256", "size"} of one file's bytes."""
    data = Path(path).read_bytes()
    return {"sha256": sha256(data).hexdigest(), "size": len(data)}


def record_tree(root: Path) -> dict[str, dict[str, Any]]:
    """The file table of every regular file under `root` except the manifest, sorted by path.
    The writer hashes with hashlib's OpenSSL SHA-256 (the same digests, ~4x the built-in's
    speed: a 500-object scene writes ~100 MB); readers keep the light built-in one."""
    import hashlib

    root = Path(root)
    table = {}
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        rel = path.relative_to(root).as_posix()
        if rel != MANIFEST:
            data = path.read_bytes()
            table[rel] = {"sha256": hashlib.sha256(data).hexdigest(), "size": len(data)}
    return table


def read_manifest(folder: Path) -> dict[str, Any]:
    """The manifest of a compiled scene folder, its `files` table checked for shape."""
    path = Path(folder) / MANIFEST
    doc = read_json_file(path)
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        fmt = doc.get("format") if isinstance(doc, dict) else None
        raise InputError(f"{path}: format: expected {FORMAT!r}, got {fmt!r}")
    files = doc.get("files")
    if files is None:
        raise InputError(f"{path}: files: missing (written by an older s3o; recompile with s3o-compile --force)")
    if not isinstance(files, dict):
        raise InputError(f"{path}: files: expected an object of file records")
    for rel, rec in files.items():
        parts = rel.split("/")
        if rel.startswith("/") or any(p in ("", ".", "..") for p in parts):
            raise InputError(f"{path}: files.{rel}: not a path inside the scene folder")
        if (
            not isinstance(rec, dict)
            or not isinstance(rec.get("sha256"), str)
            or not _HEX.match(rec["sha256"])
            or isinstance(rec.get("size"), bool)
            or not isinstance(rec.get("size"), int)
            or rec["size"] < 0
        ):
            raise InputError(f'{path}: files.{rel}: expected {{"sha256": 64 hex digits, "size": bytes}}')
    return doc


def verify_files(folder: Path, manifest: dict[str, Any], names: Iterable[str]) -> None:
    """Check the named files (paths relative to `folder`) against the manifest's table.

    InputError naming the first file that is unlisted, missing, not a file, or whose size
    or sha256 differs from what the compiler recorded.
    """
    folder = Path(folder)
    table = manifest["files"]
    for rel in names:
        path = folder / rel
        rec = table.get(rel)
        if rec is None:
            raise InputError(f"{path}: not listed in {folder / MANIFEST} (the folder was altered)")
        try:
            st = path.lstat()
        except FileNotFoundError:
            raise InputError(f"{path}: missing (listed in {folder / MANIFEST})") from None
        except OSError as exc:
            raise InputError(f"{path}: cannot read ({exc.strerror})") from None
        if not stat.S_ISREG(st.st_mode):
            what = "a folder" if stat.S_ISDIR(st.st_mode) else "not a regular file"
            raise InputError(f"{path}: is {what}, expected the file listed in {folder / MANIFEST}")
        if st.st_size != rec["size"]:
            raise InputError(f"{path}: altered ({st.st_size} bytes, {MANIFEST} records {rec['size']})")
        try:
            digest = sha256(path.read_bytes()).hexdigest()
        except OSError as exc:
            raise InputError(f"{path}: cannot read ({exc.strerror})") from None
        if digest != rec["sha256"]:
            raise InputError(f"{path}: altered (sha256 differs from {MANIFEST})")


def partition_dirs(folder: Path, manifest: dict[str, Any]) -> list[str]:
    """The `dir` of every partition the manifest lists, best rank first; each must be a folder,
    named after its rank (`k<rank>`), and listed once."""
    folder = Path(folder)
    entries = manifest.get("partitions")
    if not isinstance(entries, list) or not entries:
        raise InputError(f"{folder / MANIFEST}: partitions: expected a non-empty list")
    dirs = []
    for i, entry in enumerate(entries):
        d = entry.get("dir") if isinstance(entry, dict) else None
        if not isinstance(d, str) or not re.fullmatch(r"k[1-9][0-9]*", d):
            raise InputError(f"{folder / MANIFEST}: partitions[{i}].dir: expected 'k<rank>', got {d!r}")
        if d in dirs:
            raise InputError(f"{folder / MANIFEST}: partitions[{i}].dir: {d!r} is listed twice")
        rank = entry.get("rank", int(d[1:]))
        if isinstance(rank, bool) or rank != int(d[1:]):
            raise InputError(
                f"{folder / MANIFEST}: partitions[{i}].rank: expected {int(d[1:])} (dir {d!r}), got {rank!r}"
            )
        sub = folder / d
        if not sub.is_dir() or sub.is_symlink():
            why = "missing" if not sub.exists() and not sub.is_symlink() else "not a folder"
            raise InputError(f"{sub}: partition {why} (listed in {folder / MANIFEST})")
        dirs.append(d)
    return dirs


def verify_partition(folder: Path, used: Iterable[str]) -> bool:
    """If `folder` (a `kN` partition) sits in a compiled scene folder whose manifest lists it,
    verify the files named in `used` (the ones the caller reads) against the manifest; return
    whether it was checked (False: a hand-written folder, nothing to check against)."""
    folder = Path(folder)
    parent = folder.parent
    mpath = parent / MANIFEST
    if not mpath.is_file():
        return False
    doc = read_json_file(mpath)
    if not isinstance(doc, dict) or not str(doc.get("format", "")).startswith(FORMAT_PREFIX):
        return False  # someone else's manifest.json: the partition is not s3o's compiled output
    manifest = read_manifest(parent)
    listed = [e.get("dir") for e in manifest.get("partitions", []) if isinstance(e, dict)]
    if folder.name not in listed:
        return False
    verify_files(parent, manifest, [f"{folder.name}/{name}" for name in used])
    return True
