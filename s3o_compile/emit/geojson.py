"""`partition.geojson`: a partition's regions as polygons and the objects as points (tidy
scenes also their place targets as points and the drop-off table as a polygon).

Coordinates are the scene's metres (x, y), not WGS84 longitudes and latitudes: GIS tools
show them as a plane, which is what a floor is. Regions are exact unions of their pixels
(row runs merged by shapely), so a polygon's area equals the location's `area_m2`.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
import shapely
from scipy import ndimage
from shapely.geometry import mapping

from s3o_compile.scene import Scene
from s3o_compile.statespace import Partition
from s3o_compile.world.maps import GridFrame

_DIGITS = 6


def region_geometry(mask: np.ndarray, frame: GridFrame, origin: tuple[int, int] = (0, 0)) -> shapely.Geometry:
    """The union of the pixels of a boolean raster as a (Multi)Polygon (empty if none);
    `mask` may be a crop of the frame whose first pixel is (row, col) `origin`."""
    padded = np.zeros((mask.shape[0], mask.shape[1] + 2), dtype=np.int8)
    padded[:, 1:-1] = mask
    step = np.diff(padded, axis=1)
    rows, starts = np.nonzero(step == 1)
    _, ends = np.nonzero(step == -1)  # same row-major order: the i-th end closes the i-th start
    rows, starts, ends = rows + origin[0], starts + origin[1], ends + origin[1]
    res = frame.resolution
    boxes = shapely.box(
        frame.x_min + starts * res, frame.y_max - (rows + 1) * res, frame.x_min + ends * res, frame.y_max - rows * res
    )
    return shapely.union_all(boxes)


def rounded(value: Any) -> Any:
    if isinstance(value, float):
        return round(value, _DIGITS)
    if isinstance(value, (list, tuple)):
        if all(type(v) is float for v in value):  # a coordinate pair: no call per number
            return [round(v, _DIGITS) for v in value]
        return [rounded(v) for v in value]
    if isinstance(value, dict):
        return {k: rounded(v) for k, v in value.items()}
    return value


@functools.lru_cache(maxsize=2048)
def _region_json(pixels: bytes, shape: tuple[int, int], frame: GridFrame, origin: tuple[int, int]) -> dict[str, Any]:
    """A location's rounded GeoJSON geometry from its mask's bytes, cached: the kept partitions
    of one compile share most of their locations (the beam's top K differ by a few merges).
    Only serialised by the caller: the shared dict is never changed."""
    mask = np.frombuffer(pixels, dtype=bool).reshape(shape)
    return rounded(mapping(region_geometry(mask, frame, origin)))


def partition_geojson(
    scene: Scene, partition: Partition, labels: np.ndarray, frame: GridFrame, infeasible: tuple[str, ...] = ()
) -> dict[str, Any]:
    """FeatureCollection of the locations (regions from `labels`, location indices) and objects."""
    features: list[dict[str, Any]] = []
    # each location's pixels within its bounding box (a full-frame mask per location was
    # quadratic: hundreds of locations on a large frame)
    boxes = ndimage.find_objects(labels.astype(np.int64) + 1, max_label=len(partition.locations))
    for li, loc in enumerate(partition.locations):
        box = boxes[li] or (slice(0, 0), slice(0, 0))
        mask = labels[box] == li
        features.append(
            {
                "type": "Feature",
                "geometry": _region_json(mask.tobytes(), mask.shape, frame, (box[0].start, box[1].start)),
                "properties": rounded(
                    {
                        "kind": "location",
                        "id": loc.id,
                        "objects": list(loc.objects),
                        "terms": dict(zip(loc.objects, loc.terms)),
                        "representative": list(loc.representative),
                        "area_m2": loc.area_m2,
                        "joint_max": loc.joint_max,
                    }
                ),
            }
        )
    regions = len(features)  # their geometry is rounded already (`_region_json`): the rest is rounded below
    terms = {o: (loc.id, t) for loc in partition.locations for o, t in zip(loc.objects, loc.terms)}
    for obj in scene.objects:
        where, term = terms.get(obj.id, (None, None))
        features.append(
            {
                "type": "Feature",
                "geometry": {"type": "Point", "coordinates": list(obj.position)},
                "properties": {
                    "kind": "object",
                    "id": obj.id,
                    "table": obj.table,
                    "location": where,
                    "term": term,
                    "goal": obj.id in scene.goal,
                    "infeasible": obj.id in infeasible,
                },
            }
        )
    for goal in scene.places:  # tidy scenes: place targets, located by their place: sites
        where, term = terms.get(f"place:{goal.object}", (None, None))
        features.append(
            {
                "type": "Feature",
                "geometry": {"type": "Point", "coordinates": list(goal.at)},
                "properties": {"kind": "target", "id": f"place:{goal.object}", "object": goal.object}
                | {"table": goal.table, "location": where, "term": term},
            }
        )
    if scene.drop_off is not None:
        where, term = terms.get(f"drop-off:{scene.drop_off}", (None, None))
        features.append(
            {
                "type": "Feature",
                "geometry": mapping(scene.table(scene.drop_off).footprint()),
                "properties": {"kind": "drop-off", "id": f"drop-off:{scene.drop_off}", "table": scene.drop_off}
                | {"location": where, "term": term},
            }
        )
    features.append(
        {
            "type": "Feature",
            "geometry": {"type": "Point", "coordinates": list(scene.robot.start[:2])},
            "properties": {"kind": "start", "id": "start", "yaw": scene.robot.start[2]},
        }
    )
    return {
        "type": "FeatureCollection",
        "features": features[:regions] + rounded(features[regions:]),
        "s3o": {"scene": scene.name, "rank": partition.rank, "units": "metres (scene frame)"},
    }
