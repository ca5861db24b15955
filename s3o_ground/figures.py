"""The paper's Fig. 4 analogue: CMA-ES samples of early and late generations over the heatmap.

The winning sequence is re-grounded with its own seed and the repaired sample positions of
every generation recorded (exactly the run that produced the plan). The picture is the
overhead image blended with max_o Fea^m, early samples (first quarter of the generations)
in cyan, late ones (last quarter) in magenta, the chosen poses as white discs with the
visit order, the start as a square. Drawn with OpenCV, pixel-aligned with the maps.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from s3o_compile.world.overhead import render_overhead, write_png
from s3o_ground.context import GroundingContext
from s3o_ground.samplers import Grounding

EARLY, LATE, CHOSEN = (0, 220, 255), (255, 0, 200), (255, 255, 255)


def samples_figure(ctx: GroundingContext, grounding: Grounding, scale: int = 3) -> np.ndarray:
    """RGB image (rows*scale, cols*scale, 3) of the samples of `grounding.history`."""
    frame = ctx.frame
    base = render_overhead(ctx.scene, frame).astype(np.float32)
    heat = ctx.heat.max(axis=0) if len(ctx.heat) else np.zeros(frame.shape, np.float32)
    alpha = 0.6 * heat[..., None]  # feasible pixels glow orange, in proportion to Fea^m
    image = np.clip(base * (1 - alpha) + alpha * np.array([255.0, 170.0, 0.0]), 0, 255).astype(np.uint8)
    image = cv2.resize(image, (frame.cols * scale, frame.rows * scale), interpolation=cv2.INTER_NEAREST)

    def px(xy: np.ndarray) -> np.ndarray:
        return np.stack(
            [
                (xy[..., 0] - frame.x_min) / frame.resolution * scale,
                (frame.y_max - xy[..., 1]) / frame.resolution * scale,
            ],
            axis=-1,
        ).astype(np.int32)

    gens = grounding.history
    quarter = max(1, len(gens) // 4)
    for colour, chunk in ((EARLY, gens[:quarter]), (LATE, gens[-quarter:] if len(gens) > 1 else [])):
        for poses in chunk:
            for u, v in px(poses.reshape(-1, 2)):
                cv2.circle(image, (int(u), int(v)), max(1, scale // 2 + 1), colour, -1, cv2.LINE_AA)
    s = px(np.asarray(ctx.start, dtype=float))
    cv2.rectangle(
        image, (int(s[0]) - 2 * scale, int(s[1]) - 2 * scale), (int(s[0]) + 2 * scale, int(s[1]) + 2 * scale), CHOSEN, 2
    )
    for k, (u, v) in enumerate(px(np.asarray(grounding.poses, dtype=float)), start=1):
        cv2.circle(image, (int(u), int(v)), 3 * scale, CHOSEN, 2, cv2.LINE_AA)
        cv2.putText(
            image,
            str(k),
            (int(u) + 3 * scale, int(v) - 3 * scale),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.4,
            CHOSEN,
            1,
            cv2.LINE_AA,
        )
    return image


def write_samples_figure(path: str | Path, ctx: GroundingContext, grounding: Grounding) -> None:
    write_png(path, samples_figure(ctx, grounding))
