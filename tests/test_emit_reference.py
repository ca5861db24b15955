"""The compile-speed rewrites of the writers (issue 26 item 3) against plain reference
implementations: the code as it was before, kept here, on small random inputs; every output
must be byte-identical (the committed compiled folders depend on it).

Covered: `emit.asp.visit_problem_lp` and `via_facts` (facts written in sorted order
without sorting), `emit.pddl.problem_pddl` (the travel lines), `travel.regrets` (now a view of
`regret_table`), `json_writer.dump_json` (fast paths for lists of one exact type),
`emit.manifest.record_tree` (hashlib's SHA-256 instead of the built-in one), the rasters'
windows, the overview's running maximum and the partition GeoJSON's rounding."""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from s3o_compile import travel
from s3o_compile.bench.synthetic import synthetic_task, synthetic_tidy_task
from s3o_compile.emit import asp, pddl
from s3o_compile.emit.manifest import MANIFEST, file_record, record_tree
from s3o_compile.emit.names import NameMap
from s3o_compile.scene import dump_json
from s3o_compile.task import Task

# ---- reference implementations (the writers before the rewrite) ----------------------------


def ref_regrets(dist: np.ndarray, nodes: list[int], start: int) -> tuple[dict, dict, int]:
    """Plain loops over the assignment relaxation's pairs (a-major, the free end last), the
    duals from the same solvers, the regrets as dicts in that order."""
    cols = [b for b in nodes if b != start] + [-1]
    pairs = [(p, q) for p, a in enumerate(nodes) for q, b in enumerate(cols) if a != b]
    cost = [0 if cols[q] == -1 else int(dist[nodes[p]][cols[q]]) for p, q in pairs]
    ia = np.array([p for p, _ in pairs], dtype=np.int64)
    ib = np.array([q for _, q in pairs], dtype=np.int64)
    icost = np.array(cost, dtype=np.int64)
    if not pairs:
        y = np.zeros(len(nodes) + len(cols))
    elif len(nodes) > travel.HIGHS_NODES:
        y = travel.assignment_duals(icost, ia, ib, len(nodes))
    else:
        y = travel.highs_duals(icost, ia, ib, len(nodes), len(cols))
    y_out, y_in = [int(v) for v in y[: len(nodes)]], [int(v) for v in y[len(nodes) :]]
    reg = [c - y_out[p] - y_in[q] for (p, q), c in zip(pairs, cost)]
    if any(r < 0 for r in reg):
        y_out, y_in, reg = [0] * len(y_out), [0] * len(y_in), cost
    edge, end = {}, {}
    for (p, q), r in zip(pairs, reg):
        if cols[q] == -1:
            end[nodes[p]] = r
        else:
            edge[nodes[p], cols[q]] = r
    return edge, end, sum(y_out) + sum(y_in)


def ref_via_lines(task: Task, names: NameMap, pairs: Iterable[tuple[int, int]]) -> list[str]:
    """The via/5 facts of every pair whose cheapest walk has more than one hop, sorted."""
    _, nxt = travel.closure(task.travel)
    sym = [names.loc(l) for l in task.locations]
    out = []
    for i, j in pairs:
        hops = travel.path(nxt, i, j)
        if len(hops) > 2:
            out += [
                f"via({sym[i]},{sym[j]},{h + 1},{sym[a]},{sym[b]})." for h, (a, b) in enumerate(zip(hops, hops[1:]))
            ]
    return sorted(out)


def ref_leg_lines(task: Task, names: NameMap) -> list[str]:
    """The old writer's leg, regret and end_regret facts, built per pair and sorted as text."""
    dist, _ = travel.closure(task.travel)
    sym = [names.loc(l) for l in task.locations]
    goal_locs = {l for _, l in task.placement} | {task.start}
    idx = [i for i, l in enumerate(task.locations) if l in goal_locs]
    edge, end, _ = ref_regrets(dist, idx, 0)
    legs = [f"end_regret({sym[i]},{end[i]})." for i in idx]
    for i in idx:
        for j in idx:
            if i != j and j != 0:
                legs += [f"leg({sym[i]},{sym[j]},{int(dist[i, j])}).", f"regret({sym[i]},{sym[j]},{edge[i, j]})."]
    return sorted(legs)


def ref_travel_lines(task: Task, names: NameMap) -> list[str]:
    """The old PDDL writer's travel lines: every ordered pair, sorted as text."""
    n = range(len(task.locations))
    sym = [names.loc(l) for l in task.locations]
    return sorted(f"    (= (travel {sym[i]} {sym[j]}) {int(task.travel[i][j])})" for i in n for j in n)


