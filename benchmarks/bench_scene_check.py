"""Scene validation on large legal inputs (issue 16): `s3o scene check` on a legal
5,000-table scene within 2 s as a whole command, and `s3o scene generate --objects 60`
refused well under a second (exit 2) instead of after 33 s.

The scenes are synthetic grids (100 m x 100 m, tables on a 1.35 m pitch, one object on each
table, an unmapped chair beside every tenth table), so every table-overlap and
point-in-table test runs over thousands of boxes. Times: the whole command from a shell
(median of `--repeats`, start-up included) and in-process `load_scene` (best of the repeats).

`python -m benchmarks scene_check [--tables 500,1000,5000] [--repeats 3]`
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from benchmarks.harness import command, table, timed, write
from s3o_compile.scene import load_scene

CHECK_TARGET_S = 2.0
GENERATE_TARGET_S = 1.0
PITCH = 1.35  # m between table centres
SIDE = 100.0  # m, the largest square workspace the format allows (1e4 m^2)


def grid_scene(n_tables: int) -> dict[str, Any]:
    """A legal scene with `n_tables` 0.8 m tables (yaw 0 or a slight turn) on a grid."""
    per_row = int((SIDE - 2.0) // PITCH)
    if n_tables > per_row * per_row:
        raise ValueError(f"at most {per_row * per_row} tables fit")
    tables, objects, obstacles = [], [], []
    for i in range(n_tables):
        r, c = divmod(i, per_row)
        x, y = round(1.5 + c * PITCH, 3), round(1.5 + r * PITCH, 3)
        tables.append({"id": f"t{i}", "center": [x, y], "size": [0.8, 0.6], "yaw": 0.1 * (i % 3), "height": 0.75})
        objects.append({"id": f"o{i}", "position": [x + 0.1, y]})
        if i % 10 == 0:
            obstacles.append(
                {
                    "id": f"c{i}",
                    "center": [round(x + 0.7, 3), round(y + 0.7, 3)],
                    "size": [0.2, 0.2],
                    "yaw": 0.0,
                    "height": 0.9,
                }
            )
    return {
        "format": "s3o-scene/1",
        "name": f"grid-{n_tables}",
        "workspace": {"min": [0, 0], "max": [SIDE, SIDE]},
        "robot": {"start": [0.5, 0.5, 0.0]},
        "tables": tables,
        "obstacles": obstacles,
        "objects": objects,
    }


def _shell(argv: list[str]) -> tuple[float, int, str, float]:
    """Wall seconds, exit code, output line and CPU seconds (user + system) of one command."""
    wall, cpu, proc = command(argv)
    return wall, proc.returncode, (proc.stderr or proc.stdout).strip(), cpu


def _s3o() -> list[str]:
    exe = Path(sys.executable).with_name("s3o")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "s3o_exec.cli"]


def measure_check(n_tables: int, repeats: int, folder: Path) -> dict[str, Any]:
    path = folder / f"grid-{n_tables}.json"
    path.write_text(json.dumps(grid_scene(n_tables)))
    shell = [_shell([*_s3o(), "scene", "check", str(path)]) for _ in range(repeats)]
    codes = {s[1] for s in shell}
    inproc, cpu = [], []
    for _ in range(repeats):
        wall, cpu_s, _ = timed(load_scene, path)
        inproc.append(wall)
        cpu.append(cpu_s)
    return {
        "tables": n_tables,
        "objects": n_tables,
        "obstacles": (n_tables + 9) // 10,
        "bytes": path.stat().st_size,
        "exit_codes": sorted(codes),
        "command_s": round(statistics.median(s[0] for s in shell), 3),
        "command_cpu_s": round(statistics.median(s[3] for s in shell), 3),
        "in_process_s": round(min(inproc), 3),
        "in_process_cpu_s": round(min(cpu), 3),
    }


def measure_generate(repeats: int, folder: Path) -> dict[str, Any]:
    out = folder / "gen.json"
    shell = [
        _shell([*_s3o(), "scene", "generate", "--seed", "1", "--objects", "60", "--out", str(out)])
        for _ in range(repeats)
    ]
    from s3o_compile.errors import InputError
    from s3o_compile.scene.generator import generate_restaurant

    inproc = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        try:
            generate_restaurant(1, 60)
        except InputError:
            pass
        inproc.append(time.perf_counter() - t0)
    return {
        "objects": 60,
        "exit_codes": sorted({s[1] for s in shell}),
        "message": shell[0][2],
        "command_s": round(statistics.median(s[0] for s in shell), 3),
        "command_cpu_s": round(statistics.median(s[3] for s in shell), 3),
        "in_process_s": round(min(inproc), 4),
        "wrote_file": out.exists(),
    }


REPEATS = 3
QUICK = {"tables": "500", "repeats": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--tables", default="500,1000,5000", help="comma-separated table counts")


def run(args: argparse.Namespace) -> int:
    counts = [int(v) for v in args.tables.split(",") if v]
    with tempfile.TemporaryDirectory(prefix="s3o-bench-") as tmp:
        rows = [measure_check(n, args.repeats, Path(tmp)) for n in counts]
        gen = measure_generate(args.repeats, Path(tmp))
    cols = ("tables", "objects", "obstacles", "bytes", "exit_codes", "command_s", "command_cpu_s")
    table(
        cols + ("in_process_s", "in_process_cpu_s"),
        ([r[c] for c in cols + ("in_process_s", "in_process_cpu_s")] for r in rows),
    )
    print(
        f"s3o scene generate --objects 60: exit {gen['exit_codes']}, {gen['command_s']:.3f} s as a command "
        f"({gen['command_cpu_s']:.3f} s cpu), "
        f"{gen['in_process_s'] * 1000:.1f} ms in-process ({gen['message']})"
    )
    largest = max(rows, key=lambda r: r["tables"])
    ok = (
        largest["command_s"] <= CHECK_TARGET_S
        and largest["exit_codes"] == [0]
        and gen["exit_codes"] == [2]
        and gen["command_s"] <= GENERATE_TARGET_S
    )
    print(
        f"target: {largest['tables']} tables within {CHECK_TARGET_S:g} s as a command: "
        f"{'met' if largest['command_s'] <= CHECK_TARGET_S else 'MISSED'}"
    )
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs (wall times grow with it; cpu times do not)")
    doc = {
        "benchmark": "scene_check",
        "targets": {"check_s": CHECK_TARGET_S, "generate_fail_s": GENERATE_TARGET_S},
        "check": rows,
        "generate_60": gen,
        "met": ok,
    }
    write(args.out, doc)
    return 0
