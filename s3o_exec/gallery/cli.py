"""`s3o gallery DOMAINS... --out DIR [--cache DIR] [--no-execute]`: the static gallery site of
compiled scene folders (each DOMAINS is a compiled folder, or a folder of them).

Each kept partition is solved with clingo and fd:seq-opt-lmcut and the scene is grounded
(s3o-grop, 3 iterations, seed 0) and executed once in DART; `--cache DIR` keeps those
records (`DIR/<scene>.json`) and reuses them while the folder's manifest is unchanged. The
pages show statuses and costs; solver wall times only with `--times` (measured, so that site
is not byte-reproducible).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from s3o_compile.cli.common import Parser
from s3o_compile.errors import InputError


def compiled_folders(paths: list[Path]) -> list[Path]:
    """Each path itself when it holds a manifest.json, else its children that do (sorted)."""
    out: list[Path] = []
    for p in paths:
        if (p / "manifest.json").is_file():
            out.append(p)
        elif p.is_dir():
            found = sorted(c for c in p.iterdir() if (c / "manifest.json").is_file())
            if not found:
                raise InputError(f"{p}: no compiled scene folder (manifest.json) in it")
            out.extend(found)
        else:
            raise InputError(f"{p}: no such folder")
    names = [f.name for f in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"DOMAINS: two folders named {dup[0]}")
    return out


def build_gallery(
    folders: list[Path], out: Path, cache: Path | None = None, execute: bool = True, times: bool = False
) -> dict[str, int]:
    """Solve, execute (or read the cached records) and write the site; file sizes in bytes."""
    from s3o_exec.gallery.runs import load_record
    from s3o_exec.gallery.site import write_site

    pages = [(f, load_record(f, cache, execute, times)) for f in folders]
    return write_site(pages, out)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("domains", type=Path, nargs="+", help="compiled scene folders (or folders of them)")
    parser.add_argument("--out", type=Path, required=True, help="site folder to write (replaced)")
    parser.add_argument("--cache", type=Path, default=None, help="folder of run records to reuse and update")
    parser.add_argument("--no-execute", dest="execute", action="store_false", help="solve only, no execution")
    parser.add_argument(
        "--times",
        action="store_true",
        help="show the solvers' measured wall times (the site is then not reproducible; no cache)",
    )
    parser.add_argument("-v", "--verbose", action="count", default=0)


def register(subparsers: argparse._SubParsersAction) -> None:
    """Mount as `s3o gallery` in the umbrella command."""
    parser = subparsers.add_parser("gallery", help="a static HTML gallery of compiled scenes (partitions, runs)")
    add_arguments(parser)
    parser.set_defaults(handler=cmd_gallery)


def cmd_gallery(args: argparse.Namespace) -> int:
    folders = compiled_folders(args.domains)
    sizes = build_gallery(folders, args.out, args.cache, args.execute, args.times)
    for name, size in sizes.items():
        print(f"{args.out / name}: {size / 1024:.0f} KiB")
    return 0


def main(argv: list[str] | None = None) -> int:
    from s3o_compile.cli.common import cli_main

    parser = Parser(prog="s3o gallery", description=__doc__.splitlines()[0])
    add_arguments(parser)
    return cli_main(parser, argv, cmd_gallery)