def ref_dump_json(document: Any) -> str:
    def leaf(value: Any) -> str:
        return json.dumps(value, allow_nan=False)

    def dump(value: Any, indent: str) -> str:
        inner = indent + "  "
        if isinstance(value, dict):
            if not value:
                return "{}"
            body = ",\n".join(f"{inner}{json.dumps(str(k))}: {dump(value[k], inner)}" for k in sorted(value))
            return "{\n" + body + "\n" + indent + "}"
        if isinstance(value, (list, tuple)):
            if all(not isinstance(v, (dict, list, tuple)) for v in value):
                return "[" + ", ".join(map(leaf, value)) + "]"
            return "[\n" + ",\n".join(inner + dump(v, inner) for v in value) + "\n" + indent + "]"
        return leaf(value)

    return dump(document, "") + "\n"


# ---- inputs ------------------------------------------------------------------------------

# ids whose symbols are prefixes of each other or differ after a prefix: the sorted-order walk
# must give what sorting the finished lines gives
TRICKY = ["a", "a2", "a_2", "a-2", "ab", "b", "A", "a1", "a10", "a_", "z9", "9"]


def renamed(task: Task, rng: np.random.Generator) -> Task:
    """`task` with locations and objects renamed to clashing, prefix-sharing ids."""
    pool = [f"{p}{q}" for p in TRICKY for q in ("", "x", "_1")]
    locs = [task.start] + list(rng.choice(pool, size=len(task.locations) - 1, replace=False))
    lmap = dict(zip(task.locations, locs))
    objs = rng.choice([f"o{p}" for p in pool], size=len(task.goal), replace=False)
    omap = dict(zip(task.goal, objs))
    return dataclasses.replace(
        task,
        locations=tuple(locs),
        placement=tuple((omap[o], lmap[l]) for o, l in task.placement),
        places=tuple((omap[o], lmap[l]) for o, l in task.places),
        drop_off=lmap.get(task.drop_off) if task.drop_off is not None else None,
        after=tuple((omap[a], omap[b]) for a, b in task.after),
    )


def collect_tasks() -> list[Task]:
    rng = np.random.default_rng(7)
    out = []
    for seed, (n, objects) in enumerate([(2, 1), (3, 2), (5, 7), (9, 9), (14, 20), (23, 30)]):
        t = synthetic_task(n, seed, n_objects=objects)
        out.append(t)
        out.append(renamed(t, rng))
        bad = np.array(t.travel)  # a violated triangle inequality: routed legs (via/5)
        if n > 3:
            bad[0, 1] = bad[0, 2] + bad[2, 1] + 40
            bad[3, 1] = bad[3, 2] + bad[2, 1] + 7
        out.append(dataclasses.replace(renamed(t, rng), travel=tuple(map(tuple, bad.tolist()))))
    # a task whose placement leaves some locations without goal objects (idx != all locations)
    t = synthetic_task(8, 11, n_objects=7)
    out.append(dataclasses.replace(t, placement=t.placement[:3]))
    return out


def tidy_tasks() -> list[Task]:
    rng = np.random.default_rng(3)
    out = []
    for seed, (n, objects, place, cap) in enumerate([(4, 3, 1, None), (6, 6, 2, 2), (9, 10, 4, 3), (12, 12, 5, 1)]):
        t = synthetic_tidy_task(n, seed, objects, place, cap)
        out += [t, renamed(t, rng)]
    t = synthetic_tidy_task(7, 9, 6, 2, 2)  # the first placed object's target is where a collected one stands
    out.append(dataclasses.replace(t, after=((t.placement[0][0], t.placement[3][0]),)))
    return out


# ---- tests -------------------------------------------------------------------------------


