"""`s3o bench run SUITE`: every backend on every instance, each in its own process.

Each (instance, backend) run is `s3o_compile.bench.measure.run_one` in a fresh spawned worker
(`workers`: one run per process, killed past its deadline plus a grace period, status
`killed`) with an address-space limit (`resource.setrlimit`, inherited by FD's own
subprocesses); the same function is what the Downward Lab experiment (`benchmarks/lab/`)
runs, so the two agree. It measures the solver, not the runner: see `measure` for how
`peak_memory_mb` and `cpu_time_s` are taken. Results: `results.csv`, `report.md`, `time.png`.

results.csv columns (one row per run, Downward Lab-style "properties" flattened to CSV):
instance, family, locations, objects, backend, status, cost, optimal (1 = proven),
wall_time_s, cpu_time_s, peak_memory_mb (the solver's), memory_source (children /
in-process), runner_peak_mb (the worker's own), expanded (FD's expansions, where reported),
valid (1 = validated by UP, empty if not checked).
"""

from __future__ import annotations

import csv
import io
import statistics
from collections.abc import Collection, Sequence
from pathlib import Path
from typing import Any

from s3o_compile.bench.measure import FIELDS
from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.io.output import ensure_folder, write_figure, write_text_atomic

COLUMNS = FIELDS


def run_suite(
    suite: Path,
    backends: Sequence[str],
    timeout: float = 60.0,
    jobs: int = 1,
    memory_mb: int = 4096,
    validate: bool = False,
    out: Path | None = None,
    per_size: int | None = None,
    instances: Sequence[str] | None = None,
    top_k: int | None = None,
) -> list[dict[str, Any]]:
    """Run the suite (or the named `instances`, or the first `per_size` instances of each
    family and size) and write results.csv, report.md, time.png and coverage.png into `out`
    (default: the suite). With `top_k`, each run asks for that many plans (`measure.run_one`)."""
    meta = read_json_file(suite / "instances.json")
    missing = set(instances or ()) - {r["instance"] for r in meta["instances"]}
    if missing or instances == []:
        raise InputError(f"instances: {min(missing, default='')!r} is not an instance of {suite}")
    rows_in = select(meta["instances"], per_size, instances or ())
    work = [(str(suite), row["instance"], b, timeout, validate, top_k) for row in rows_in for b in backends]
    from s3o_compile.bench.workers import run_jobs

    out = out or suite
    ensure_folder(out)
    partial = out / "results.partial.jsonl"
    partial.unlink(missing_ok=True)
    rows = run_jobs(work, {r["instance"]: r for r in rows_in}, jobs, memory_mb, progress=partial)
    write_results(meta, rows, backends, timeout, out)
    partial.unlink(missing_ok=True)
    return rows


def write_results(
    meta: dict[str, Any], rows: list[dict[str, Any]], backends: Sequence[str], timeout: float, out: Path
) -> None:
    """results.csv, report.md, time.png and coverage.png of `rows` (also of a partial run's
    `results.partial.jsonl`: `python -m s3o_compile.bench.run SUITE PARTIAL TIMEOUT BACKENDS...`)."""
    table = io.StringIO(newline="")
    writer = csv.DictWriter(table, fieldnames=COLUMNS, lineterminator="\n", extrasaction="ignore")  # top-k lists
    writer.writeheader()
    writer.writerows(rows)
    write_text_atomic(out / "results.csv", table.getvalue())
    best = {r["instance"]: r["best_known_cost"] for r in meta["instances"]}
    for r in rows:
        if r["cost"] != "" and (best[r["instance"]] is None or r["cost"] < best[r["instance"]]):
            best[r["instance"]] = r["cost"]
    from s3o_compile.bench.report import coverage_plot, extra_sections

    known = {r["instance"]: r for r in meta["instances"]}
    write_text_atomic(out / "report.md", report(rows, best, backends, timeout) + extra_sections(rows, known, backends))
    plot(rows, backends, out / "time.png")
    coverage_plot(rows, backends, timeout, out / "coverage.png")


def size_of(row: dict[str, Any]) -> int:
    """The generator's size of an instance: objects for compiled scenes, else locations."""
    return int(row["objects"] if row["family"] in ("restaurant", "homes") else row["locations"])


def select(
    rows: list[dict[str, Any]],
    per_size: int | None,
    instances: Collection[str] = (),
    families: Collection[str] = (),
    max_locations: int | None = None,
) -> list[dict[str, Any]]:
    """The named `instances` and `families` (empty: all) of at most `max_locations`, the
    first `per_size` of each (family, size) (all if None), in suite order (also Lab's)."""
    rows = [
        r for r in rows if (not instances or r["instance"] in instances) and (not families or r["family"] in families)
    ]
    rows = [r for r in rows if max_locations is None or r["locations"] <= max_locations]
    if per_size is None:
        return rows
    seen: dict[tuple[str, int], int] = {}
    out = []
    for r in rows:
        key = (r["family"], size_of(r))
        seen[key] = seen.get(key, 0) + 1
        if seen[key] <= per_size:
            out.append(r)
    return out


