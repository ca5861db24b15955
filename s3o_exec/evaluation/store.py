"""`results.csv`: append-only while a run is going, sorted once every job is in.

A job's rows are written with one `write` + flush + fsync as soon as the job finishes, so an
interrupted run (Ctrl-C, SIGKILL, power loss) keeps every finished job. Opening an existing
file drops what an interruption can leave behind: a last line without its newline and the
rows of a job that is not complete (fewer rows than `executions`). `finalize` rewrites the
file sorted by (task, method, execution) through a temporary file and a rename, so the
final file does not depend on the order in which jobs finished (pool, Dask, resumed runs).
"""

from __future__ import annotations

import csv
import io
import os
from collections import Counter
from collections.abc import Iterable
from pathlib import Path

from s3o_compile.errors import InputError
from s3o_compile.io.output import write_text_atomic
from s3o_exec.evaluation.jobs import COLUMNS, KEY_COLUMNS, LEGACY_COLUMNS, LEGACY_DEFAULTS, TIMING_COLUMNS

Row = dict[str, str]


def _line(rows: Iterable[Row]) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    for r in rows:
        writer.writerow(r)
    return buf.getvalue()


HEADER = ",".join(COLUMNS) + "\n"
LEGACY_HEADER = ",".join(LEGACY_COLUMNS) + "\n"  # results written before robot profiles


def read_rows(path: Path) -> list[Row]:
    """Every complete row of a results file (a partial last line is ignored)."""
    text = Path(path).read_text(encoding="utf-8")
    if not text:
        return []
    if not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]
    if text.startswith(LEGACY_HEADER) and not text.startswith(HEADER):
        return [{**r, **LEGACY_DEFAULTS} for r in csv.DictReader(io.StringIO(text))]
    if not text.startswith(HEADER):
        raise InputError(f"{path}: header: expected the columns {', '.join(COLUMNS)} (results of another version?)")
    return list(csv.DictReader(io.StringIO(text)))


def sort_key(row: Row) -> tuple[str, str, int]:
    return (row["task"], row["method"], int(row["execution"]))


def identity(rows: Iterable[Row]) -> list[tuple[str, ...]]:
    """Rows without the wall-clock columns, sorted: what must match between engines/reruns."""
    keep = [c for c in COLUMNS if c not in TIMING_COLUMNS]
    return [tuple(r[c] for c in keep) for r in sorted(rows, key=sort_key)]


class ResultStore:
    """The results file of one evaluation folder."""

    def __init__(self, path: Path, executions: int) -> None:
        self.path = Path(path)
        self.executions = executions
        rows = read_rows(self.path) if self.path.exists() else []
        counts = Counter((r["task"], r["method"]) for r in rows)
        self.done: set[tuple[str, str]] = {k for k, n in counts.items() if n == executions}
        kept = [r for r in rows if (r["task"], r["method"]) in self.done]
        if not self.path.exists() or len(kept) != len(rows) or self._dirty():
            self._rewrite(kept, sort=False)

    def _dirty(self) -> bool:
        text = self.path.read_text(encoding="utf-8")
        return not text.endswith("\n") or not text.startswith(HEADER)  # legacy header: rewritten in the new columns

    def _rewrite(self, rows: list[Row], sort: bool) -> None:
        rows = sorted(rows, key=sort_key) if sort else rows
        write_text_atomic(self.path, HEADER + _line(rows), durable=True)

    def append(self, rows: list[Row]) -> None:
        """Add one finished job's rows (durably, in one write)."""
        if len(rows) != self.executions:
            raise ValueError(f"a job has {self.executions} rows, got {len(rows)}")
        key = (rows[0]["task"], rows[0]["method"])
        with open(self.path, "a", encoding="utf-8", newline="") as f:
            f.write(_line(rows))
            f.flush()
            os.fsync(f.fileno())
        self.done.add(key)

    def rows(self) -> list[Row]:
        return read_rows(self.path)

    def finalize(self) -> None:
        """Sort the file (identical content whatever the completion order)."""
        self._rewrite(self.rows(), sort=True)


__all__ = ["ResultStore", "read_rows", "identity", "sort_key", "KEY_COLUMNS"]
