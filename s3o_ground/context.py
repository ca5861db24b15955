"""What grounding needs about one compiled scene, rebuilt deterministically from its files.

A compiled folder (`DIR/<scene>/`, written by `s3o_compile.compiler.compile_scene`) holds the
normalised scene, the manifest and, per kept partition, `partition.json` and `task.json`.
Everything raster-shaped (Fea^m heatmaps, the navigation map, the region rasters `Sym`) is
recomputed here from `scene.json` + `partition.json` with the manifest's feasibility model and
resolution, so the grounding stage reads exactly what the compiler saw, without big files.
`GroundingContext.from_spaces` builds the same context in memory from `optimise(...)`.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.feasibility import check_heatmaps, get_feasibility
from s3o_compile.world.geodesic import Geodesic, geodesic
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.world.maps import GridFrame, OccupancyMap, navigation_map, snap_to_free
from s3o_compile.scene import Scene
from s3o_compile.statespace import Partition, StateSpaces
from s3o_compile.task import SymbolicTask
from s3o_compile.statespace.voronoi import reachable_free, voronoi_labels

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Space:
    """One kept partition: its model, its symbolic task and its region raster (`Sym`)."""

    partition: Partition
    task: SymbolicTask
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
    heat: np.ndarray = field(repr=False)  # float32 (n_objects, rows, cols), scene order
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

    def space(self, rank: int) -> Space:
        return next(s for s in self.spaces if s.rank == rank)

    # -- construction -------------------------------------------------------------------
    @classmethod
    def from_spaces(cls, spaces: StateSpaces, tasks: list[SymbolicTask] | None = None) -> "GroundingContext":
        """In memory, from `optimise(...)` (tasks default to the compiler's `symbolic_tasks`)."""
        from s3o_compile.compiler import symbolic_tasks

        tasks = symbolic_tasks(spaces) if tasks is None else tasks
        scene, frame = spaces.scene, spaces.frame
        nav = navigation_map(scene, frame.resolution)
        free = reachable_free(nav, scene.robot.start[:2])
        kept = tuple(Space(p, t, _readonly(p.relabel(spaces.cells.labels))) for p, t in zip(spaces.partitions, tasks))
        return cls(scene, frame, _readonly(spaces.heat), nav, _readonly(free), snap_to_free(frame, free, scene.robot.start),
                   kept, spaces.mode, spaces.feasibility)

    @classmethod
    def load(cls, folder: str | Path) -> "GroundingContext":
        """From a compiled scene folder; InputError naming the file on anything missing."""
        folder = Path(folder)
        manifest_path = folder / "manifest.json"
        if not manifest_path.is_file():
            raise InputError(f"{folder}: not a compiled scene folder (no manifest.json; run s3o-compile first)")
        manifest = read_json_file(manifest_path)
        if manifest.get("format") != "s3o-compile/1":
            raise InputError(f"{manifest_path}: format: expected 's3o-compile/1', got {manifest.get('format')!r}")
        scene = Scene.from_json(read_json_file(folder / "scene.json"))
        if scene.sha256() != manifest.get("scene_sha256"):
            raise InputError(f"{folder / 'scene.json'}: does not match the manifest's scene_sha256 (stale folder?)")
        resolution = float(manifest.get("resolution", 0.05))
        frame = GridFrame.for_scene(scene, resolution)
        name = str(manifest.get("feasibility", "geometric"))
        heat = check_heatmaps(get_feasibility(name).heatmaps(scene, frame), scene, frame, name)
        nav = navigation_map(scene, resolution)
        free = reachable_free(nav, scene.robot.start[:2])
        spaces = []
        site_labels: dict[tuple[str, ...], np.ndarray] = {}
        for entry in manifest.get("partitions", []):
            sub = folder / str(entry["dir"])
            part = Partition.from_json(read_json_file(sub / "partition.json"))
            task = SymbolicTask.from_json(read_json_file(sub / "task.json"))
            if part.sites not in site_labels:
                positions = np.array([scene.object(s).position for s in part.sites])
                site_labels[part.sites] = voronoi_labels(frame, positions, scene.robot.reach, free)
            spaces.append(Space(part, task, _readonly(part.relabel(site_labels[part.sites])), sub))
        if not spaces:
            raise InputError(f"{manifest_path}: partitions: no partition to ground")
        return cls(scene, frame, _readonly(heat), nav, _readonly(free), snap_to_free(frame, free, scene.robot.start), tuple(spaces),
                   str(manifest.get("state_space", "s3o")), name, folder)


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.asarray(a)
    a.setflags(write=False)
    return a
