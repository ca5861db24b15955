"""`s3o bench generate`: a solver-comparison suite in the IPC layout, byte-identical per seed.

Family `synthetic`: for each size N, `per_size` tasks of N locations (start included) at
random points of a 10 m x 10 m room, 1.5 objects per goal location, costs by the compiler's
formula round(10 * (len/v + gamma)) with the straight-line length. These are the symbolic
tasks of compiled restaurants at sizes the compiler's 7-table restaurants cannot reach (a
40-object restaurant has at most a few dozen well-separated poses, and compiling it is not
what a solver benchmark should wait for); the geometry-backed family is `restaurant`, the
compiled top-1 partitions of generated scenes, for object counts up to `max_restaurant`.
The tidy families (`tidy-place`, `tidy-capacity`, `tidy-both`) and `homes` are in `families`.

Layout (IPC): `<out>/<family>/domain.pddl`, `domain.lp`, and per instance `pNN.pddl`,
`pNN.lp`, `pNN.names.json`, `pNN.task.json`, plus `<out>/<family>/instances.json` (that
family's rows) and `<out>/instances.json` (every row of every family folder in `<out>`,
this call's and earlier ones', with each family's parameters: families can be generated
separately, each with its own sizes, and a family not regenerated stays byte-identical). A row gives the sizes, the generator
seed, `best_known_cost` and `proven_optimal`: Fast Downward (seq-opt-lmcut) and then clingo
try to prove the optimum within the proof budget; `upper_bound` is a deterministic local
search (`bounds`), so an unproven instance still has a best known cost that does not
depend on the machine (an incumbent found under a time limit would). `best_known_by` names
where the cost comes from.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from s3o_compile.bench.families import TIDY_FAMILIES, homes_family, tidy_family
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.emit import emit_task
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.io.output import ensure_folder, write_text_atomic
from s3o_compile.scene import dump_json
from s3o_compile.task import Task

log = logging.getLogger(__name__)
DEFAULT_SIZES = (3, 5, 7, 9, 12, 16, 20, 30, 40)
FAMILIES = ("synthetic", "restaurant", *TIDY_FAMILIES, "homes")  # also the order of instances.json


def synthetic_family(sizes: Sequence[int], per_size: int, seed: int) -> list[tuple[Task, int]]:
    """(task, its generator seed) per instance."""
    tasks = []
    for n in sizes:
        for i in range(per_size):
            s = seed * 100_003 + n * 101 + i
            tasks.append((synthetic_task(n, s, name=f"synthetic-n{n:02d}-{i + 1}"), s))
    return tasks


def restaurant_family(sizes: Sequence[int], per_size: int, seed: int, max_objects: int) -> list[tuple[Task, int]]:
    """Top-1 partitions of compiled generated restaurants with N objects (N <= max_objects),
    with the scene generator's seed."""
    from s3o_compile.compiler import compile_scene
    from s3o_compile.scene.generator import generate_restaurant

    tasks = []
    for n in [s for s in sizes if s <= max_objects]:
        for i in range(per_size):
            scene_seed = seed * 1000 + n * 10 + i
            scene = generate_restaurant(scene_seed, n, name=f"restaurant-o{n:02d}-{i + 1}")
            with tempfile.TemporaryDirectory(prefix="s3o-bench-") as tmp:
                folder = compile_scene(scene, Path(tmp), k=1, seed=seed)
                tasks.append((Task.from_json(json.loads((folder / "k1" / "task.json").read_text())), scene_seed))
    return tasks


def write_family(out: Path, family: str, tasks: list[tuple[Task, int]], seed: int, params: str) -> list[dict[str, Any]]:
    fam = ensure_folder(out / family)
    rows = []
    first: tuple[str, ...] = ()
    for k, (task, task_seed) in enumerate(tasks, 1):
        task = dataclasses.replace(task, domain_name=f"s3o-{family}")  # one domain per family
        with tempfile.TemporaryDirectory(prefix="s3o-bench-") as tmp:
            emit_task(task, Path(tmp))
            note = f"; s3o bench generate: family {family}, seed {seed}, {params}\n"
            texts = {
                f"p{k:02d}.pddl": note + (Path(tmp) / "problem.pddl").read_text(),
                f"p{k:02d}.lp": note.replace(";", "%", 1) + (Path(tmp) / "problem.lp").read_text(),
                f"p{k:02d}.names.json": (Path(tmp) / "names.json").read_text(),
                f"p{k:02d}.task.json": (Path(tmp) / "task.json").read_text(),
            }
            if k == 1:  # the domain text is the same for every instance but for its header
                texts["domain.pddl"] = (
                    f"; s3o bench generate: family {family}, seed {seed}, {params}\n"
                    + _strip_instance_header((Path(tmp) / "domain.pddl").read_text(), ";")
                )
                texts["domain.lp"] = (
                    f"% s3o bench generate: family {family}, seed {seed}, {params}\n"
                    + _strip_instance_header((Path(tmp) / "domain.lp").read_text(), "%")
                )
            domains = tuple(_body((Path(tmp) / n).read_text()) for n in ("domain.pddl", "domain.lp"))
        if k == 1:
            first = domains
        elif domains != first:  # IPC layout: one domain per folder
            raise ValueError(f"{family}/p{k:02d}: its domain differs from p01's (one domain per family folder)")
        for name, text in texts.items():
            write_text_atomic(fam / name, text)
        row = {
            "family": family,
            "instance": f"{family}/p{k:02d}",
            "scene": task.scene_name,
            "locations": len(task.locations),
            "goal_locations": len({l for _, l in task.placement}),
            "objects": len(task.placement),
            "seed": task_seed,
        }
        if not task.collect_only:
            row.update({"place_goals": len(task.places), "capacity": task.capacity})
        rows.append(row)
    return rows


