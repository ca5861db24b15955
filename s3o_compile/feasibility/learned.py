"""`learned`: the compiler's feasibility protocol answered by the trained FCN.

For a scene: render the overhead image at the training resolution, crop it around every
object, run one batched forward pass, and resample each crop's probabilities onto the
requested grid (bilinear, `cv2.remap`; 0 outside the crop, which spans more than reach plus
four landing-noise sigmas). The network knows only the robot and noise it was trained
with (recorded in the weights' meta); a scene with another reach, radius or landing noise is
refused (exit 2, naming the models that honour them), since the network has no input for
them and would answer for the trained robot. Furniture outside the heights it was trained
on (`trained_on` in the meta; weights without that record are the shipped restaurant model:
surfaces 0.75-1.0 m, 0.9 m chairs) gets one
warning naming the kinds and heights (per model instance and set of kinds, so a compile
warns once and an evaluation over many homes does not repeat itself), since how far the network carries over is
measured, not guaranteed (the model card's home table).

Two networks are shipped: `fcn.onnx`, trained on generated restaurants (no mapped obstacles),
and `fcn-home.onnx`, trained on restaurants plus generated homes (walls, doors, counters,
shelves). `AutoLearnedFeasibility` (`learned`) runs the first on scenes without mapped
obstacles, so their compiled files never changed, and the second on scenes with them.

The forward pass runs the shipped network's ONNX export (`weights/fcn.onnx`, made by
`s3o_compile.learning.export`) with OpenCV's dnn module, so compiling never imports torch
(importing it costs 2-4 s, the pass itself ~20 ms). A `.pt` weight file (a freshly trained
one) is run by torch instead. The two agree to ~2e-7 in probability; see the model card for
how rarely that moves a 1/4096 quantum.
"""

from __future__ import annotations

import hashlib
import json
import logging
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.learning import DEFAULT_ONNX, HOME_ONNX
from s3o_compile.learning.dataset import crop_images, model_inputs
from s3o_compile.learning.evaluate import furniture_kind
from s3o_compile.scene import Scene
from s3o_compile.world.maps import GridFrame

log = logging.getLogger(__name__)
_TOLERANCE = 1e-6


