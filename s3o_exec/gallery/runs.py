"""What the gallery shows of a scene besides its compiled files: each kept partition solved
by the symbolic backends, and one grounded plan executed in DART, as a JSON record.

The record is what a page needs and nothing measured: statuses and costs (no wall times,
so the same folder gives the same record), the plan's steps, the result's events and the
executed base path as a timed track. The executor logs its path without times; the track
takes the times of the events that carry a pose (`goto` starts, `arrived`, `sensed`,
`blocked`, ...) and spreads each interval between two of them over the path points by arc
length (exact for the kinematic profile, an approximation of the faithful one's turns and
ramps). A record is cached under the manifest's sha256, so `make gallery` reuses it until
the folder is recompiled.
"""

from __future__ import annotations

import argparse
import hashlib
import logging
import math
import tempfile
from pathlib import Path
from typing import Any

from s3o_compile.io.jsonread import read_json_file
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json

log = logging.getLogger(__name__)

FORMAT = "s3o-gallery-run/1"
BACKENDS = ("clingo", "fd:seq-opt-lmcut")
METHOD = "s3o-grop"
ITERATIONS = 3
SEED = 0
SOLVE_TIMEOUT_S = 60.0


def manifest_sha(folder: Path) -> str:
    return hashlib.sha256((folder / "manifest.json").read_bytes()).hexdigest()


def solve_partitions(
    folder: Path, backends: tuple[str, ...] = BACKENDS, times: bool = False
) -> dict[str, list[dict[str, Any]]]:
    """kN -> one row per backend: status and cost (None when there is no plan), or the error;
    with `times` also the backend's wall time (measured: the record is then not reproducible)."""
    from s3o_compile.backends import get_backend
    from s3o_compile.backends.taskfiles import load_task_dir

    manifest = read_json_file(folder / "manifest.json")
    out: dict[str, list[dict[str, Any]]] = {}
    for p in manifest["partitions"]:
        rows = []
        tf = load_task_dir(folder / p["dir"])
        for name in backends:
            try:
                backend = get_backend(name)
                if not backend.available():
                    rows.append({"backend": name, "status": "unavailable", "cost": None})
                    continue
                plan = backend.solve(tf, SOLVE_TIMEOUT_S)
                row: dict[str, Any] = {"backend": name, "status": plan.status.value, "cost": plan.cost}
                if times:
                    row["time_s"] = round(plan.wall_time_s, 3)
                rows.append(row)
            except Exception as exc:  # a failing backend is a row of the table, not a failed build
                log.warning("%s %s: %s", folder.name, name, exc)
                rows.append({"backend": name, "status": "error", "cost": None, "error": str(exc).splitlines()[0]})
        out[p["dir"]] = rows
    return out


def ground_plan(folder: Path) -> dict[str, Any]:
    """The scene grounded with `METHOD` (fixed iterations, one worker: reproducible)."""
    from s3o_ground.cli import add_search_arguments, ground_folder

    parser = argparse.ArgumentParser()
    add_search_arguments(parser)
    args = parser.parse_args(["--method", METHOD, "--iterations", str(ITERATIONS), "--workers", "1"])
    args.seed = SEED
    with tempfile.TemporaryDirectory() as tmp:
        ground_folder(folder, args, Path(tmp) / "plan.json")
        return read_json_file(Path(tmp) / "plan.json")


def timed_track(path: list[tuple[float, float]], events: list[dict[str, Any]]) -> list[list[float]]:
    """[[t, x, y], ...]: the path's points with times from the events that carry a position."""
    keys: list[tuple[int, float]] = [(0, 0.0)]
    k = 0
    for e in events:
        xy = e.get("pose") or e.get("at")
        if e.get("event") == "goto":
            keys.append((keys[-1][0], float(e["t"])))  # the base is still where the last key left it
            continue
        if xy is None:
            continue
        for j in range(k, len(path)):
            if math.hypot(path[j][0] - xy[0], path[j][1] - xy[1]) < 1e-5:
                k = j
                keys.append((j, float(e["t"])))
                break
    end_t = max([float(e["t"]) for e in events], default=0.0)
    track: list[list[float]] = []
    for (j0, t0), (j1, t1) in zip(keys, keys[1:]):
        seg = [0.0]
        for j in range(j0 + 1, j1 + 1):
            seg.append(seg[-1] + math.hypot(path[j][0] - path[j - 1][0], path[j][1] - path[j - 1][1]))
        total = seg[-1]
        for n, j in enumerate(range(j0, j1 + 1)):
            t = t0 + (t1 - t0) * (seg[n] / total if total > 0 else 1.0)
            point = [round(t, 3), round(path[j][0], 4), round(path[j][1], 4)]
            if not track or track[-1] != point:  # segments share their end points
                track.append(point)
    last = keys[-1][0]
    if not track:
        track.append([0.0, round(path[0][0], 4), round(path[0][1], 4)])
    if last < len(path) - 1:  # a tail without a timed event: it ends at the last event
        track.append([round(end_t, 3), round(path[-1][0], 4), round(path[-1][1], 4)])
    elif track[-1][0] < end_t:
        track.append([round(end_t, 3), track[-1][1], track[-1][2]])
    return track


def execute(folder: Path, plan: dict[str, Any]) -> dict[str, Any]:
    """Run `plan` open loop in DART with the faithful profile and seed `SEED`."""
    from s3o_compile.scene import load_scene
    from s3o_exec.executor import ExecConfig, Executor
    from s3o_exec.profile import get_profile
    from s3o_ground.plan import read_steps

    scene = load_scene(folder / "scene.json")
    steps = read_steps(plan, scene)
    executor = Executor(scene, ExecConfig(profile=get_profile("faithful")))
    result, trace = executor.run(steps, seed=SEED)
    doc = result.to_json()
    path = [(float(x), float(y)) for x, y in trace.path]
    return {"result": doc, "track": timed_track(path, doc["events"])}


def build_record(folder: Path, execute_plan: bool = True, times: bool = False) -> dict[str, Any]:
    record: dict[str, Any] = {
        "format": FORMAT,
        "manifest_sha256": manifest_sha(folder),
        "solvers": solve_partitions(folder, times=times),
        "method": METHOD,
        "seed": SEED,
        "iterations": ITERATIONS,
    }
    if execute_plan:
        try:
            plan = ground_plan(folder)
            record["plan"] = plan
            record.update(execute(folder, plan))
        except Exception as exc:  # no plan (an infeasible scene) is shown, not fatal
            log.warning("%s: no execution: %s", folder.name, exc)
            record["error"] = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
    return record


def load_record(folder: Path, cache: Path | None, execute_plan: bool = True, times: bool = False) -> dict[str, Any]:
    """The cached record of `folder` when its manifest is unchanged, else a new one (cached);
    with `times` always a new one, never cached (its wall times differ run to run)."""
    target = None if cache is None or times else cache / f"{folder.name}.json"
    if target is not None and target.is_file():
        doc = read_json_file(target)
        if doc.get("format") == FORMAT and doc.get("manifest_sha256") == manifest_sha(folder):
            return doc
    record = build_record(folder, execute_plan, times)
    if target is not None:
        target.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(target, dump_json(record))
    return record
