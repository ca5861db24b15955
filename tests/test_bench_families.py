"""The tidy and homes families of `s3o bench generate`, the merged suite index, and the
comparison's solver names (issue 13): bounds are plans, provers agree, families generated
separately leave each other byte-identical."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from s3o_compile.backends import SOLVED_OPTIMAL, get_backend
from s3o_compile.bench.bounds import upper_bound
from s3o_compile.bench.families import TIDY_FAMILIES, tidy_family
from s3o_compile.bench.run import select
from s3o_compile.bench.solvers import bench_backend, split_names
from s3o_compile.bench.suite import FAMILIES, generate_suite, load_instance
from s3o_compile.cli import bench as cli_bench


@pytest.mark.parametrize("family", TIDY_FAMILIES)
def test_tidy_bound_is_a_plan_at_or_above_the_proven_optimum(family):
    """The local-search bound replays as a plan (upper_bound checks it) and is never
    below the optimum that clingo and FD prove and agree on."""
    for task, _ in tidy_family(family, (4, 5), 1, 2):
        bound = upper_bound(task)
        plans = [get_backend(b).solve(task, 60) for b in ("clingo", "fd:seq-opt-lmcut")]
        assert [p.status for p in plans] == [SOLVED_OPTIMAL, SOLVED_OPTIMAL]
        assert plans[0].cost == plans[1].cost <= bound
        assert bound <= 1.5 * plans[0].cost  # a local optimum, not an arbitrary order


def test_tidy_variants_have_their_goals():
    place, cap, both = (tidy_family(f, (7,), 1, 0)[0][0] for f in TIDY_FAMILIES)
    assert len(place.places) == 3 and place.capacity is None and place.drop_off is None  # 9 objects, a third
    assert not cap.places and cap.capacity == 3 and cap.drop_off is not None
    assert len(both.places) == 2 and both.capacity == 3 and both.drop_off is not None


def test_families_generated_separately_share_one_index(tmp_path):
    """A second family generated into a suite leaves the first byte-identical; the top-level
    index lists both, in FAMILIES order, with each family's own parameters."""
    out = tmp_path / "suite"
    generate_suite(out, sizes=(4,), per_size=1, seed=1, families=("tidy-capacity",), prove_s=20)
    before = {p: p.read_bytes() for p in (out / "tidy-capacity").iterdir()}
    generate_suite(out, sizes=(3,), per_size=2, seed=1, families=("synthetic",), prove_s=20)
    assert {p: p.read_bytes() for p in (out / "tidy-capacity").iterdir()} == before
    top = json.loads((out / "instances.json").read_text())
    assert top["families"] == ["synthetic", "tidy-capacity"]
    assert top["parameters"]["synthetic"]["sizes"] == [3] and top["parameters"]["tidy-capacity"]["per_size"] == 1
    assert [r["instance"] for r in top["instances"]] == ["synthetic/p01", "synthetic/p02", "tidy-capacity/p01"]
    tidy = top["instances"][2]
    assert tidy["capacity"] == 3 and tidy["place_goals"] == 0 and tidy["proven_optimal"]
    assert tidy["best_known_cost"] <= tidy["upper_bound"]
    assert "(bin-level ?n - level)" in (out / "tidy-capacity" / "domain.pddl").read_text()
    task = load_instance(out, "tidy-capacity/p01")
    assert not task.collect_only and get_backend("clingo").solve(task, 30).cost == tidy["best_known_cost"]


def test_homes_family_is_a_compiled_home(tmp_path):
    generate_suite(tmp_path, sizes=(3,), per_size=1, seed=0, families=("homes",), prove_s=20)
    (row,) = json.loads((tmp_path / "instances.json").read_text())["instances"]
    assert row["family"] == "homes" and row["objects"] == 3 and row["scene"] == "home-o03-1"
    assert row["proven_optimal"] and row["best_known_cost"] == row["upper_bound"]
    task = load_instance(tmp_path, "homes/p01")
    assert task.scene_sha256 != "0" * 64  # a compiled scene, not a synthetic task
    assert get_backend("clingo").solve(task, 30).cost == row["best_known_cost"]


def test_cli_family_names_match_the_generator():
    assert cli_bench.FAMILIES == FAMILIES


def test_split_names_keeps_search_strings_whole():
    text = "clingo,fd:astar(merge_and_shrink(a=b(c=[x(),y()]),d=1)),up:symk-opt"
    assert split_names(text) == ["clingo", "fd:astar(merge_and_shrink(a=b(c=[x(),y()]),d=1))", "up:symk-opt"]


def test_select_takes_the_first_of_each_size():
    rows = [
        {"family": "synthetic", "locations": 3, "objects": 3, "instance": "synthetic/p01"},
        {"family": "synthetic", "locations": 3, "objects": 3, "instance": "synthetic/p02"},
        {"family": "homes", "locations": 4, "objects": 3, "instance": "homes/p01"},
        {"family": "homes", "locations": 5, "objects": 3, "instance": "homes/p02"},  # same size: 3 objects
        {"family": "synthetic", "locations": 5, "objects": 6, "instance": "synthetic/p03"},
    ]
    assert [r["instance"] for r in select(rows, 1)] == ["synthetic/p01", "homes/p01", "synthetic/p03"]
    assert select(rows, None) == rows


def test_clingo_strategy_replaces_the_default():
    """clingo refuses a repeated option, so `clingo:usc` swaps bb for usc (and proves the same)."""
    usc, bb = bench_backend("clingo:usc"), bench_backend("clingo")
    assert "--opt-strategy=usc" in usc.options and "--opt-strategy=bb" not in usc.options  # type: ignore[attr-defined]
    task = tidy_family("tidy-both", (5,), 1, 0)[0][0]
    a, b = usc.solve(task, 60), bb.solve(task, 60)
    assert a.status == b.status == SOLVED_OPTIMAL and a.cost == b.cost


