"""S3O: from a scene to the ranked top-K symbolic state spaces (the paper's Section IV).

`optimise` computes Fea^m heatmaps, the object-centric Voronoi cells of the feasible goal
objects (of a tidy scene: of its manipulation sites, picks, place targets and the drop-off;
`statespace.sites`), the candidate partitions (every connected merge of adjacent cells, or a beam
search when there are too many), scores them with Eq. 1 and keeps the top K. Modes:
`s3o` (ranked by score), `voronoi` (the baseline V: one location per object) and `random`
(the S3O-Random ablation: K candidates drawn uniformly with a seeded Generator from *all*
merges along cell borders or Delaunay edges, as the authors' code generates them, including
those no single pose can serve — the paper's point is that without the ranking such
unreasonable state spaces get chosen too).

A `Partition` is the stage boundary the grounding stage reads back: groups, location ids,
representative poses, per-object score terms, region areas, and the Voronoi sites and
resolution from which `region_labels(scene)` rebuilds the region raster exactly.
"""

from __future__ import annotations

import heapq
import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from s3o_compile.errors import InfeasibleError, InputError
from s3o_compile.feasibility import FeasibilityModel, check_heatmaps, default_feasibility, get_feasibility
from s3o_compile.scene import Scene
from s3o_compile.statespace.beam import beam_search
from s3o_compile.statespace.candidates import (
    DEFAULT_BEAM_WIDTH,
    DEFAULT_LIMIT,
    Grouping,
    enumerate_exact,
    singletons,
)
from s3o_compile.statespace.scoring import DEFAULT_SAMPLES, FEASIBLE_MIN, GroupScorer
from s3o_compile.statespace.sites import (
    EXTRA_MODEL,
    PICK,
    catalogue,
    drop_off_site,
    extra_heatmaps,
    place_site,
    site_position,
)
from s3o_compile.statespace.voronoi import Cells, build_cells, delaunay_adjacency, reachable_free, voronoi_labels
from s3o_compile.world.maps import DEFAULT_RESOLUTION, GridFrame, OccupancyMap, navigation_map

log = logging.getLogger(__name__)

MODES = ("s3o", "voronoi", "random")
PARTITION_FORMAT = "s3o-partition/1"


@dataclass(frozen=True)
class Location:
    """One symbolic location: its objects, the pose of maximal joint feasibility, its terms."""

    id: str
    objects: tuple[str, ...]
    representative: tuple[float, float]
    area_m2: float
    terms: tuple[float, ...]  # Fea^t(l, o) per object, in `objects` order
    joint_max: float  # joint feasibility at the representative pose

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "objects": list(self.objects),
            "representative": list(self.representative),
            "area_m2": self.area_m2,
            "terms": dict(zip(self.objects, self.terms)),
            "joint_max": self.joint_max,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Location:
        objects = tuple(d["objects"])
        return cls(
            d["id"],
            objects,
            (float(d["representative"][0]), float(d["representative"][1])),
            float(d["area_m2"]),
            tuple(float(d["terms"][o]) for o in objects),
            float(d["joint_max"]),
        )


