"""The learned model's data: object-centred crops, input channels, labels, augmentations, files.

A sample is one object of one scene:

* `image`: the overhead camera image (`render_overhead`) cropped to `size_m` x `size_m`
  around the object at `pixels` x `pixels` (`crop_around`), uint8 RGB;
* `trials`, `successes`: per crop pixel, how many commanded base positions fell in that
  pixel and how many of their (noisy) executions picked the object. The loss is the
  binomial log-likelihood of these counts, i.e. BCE on the sampled pixels.

Crop pixel (i, j) shows the world point `(cx + (j + 0.5 - P/2) s, cy - (i + 0.5 - P/2) s)`
with `s = size_m / P` (as `crop_around`), so the object sits exactly at the array centre and
`np.rot90` / flips of a crop are crops of the rotated / mirrored scene about the object: the
geometric augmentations are exact, provided the labels are transformed with the image.

The network reads `CHANNELS` channels: RGB scaled to [-0.5, 0.5], a target marker (a disc of
`MARKER_RADIUS` at the object: it names which object of the crop is meant) and the distance
from the object in metres / `size_m` (a fully convolutional network has no sense of absolute
position otherwise, and reach is a distance). Both extra channels are invariant under the
augmentations. Files: `data.npz` (compressed arrays) + `card.json` (how they were made), both
the same bytes for the same inputs and seeds however they were computed, + `generation.json`
(how long it took, on which engine).
"""

from __future__ import annotations

import io
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.io.output import atomic_folder
from s3o_compile.scene import Scene, dump_json
from s3o_compile.world.maps import GridFrame
from s3o_compile.world.overhead import crop_around, render_overhead

FORMAT = "s3o-perception-data/1"
DEFAULT_PIXELS = 64
DEFAULT_SIZE_M = 4.0
DEFAULT_RESOLUTION = 0.05  # of the overhead image the crops are cut from
CHANNELS = 5
MARKER_RADIUS = 0.1  # m
ARRAYS = ("images", "trials", "successes", "scene_seed", "object_index")


def crop_images(
    scene: Scene, pixels: int = DEFAULT_PIXELS, size_m: float = DEFAULT_SIZE_M, resolution: float = DEFAULT_RESOLUTION
) -> np.ndarray:
    """(n_objects, P, P, 3) uint8: the overhead image cropped around every object."""
    frame = GridFrame.for_scene(scene, resolution)
    image = render_overhead(scene, frame)
    if not scene.objects:
        return np.zeros((0, pixels, pixels, 3), dtype=np.uint8)
    return np.stack([crop_around(image, frame, o.position, size_m, pixels) for o in scene.objects])


def crop_offsets(pixels: int, size_m: float) -> np.ndarray:
    """(P,) offsets in metres of the crop's pixel centres from the object (columns: +x,
    rows: -y)."""
    s = size_m / pixels
    return (np.arange(pixels) + 0.5 - pixels / 2) * s


def world_to_crop(center: Sequence[float], xy: np.ndarray, pixels: int, size_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) crop pixel indices of world points (..., 2); may be out of range."""
    xy = np.asarray(xy, dtype=float)
    s = size_m / pixels
    cols = np.floor((xy[..., 0] - center[0]) / s + pixels / 2).astype(np.int64)
    rows = np.floor((center[1] - xy[..., 1]) / s + pixels / 2).astype(np.int64)
    return rows, cols


def static_channels(pixels: int, size_m: float) -> np.ndarray:
    """(2, P, P) float32: target marker and normalised distance from the object."""
    off = crop_offsets(pixels, size_m)
    dist = np.hypot(off[None, :], off[:, None])
    return np.stack([(dist <= MARKER_RADIUS).astype(np.float32), (dist / size_m).astype(np.float32)])


def model_inputs(images: np.ndarray, size_m: float) -> np.ndarray:
    """(N, CHANNELS, P, P) float32 network input from (N, P, P, 3) uint8 crops."""
    images = np.asarray(images)
    n, p = images.shape[0], images.shape[1]
    out = np.empty((n, CHANNELS, p, p), dtype=np.float32)
    out[:, :3] = np.moveaxis(images, -1, 1).astype(np.float32) / 255.0 - 0.5
    out[:, 3:] = static_channels(p, size_m)[None]
    return out


def augment(arrays: Sequence[np.ndarray], turns: int, flip: bool) -> list[np.ndarray]:
    """Rotate by `turns` x 90 degrees (counter-clockwise as seen from the ceiling) and
    optionally mirror left-right; the last two axes of every array are the crop's (rows,
    cols), so images and label counts move together."""
    out = []
    for a in arrays:
        b = np.rot90(a, turns % 4, axes=(-2, -1))
        out.append(np.ascontiguousarray(b[..., ::-1] if flip else b))
    return out


@dataclass(frozen=True)
class Dataset:
    """Arrays of a perception dataset (see module docstring) and its card."""

    images: np.ndarray  # (N, P, P, 3) uint8
    trials: np.ndarray  # (N, P, P) uint8
    successes: np.ndarray  # (N, P, P) uint8, <= trials
    scene_seed: np.ndarray  # (N,) int64: generator seed of the sample's scene
    object_index: np.ndarray  # (N,) int16: index of the object in its scene
    card: dict[str, Any] = field(default_factory=dict)
    generation: dict[str, Any] = field(default_factory=dict)  # timing and engine: not in the card

    def __len__(self) -> int:
        return int(self.images.shape[0])

    @property
    def pixels(self) -> int:
        return int(self.images.shape[1])

    @property
    def size_m(self) -> float:
        return float(self.card.get("size_m", DEFAULT_SIZE_M))

    def subset(self, index: np.ndarray) -> Dataset:
        return Dataset(
            self.images[index],
            self.trials[index],
            self.successes[index],
            self.scene_seed[index],
            self.object_index[index],
            self.card,
        )

    def validate(self) -> None:
        n = len(self)
        for name in ARRAYS:
            if getattr(self, name).shape[0] != n:
                raise InputError(f"dataset: array {name!r} has {getattr(self, name).shape[0]} rows, expected {n}")
        if self.trials.shape != self.images.shape[:3] or self.successes.shape != self.trials.shape:
            raise InputError("dataset: label arrays do not match the crops' shape")
        if (self.successes > self.trials).any():
            raise InputError("dataset: more successes than trials in some pixel")


_ZIP_DATE = (1980, 1, 1, 0, 0, 0)


def npz_bytes(**arrays: np.ndarray) -> bytes:
    """`np.savez_compressed`'s format with fixed zip dates (numpy stamps the wall clock), so
    equal arrays give equal bytes; `np.load` reads it."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name, array in arrays.items():
            buffer = io.BytesIO()
            np.lib.format.write_array(buffer, np.asanyarray(array), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, buffer.getvalue())
    return out.getvalue()


