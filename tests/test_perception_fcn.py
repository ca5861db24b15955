"""Learned feasibility: tiny end-to-end run (DART data -> training -> weights -> heatmaps),
the shipped weights, the CLI and the layering."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from s3o_compile.cli.common import Parser, run_command
from s3o_compile.feasibility import FeasibilityModel, available_feasibility, check_heatmaps, get_feasibility
from s3o_compile.feasibility.learned import LearnedFeasibility
from s3o_compile.learning import DEFAULT_WEIGHTS
from s3o_compile.learning.dataset import load_dataset
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.world.maps import GridFrame, true_map
from s3o_exec import cli_perception

TINY = ["--scenes", "2", "--trials-per-object", "40", "--workers", "1"]


def _run(argv: list[str]) -> int:
    parser = Parser(prog="s3o")
    cli_perception.register(parser.add_subparsers(dest="command", required=True, parser_class=Parser))
    args = parser.parse_args(argv)
    return run_command(args.handler, args)


def test_tiny_end_to_end_run_through_the_cli(tmp_path, capsys) -> None:
    """A few hundred DART trials, one epoch, weights written, loaded and used by the model."""
    assert _run(["perception", "dataset", *TINY, "--out", str(tmp_path / "d")]) == 0
    data = load_dataset(tmp_path / "d")
    assert 200 <= data.trials.sum() <= 2 * 7 * 40 and data.card["labels"].startswith("DART")
    weights = tmp_path / "w.pt"
    assert (
        _run(
            [
                "perception",
                "train",
                str(tmp_path / "d"),
                "--out",
                str(weights),
                "--epochs",
                "1",
                "--val-fraction",
                "0.5",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert "epoch 1/1" in out or "wrote" in out
    log = (tmp_path / "w.json").read_text()
    assert '"val_auc"' in log and weights.stat().st_size < 5e6
    scene = generate_restaurant(11)
    frame = GridFrame.for_scene(scene)
    model = LearnedFeasibility(weights)
    assert isinstance(model, FeasibilityModel)
    heat = check_heatmaps(model.heatmaps(scene, frame), scene, frame, "learned")
    assert heat.shape == (len(scene.objects),) + frame.shape
    far = np.hypot(*(frame.centres() - np.array(scene.objects[0].position)).transpose(2, 0, 1)) > 2.9
    assert heat[0][far].max() == 0.0  # nothing outside the object's crop
    png = tmp_path / "h.png"
    assert (
        _run(["perception", "heatmap", "examples/scenes/two-cups.json", "--weights", str(weights), "--out", str(png)])
        == 0
    )
    assert png.stat().st_size > 1000


def test_bad_inputs_exit_2(tmp_path, capsys) -> None:
    assert _run(["perception", "train", str(tmp_path / "missing"), "--out", str(tmp_path / "w.pt")]) == 2
    assert "not a perception dataset" in capsys.readouterr().err
    assert (
        _run(
            [
                "perception",
                "dataset",
                "--scenes",
                "1",
                "--trials-per-object",
                "5",
                "--pixels",
                "50",
                "--out",
                str(tmp_path / "x"),
            ]
        )
        == 2
    )
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not torch")
    assert (
        _run(
            [
                "perception",
                "heatmap",
                "examples/scenes/two-cups.json",
                "--weights",
                str(bad),
                "--out",
                str(tmp_path / "h.png"),
            ]
        )
        == 2
    )
    assert "weight file" in capsys.readouterr().err


@pytest.fixture(scope="module")
def shipped() -> LearnedFeasibility:
    if not DEFAULT_WEIGHTS.is_file():
        pytest.fail(f"shipped weights missing: {DEFAULT_WEIGHTS}")
    return LearnedFeasibility()


def test_shipped_weights_are_small_and_trained_on_dart(shipped) -> None:
    assert DEFAULT_WEIGHTS.stat().st_size <= 5e6
    shipped.load()
    assert shipped.meta["pixels"] == 64 and shipped.meta["size_m"] == 4.0 and shipped.meta["parameters"] <= 250_000
    log = json.loads(DEFAULT_WEIGHTS.with_suffix(".json").read_text())
    assert log["data"]["labels"].startswith("DART") and log["data"]["trials_in_crops"] >= 1_000_000
    assert log["meta"] == shipped.meta


def test_shipped_weights_separate_feasible_from_blocked(shipped) -> None:
    """At each object's clearly feasible poses (geometric Fea^m >= 0.95: free, in reach, clear
    approach, also under noise) the learned model is high; inside chairs and tables within
    reach (base collides) it is low."""
    for seed in (1_000_001, 1_000_002):
        scene = generate_restaurant(seed)
        frame = GridFrame.for_scene(scene)
        heat = shipped.heatmaps(scene, frame)
        assert heat.dtype == np.float32 and heat.min() >= 0.0 and heat.max() <= 1.0
        geo = get_feasibility("geometric").heatmaps(scene, frame)
        occupied = true_map(scene).occupied
        centres = frame.centres()
        for i, obj in enumerate(scene.objects):
            near = np.hypot(centres[..., 0] - obj.position[0], centres[..., 1] - obj.position[1]) <= scene.robot.reach
            good, blocked = geo[i] >= 0.95, occupied & near
            if good.any():
                assert np.median(heat[i][good]) > 0.75, (seed, obj.id)
            assert np.median(heat[i][blocked]) < 0.2, (seed, obj.id)


def test_learned_goes_through_the_registry_and_the_compiler(tmp_path, monkeypatch) -> None:
    """Built in: resolved without any package metadata (no entry points at all)."""
    import s3o_compile.feasibility as registry

    monkeypatch.setattr(registry, "_plugins", dict)
    assert "learned" in available_feasibility()
    assert isinstance(get_feasibility("learned-restaurant"), LearnedFeasibility)
    from s3o_compile.cli.compile import main as compile_main

    assert compile_main(["examples/scenes/two-cups.json", "--out", str(tmp_path), "--feasibility", "learned"]) == 0
    manifest = next(tmp_path.glob("*/manifest.json")).read_text()
    assert '"learned"' in manifest


def test_importing_the_model_does_not_import_torch() -> None:
    code = "import sys, s3o_compile.feasibility.learned, s3o_exec.cli_perception; print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_training_is_reproducible(tmp_path) -> None:
    """Same data and seed -> bit-identical weights; another seed -> different ones."""
    import torch

    from s3o_compile.learning.fcn import train
    from s3o_exec.perception_data import build_dataset

    data = build_dataset([5], 30, seed=0)
    a, ha = train(data, epochs=1, batch_size=4, seed=3)
    b, hb = train(data, epochs=1, batch_size=4, seed=3)
    c, _ = train(data, epochs=1, batch_size=4, seed=4)
    sa, sb, sc = a.state_dict(), b.state_dict(), c.state_dict()
    assert all(torch.equal(sa[k], sb[k]) for k in sa) and ha[0]["train_bce"] == hb[0]["train_bce"]
    assert not all(torch.equal(sa[k], sc[k]) for k in sa)
