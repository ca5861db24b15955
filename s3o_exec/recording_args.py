"""The `--record RUN.mcap` option of `s3o-exec` and `s3o run` (kept apart from the recorder and
the executor so that registering it imports neither: `s3o run --help` never loads DART)."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_record_argument(parser: argparse.ArgumentParser) -> None:
    from s3o_compile.cli import types as T

    parser.add_argument(
        "--record",
        type=T.output_file,
        default=None,
        help="also write the run as a ROS 2 bag, one MCAP file (optional extra `record`; docs/recording.md)",
    )


def check_record(path: Path | None) -> None:
    """Before the run: `--record -` refused, the recorder's packages present (exit 2 otherwise)."""
    from s3o_compile.errors import InputError

    if path is None:
        return
    if str(path) == "-":
        raise InputError("--record: a bag cannot go to stdout; name a file, e.g. run.mcap")
    from s3o_exec.recording import require

    require()
