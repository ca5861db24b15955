"""The scaling table (issue 14, acceptance): generated homes of 5 / 10 / 20 / 30 / 60 objects
through every stage: compile, solve per backend, ground, execute; CPU and wall time.

Per size (home seed `--seed`), in this process, one stage after the other:

* compile: `compile_scene` (learned Fea^m, S3O state spaces) into a temporary folder;
* solve: each backend of `BACKENDS` on the top partition `k1` (one plan, `--timeout` s):
  clingo, Fast Downward's default optimal configuration (`fd`), LAMA's first plan
  (`fd:lama-first`), the exact MILP (`milp`), and `exhaustive` where it applies (at most 9 goal locations); status
  and cost; CPU includes the solver's child processes (FD);
* ground: S3O-GROP* on the compiled folder, `--iterations` iterations on one worker, one
  plan per state space from the grounding backend (exhaustive where every partition allows
  it, otherwise fd:lama-first); its symbolic part is timed separately and subtracted;
* execute: the plan in the DART executor (faithful profile, seed 0): completion, the
  simulated execution time, and the simulation's own CPU and wall time.

Writes `--out` (JSON) and `--figure` (PNG: CPU seconds per stage against objects). The
machine is 2 cores shared with other users while it ran: wall times are inflated by their
load (recorded at start and end); CPU times are this process's and its children's.

`python -m benchmarks scaling [--sizes 5,10,20,30,60] [--seed 0] [--timeout 60] [--iterations 4]`
(the figure: `--out` with .png, or `--figure`)
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path
from typing import Any

from benchmarks.harness import Table, span, timed, write

SIZES = (5, 10, 20, 30, 60)
BACKENDS = ("clingo", "fd", "fd:lama-first", "milp", "exhaustive")
GROUND_BACKEND = "fd:lama-first"  # when a partition has more goal locations than exhaustive takes


def goal_locations(task: Any) -> int:
    return len({l for _, l in task.placement})


def one_size(objects: int, seed: int, timeout: float, iterations: int, tmp: Path) -> dict[str, Any]:
    from s3o_compile.backends import get_backend
    from s3o_compile.backends.exhaustive import MAX_LOCATIONS
    from s3o_compile.compiler import compile_scene
    from s3o_compile.scene.home import generate_home
    from s3o_exec.executor import ExecConfig, Executor
    from s3o_exec.profile import get_profile
    from s3o_ground.context import GroundingContext
    from s3o_ground.tamp import plan_tamp, task_sequences

    scene = generate_home(seed, objects)
    row: dict[str, Any] = {"objects": objects, "seed": seed, "scene": scene.name}
    row["compile_wall_s"], row["compile_cpu_s"], folder = timed(compile_scene, scene, tmp / f"h{objects}", force=True)
    ctx = GroundingContext.load(folder)
    top = ctx.spaces[0]
    row["locations"] = goal_locations(top.task)
    row["partitions"] = len(ctx.spaces)
    solve: dict[str, Any] = {}
    for name in BACKENDS:
        if name == "exhaustive" and row["locations"] > MAX_LOCATIONS:
            solve[name] = {"status": "not-applicable"}
            continue
        backend = get_backend(name)
        wall, cpu, plans = timed(backend.plans, top.folder, 1, timeout)
        plan = plans[0]
        solve[name] = {"status": str(plan.status), "cost": plan.cost, "cpu_s": cpu, "wall_s": wall}
    row["solve"] = solve
    small = all(goal_locations(s.task) <= MAX_LOCATIONS for s in ctx.spaces)
    row["ground_backend"] = "exhaustive" if small else GROUND_BACKEND
    sym_wall, sym_cpu, _ = timed(task_sequences, ctx, row["ground_backend"], 1, timeout)
    wall, cpu, (plan, _) = timed(
        plan_tamp,
        ctx,
        "s3o-grop*",
        backend=row["ground_backend"],
        n_plans=1,
        iterations=iterations,
        workers=1,
        timeout_s=timeout,
    )
    row.update(
        ground_symbolic_cpu_s=sym_cpu,
        ground_cpu_s=max(cpu - sym_cpu, 0.0),
        ground_wall_s=max(wall - sym_wall, 0.0),
        utility=plan.utility,
        gotos=plan.gotos,
        expected_collected=plan.expected_collected,
    )
    executor = Executor(scene, ExecConfig(profile=get_profile("faithful")))
    row["execute_wall_s"], row["execute_cpu_s"], (result, _) = timed(executor.run, plan.steps, seed=0)
    row.update(completion=result.completion, execution_time_s=result.execution_time_s)
    return row


def figure(rows: list[dict[str, Any]], path: Path, machine: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = [r["objects"] for r in rows]
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    ax.plot(x, [r["compile_cpu_s"] for r in rows], "o-", label="compile")
    for name, marker in zip(BACKENDS, "sD^ov"):
        pts = [(r["objects"], r["solve"][name]) for r in rows if "cpu_s" in r["solve"][name]]
        if not pts:
            continue
        bad = [(n, s["cpu_s"]) for n, s in pts if s["status"] not in ("solved-optimal", "solved")]
        line = ax.plot([n for n, _ in pts], [s["cpu_s"] for _, s in pts], marker + "--", label=f"solve {name}")
        if bad:
            ax.plot(*zip(*bad), "x", color=line[0].get_color(), markersize=12, mew=2)
    ax.plot(x, [r["ground_cpu_s"] for r in rows], "P-", label="ground (S3O-GROP*)")
    ax.plot(x, [r["execute_cpu_s"] for r in rows], "*-", label="execute (DART)")
    ax.set_yscale("log")
    ax.set_xlabel("objects (generated home)")
    ax.set_ylabel("CPU seconds")
    ax.set_title(f"Scaling per stage (x: timeout / no plan)\n{machine}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


QUICK = {"sizes": "5", "timeout": 10.0, "iterations": 1}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sizes", default=",".join(map(str, SIZES)))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--timeout", type=float, default=60.0)
    p.add_argument("--iterations", type=int, default=4)
    p.add_argument("--figure", type=Path, default=None, help="PNG (default: --out with .png)")


def run(args: argparse.Namespace) -> int:
    load0 = os.getloadavg()[0]
    rows = []
    out = Table("objects", "locs", "compile", *(f"{b} CPU s/status" for b in BACKENDS), "ground", "execute", "compl")
    with tempfile.TemporaryDirectory(prefix="s3o-scaling-") as tmp:
        for n in span(args.sizes):
            r = one_size(n, args.seed, args.timeout, args.iterations, Path(tmp))
            rows.append(r)
            solve = [r["solve"][b] for b in BACKENDS]
            cells = [f"{s['cpu_s']:.2f}/{s['status'][:10]}" if "cpu_s" in s else None for s in solve]
            out.add(
                n, r["locations"], r["compile_cpu_s"], *cells, r["ground_cpu_s"], r["execute_cpu_s"], r["completion"]
            )
    load1 = os.getloadavg()[0]
    machine = f"{os.cpu_count()} cores, shared (load {load0:.0f} at start, {load1:.0f} at end)"
    figure(rows, args.figure or args.out.with_suffix(".png"), machine)
    doc = {"benchmark": "scaling", "seed": args.seed, "timeout_s": args.timeout, "iterations": args.iterations}
    write(args.out, {**doc, "load_1min_at_start": round(load0, 2), "rows": rows})
    return 0
