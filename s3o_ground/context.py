"""What grounding needs about one compiled scene, rebuilt deterministically from its files.

A compiled folder (`DIR/<scene>/`, written by `s3o_compile.compiler.compile_scene`) holds the
normalised scene, the manifest, `rasters.npz` (the compiler's Fea^m heatmaps, one per site of
the scene's catalogue: objects, then a tidy scene's place targets and drop-off, and the Voronoi cell
raster) and, per kept partition, the planner files, `task.json`, `names.json` and
`partition.json`. Grounding reads those files (checked against the manifest's hashes), so it
samples from exactly the heatmaps and regions the compiler scored and never reruns perception
(no torch, no feasibility model); only the navigation map is rebuilt, from `scene.json`.
`GroundingContext.from_spaces` builds the same context in memory from `optimise(...)`.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.emit.manifest import (
    MANIFEST,
    partition_dirs,
    read_manifest,
    verify_files,
)
from s3o_compile.emit.rasters import FILE as RASTERS
from s3o_compile.emit.rasters import read_rasters
from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.scene import Scene
from s3o_compile.statespace import Partition, StateSpaces
from s3o_compile.statespace.sites import catalogue, site_row
from s3o_compile.statespace.voronoi import reachable_free
from s3o_compile.task import Task
from s3o_compile.world.geodesic import Geodesic, geodesic
from s3o_compile.world.maps import GridFrame, OccupancyMap, navigation_map, snap_to_free

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Space:
    """One kept partition: its model, its symbolic task and its region raster (`Sym`)."""

    partition: Partition
    task: Task
    labels: np.ndarray = field(repr=False)  # int16 (rows, cols): location index or -1
    folder: Path | None = None  # `kN` folder when loaded from disk (file-based backends)

    @property
    def rank(self) -> int:
        return self.partition.rank


@dataclass(frozen=True)
class GroundingContext:
    """Scene, heatmaps, navigation map, geodesic and the kept state spaces."""

    scene: Scene
    frame: GridFrame
    heat: np.ndarray = field(repr=False)  # float32 (n_sites, rows, cols): statespace.sites.catalogue order
    nav: OccupancyMap = field(repr=False)
    free: np.ndarray = field(repr=False)  # reachable free base centres on the navigation map
    start: tuple[float, float]  # the robot's start, snapped onto `free` if rasterised blocked
    spaces: tuple[Space, ...]
    state_space: str  # "s3o" | "voronoi" | "random"
    feasibility: str
    folder: Path | None = None

    @property
    def geodesic(self) -> Geodesic:
        return geodesic(self.nav)

    def object_index(self, object_id: str) -> int:
        return next(i for i, o in enumerate(self.scene.objects) if o.id == object_id)

    def site_index(self, site_id: str) -> int:
        """The heatmap row of a site (an object's pick, `place:<object>`, `drop-off:<table>`)."""
        return site_row(self.scene, site_id)

    def space(self, rank: int) -> Space:
        return next(s for s in self.spaces if s.rank == rank)

    # -- construction -------------------------------------------------------------------
    @classmethod
    def from_spaces(cls, spaces: StateSpaces, tasks: list[Task] | None = None) -> GroundingContext:
        """In memory, from `optimise(...)` (tasks default to the compiler's `symbolic_tasks`)."""
        from s3o_compile.compiler import symbolic_tasks

        tasks = symbolic_tasks(spaces) if tasks is None else tasks
        scene, frame = spaces.scene, spaces.frame
        nav = navigation_map(scene, frame.resolution)
        free = reachable_free(nav, scene.robot.start[:2])
        kept = tuple(Space(p, t, _readonly(p.relabel(spaces.cells.labels))) for p, t in zip(spaces.partitions, tasks))
        return cls(
            scene,
            frame,
            _readonly(spaces.heat),
            nav,
            _readonly(free),
            snap_to_free(frame, free, scene.robot.start),
            kept,
            spaces.mode,
            spaces.feasibility,
        )

    @classmethod
    def load(cls, folder: str | Path) -> GroundingContext:
        """From a compiled scene folder, reading exactly the files `s3o solve` reads (each
        partition through `load_task_dir`) plus `scene.json` and `rasters.npz`, every one
        checked against the manifest's sizes and hashes first; InputError naming the file
        that is missing or altered. Perception is never rerun (no feasibility model)."""
        folder = Path(folder)
        if not folder.is_dir():
            raise InputError(f"{folder}: no such folder (expected a compiled scene folder with manifest.json)")
        manifest_path = folder / MANIFEST
        if not manifest_path.is_file():
            raise InputError(f"{folder}: not a compiled scene folder (no manifest.json; run s3o-compile first)")
        manifest = read_manifest(folder)
        dirs = partition_dirs(folder, manifest)
        verify_files(folder, manifest, ["scene.json", RASTERS])
        scene = Scene.from_json(read_json_file(folder / "scene.json"))
        if scene.sha256() != manifest.get("scene_sha256"):
            raise InputError(f"{folder / 'scene.json'}: does not match the manifest's scene_sha256 (stale folder?)")
        resolution = manifest.get("resolution")
        if isinstance(resolution, bool) or not isinstance(resolution, (int, float)) or not 0 < resolution <= 1:
            raise InputError(f"{manifest_path}: resolution: expected a number of metres in (0, 1], got {resolution!r}")
        frame = GridFrame.for_scene(scene, float(resolution))
        heat, cells = read_rasters(folder / RASTERS, len(catalogue(scene)), frame.shape)
        nav = navigation_map(scene, float(resolution))
        free = reachable_free(nav, scene.robot.start[:2])
        spaces = []
        for d in dirs:
            tf = load_task_dir(folder / d, also=("partition.json",))  # verified like `s3o solve` does
            part_path = folder / d / "partition.json"
            try:
                part = Partition.from_json(read_json_file(part_path))
            except (InputError, ValueError, KeyError, TypeError) as exc:
                raise InputError(f"{part_path}: {exc}") from None
            if part.rank != tf.task.rank or int(cells.max(initial=-1)) >= len(part.sites):
                raise InputError(f"{part_path}: does not match task.json or {RASTERS} (rank or sites)")
            spaces.append(Space(part, tf.task, _readonly(part.relabel(cells)), folder / d))
        feasibility = str(manifest.get("feasibility", "geometric"))
        return cls(
            scene,
            frame,
            _readonly(heat),
            nav,
            _readonly(free),
            snap_to_free(frame, free, scene.robot.start),
            tuple(spaces),
            str(manifest.get("state_space", "s3o")),
            feasibility,
            folder,
        )


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.asarray(a)
    a.setflags(write=False)
    return a
