"""`python -m benchmarks NAME [options]`: one benchmark (`NAME --help` for its options);
`python -m benchmarks` alone: every benchmark with its defaults (`make bench`)."""

from __future__ import annotations

import sys

from benchmarks.harness import available, run


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    known = available()
    if args and args[0] in ("-h", "--help"):
        print(f"usage: python -m benchmarks [NAME [options]]\n\nbenchmarks: {', '.join(known)}")
        return 0
    if args and args[0] not in known:
        print(f"unknown benchmark: {args[0]} (available: {', '.join(known)})", file=sys.stderr)
        return 2
    if args:
        return run(args[0], args[1:])
    return max(run(name) for name in known)


if __name__ == "__main__":
    sys.exit(main())
