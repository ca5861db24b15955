"""Top-down trace image of one execution, drawn with OpenCV over the overhead view."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame
from s3o_compile.world.overhead import render_overhead, write_png

PATH = (30, 90, 220)  # RGB
GOAL = (120, 120, 120)
LANDING = (250, 160, 0)
SENSED = (220, 0, 200)
SUCCESS = (0, 170, 60)
FAILURE = (220, 30, 30)
_SHIFT = 4


@dataclass
class TraceData:
    """What the trace shows: the driven path, goals and landings, sensed chairs, picks."""

    path: list[tuple[float, float]] = field(default_factory=list)
    goals: list[tuple[float, float]] = field(default_factory=list)
    landings: list[tuple[float, float]] = field(default_factory=list)
    sensed: list[str] = field(default_factory=list)
    picks: list[tuple[str, tuple[float, float], bool]] = field(default_factory=list)
    unreachable: list[tuple[float, float]] = field(default_factory=list)  # goals given up (goal unreachable)
    places: list[tuple[str, tuple[float, float], tuple[float, float], bool]] = field(
        default_factory=list
    )  # tidy: (object, base, target, placed within tolerance)


def render_trace(scene: Scene, trace: TraceData, resolution: float = 0.02) -> np.ndarray:
    """RGB uint8 image: overhead view, sensed chairs outlined, path, goals (grey crosses; red
    when the goto gave up), landings (orange dots), picks (a line base -> object, green ok /
    red failed), places (a line base -> target ending in a square, green placed / red not)."""
    frame = GridFrame.for_scene(scene, resolution)
    image = np.ascontiguousarray(render_overhead(scene, frame))
    px = max(1, int(round(0.02 / resolution)))
    for oid in trace.sensed:
        box = next(o for o in scene.obstacles if o.id == oid)
        cv2.polylines(image, [frame.to_cv_points(box.corners())], True, SENSED, 2 * px, cv2.LINE_AA, _SHIFT)
    if len(trace.path) > 1:
        cv2.polylines(image, [frame.to_cv_points(trace.path)], False, PATH, px, cv2.LINE_AA, _SHIFT)
    r = int(round(0.06 / resolution * 16))
    crosses = [(g, GOAL, px) for g in trace.goals] + [(g, FAILURE, 2 * px) for g in trace.unreachable]
    for (u, v), colour, width in zip(
        frame.to_cv_points([g for g, _, _ in crosses]) if crosses else [],
        [c for _, c, _ in crosses],
        [w for _, _, w in crosses],
    ):
        d = r
        cv2.line(image, (int(u - d), int(v - d)), (int(u + d), int(v + d)), colour, width, cv2.LINE_AA, _SHIFT)
        cv2.line(image, (int(u - d), int(v + d)), (int(u + d), int(v - d)), colour, width, cv2.LINE_AA, _SHIFT)
    for u, v in frame.to_cv_points(trace.landings) if trace.landings else []:
        cv2.circle(image, (int(u), int(v)), r, LANDING, -1, cv2.LINE_AA, _SHIFT)
    for oid, base, ok in trace.picks:
        (bu, bv), (ou, ov) = frame.to_cv_points([base, scene.object(oid).position])
        colour = SUCCESS if ok else FAILURE
        cv2.line(image, (int(bu), int(bv)), (int(ou), int(ov)), colour, px, cv2.LINE_AA, _SHIFT)
        cv2.circle(image, (int(ou), int(ov)), int(r * 1.3), colour, 2 * px, cv2.LINE_AA, _SHIFT)
    for _, base, target, ok in trace.places:
        (bu, bv), (tu, tv) = frame.to_cv_points([base, target])
        colour = SUCCESS if ok else FAILURE
        d = int(r * 1.3)
        cv2.line(image, (int(bu), int(bv)), (int(tu), int(tv)), colour, px, cv2.LINE_AA, _SHIFT)
        cv2.rectangle(
            image, (int(tu - d), int(tv - d)), (int(tu + d), int(tv + d)), colour, 2 * px, cv2.LINE_AA, _SHIFT
        )
    return image


def write_trace(path: str | Path, scene: Scene, trace: TraceData) -> None:
    write_png(path, render_trace(scene, trace))
