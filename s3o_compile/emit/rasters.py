"""`rasters.npz`: the compiler's Fea^m heatmaps and Voronoi cell raster, for the grounding stage.

Grounding samples base poses from exactly the heatmaps and regions the compiler scored, so it
reads them from here instead of rerunning perception (no torch, no feasibility model). The
file is an uncompressed zip of `.npy` arrays written with fixed metadata (dates, modes), so
the same arrays give the same bytes on every run and machine (no zlib involved):

- `shape` int64 (2,): the frame's (rows, cols);
- `heat_boxes` int32 (n, 4): per heatmap (the rows of `statespace.sites.catalogue`: every object in
  scene order, then a tidy scene's place targets and drop-off) the window (r0, c0, r1, c1)
  outside which its heatmap is 0; `heat_NNN` the window's values, uint16 in units of
  1/4096 when every value is such a multiple (the learned model quantises to it), float32
  otherwise (lossless either way);
- `cells_box` int32 (4,) and `cells` (int8 or int16): the window of the Voronoi label raster
  (site index, -1 where no cell) outside which it is -1. A partition's region raster is
  `Partition.relabel(cells)`.
"""

from __future__ import annotations

import io
import math
import zipfile
import zlib
from pathlib import Path
from typing import IO

import numpy as np

from s3o_compile.errors import InputError

FILE = "rasters.npz"
QUANTUM = 4096.0
_DATE = (1980, 1, 1, 0, 0, 0)


def window_box(mask: np.ndarray) -> tuple[int, int, int, int]:
    """The bounding window (r0, c0, r1, c1) of a 2-D mask's true cells, (0, 0, 0, 0) if none
    (from row and column `any`s: a full-frame `nonzero` per heatmap was most of `encode`)."""
    rows = np.flatnonzero(mask.any(axis=1))
    if rows.size == 0:
        return (0, 0, 0, 0)
    cols = np.flatnonzero(mask[rows[0] : rows[-1] + 1].any(axis=0))
    return int(rows[0]), int(cols[0]), int(rows[-1]) + 1, int(cols[-1]) + 1


def _npy(a: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.lib.format.write_array(buf, np.ascontiguousarray(a), version=(1, 0), allow_pickle=False)
    return buf.getvalue()


def encode(heat: np.ndarray, cells: np.ndarray) -> bytes:
    """The bytes of `rasters.npz` for heatmaps (n, rows, cols) in [0, 1] and labels (rows, cols)."""
    heat = np.asarray(heat, dtype=np.float32)
    cells = np.asarray(cells)
    if heat.shape[1:] != cells.shape:
        raise ValueError(f"heatmaps {heat.shape} and cells {cells.shape} differ in frame")
    arrays: dict[str, np.ndarray] = {"shape": np.array(cells.shape, dtype=np.int64)}
    boxes = np.zeros((heat.shape[0], 4), dtype=np.int32)
    for i, h in enumerate(heat):
        r0, c0, r1, c1 = boxes[i] = window_box(h > 0)
        window = h[r0:r1, c0:c1]
        scaled = window.astype(np.float64) * QUANTUM
        exact = np.array_equal(np.round(scaled), scaled) and np.array_equal(
            np.round(scaled).astype(np.float32) / np.float32(QUANTUM), window
        )
        arrays[f"heat_{i:03d}"] = np.round(scaled).astype(np.uint16) if exact else window
    arrays["heat_boxes"] = boxes
    r0, c0, r1, c1 = box = window_box(cells >= 0)
    arrays["cells_box"] = np.array(box, dtype=np.int32)
    small = cells.size == 0 or int(cells.max(initial=-1)) < 127
    arrays["cells"] = cells[r0:r1, c0:c1].astype(np.int8 if small else np.int16)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_STORED) as zf:
        for name in sorted(arrays):
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_DATE)
            info.compress_type = zipfile.ZIP_STORED
            info.create_system = 3
            info.external_attr = 0o644 << 16
            zf.writestr(info, _npy(arrays[name]))
    return out.getvalue()


def write_rasters(path: Path, heat: np.ndarray, cells: np.ndarray) -> None:
    Path(path).write_bytes(encode(heat, cells))


