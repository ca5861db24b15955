"""Write the shipped robots' derivations (`s3o_compile/robot/derived.json`): the footprint and
the reach envelopes at each robot's reference table heights, computed afresh (no cache, no
shipped entry) and keyed exactly as a load keys them (`s3o_compile.robot.derived`).

Run `python -m s3o_compile.robot.ship_derived` after changing a shipped robot file, its URDF
or meshes, the deriving code or a library version: until then the shipped entries' keys do not
match, loads compute as before, and `tests/test_robot_shipped_derived.py` says so.
"""

from __future__ import annotations

import json
import sys
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from s3o_compile.io.output import write_text_atomic
from s3o_compile.robot import clear_cache, derived, load_robot, shipped_robots

FORMAT = "s3o-robot-derived-shipped/1"


def derivations(name: str) -> dict[str, Any]:
    """One robot's derivations as a fresh load computes and caches them."""
    with tempfile.TemporaryDirectory() as tmp, derived.computed_only(Path(tmp)):
        clear_cache()
        try:
            robot = load_robot(name)
            if robot.derived_key is None:
                raise RuntimeError(f"{name}: its files cannot be read, nothing to ship")
            _ = robot.reach  # the envelopes at the reference table heights
            return derived.read(robot.name, robot.derived_key)
        finally:
            clear_cache()


def document(names: Iterable[str]) -> str:
    """The shipped file: the derivations per robot and the library versions they were computed
    with (in every key too; written out to tell a version mismatch from stale entries)."""
    robots = {n: derivations(n) for n in names}
    return (
        json.dumps({"format": FORMAT, "libraries": derived.libraries(), "robots": robots}, sort_keys=True, indent=1)
        + "\n"
    )


def ship(names: Iterable[str] = ()) -> Path:
    """Write `derived.SHIPPED` for `names` (default every shipped robot)."""
    write_text_atomic(derived.SHIPPED, document(list(names) or shipped_robots()))
    derived.forget_shipped()
    return derived.SHIPPED


if __name__ == "__main__":
    print(ship(sys.argv[1:]))
