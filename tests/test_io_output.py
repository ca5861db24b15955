"""The one output writer (s3o_compile.io.output): what it refuses, what it leaves behind,
which modes it gives, and how a kill during the write phase of `s3o-compile` ends."""

from __future__ import annotations

import errno
import json
import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest

from s3o_compile.errors import InputError
from s3o_compile.io import output
from s3o_compile.io.output import (
    TMP_PREFIX,
    atomic_folder,
    clean_stale,
    write_text_atomic,
)

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "examples" / "scenes" / "two-cups.json"


def _tmp_leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.startswith(TMP_PREFIX))


def _with_umask(mask: int):
    class _Ctx:
        def __enter__(self):
            self.old = os.umask(mask)

        def __exit__(self, *exc):
            os.umask(self.old)

    return _Ctx()


def test_file_modes_follow_the_umask(tmp_path: Path):
    for mask, want in ((0o022, 0o644), (0o002, 0o664), (0o077, 0o600)):
        with _with_umask(mask):
            path = tmp_path / f"f{mask:o}.txt"
            write_text_atomic(path, "x\n")
        assert stat.S_IMODE(path.stat().st_mode) == want
        assert path.read_text() == "x\n"


def test_folder_modes_follow_the_umask(tmp_path: Path):
    with _with_umask(0o022), atomic_folder(tmp_path / "out") as tmp:
        (tmp / "manifest.json").write_text('{"format": "s3o-compile/1"}')
    assert stat.S_IMODE((tmp_path / "out").stat().st_mode) == 0o755
    assert stat.S_IMODE((tmp_path / "out" / "manifest.json").stat().st_mode) == 0o644


def test_symlink_target_is_refused_and_left_alone(tmp_path: Path):
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me\n")
    link = tmp_path / "link.json"
    link.symlink_to(victim)
    with pytest.raises(InputError, match="link.json: is a symbolic link"):
        write_text_atomic(link, "overwritten\n")
    assert link.is_symlink() and victim.read_text() == "keep me\n"
    folder_link = tmp_path / "dirlink"
    (tmp_path / "real").mkdir()
    folder_link.symlink_to(tmp_path / "real")
    with pytest.raises(InputError, match="symbolic link"), atomic_folder(folder_link, force=True) as tmp:
        (tmp / "manifest.json").write_text("{}")
    assert folder_link.is_symlink()
    assert _tmp_leftovers(tmp_path) == []


def test_fifo_target_is_refused_without_opening_it(tmp_path: Path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="not a regular file"):
        write_text_atomic(fifo, "data")  # opening a FIFO for writing would block: it must not be opened
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    with pytest.raises(InputError, match="not a folder"), atomic_folder(fifo, force=True) as tmp:
        (tmp / "manifest.json").write_text("{}")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_folder_where_a_file_is_expected_and_file_in_the_parent(tmp_path: Path):
    (tmp_path / "d").mkdir()
    with pytest.raises(InputError, match="is a folder"):
        write_text_atomic(tmp_path / "d", "x")
    (tmp_path / "f").write_text("a file")
    with pytest.raises(InputError, match="f/x.json: cannot write"):
        write_text_atomic(tmp_path / "f" / "x.json", "x")
    with pytest.raises(InputError, match="not a folder"), atomic_folder(tmp_path / "f", force=True) as tmp:
        (tmp / "manifest.json").write_text("{}")
    assert (tmp_path / "f").read_text() == "a file"


def test_foreign_folder_is_refused_even_with_force_unless_empty(tmp_path: Path):
    foreign = tmp_path / "photos"
    foreign.mkdir()
    (foreign / "holiday.jpg").write_text("precious")
    with pytest.raises(InputError, match="not a folder s3o wrote"), atomic_folder(foreign, force=True) as tmp:
        (tmp / "manifest.json").write_text('{"format": "s3o-compile/1"}')
    assert (foreign / "holiday.jpg").read_text() == "precious"
    # a manifest.json that is not ours does not make the folder ours either
    (foreign / "manifest.json").write_text('{"format": "someone-else/2"}')
    with pytest.raises(InputError, match="not a folder s3o wrote"), atomic_folder(foreign, force=True) as tmp:
        (tmp / "manifest.json").write_text('{"format": "s3o-compile/1"}')
    empty = tmp_path / "empty"
    empty.mkdir()
    with atomic_folder(empty, force=True) as tmp:
        (tmp / "manifest.json").write_text('{"format": "s3o-compile/1"}')
    assert json.loads((empty / "manifest.json").read_text())["format"] == "s3o-compile/1"
    assert _tmp_leftovers(tmp_path) == []


def test_own_folder_is_replaced_with_force_only(tmp_path: Path):
    target = tmp_path / "scene"
    for content in ("one", "two"):
        with atomic_folder(target, force=True) as tmp:
            (tmp / "manifest.json").write_text('{"format": "s3o-compile/1"}')
            (tmp / "x").write_text(content)
    assert (target / "x").read_text() == "two"
    with pytest.raises(InputError, match="already exists"), atomic_folder(target) as tmp:
        (tmp / "manifest.json").write_text("{}")
    assert _tmp_leftovers(tmp_path) == []


def test_failure_inside_the_block_leaves_target_and_no_temporary(tmp_path: Path):
    target = tmp_path / "scene"
    with atomic_folder(target) as tmp:
        (tmp / "manifest.json").write_text('{"format": "s3o-compile/1"}')
        (tmp / "x").write_text("old")
    with pytest.raises(ZeroDivisionError), atomic_folder(target, force=True) as tmp:
        (tmp / "manifest.json").write_text('{"format": "s3o-compile/1"}')
        raise ZeroDivisionError
    assert (target / "x").read_text() == "old"
    assert _tmp_leftovers(tmp_path) == []


