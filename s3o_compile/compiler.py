"""`compile_scene`: a scene in, `OUT/<scene name>/` out: the top-K state spaces as planner files.

Layout: `manifest.json`, `scene.json` (the normalised scene), `overview.png`, `rasters.npz`
(the Fea^m heatmaps and Voronoi cell raster the grounding samples from, see
`s3o_compile.emit.rasters`), and one folder `k1` ... `kK` per kept partition with the
emitters' files (`domain.pddl`, `problem.pddl`, `domain.lp`, `problem.lp`, `names.json`,
`task.json`) plus `partition.json` and `partition.geojson`. The manifest's `files` records
the size and sha256 of every other file (`s3o_compile.emit.manifest`), so readers can prove
the folder intact. The folder is written beside the target and
renamed into place, so a reader never sees half of it; an existing folder is replaced only
with `force`. Costs are integer tenths of a second: travel = round(10 (len/v + gamma)) with
len the geodesic length on the navigation map between representative poses.
"""

from __future__ import annotations

import logging
import math
import re
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.emit.geojson import partition_geojson
from s3o_compile.emit.manifest import MANIFEST, record_tree
from s3o_compile.emit.overview import render_overview
from s3o_compile.emit.rasters import FILE as RASTERS
from s3o_compile.emit.rasters import write_rasters
from s3o_compile.errors import InfeasibleError, InputError
from s3o_compile.feasibility import FeasibilityModel
from s3o_compile.io.output import atomic_folder, check_folder_target
from s3o_compile.scene import Scene, dump_json, load_scene
from s3o_compile.statespace import Partition, StateSpaces, optimise
from s3o_compile.statespace.sites import drop_off_site, place_site
from s3o_compile.task import START, Task
from s3o_compile.travel import is_closed as travel_closed
from s3o_compile.world.geodesic import geodesic
from s3o_compile.world.maps import snap_to_free
from s3o_compile.world.overhead import write_png

log = logging.getLogger(__name__)

MANIFEST_FORMAT = "s3o-compile/1"


def domain_name(scene: Scene) -> str:
    """One PDDL/ASP-safe domain name per scene (shared by all its partitions)."""
    safe = re.sub(r"[^a-z0-9]+", "-", scene.name.lower()).strip("-")
    return f"s3o-{safe}" if safe else "s3o-scene"


def _version() -> str:
    try:
        return version("s3o")
    except PackageNotFoundError:
        return "0+unknown"


def place_dependencies(scene: Scene) -> tuple[tuple[str, str], ...]:
    """The pairs (a, b) where a's place target stands where goal object b is (within
    `robot.place_tolerance`, the distance at which the scene rules refuse a target near an
    object that is not moved): a can be placed only once b has left. InputError (exit 2) for
    a target on two or more objects. InfeasibleError (exit 3, naming
    the objects) when the place goals wait for each other in a cycle (the gripper holds one
    object, so no order frees their targets)."""
    from graphlib import CycleError, TopologicalSorter

    goal = set(scene.goal) | {g.object for g in scene.places}
    pairs = [
        (g.object, o.id)
        for g in scene.places
        for o in scene.objects
        if o.id != g.object and o.id in goal and math.dist(o.position, g.at) <= scene.robot.place_tolerance
    ]
    waits: dict[str, set[str]] = {}
    for a, b in pairs:
        waits.setdefault(a, set()).add(b)
    for a, bs in sorted(waits.items()):
        if len(bs) > 1:  # the planner files give place one object to wait for (STRIPS)
            raise InputError(
                f"goal.place {a}: its target is within robot.place_tolerance of {', '.join(sorted(bs))}; "
                "a place target may stand where at most one other object is"
            )
    try:
        TopologicalSorter(waits).prepare()
    except CycleError as exc:
        cycle = list(exc.args[1])[::-1]  # a waits for the next one
        chain = ", ".join(f"{a}'s target is where {b} stands" for a, b in zip(cycle, cycle[1:]))
        raise InfeasibleError(
            f"{scene.name}: place goals {', '.join(sorted(set(cycle)))} wait for each other ({chain}): "
            "the gripper holds one object, so no order frees their targets"
        ) from None
    return tuple(sorted(pairs))


def symbolic_tasks(spaces: StateSpaces) -> list[Task]:
    """One Task per kept partition; geodesic lengths computed once for all poses."""
    return [task for task, _ in tasks_and_closure(spaces)]


