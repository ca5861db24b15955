"""Geodesic lengths and paths, checked against geometry by hand and an independent grid search."""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from s3o_compile.scene import Scene
from s3o_compile.world.geodesic import Geodesic, geodesic
from s3o_compile.world.maps import OccupancyMap, navigation_map, true_map
from s3o_compile.world.visibility import PixelVisibility

R = 0.3  # robot radius of every scene here


def _table(tid: str, x: float, y: float, w: float, d: float, yaw: float = 0.0) -> dict:
    return {"id": tid, "center": [x, y], "size": [w, d], "yaw": yaw, "height": 0.75}


def _scene(tables: list[dict], obstacles: tuple[dict, ...] = (), size: float = 10.0) -> Scene:
    t0 = tables[0]
    return Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "geo",
            "workspace": {"min": [0, 0], "max": [size, size]},
            "robot": {"start": [0.5, 0.5, 0.0], "radius": R},
            "tables": tables,
            "obstacles": list(obstacles),
            "objects": [{"id": "cup", "position": t0["center"]}],
        }
    )


@functools.cache
def one_table() -> OccupancyMap:
    """One axis-aligned 2 m x 1 m table in the middle of a 10 m room."""
    return navigation_map(_scene([_table("t", 5.0, 5.0, 2.0, 1.0)]))


@functools.cache
def cluttered() -> OccupancyMap:
    """Tables at several angles and chairs, some unmapped (true map has them all)."""
    tables = [
        _table("bar", 5.0, 9.2, 6.0, 0.8),
        _table("mid", 5.0, 5.0, 2.0, 1.0, 0.3),
        _table("a", 2.0, 3.0, 0.8, 0.8),
        _table("b", 8.0, 3.0, 0.8, 0.8, 0.7),
        _table("c", 2.0, 7.0, 0.8, 0.8),
        _table("d", 8.0, 7.0, 0.8, 0.8, 0.2),
    ]
    chairs = [
        {"id": f"ch{i}", "center": c, "size": [0.45, 0.45], "yaw": 0.4, "height": 0.9, "mapped": i % 2 == 0}
        for i, c in enumerate([[5.0, 6.3], [2.0, 3.9], [8.0, 3.8], [2.0, 6.1], [6.5, 8.4]])
    ]
    return true_map(_scene(tables, chairs))


def _grid_lengths(occ: OccupancyMap, a_px: np.ndarray, b_px: np.ndarray) -> np.ndarray:
    """Independent 8-connected Dijkstra on the free raster between pixel centres."""
    free = ~occ.blocked
    rows, cols = free.shape
    ids = np.arange(rows * cols).reshape(rows, cols)
    src, dst, w = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        for r in range(rows - dr):
            for c in range(max(0, -dc), min(cols, cols - dc)):
                if free[r, c] and free[r + dr, c + dc]:
                    src.append(ids[r, c])
                    dst.append(ids[r + dr, c + dc])
                    w.append(math.hypot(dr, dc))
    graph = coo_matrix((w, (src, dst)), shape=(rows * cols,) * 2).tocsr()
    d = dijkstra(graph, directed=False, indices=ids[a_px[:, 0], a_px[:, 1]])
    return d[np.arange(len(a_px)), ids[b_px[:, 0], b_px[:, 1]]] * occ.frame.resolution


def _polyline(p: np.ndarray) -> float:
    return float(np.hypot(*np.diff(p, axis=0).T).sum())


@functools.cache
def _free_pixels(make) -> np.ndarray:
    return np.argwhere(~make().blocked)


def _free_point(make, k: int, du: float, dv: float) -> np.ndarray:
    """A free point: the centre of the k-th free pixel moved within its pixel."""
    occ = make()
    r, c = _free_pixels(make)[k % len(_free_pixels(make))]
    return occ.frame.to_world(r, c) + occ.frame.resolution * np.array([du, dv])


index = st.integers(0, 10**9)
offset = st.floats(-0.49, 0.49)