def read_rasters(path: Path, n_objects: int, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """(heat float32 (n, rows, cols), cells int16 (rows, cols)) for `n_objects` heatmaps (the
    rows of the scene's catalogue) on a frame of `shape`. Every array is validated before it is
    used: its .npy header first (dtype as `encode` writes it, shape against the frame and the
    catalogue, so a header claiming a huge array is refused before anything is allocated), then
    its values (heat finite in [0, 1], cells -1 or a catalogue index). InputError naming `path`
    and what is wrong otherwise."""
    path = Path(path)
    rows, cols = (int(v) for v in shape)
    heat_names = [f"heat_{i:03d}" for i in range(n_objects)]
    specs: dict[str, tuple[tuple[str, ...], tuple[int, ...], bool]] = {  # dtypes, shape, exactly?
        "shape": (("<i8",), (2,), True),
        "heat_boxes": (("<i4",), (n_objects, 4), True),
        "cells_box": (("<i4",), (4,), True),
        "cells": (("|i1", "<i2"), (rows, cols), False),
    } | {name: (("<u2", "<f4"), (rows, cols), False) for name in heat_names}
    data = _read_arrays(path, specs)
    if tuple(int(x) for x in data["shape"]) != (rows, cols):
        raise InputError(f"{path}: shape: expected {(rows, cols)}, got {tuple(int(x) for x in data['shape'])}")
    boxes = data["heat_boxes"]
    heat = np.zeros((n_objects, rows, cols), dtype=np.float32)
    for i, name in enumerate(heat_names):
        heat[i] = _paste(path, name, data[name], boxes[i], (rows, cols), 0.0)
        if data[name].dtype == np.uint16:
            heat[i] /= np.float32(QUANTUM)
    if not np.isfinite(heat).all() or heat.min(initial=0.0) < 0 or heat.max(initial=0.0) > 1:
        raise InputError(f"{path}: heatmaps outside [0, 1]")
    window = data["cells"]
    if window.size:
        low, high = int(window.min()), int(window.max())
        if low < -1:
            raise InputError(f"{path}: cells: label {low} is negative (only -1, no cell, may be)")
        if high >= n_objects:
            raise InputError(f"{path}: cells: label {high} is not a site (the catalogue has {n_objects})")
    cells = _paste(path, "cells", window, data["cells_box"], (rows, cols), -1).astype(np.int16)
    return heat, cells


def _read_arrays(path: Path, specs: dict[str, tuple[tuple[str, ...], tuple[int, ...], bool]]) -> dict[str, np.ndarray]:
    """The named `.npy` members of the zip at `path`, each header checked against its spec
    (allowed dtypes, the shape exactly or an upper bound per axis) before its data is read."""
    try:
        with zipfile.ZipFile(path) as zf:
            members = {info.filename.removesuffix(".npy"): info for info in zf.infolist()}
            missing = sorted(set(specs) - set(members))
            if missing:
                raise InputError(f"{path}: missing array {missing[0]}")
            out = {}
            for name in sorted(specs):
                with zf.open(members[name]) as fp:
                    out[name] = _read_npy(path, name, fp, *specs[name])
            return out
    except InputError:
        raise
    except (OSError, ValueError, zipfile.BadZipFile, EOFError, zlib.error, NotImplementedError) as exc:
        raise InputError(f"{path}: not a readable rasters file ({exc})") from None


def _read_npy(
    path: Path, name: str, fp: IO[bytes], dtypes: tuple[str, ...], shape: tuple[int, ...], exact: bool
) -> np.ndarray:
    version = np.lib.format.read_magic(fp)
    if version == (1, 0):
        got, fortran, dtype = np.lib.format.read_array_header_1_0(fp)
    elif version == (2, 0):
        got, fortran, dtype = np.lib.format.read_array_header_2_0(fp)
    else:
        raise InputError(f"{path}: {name}: unsupported .npy format version {version[0]}.{version[1]}")
    if dtype.str not in dtypes:
        raise InputError(f"{path}: {name}: expected dtype {' or '.join(np.dtype(d).name for d in dtypes)}, got {dtype}")
    if exact and got != shape:
        raise InputError(f"{path}: {name}: expected shape {shape}, got {got}")
    if len(got) != len(shape) or any(g > s for g, s in zip(got, shape)):
        raise InputError(f"{path}: {name}: shape {got} does not fit the frame {shape}")
    size = math.prod(got) * dtype.itemsize  # bounded by the frame now: safe to read
    raw = fp.read(size)
    if len(raw) != size:
        raise InputError(f"{path}: {name}: truncated ({len(raw)} of {size} bytes)")
    return np.frombuffer(raw, dtype=dtype).reshape(got, order="F" if fortran else "C")


def _paste(
    path: Path, name: str, window: np.ndarray, box: np.ndarray, shape: tuple[int, int], fill: float
) -> np.ndarray:
    r0, c0, r1, c1 = (int(v) for v in np.asarray(box).reshape(-1)[:4]) if np.asarray(box).size == 4 else (-1,) * 4
    if not (0 <= r0 <= r1 <= shape[0] and 0 <= c0 <= c1 <= shape[1]) or window.shape != (r1 - r0, c1 - c0):
        raise InputError(
            f"{path}: {name}: window {tuple(np.asarray(box).reshape(-1))} does not fit shape {window.shape}"
        )
    if window.dtype.kind not in "iuf":
        raise InputError(f"{path}: {name}: expected numbers, got dtype {window.dtype}")
    out = np.full(shape, fill, dtype=np.float32 if window.dtype.kind in "uf" else np.int32)
    out[r0:r1, c0:c1] = window
    return out
