"""Acceptance of the compiler (issue 3): on every partition of the example scenes and of 20
generated restaurants, Fast Downward (seq-opt), clingo and the exhaustive backend return plans
of the same optimal cost, every plan validates against the compiled PDDL with UP's validator,
and the cost equals an independent brute-force minimum over visit orders of task.json."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend
from s3o_compile.backends.taskfiles import load_task_dir
from s3o_compile.backends.up_backend import read_pddl, validate
from s3o_compile.compiler import compile_scene
from s3o_compile.scene.generator import generate_restaurant
from tests.helpers import brute_force

DOMAINS = Path(__file__).resolve().parents[1] / "domains"


def cross_check(folder: Path) -> int:
    tf = load_task_dir(folder)
    problem = read_pddl(tf)
    a = get_backend("clingo").solve(folder, 60)
    b = get_backend("fd:seq-opt-lmcut").solve(folder, 60)
    c = get_backend("exhaustive").solve(folder, 60)
    assert a.status == b.status == c.status == SOLVED_OPTIMAL, (a.status, b.status, c.status, b.log[-500:])
    assert a.cost == b.cost == c.cost == brute_force(tf.task)
    for plan in (a, b, c):
        ok, cost, reason = validate(tf.dir, plan.steps, problem)
        assert ok and cost == plan.cost, reason
    return a.cost


def test_example_scene_partitions():
    folders = sorted(  # collect-only (exhaustive refuses tidy tasks: tests/test_tidy_cross_check.py)
        p.parent
        for p in DOMAINS.glob("*/k*/task.json")
        if p.parts[-3] != "bench" and "tidy" not in json.loads(p.read_text())
    )
    assert len(folders) >= 5
    for folder in folders:
        cross_check(folder)


@pytest.mark.parametrize("first", [0, pytest.param(10, marks=pytest.mark.slow)])  # seeds 10-19: make test-slow
def test_generated_restaurants_all_partitions(tmp_path: Path, first: int):
    for seed in range(first, first + 10):
        scene = generate_restaurant(seed)
        out = compile_scene(scene, tmp_path, feasibility="geometric", seed=seed)
        partitions = sorted(out.glob("k*"))
        assert partitions
        for folder in partitions:
            cross_check(folder)