@settings(max_examples=300, deadline=None, derandomize=True)  # fixed examples: see the xfail below
@given(index, offset, offset, index, offset, offset)
def test_length_at_least_straight_and_equal_when_segment_free(k0, u0, v0, k1, u1, v1):
    occ = cluttered()
    g = geodesic(occ)
    a, b = _free_point(cluttered, k0, u0, v0), _free_point(cluttered, k1, u1, v1)
    assert occ.is_free(np.stack([a, b])).all()
    straight = math.dist(a, b)
    length = g.length(a, b)
    assert length >= straight - 1e-9
    if g.segment_free(a[None], b[None])[0]:
        assert length == pytest.approx(straight, abs=1e-12)
    else:
        assert length > straight
    if math.isfinite(length):
        path = g.path(a, b)
        assert np.array_equal(path[0], a) and np.array_equal(path[-1], b)
        assert g.segment_free(path[:-1], path[1:]).all()
        assert _polyline(path) == pytest.approx(length, abs=0.1)


def test_path_around_table_matches_tangent_arc_geometry_and_beats_far_detour():
    g = Geodesic(one_table())
    s, t = np.array([1.0, 5.0]), np.array([9.0, 5.0])
    path = g.path(s, t)
    assert len(path) >= 3 and g.segment_free(path[:-1], path[1:]).all()
    # Exact: tangent to the rounded corner (4, 5.5) or (4, 4.5), arc, 2 m along the side, mirror.
    d = math.hypot(3.0, 0.5)
    turn = math.atan2(0.5, 3.0) + math.asin(R / d)
    exact = 2 * (math.sqrt(d * d - R * R) + R * turn) + 2.0
    length = g.length(s, t)
    assert exact <= length <= exact + 0.05
    assert _polyline(path) == pytest.approx(length, abs=1e-9)
    # A detour by hand: up to a metre above the table, across, and down again.
    detour = np.array([s, [4.0, 6.5], [6.0, 6.5], t])
    assert g.segment_free(detour[:-1], detour[1:]).all()
    assert length < _polyline(detour)
    # And the path really goes round: no waypoint inside the table's grown footprint.
    assert one_table().is_free(path).all()


def test_free_segment_is_the_straight_line():
    g = Geodesic(one_table())
    a, b = [1.0, 1.0], [9.0, 2.0]
    assert g.length(a, b) == pytest.approx(math.dist(a, b))
    assert np.allclose(g.path(a, b), [a, b])


def test_unreachable_targets_are_inf_with_empty_path():
    # Four tables (touching) enclose a pocket; a point inside it is free but unreachable.
    ring = [
        _table("n", 5.0, 6.6, 3.0, 0.4),
        _table("s", 5.0, 3.4, 3.0, 0.4),
        _table("w", 3.7, 5.0, 0.4, 2.8),
        _table("e", 6.3, 5.0, 0.4, 2.8),
    ]
    occ = navigation_map(_scene(ring))
    g = Geodesic(occ)
    outside, pocket, in_table = [1.0, 1.0], [5.0, 5.0], [5.0, 6.6]
    assert occ.is_free(np.array([outside, pocket])).all()
    for a, b in [
        (outside, pocket),
        (pocket, outside),
        (outside, in_table),
        (in_table, outside),
        (outside, [-3.0, 4.0]),
        (outside, [0.1, 5.0]),
    ]:
        assert g.length(a, b) == math.inf
        assert g.path(a, b).shape == (0, 2)
    assert np.isinf(g.lengths(np.array([outside, pocket]), np.array([pocket, outside]))).all()
    assert g.length(pocket, [5.2, 5.3]) == pytest.approx(math.dist(pocket, [5.2, 5.3]))


@pytest.mark.parametrize("make", [one_table, cluttered])
def test_against_independent_grid_dijkstra(make):
    occ = make()
    g = geodesic(occ)
    rng = np.random.default_rng(7)
    free_px = np.argwhere(~occ.blocked)
    a_px, b_px = free_px[rng.integers(len(free_px), size=40)], free_px[rng.integers(len(free_px), size=40)]
    grid = _grid_lengths(occ, a_px, b_px)
    vg = g.lengths(occ.frame.to_world(*a_px.T), occ.frame.to_world(*b_px.T))
    assert np.array_equal(np.isinf(vg), np.isinf(grid))
    ok = np.isfinite(grid)
    assert (vg[ok] <= grid[ok] + occ.frame.resolution).all()
    assert (vg[ok] >= 0.9 * grid[ok]).all()


