"""`s3o bench generate`: a solver-comparison suite in the IPC layout, byte-identical per seed.

Family `synthetic`: for each size N, `per_size` tasks of N locations (start included) at
random points of a 10 m x 10 m room, 1.5 objects per goal location, costs by the compiler's
formula round(10 * (len/v + gamma)) with the straight-line length. These are the symbolic
tasks of compiled restaurants at sizes the compiler's 7-table restaurants cannot reach (a
40-object restaurant has at most a few dozen well-separated poses, and compiling it is not
what a solver benchmark should wait for); the geometry-backed family is `restaurant`, the
compiled top-1 partitions of generated scenes, for object counts up to `max_restaurant`.

Layout: `<out>/<family>/domain.pddl`, `domain.lp`, and per instance `pNN.pddl`, `pNN.lp`,
`pNN.names.json`, `pNN.task.json`; `<out>/instances.json` lists every instance with its
sizes and the cost clingo proves optimal within the proof budget (null when unproven: an
incumbent found under a time limit would make the suite depend on the machine).
"""
from __future__ import annotations

import dataclasses
import json
import logging
import tempfile
from pathlib import Path
from typing import Any, Sequence

from s3o_compile.emit import emit_task
from s3o_compile.scene import dump_json
from s3o_compile.task import SymbolicTask
from s3o_compile.bench.synthetic import synthetic_task

log = logging.getLogger(__name__)
DEFAULT_SIZES = (3, 5, 7, 9, 12, 16, 20, 30, 40)


def synthetic_family(sizes: Sequence[int], per_size: int, seed: int) -> list[SymbolicTask]:
    tasks = []
    for n in sizes:
        for i in range(per_size):
            s = seed * 100_003 + n * 101 + i
            tasks.append(synthetic_task(n, s, name=f"synthetic-n{n:02d}-{i + 1}"))
    return tasks


def restaurant_family(sizes: Sequence[int], per_size: int, seed: int, max_objects: int) -> list[SymbolicTask]:
    """Top-1 partitions of compiled generated restaurants with N objects (N <= max_objects)."""
    from s3o_compile.compiler import compile_scene
    from s3o_compile.scene.generator import generate_restaurant

    tasks = []
    for n in [s for s in sizes if s <= max_objects]:
        for i in range(per_size):
            scene = generate_restaurant(seed * 1000 + n * 10 + i, n, name=f"restaurant-o{n:02d}-{i + 1}")
            with tempfile.TemporaryDirectory(prefix="s3o-bench-") as tmp:
                folder = compile_scene(scene, Path(tmp), k=1, seed=seed)
                tasks.append(SymbolicTask.from_json(json.loads((folder / "k1" / "task.json").read_text())))
    return tasks


def write_family(out: Path, family: str, tasks: list[SymbolicTask], seed: int, params: str) -> list[dict[str, Any]]:
    fam = out / family
    fam.mkdir(parents=True, exist_ok=True)
    rows = []
    for k, task in enumerate(tasks, 1):
        task = dataclasses.replace(task, domain_name=f"s3o-{family}")  # one domain per family
        with tempfile.TemporaryDirectory(prefix="s3o-bench-") as tmp:
            emit_task(task, Path(tmp))
            note = f"; s3o bench generate: family {family}, seed {seed}, {params}\n"
            texts = {f"p{k:02d}.pddl": note + (Path(tmp) / "problem.pddl").read_text(),
                     f"p{k:02d}.lp": note.replace(";", "%", 1) + (Path(tmp) / "problem.lp").read_text(),
                     f"p{k:02d}.names.json": (Path(tmp) / "names.json").read_text(),
                     f"p{k:02d}.task.json": (Path(tmp) / "task.json").read_text()}
            if k == 1:  # the domain text is the same for every instance but for its header
                texts["domain.pddl"] = f"; s3o bench generate: family {family}, seed {seed}, {params}\n" + \
                    _strip_instance_header((Path(tmp) / "domain.pddl").read_text(), ";")
                texts["domain.lp"] = f"% s3o bench generate: family {family}, seed {seed}, {params}\n" + \
                    _strip_instance_header((Path(tmp) / "domain.lp").read_text(), "%")
        for name, text in texts.items():
            (fam / name).write_text(text, encoding="utf-8")
        rows.append({"family": family, "instance": f"{family}/p{k:02d}", "scene": task.scene_name,
                     "locations": len(task.locations), "goal_locations": len({l for _, l in task.placement}),
                     "objects": len(task.placement)})
    return rows


def _strip_instance_header(text: str, marker: str) -> str:
    lines = text.splitlines(keepends=True)
    return "".join(l for l in lines if not (l.startswith(marker) and ("scene:" in l or "partition rank" in l or "goal objects" in l)))


def load_instance(suite: Path, instance: str) -> SymbolicTask:
    return SymbolicTask.from_json(json.loads((suite / f"{instance}.task.json").read_text()))


def generate_suite(out: Path, sizes: Sequence[int] = DEFAULT_SIZES, per_size: int = 5, seed: int = 0,
                   families: Sequence[str] = ("synthetic",), max_restaurant: int = 7, prove_s: float = 20.0) -> Path:
    """Write the suite into `out` (created) and return the path of `instances.json`."""
    from s3o_compile.backends import SOLVED_OPTIMAL, get_backend

    out.mkdir(parents=True, exist_ok=True)
    params = f"sizes {','.join(map(str, sizes))}, per-size {per_size}"
    rows: list[dict[str, Any]] = []
    for family in families:
        if family == "synthetic":
            tasks = synthetic_family(sizes, per_size, seed)
        elif family == "restaurant":
            tasks = restaurant_family(sizes, per_size, seed, max_restaurant)
        else:
            raise ValueError(f"unknown family {family!r}")
        rows += write_family(out, family, tasks, seed, params)
    clingo = get_backend("clingo")
    for row in rows:
        plan = clingo.solve(load_instance(out, row["instance"]), prove_s)
        proven = plan.status == SOLVED_OPTIMAL
        row.update(best_known_cost=plan.cost if proven else None, proven_optimal=proven)
        log.info("%s: %s %s", row["instance"], plan.status, plan.cost)
    doc = {"format": "s3o-bench/1", "generator": "s3o bench generate", "seed": seed, "sizes": list(sizes),
           "per_size": per_size, "families": list(families), "proof_budget_s": prove_s, "instances": rows}
    path = out / "instances.json"
    path.write_text(dump_json(doc), encoding="utf-8")
    return path
