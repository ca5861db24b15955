"""The learned model's data pipeline on the evaluation's engine: `s3o perception dataset`,
the Monte-Carlo truth of `evaluate` and the reachability calibration give the same bytes
inline, on local processes and on a real Dask scheduler (a `LocalCluster` of worker
processes), and `--dask` names an unreachable scheduler in one line."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from s3o_exec import cli_perception
from s3o_exec.perception_data import SceneSpec, truth_file_name, truth_heatmaps

SEEDS = [3, 4]
TRIALS = "40"


def _dataset(out: Path, *engine: str) -> dict[str, bytes]:
    argv = ["dataset", "--scenes", "2", "--first-seed", "3", "--trials-per-object", TRIALS, "--out", str(out)]
    assert cli_perception.main([*argv, *engine]) == 0
    assert (out / "generation.json").is_file()  # the timing, outside the compared files
    return {name: (out / name).read_bytes() for name in ("data.npz", "card.json")}


def _truth(cache: Path, workers: int = 1, dask: str | None = None) -> list[bytes]:
    truth_heatmaps(SEEDS, 1, 0.4, workers=workers, cache=cache, dask=dask)
    return [(cache / truth_file_name(SceneSpec(), s, 1, 0.4, 0)).read_bytes() for s in SEEDS]


@pytest.fixture(scope="module")
def scheduler():  # the address of a real local Dask scheduler with two worker processes
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        yield c.scheduler_address


@pytest.mark.slow
def test_same_bytes_inline_local_processes_and_dask(tmp_path: Path, scheduler: str) -> None:
    inline = _dataset(tmp_path / "inline", "--workers", "1")
    assert inline == _dataset(tmp_path / "two", "--workers", "2")
    assert inline == _dataset(tmp_path / "dask", "--dask", scheduler)
    assert np.load(tmp_path / "dask" / "data.npz")["successes"].sum() > 0  # labelled, not empty

    truth = _truth(tmp_path / "t1")
    assert truth == _truth(tmp_path / "t2", workers=2) == _truth(tmp_path / "td", dask=scheduler)


@pytest.mark.slow
def test_calibration_on_dask_equals_local_processes(scheduler: str) -> None:
    pytest.importorskip("ompl")
    from s3o_compile.robot import load_robot
    from s3o_compile.robot.reachability import CalibrationParams, dumps_map
    from s3o_exec.calibrate import measure

    small = CalibrationParams(ring_m=0.3, r_limit=1.0, bearing_step_deg=45.0, bearing_limit_deg=45.0, samples=1)
    desc = load_robot("ur5-rmp110")
    assert dumps_map(measure(desc, 0.75, small, workers=2)) == dumps_map(measure(desc, 0.75, small, dask=scheduler))


def test_unreachable_scheduler_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    dask = pytest.importorskip("dask")
    pytest.importorskip("distributed")
    argv = ["dataset", "--scenes", "1", "--trials-per-object", "1", "--out", str(tmp_path / "d")]
    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}):
        assert cli_perception.main([*argv, "--dask", "tcp://127.0.0.1:9"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --dask: cannot connect to the scheduler at 'tcp://127.0.0.1:9'")
    assert not (tmp_path / "d").exists()


class _StopsAtTheSecond(SceneSpec):
    def make(self, seed: int):
        if seed == SEEDS[1]:
            raise KeyboardInterrupt  # as Ctrl-C during the second scene
        return super().make(seed)


def test_an_interrupted_truth_run_keeps_the_scenes_that_finished(tmp_path: Path) -> None:
    with pytest.raises(KeyboardInterrupt):
        truth_heatmaps(SEEDS, 1, 0.4, cache=tmp_path, spec=_StopsAtTheSecond())
    assert [p.name for p in tmp_path.iterdir()] == [truth_file_name(SceneSpec(), SEEDS[0], 1, 0.4, 0)]
