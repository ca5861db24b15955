"""The one output writer of every s3o command: atomic, umask-honouring, and unable to hurt.

Rules (issue 16):

- A file is written to a temporary sibling `.s3o-tmp-<pid>-<random>-<name>` and renamed over
  its target; a folder is built as such a sibling and renamed into place. A reader never sees
  a half-written file or folder.
- The target may only be a regular file (file outputs) or a folder this writer made (folder
  outputs, recognised by their marker file, e.g. `manifest.json` whose `format` starts with
  `s3o-`) or an empty folder. Symbolic links, FIFOs, devices and sockets are refused, never
  followed or replaced; a foreign folder is refused even with `force`.
- Modes follow the umask (files 0666 & ~umask, folders 0777 & ~umask), not mkstemp's 0600.
- While a temporary exists, SIGTERM and SIGINT raise `Interrupted` (a KeyboardInterrupt): the
  temporary is removed and the command exits 128 + signal (see `cli.common.run_command`).
  After SIGKILL the temporary stays; the next write into the same parent removes every
  temporary whose owning process is gone.
- Every OSError (missing or unwritable parent, read-only file system, full disk, a file where
  a folder is expected) becomes an InputError (exit 2) naming the path the user gave.

Test hook: with `S3O_TEST_PAUSE_WRITE=FILE` in the environment, `atomic_folder` writes the
temporary folder's path into FILE once the folder is filled, then waits (up to 60 s) before
renaming it, so a test can kill the process deterministically during its write phase.
"""

from __future__ import annotations

import errno
import io
import json
import os
import signal
import stat
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from s3o_compile.errors import InputError

TMP_PREFIX = ".s3o-tmp-"
PAUSE_ENV = "S3O_TEST_PAUSE_WRITE"
_SIGNALS = (signal.SIGTERM, signal.SIGINT)


class Interrupted(KeyboardInterrupt):
    """SIGTERM or SIGINT arrived while a temporary output existed (it has been removed)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


# -- permissions, temporaries ------------------------------------------------------------
def _tmp_name(name: str, tag: str = "") -> str:
    return f"{TMP_PREFIX}{os.getpid()}-{os.urandom(4).hex()}{tag}-{name}"[:255]


def _owner_pid(name: str) -> int | None:
    head = name[len(TMP_PREFIX) :].split("-", 1)[0]
    return int(head) if name.startswith(TMP_PREFIX) and head.isdigit() else None


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    except OverflowError:
        return False
    return True


def clean_stale(parent: str | Path) -> list[Path]:
    """Remove this writer's temporaries in `parent` whose owning process is gone."""
    removed: list[Path] = []
    try:
        entries = list(os.scandir(parent))
    except OSError:
        return removed
    for entry in entries:
        pid = _owner_pid(entry.name)
        if pid is None or pid == os.getpid() or _alive(pid):
            continue
        _remove(Path(entry.path))
        removed.append(Path(entry.path))
    return removed


def _remove(path: Path) -> None:
    try:
        if path.is_dir() and not path.is_symlink():
            import shutil  # only here: about 7 M instructions on every command's start-up

            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
    except OSError:
        pass


@contextmanager
def _signals_raise() -> Iterator[None]:
    """SIGTERM/SIGINT raise `Interrupted` inside the block (main thread only: elsewhere
    `signal.signal` raises ValueError, and the block runs as it is), so the writer's clean-up
    runs; the previous handlers come back afterwards."""

    def handler(signum: int, frame: Any) -> None:
        raise Interrupted(signum)

    previous = {s: signal.getsignal(s) for s in _SIGNALS}
    try:
        for s in _SIGNALS:
            signal.signal(s, handler)
        main_thread = True
    except ValueError:  # not the main thread (asking `threading` would import it: 3.6 M instructions)
        main_thread = False
    if not main_thread:
        yield
        return
    try:
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h if h is not None else signal.SIG_DFL)


def _os_error(shown: str | Path, exc: OSError) -> InputError:
    reason = exc.strerror or str(exc)
    if exc.errno == errno.ENOSPC:
        reason = "no space left on the device"
    elif exc.errno in (errno.ENOTDIR, errno.EEXIST):
        reason = "a parent of it is a file, not a folder"
    return InputError(f"{shown}: cannot write ({reason})")


# -- what may be replaced ------------------------------------------------------------------
def _lstat(path: Path) -> os.stat_result | None:
    try:
        return os.lstat(path)
    except FileNotFoundError:
        return None
    except NotADirectoryError:
        raise InputError(f"{path}: cannot write (a parent of it is a file, not a folder)") from None


def check_file_target(path: str | Path, shown: str | Path | None = None) -> Path:
    """Refuse (InputError) a file output that would replace a link, folder or special file,
    or whose parent is not a folder; returns the path. Safe to call early (argparse `type=`)."""
    path = Path(path)
    shown = path if shown is None else shown
    st = _lstat(path)
    if st is not None:
        if stat.S_ISLNK(st.st_mode):
            raise InputError(f"{shown}: is a symbolic link; refusing to replace it (remove it or name another file)")
        if stat.S_ISDIR(st.st_mode):
            raise InputError(f"{shown}: is a folder, expected a file name")
        if not stat.S_ISREG(st.st_mode):
            raise InputError(f"{shown}: is not a regular file (FIFO, device or socket); refusing to replace it")
    _check_parent(path.parent, shown)
    return path


def _check_parent(parent: Path, shown: str | Path) -> None:
    """The nearest existing ancestor must be a folder (a missing parent is created later)."""
    for ancestor in (parent, *parent.parents):
        try:
            st = os.stat(ancestor)
        except FileNotFoundError:
            continue
        except NotADirectoryError:
            raise InputError(f"{shown}: cannot write (a parent of it is a file, not a folder)") from None
        except OSError as exc:
            raise _os_error(shown, exc) from None
        if not stat.S_ISDIR(st.st_mode):
            raise InputError(f"{shown}: cannot write ({ancestor} is not a folder)")
        return