class LearnedFeasibility:
    """Fea^m from the shipped ONNX network (OpenCV dnn), or a given `.onnx` / `.pt` weight
    file (`.pt`: torch, loaded on first use).

    `name` is an instance attribute on purpose: a class attribute would make the class
    itself look like an instance of the `FeasibilityModel` protocol."""

    name: str

    def __init__(self, weights: str | Path | None = None, name: str = "learned") -> None:
        self.name = name
        self.weights = Path(weights) if weights is not None else DEFAULT_ONNX
        self._model: Any = None
        self.meta: dict[str, Any] = {}
        self._warned: set[tuple[str, ...]] = set()  # kinds already named (one warning per kind set)

    @property
    def runtime(self) -> str:
        """`opencv-dnn` for ONNX files, `torch` for `.pt` weight files."""
        return "opencv-dnn" if self.weights.suffix == ".onnx" else "torch"

    def load(self) -> Any:
        """The network (and `meta`, what it was trained on), loaded on first use and kept."""
        if self._model is None:
            if self.runtime == "opencv-dnn":
                self._model, self.meta = load_onnx(self.weights)
            else:
                from s3o_compile.learning.fcn import load_weights

                self._model, self.meta = load_weights(self.weights)
        return self._model

    def predict(self, inputs: np.ndarray) -> np.ndarray:
        """(N, P, P) float32 probabilities for network inputs (N, CHANNELS, P, P), through the
        weights' `calibration` where they carry one (`s3o_compile.learning.calibration`)."""
        model = self.load()
        if self.runtime == "opencv-dnn":
            probs = predict_onnx(model, inputs)
        else:
            from s3o_compile.learning.fcn import predict

            probs = predict(model, inputs)
        if "calibration" not in self.meta:  # the shipped restaurant and home networks: as they are
            return probs
        from s3o_compile.learning.calibration import apply

        return apply(self.meta["calibration"], probs)

    def crop_probabilities(self, scene: Scene) -> np.ndarray:
        """(n_objects, P, P) float32: the network's output on each object's crop."""
        self.load()
        self._check_robot(scene)
        self._check_furniture(scene)
        crops = crop_images(scene, int(self.meta["pixels"]), float(self.meta["size_m"]), float(self.meta["resolution"]))
        return self.predict(model_inputs(crops, float(self.meta["size_m"])))

    def heatmaps(self, scene: Scene, frame: GridFrame) -> np.ndarray:
        heat = np.zeros((len(scene.objects),) + frame.shape, dtype=np.float32)
        if not scene.objects:
            return heat
        probs = self.crop_probabilities(scene)
        for i, obj in enumerate(scene.objects):
            paste_crop(heat[i], frame, probs[i], obj.position, float(self.meta["size_m"]))
        # Quantise to 1/4096: float32 convolutions may differ in their last bits between CPU
        # instruction sets, and compiled files must not change with the machine.
        # in place: the same float32 operations, without four temporaries of the whole stack (GBs at 500 objects)
        np.multiply(heat, QUANTUM, out=heat)
        np.round(heat, out=heat)
        np.divide(heat, QUANTUM, out=heat)
        return np.clip(heat, 0.0, 1.0, out=heat)

    def _check_robot(self, scene: Scene) -> None:
        trained = self.meta.get("robot", {})
        if scene.robot.model is not None or "model" in trained:  # a URDF robot: only its own network serves it
            self._check_urdf_robot(scene, trained)
            # its reach and radius follow from the description (checked by hash) and the envelope code,
            # which may be refined without changing what DART labelled: only the noise is the network's own
            trained = {k: v for k, v in trained.items() if k == "nav_noise_sigma"}
        now = {
            "reach": scene.robot.reach,
            "radius": scene.robot.radius,
            "nav_noise_sigma": scene.params.nav_noise_sigma,
        }
        off = [k for k, v in now.items() if k in trained and abs(float(trained[k]) - v) > _TOLERANCE]
        if off:  # the network has no input for them: its answer would be for the trained robot
            field = {"reach": "robot.reach", "radius": "robot.radius", "nav_noise_sigma": "params.nav_noise_sigma"}
            given = ", ".join(f"{field[k]} {now[k]:g}" for k in off)
            wanted = ", ".join(f"{field[k]} {float(trained[k]):g}" for k in now if k in trained)
            raise InputError(
                f"{scene.name}: {given}: the {self.name} feasibility model was trained only for {wanted} "
                "(use --feasibility geometric or --feasibility montecarlo for this robot)"
            )

    def _check_urdf_robot(self, scene: Scene, trained: dict[str, Any]) -> None:
        """A network answers only for the robot whose trials labelled it: same name and same
        description hash (`s3o_compile.learning.robots`), else one line naming the robot."""
        from s3o_compile.learning.robots import robot_identity, untrained_message

        now = robot_identity(scene)
        if "model" not in trained:  # a network of the built-in robot
            raise InputError(
                f"robot.model: the {self.name} feasibility model knows only the built-in robot, not "
                f"{now['model']!r} (use --feasibility geometric: its reach envelope)"
            )
        if not now:
            raise InputError(
                f"robot.model: the {self.name} feasibility model was trained for {trained['model']!r}, not the built-in "
                "robot (use --feasibility learned or geometric)"
            )
        if now["model"] != trained["model"]:
            raise InputError(untrained_message(self.name, now["model"]))
        if now["description_sha256"] != trained.get("description_sha256"):
            raise InputError(
                f"robot.model: the {self.name} feasibility model was trained for another {now['model']} description "
                f"(sha256 {str(trained.get('description_sha256'))[:12]}..., this one {now['description_sha256'][:12]}...): "
                "retrain it (s3o perception dataset/train --robot) or use --feasibility geometric"
            )

    def _check_furniture(self, scene: Scene) -> None:
        shipped = "trained_on" not in self.meta
        trained = restaurant_range() if shipped else self.meta["trained_on"]
        surfaces, obstacles = untrained_furniture(scene, trained)
        named = tuple(sorted(surfaces)) + ("|",) + tuple(sorted(obstacles))
        if (surfaces or obstacles) and named not in self._warned:
            self._warned.add(named)
            parts = [f"surfaces {_ranges(surfaces)}"] if surfaces else []
            parts += [f"obstacles {_ranges(obstacles)}"] if obstacles else []
            measured = home_range()
            if shipped and untrained_furniture(scene, measured) == ({}, {}):
                verdict = (
                    f"within what the model card measured on {measured['scenes']} (surfaces "
                    f"{_span(measured['surface_heights'])} m, obstacles {_span(measured['obstacle_heights'])} m): "
                    "as accurate as the geometric model away from walls"
                )
                walls = sorted(
                    {k for k in obstacles if any(o.mapped for o in scene.obstacles if furniture_kind(o.id) == k)}
                )
                if walls:  # the measured failure: picks through a wall from the room behind it
                    verdict += (
                        f", but it predicts picks through {', '.join(walls)} obstacles (mapped, taller than the arm) from their "
                        "far side, which DART refuses: use --feasibility learned (it runs learned-home, trained on homes "
                        "too, on scenes with mapped obstacles) or geometric"
                    )
            else:
                verdict = "where its accuracy is not measured (--feasibility geometric applies the same rules as DART)"
            log.warning(
                "%s: learned feasibility was trained on %s (surfaces %s m, obstacles %s m high); this scene has %s "
                "outside that, %s",
                scene.name,
                trained.get("scenes", "other scenes"),
                _span(trained["surface_heights"]),
                _span(trained["obstacle_heights"]),
                " and ".join(parts),
                verdict,
            )