def test_passage_one_pixel_wide_is_found():
    # Two tables leave a slit one pixel column wide (x = 5.025, 0.31 m from both).
    left, right = 5.025 - R - 0.01, 5.025 + R + 0.01
    tables = [
        _table("l", (0.05 + left) / 2, 5.0, left - 0.05, 0.6),
        _table("r", (right + 9.95) / 2, 5.0, 9.95 - right, 0.6),
    ]
    occ = navigation_map(_scene(tables))
    g = Geodesic(occ)
    a, b = np.array([3.0, 2.0]), np.array([7.0, 8.0])
    length = g.length(a, b)
    assert math.isfinite(length) and length >= math.dist(a, b)
    path = g.path(a, b)
    assert g.segment_free(path[:-1], path[1:]).all()
    assert _polyline(path) == pytest.approx(length, abs=0.05)
    # It crosses the tables' line y = 5 inside the slit's pixel column [5.0, 5.05).
    i = int(np.flatnonzero((path[:-1, 1] <= 5.0) & (path[1:, 1] > 5.0))[0])
    (x0, y0), (x1, y1) = path[i], path[i + 1]
    assert 5.0 <= x0 + (5.0 - y0) / (y1 - y0) * (x1 - x0) < 5.05


def test_batched_api_matches_single_queries_and_is_symmetric():
    occ = cluttered()
    g = geodesic(occ)
    assert geodesic(occ) is g and geodesic(one_table()) is not g
    rng = np.random.default_rng(3)
    pts = occ.frame.to_world(*np.argwhere(~occ.blocked)[rng.integers(int((~occ.blocked).sum()), size=12)].T)
    pts = np.concatenate([pts, [[5.0, 5.0]]])  # one blocked point (inside a table)
    m = g.length_matrix(pts)
    assert m.shape == (13, 13) and np.array_equal(m, m.T)
    assert np.all(np.diag(m)[:12] == 0) and np.isinf(m[12]).all()
    singles = np.array([[g.length(p, q) for q in pts] for p in pts])
    assert np.array_equal(m, singles)
    for i, j in [(0, 5), (3, 9), (7, 1)]:
        fwd, back = g.path(pts[i], pts[j]), g.path(pts[j], pts[i])
        assert np.array_equal(fwd, back[::-1])


def test_grid_fallback_when_the_graph_has_no_route():
    """Strip the graph of its vertices: every detour must then come from the grid search."""
    occ = one_table()
    full = Geodesic(occ).index
    no_vertices = PixelVisibility(full.visible[:, :0], full.lost, full.lost_seen[:, :0])
    stripped = dataclasses.replace(
        full,
        vertices=full.vertices[:0],
        dist=full.dist[:0, :0],
        pred=full.pred[:0, :0],
        n_passage=0,
        _pixels={"v": no_vertices},
    )
    g = Geodesic(occ, index=stripped)
    s, t = np.array([1.0, 5.0]), np.array([9.0, 5.0])
    exact = Geodesic(occ).length(s, t)
    grid = g.length(s, t)
    assert exact <= grid <= 1.09 * exact
    path = g.path(s, t)
    assert g.segment_free(path[:-1], path[1:]).all()
    assert exact - 1e-9 <= _polyline(path) <= grid + 1e-9
    assert len(path) < 10  # shortcut, not a staircase of pixel centres


def test_generated_restaurant_narrow_gap_matches_grid():
    """A bent passage 1-2 px wide between a chair and a table (restaurant 3's true map): the
    graph used to detour 3.25 m around it; its passage vertices now lead through it."""
    from s3o_compile.scene.generator import generate_restaurant

    occ = true_map(generate_restaurant(3))
    a_px, b_px = occ.frame.to_pixel(np.array([[7.425, 5.525]])), occ.frame.to_pixel(np.array([[5.525, 2.675]]))
    a_px, b_px = np.stack(a_px, axis=1), np.stack(b_px, axis=1)
    grid = _grid_lengths(occ, a_px, b_px)
    g = geodesic(occ)
    a, b = occ.frame.to_world(*a_px.T), occ.frame.to_world(*b_px.T)
    vg = g.lengths(a, b)
    assert math.dist(a[0], b[0]) < vg[0] <= grid[0] + occ.frame.resolution
    path = g.path(a[0], b[0])
    assert g.segment_free(path[:-1], path[1:]).all()
    assert _polyline(path) == pytest.approx(vg[0], abs=0.05)


