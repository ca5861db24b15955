"""From a grounded task-level sequence to the `s3o-plan/1` record: goto poses facing the
objects they serve, the symbolic actions between them, and the plan's estimates. Kept apart
from the TAMP loop (`tamp`) so the loop stays about search."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from s3o_compile.statespace.sites import site_position
from s3o_ground.context import GroundingContext, Space
from s3o_ground.plan import GroundedPlan, GroundedStep
from s3o_ground.sequence import TaskSequence


def facing_yaw(pose: np.ndarray, targets: Sequence[tuple[float, float]], fallback: float) -> float:
    """Face the objects: the direction of the mean of the unit vectors towards them."""
    if not targets:
        return fallback
    d = np.asarray(targets, dtype=float) - pose
    d /= np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)[:, None]
    m = d.mean(axis=0)
    return float(math.atan2(m[1], m[0])) if np.hypot(*m) > 1e-9 else float(math.atan2(d[0, 1], d[0, 0]))


def build_plan(
    ctx: GroundingContext,
    method: str,
    backend: str,
    space: Space,
    seq: TaskSequence,
    poses: np.ndarray,
    feasibility: np.ndarray,
    utility: float,
    length: float,
    stats: dict[str, Any],
    timing: dict[str, float] | None,
) -> GroundedPlan:
    steps: list[GroundedStep] = []
    here, prev = space.task.start, np.asarray(ctx.start, dtype=float)
    k = 0
    for visit, pose in zip(seq.visits, poses):
        heading = float(math.atan2(pose[1] - prev[1], pose[0] - prev[0]))
        faced = [site_position(ctx.scene, s) for s in visit.sites]
        if not faced and visit.unloads and ctx.scene.drop_off is not None:
            faced = [ctx.scene.table(ctx.scene.drop_off).center]
        yaw = facing_yaw(pose, faced, heading)
        xyz = (round(float(pose[0]), 6), round(float(pose[1]), 6), round(yaw, 6))
        steps.append(GroundedStep("goto", pose=xyz, location=visit.location, origin=here))
        for action, o in visit.actions():
            if action == "unload":
                steps.append(GroundedStep("unload", location=visit.location))
                continue
            steps.append(GroundedStep(action, object=o, location=visit.location, feasibility=float(feasibility[k])))
            k += 1
        here, prev = visit.location, pose
    p = ctx.scene.params
    return GroundedPlan(
        scene=ctx.scene.name,
        scene_sha256=ctx.scene.sha256(),
        method=method,
        backend=backend,
        state_space=ctx.state_space,
        partition_rank=space.rank,
        symbolic_plan=seq.steps,
        symbolic_cost=seq.cost,
        steps=tuple(steps),
        utility=utility,
        expected_collected=seq.expected_goals(feasibility),
        estimated_execution_time_s=length / ctx.scene.robot.speed + p.delta * seq.manipulations,
        navigation_length_m=length,
        statistics=stats,
        timing=timing,
    )