def has_walls(scene: Scene) -> bool:
    """Whether the scene has mapped obstacles (walls, fixed furniture): where the restaurant
    network, which never saw one, predicts picks through them (model card)."""
    return bool(scene.mapped_obstacles)


class AutoLearnedFeasibility:
    """`learned`, the default: the restaurant network (`fcn.onnx`) for scenes without mapped
    obstacles, so their compiled files stay as they were, and the network trained on
    restaurants plus homes (`fcn-home.onnx`, `learned-home`) for scenes with them.

    `name` names the network that served the last scene (`learned` or `learned-home`),
    which is what the optimiser records in the manifest after calling `heatmaps`."""

    name: str

    def __init__(self) -> None:
        self.name = "learned"
        self.restaurant = LearnedFeasibility(DEFAULT_ONNX, "learned")
        self.home = LearnedFeasibility(HOME_ONNX, "learned-home")
        self.robots: dict[str, LearnedFeasibility] = {}  # URDF robot name -> its network, loaded on first use

    def choose(self, scene: Scene) -> LearnedFeasibility:
        """The network for `scene`: a URDF robot's own (`weights/fcn-<robot>.onnx`, `learned-<robot>`;
        none shipped for it: one line refusing, see `s3o_compile.learning.robots`), else by `has_walls`."""
        if scene.robot.model is not None:
            from s3o_compile.learning.robots import robot_identity, robot_weights, untrained_message

            name = robot_identity(scene)["model"]
            if name not in self.robots:
                weights = robot_weights(name)
                if not weights.is_file():
                    raise InputError(untrained_message("learned", name))
                self.robots[name] = LearnedFeasibility(weights, f"learned-{name}")
            return self.robots[name]
        return self.home if has_walls(scene) else self.restaurant

    def heatmaps(self, scene: Scene, frame: GridFrame) -> np.ndarray:
        model = self.choose(scene)
        self.name = model.name
        return model.heatmaps(scene, frame)


def restaurant_range() -> dict[str, Any]:
    """What the shipped weights were trained on (generated restaurants), from the generator."""
    from s3o_compile.scene.generator import BAR_HEIGHT, CHAIR_HEIGHT, TABLE_HEIGHT

    return {
        "scenes": "generated restaurants",
        "surface_heights": [min(TABLE_HEIGHT, BAR_HEIGHT), max(TABLE_HEIGHT, BAR_HEIGHT)],
        "obstacle_heights": [CHAIR_HEIGHT, CHAIR_HEIGHT],
    }


def home_range() -> dict[str, Any]:
    """The furniture of the generated homes the shipped weights were evaluated on (model card,
    `weights/evaluation-home.json`), from the home generator."""
    from s3o_compile.scene.home_spec import BOX_HEIGHT, CHAIR, KINDS, WALL_HEIGHT

    surfaces = [h for k in KINDS.values() for h in k.height]
    obstacles = [*BOX_HEIGHT, CHAIR[1], WALL_HEIGHT]
    return {
        "scenes": "generated homes",
        "surface_heights": [min(surfaces), max(surfaces)],
        "obstacle_heights": [min(obstacles), max(obstacles)],
    }


def untrained_furniture(scene: Scene, trained: dict[str, Any]) -> tuple[dict[str, list[float]], dict[str, list[float]]]:
    """Surfaces and obstacles whose heights lie outside the trained ranges, as {kind: heights}
    (the kind is the id without its `-N` suffix: `shelf-2` -> `shelf`)."""

    def outside(items: Any, span: list[float]) -> dict[str, list[float]]:
        lo, hi = float(span[0]) - _TOLERANCE, float(span[1]) + _TOLERANCE
        out: dict[str, list[float]] = {}
        for item in items:
            if not lo <= item.height <= hi:
                out.setdefault(furniture_kind(item.id), []).append(float(item.height))
        return out

    return outside(scene.tables, trained["surface_heights"]), outside(scene.obstacles, trained["obstacle_heights"])


