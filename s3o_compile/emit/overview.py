"""`overview.png`: the paper's Fig. 3 for a compiled scene.

The first panel is the overhead camera image with the feasibility heatmap (max over the
goal objects; for a tidy scene over every site, with the drop-off table outlined and an arrow
from each placed object to its target) blended in; each further panel shows one kept partition's location regions
in colour over the dimmed overhead image, with each location's representative pose and the
rank, score and probability in the caption. Drawn with OpenCV, deterministic.
"""

from __future__ import annotations

import cv2
import numpy as np

from s3o_compile.scene import Scene
from s3o_compile.statespace import StateSpaces
from s3o_compile.statespace.sites import catalogue
from s3o_compile.world.maps import GridFrame
from s3o_compile.world.overhead import render_overhead

_PALETTE = [  # colour-blind-friendly (Okabe-Ito, then Tableau) RGB
    (230, 159, 0),
    (86, 180, 233),
    (0, 158, 115),
    (240, 228, 66),
    (0, 114, 178),
    (213, 94, 0),
    (204, 121, 167),
    (148, 103, 189),
    (140, 86, 75),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
]
_CAPTION = 22  # caption band height in pixels (after scaling)
_TIDY = (200, 0, 160)  # tidy goals: drop-off outline, place arrows and target rings
_SHIFT = 4  # fraction bits of GridFrame.to_cv_points
_COLUMNS = 3


def _caption(panel: np.ndarray, text: str) -> np.ndarray:
    band = np.full((_CAPTION, panel.shape[1], 3), 255, dtype=np.uint8)
    cv2.putText(band, text, (4, _CAPTION - 7), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    return np.concatenate([band, panel], axis=0)


def heat_panel(base: np.ndarray, heat: np.ndarray) -> np.ndarray:
    """Overhead image with a colour-mapped heatmap blended where it is not negligible."""
    coloured = cv2.cvtColor(
        cv2.applyColorMap(np.round(heat * 255).astype(np.uint8), cv2.COLORMAP_INFERNO), cv2.COLOR_BGR2RGB
    )
    alpha = np.clip(heat * 4.0, 0.0, 0.75)[..., None]
    return np.round(base * (1 - alpha) + coloured * alpha).astype(np.uint8)


def partition_panel(base: np.ndarray, labels: np.ndarray, points: list[tuple[int, int]]) -> np.ndarray:
    """Dimmed overhead image with location `labels` (index or -1) in colour and pose markers."""
    out = np.round(base * 0.6 + 255 * 0.4).astype(np.uint8)
    n = int(labels.max(initial=-1)) + 1
    if n:  # every location at once (a full-frame mask per location was quadratic), the same arithmetic per pixel
        colours = np.array([_PALETTE[li % len(_PALETTE)] for li in range(n)], dtype=float)
        region = labels >= 0
        out[region] = np.round(out[region] * 0.35 + colours[labels[region]] * 0.65).astype(np.uint8)
    for r, c in points:
        cv2.drawMarker(out, (int(c), int(r)), (0, 0, 0), cv2.MARKER_TILTED_CROSS, 7, 2)
    return out


def draw_tidy(image: np.ndarray, scene: Scene, frame: GridFrame) -> None:
    """Tidy goals on the overhead image, in place: the drop-off table outlined, an arrow from
    each placed object to its target and a ring at the target (its place tolerance)."""
    if scene.drop_off is not None:
        corners = frame.to_cv_points(scene.table(scene.drop_off).corners())
        cv2.polylines(image, [corners.reshape(-1, 1, 2)], True, _TIDY, 2, cv2.LINE_AA, _SHIFT)
    ring = max(2, int(round(scene.robot.place_tolerance / frame.resolution * 16)))
    for goal in scene.places:
        (a, b) = frame.to_cv_points([scene.object(goal.object).position, goal.at])
        cv2.arrowedLine(image, (int(a[0]), int(a[1])), (int(b[0]), int(b[1])), _TIDY, 1, cv2.LINE_AA, _SHIFT, 0.2)
        cv2.circle(image, (int(b[0]), int(b[1])), ring, _TIDY, 1, cv2.LINE_AA, _SHIFT)


def stack_max(stack: np.ndarray, rows: list[int]) -> np.ndarray:
    """stack[rows].max(axis=0) without the (rows, H, W) copy (430 MB at 500 objects): the
    maximum is exact in any order, so a running maximum gives the same values."""
    if rows == list(range(len(stack))):
        return stack.max(axis=0)
    out = stack[rows[0]].copy()
    for r in rows[1:]:
        np.maximum(out, stack[r], out=out)
    return out


def render_overview(spaces: StateSpaces) -> np.ndarray:
    """RGB uint8 figure: heatmap panel, then one panel per kept partition, in a grid."""
    scene, frame = spaces.scene, spaces.frame
    base = render_overhead(scene, frame, draw_robot=True)
    goal = [i for i, o in enumerate(scene.objects) if o.id in scene.goal]
    if scene.is_tidy:  # every site any kept partition uses: picks, place targets, the drop-off
        used = {s for p in spaces.partitions for s in p.sites}
        goal = [i for i, site in enumerate(catalogue(scene)) if site.id in used]
        draw_tidy(base, scene, frame)
    heat = stack_max(spaces.heat, goal) if goal else np.zeros(frame.shape, np.float32)
    scale = max(1, int(round(360 / max(frame.rows, frame.cols))))

    def up(img: np.ndarray) -> np.ndarray:
        return cv2.resize(img, (frame.cols * scale, frame.rows * scale), interpolation=cv2.INTER_NEAREST)

    panels = [_caption(up(heat_panel(base, heat)), f"{scene.name}: Fea^m ({spaces.feasibility})")]
    for part in spaces.partitions:
        labels = part.relabel(spaces.cells.labels)
        pts = []
        for loc in part.locations:
            r, c = frame.to_pixel(np.asarray(loc.representative))
            pts.append((int(r) * scale + scale // 2, int(c) * scale + scale // 2))
        panel = partition_panel(
            up(base), cv2.resize(labels, (frame.cols * scale, frame.rows * scale), interpolation=cv2.INTER_NEAREST), pts
        )
        panels.append(
            _caption(
                panel, f"k{part.rank}: {len(part.locations)} loc, score {part.score:.3f}, p {part.probability:.2f}"
            )
        )
    cols = min(_COLUMNS, len(panels))
    rows = -(-len(panels) // cols)
    h, w = panels[0].shape[:2]
    sheet = np.full((rows * (h + 4), cols * (w + 4), 3), 255, dtype=np.uint8)
    for i, panel in enumerate(panels):
        row, col = divmod(i, cols)
        sheet[row * (h + 4) : row * (h + 4) + h, col * (w + 4) : col * (w + 4) + w] = panel
    return sheet
