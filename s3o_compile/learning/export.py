"""`python -m s3o_compile.learning.export [WEIGHTS] [--out FILE.onnx]`: export FCN weights to ONNX.

Run once whenever `weights/fcn.pt` changes (needs torch and the `onnx` package, both for
development only); commit `fcn.onnx` and `fcn.onnx.json` and copy the printed sha256 into
`weights/MODEL_CARD.md`. Compiling then runs the network with OpenCV's dnn module.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from s3o_compile.cli.common import Parser, cli_main
from s3o_compile.learning import DEFAULT_ONNX, DEFAULT_WEIGHTS


def cmd_export(args: argparse.Namespace) -> int:
    from s3o_compile.learning.fcn import export_onnx

    out = args.out or (DEFAULT_ONNX if args.weights == DEFAULT_WEIGHTS else Path(args.weights).with_suffix(".onnx"))
    card = export_onnx(args.weights, out)
    print(
        f"{out}: sha256 {card['onnx_sha256']} (from {card['source']} sha256 {card['source_sha256']}, opset {card['opset']})"
    )
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = Parser(
        prog="python -m s3o_compile.learning.export",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "weights",
        type=Path,
        nargs="?",
        default=DEFAULT_WEIGHTS,
        help="s3o-fcn/1 weight file (default: the shipped one)",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="ONNX file to write (default: next to the weights; the shipped one for the shipped weights)",
    )
    return cli_main(parser, argv, cmd_export)


if __name__ == "__main__":
    sys.exit(main())
