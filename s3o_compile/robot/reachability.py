"""Reachability maps: the measured share of grasps a URDF robot achieves, base-relative.

A capability map in the sense of Zacharias et al. (and of ROS's reuleaux): per table height,
a polar grid of grasp positions around the base centre (ring r, bearing theta in the base
frame), and per cell how many of a few seeded grasp positions inside it DART solved by IK
with a collision-free arm (`s3o robot calibrate`, `s3o_exec.calibrate`: this module only reads
and uses maps, in numpy). A map is keyed by the sha256 of what it depends on (the robot file,
its URDF and SRDF bytes, the table height and the calibration parameters), so an edited robot
is never served a stale map. Maps ship for the shipped robots (`calibrations/`) and are cached
in `$S3O_CACHE/reachability/` (default the XDG cache folder) for others.

The geometric model reads `along(envelope.bearing_for)`: per distance, the success share at
the bearing the executor and the Monte-Carlo trials turn the object to before a pick (the
reach envelope's, nearest straight ahead). Heights between two calibrated ones blend them
linearly.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.errors import InputError

FORMAT = "s3o-reachability/1"
VERSION = 1  # of the calibration procedure: part of every key
SHIPPED_DIR = Path(__file__).with_name("calibrations")
BLEND_SPAN = 0.3  # m: the farthest calibrated height a blend may use on either side


@dataclass(frozen=True)
class CalibrationParams:
    """The grid and sampling of a calibration (all part of its key)."""

    ring_m: float = 0.05
    r_limit: float = 1.5
    bearing_step_deg: float = 15.0
    bearing_limit_deg: float = 90.0
    samples: int = 6
    seed: int = 0
    edge_clearance: float = 0.02  # m between the base's extent and the table edge
    object_inset: float = 0.03  # m an object stands inside the table edge at least

    def ring_edges(self) -> np.ndarray:
        n = int(round(self.r_limit / self.ring_m))
        return np.round(np.arange(n + 1) * self.ring_m, 6)

    def bearings_deg(self) -> np.ndarray:
        n = int(round(self.bearing_limit_deg / self.bearing_step_deg))
        return np.round(np.arange(-n, n + 1) * self.bearing_step_deg, 6)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


DEFAULT = CalibrationParams()


@dataclass(frozen=True, eq=False)
class ReachProfile:
    """A map's success share by distance along one heading rule (`ReachabilityMap.along`):
    linear between ring centres, 0 beyond the last ring; what `ArmReach.weight` is called with."""

    ring_edges: np.ndarray  # (rings + 1,) m
    share: np.ndarray  # (rings,) in [0, 1]

    def __call__(self, d: np.ndarray | float) -> np.ndarray:
        centres = (self.ring_edges[:-1] + self.ring_edges[1:]) / 2
        return np.interp(np.asarray(d, dtype=float), centres, self.share, left=float(self.share[0]), right=0.0)

    @property
    def empty(self) -> bool:
        return not bool((self.share > 0).any())

    @property
    def r_min(self) -> float:
        """Inner edge of the first ring with successes (0 when none)."""
        hit = np.flatnonzero(self.share > 0)
        return float(self.ring_edges[hit[0]]) if hit.size else 0.0

    @property
    def r_max(self) -> float:
        """Outer edge of the last ring with successes (0 when none)."""
        hit = np.flatnonzero(self.share > 0)
        return float(self.ring_edges[hit[-1] + 1]) if hit.size else 0.0


@dataclass(frozen=True, eq=False)
class ReachabilityMap:
    """Success shares of grasps on a base-relative polar grid at one table height."""

    robot: str
    table_height: float
    grasp_height: float
    key: str
    params: CalibrationParams
    ring_edges: np.ndarray  # (rings + 1,) m
    bearings: np.ndarray  # (bearings,) rad, cell centres
    fraction: np.ndarray  # (rings, bearings) in [0, 1]
    successes: np.ndarray | None = field(default=None, repr=False)  # counts (None for a blend)
    trials: np.ndarray | None = field(default=None, repr=False)

    @classmethod
    def from_counts(
        cls,
        robot: str,
        table_height: float,
        grasp_height: float,
        key: str,
        params: CalibrationParams,
        successes: np.ndarray,
        trials: np.ndarray,
    ) -> ReachabilityMap:
        s, t = np.asarray(successes, dtype=np.int64), np.asarray(trials, dtype=np.int64)
        frac = np.divide(s, t, out=np.zeros(s.shape, dtype=float), where=t > 0)
        bearings = np.radians(params.bearings_deg())
        return cls(robot, table_height, grasp_height, key, params, params.ring_edges(), bearings, frac, s, t)

    @classmethod
    def disk(cls, reach: float, table_height: float, params: CalibrationParams = DEFAULT) -> ReachabilityMap:
        """The built-in robot's map: every grasp within `reach` succeeds, none beyond."""
        edges = params.ring_edges()
        inside = (edges[1:] <= reach + 1e-9).astype(float)
        bearings = np.radians(params.bearings_deg())
        frac = np.repeat(inside[:, None], len(bearings), axis=1)
        return cls("built-in", table_height, table_height, "", params, edges, bearings, frac)

    @property
    def centres(self) -> np.ndarray:
        return (self.ring_edges[:-1] + self.ring_edges[1:]) / 2

    def _column(self, bearing: float) -> np.ndarray:
        return self.fraction[:, int(np.argmin(np.abs(self.bearings - bearing)))]

    def at(self, r: np.ndarray | float, bearing: np.ndarray | float = 0.0) -> np.ndarray:
        """Success share of a grasp at distance r and base-frame bearing (nearest bearing
        cell, linear in r between ring centres, 0 beyond the last ring)."""
        r, bearing = np.broadcast_arrays(np.asarray(r, dtype=float), np.asarray(bearing, dtype=float))
        wrapped = np.mod(bearing + math.pi, 2 * math.pi) - math.pi
        col = np.argmin(np.abs(self.bearings[None, :] - wrapped.reshape(-1, 1)), axis=1)
        out = np.zeros(r.size)
        flat = r.reshape(-1)
        for c in np.unique(col):
            sel = col == c
            out[sel] = self._interp(flat[sel], self.fraction[:, c])
        outside = np.abs(wrapped.reshape(-1)) > self.bearings.max() + math.radians(self.params.bearing_step_deg) / 2
        out[outside] = 0.0
        return out.reshape(r.shape)

    def facing(self, d: np.ndarray | float) -> np.ndarray:
        """Success share for an object straight ahead at horizontal distance d."""
        return self._interp(np.asarray(d, dtype=float), self._column(0.0))

    def along(self, bearing_at: Callable[[float], float | None]) -> ReachProfile:
        """The success share per ring at the bearing the base turns the object to there
        (`bearing_at(d)`, None: straight ahead). The executor and the Monte-Carlo trials turn
        a URDF robot by its reach envelope's `bearing_for` before a pick (the PR2's right arm
        reaches far only to its right), so that is the profile the geometric model reads."""
        bearings = [bearing_at(float(d)) for d in self.centres]
        return ReachProfile(self.ring_edges, self.at(self.centres, np.array([b or 0.0 for b in bearings])))

    def _interp(self, d: np.ndarray, column: np.ndarray) -> np.ndarray:
        return np.interp(d, self.centres, column, left=float(column[0]), right=0.0)

    @property
    def r_min(self) -> float:
        """Inner edge of the first ring with successes straight ahead (0 when none)."""
        hit = np.flatnonzero(self._column(0.0) > 0)
        return float(self.ring_edges[hit[0]]) if hit.size else 0.0

    @property
    def r_max(self) -> float:
        """Outer edge of the last ring with successes straight ahead (0 when none)."""
        hit = np.flatnonzero(self._column(0.0) > 0)
        return float(self.ring_edges[hit[-1] + 1]) if hit.size else 0.0

    @property
    def empty(self) -> bool:
        return not bool((self._column(0.0) > 0).any())

    def to_json(self) -> dict[str, Any]:
        if self.successes is None or self.trials is None:
            raise ValueError("a blended map has no counts to write")
        return {
            "format": FORMAT,
            "robot": self.robot,
            "key": self.key,
            "table_height": self.table_height,
            "grasp_height": self.grasp_height,
            "parameters": self.params.to_json(),
            "ring_edges": [float(v) for v in self.ring_edges],
            "bearings_deg": [float(v) for v in self.params.bearings_deg()],
            "successes": self.successes.tolist(),
            "trials": self.trials.tolist(),
        }

    @classmethod
    def from_json(cls, doc: dict[str, Any], source: str = "map") -> ReachabilityMap:
        try:
            if doc.get("format") != FORMAT:
                raise InputError(f"{source}: format: expected {FORMAT!r}")
            params = CalibrationParams(**doc["parameters"])
            s, t = np.asarray(doc["successes"], dtype=np.int64), np.asarray(doc["trials"], dtype=np.int64)
            shape = (len(params.ring_edges()) - 1, len(params.bearings_deg()))
            if s.shape != shape or t.shape != shape or (s > t).any() or (s < 0).any():
                raise InputError(
                    f"{source}: successes/trials: expected {shape[0]} x {shape[1]} counts, successes <= trials"
                )
            return cls.from_counts(
                str(doc["robot"]), float(doc["table_height"]), float(doc["grasp_height"]), str(doc["key"]), params, s, t
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(f"{source}: not a valid {FORMAT} file ({exc})") from None


def dumps_map(m: ReachabilityMap) -> str:
    """The map's file text: sorted keys, one ring per line (deterministic)."""
    doc = m.to_json()
    head = {k: v for k, v in doc.items() if k not in ("successes", "trials")}
    lines = json.dumps(head, sort_keys=True, indent=1)[:-2]
    for name in ("successes", "trials"):
        rows = ",\n  ".join(json.dumps(row) for row in doc[name])
        lines += f',\n "{name}": [\n  {rows}\n ]'
    return lines + "\n}\n"


def _sha(path: Path | None) -> str | None:
    return None if path is None else hashlib.sha256(Path(path).read_bytes()).hexdigest()


def inputs(desc: Any) -> dict[str, Any]:
    """What a calibration depends on besides its parameters: the files' hashes."""
    return {
        "robot_sha256": _sha(Path(desc.source)),
        "urdf_sha256": _sha(Path(desc.urdf)),
        "srdf_sha256": _sha(desc.srdf),
        "version": VERSION,
    }


def height_mm(table_height: float) -> int:
    return int(round(float(table_height) * 1000))


def calibration_key(desc: Any, table_height: float, params: CalibrationParams = DEFAULT) -> str:
    """The content hash of a calibration: robot file + URDF + SRDF bytes, height (mm), parameters."""
    text = json.dumps(
        {"inputs": inputs(desc), "table_height_mm": height_mm(table_height), "parameters": params.to_json()},
        sort_keys=True,
    )
    return hashlib.sha256(text.encode()).hexdigest()


def cache_dir() -> Path:
    """`$S3O_CACHE`, else `$XDG_CACHE_HOME/s3o`, else `~/.cache/s3o`."""
    if os.environ.get("S3O_CACHE"):
        return Path(os.environ["S3O_CACHE"]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "s3o"


def file_name(robot: str, table_height: float, key: str) -> str:
    return f"{robot}-h{height_mm(table_height)}-{key[:16]}.json"


def map_path(desc: Any, table_height: float, params: CalibrationParams = DEFAULT) -> Path:
    """Where the cache keeps this calibration."""
    return (
        cache_dir() / "reachability" / file_name(desc.name, table_height, calibration_key(desc, table_height, params))
    )


def read_map(path: Path) -> ReachabilityMap:
    try:
        doc = json.loads(Path(path).read_text())
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: cannot read the reachability map ({exc})") from None
    return ReachabilityMap.from_json(doc, str(path))


def stored_map(desc: Any, table_height: float, params: CalibrationParams = DEFAULT) -> ReachabilityMap | None:
    """The calibrated map of exactly this robot file, height and parameters (shipped first,
    then the cache), or None."""
    key = calibration_key(desc, table_height, params)
    name = file_name(desc.name, table_height, key)
    for folder in (SHIPPED_DIR, cache_dir() / "reachability"):
        path = folder / name
        if path.is_file():
            try:
                m = read_map(path)
            except InputError:
                continue  # a damaged cache file is a miss
            if m.key == key:
                return m
    return None


def calibrated_heights(desc: Any, params: CalibrationParams = DEFAULT) -> tuple[float, ...]:
    """Table heights (m) with a stored map of this robot file and parameters."""
    heights = set()
    for folder in (SHIPPED_DIR, cache_dir() / "reachability"):
        for path in folder.glob(f"{desc.name}-h*-*.json") if folder.is_dir() else ():
            mm = path.name[len(desc.name) + 2 :].split("-", 1)[0]
            if mm.isdigit() and path.name == file_name(
                desc.name, int(mm) / 1000, calibration_key(desc, int(mm) / 1000, params)
            ):
                heights.add(int(mm) / 1000)
    return tuple(sorted(heights))


def find_map(desc: Any, table_height: float) -> ReachabilityMap | None:
    """The map the geometric model uses at this height: the calibrated one, else a linear blend
    of the nearest calibrated heights below and above (each within `BLEND_SPAN`), else None."""
    return _find(desc, height_mm(table_height))


@lru_cache(maxsize=256)
def _find(desc: Any, mm: int) -> ReachabilityMap | None:
    h = mm / 1000
    exact = stored_map(desc, h)
    if exact is not None:
        return exact
    heights = calibrated_heights(desc)
    below = [x for x in heights if h - BLEND_SPAN <= x < h]
    above = [x for x in heights if h < x <= h + BLEND_SPAN]
    if not below or not above:
        return None
    lo, hi = stored_map(desc, below[-1]), stored_map(desc, above[0])
    if lo is None or hi is None:
        return None
    w = (h - lo.table_height) / (hi.table_height - lo.table_height)
    frac = (1 - w) * lo.fraction + w * hi.fraction
    grasp = h + (lo.grasp_height - lo.table_height)
    return ReachabilityMap(desc.name, h, grasp, "", lo.params, lo.ring_edges, lo.bearings, frac)


def clear_cache() -> None:
    """Forget looked-up maps (tests and benchmarks calibrate into fresh cache folders)."""
    _find.cache_clear()
