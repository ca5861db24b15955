"""The task families of `s3o bench generate` beyond the collect-only ones (`suite`).

- `tidy-place`: place goals, unlimited bin (a third of the objects go to another location);
- `tidy-capacity`: collect only, a bin of capacity 3 emptied at a drop-off;
- `tidy-both`: a quarter of the objects placed, the rest into a bin of capacity 3.

All three are `synthetic_tidy_task`s (the compiler refuses tidy scenes until the optimiser
handles their sites, so there is no geometry-backed tidy family yet); a size is the number of
locations, start included, with 1.5 objects per goal location as in `synthetic`. The PDDL
domain of a capacity task differs from that of an unlimited bin (bin levels), hence one IPC
folder per variant. `homes`: the top-1 partition of a compiled generated home of N objects
(`s3o_compile.scene.home`), like `restaurant` for restaurants.
"""

from __future__ import annotations

import json
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from s3o_compile.bench.synthetic import synthetic_tidy_task
from s3o_compile.task import Task

if TYPE_CHECKING:
    from s3o_compile.scene import Scene

TIDY_CAPACITY = 3
# family -> (share of the objects with a place goal, bin capacity or None)
TIDY_VARIANTS: dict[str, tuple[float, int | None]] = {
    "tidy-place": (1 / 3, None),
    "tidy-capacity": (0.0, TIDY_CAPACITY),
    "tidy-both": (1 / 4, TIDY_CAPACITY),
}
TIDY_FAMILIES = tuple(TIDY_VARIANTS)


def tidy_family(family: str, sizes: Sequence[int], per_size: int, seed: int) -> list[tuple[Task, int]]:
    """(task, its generator seed) per instance of one tidy variant."""
    share, capacity = TIDY_VARIANTS[family]
    offset = TIDY_FAMILIES.index(family) * 10_007  # the variants draw different rooms
    tasks = []
    for n in sizes:
        n_objects = int(round(1.5 * (n - 1)))
        n_place = max(1, int(round(share * n_objects))) if share else 0
        for i in range(per_size):
            s = seed * 100_003 + n * 101 + i + offset
            tasks.append((synthetic_tidy_task(n, s, n_objects, n_place, capacity), s))
    return tasks


def compiled_top1(scene: Scene, seed: int) -> Task:
    """The top-1 partition of `scene`, compiled with the compiler's defaults (k = 1)."""
    from s3o_compile.compiler import compile_scene

    with tempfile.TemporaryDirectory(prefix="s3o-bench-") as tmp:
        folder = compile_scene(scene, Path(tmp), k=1, seed=seed)
        return Task.from_json(json.loads((folder / "k1" / "task.json").read_text()))


def homes_family(sizes: Sequence[int], per_size: int, seed: int) -> list[tuple[Task, int]]:
    """Top-1 partitions of compiled generated homes with N objects, with the generator's seed."""
    from s3o_compile.scene.home import generate_home
    from s3o_compile.scene.home_spec import MAX_OBJECTS

    tasks = []
    for n in [s for s in sizes if s <= MAX_OBJECTS]:
        for i in range(per_size):
            scene_seed = seed * 1000 + n * 10 + i
            scene = generate_home(scene_seed, n, name=f"home-o{n:02d}-{i + 1}")
            tasks.append((compiled_top1(scene, seed), scene_seed))
    return tasks
