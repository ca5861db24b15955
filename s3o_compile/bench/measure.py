"""One benchmark run, measured: one backend on one suite instance, in the calling process.

The one code path behind both runners: `s3o bench run` calls `run_one` in a fresh worker
process per run (spawned, one task per process), and the Downward Lab experiment in
`benchmarks/lab/` calls it as `python -m s3o_compile.bench.measure` under Lab's own time and
memory limits. So the two agree on status and cost by construction, and on times up to noise.

The solver is measured, not the runner:
- `peak_memory_mb`, for a backend that runs its solver as a subprocess (Fast Downward, every
  `up:` engine): the largest peak resident set (`VmHWM`) among this process's descendants,
  sampled from /proc every 10 ms (`peak_process` names the process: FD's `downward` search,
  its Python translator, ...). `getrusage(RUSAGE_CHILDREN).ru_maxrss` cannot be used: Linux
  carries the parent's resident set into a forked child's `ru_maxrss` across exec, so it reads
  the runner's floor. For an in-process solver (milp, `up:tamer`): the peak RSS is reset
  (`/proc/self/clear_refs`) just before the solve call, and the figure is the growth of
  `VmHWM` over the resident size at that moment (grounding and solving; interpreter and
  imports excluded). For a solver in a forked child that does not exec (clingo, through
  `backends.forked`): the child's peak (sampled, or `ru_maxrss` if it was too short to
  sample) or this process's peak, whichever is larger (clingo grounds here and solves there),
  less the resident size at the call, `forked-child`. `memory_source` says which; `runner_peak_mb` is the worker's own `VmHWM` during the call.
- `cpu_time_s`: user + system time of this process and its descendants during the call
  (reaped ones from `getrusage`, or the sampled /proc times where more: a killed FD search);
  `wall_time_s`: the real wall time of the solve call.

With `cpu_clock` (the bench workers, Lab's `--cpu-clock`) the backend's timeout is CPU time of
this process tree (`cpuclock`): the limit measures the solver, not the machine's load.

The instance runs on exactly the suite's files: `domain.pddl`, `pNN.pddl`, `domain.lp`,
`pNN.lp` and the two JSON files are copied into a temporary partition folder.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import sys
import tempfile
import threading
from pathlib import Path
from typing import Any

from s3o_compile.bench.cpuclock import children, cpu_s, proc_cpu_s, status_kb

FIELDS = (
    "instance",
    "family",
    "locations",
    "objects",
    "backend",
    "status",
    "cost",
    "optimal",
    "wall_time_s",
    "cpu_time_s",
    "peak_memory_mb",
    "memory_source",
    "peak_process",
    "runner_peak_mb",
    "expanded",
    "valid",
)


def _cmdline(pid: int | str) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


class TreeSampler(threading.Thread):
    """Samples the peak resident set (VmHWM, monotone per process) of every descendant of
    this process until stopped: {pid: (peak KiB, command name)}, and each one's own CPU seconds
    (`cpu`: a process killed with its parent is reaped by init, and its CPU never reaches this
    process's `RUSAGE_CHILDREN`). A monitor, not parallel work."""

    def __init__(self, interval_s: float = 0.01) -> None:
        super().__init__(daemon=True)
        self.interval_s = interval_s
        self.peaks: dict[int, tuple[int, str]] = {}  # pid -> (high-water mark, command)
        self.cpu: dict[int, float] = {}  # pid -> its own utime + stime, last seen
        self.forked = 0  # the largest VmHWM (KiB) of a forked child that did not exec (clingo's solver)
        self._own = _cmdline("self")
        self._stop_event = threading.Event()

    def sample(self) -> None:
        todo = children(os.getpid())
        while todo:
            pid = todo.pop()
            todo += children(pid)
            self.cpu[pid] = max(self.cpu.get(pid, 0.0), proc_cpu_s(pid, reaped=False))
            if _cmdline(pid) == self._own:  # forked, not (yet) exec'd: its memory starts as this process's
                self.forked = max(self.forked, status_kb(pid, "VmHWM"))
                continue
            hwm = status_kb(pid, "VmHWM")
            if hwm:
                try:
                    comm = Path(f"/proc/{pid}/comm").read_text().strip()
                except OSError:
                    comm = "?"
                if hwm > self.peaks.get(pid, (0, ""))[0]:
                    self.peaks[pid] = (hwm, comm)

    def run(self) -> None:
        while not self._stop_event.wait(self.interval_s):
            self.sample()

    def stop(self) -> tuple[int, str]:
        """Stop and return the largest (peak KiB, command name), (0, "") if none was seen."""
        self._stop_event.set()
        self.join()
        return max(self.peaks.values(), default=(0, ""))


def _reset_peak_rss() -> bool:
    try:
        Path("/proc/self/clear_refs").write_text("5")  # resets VmHWM to the current RSS (Linux >= 4.0)
        return True
    except OSError:
        return False


def _children_maxrss_kb() -> int:
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss


def instance_folder(suite: Path, instance: str, dest: Path) -> Path:
    """A partition folder in `dest` holding the suite's own files of `instance` (family/pNN)."""
    family, _, stem = instance.partition("/")
    src = suite / family
    for name, target in (
        ("domain.pddl", "domain.pddl"),
        ("domain.lp", "domain.lp"),
        (f"{stem}.pddl", "problem.pddl"),
        (f"{stem}.lp", "problem.lp"),
        (f"{stem}.names.json", "names.json"),
        (f"{stem}.task.json", "task.json"),
    ):
        shutil.copyfile(src / name, dest / target)
    return dest


def run_one(
    suite: Path,
    instance: str,
    backend_name: str,
    timeout: float,
    validate: bool = False,
    cpu_clock: bool = False,
    top_k: int | None = None,
) -> dict[str, Any]:
    """Solve `instance` of `suite` with `backend_name` and return its measured row (FIELDS);
    with `cpu_clock`, `timeout` is CPU seconds of this process tree (call it in a process of
    its own: the clock replaces `time.perf_counter` and `time.monotonic` for good). With
    `top_k`, the call is `plans(top_k)`: the row is its first plan's, plus `top_k` and
    `plan_costs` (the costs of the plans returned within the limit, in order)."""
    from s3o_compile.backends import ERROR, SOLVED_OPTIMAL, TIMEOUT, SymbolicPlan
    from s3o_compile.bench import cpuclock
    from s3o_compile.bench.solvers import bench_backend

    backend = bench_backend(backend_name)  # imports the solver package before the baseline
    if cpu_clock:
        cpuclock.install()
        timeout = cpuclock.solve_timeout(backend_name, timeout)
    with tempfile.TemporaryDirectory(prefix="s3o-run-") as tmp:
        folder = instance_folder(Path(suite), instance, Path(tmp))
        task = json.loads((folder / "task.json").read_text())
        all0, kids0, maxrss0 = cpu_s(), cpu_s(children_only=True), _children_maxrss_kb()
        _reset_peak_rss()
        rss0 = status_kb("self", "VmRSS")
        sampler = TreeSampler()
        sampler.start()
        t0 = cpuclock.wall()
        plans: list[SymbolicPlan] = []
        try:
            if top_k is None:
                plan = backend.solve(folder, timeout)
            else:
                plans = backend.plans(folder, top_k, timeout)
                plan = plans[0] if plans else SymbolicPlan(TIMEOUT, backend=backend_name)
        except Exception as exc:  # noqa: BLE001 - a crashing backend is a result, not a stop
            plan = SymbolicPlan(ERROR, wall_time_s=cpuclock.wall() - t0, backend=backend_name, log=str(exc))
        wall = cpuclock.wall() - t0
        all1, kids1, maxrss1 = cpu_s(), cpu_s(children_only=True), _children_maxrss_kb()
        child_kb, child_name = sampler.stop()
        hwm = status_kb("self", "VmHWM")
        valid: Any = ""
        if validate and plan.steps:
            from s3o_compile.backends.up_backend import validate as up_validate

            ok, cost, _ = up_validate(folder, plan.steps)
            valid = int(ok and cost == plan.cost)
    if child_kb:
        peak_kb, source = child_kb, "children"
    elif sampler.forked or maxrss1 > maxrss0 or kids1 > kids0:
        # a forked solver (backends.forked) or a child too short to sample: its peak counts the
        # resident set it inherited at the fork (about `rss0`), so the solver's is the growth
        # (clingo grounds in this process and solves in the child: the larger growth of the two)
        peak_kb, source, child_name = max(0, max(sampler.forked, maxrss1, hwm) - rss0), "forked-child", ""
    else:
        peak_kb, source = max(0, hwm - rss0), "in-process"
    expanded = plan.stats.get("expanded") if isinstance(plan.stats, dict) else None
    extra = {} if top_k is None else {"top_k": top_k, "plan_costs": [p.cost for p in plans if p.cost is not None]}
    return extra | {
        "instance": instance,
        "family": instance.split("/")[0],
        "locations": len(task["locations"]),
        "objects": len(task["placement"]),
        "backend": backend_name,
        "status": str(plan.status),
        "cost": "" if plan.cost is None else plan.cost,
        "optimal": int(plan.status == SOLVED_OPTIMAL),
        "wall_time_s": round(wall, 4),
        "cpu_time_s": round((all1 - kids1) - (all0 - kids0) + max(kids1 - kids0, sum(sampler.cpu.values())), 4),
        "peak_memory_mb": round(peak_kb / 1024, 1),
        "memory_source": source,
        "peak_process": child_name if source != "in-process" else "",
        "runner_peak_mb": round(hwm / 1024, 1),
        "expanded": "" if expanded is None else expanded,
        "valid": valid,
    }


def main(argv: list[str] | None = None) -> int:
    """`python -m s3o_compile.bench.measure SUITE INSTANCE BACKEND`: one run, its row as JSON."""
    ap = argparse.ArgumentParser(prog="python -m s3o_compile.bench.measure", description=main.__doc__)
    ap.add_argument("suite", type=Path)
    ap.add_argument("instance", help="family/pNN, as in instances.json")
    ap.add_argument("backend")
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--validate", action="store_true")
    ap.add_argument(
        "--cpu-clock", action="store_true", help="--timeout is CPU seconds of the solver's process tree (not wall)"
    )
    ap.add_argument("--top-k", type=int, default=None, help="ask for this many plans (the row gains plan_costs)")
    ap.add_argument("--out", type=Path, default=None, help="write the row here (default: stdout)")
    args = ap.parse_args(argv)
    if not (args.suite / args.instance.partition("/")[0] / f"{args.instance.partition('/')[2]}.task.json").is_file():
        print(f"error: instance: {args.instance!r} is not in {args.suite}", file=sys.stderr)
        return 2
    row = run_one(args.suite, args.instance, args.backend, args.timeout, args.validate, args.cpu_clock, args.top_k)
    text = json.dumps(row, sort_keys=True, indent=2) + "\n"
    if args.out:
        args.out.write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
