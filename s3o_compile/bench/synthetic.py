"""Synthetic symbolic tasks from random point sets, for solver tests and benchmarks.

Costs follow the compiler's formula round(10 * (len/v + gamma)) with the scene format's
default constants, with len the straight-line distance (what the geodesic is in free space),
so these tasks have the cost structure of compiled restaurants at any size.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from s3o_compile.task import START, Task

SPEED, GAMMA, DELTA = 0.4, 20.0, 5.0


def travel_matrix(points: np.ndarray, speed: float = SPEED, gamma: float = GAMMA) -> tuple[tuple[int, ...], ...]:
    n = len(points)
    return tuple(
        tuple(0 if i == j else int(round(10 * (math.dist(points[i], points[j]) / speed + gamma))) for j in range(n))
        for i in range(n)
    )


def synthetic_task(
    n_locations: int, seed: int, n_objects: int | None = None, size_m: float = 10.0, name: str | None = None
) -> Task:
    """`n_locations` locations (start included) at random points of a `size_m` square room;
    `n_objects` (default 1.5 per non-start location) goal objects, every location holding one."""
    if n_locations < 2:
        raise ValueError("n_locations must be >= 2")
    rng = np.random.default_rng(seed)
    points = rng.uniform(0.0, size_m, size=(n_locations, 2))
    k = n_locations - 1
    n_objects = int(round(1.5 * k)) if n_objects is None else n_objects
    if n_objects < k:
        raise ValueError("n_objects must be >= n_locations - 1")
    owner = np.concatenate([np.arange(k), rng.integers(0, k, size=n_objects - k)])
    locations = (START,) + tuple(f"loc{i + 1:02d}" for i in range(k))
    placement = tuple(sorted((f"obj{j + 1:02d}", locations[int(owner[j]) + 1]) for j in range(n_objects)))
    name = name or f"synthetic-n{n_locations:02d}-s{seed}"
    return Task(
        domain_name=name,
        scene_name=name,
        scene_sha256="0" * 64,
        rank=1,
        locations=locations,
        placement=placement,
        travel=travel_matrix(points),
        pickup_cost=int(round(10 * DELTA)),
        representatives=tuple((round(float(x), 3), round(float(y), 3)) for x, y in points),
        params=(("delta", DELTA), ("gamma", GAMMA), ("seed", seed), ("speed", SPEED)),
    )


def synthetic_tidy_task(
    n_locations: int, seed: int, n_objects: int, n_place: int, capacity: int | None, size_m: float = 10.0
) -> Task:
    """A synthetic tidy task: `synthetic_task`'s locations and objects, the first `n_place`
    objects to be placed at a random other location, the rest collected into a bin of
    `capacity` (None: no limit) that is emptied at a random drop-off location."""
    name = f"tidy-n{n_locations:02d}-o{n_objects:02d}-p{n_place}-c{capacity or 0}-s{seed}"
    base = synthetic_task(n_locations, seed, n_objects, size_m, name)
    rng = np.random.default_rng([seed, 1])
    others = base.locations[1:]
    places = tuple((o, others[int(rng.integers(len(others)))]) for o, _ in base.placement[:n_place])
    drop = others[int(rng.integers(len(others)))] if capacity is not None else None
    return dataclasses.replace(base, places=places, capacity=capacity, drop_off=drop)