def test_killed_row_has_every_column_and_reads_proc():
    import os

    from s3o_compile.bench.cpuclock import proc_cpu_s, status_kb
    from s3o_compile.bench.measure import FIELDS
    from s3o_compile.bench.workers import CPU_LIMIT, cpu_grace_s, killed_row

    cpu, peak = proc_cpu_s(os.getpid(), reaped=False), status_kb(os.getpid(), "VmHWM") / 1024
    assert cpu > 0 and peak > 10  # this interpreter has run and holds more than 10 MB
    job = ("s", "tidy-both/p19", "clingo", 10.0, False, None)
    row = killed_row(job, {"locations": 30, "objects": 44}, 31.0, cpu, peak, CPU_LIMIT)
    assert tuple(row) == FIELDS and row["status"] == CPU_LIMIT and row["cost"] == "" and row["optimal"] == 0
    assert cpu_grace_s("clingo", 10) == 10 and cpu_grace_s("clingo", 100) == 50 and cpu_grace_s("up:symk-opt", 10) == 0


def _row(cost, proven, by="local-search"):
    return {"instance": "synthetic/p22", "best_known_cost": cost, "proven_optimal": proven, "best_known_by": by}


def _run(cost, backend, optimal=0):
    return {"instance": "synthetic/p22", "cost": cost, "backend": backend, "optimal": optimal}


def test_merged_row_takes_proofs_and_cheaper_plans_only():
    from s3o_compile.bench.bestknown import merged_row

    runs = [_run(7300, "fd:lama-first"), _run(7250, "milp", 1), _run(7250, "clingo", 1), _run("", "fd:blind")]
    assert merged_row(_row(7281, False), runs) == _row(7250, True, "clingo")  # first prover by name
    assert merged_row(_row(7281, False), runs[::-1]) == _row(7250, True, "clingo")  # order-free
    assert merged_row(_row(7281, False), [_run(7260, "fd:lama-first")]) == _row(7260, False, "fd:lama-first")
    assert merged_row(_row(7281, False), [_run(7290, "clingo")]) == _row(7281, False)  # dearer: kept
    assert merged_row(_row(7250, True, "fd:seq-opt-lmcut"), runs) == _row(7250, True, "fd:seq-opt-lmcut")
    for bad in ([_run(7250, "milp", 1), _run(7240, "clingo")], [_run(7250, "milp", 1), _run(7260, "clingo", 1)]):
        with pytest.raises(ValueError):
            merged_row(_row(7281, False), bad)
    with pytest.raises(ValueError):  # a plan below a proven optimum
        merged_row(_row(7250, True, "fd:seq-opt-lmcut"), [_run(7200, "clingo")])


def test_merge_rewrites_family_and_top_indexes(tmp_path):
    import json
    import shutil

    from s3o_compile.bench.bestknown import merge
    from s3o_compile.scene import dump_json

    suite = Path(__file__).resolve().parent.parent / "domains" / "bench"
    for fam in ("synthetic", "homes"):
        (tmp_path / fam).mkdir()
        shutil.copyfile(suite / fam / "instances.json", tmp_path / fam / "instances.json")
    doc = json.loads((tmp_path / "synthetic" / "instances.json").read_text())
    row = doc["instances"][-1]  # made unproven here: the committed suite may have proven it since
    row.update(proven_optimal=False, best_known_by="local-search", best_known_cost=row["upper_bound"])
    (tmp_path / "synthetic" / "instances.json").write_text(dump_json(doc))
    run = {"instance": row["instance"], "cost": row["upper_bound"] - 1, "backend": "milp", "optimal": 1}
    assert merge(tmp_path, [run]) == [row["instance"]]
    first = (tmp_path / "instances.json").read_bytes()
    top = {r["instance"]: r for r in json.loads(first)["instances"]}
    assert top[row["instance"]]["proven_optimal"] and top[row["instance"]]["best_known_cost"] == run["cost"]
    assert top[row["instance"]]["best_known_by"] == "milp"
    assert merge(tmp_path, [run]) == [] and (tmp_path / "instances.json").read_bytes() == first


def test_bestknown_bad_input_is_one_line_and_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A missing suite, a missing or foreign CSV and a contradiction: exit 2, one line, nothing written."""
    import shutil

    from s3o_exec.cli import main

    suite = Path(__file__).resolve().parent.parent / "domains" / "bench"
    row = next(r for r in json.loads((suite / "instances.json").read_text())["instances"] if r["proven_optimal"])
    foreign = tmp_path / "other.csv"
    foreign.write_text("a,b\n1,2\n")
    clash = tmp_path / "clash.csv"
    clash.write_text(f"instance,backend,cost,optimal\n{row['instance']},x,{row['best_known_cost'] - 1},0\n")
    copy = tmp_path / "suite"
    shutil.copytree(suite / row["family"], copy / row["family"])
    shutil.copyfile(suite / "instances.json", copy / "instances.json")
    before = (copy / row["family"] / "instances.json").read_bytes()
    cases = [
        ([str(tmp_path / "nowhere"), str(foreign)], "not a suite"),
        ([str(copy), str(tmp_path / "missing.csv")], "no such results file"),
        ([str(copy), str(foreign)], "no column 'instance'"),
        ([str(copy), str(clash)], "below the proven optimum"),
    ]
    for argv, words in cases:
        assert main(["bench", "best-known", *argv]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and words in err, err
    assert (copy / row["family"] / "instances.json").read_bytes() == before
