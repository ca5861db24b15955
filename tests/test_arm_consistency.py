"""The geometric Fea^m and DART agree on which furniture blocks the arm (s3o_compile.world.arm)."""

from __future__ import annotations

import numpy as np
import pytest

from s3o_compile.feasibility.geometric import GeometricFeasibility
from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame
from s3o_exec.dart_world import DartWorld


def _scene(table_height: float, chair_height: float) -> Scene:
    return Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "arm-band",
            "workspace": {"min": [0, 0], "max": [6, 5]},
            "robot": {"start": [0.6, 0.6, 0.0]},
            "tables": [{"id": "t", "center": [3.0, 3.0], "size": [1.2, 0.8], "yaw": 0.0, "height": table_height}],
            # a chair straddling the table's lower edge, between the base pose below and the object
            "obstacles": [{"id": "c", "center": [3.0, 2.55], "size": [0.3, 0.3], "yaw": 0.0, "height": chair_height}],
            "objects": [{"id": "o", "position": [3.0, 2.9]}],
            "params": {"nav_noise_sigma": 0.0},
        }
    )


@pytest.mark.parametrize(
    "table_height,chair_height,expected",
    [
        (0.75, 0.9, False),  # chair top above the boom: blocked
        (1.0, 0.9, True),  # picking from a bar: the boom passes over the chair
        (0.75, 0.6, True),  # a low stool never blocks
    ],
)
def test_furniture_blocks_the_arm_iff_taller_than_its_underside(table_height, chair_height, expected):
    scene = _scene(table_height, chair_height)
    frame = GridFrame.for_scene(scene)
    base = np.array([3.0, 2.0])  # 0.9 m below the object, behind the chair
    mask = GeometricFeasibility().success_mask(scene, frame, scene.objects[0].position)
    geometric = bool(frame.sample(mask, base[None])[0])
    outcome = DartWorld(scene).pick("o", (float(base[0]), float(base[1]), np.pi / 2))
    assert geometric is expected
    assert (outcome.reason is None) is expected, outcome