def report(rows: list[dict[str, Any]], best: dict[str, Any], backends: Sequence[str], timeout: float) -> str:
    """The per-size table and the resources table (`best`: kept for callers; ratios are per family)."""
    from s3o_compile.bench.cpuclock import wall_limit_s

    sizes = sorted({(r["family"], r["locations"]) for r in rows})
    lines = [
        f"# Solver comparison\n\nLimit per run: **{timeout:g} s of CPU time** of the solver's process tree (the "
        "worker, its threads and every descendant: FD's translator and search, a UP engine's process), the "
        f"primary limit; a wall-clock safety limit of {wall_limit_s(timeout):g} s stops only starved or hung runs "
        "(status `wall-limit`). Each cell: `plans/proofs of runs` and the mean CPU seconds over all runs (runs "
        "stopped at the limit count with the CPU they used); `-`: not run at that size. Cost ratios are in "
        "the per-family section below.\n",
        "| family | locations | " + " | ".join(f"`{b}`" for b in backends) + " |",
        "|" + "---|" * (2 + len(backends)),
    ]
    for fam, n in sizes:
        cells = [fam, str(n)]
        for b in backends:
            rs = [r for r in rows if r["family"] == fam and r["locations"] == n and r["backend"] == b]
            solved = sum(r["cost"] != "" for r in rs)
            cpu = statistics.fmean(r["cpu_time_s"] for r in rs) if rs else 0.0
            cells.append(f"{solved}/{sum(r['optimal'] for r in rs)} of {len(rs)}, {cpu:.2f} s" if rs else "-")
        lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        "Resources per backend (the solver's own: see `s3o_compile.bench.measure`): peak memory of the "
        "solver process (FD, `up:` engines) or of the solving phase (clingo), CPU time beside wall time; "
        "CPU/wall is the share of a core the runs got (the machine's load). Stops: `timeout` = the backend "
        "stopped itself at the CPU limit (keeping its best plan, if any), `cpu-limit` = the runner stopped it "
        "(no plan), `wall-limit` = starved or hung, `error` = the backend refused or failed.",
        "",
        "| backend | runs | peak MB median | peak MB max | measured as | CPU s total | wall s total | CPU/wall "
        "| timeout | cpu-limit | wall-limit | error |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for b in backends:
        rs = [r for r in rows if r["backend"] == b]
        if rs:
            peaks = [r["peak_memory_mb"] for r in rs]
            cpu, wall = sum(r["cpu_time_s"] for r in rs), sum(r["wall_time_s"] for r in rs)
            n = {k: sum(r["status"] == k for r in rs) for k in ("timeout", "cpu-limit", "wall-limit", "error")}
            lines.append(
                f"| {b} | {len(rs)} | {statistics.median(peaks):.1f} | {max(peaks):.1f} | "
                f"{'/'.join(sorted({r['memory_source'] for r in rs}))} | {cpu:.1f} | {wall:.1f} | "
                f"{cpu / wall if wall else 0:.2f} | {n['timeout']} | {n['cpu-limit']} | {n['wall-limit']} | {n['error']} |"
            )
    return "\n".join(lines) + "\n"


def plot(rows: list[dict[str, Any]], backends: Sequence[str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"] + ["black", "gold", "navy", "lime"]
    for i, b in enumerate(backends):
        colour = colours[i % len(colours)]
        pts = sorted((r["locations"], max(r["cpu_time_s"], 1e-3)) for r in rows if r["backend"] == b)
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=14, label=b, color=colour)
        by: dict[int, list[float]] = {}
        for n, t in pts:
            by.setdefault(n, []).append(t)
        ax.plot(sorted(by), [statistics.median(by[n]) for n in sorted(by)], linewidth=1, color=colour)
    ax.set_yscale("log")
    ax.set_xlabel("locations (start included)")
    ax.set_ylabel("CPU time [s]")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    write_figure(path, fig, metadata={"Software": None})
    plt.close(fig)


if __name__ == "__main__":  # the report of a partial run (results.partial.jsonl)
    import json
    import sys

    suite_arg, partial_arg, timeout_arg, *names = sys.argv[1:]
    done = [json.loads(l) for l in Path(partial_arg).read_text().splitlines() if l.strip()]
    write_results(
        read_json_file(Path(suite_arg) / "instances.json"), done, names, float(timeout_arg), Path(partial_arg).parent
    )
