"""Run every `benchmarks/bench_*.py` module's `main()`, or the ones named on the command line."""

from __future__ import annotations

import importlib
import pkgutil
import sys
from pathlib import Path


def available() -> list[str]:
    """Benchmark names (`bench_maps.py` -> `maps`), sorted."""
    modules = pkgutil.iter_modules([str(Path(__file__).parent)])
    return sorted(m.name[len("bench_") :] for m in modules if m.name.startswith("bench_"))


def main(argv: list[str] | None = None) -> int:
    names = sys.argv[1:] if argv is None else argv
    known = available()
    unknown = [n for n in names if n not in known]
    if unknown:
        print(f"unknown benchmark(s): {', '.join(unknown)} (available: {', '.join(known)})", file=sys.stderr)
        return 2
    status = 0
    for name in names or known:
        module = importlib.import_module(f"benchmarks.bench_{name}")
        status = max(status, int(module.main([]) or 0))
    return status


if __name__ == "__main__":
    sys.exit(main())
