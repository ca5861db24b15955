"""Shared command-line plumbing: one-line errors, exit codes, logging set-up.

Every command's handler raises `S3OError` subclasses for expected failures; `run_command`
turns them into one line on stderr and the matching exit code, and any other exception
into exit code 1 with a one-line message (the traceback only with `S3O_DEBUG=1`).
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, NoReturn

from s3o_compile.errors import ExitCode, S3OError
from s3o_compile.io.output import Interrupted

if TYPE_CHECKING:
    from importlib.machinery import ModuleSpec
    from types import ModuleType

LOG_FORMAT = "%(levelname)s %(name)s: %(message)s"


def setup_logging(verbose: int = 0) -> None:
    """Log to stderr as `LEVEL name: message`, WARNING and up (-v INFO, -vv DEBUG), as
    `logging.basicConfig` does (the first configuration of a process wins).

    Importing `logging` costs about 30 M instructions (traceback, threading and string behind
    it; `python -c pass` is 88 M), and most `s3o solve` runs log nothing. So when nothing has
    imported `logging` yet, the configuration waits for it: a one-shot import hook applies it
    right after `logging` is first imported, by anyone, before any record can exist."""
    stream = sys.stderr

    def configure(logging: ModuleType) -> None:
        level = logging.WARNING if verbose <= 0 else logging.INFO if verbose == 1 else logging.DEBUG
        logging.basicConfig(level=level, format=LOG_FORMAT, stream=stream)

    if "logging" in sys.modules:
        configure(sys.modules["logging"])
    elif not any(isinstance(finder, _AfterImport) for finder in sys.meta_path):
        sys.meta_path.insert(0, _AfterImport("logging", configure))


class _AfterImport:
    """A meta-path finder that runs `then(module)` once, right after the module `name` is
    first imported: it finds `name` through the finders behind it, executes the module with
    that spec's loader, calls `then`, and takes itself off `sys.meta_path`."""

    def __init__(self, name: str, then: Callable[[ModuleType], None]) -> None:
        self.name, self.then = name, then

    def find_spec(self, name: str, path: Sequence[str] | None = None, target: Any = None) -> ModuleSpec | None:
        if name != self.name:
            return None
        if self in sys.meta_path:
            sys.meta_path.remove(self)
        for finder in sys.meta_path:
            find = getattr(finder, "find_spec", None)
            spec = None if find is None else find(name, path, target)
            if spec is not None:
                if spec.loader is not None:
                    spec.loader = _ThenLoader(spec.loader, self.then)
                return spec
        return None


class _ThenLoader:
    """`loader`, calling `then(module)` after executing the module; the module keeps `loader`."""

    def __init__(self, loader: Any, then: Callable[[ModuleType], None]) -> None:
        self.loader, self.then = loader, then

    def create_module(self, spec: ModuleSpec) -> ModuleType | None:
        module: ModuleType | None = self.loader.create_module(spec)
        return module

    def exec_module(self, module: ModuleType) -> None:
        module.__loader__ = self.loader
        if module.__spec__ is not None:
            module.__spec__.loader = self.loader
        self.loader.exec_module(module)
        self.then(module)


def _terminate(signum: int, frame: Any) -> None:
    """SIGTERM raises `Interrupted`, as Ctrl-C raises KeyboardInterrupt, so every `finally` runs:
    worker pools stop and join, temporary folders go. A second SIGTERM kills at once (what it
    leaves is cleaned up by the next run, as after SIGKILL)."""
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    raise Interrupted(signum)


def one_line(text: str) -> str:
    """`text` on one line: a newline or carriage return from the input (a file name, a JSON key)
    is shown escaped, so every error is exactly one line on stderr."""
    return text.replace("\r", "\\r").replace("\n", "\\n")


def run_command(handler: Callable[[argparse.Namespace], int | None], args: argparse.Namespace) -> int:
    """Run a command handler and map its outcome to an exit code (SIGTERM and SIGINT end it
    through the handler's clean-up: 143 and 130)."""
    previous = signal.getsignal(signal.SIGTERM)
    try:
        signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # not the main thread: signals stay as they are
        previous = None
    try:
        code = handler(args)
        return int(ExitCode.OK if code is None else code)
    except S3OError as exc:
        print(f"error: {one_line(str(exc))}", file=sys.stderr)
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
            import traceback

            traceback.print_exc()
        print(
            f"internal error: {type(exc).__name__}: {one_line(str(exc))} (set S3O_DEBUG=1 for a traceback)",
            file=sys.stderr,
        )
        return int(ExitCode.INTERNAL_ERROR)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


class Parser(argparse.ArgumentParser):
    """argparse that exits with code 2 and exactly one line on stderr on bad usage."""

    def error(self, message: str) -> NoReturn:
        print(f"error: {self.prog}: {one_line(message)} (see {self.prog} --help)", file=sys.stderr)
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