@dataclass(frozen=True)
class Partition:
    """A ranked candidate state space (L, Sym)."""

    rank: int
    score: float
    probability: float
    locations: tuple[Location, ...]
    sites: tuple[str, ...]  # the Voronoi site ids (statespace.sites: picks, then places, drop-off)
    resolution: float

    @property
    def groups(self) -> tuple[tuple[str, ...], ...]:
        return tuple(loc.objects for loc in self.locations)

    def location_of(self, object_id: str) -> str:
        for loc in self.locations:
            if object_id in loc.objects:
                return loc.id
        raise KeyError(object_id)

    def region_labels(self, scene: Scene) -> np.ndarray:
        """int16 raster on the scene's grid: location index (into `locations`) or -1: Sym."""
        frame = GridFrame.for_scene(scene, self.resolution)
        free = reachable_free(navigation_map(scene, self.resolution), scene.robot.start[:2])
        positions = np.array([site_position(scene, s) for s in self.sites])
        cells = voronoi_labels(frame, positions, scene.robot.reach, free)
        return self.relabel(cells)

    def relabel(self, site_labels: np.ndarray) -> np.ndarray:
        """Map a Voronoi label raster (site indices) to location indices."""
        lut = np.full(len(self.sites) + 1, -1, dtype=np.int16)
        first: dict[str, int] = {}
        for i, s in enumerate(self.sites):
            first.setdefault(s, i)  # `self.sites.index(s)` without a scan per object
        for li, loc in enumerate(self.locations):
            for o in loc.objects:
                lut[first[o]] = li
        return lut[site_labels]  # -1 (no cell) reads lut[-1] == -1

    def to_json(self) -> dict[str, Any]:
        return {
            "format": PARTITION_FORMAT,
            "rank": self.rank,
            "score": self.score,
            "probability": self.probability,
            "locations": [loc.to_json() for loc in self.locations],
            "sites": list(self.sites),
            "resolution": self.resolution,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Partition:
        if d.get("format") != PARTITION_FORMAT:
            raise InputError(f"format: expected {PARTITION_FORMAT!r}, got {d.get('format')!r}")
        return cls(
            int(d["rank"]),
            float(d["score"]),
            float(d["probability"]),
            tuple(Location.from_json(x) for x in d["locations"]),
            tuple(d["sites"]),
            float(d["resolution"]),
        )


@dataclass(frozen=True)
class StateSpaces:
    """Everything `optimise` found: the kept partitions and what the outputs draw from."""

    scene: Scene
    frame: GridFrame
    mode: str
    feasibility: str
    score_method: str
    heat: np.ndarray = field(repr=False)  # (n_catalogue, rows, cols): statespace.sites.catalogue order
    cells: Cells = field(repr=False)
    navigation: OccupancyMap = field(repr=False)  # the map the cells and travel costs live on
    free: np.ndarray = field(repr=False)  # its free pixels reachable from the start
    partitions: tuple[Partition, ...]
    candidates_total: int
    search: str  # "exact" | "beam"
    infeasible_objects: tuple[str, ...]
    site_models: tuple[tuple[str, str], ...] = ()  # (site, feasibility model); tidy scenes only


def optimise(
    scene: Scene,
    k: int | None = None,
    mode: str = "s3o",
    feasibility: str | FeasibilityModel | None = None,
    seed: int = 0,
    resolution: float = DEFAULT_RESOLUTION,
    limit: int = DEFAULT_LIMIT,
    beam_width: int = DEFAULT_BEAM_WIDTH,
    score_method: str = "exact",
    samples: int = DEFAULT_SAMPLES,
) -> StateSpaces:
    """Rank the candidate state spaces of `scene` and keep the top K (see module docstring)."""
    if mode not in MODES:
        raise InputError(f"--state-space: unknown mode {mode!r} (one of {', '.join(MODES)})")
    k = scene.params.K if k is None else k
    if k < 1:
        raise InputError(f"--k: must be at least 1, got {k}")
    if feasibility is None:  # learned for the built-in robot, geometric for a URDF one
        feasibility = default_feasibility(scene)
    model = get_feasibility(feasibility) if isinstance(feasibility, str) else feasibility
    frame = GridFrame.for_scene(scene, resolution)
    heat = check_heatmaps(model.heatmaps(scene, frame), scene, frame, model.name)
    nav = navigation_map(scene, resolution)
    free = reachable_free(nav, scene.robot.start[:2])

    # place targets and the drop-off get their own rows after the objects' (statespace.sites)
    extra = extra_heatmaps(scene, frame)
    heat = np.concatenate([heat, extra]) if len(extra) else heat  # (a copy of 430 MB at 500 objects)
    sites, infeasible = _feasible_sites(scene, heat, free)
    every = catalogue(scene)
    index = {site.id: i for i, site in enumerate(every)}
    rows = [index[s] for s in sites]
    site_heat = heat[: len(rows)] if rows == list(range(len(rows))) else heat[rows]  # a view when it can be
    where: dict[str, tuple[float, float]] = {}
    for site in every:  # `site_position` of each site from one catalogue (not one per site: 500 x 500 records)
        where.setdefault(site.id, site.position)
    positions = np.array([where[s] for s in sites])
    cells = build_cells(frame, sites, positions, scene.robot.reach, free)
    scorer = GroupScorer(cells, site_heat, free, score_method, samples, seed)
    neighbours = cells.neighbour_masks()
    if mode == "random":  # the authors' candidate set: merges along Delaunay edges too
        extra = delaunay_adjacency(positions)
        neighbours = tuple(m | sum(1 << int(j) for j in np.flatnonzero(row)) for m, row in zip(neighbours, extra))

    search = "exact"
    scores: dict[Grouping, float] = {}  # partition -> Eq. 1 score: every candidate, or the beam's best
    if mode == "voronoi":
        pool: list[Grouping] = [singletons(len(sites))]
    else:
        # S3O keeps only merges some pose can serve; S3O-Random draws from every merge.
        viable = scorer.viable if mode == "s3o" else (lambda mask: True)
        exact = enumerate_exact(neighbours, limit, viable)
        if exact is None:
            search = "beam"
            found = beam_search(
                neighbours,
                scorer.group_score,
                beam_width,
                keep=max(k, beam_width) if mode == "random" else k,
                viable=viable,
                everything=mode == "random",  # S3O-Random draws from all; S3O needs the k best
            )
            scores = found.scored if found.scored is not None else dict(found.best)
            pool, n_candidates = list(scores), found.count
        else:
            pool = exact
    if not scores:
        scores = {p: scorer.partition_score(p) for p in pool}
        n_candidates = len(pool)
    if mode == "random":
        rng = np.random.default_rng(seed)
        order = sorted(pool)
        drawn = rng.choice(len(order), size=min(k, len(order)), replace=False)
        kept = sorted((order[i] for i in drawn), key=lambda p: (-scores[p], p))
    else:  # the k best by (score descending, groups): sorted(...)[:k] without sorting them all
        kept = heapq.nsmallest(k, pool, key=lambda p: (-scores[p], p))
    log.info("%s: %d candidates (%s), %d groups scored", scene.name, n_candidates, search, len(scorer))

    total = sum(scores[p] for p in kept)
    partitions = []
    for rank, groups in enumerate(kept, start=1):
        if mode == "random" or total <= 0:
            probability = 1.0 / len(kept)
        else:
            probability = scores[groups] / total
        partitions.append(_partition(rank, scores[groups], probability, groups, scorer, cells, sites))
    return StateSpaces(
        scene,
        frame,
        mode,
        model.name,
        score_method,
        heat,
        cells,
        nav,
        free,
        tuple(partitions),
        n_candidates,
        search,
        infeasible,
        _site_models(scene, sites, model.name),
    )


def _feasible_sites(scene: Scene, heat: np.ndarray, free: np.ndarray) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The Voronoi sites (feasible picks in scene order, then the feasible place targets in
    `goal.place` order, then the drop-off when an unload is needed) and the infeasible goal
    objects: no pose picks them, or (place goals) none reaches their target. InfeasibleError
    when nothing is left, or when the bin must be emptied and no pose reaches the drop-off."""
    index = {site.id: i for i, site in enumerate(catalogue(scene))}

    def best(site: str) -> float:
        return float(heat[index[site]][free].max(initial=0.0))

    placed = tuple(p.object for p in scene.places)
    wanted = set(scene.goal) | set(placed)
    picks = tuple(o.id for o in scene.objects if o.id in wanted)
    no_pick = {o for o in picks if best(o) < FEASIBLE_MIN}
    no_place = {o for o in placed if o not in no_pick and best(place_site(o)) < FEASIBLE_MIN}
    infeasible = tuple(o for o in picks if o in no_pick | no_place)
    if no_pick:
        log.warning(
            "%s: no base pose can pick %s; left out of the goal",
            scene.name,
            ", ".join(o for o in picks if o in no_pick),
        )
    if no_place:
        log.warning(
            "%s: no base pose reaches the target of %s; left out of the goal",
            scene.name,
            ", ".join(o for o in placed if o in no_place),
        )
    sites = tuple(o for o in picks if o not in infeasible) + tuple(place_site(o) for o in placed if o not in infeasible)
    if not sites:
        raise InfeasibleError(
            f"{scene.name}: no goal object can be picked from any reachable base pose ({', '.join(infeasible)})"
        )
    n_collect = sum(1 for o in scene.goal if o not in infeasible)
    cap = scene.robot.capacity
    if scene.drop_off is not None and cap is not None and cap < n_collect:
        drop = drop_off_site(scene.drop_off)
        if best(drop) < FEASIBLE_MIN:
            raise InfeasibleError(
                f"{scene.name}: drop_off: no base pose reaches table {scene.drop_off}, and the bin of "
                f"capacity {cap} must be emptied for {n_collect} collect goals"
            )
        sites += (drop,)
    return sites, infeasible


def _site_models(scene: Scene, sites: tuple[str, ...], model: str) -> tuple[tuple[str, str], ...]:
    """Which feasibility model served each site (tidy scenes only: collect-only manifests
    keep their form): picks the chosen model, place targets and the drop-off the geometric one."""
    if not scene.is_tidy:
        return ()
    kinds = {site.id: site.kind for site in catalogue(scene)}
    return tuple((s, model if kinds[s] == PICK else EXTRA_MODEL) for s in sites)


def _partition(
    rank: int,
    score: float,
    probability: float,
    groups: Grouping,
    scorer: GroupScorer,
    cells: Cells,
    sites: tuple[str, ...],
) -> Partition:
    frame = cells.frame
    locations = []
    for li, mask in enumerate(groups, start=1):
        g = scorer.group(mask)
        r, c = divmod(g.representative, frame.cols)
        x, y = frame.to_world(np.array(r), np.array(c))
        locations.append(
            Location(
                id=f"l{li}",
                objects=tuple(sites[i] for i in g.members),
                representative=(round(float(x), 6), round(float(y), 6)),
                area_m2=round(g.pixels * frame.resolution**2, 6),
                terms=g.terms,
                joint_max=g.joint_max,
            )
        )
    return Partition(rank, score, probability, tuple(locations), sites, frame.resolution)