def _body(text: str) -> str:
    """A planner file without its comment lines (the header names the instance)."""
    return "".join(l for l in text.splitlines(keepends=True) if not l.startswith((";", "%")))


def _strip_instance_header(text: str, marker: str) -> str:
    lines = text.splitlines(keepends=True)
    return "".join(
        l
        for l in lines
        if not (l.startswith(marker) and ("scene:" in l or "partition rank" in l or "goal objects" in l))
    )


def load_instance(suite: Path, instance: str) -> Task:
    return Task.from_json(json.loads((suite / f"{instance}.task.json").read_text()))


def generate_suite(
    out: Path,
    sizes: Sequence[int] = DEFAULT_SIZES,
    per_size: int = 5,
    seed: int = 0,
    families: Sequence[str] = ("synthetic",),
    max_restaurant: int = 7,
    prove_s: float = 20.0,
) -> Path:
    """Write the suite into `out` (created) and return the path of `instances.json`."""

    ensure_folder(out)
    params = f"sizes {','.join(map(str, sizes))}, per-size {per_size}"
    rows: list[dict[str, Any]] = []
    for family in families:
        if family == "synthetic":
            tasks = synthetic_family(sizes, per_size, seed)
        elif family == "restaurant":
            tasks = restaurant_family(sizes, per_size, seed, max_restaurant)
        elif family in TIDY_FAMILIES:
            tasks = tidy_family(family, sizes, per_size, seed)
        elif family == "homes":
            tasks = homes_family(sizes, per_size, seed)
        else:
            raise ValueError(f"unknown family {family!r}")
        rows += write_family(out, family, tasks, seed, params)
    for row in rows:
        row.update(best_known(out, row["instance"], prove_s))
        log.info("%s: best known %s (%s)", row["instance"], row["best_known_cost"], row["best_known_by"])
    doc = {
        "format": "s3o-bench/1",
        "generator": "s3o bench generate",
        "seed": seed,
        "sizes": list(sizes),
        "per_size": per_size,
        "families": list(families),
        "proof_budget_s": prove_s,
        "instances": rows,
    }
    for family in families:
        fam_doc = {**doc, "families": [family], "instances": [r for r in rows if r["family"] == family]}
        write_text_atomic(out / family / "instances.json", dump_json(fam_doc))
    path = out / "instances.json"
    write_text_atomic(path, dump_json(merged_index(out)))
    return path


def merged_index(out: Path) -> dict[str, Any]:
    """The suite's index: the rows of every `<family>/instances.json` under `out` (known
    families in FAMILIES order, others by name) and each family's generator parameters."""
    docs = {d.name: read_json_file(d / "instances.json") for d in out.iterdir() if (d / "instances.json").is_file()}
    order = sorted(docs, key=lambda f: (FAMILIES.index(f) if f in FAMILIES else len(FAMILIES), f))
    keys = ("seed", "sizes", "per_size", "proof_budget_s")
    return {
        "format": "s3o-bench/1",
        "generator": "s3o bench generate",
        "families": order,
        "parameters": {f: {k: docs[f].get(k) for k in keys} for f in order},
        "instances": [row for f in order for row in docs[f]["instances"]],
    }


PROVERS = ("fd:seq-opt-lmcut", "clingo")


def best_known(suite: Path, instance: str, prove_s: float) -> dict[str, Any]:
    """The instance's best known cost: proven by the first of PROVERS that proves it within
    `prove_s` on the suite's own files, else the local-search bound (machine-independent)."""
    from s3o_compile.backends import SOLVED_OPTIMAL, get_backend
    from s3o_compile.bench.bounds import upper_bound
    from s3o_compile.bench.measure import instance_folder

    task = load_instance(suite, instance)
    bound = upper_bound(task)
    for name in PROVERS:
        with tempfile.TemporaryDirectory(prefix="s3o-prove-") as tmp:
            plan = get_backend(name).solve(instance_folder(suite, instance, Path(tmp)), prove_s)
        if plan.status == SOLVED_OPTIMAL:
            if plan.cost is not None and plan.cost > bound:
                raise RuntimeError(f"{instance}: {name} 'proves' {plan.cost} above the local-search plan's {bound}")
            return {"best_known_cost": plan.cost, "proven_optimal": True, "best_known_by": name, "upper_bound": bound}
    return {"best_known_cost": bound, "proven_optimal": False, "best_known_by": "local-search", "upper_bound": bound}
