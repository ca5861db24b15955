"""Fixed DART trial sets and their verdicts, recorded from the code before the trial speed-ups
(session 10), so every speed-up is checked against the code it replaced: the grasp-only
verdicts (`trials.grasp_trials`), the full picks' outcomes (`DartWorld.pick`: reason, IK
error, duration, path) and `pick_trials`' verdicts on the same landings.

Landings: clustered (cells x 16 with 5 cm noise, as a dataset falls), near-boundary rings (just
inside and outside the reach envelope's r_min / r_max + margin, where a reach bound must not cut
a real grasp) and scene-wide ones in a generated TIAGo restaurant (chairs, several tables).

`python -m tests.trials_reference` rewrites `tests/trials_reference.json` from the code as it is
(only ever on the reference code: the file is the test's oracle).
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.scene import Scene

REFERENCE = Path(__file__).with_name("trials_reference.json")
BOUNDARY_BAND = 0.04  # m either side of r_min and of r_max + margin


def bench_scene(robot: str = "tiago") -> Scene:
    """The benchmark's room: one cup 0.1 m inside the edge of a 0.75 m table."""
    return Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "room",
            "workspace": {"min": [0.0, 0.0], "max": [6.0, 4.0]},
            "robot": {"start": [1.0, 2.0, 0.0], "model": robot},
            "tables": [{"id": "t", "center": [4.5, 2.0], "size": [0.8, 1.2], "yaw": 0.0, "height": 0.75}],
            "objects": [{"id": "cup", "position": [4.2, 2.0]}],
            "params": {"nav_noise_sigma": 0.0},
        }
    )


def restaurant(robot: str = "tiago", seed: int = 3) -> Scene:
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_exec.robot_choice import apply_robot

    return apply_robot(generate_restaurant(seed, (5, 7)), robot)


def clustered(
    rng: np.random.Generator, centre: tuple[float, float], cells: int, reach: float, arc: float = 2 * np.pi
) -> np.ndarray:
    """cells x 16 landings with 5 cm noise, cell centres uniform in the disc of `reach` around
    `centre` (bearings within `arc` of the -x direction: the bench table is on the +x side)."""
    r = reach * np.sqrt(rng.random(cells))
    phi = np.pi + (rng.random(cells) - 0.5) * arc
    c = np.asarray(centre) + np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1)
    return (c[:, None, :] + rng.normal(0.0, 0.05, (cells, 16, 2))).reshape(-1, 2)


def boundary(
    rng: np.random.Generator, centre: tuple[float, float], radii: list[float], n: int, arc: float = np.pi
) -> np.ndarray:
    """`n` landings per radius, within `BOUNDARY_BAND` of it, at random bearings within `arc`
    of the -x direction around `centre`."""
    out = []
    for r0 in radii:
        r = r0 + rng.uniform(-BOUNDARY_BAND, BOUNDARY_BAND, n)
        phi = np.pi + (rng.random(n) - 0.5) * arc
        out.append(np.asarray(centre) + np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1))
    return np.concatenate(out)


def cases() -> Iterator[tuple[str, Scene, str, np.ndarray, str]]:
    """(name, scene, object id, landings (M, 2), kind 'grasp' or 'pick') of every fixed set."""
    from s3o_compile.robot import load_robot
    from s3o_exec.dart_world import REACH_MARGIN

    for robot, seed in (("tiago", 1), ("pr2", 2), ("ur5-rmp110", 3)):
        scene = bench_scene(robot)
        env = load_robot(robot).envelope(0.75)
        rng = np.random.default_rng([20261224, seed])
        cup = (4.2, 2.0)
        n_cells = 25 if robot == "tiago" else 8
        pts = np.concatenate(
            [
                clustered(rng, cup, n_cells, env.r_max + REACH_MARGIN, np.pi),
                boundary(rng, cup, [env.r_min, env.r_max, env.r_max + REACH_MARGIN], (60 if robot == "tiago" else 20)),
            ]
        )
        yield f"{robot}-bench-grasp", scene, "cup", pts, "grasp"
        picks = np.concatenate(
            [
                clustered(rng, cup, 4 if robot == "tiago" else 1, env.r_max, np.pi),
                boundary(rng, cup, [env.r_max, env.r_max + REACH_MARGIN], 12 if robot == "tiago" else 4),
            ]
        )
        yield f"{robot}-bench-pick", scene, "cup", picks, "pick"
    scene = restaurant("tiago")
    env = load_robot("tiago").envelope(0.75)
    rng = np.random.default_rng([20261224, 9])
    for obj in scene.objects:
        pts = clustered(rng, obj.position, 12, env.r_max + 0.2)
        yield f"tiago-restaurant-{obj.id}-grasp", scene, obj.id, pts, "grasp"
        yield f"tiago-restaurant-{obj.id}-pick", scene, obj.id, pts[::12], "pick"


def points_digest(points: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(points, dtype=np.float64).tobytes()).hexdigest()[:16]


def grasp_verdicts(scene: Scene, object_id: str, points: np.ndarray) -> list[bool]:
    from s3o_exec.dart_world import DartWorld
    from s3o_exec.trials import grasp_trials

    return [bool(v) for v in grasp_trials(DartWorld(scene), object_id, points)]


def pick_outcomes(scene: Scene, object_id: str, points: np.ndarray) -> list[dict[str, Any]]:
    """`DartWorld.pick`'s whole outcome at each landing, headed and base-checked as `pick_trials`
    does (None where `pick_trials` skips the landing: too far, or the base collides)."""
    from s3o_exec.dart_world import REACH_MARGIN, DartWorld

    world = DartWorld(scene)
    obj = scene.object(object_id)
    desc = world.description
    assert desc is not None
    env = desc.envelope(scene.table(obj.table).height)
    out: list[dict[str, Any]] = []
    for x, y in np.asarray(points, dtype=float):
        dx, dy = obj.position[0] - x, obj.position[1] - y
        d = math.hypot(dx, dy)
        if d > env.r_max + REACH_MARGIN:
            out.append({"skip": "far"})
            continue
        yaw = math.atan2(dy, dx) - (env.bearing_for(d) or 0.0)
        world.set_base(x, y, yaw)
        if world.base_collides(x, y, yaw):
            out.append({"skip": "base"})
            continue
        o = world.pick(object_id, (x, y, yaw))
        path = hashlib.sha256(np.asarray(o.path, dtype=np.float64).tobytes()).hexdigest()[:16]
        out.append({"reason": o.reason, "ik_error": float(o.ik_error), "duration_s": o.duration_s, "path": path})
    return out


def pick_verdicts(scene: Scene, object_id: str, points: np.ndarray) -> list[bool]:
    from s3o_exec.dart_world import DartWorld

    return [bool(v) for v in DartWorld(scene).pick_trials(object_id, points)]


def record() -> dict[str, Any]:
    doc: dict[str, Any] = {}
    for name, scene, oid, pts, kind in cases():
        entry: dict[str, Any] = {"points": points_digest(pts), "n": len(pts)}
        if kind == "grasp":
            entry["grasp"] = grasp_verdicts(scene, oid, pts)
        else:
            entry["outcomes"] = pick_outcomes(scene, oid, pts)
            entry["pick"] = pick_verdicts(scene, oid, pts)
        doc[name] = entry
    return doc


if __name__ == "__main__":
    REFERENCE.write_text(json.dumps(record(), sort_keys=True, indent=0) + "\n")
