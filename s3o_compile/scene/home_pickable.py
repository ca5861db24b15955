"""The reachability check of a drawn home: every object must keep enough base poses from
which the arm reaches it, clutter being taken away where it is to blame (see `home`)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import shapely
from shapely.ops import unary_union

from s3o_compile.errors import SceneError
from s3o_compile.scene import Scene
from s3o_compile.scene.home_spec import CLUTTER_RADIUS, MIN_POSES, REACH_MARGIN
from s3o_compile.world.arm import blocks_arm


def clear_for_picking(document: dict[str, Any]) -> Scene | None:
    """The valid scene of `document` once every object is pickable (`unpickable`): the clutter
    item nearest to each object that is not (within CLUTTER_RADIUS) is taken away, until all
    are; None when the document is invalid or furniture alone is to blame."""
    while True:
        try:
            scene = Scene.from_json(document)
        except SceneError:
            return None
        bad = unpickable(scene)
        if not bad:
            return scene
        clutter = [i for i, o in enumerate(document["obstacles"]) if not o["mapped"]]
        drop = set()
        for o in bad:  # the clutter item nearest to each unpickable object, if near
            p = scene.object(o).position
            near = [(math.dist(document["obstacles"][i]["center"], p), i) for i in clutter]
            if near and min(near)[0] <= CLUTTER_RADIUS:
                drop.add(min(near)[1])
        if not drop:
            return None
        document = {**document, "obstacles": [o for i, o in enumerate(document["obstacles"]) if i not in drop]}


def unpickable(scene: Scene, min_poses: int = MIN_POSES) -> list[str]:
    """Ids of the objects with fewer than `min_poses` base poses (pixel centres) in the start's
    8-connected free component of the **true** map (clutter included), within reach less
    REACH_MARGIN, whose straight arm approach crosses no box taller than the arm's underside.
    Empty: every object can be picked despite the clutter (and, the true map being the
    navigation map plus clutter, every object's table is reachable through the doors)."""
    from scipy import ndimage

    from s3o_compile.world.maps import true_map

    occ = true_map(scene)
    frame = occ.frame
    labels, _ = ndimage.label(occ.free, structure=np.ones((3, 3), dtype=int))
    start = frame.to_pixel(np.asarray(scene.robot.start[:2]))
    if not frame.inside(*start) or labels[start] == 0:
        return [o.id for o in scene.objects]
    free = labels == labels[start]
    res = frame.resolution
    reach = scene.robot.reach - REACH_MARGIN
    boxes = [(b, b.footprint()) for b in (*scene.tables, *scene.obstacles)]
    unions: dict[str, Any] = {}
    out = []
    for obj in scene.objects:
        if obj.table not in unions:
            own = scene.table(obj.table).height
            blockers = [f for b, f in boxes if b.id != obj.table and blocks_arm(b.height, own)]
            unions[obj.table] = unary_union(blockers) if blockers else None
            if blockers:
                shapely.prepare(unions[obj.table])
        union = unions[obj.table]
        rows, cols = frame.to_pixel(np.asarray(obj.position))
        k = int(math.ceil(reach / res)) + 1
        r0, r1 = max(int(rows) - k, 0), min(int(rows) + k + 1, frame.rows)
        c0, c1 = max(int(cols) - k, 0), min(int(cols) + k + 1, frame.cols)
        rr, cc = np.nonzero(free[r0:r1, c0:c1])
        pts = frame.to_world(rr + r0, cc + c0)
        pts = pts[np.hypot(*(pts - obj.position).T) <= reach]
        if union is not None and len(pts) >= min_poses:
            lines = shapely.linestrings(np.stack([pts, np.broadcast_to(obj.position, pts.shape)], axis=1))
            pts = pts[~shapely.intersects(union, lines)]
        if len(pts) < min_poses:
            out.append(obj.id)
    return out
