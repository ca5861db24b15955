"""Emitters: name map, PDDL/ASP text, and that the files are read by FD, UP and clingo."""

from __future__ import annotations

import json
import re
import subprocess

import pytest

from s3o_compile import travel
from s3o_compile.bench.synthetic import synthetic_task
from s3o_compile.emit import FILES, emit_task
from s3o_compile.emit.names import RESERVED, SYMBOL, NameMap
from s3o_compile.task import Task
from tests.helpers import brute_force

HOSTILE = ["and", "Cup-1", "cup_1", "cup-1", "not", "object", "at", "X", "x", "total-cost", "_", "a" * 64, "9lives"]


def test_name_map_bijective_with_hostile_ids():
    nm = NameMap.build(["start", "and", "Start", "l-1", "l_1"], HOSTILE)
    syms = [s for _, s in nm.locations + nm.items]
    assert len(set(syms)) == len(syms)
    for s in syms:
        assert SYMBOL.match(s) and s not in RESERVED
    for scene_id, s in nm.locations + nm.items:
        assert nm.scene_id(s) == scene_id
    again = NameMap.from_json(json.loads(json.dumps(nm.to_json())))
    assert again == nm
    assert nm.item("Cup-1") != nm.item("cup_1") != nm.item("cup-1")


def test_name_map_deterministic():
    assert NameMap.build(["b", "a"], HOSTILE) == NameMap.build(["a", "b"], list(reversed(HOSTILE)))


def _hostile_task() -> Task:
    t = synthetic_task(4, 5, n_objects=4)
    placement = (("and", "loc01"), ("Cup-1", "loc02"), ("cup_1", "loc03"), ("not", "loc03"))
    return Task(
        t.domain_name,
        t.scene_name,
        t.scene_sha256,
        2,
        t.locations,
        placement,
        t.travel,
        t.pickup_cost,
        t.representatives,
        t.params,
    )


def test_emit_task_writes_deterministic_files(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir(), b.mkdir()
    paths = emit_task(_hostile_task(), a)
    emit_task(_hostile_task(), b)
    assert [p.name for p in paths] == list(FILES)
    for name in FILES:
        assert (a / name).read_bytes() == (b / name).read_bytes()
    dom = (a / "domain.pddl").read_text()
    assert "(:requirements :strips :typing :action-costs)" in dom and ":numeric-fluents" not in dom
    assert re.search(r"\(:types location item\)", dom) and "- object" not in dom
    prob = (a / "problem.pddl").read_text()
    n = len(_hostile_task().locations)
    assert prob.count("(= (travel ") == n * n  # self pairs too: no :equality
    assert "rank: 2" in prob and "sha256:" in prob
    assert Task.from_json(json.loads((a / "task.json").read_text())) == _hostile_task()


def test_triangle_violation_routes_legs(tmp_path):
    t = synthetic_task(4, 1, n_objects=3)
    matrix = [list(r) for r in t.travel]
    matrix[0][1] = matrix[0][2] + matrix[2][1] + 50  # start->loc01 is cheaper via loc02
    bad = Task(
        t.domain_name,
        t.scene_name,
        t.scene_sha256,
        1,
        t.locations,
        t.placement,
        tuple(map(tuple, matrix)),
        t.pickup_cost,
        t.representatives,
        t.params,
    )
    assert travel.satisfies_triangle(t.travel) and not travel.satisfies_triangle(bad.travel)
    emit_task(bad, tmp_path)
    lp = (tmp_path / "problem.lp").read_text()
    assert "via(l_start,l_loc01,1,l_start,l_loc02)." in lp


def test_regrets_are_exact_decomposition():
    t = synthetic_task(7, 3)
    dist, _ = travel.closure(t.travel)
    nodes = list(range(len(t.locations)))
    edge, end, bound = travel.regrets(dist, nodes, 0)
    order = [0, 3, 1, 6, 2, 5, 4]
    legs = sum(int(dist[a, b]) for a, b in zip(order, order[1:]))
    assert min(edge.values()) >= 0 and min(end.values()) >= 0
    assert bound + sum(edge[a, b] for a, b in zip(order, order[1:])) + end[order[-1]] == legs


def test_files_read_by_fd_translator_and_up_reader(tmp_path):
    from s3o_compile.backends.fd_backend import driver as _driver
    from s3o_compile.backends.taskfiles import load_task_dir
    from s3o_compile.backends.up_backend import read_pddl

    emit_task(_hostile_task(), tmp_path)
    problem = read_pddl(load_task_dir(tmp_path))
    assert len(problem.actions) == 2 and len(problem.goals) == 1
    out = subprocess.run(
        [__import__("sys").executable, str(_driver()), "--translate", "domain.pddl", "problem.pddl"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0, out.stdout[-500:]
    assert (tmp_path / "output.sas").is_file()


def test_clingo_alone_gives_optimal_plan(tmp_path):
    clingo = pytest.importorskip("clingo")
    t = synthetic_task(6, 4)
    emit_task(t, tmp_path)
    ctl = clingo.Control(["--opt-mode=opt"])
    ctl.load(str(tmp_path / "domain.lp"))
    ctl.load(str(tmp_path / "problem.lp"))
    ctl.ground([("base", [])])
    costs = []
    ctl.solve(on_model=lambda m: costs.append(m.cost[0]))
    assert costs[-1] == brute_force(t)  # over all visit orders, independently of the encoding