def tasks_and_closure(spaces: StateSpaces) -> list[tuple[Task, bool]]:
    """`symbolic_tasks`, each with whether its travel is known to be its own shortest-path
    closure: when the travel matrix of all the poses together is, so is every task's (the
    same elementwise rounding of the rows and columns of its poses: every path through its
    locations is a path through the poses), and the emitters skip checking each partition's
    (~0.07 s each at 436 locations). Two locations may share a pose; that changes nothing."""
    scene = spaces.scene
    nav, free = spaces.navigation, spaces.free
    start = (float(scene.robot.start[0]), float(scene.robot.start[1]))
    points = sorted({loc.representative for p in spaces.partitions for loc in p.locations} | {start})
    index = {pt: i for i, pt in enumerate(points)}
    query = np.array([snap_to_free(nav.frame, free, pt) if pt == start else pt for pt in points])
    lengths = geodesic(nav).length_matrix(query)
    p = scene.params
    dependencies = place_dependencies(scene)
    closed = bool(np.isfinite(lengths).all()) and travel_closed(
        np.rint(10 * (lengths / scene.robot.speed + p.gamma)).astype(np.int64)
    )
    tasks = []
    for part in spaces.partitions:
        reps = [start] + [loc.representative for loc in part.locations]
        ids = (START,) + tuple(loc.id for loc in part.locations)
        at = [index[r] for r in reps]
        sub = lengths[np.ix_(at, at)]
        if not np.isfinite(sub).all():
            i, j = (int(x) for x in np.argwhere(~np.isfinite(sub))[0])  # the first in row-major order
            raise InfeasibleError(f"{scene.name}: k{part.rank} location {ids[j]} is unreachable from {ids[i]}")
        # elementwise the same float64 operations as per entry; rint rounds half to even like round()
        travel = [tuple(row) for row in np.rint(10 * (sub / scene.robot.speed + p.gamma)).astype(np.int64).tolist()]
        # collect goals, then placed objects in `goal.place` order, each at the location of its
        # pick site; a place goal's target is the location of its `place:` site, the drop-off
        # the location of the drop-off site (None when the optimiser built none: no unload)
        placed = tuple(g.object for g in scene.places if g.object in part.sites)
        placement = tuple((o, part.location_of(o)) for o in scene.goal + placed if o in part.sites)
        drop = drop_off_site(scene.drop_off) if scene.drop_off is not None else None
        tasks.append(
            (
                Task(
                    domain_name=domain_name(scene),
                    scene_name=scene.name,
                    scene_sha256=scene.sha256(),
                    rank=part.rank,
                    locations=ids,
                    placement=placement,
                    travel=tuple(travel),
                    pickup_cost=int(round(10 * p.delta)),
                    representatives=tuple(reps),
                    params=tuple(sorted(p.to_json().items())),
                    places=tuple((o, part.location_of(place_site(o))) for o in placed),
                    capacity=scene.robot.capacity,
                    drop_off=part.location_of(drop) if drop in part.sites else None,
                    after=tuple((a, b) for a, b in dependencies if a in placed and b in dict(placement)),
                ),
                closed,
            )
        )
    return tasks


def manifest(spaces: StateSpaces, seed: int) -> dict[str, Any]:
    scene = spaces.scene
    return {
        "format": MANIFEST_FORMAT,
        "scene": scene.name,
        "scene_sha256": scene.sha256(),
        "version": _version(),
        "params": scene.params.to_json(),
        "state_space": spaces.mode,
        "feasibility": spaces.feasibility,
        "score_method": spaces.score_method,
        "seed": seed,
        "resolution": spaces.frame.resolution,
        "candidates_total": spaces.candidates_total,
        "search": spaces.search,
        "infeasible_objects": list(spaces.infeasible_objects),
        "partitions": [_manifest_entry(p) for p in spaces.partitions],
    } | ({"site_feasibility": dict(spaces.site_models)} if spaces.site_models else {})


def _manifest_entry(part: Partition) -> dict[str, Any]:
    return {
        "rank": part.rank,
        "score": part.score,
        "probability": part.probability,
        "dir": f"k{part.rank}",
        "locations": [
            {"id": l.id, "objects": list(l.objects), "area_m2": l.area_m2, "representative": list(l.representative)}
            for l in part.locations
        ],
    }


def compile_scene(
    scene: Scene | str | Path,
    out_dir: str | Path,
    k: int | None = None,
    state_space: str = "s3o",
    feasibility: str | FeasibilityModel | None = None,  # None: `default_feasibility(scene)`
    seed: int = 0,
    force: bool = False,
    **options: Any,
) -> Path:
    """Compile `scene` into `out_dir/<scene name>/` and return that folder (see module docstring).

    `options` go to `optimise` (resolution, limit, beam_width, score_method, samples).
    Raises InputError (bad input, target exists without `force`) or InfeasibleError (no
    goal object can be picked, or a needed drop-off cannot be reached); in both cases
    nothing is written. Scenes with place goals, a capacity or a drop-off compile over all
    their manipulation sites (`s3o_compile.statespace.sites`); their `task.json` then carries
    the place goals, capacity and drop-off (its `tidy` block).
    """
    from s3o_compile.emit import emit_task

    scene = scene if isinstance(scene, Scene) else load_scene(scene)
    scene.require_task()  # a world (no objects) has nothing to compile: one line, exit 2
    target = Path(out_dir) / scene.name
    if target.exists() and not force:
        raise InputError(f"{target}: already exists (use --force to replace it)")
    check_folder_target(target, force)  # before the work: a link, file or foreign folder is refused now
    place_dependencies(scene)  # a cycle is exit 3 before any perception
    spaces = optimise(scene, k=k, mode=state_space, feasibility=feasibility, seed=seed, **options)
    tasks = tasks_and_closure(spaces)
    overview = render_overview(spaces)
    with atomic_folder(target, force=force) as tmp:
        (tmp / "scene.json").write_text(scene.dumps(), encoding="utf-8")
        write_png(tmp / "overview.png", overview)
        write_rasters(tmp / RASTERS, spaces.heat, spaces.cells.labels)
        for part, (task, closed) in zip(spaces.partitions, tasks):
            folder = tmp / f"k{part.rank}"
            folder.mkdir()
            emit_task(task, folder, closed)
            labels = part.relabel(spaces.cells.labels)
            doc = {**part.to_json(), "scene": scene.name, "scene_sha256": scene.sha256()}
            (folder / "partition.json").write_text(dump_json(doc), encoding="utf-8")
            geo = partition_geojson(scene, part, labels, spaces.frame, spaces.infeasible_objects)
            (folder / "partition.geojson").write_text(dump_json(geo), encoding="utf-8")
        # last: the manifest records the size and sha256 of every file written above
        (tmp / MANIFEST).write_text(dump_json({**manifest(spaces, seed), "files": record_tree(tmp)}), encoding="utf-8")
    log.info("%s: %d partitions written to %s", scene.name, len(spaces.partitions), target)
    return target
