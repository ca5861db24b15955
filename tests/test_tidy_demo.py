"""The paper's real-robot demo end to end (issue 11's acceptance): on examples/scenes/tidy-home.json
the best state space serves the two nearby cans and the apple's pick and place from one location,
and the executed plan places the apple within tolerance in most of 10 noise seeds."""

from __future__ import annotations

import json
from pathlib import Path

from s3o_compile.cli.compile import main as compile_main
from s3o_exec.cli_exec import main as exec_main
from s3o_ground.cli import main as ground_main

SCENE = Path(__file__).resolve().parent.parent / "examples" / "scenes" / "tidy-home.json"


def test_tidy_home_places_the_apple_in_most_noise_seeds(tmp_path: Path) -> None:
    assert compile_main([str(SCENE), "--out", str(tmp_path / "d")]) == 0
    partition = json.loads((tmp_path / "d" / "tidy-home" / "k1" / "partition.json").read_text())
    shared = [set(loc["objects"]) for loc in partition["locations"] if "apple" in loc["objects"]]
    assert shared and {"can-green", "can-red", "apple", "place:apple"} <= shared[0]
    plan = tmp_path / "plan.json"
    args = [str(tmp_path / "d" / "tidy-home"), "--method", "s3o-grop*", "--iterations", "10", "--seed", "0"]
    assert ground_main([*args, "--out", str(plan)]) == 0
    steps = [s["action"] for s in json.loads(plan.read_text())["steps"]]
    assert steps.count("goto") == 2 and "place" in steps
    placed, errors = 0, []
    tolerance = json.loads(SCENE.read_text())["robot"].get("place_tolerance", 0.10)
    for seed in range(10):
        out = tmp_path / f"result-{seed}.json"
        assert exec_main([str(plan), "--scene", str(SCENE), "--seed", str(seed), "--out", str(out)]) == 0
        result = json.loads(out.read_text())
        if "apple" in result["placed"]:
            placed += 1
            errors.append(result["place_error_m"]["apple"])
    assert placed >= 6, f"apple placed in {placed}/10 seeds"  # measured: 6/10 with this plan (README)
    assert all(e <= tolerance for e in errors)