def test_passage_vertices_at_the_mouths_of_a_straight_slit_and_none_elsewhere():
    """A 6 m corridor two pixels wide between two long tables is the only way from the left
    to the right: two vertices (its mouths) suffice, and the length obeys the geometry."""
    from s3o_compile.world.graph_vertices import passage_vertices

    lo, hi = 4.665, 5.335  # base centres free for 4.965 < y < 5.035: pixel rows at 4.975 and 5.025
    tables = [_table("lo", 5.0, (0.05 + lo) / 2, 6.0, lo - 0.05), _table("hi", 5.0, (hi + 9.95) / 2, 6.0, 9.95 - hi)]
    occ = navigation_map(_scene(tables))
    pv = passage_vertices(occ.frame, occ.blocked)
    assert len(pv) == 2 and np.allclose(pv[:, 1], 5.025)
    assert 2.0 - R < pv[0, 0] < 2.0 and 8.0 < pv[1, 0] < 8.0 + R  # at the two ends, off the tables
    s, t = np.array([1.0, 2.0]), np.array([9.0, 8.0])
    length = Geodesic(occ).length(s, t)
    # Through both ends of the band 4.965 <= y <= 5.035 at x = 2 and x = 8 ...
    lower = 2 * math.hypot(1.0, 4.965 - 2.0) + 6.0
    grid = _grid_lengths(occ, np.stack(occ.frame.to_pixel(s[None]), 1), np.stack(occ.frame.to_pixel(t[None]), 1))[0]
    assert lower <= length <= grid  # ... and no longer than the 8-connected grid path
    assert passage_vertices(one_table().frame, one_table().blocked).shape == (0, 2)  # wide aisles only


