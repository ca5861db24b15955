"""`s3o`: the umbrella command. Each stage contributes its subcommands through `register`.

The umbrella lives in `s3o_exec` because it is the only package allowed to import all
three stages; every subcommand module imports its heavy dependencies lazily.
"""
from __future__ import annotations

import importlib
import sys

from s3o_compile.cli.common import Parser, run_command, setup_logging

# Every module contributes its subcommands through `register(subparsers)`.
SUBCOMMAND_MODULES = (
    "s3o_compile.cli.scene",
    "s3o_compile.cli.compile",
    "s3o_compile.cli.solve",
    "s3o_compile.cli.bench",
    "s3o_exec.cli_perception",
    "s3o_ground.cli",
    "s3o_exec.cli_exec",
    "s3o_exec.cli_run",
    "s3o_exec.cli_eval",
)


def build_parser() -> Parser:
    from s3o_compile import __version__

    parser = Parser(prog="s3o", description="Symbolic State Space Optimisation for mobile manipulation planning.")
    parser.add_argument("--version", action="version", version=f"s3o {__version__}")
    # Its own dest: a subcommand's `-v` default would otherwise overwrite the count given here.
    parser.add_argument("-v", "--verbose", dest="global_verbose", action="count", default=0,
                        help="log more (-v info, -vv debug); also accepted after the subcommand")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for name in SUBCOMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    args.verbose = max(args.global_verbose, getattr(args, "verbose", 0) or 0)
    setup_logging(args.verbose)
    return run_command(args.handler, args)


if __name__ == "__main__":
    sys.exit(main())