def test_full_disk_and_read_only_become_input_errors_naming_the_path(tmp_path: Path, monkeypatch):
    real_open = os.open

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(output.os, "open", full)
    with pytest.raises(InputError, match=r"out\.json: cannot write \(no space left on the device\)"):
        write_text_atomic(tmp_path / "out.json", "x")
    monkeypatch.setattr(output.os, "open", real_open)

    def read_only(path, mode=0o777):
        raise OSError(errno.EROFS, "Read-only file system")

    monkeypatch.setattr(output.os, "mkdir", read_only)
    with (
        pytest.raises(InputError, match=r"scene: cannot write \(Read-only file system\)"),
        atomic_folder(tmp_path / "scene") as tmp,
    ):
        (tmp / "manifest.json").write_text("{}")
    assert list(tmp_path.iterdir()) == []


def test_stale_temporaries_of_dead_processes_are_removed(tmp_path: Path):
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True, check=True
    )
    pid = int(dead.stdout)  # that process has exited
    stale_dir = tmp_path / f"{TMP_PREFIX}{pid}-abcd1234-scene"
    stale_dir.mkdir()
    (stale_dir / "half.pddl").write_text("(define")
    stale_file = tmp_path / f"{TMP_PREFIX}{pid}-abcd1234-plan.json"
    stale_file.write_text("{")
    alive = tmp_path / f"{TMP_PREFIX}{os.getppid()}-abcd1234-other"  # owner still running: kept
    alive.mkdir()
    unrelated = tmp_path / ".scene.abcdefgh"  # not our prefix: kept
    unrelated.mkdir()
    write_text_atomic(tmp_path / "next.json", "{}\n")
    assert not stale_dir.exists() and not stale_file.exists()
    assert alive.exists() and unrelated.exists()
    assert clean_stale(tmp_path) == []


def test_sigterm_while_writing_removes_the_temporary_and_restores_the_handler(tmp_path: Path):
    """An in-process check of the handler: SIGTERM inside the block raises, the temporary
    folder goes, the previous handler comes back."""
    before = signal.getsignal(signal.SIGTERM)
    with pytest.raises(output.Interrupted) as exc, atomic_folder(tmp_path / "scene") as tmp:
        (tmp / "manifest.json").write_text("{}")
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)  # the signal interrupts this
    assert exc.value.signum == signal.SIGTERM
    assert signal.getsignal(signal.SIGTERM) is before
    assert list(tmp_path.iterdir()) == []


def test_a_write_from_another_thread_leaves_the_signal_handlers_alone(tmp_path: Path):
    """Only the main thread may set handlers: elsewhere the file is written all the same."""
    import threading

    before = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}
    errors: list[BaseException] = []

    def write() -> None:
        try:
            write_text_atomic(tmp_path / "plan", "text\n")
        except BaseException as exc:  # noqa: BLE001 - reported to the test thread
            errors.append(exc)

    thread = threading.Thread(target=write)
    thread.start()
    thread.join()
    assert not errors and (tmp_path / "plan").read_text() == "text\n"
    assert {s: signal.getsignal(s) for s in before} == before
    assert [p.name for p in tmp_path.iterdir()] == ["plan"]


# How long to wait for the compile to reach its write phase: a safety net only (about 3 s here,
# idle or loaded), so that a slow machine is never mistaken for a hang.
WAIT_S = 600.0


def _compile_paused(out: Path, hook: Path) -> subprocess.Popen:
    env = {**os.environ, output.PAUSE_ENV: str(hook)}
    cmd = [sys.executable, "-m", "s3o_compile.cli.compile", str(SCENE), "--out", str(out), "--feasibility", "geometric"]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + WAIT_S
    # the hook file exists a moment before the path is in it: wait for the path (a loaded
    # machine once let this loop read the empty file)
    while not (hook.exists() and hook.read_text()):
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            raise AssertionError(f"s3o-compile never reached its write phase: {proc.communicate()}")
        time.sleep(0.05)
    return proc


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_kill_during_the_write_phase_then_rerun_leaves_no_temporary(tmp_path: Path, sig: int):
    """The write phase is hit deterministically: S3O_TEST_PAUSE_WRITE makes the writer report
    its filled temporary folder into a file and wait before the rename."""
    out = tmp_path / "domains"
    hook = tmp_path / "hook"
    proc = _compile_paused(out, hook)
    tmp = Path(hook.read_text())
    assert tmp.parent == out and tmp.name.startswith(TMP_PREFIX) and (tmp / "manifest.json").is_file()
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    if sig == signal.SIGTERM:
        assert proc.returncode == 128 + signal.SIGTERM
        assert err.count("\n") == 1 and "interrupted" in err
        assert not tmp.exists()  # cleaned by the handler
    else:
        assert proc.returncode == -signal.SIGKILL
        assert tmp.exists()  # nobody could clean it...
    assert not (out / "two-cups").exists()
    rerun = subprocess.run(
        [sys.executable, "-m", "s3o_compile.cli.compile", str(SCENE), "--out", str(out), "--feasibility", "geometric"],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert rerun.returncode == 0, rerun.stderr
    assert _tmp_leftovers(out) == []  # ...until the next run into the same folder
    assert (out / "two-cups" / "manifest.json").is_file()