@pytest.mark.parametrize("kind", [navigation_map, true_map])
def test_sphere_traced_segment_test_equals_half_pixel_sampling(kind):
    """SegmentTest must give exactly the reference sampler's answers (with and without skip)."""
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.world.raster_segments import SegmentTest, segments_free

    occ = kind(generate_restaurant(5))
    f = occ.frame
    rng = np.random.default_rng(11)
    lo = np.array([f.x_min - 0.2, f.y_max - f.rows * f.resolution - 0.2])
    hi = np.array([f.x_min + f.cols * f.resolution + 0.2, f.y_max + 0.2])
    n = 4000
    a = rng.uniform(lo, hi, (n, 2))
    b = rng.uniform(lo, hi, (n, 2))
    b[: n // 2] = a[: n // 2] + rng.normal(0, 0.4, (n // 2, 2))  # short ones, often grazing a shape
    free_px = np.argwhere(~occ.blocked)  # and pixel centres, as the grounding's queries are
    a[-500:] = f.to_world(*free_px[rng.integers(len(free_px), size=500)].T)
    b[-250:] = a[-250:]  # zero-length segments
    test = SegmentTest(f, occ.blocked)
    for skip in (0.0, 0.14):
        ref = segments_free(f, occ.blocked, a, b, skip)
        assert 0.1 < ref.mean() < 0.9  # both answers well represented
        assert np.array_equal(test(a, b, skip), ref)


def test_points_whose_pixel_sees_nothing_get_exact_step_off_rays():
    """Precomputed centre rows and rays cast for off-centre points equal reference rays."""
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.world.raster_segments import segments_free
    from s3o_compile.world.visibility import STEP_OFF

    occ = true_map(generate_restaurant(1))
    g = Geodesic(occ)
    index = g.index
    assert len(index.lost)  # pixels hugging a shape exist on a restaurant
    rows, cols = np.divmod(index.lost, occ.frame.cols)
    pts = occ.frame.to_world(rows, cols)
    pts = np.concatenate([pts, pts + 0.3 * occ.frame.resolution])
    pts = pts[occ.is_free(pts)]
    nv = len(index.vertices)
    ref = segments_free(
        occ.frame,
        occ.blocked,
        np.repeat(pts, nv, axis=0),
        np.tile(index.vertices, (len(pts), 1)),
        STEP_OFF * occ.frame.resolution,
    ).reshape(len(pts), nv)
    seen = g.seen(pts)
    assert np.array_equal(seen[: len(index.lost)], ref[: len(index.lost)]) and ref.any()
    own = index.visible[occ.frame.flat_pixels(pts)].any(axis=1)  # off-centre points whose pixel sees something keep it
    assert np.array_equal(seen[~own], ref[~own])


def test_path_is_no_longer_than_a_grid_path_next_to_a_table():
    """b hugs a slightly tilted bar: its rays miss the bar's far corner, whose straight view
    clips the edge's pixel steps (path() used to go round the bar's other end: 9.95 m against
    a 4.60 m grid path); its escape, a pixel further off the bar, sees the corner."""
    from s3o_compile.scene.generator import generate_restaurant

    g = geodesic(true_map(generate_restaurant(3)))
    a, b = np.array([8.575, 2.625]), np.array([4.875, 0.825])
    grid = float(g.grid.lengths(a[None], b[None])[0])
    path = g.path(a, b)
    assert g.segment_free(path[:-1], path[1:]).all()
    assert _polyline(path) <= grid + 0.1
    assert _polyline(path) == pytest.approx(g.length(a, b), abs=0.1)


@functools.cache
def _true_map(kind: str, seed: int) -> OccupancyMap:
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.scene.home import generate_home

    return true_map(generate_restaurant(seed) if kind == "restaurant" else generate_home(seed))


# Known detours of the ray-only path() (before escapes): (kind, seed, a, b, its path length).
DETOURS = [
    ("restaurant", 3, (8.575, 2.625), (4.875, 0.825), 9.95),
    ("restaurant", 4, (9.4927, 3.5728), (1.3493, 8.4513), 12.90),
    ("restaurant", 4, (5.1793, 4.5941), (2.442, 6.0346), 4.49),
]


@pytest.mark.parametrize(("kind", "seed"), [("restaurant", 3), ("restaurant", 4), ("home", 0), ("home", 3)])
def test_path_length_and_an_independent_grid_search_agree(kind, seed):
    """Random free pairs (anywhere in their pixels) on true maps, homes with walls and doors
    0.8-1.0 m wide included: path() is free and neither it nor length() is longer than an
    independent 8-connected grid path (a feasible one) by more than a few pixels; path() is
    not longer than length() by more either. (Mitred corners, ~0.15 m per right angle
    turned, made homes' lengths up to 0.74 m longer than the grid path here.)"""
    occ = _true_map(kind, seed)
    g = geodesic(occ)
    f = occ.frame
    rng = np.random.default_rng(seed)
    free_px = np.argwhere(~occ.blocked)
    a_px, b_px = free_px[rng.integers(len(free_px), size=120)], free_px[rng.integers(len(free_px), size=120)]
    a = f.to_world(*a_px.T) + f.resolution * rng.uniform(-0.49, 0.49, (120, 2))
    b = f.to_world(*b_px.T) + f.resolution * rng.uniform(-0.49, 0.49, (120, 2))
    ends = np.hypot(*(a - f.to_world(*a_px.T)).T) + np.hypot(*(b - f.to_world(*b_px.T)).T)
    grid = _grid_lengths(occ, a_px, b_px) + ends  # a feasible raster path: no shortest path is longer
    lengths = g.lengths(a, b)
    assert np.array_equal(np.isinf(lengths), np.isinf(grid))
    for p, q, length, bound in zip(a, b, lengths, grid):
        path = g.path(p, q)
        if not math.isfinite(bound):
            assert len(path) == 0
            continue
        assert np.array_equal(path[0], p) and np.array_equal(path[-1], q)
        assert g.segment_free(path[:-1], path[1:]).all() and occ.is_free(path).all()
        assert math.dist(p, q) - 1e-9 <= length <= bound + 3 * f.resolution
        assert _polyline(path) <= min(length, bound) + 3 * f.resolution


@pytest.mark.parametrize(("kind", "seed", "a", "b", "before"), DETOURS)
def test_former_detours_follow_the_grid(kind, seed, a, b, before):
    occ = _true_map(kind, seed)
    g = geodesic(occ)
    a, b = np.asarray(a), np.asarray(b)
    grid = float(g.grid.lengths(a[None], b[None])[0])
    for p, q in ((a, b), (b, a)):
        path = g.path(p, q)
        assert g.segment_free(path[:-1], path[1:]).all()
        assert _polyline(path) <= grid + 0.1 < before
        assert _polyline(path) == pytest.approx(g.length(p, q), abs=0.1)