def save_dataset(directory: str | Path, data: Dataset, force: bool = False) -> None:
    """Write `data.npz` + `card.json` (+ `generation.json` when timed) into `directory`, atomically."""
    data.validate()
    with atomic_folder(directory, force=force, marker="card.json") as tmp:
        (tmp / "data.npz").write_bytes(npz_bytes(**{name: getattr(data, name) for name in ARRAYS}))
        (tmp / "card.json").write_text(dump_json(data.card), encoding="utf-8")
        if data.generation:
            (tmp / "generation.json").write_text(dump_json(data.generation), encoding="utf-8")


def load_dataset(directory: str | Path) -> Dataset:
    """Read a dataset folder; an `InputError` naming the problem if it is not one."""
    directory = Path(directory)
    if not (directory / "card.json").is_file():
        raise InputError(f"{directory}: not a perception dataset ({directory / 'card.json'} missing)")
    try:
        card = read_json_file(directory / "card.json")  # the one reader: limits, strict numbers
        with np.load(directory / "data.npz", allow_pickle=False) as z:
            arrays = {name: z[name] for name in ARRAYS}
    except FileNotFoundError as exc:
        raise InputError(f"{directory}: not a perception dataset ({exc.filename} missing)") from exc
    except (KeyError, ValueError, OSError) as exc:
        raise InputError(f"{directory}: unreadable perception dataset ({exc})") from exc
    if not isinstance(card, dict) or card.get("format") != FORMAT:
        card = card if isinstance(card, dict) else {}
        raise InputError(f"{directory}/card.json: format: expected {FORMAT!r}, got {card.get('format')!r}")
    timing = directory / "generation.json"
    generation = read_json_file(timing) if timing.is_file() else {}
    data = Dataset(card=card, generation=generation if isinstance(generation, dict) else {}, **arrays)
    data.validate()
    return data


def join(parts: Sequence[Dataset]) -> Dataset:
    """One training set from datasets of different scenes (restaurants + homes): the arrays in
    order and a card listing each part's card, with the union of the furniture heights seen
    (the weights' `trained_on`, which `LearnedFeasibility` warns against). The parts must
    share the crop geometry and robot, and their scene seeds must not overlap (seeds name
    scenes in the validation split and the evaluation)."""
    if len(parts) == 1:
        return parts[0]
    first = parts[0].card
    for part in parts[1:]:
        for key in ("pixels", "size_m", "resolution", "robot"):
            if part.card.get(key) != first.get(key):
                raise InputError(f"dataset: {key}: the parts differ ({first.get(key)!r} vs {part.card.get(key)!r})")
    seeds = [set(np.unique(p.scene_seed).tolist()) for p in parts]
    for i, a in enumerate(seeds):
        for b in seeds[i + 1 :]:
            if a & b:
                raise InputError(
                    f"dataset: scene seeds {min(a & b)}... are in two parts (generate one with --first-seed beyond the other)"
                )
    ranges = [p.card.get("trained_on", {}) for p in parts]

    def span(key: str) -> list[float]:
        values = [v for r in ranges for v in r.get(key, [])]
        return [min(values), max(values)] if values else [0.0, 0.0]

    card = {
        "format": FORMAT,
        **{key: first.get(key) for key in ("pixels", "size_m", "resolution", "robot")},
        "parts": [p.card for p in parts],
        "samples": sum(len(p) for p in parts),
        "trained_on": {
            "scenes": " and ".join(str(r.get("scenes", "other scenes")) for r in ranges),
            "surface_heights": span("surface_heights"),
            "obstacle_heights": span("obstacle_heights"),
        },
    }
    return concatenate(parts, card)


def concatenate(parts: Sequence[Dataset], card: dict[str, Any]) -> Dataset:
    """One dataset from per-scene parts (in the given order)."""
    if not parts:
        raise InputError("dataset: no samples (no scene had an object)")
    joined: dict[str, Any] = {name: np.concatenate([getattr(p, name) for p in parts]) for name in ARRAYS}
    return Dataset(card=card, **joined)
