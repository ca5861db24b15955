"""The trial speed-ups change no DART outcome: grasp-only verdicts, full picks' outcomes (reason,
IK error, duration, path) and `pick_trials`' verdicts equal those recorded from the code before
them (`tests/trials_reference.json`, written by `python -m tests.trials_reference` at 4e2a748)
on fixed landing sets, including landings at the reach envelope's edges."""

from __future__ import annotations

import json
from functools import cache

import numpy as np
import pytest

pytest.importorskip("ompl")
from tests import trials_reference as ref  # noqa: E402


@cache
def _reference() -> dict:
    return json.loads(ref.REFERENCE.read_text())


@cache
def _cases() -> dict:
    return {name: (scene, oid, pts, kind) for name, scene, oid, pts, kind in ref.cases()}


def _names(kind: str) -> list:
    """The sets of `kind`; the bench rooms' full picks (88 + 2 x 24, ~30 s) only in the slow suite."""
    slow = pytest.mark.slow
    return [
        pytest.param(name, marks=slow) if kind == "pick" and "bench" in name else name
        for name, (_, _, _, k) in _cases().items()
        if k == kind
    ]


def test_the_sets_are_the_recorded_ones() -> None:
    doc = _reference()
    assert sorted(doc) == sorted(_cases())
    for name, (_, _, pts, _) in _cases().items():
        assert doc[name]["points"] == ref.points_digest(pts), name
    # both verdicts occur, near the envelope's edges too
    grasps = np.concatenate([doc[n]["grasp"] for n, (_, _, _, k) in _cases().items() if k == "grasp"])
    assert 0.05 < grasps.mean() < 0.6 and len(grasps) > 2000


@pytest.mark.parametrize("name", _names("grasp"))
def test_grasp_verdicts_equal_the_reference(name: str) -> None:
    scene, oid, pts, _ = _cases()[name]
    assert ref.grasp_verdicts(scene, oid, pts) == _reference()[name]["grasp"]


@pytest.mark.parametrize("name", _names("pick"))
def test_pick_outcomes_and_verdicts_equal_the_reference(name: str) -> None:
    scene, oid, pts, _ = _cases()[name]
    assert ref.pick_outcomes(scene, oid, pts) == _reference()[name]["outcomes"]
    assert ref.pick_verdicts(scene, oid, pts) == _reference()[name]["pick"]


@pytest.mark.parametrize("name, paths", [("tiago-bench-grasp", False), ("tiago-restaurant-dish-5-pick", True)])
def test_two_worker_processes_give_the_reference_verdicts(name: str, paths: bool) -> None:
    from s3o_exec.trials import pick_successes

    scene, oid, pts, _ = _cases()[name]
    expected = _reference()[name]["pick" if paths else "grasp"]
    assert [bool(v) for v in pick_successes(scene, oid, pts, workers=2, paths=paths)] == expected


def test_spawned_workers_where_a_thread_runs_give_the_reference_verdicts() -> None:
    """With another thread running the workers are spawned, not forked (`trials.start_method`)."""
    import threading

    from s3o_exec.trials import pick_successes, start_method

    scene, oid, pts, _ = _cases()["tiago-restaurant-dish-5-grasp"]
    stop = threading.Event()
    other = threading.Thread(target=stop.wait)
    other.start()
    try:
        assert start_method() == "spawn"
        got = pick_successes(scene, oid, pts, workers=2, paths=False)
    finally:
        stop.set()
        other.join()
    assert [bool(v) for v in got] == _reference()["tiago-restaurant-dish-5-grasp"]["grasp"]
