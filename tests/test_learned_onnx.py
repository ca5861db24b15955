"""The shipped FCN run from its ONNX export by OpenCV's dnn module (no torch), against torch;
the feasibility registry resolving built-ins in code and the DART model handed down by s3o_exec."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from s3o_compile.errors import InputError
from s3o_compile.feasibility import available_feasibility, get_feasibility
from s3o_compile.feasibility.learned import QUANTUM, LearnedFeasibility, load_onnx
from s3o_compile.learning import DEFAULT_ONNX, DEFAULT_WEIGHTS, HOME_ONNX, HOME_WEIGHTS, WEIGHTS_DIR
from s3o_compile.learning.dataset import crop_images, model_inputs
from s3o_compile.scene import load_scene
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.scene.home import generate_home
from s3o_compile.world.maps import GridFrame

ROOT = Path(__file__).resolve().parents[1]
# Both shipped networks: the restaurant one (`learned` without walls) and restaurants + homes.
SHIPPED = pytest.mark.parametrize(
    ("pt", "onnx"), [(DEFAULT_WEIGHTS, DEFAULT_ONNX), (HOME_WEIGHTS, HOME_ONNX)], ids=["fcn", "fcn-home"]
)


def _crops() -> np.ndarray:
    scenes = [
        load_scene(ROOT / "examples/scenes/two-cups.json"),
        generate_restaurant(7),
        generate_restaurant(8, n_objects=(12, 12)),
        generate_home(1, 6, 3),
    ]
    return np.concatenate([model_inputs(crop_images(s), 4.0) for s in scenes])


@SHIPPED
def test_opencv_dnn_matches_torch_on_crops(pt: Path, onnx: Path) -> None:
    from s3o_compile.learning.fcn import load_weights, predict

    x = _crops()
    torch_p = predict(load_weights(pt)[0], x)
    cv = LearnedFeasibility(None if onnx == DEFAULT_ONNX else onnx)
    assert cv.runtime == "opencv-dnn" and cv.weights == onnx
    cv_p = cv.predict(x)
    assert cv_p.shape == torch_p.shape == (len(x), 64, 64) and cv_p.dtype == np.float32
    assert np.abs(cv_p - torch_p).max() < 1e-5  # measured 3e-7; a quantum is 2.4e-4
    # Batches of any size give the same numbers (the batch axis is dynamic in the export).
    np.testing.assert_allclose(cv.predict(x[:1])[0], cv_p[0], atol=1e-6)
    assert 0.0 <= cv_p.min() and cv_p.max() <= 1.0 and cv_p.max() > 0.5  # the sigmoid is in the graph


@SHIPPED
def test_quantised_heatmaps_move_at_most_one_quantum_in_few_pixels(pt: Path, onnx: Path) -> None:
    scene = generate_restaurant(8, n_objects=(12, 12)) if pt == DEFAULT_WEIGHTS else generate_home(1, 10, 3)
    frame = GridFrame.for_scene(scene)
    a = LearnedFeasibility(onnx).heatmaps(scene, frame)
    b = LearnedFeasibility(pt).heatmaps(scene, frame)
    quanta = np.abs(np.round(a * QUANTUM) - np.round(b * QUANTUM))
    assert quanta.max() <= 1 and (quanta > 0).mean() < 1e-4 and a.max() > 0.5


@SHIPPED
def test_export_sidecar_and_model_card_name_the_committed_files(pt: Path, onnx: Path) -> None:
    card = json.loads(onnx.with_name(onnx.name + ".json").read_text())
    digest = hashlib.sha256(onnx.read_bytes()).hexdigest()
    assert card["onnx_sha256"] == digest and card["format"] == "s3o-fcn-onnx/1" and card["onnx"] == onnx.name
    # Exported from the committed weights (a retrained .pt without a new export fails here).
    assert card["source_sha256"] == hashlib.sha256(pt.read_bytes()).hexdigest() and card["source"] == pt.name
    assert card["meta"] == json.loads(pt.with_suffix(".json").read_text())["meta"]
    assert digest in (WEIGHTS_DIR / "MODEL_CARD.md").read_text()
    assert onnx.stat().st_size < 1_000_000 and pt.stat().st_size < 1_000_000  # small weight files


@SHIPPED
def test_export_reproduces_the_committed_file(tmp_path, pt: Path, onnx: Path) -> None:
    pytest.importorskip("onnx", reason="torch's ONNX exporter needs the onnx package (the dev extra installs it)")
    from s3o_compile.learning.export import main

    assert main([str(pt), "--out", str(tmp_path / onnx.name)]) == 0
    assert (tmp_path / onnx.name).read_bytes() == onnx.read_bytes()


def test_stale_or_foreign_onnx_fails_naming_the_file(tmp_path) -> None:
    onnx = tmp_path / "m.onnx"
    onnx.write_bytes(DEFAULT_ONNX.read_bytes())
    with pytest.raises(InputError, match="m.onnx.json: weight file not found"):
        load_onnx(onnx)
    card = json.loads((WEIGHTS_DIR / "fcn.onnx.json").read_text())
    (tmp_path / "m.onnx.json").write_text(json.dumps({**card, "onnx_sha256": "0" * 64}))
    with pytest.raises(InputError, match="onnx_sha256"):
        load_onnx(onnx)
    (tmp_path / "m.onnx.json").write_text(json.dumps(card))
    net, meta = load_onnx(onnx)
    assert meta["pixels"] == 64


def test_compile_with_the_learned_default_does_not_import_torch(tmp_path) -> None:
    code = (
        "import sys; from s3o_compile.cli.compile import main; "
        f"code = main(['examples/scenes/two-cups.json', '--out', {str(tmp_path)!r}]); "
        "print(code, 'torch' in sys.modules, 'cma' in sys.modules, 's3o_exec' in sys.modules)"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert run.stdout.split()[-4:] == ["0", "False", "False", "False"], run.stderr
    manifest = json.loads((tmp_path / "two-cups" / "manifest.json").read_text())
    assert manifest["feasibility"] == "learned"


def test_builtins_need_no_package_metadata(monkeypatch) -> None:
    import s3o_compile.feasibility as registry

    monkeypatch.setattr(registry, "_plugins", dict)
    assert {"geometric", "learned"} <= set(available_feasibility())
    assert isinstance(get_feasibility("learned-home"), LearnedFeasibility)
    with pytest.raises(ValueError, match="built in"):
        registry.register_feasibility("learned", LearnedFeasibility)


def test_montecarlo_is_handed_down_by_s3o_exec_only() -> None:
    """The bare compile layer does not know the DART model (and says where it is); importing
    s3o_exec registers it without importing DART until the model is built."""
    code = (
        "import sys\nimport s3o_compile.feasibility as f\n"
        "try:\n    f.get_feasibility('montecarlo')\nexcept Exception as e:\n    print(type(e).__name__, e)\n"
        "import s3o_exec\nprint('dartpy' in sys.modules, 'montecarlo' in f.available_feasibility())\n"
        "m = f.get_feasibility('montecarlo')\nprint(type(m).__module__, m.name)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    ).stdout.splitlines()
    assert out[0].startswith("InputError --feasibility: unknown model 'montecarlo'") and "s3o compile" in out[0]
    assert out[1] == "False True"
    assert out[2] == "s3o_exec.trials montecarlo"


def test_montecarlo_through_the_umbrella_compile(tmp_path) -> None:
    """`s3o compile --feasibility montecarlo` works (a 1-object scene, 16 trials per pixel)."""
    from s3o_exec.cli import main

    scene = tmp_path / "one.json"
    scene.write_text(
        json.dumps(
            {
                "format": "s3o-scene/1",
                "name": "one",
                "workspace": {"min": [0, 0], "max": [4, 3]},
                "robot": {"start": [0.6, 0.6, 0.0]},
                "tables": [{"id": "t1", "center": [2.0, 1.5], "size": [0.8, 0.6], "yaw": 0.0, "height": 0.75}],
                "objects": [{"id": "cup", "position": [2.0, 1.5]}],
            }
        )
    )
    assert main(["compile", str(scene), "--out", str(tmp_path / "d"), "--feasibility", "montecarlo"]) == 0
    manifest = json.loads((tmp_path / "d" / "one" / "manifest.json").read_text())
    assert manifest["feasibility"] == "montecarlo" and manifest["partitions"][0]["score"] > 0.5