def owned_folder(path: Path, marker: str) -> bool:
    """Whether `path` is a folder this writer made: its `marker` is a regular file and, for a
    JSON marker, a document whose `format` starts with `s3o-`."""
    mark = path / marker
    try:
        if not stat.S_ISREG(os.lstat(mark).st_mode):
            return False
        if not marker.endswith(".json"):
            return True
        if os.lstat(mark).st_size > 64 * 2**20:
            return False
        doc = json.loads(mark.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):
        return False
    return isinstance(doc, dict) and isinstance(doc.get("format"), str) and doc["format"].startswith("s3o-")


def check_folder_target(
    target: str | Path, force: bool, marker: str = "manifest.json", shown: str | Path | None = None
) -> Path:
    """Refuse (InputError) a folder output that exists without `force`, is a link or not a
    folder, or is a non-empty folder that this writer did not make; returns the path."""
    target = Path(target)
    shown = target if shown is None else shown
    if target.name in ("", ".", ".."):
        raise InputError(f"{shown}: not a usable folder name")
    st = _lstat(target)
    if st is not None:
        if stat.S_ISLNK(st.st_mode):
            raise InputError(f"{shown}: is a symbolic link; refusing to replace it")
        if not stat.S_ISDIR(st.st_mode):
            raise InputError(f"{shown}: exists and is not a folder; refusing to replace it")
        if not force:
            raise InputError(f"{shown}: already exists (use --force to replace it)")
        try:
            empty = not any(os.scandir(target))
        except OSError as exc:
            raise _os_error(shown, exc) from None
        if not empty and not owned_folder(target, marker):
            raise InputError(
                f"{shown}: is not a folder s3o wrote (no {marker}); refusing to replace it even with --force"
            )
    _check_parent(target.parent, shown)
    return target


# -- writers -----------------------------------------------------------------------------
def write_bytes_atomic(path: str | Path, data: bytes, shown: str | Path | None = None, durable: bool = False) -> None:
    """Write `data` to a temporary sibling of `path`, then rename it over `path` (`durable`:
    fsync the data before the rename, for files that must survive a power cut)."""
    path = Path(path)
    shown = path if shown is None else shown
    check_file_target(path, shown)
    tmp: Path | None = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        clean_stale(path.parent)
        with _signals_raise():
            try:
                tmp = path.parent / _tmp_name(path.name)
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o666)
                with os.fdopen(fd, "wb") as handle:
                    handle.write(data)
                    if durable:
                        handle.flush()
                        os.fsync(handle.fileno())
                check_file_target(path, shown)  # nothing special appeared meanwhile
                os.replace(tmp, path)
                tmp = None
            finally:
                if tmp is not None:
                    tmp.unlink(missing_ok=True)
    except OSError as exc:
        raise _os_error(shown, exc) from None


def write_text_atomic(path: str | Path, text: str, shown: str | Path | None = None, durable: bool = False) -> None:
    write_bytes_atomic(path, text.encode("utf-8"), shown, durable)


def write_figure(path: str | Path, figure: Any, **savefig: Any) -> None:
    """Save a matplotlib figure through the atomic writer (format from the suffix)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format=Path(path).suffix.lstrip(".") or "png", **savefig)
    write_bytes_atomic(path, buffer.getvalue())


def _pause_for_tests(tmp: Path) -> None:
    hook = os.environ.get(PAUSE_ENV)
    if not hook:
        return
    Path(hook).write_text(str(tmp), encoding="utf-8")
    deadline = time.monotonic() + 60.0
    while time.monotonic() < deadline:
        time.sleep(0.05)


@contextmanager
def atomic_folder(
    target: str | Path, force: bool = False, marker: str = "manifest.json", shown: str | Path | None = None
) -> Iterator[Path]:
    """Yield a temporary folder beside `target`; on success it replaces `target`.

    The block must write `marker` into the folder (that is how a later run recognises the
    folder as its own). On any exception or signal the temporary folder is removed and
    `target` is left as it was; an existing `target` is replaced only with `force`.
    """
    target = Path(target)
    shown = target if shown is None else shown
    check_folder_target(target, force, marker, shown)
    tmp: Path | None = None
    old: Path | None = None
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        clean_stale(target.parent)
        with _signals_raise():
            try:
                tmp = target.parent / _tmp_name(target.name)
                os.mkdir(tmp, 0o777)
                yield tmp
                if not (tmp / marker).is_file():
                    raise RuntimeError(f"atomic_folder: the writer of {target} did not write its marker {marker}")
                _pause_for_tests(tmp)
                check_folder_target(target, force, marker, shown)
                if os.path.lexists(target):
                    old = target.parent / _tmp_name(target.name, "-old")
                    os.replace(target, old)
                    try:
                        os.replace(tmp, target)
                    except BaseException:
                        os.replace(old, target)  # put the previous folder back
                        old = None
                        raise
                else:
                    os.replace(tmp, target)
                tmp = None
            finally:
                for leftover in (tmp, old):
                    if leftover is not None:
                        _remove(leftover)
    except OSError as exc:
        raise _os_error(shown, exc) from None


def ensure_folder(path: str | Path, shown: str | Path | None = None) -> Path:
    """Create `path` (and its parents) as a folder; a link-free existing folder is fine, a file
    or an unwritable parent is an InputError naming `shown`."""
    path = Path(path)
    shown = path if shown is None else shown
    _check_parent(path, shown)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _os_error(shown, exc) from None
    return path
