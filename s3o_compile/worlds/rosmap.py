"""ROS `map_server` maps (a YAML file beside a PGM or PNG image) as the scene's `map` element.

The YAML keys are map_server's: `image` (relative to the YAML file), `resolution` (m/cell),
`origin` [x, y, yaw], `negate`, `occupied_thresh`, `free_thresh` and `mode` (trinary, scale,
raw). They are checked here, with errors naming the YAML file and the key, before the scene
reader (which owns what the cells mean: `s3o_compile.scene.static_map`) sees them. The image
size is read from its header before anything is decoded, so a huge map fails at once.
"""

from __future__ import annotations

import math
import re
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from s3o_compile.errors import InputError

MAX_YAML_BYTES = 1 * 2**20
MAX_CELLS = 25_000_000  # 5,000 x 5,000 cells: 250 x 250 m at 0.05 m
MODES = ("trinary", "scale", "raw")
KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode")


@dataclass(frozen=True)
class RosMap:
    """A checked map YAML: its keys (image made absolute) and the image's size in cells."""

    yaml_path: Path
    image: Path
    resolution: float
    origin: tuple[float, float, float]
    negate: int
    occupied_thresh: float
    free_thresh: float
    mode: str
    cols: int
    rows: int

    def extent(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """((x0, y0), (x1, y1)) covered by the image (map_server: the bottom-left cell at `origin`)."""
        x0, y0 = self.origin[0], self.origin[1]
        return (x0, y0), (x0 + self.cols * self.resolution, y0 + self.rows * self.resolution)

    def element(self, image: str | None = None) -> dict[str, Any]:
        """The scene's `map` element (W1's keys); `image` as given, default the absolute path."""
        return {
            "image": image if image is not None else str(self.image),
            "resolution": self.resolution,
            "origin": list(self.origin),
            "negate": self.negate,
            "occupied_thresh": self.occupied_thresh,
            "free_thresh": self.free_thresh,
            "mode": self.mode,
        }


def read_ros_map(path: Path) -> RosMap:
    """Read and check a map_server YAML file and the header of its image."""
    document = _load_yaml(path)
    unknown = sorted(set(document) - set(KEYS))
    if unknown:
        raise InputError(f"{path}: {unknown[0]}: unknown key (map_server reads {', '.join(KEYS)})")
    if "image" not in document or not isinstance(document["image"], str) or not document["image"].strip():
        raise InputError(f"{path}: image: required, the map image's file name")
    image = Path(document["image"].strip())
    image = image if image.is_absolute() else path.parent / image
    if not image.is_file():
        raise InputError(f"{path}: image: {image} does not exist")
    resolution = _number(document, "resolution", path, None)
    if not 1e-4 <= resolution <= 100.0:
        raise InputError(f"{path}: resolution: must be in [0.0001, 100] m per cell, got {resolution:g}")
    origin = document.get("origin")
    if origin is None:
        raise InputError(f"{path}: origin: required, [x, y, yaw] of the image's bottom-left cell")
    numbers = [_as_number(v) for v in origin] if isinstance(origin, list) else []
    if len(numbers) != 3 or any(v is None for v in numbers):
        raise InputError(f"{path}: origin: expected [x, y, yaw], got {origin!r}")
    ox, oy, oyaw = (float(v) for v in numbers if v is not None)
    if not all(math.isfinite(v) and abs(v) <= 1e5 for v in (ox, oy, oyaw)):
        raise InputError(f"{path}: origin: numbers must be finite and at most 1e5, got {origin!r}")
    if abs(oyaw) > 1e-9:
        raise InputError(f"{path}: origin: a rotated map (yaw {oyaw:g}) is not supported; yaw must be 0")
    negate = document.get("negate", 0)
    if negate not in (0, 1) or isinstance(negate, float):
        raise InputError(f"{path}: negate: must be 0 or 1, got {negate!r}")
    occupied = _number(document, "occupied_thresh", path, 0.65)
    free = _number(document, "free_thresh", path, 0.196)
    for key, value in (("occupied_thresh", occupied), ("free_thresh", free)):
        if not 0.0 <= value <= 1.0:
            raise InputError(f"{path}: {key}: must be in [0, 1], got {value:g}")
    if not free < occupied:
        raise InputError(f"{path}: free_thresh: must be below occupied_thresh ({free:g} >= {occupied:g})")
    mode = document.get("mode", "trinary")
    if mode not in MODES:
        raise InputError(f"{path}: mode: must be one of {', '.join(MODES)}, got {mode!r}")
    cols, rows = image_size(image)
    if cols * rows > MAX_CELLS:
        raise InputError(f"{path}: image: {cols} x {rows} cells; maps are read up to {MAX_CELLS:.3g} cells")
    return RosMap(path, image, resolution, (ox, oy, 0.0), int(negate), occupied, free, mode, cols, rows)


def _load_yaml(path: Path) -> dict[str, Any]:
    try:
        import yaml  # type: ignore[import-untyped]
    except ImportError:  # pragma: no cover - PyYAML comes with the project's dependencies
        raise InputError(f"{path}: reading a map YAML needs PyYAML (pip install pyyaml)") from None
    try:
        if path.stat().st_size > MAX_YAML_BYTES:
            raise InputError(f"{path}: larger than {MAX_YAML_BYTES // 2**20} MiB; not a map_server YAML")
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read ({getattr(exc, 'strerror', None) or exc})") from None
    try:
        document = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = getattr(exc, "problem", None) or "not YAML"
        raise InputError(f"{path}: {where}malformed YAML ({problem})") from None
    if not isinstance(document, dict):
        raise InputError(f"{path}: expected a YAML mapping of map_server keys")
    return document


# YAML 1.1 (PyYAML) reads `5e-2` as a string; map_server's yaml-cpp reads it as a double.
_DECIMAL = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def _as_number(value: Any) -> float | None:
    """The value as map_server would read a double, or None."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str) and _DECIMAL.fullmatch(value.strip()):
        return float(value)
    return None


def _number(document: dict[str, Any], key: str, path: Path, default: float | None) -> float:
    if key not in document:
        if default is None:
            raise InputError(f"{path}: {key}: required")
        return default
    value = document[key]
    number = _as_number(value)
    if number is None or not math.isfinite(number):
        raise InputError(f"{path}: {key}: expected a finite number, got {value!r}")
    return number


def image_size(path: Path) -> tuple[int, int]:
    """(cols, rows) from a PNG or PNM header without decoding the pixels."""
    try:
        with path.open("rb") as handle:
            head = handle.read(512)
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror or exc})") from None
    if head.startswith(b"\x89PNG\r\n\x1a\n") and len(head) >= 24:
        cols, rows = struct.unpack(">II", head[16:24])
        return int(cols), int(rows)
    if head[:1] == b"P" and head[1:2] in b"123456":
        tokens: list[bytes] = []
        for line in head[2:].split(b"\n"):
            tokens += line.split(b"#", 1)[0].split()
            if len(tokens) >= 2:
                break
        if len(tokens) >= 2 and tokens[0].isdigit() and tokens[1].isdigit():
            return int(tokens[0]), int(tokens[1])
    raise InputError(f"{path}: not a PGM/PPM or PNG image (map images are read in those formats)")
