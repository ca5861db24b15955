"""The one harness of the benchmarks: the machine record, the CPU clock, tables, results.

A benchmark is a module `benchmarks/bench_<name>.py` with `run(args) -> int` (0 when every
target is met) and, optionally, `options(parser)` for its own options, `QUICK` (the option
defaults of a smoke run, applied by `--quick`) and `REPEATS` (the default of `--repeats`,
for a benchmark that repeats its measurements). `python -m benchmarks NAME [options]` builds
its parser here: every benchmark has `--out` (default `benchmarks/results/<name>.json`;
with `--quick`, `benchmarks/results/quick/<name>.json`, git-ignored) and `--quick`.

Results are written by `write`: sorted-key JSON (`dump_json`: same numbers, same bytes) with
one machine record (`machine()`) beside the benchmark's own document. CPU time is
`s3o_compile.bench.cpuclock.cpu_s` (this process and its reaped children), the clock the
suite runner uses too.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import pkgutil
import platform
import statistics
import subprocess
import tempfile
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from s3o_compile.bench.cpuclock import cpu_s
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
RESULTS = HERE / "results"


def available() -> list[str]:
    """Benchmark names (`bench_maps.py` -> `maps`), sorted."""
    modules = pkgutil.iter_modules([str(HERE)])
    return sorted(m.name[len("bench_") :] for m in modules if m.name.startswith("bench_"))


def load(name: str) -> ModuleType:
    return importlib.import_module(f"benchmarks.bench_{name}")


def parser(name: str, module: ModuleType) -> argparse.ArgumentParser:
    """The benchmark's parser: the shared options, then the module's own."""
    doc = module.__doc__ or name
    p = argparse.ArgumentParser(
        prog=f"python -m benchmarks {name}",
        description=doc.split("\n\n")[0],
        epilog="\n\n".join(doc.split("\n\n")[1:]) or None,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    quick = getattr(module, "QUICK", {})
    smoke = " ".join(f"--{k.replace('_', '-')} {v}" for k, v in quick.items())
    p.add_argument("--out", type=Path, default=None, help=f"result JSON (default {RESULTS.name}/{name}.json)")
    p.add_argument("--quick", action="store_true", help=f"a smoke run ({smoke or 'the defaults'}), short of targets")
    if hasattr(module, "REPEATS"):
        p.add_argument(
            "--repeats", type=int, default=module.REPEATS, help=f"runs per measurement (default {module.REPEATS})"
        )
    if hasattr(module, "options"):
        module.options(p)
    return p


def parse(name: str, module: ModuleType, argv: Sequence[str]) -> argparse.Namespace:
    p = parser(name, module)
    args = p.parse_args(list(argv))
    if args.quick:  # the smoke run's defaults; options given explicitly still win
        p.set_defaults(**getattr(module, "QUICK", {}))
        args = p.parse_args(list(argv))
    if args.out is None:
        args.out = RESULTS / ("quick" if args.quick else "") / f"{name}.json"
    return args


def run(name: str, argv: Sequence[str] = ()) -> int:
    module = load(name)
    return int(module.run(parse(name, module, argv)) or 0)


def machine() -> dict[str, Any]:
    """The machine record of every result: cores, 1-minute load, platform, Python."""
    return {
        "cpus": os.cpu_count(),
        "load_1min": round(os.getloadavg()[0], 2),
        "platform": platform.platform(),
        "python": platform.python_version(),
    }


def write(out: Path, doc: dict[str, Any]) -> Path:
    """`doc` with the machine record (load at the end of the run) as sorted-key JSON at `out`
    (through `json` first, so that every key is a string and sorts as one)."""
    write_text_atomic(out, dump_json(json.loads(json.dumps({**doc, "machine": machine()}))))
    print(f"wrote {out}")
    return out


def cell(v: Any) -> str:
    """A table cell: floats with 3 decimals (4 below 0.1), None as `-`."""
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4f}" if abs(v) < 0.1 else f"{v:.3f}"
    return str(v)


class Table:
    """A Markdown table printed as it grows (a long benchmark shows each row when measured)."""

    def __init__(self, *header: str) -> None:
        print("| " + " | ".join(header) + " |\n|" + "---|" * len(header), flush=True)

    def add(self, *values: Any) -> None:
        print("| " + " | ".join(cell(v) for v in values) + " |", flush=True)


def table(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
    """Print a Markdown table of `rows`."""
    t = Table(*header)
    for row in rows:
        t.add(*row)


def span(text: str) -> list[int]:
    """`3`, `0-4` or `1,3,5-7` -> the integers, in order."""
    out: list[int] = []
    for part in (p for p in text.split(",") if p):
        lo, _, hi = part.partition("-")
        out += list(range(int(lo), int(hi or lo) + 1))
    return out


def timed(fn: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[float, float, Any]:
    """(wall s, CPU s of this process and its children, result) of `fn(*args, **kwargs)`."""
    w0, c0 = time.perf_counter(), cpu_s()
    result = fn(*args, **kwargs)
    return time.perf_counter() - w0, cpu_s() - c0, result


def command(
    argv: Sequence[str], cwd: Path | None = None, env: dict[str, str] | None = None
) -> tuple[float, float, subprocess.CompletedProcess[str]]:
    """(wall s, CPU s, result) of one run of `argv` as a fresh process: the wall time from
    spawn to exit, the CPU of it and its children (what it costs on an idle machine)."""
    c0, w0 = cpu_s(children_only=True), time.perf_counter()
    proc = subprocess.run(list(argv), cwd=cwd, env=env, capture_output=True, text=True, check=False)
    return time.perf_counter() - w0, cpu_s(children_only=True) - c0, proc


def waited(argv: Sequence[str], timeout: float = 900.0) -> tuple[float, Any, int, str]:
    """(wall s, `os.wait4` resource usage of the child alone: CPU in ru_utime + ru_stime, peak
    RSS in ru_maxrss KiB, exit code, stderr) of one command; killed after `timeout` s of wall."""
    t0 = time.perf_counter()
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(list(argv), stdout=subprocess.DEVNULL, stderr=err)
        deadline = time.monotonic() + timeout
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > deadline:
                proc.kill()
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.01)
        proc.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        text = err.read().decode(errors="replace")
    return time.perf_counter() - t0, usage, proc.returncode, text


def spread(runs: Sequence[tuple[float, float]]) -> dict[str, Any]:
    """Median, min and max wall time and median CPU time of (wall, CPU) runs."""
    walls, cpus = [w for w, _ in runs], [c for _, c in runs]
    return {
        "median_s": statistics.median(walls),
        "min_s": min(walls),
        "max_s": max(walls),
        "cpu_median_s": statistics.median(cpus),
        "runs": len(runs),
    }


def best_of(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """Fastest wall time of `repeats` calls (the least disturbed by other load) and the last result."""
    best, result = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t0)
    return best, result
