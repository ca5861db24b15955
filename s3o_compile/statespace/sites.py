"""Manipulation sites: what the Voronoi cells are built around and what Eq. 1 sums over.

A collect-only scene has one site per goal object (its pick), with the object's id. A tidy
scene (`Scene.is_tidy`) adds one site per place goal, `place:<object>` at its target point,
and one for the drop-off table, `drop-off:<table>`, so that merging, ranking, top-K and
S3O-Random treat picks and places alike and one symbolic location can serve both.

The *catalogue* of a scene fixes the row order of the heatmap stack every later stage
reads (`rasters.npz`, the grounding context): all scene objects in scene order (the
feasibility model's own output), then the place targets in `goal.place` order, then the
drop-off (when the scene names one). It depends on the scene alone, so a reader rebuilds it.

Fea^m of the extra sites comes from the geometric model (`GeometricFeasibility.point_heatmap`
and `.table_heatmap`): the learned FCN was trained on dishes standing on tables, which says
nothing about reaching an empty spot or a table edge. The drop-off's Voronoi point is its
table's centre, while its heatmap accepts any base pose that reaches the table's nearest
edge point; a drop-off site is only built when the bin must be emptied (a capacity below the
number of collect goals), since a location no plan visits would only shrink the others.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from s3o_compile.feasibility.geometric import GeometricFeasibility
from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame

PICK, PLACE, DROP_OFF = "pick", "place", "drop-off"
EXTRA_MODEL = "geometric"  # the model serving place targets and the drop-off


@dataclass(frozen=True)
class Site:
    """One entry of the catalogue: id, kind, the Voronoi point, and what it concerns."""

    id: str
    kind: str  # PICK | PLACE | DROP_OFF
    position: tuple[float, float]
    subject: str  # the object (pick, place) or the table (drop-off)


def place_site(object_id: str) -> str:
    return f"{PLACE}:{object_id}"


def drop_off_site(table_id: str) -> str:
    return f"{DROP_OFF}:{table_id}"


def catalogue(scene: Scene) -> tuple[Site, ...]:
    """Every potential site of the scene in heatmap-row order (see module docstring)."""
    out = [Site(o.id, PICK, o.position, o.id) for o in scene.objects]
    out += [Site(place_site(p.object), PLACE, p.at, p.object) for p in scene.places]
    if scene.drop_off is not None:
        table = scene.table(scene.drop_off)
        out.append(Site(drop_off_site(table.id), DROP_OFF, table.center, table.id))
    return tuple(out)


def extra_heatmaps(scene: Scene, frame: GridFrame) -> np.ndarray:
    """float32 (n_extra, rows, cols): the place targets' and drop-off's Fea^m (catalogue order
    after the objects); shape (0, rows, cols) for a collect-only scene."""
    model = GeometricFeasibility()
    rows = []
    for site in catalogue(scene)[len(scene.objects) :]:
        if site.kind == PLACE:
            goal = scene.place_goal(site.subject)
            rows.append(model.point_heatmap(scene, frame, goal.at, goal.table))
        else:
            rows.append(model.table_heatmap(scene, frame, site.subject))
    return np.stack(rows) if rows else np.zeros((0,) + frame.shape, dtype=np.float32)


def site_position(scene: Scene, site_id: str) -> tuple[float, float]:
    """The Voronoi point of a site id (an object id, `place:<object>` or `drop-off:<table>`)."""
    for site in catalogue(scene):
        if site.id == site_id:
            return site.position
    raise KeyError(site_id)


def site_row(scene: Scene, site_id: str) -> int:
    """The row of a site's heatmap in the catalogue-ordered stack."""
    for i, site in enumerate(catalogue(scene)):
        if site.id == site_id:
            return i
    raise KeyError(site_id)