def _span(span: list[float]) -> str:
    return f"{span[0]:g}" if span[0] == span[1] else f"{span[0]:g}-{span[1]:g}"


def _ranges(kinds: dict[str, list[float]]) -> str:
    return ", ".join(f"{k} {_span([min(v), max(v)])} m" for k, v in sorted(kinds.items()))


QUANTUM = 4096.0
ONNX_FORMAT = "s3o-fcn-onnx/1"  # = s3o_compile.learning.fcn.ONNX_FORMAT (that module imports torch)


def load_onnx(path: str | Path) -> tuple[Any, dict[str, Any]]:
    """OpenCV dnn network and meta of an exported model: `path` plus its `path.json` sidecar,
    whose sha256 must match (a stale or foreign file fails loudly, not subtly)."""
    path = Path(path)
    side = path.with_name(path.name + ".json")
    try:
        blob = path.read_bytes()
        card = json.loads(side.read_text())
    except FileNotFoundError as exc:
        raise InputError(
            f"{exc.filename}: weight file not found (export with python -m s3o_compile.learning.export)"
        ) from exc
    except ValueError as exc:
        raise InputError(f"{side}: not JSON ({exc})") from exc
    if not isinstance(card, dict) or card.get("format") != ONNX_FORMAT:
        raise InputError(f"{side}: format: expected {ONNX_FORMAT!r}")
    digest = hashlib.sha256(blob).hexdigest()
    if card.get("onnx_sha256") != digest:
        raise InputError(f"{side}: onnx_sha256: {path.name} has sha256 {digest}, the sidecar names another file")
    try:
        net = cv2.dnn.readNetFromONNX(str(path))
    except cv2.error as exc:
        raise InputError(f"{path}: OpenCV cannot load this ONNX model ({exc})") from exc
    return net, dict(card["meta"])


def predict_onnx(net: Any, inputs: np.ndarray, batch: int = 64) -> np.ndarray:
    """(N, P, P) float32 probabilities from the exported network (its output is the sigmoid)."""
    out = []
    for k in range(0, len(inputs), batch):
        net.setInput(np.ascontiguousarray(inputs[k : k + batch], dtype=np.float32))
        out.append(np.asarray(net.forward(), dtype=np.float32).reshape(-1, inputs.shape[2], inputs.shape[3]))
    if not out:
        return np.zeros((0,) + inputs.shape[2:], dtype=np.float32)
    return np.concatenate(out)


def paste_crop(out: np.ndarray, frame: GridFrame, prob: np.ndarray, center: tuple[float, float], size_m: float) -> None:
    """Resample a crop's probabilities (P, P) onto the frame's pixel centres near `center`."""
    pixels = prob.shape[0]
    s = size_m / pixels
    half = size_m / 2.0
    r_lo, c_lo = frame.to_pixel(np.array([center[0] - half, center[1] + half]))
    r_hi, c_hi = frame.to_pixel(np.array([center[0] + half, center[1] - half]))
    r0, r1 = max(int(r_lo), 0), min(int(r_hi) + 1, frame.rows)
    c0, c1 = max(int(c_lo), 0), min(int(c_hi) + 1, frame.cols)
    if r0 >= r1 or c0 >= c1:
        return
    xs = frame.x_min + (np.arange(c0, c1) + 0.5) * frame.resolution
    ys = frame.y_max - (np.arange(r0, r1) + 0.5) * frame.resolution
    # crop coordinates whose integer values are pixel centres (OpenCV's convention)
    u = ((xs - center[0]) / s + pixels / 2.0 - 0.5).astype(np.float32)
    v = ((center[1] - ys) / s + pixels / 2.0 - 0.5).astype(np.float32)
    map_x = np.broadcast_to(u[None, :], (len(v), len(u))).copy()
    map_y = np.broadcast_to(v[:, None], (len(v), len(u))).copy()
    window = cv2.remap(
        prob.astype(np.float32), map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0.0
    )
    inside = (np.abs(xs[None, :] - center[0]) <= half) & (np.abs(ys[:, None] - center[1]) <= half)
    out[r0:r1, c0:c1] = np.where(inside, window, 0.0)
