"""Shared command-line plumbing: one-line errors, exit codes, logging set-up.

Every command's handler raises `S3OError` subclasses for expected failures; `run_command`
turns them into one line on stderr and the matching exit code, and any other exception
into exit code 1 with a one-line message (the traceback only with `S3O_DEBUG=1`).
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import traceback
from collections.abc import Callable, Sequence
from typing import NoReturn

from s3o_compile.errors import ExitCode, S3OError
from s3o_compile.io.output import Interrupted


def setup_logging(verbose: int = 0) -> None:
    level = logging.WARNING if verbose <= 0 else logging.INFO if verbose == 1 else logging.DEBUG
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s", stream=sys.stderr)


def run_command(handler: Callable[[argparse.Namespace], int | None], args: argparse.Namespace) -> int:
    """Run a command handler and map its outcome to an exit code."""
    try:
        code = handler(args)
        return int(ExitCode.OK if code is None else code)
    except S3OError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return int(exc.exit_code)
    except Interrupted as exc:  # SIGTERM/SIGINT while writing: the temporaries are already gone
        print(f"error: interrupted by {exc} (nothing was written)", file=sys.stderr)
        return 128 + exc.signum
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return int(ExitCode.OK)
    except Exception as exc:  # noqa: BLE001 - the one place that turns crashes into exit 1
        if os.environ.get("S3O_DEBUG"):
            traceback.print_exc()
        print(f"internal error: {type(exc).__name__}: {exc} (set S3O_DEBUG=1 for a traceback)", file=sys.stderr)
        return int(ExitCode.INTERNAL_ERROR)


class Parser(argparse.ArgumentParser):
    """argparse that exits with code 2 and exactly one line on stderr on bad usage."""

    def error(self, message: str) -> NoReturn:
        print(f"error: {self.prog}: {message} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(int(ExitCode.BAD_INPUT))


def cli_main(
    parser: argparse.ArgumentParser,
    argv: Sequence[str] | None,
    handler: Callable[[argparse.Namespace], int | None] | None = None,
) -> int:
    """The one `main(argv)` of every command: parse (usage errors -> 2, --help -> 0, as a
    return value so that callers and tests get a code), set up logging, run the handler."""
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0) if not isinstance(exc.code, str) else int(ExitCode.BAD_INPUT)
    setup_logging(getattr(args, "verbose", 0) or 0)
    return run_command(handler or args.handler, args)
