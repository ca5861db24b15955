"""Voronoi cells and their adjacency against brute-force distance computations."""

from __future__ import annotations

import numpy as np
from scipy.spatial.distance import cdist

from s3o_compile.scene import Scene
from s3o_compile.statespace import optimise
from s3o_compile.statespace.voronoi import adjacency, build_cells, reachable_free
from s3o_compile.world.maps import GridFrame, navigation_map


def scene(objects, tables=None, start=(0.6, 0.6)) -> Scene:
    return Scene.from_json(
        {
            "format": "s3o-scene/1",
            "name": "vor-room",
            "workspace": {"min": [0.0, 0.0], "max": [8.0, 5.0]},
            "robot": {"start": [*start, 0.0]},
            "tables": tables or [{"id": "t1", "center": [4.0, 2.5], "size": [6.0, 0.8], "yaw": 0.0, "height": 0.75}],
            "objects": [{"id": f"o{i}", "position": list(p)} for i, p in enumerate(objects)],
        }
    )


def cells_of(sc: Scene):
    frame = GridFrame.for_scene(sc)
    free = reachable_free(navigation_map(sc), sc.robot.start[:2])
    pos = np.array([o.position for o in sc.objects])
    return frame, free, pos, build_cells(frame, tuple(o.id for o in sc.objects), pos, sc.robot.reach, free)


def test_labels_are_nearest_site_within_reach_on_free_space():
    sc = scene([(2.0, 2.6), (2.5, 2.4), (4.5, 2.5), (6.2, 2.7)])
    frame, free, pos, cells = cells_of(sc)
    d = cdist(frame.centres().reshape(-1, 2), pos).reshape(frame.shape + (len(pos),))
    nearest = np.argmin(d, axis=-1)
    inside = (d.min(axis=-1) <= 1.0) & free
    want = np.where(inside, nearest, -1)
    assert cells.labels.dtype == np.int16
    np.testing.assert_array_equal(cells.labels, want)
    for i, px in enumerate(cells.pixels):
        np.testing.assert_array_equal(px, np.flatnonzero(want.ravel() == i))
    assert cells.sym(np.array([[1.6, 1.8]]))[0] == 0


def test_adjacency_is_the_shared_raster_border():
    sc = scene([(2.0, 2.6), (2.5, 2.4), (4.0, 2.5), (6.3, 2.7)])  # o3 is > 2 reach from o2
    _, _, _, cells = cells_of(sc)
    lab = cells.labels
    brute = np.zeros((4, 4), bool)
    for r, c in zip(*np.nonzero(lab >= 0)):
        for dr, dc in ((0, 1), (1, 0)):
            if r + dr < lab.shape[0] and c + dc < lab.shape[1]:
                a, b = lab[r, c], lab[r + dr, c + dc]
                if b >= 0 and a != b:
                    brute[a, b] = brute[b, a] = True
    np.testing.assert_array_equal(cells.adjacency, brute)
    assert cells.adjacency[0, 1] and cells.adjacency[1, 2] and not cells.adjacency[2, 3]
    assert cells.neighbour_masks()[1] == 0b101


def test_unreachable_pocket_is_not_free():
    walls = [  # a closed box of tables around (6.5, 2.5): free inside, cut off from the start
        {"id": "a", "center": [6.5, 4.0], "size": [2.4, 0.4], "yaw": 0.0, "height": 0.75},
        {"id": "b", "center": [6.5, 1.0], "size": [2.4, 0.4], "yaw": 0.0, "height": 0.75},
        {"id": "c", "center": [5.5, 2.5], "size": [0.4, 2.6], "yaw": 0.0, "height": 0.75},
        {"id": "d", "center": [7.5, 2.5], "size": [0.4, 2.6], "yaw": 0.0, "height": 0.75},
    ]
    sc = scene([(6.5, 4.0)], tables=walls)
    frame, free, _, _ = cells_of(sc)
    assert navigation_map(sc).is_free(np.array([[6.5, 2.5]]))[0]
    assert not frame.sample(free, np.array([[6.5, 2.5]]))[0]
    assert frame.sample(free, np.array([[3.0, 2.5]]))[0]


def test_partition_region_labels_rebuild_the_cells():
    sc = scene([(2.0, 2.6), (2.5, 2.4), (4.5, 2.5)])
    result = optimise(sc, k=3)
    for part in result.partitions:
        labels = part.region_labels(sc)
        for li, loc in enumerate(part.locations):
            want = np.isin(result.cells.labels, [result.cells.sites.index(o) for o in loc.objects])
            np.testing.assert_array_equal(labels == li, want)
            assert loc.area_m2 == round(want.sum() * 0.05**2, 6)
            x, y = loc.representative
            assert result.frame.sample(labels, np.array([[x, y]]))[0] == li


def test_adjacency_helper_ignores_no_cell():
    lab = np.array([[0, -1, 1], [0, -1, 1]])
    assert not adjacency(lab, 2).any()


def test_delaunay_adjacency_links_far_sites_and_handles_degenerate_sets():
    from s3o_compile.statespace.voronoi import delaunay_adjacency

    square = np.array([[0.0, 0.0], [5.0, 0.0], [0.0, 5.0], [5.0, 5.0]])
    adj = delaunay_adjacency(square)
    assert adj.sum() == 2 * 5  # 4 sides + 1 diagonal, symmetric
    assert (adj == adj.T).all() and not adj.diagonal().any()
    line = np.array([[0.0, 0.0], [2.0, 2.0], [1.0, 1.0]])
    assert delaunay_adjacency(line).tolist() == [[False, False, True], [False, False, True], [True, True, False]]
    assert delaunay_adjacency(np.array([[0.0, 0.0]])).tolist() == [[False]]


def test_random_mode_draws_merges_that_no_pose_serves():
    from s3o_compile.scene.generator import generate_restaurant
    from s3o_compile.statespace import optimise

    scene = generate_restaurant(0)
    s3o = optimise(scene, mode="s3o", feasibility="geometric")
    rnd = optimise(scene, mode="random", feasibility="geometric", seed=0)
    assert rnd.candidates_total > s3o.candidates_total
    far = [l for p in rnd.partitions for l in p.locations if l.joint_max < 0.02 and len(l.objects) > 1]
    assert far, "S3O-Random should sometimes merge objects that one pose cannot serve"
    assert all(l.joint_max >= 0.02 for p in s3o.partitions for l in p.locations if len(l.objects) > 1)