@pytest.mark.parametrize("highs", [True, False], ids=["highs", "assignment"])
def test_visit_problem_lp_equals_reference(highs: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    """After the header and the start/pickup_cost/at/bound facts: the sorted leg facts, then the
    sorted via facts, exactly as sorting the finished lines gave them."""
    monkeypatch.setattr(travel, "HIGHS_NODES", 10**9 if highs else 0)
    for task in collect_tasks():
        names = NameMap.for_task(task)
        lines = asp.visit_problem_lp(task, names).splitlines()
        bound = next(k for k, line in enumerate(lines) if line.startswith("bound("))
        legs = ref_leg_lines(task, names)
        goal = {l for _, l in task.placement} | {task.start}
        idx = [i for i, l in enumerate(task.locations) if l in goal]
        vias = ref_via_lines(task, names, [(i, j) for i in idx for j in idx if i != j and j != 0])
        assert lines[bound + 1 :] == legs + vias
        assert lines[bound] == f"bound({ref_regrets(travel.closure(task.travel)[0], idx, 0)[2]})."


def test_event_problem_lp_vias_equal_reference() -> None:
    for task in tidy_tasks() + collect_tasks():
        names = NameMap.for_task(task)
        _, nxt = travel.closure(task.travel)
        n = range(len(task.locations))
        vias, indirect = asp.via_facts(task, names, nxt, ~np.eye(len(n), dtype=bool))
        want = ref_via_lines(task, names, [(i, j) for i in n for j in n if i != j])
        assert sorted(vias) == want
        assert indirect == len({line.split(",")[0] + line.split(",")[1] for line in want})
        if not task.collect_only:
            assert asp.event_problem_lp(task, names).endswith("\n".join(sorted(vias)) + "\n")


def test_problem_pddl_equals_reference() -> None:
    for task in collect_tasks() + tidy_tasks():
        names = NameMap.for_task(task)
        lines = pddl.problem_pddl(task, names).splitlines()
        first = next(k for k, line in enumerate(lines) if line.startswith("    (= (travel "))
        want = ref_travel_lines(task, names)
        assert lines[first : first + len(want)] == want
        assert lines[first + len(want)] == "    (= (total-cost) 0)"
        assert sum(line.startswith("    (= (travel ") for line in lines) == len(want)


def test_routed_legs_are_written() -> None:
    """The reference comparison above is not vacuous: some tasks route legs through others."""
    texts = [asp.visit_problem_lp(t, NameMap.for_task(t)) for t in collect_tasks()]
    assert sum("via(" in text for text in texts) >= 3
    assert sum("travel satisfies the triangle inequality" in text for text in texts) >= 6


@pytest.mark.parametrize("limit", [10**9, 0], ids=["highs", "assignment"])
def test_regrets_equal_reference(limit: int, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(travel, "HIGHS_NODES", limit)
    rng = np.random.default_rng(5)
    for n in (1, 2, 3, 6, 11, 30):
        d = rng.integers(1, 400, (n, n))
        np.fill_diagonal(d, 0)
        for nodes in (list(range(n)), sorted(rng.choice(n, size=max(1, n // 2), replace=False).tolist())):
            start = nodes[0]
            new = travel.regrets(d, nodes, start)
            old = ref_regrets(d, nodes, start)
            assert new == old and list(new[0]) == list(old[0]) and list(new[1]) == list(old[1])


def random_document(rng: np.random.Generator, depth: int = 0) -> Any:
    leaves = [
        lambda: int(rng.integers(-(10**12), 10**12)),
        lambda: float(rng.normal() * 10.0 ** int(rng.integers(-8, 8))),
        lambda: str(rng.choice(["a", "é", 'x"y', "tab\t", "", "\u2603", "l_1"])),
        lambda: bool(rng.integers(2)),
        lambda: None,
        lambda: 0.1 + 0.2,
        lambda: -0.0,
    ]
    kind = rng.integers(0, 6 if depth < 4 else 2)
    if kind <= 1:
        return leaves[int(rng.integers(len(leaves)))]()
    n = int(rng.integers(0, 6))
    if kind == 2:  # a list of one leaf type (the fast paths)
        make = leaves[int(rng.integers(len(leaves)))]
        return [make() for _ in range(n)]
    if kind == 3:
        return tuple(random_document(rng, depth + 1) for _ in range(n))
    if kind == 4:
        return [random_document(rng, depth + 1) for _ in range(n)]
    return {str(rng.choice(["b", "a", "c", "1", "é"])) + str(i): random_document(rng, depth + 1) for i in range(n)}


def test_dump_json_equals_reference() -> None:
    rng = np.random.default_rng(11)
    docs = [random_document(rng) for _ in range(400)]
    docs += [[1, 2, True], [True, False], [1.5, 2], ["a", 1], [[1, 2], [3, 4]], (1, 2), [], {}, {"k": []}]
    docs += [[np.int64(3), 4], [np.float32(0.5)], [10**30, -5]]
    for doc in docs:
        try:
            want = ref_dump_json(doc)
        except (TypeError, ValueError) as exc:
            with pytest.raises(type(exc)):
                dump_json(doc)
            continue
        assert dump_json(doc) == want, doc


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_dump_json_refuses_non_finite_in_lists(bad: float) -> None:
    for doc in ([bad], [1.0, bad], {"a": [0.5, bad]}):
        with pytest.raises(ValueError):
            dump_json(doc)


def test_record_tree_equals_file_records(tmp_path) -> None:
    (tmp_path / "k1").mkdir()
    (tmp_path / "k1" / "a.txt").write_bytes(b"x" * 70_001)
    (tmp_path / "b.bin").write_bytes(bytes(range(256)))
    (tmp_path / "empty").write_bytes(b"")
    (tmp_path / MANIFEST).write_text("{}")
    table = record_tree(tmp_path)
    assert list(table) == ["b.bin", "empty", "k1/a.txt"]
    for rel, rec in table.items():
        assert rec == file_record(tmp_path / rel)


def test_raster_box_equals_nonzero_reference() -> None:
    from s3o_compile.emit.rasters import window_box

    rng = np.random.default_rng(2)
    for shape in ((1, 1), (3, 7), (40, 33)):
        for density in (0.0, 0.001, 0.05, 0.5, 1.0):
            mask = rng.random(shape) < density
            rows, cols = np.nonzero(mask)
            want = (0, 0, 0, 0) if not rows.size else (rows.min(), cols.min(), rows.max() + 1, cols.max() + 1)
            assert window_box(mask) == tuple(int(v) for v in want)


def test_overview_max_equals_fancy_index_max() -> None:
    from s3o_compile.emit.overview import stack_max

    rng = np.random.default_rng(4)
    stack = rng.random((9, 5, 6)).astype(np.float32)
    for rows in ([0], [3], list(range(9)), [0, 1, 2], [8, 2, 5], [4, 4]):
        assert np.array_equal(stack_max(stack, rows), stack[rows].max(axis=0))
        assert stack_max(stack, rows).dtype == np.float32


def test_partition_geojson_is_rounded_like_before(tmp_path) -> None:
    """Before, the whole feature list went through `rounded` (region geometries a second
    time); now only what `_region_json` did not round: rounding twice changes nothing, so the
    features are their own `rounded` image on real compiles."""
    from s3o_compile.compiler import compile_scene
    from s3o_compile.emit.geojson import rounded

    root = Path(__file__).resolve().parents[1]
    for name in ("two-cups", "tidy-home"):
        folder = compile_scene(root / "examples" / "scenes" / f"{name}.json", tmp_path)
        for path in sorted(folder.glob("k*/partition.geojson")):
            doc = json.loads(path.read_text())
            assert doc["features"] == rounded(doc["features"])
            assert path.read_text() == (root / "domains" / name / path.relative_to(folder)).read_text()


def test_known_closed_submatrix_equals_checked_closure() -> None:
    """The compiler checks all of a scene's poses once and tells the emitters: a
    submatrix of a closed matrix on its rows and columns (repeated ones too) is closed, so
    skipping the check gives the same closure."""
    rng = np.random.default_rng(8)
    for n, gamma in ((2, 20.0), (5, 20.0), (12, 0.0), (40, 20.0), (40, 0.0)):
        cells = np.array([(i % 7, i // 7) for i in range(n)], dtype=float)  # >= 0.4 m apart: no zero leg
        xy = cells + rng.uniform(-0.3, 0.3, (n, 2))
        raw = np.rint(10 * (np.hypot(*(xy[:, None] - xy[None]).transpose(2, 0, 1)) / 0.4 + gamma)).astype(np.int64)
        full = travel.closure(raw)[0]  # closed by construction
        assert travel.is_closed(full)
        for _ in range(5):
            at = sorted(rng.choice(n, size=int(rng.integers(1, n + 1)), replace=False).tolist())
            at += at[: int(rng.integers(0, 3))]  # two locations sharing a pose: repeated indices
            sub = full[np.ix_(at, at)]
            a, b = travel.closure(sub, known_closed=True), travel.closure(sub)
            assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not travel.is_closed(np.array([[0, 100, 10], [100, 0, 10], [10, 10, 0]]))  # 0 -> 1 via 2 is 20


def ref_voronoi_labels(frame, positions: np.ndarray, reach: float, free: np.ndarray) -> np.ndarray:
    """One full-frame pass per site (the labels before the per-site window)."""
    centres = frame.centres()
    best = np.full(frame.shape, np.inf)
    labels = np.full(frame.shape, -1, dtype=np.int16)
    for i, (x, y) in enumerate(np.asarray(positions, dtype=float).reshape(-1, 2)):
        d2 = (centres[..., 0] - x) ** 2 + (centres[..., 1] - y) ** 2
        take = (d2 <= reach * reach) & (d2 < best) & free
        best[take] = d2[take]
        labels[take] = i
    return labels


def test_voronoi_labels_equal_full_frame_reference() -> None:
    from s3o_compile.statespace.voronoi import voronoi_labels
    from s3o_compile.world.maps import GridFrame

    rng = np.random.default_rng(12)
    for resolution, reach in ((0.05, 1.0), (0.1, 0.35), (0.05, 0.049), (0.2, 30.0)):
        frame = GridFrame(-1.0, -1.0, resolution, int(round(4 / resolution)), int(round(6 / resolution)))
        free = rng.random(frame.shape) < 0.8
        for n in (1, 3, 25):  # sparse sites: cells reach their disc's rim; dense: neighbours cut them
            sites = np.concatenate([rng.uniform((-1.5, -1.5), (5.5, 3.5), (n, 2)), [[0.5, 0.5], [0.5, 0.5]]])  # ties
            sites = np.concatenate([sites, np.round(sites[:5] / resolution) * resolution])  # on pixel edges
            got, want = voronoi_labels(frame, sites, reach, free), ref_voronoi_labels(frame, sites, reach, free)
            assert np.array_equal(got, want)
