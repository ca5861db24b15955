"""Perception data: crop geometry, augmentations, DART labels, files, metrics."""

from __future__ import annotations

import numpy as np
import pytest

from s3o_compile.errors import InputError
from s3o_compile.feasibility import get_feasibility
from s3o_compile.learning import dataset as ds
from s3o_compile.learning.evaluate import FixedHeatmaps, agreement, auc, compare, eval_masks, mae
from s3o_compile.scene.generator import generate_restaurant
from s3o_compile.statespace.top1 import top1_groups
from s3o_compile.world.maps import GridFrame
from s3o_compile.world.overhead import OBJECT
from s3o_exec.perception_data import build_dataset, sample_bases, scene_samples

P, SIZE = 64, 4.0


@pytest.fixture(scope="module")
def scene():
    return generate_restaurant(7)


@pytest.fixture(scope="module")
def samples(scene):
    return scene_samples(scene, 7, trials_per_object=3000, seed=1)


def test_world_to_crop_inverts_the_pixel_centres() -> None:
    off = ds.crop_offsets(P, SIZE)
    centre = (2.3, 5.1)
    rows, cols = np.mgrid[0:P, 0:P]
    xy = np.stack([centre[0] + off[cols], centre[1] - off[rows]], axis=-1)
    r, c = ds.world_to_crop(centre, xy, P, SIZE)
    assert (r == rows).all() and (c == cols).all()
    assert np.isclose(off[P // 2] - off[P // 2 - 1], SIZE / P) and np.isclose(off[P // 2], SIZE / P / 2)


def test_crops_are_centred_on_the_objects(scene) -> None:
    crops = ds.crop_images(scene, P, SIZE)
    assert crops.shape == (len(scene.objects), P, P, 3) and crops.dtype == np.uint8
    centre = crops[:, P // 2 - 1 : P // 2 + 1, P // 2 - 1 : P // 2 + 1]
    # the object's small white disc shows in the four centre pixels: some channel-minimum
    # there is far above the wood and chair colours (min channel <= 112)
    assert (centre.min(axis=-1).max(axis=(1, 2)) >= 170).all()
    assert OBJECT == (255, 255, 255)


def test_inputs_have_rgb_marker_and_distance_channels(scene) -> None:
    x = ds.model_inputs(ds.crop_images(scene, P, SIZE), SIZE)
    assert x.shape == (len(scene.objects), ds.CHANNELS, P, P) and x.dtype == np.float32
    assert -0.5 <= x[:, :3].min() and x[:, :3].max() <= 0.5
    marker, dist = x[0, 3], x[0, 4]
    assert marker[P // 2, P // 2] == 1 and marker[0, 0] == 0 and marker.sum() == np.sum(dist * SIZE <= ds.MARKER_RADIUS)
    assert np.isclose(dist[0, 0] * SIZE, np.hypot(*ds.crop_offsets(P, SIZE)[[0, 0]]))


def test_a_quarter_turn_moves_east_to_north() -> None:
    labels = np.zeros((P, P), np.uint8)
    centre = (0.0, 0.0)
    r, c = ds.world_to_crop(centre, np.array([0.7, 0.03]), P, SIZE)  # 0.7 m east of the object
    labels[r, c] = 1
    (turned,) = ds.augment([labels], 1, False)
    r2, c2 = np.argwhere(turned)[0]
    x, y = ds.crop_offsets(P, SIZE)[c2], -ds.crop_offsets(P, SIZE)[r2]
    assert abs(x) < SIZE / P and np.isclose(y, 0.7, atol=SIZE / P)  # now north
    (mirrored,) = ds.augment([labels], 0, True)
    r3, c3 = np.argwhere(mirrored)[0]
    assert r3 == r and np.isclose(ds.crop_offsets(P, SIZE)[c3], -0.7, atol=SIZE / P)  # now west
    stack = np.arange(2 * 9, dtype=float).reshape(2, 3, 3)
    for k in range(4):
        for flip in (False, True):
            a, b = ds.augment([stack, stack[0]], k, flip)
            assert (a[0] == b).all()  # every array moves the same way


def test_sampled_bases_cover_the_near_disc_and_the_crop() -> None:
    rng = np.random.default_rng(0)
    b = sample_bases(rng, (1.0, 2.0), 10_000, SIZE, 1.5)
    d = np.hypot(b[:, 0] - 1.0, b[:, 1] - 2.0)
    assert np.isclose(np.mean(d <= 1.5), 0.8 + 0.2 * np.pi * 1.5**2 / 16, atol=0.02)
    assert (np.abs(b - (1.0, 2.0)) <= SIZE / 2).all()


def test_dart_labels_agree_with_the_geometric_model(scene, samples) -> None:
    """Where the geometric Fea^m (an independent computation of the same rules) is ~1, DART
    succeeds; where it is 0, DART fails; in between the rates line up."""
    frame = GridFrame.for_scene(scene)
    geo = get_feasibility("geometric").heatmaps(scene, frame)
    off = ds.crop_offsets(P, SIZE)
    n, s = samples.trials.astype(float), samples.successes.astype(float)
    assert (s <= n).all() and 2000 < n.sum() / len(scene.objects) <= 3000
    pairs = []
    for i, obj in enumerate(scene.objects):
        rows, cols = np.mgrid[0:P, 0:P]
        xy = np.stack([obj.position[0] + off[cols], obj.position[1] - off[rows]], axis=-1)
        g = frame.sample(geo[i], xy, outside=0.0)
        pairs.append((g.ravel(), n[i].ravel(), s[i].ravel()))
    g, n, s = (np.concatenate(a) for a in zip(*pairs))
    assert s[g < 1e-3].sum() <= 0.01 * n[g < 1e-3].sum()
    assert s[g > 0.95].sum() >= 0.9 * n[g > 0.95].sum()
    mid = (g > 0.3) & (g < 0.7)
    assert abs(s[mid].sum() / n[mid].sum() - g[mid] @ n[mid] / n[mid].sum()) < 0.1


def test_samples_are_seeded(scene, samples) -> None:
    again = scene_samples(scene, 7, trials_per_object=3000, seed=1)
    other = scene_samples(scene, 7, trials_per_object=3000, seed=2)
    assert (again.trials == samples.trials).all() and (again.successes == samples.successes).all()
    assert (other.trials != samples.trials).any()


def test_dataset_files_round_trip(tmp_path) -> None:
    data = build_dataset([3, 4], 100, seed=0)
    assert len(data) == len(generate_restaurant(3).objects) + len(generate_restaurant(4).objects)
    assert data.card["trials_per_object"] == 100 and data.card["scenes"]["count"] == 2
    ds.save_dataset(tmp_path / "d", data)
    back = ds.load_dataset(tmp_path / "d")
    for name in ds.ARRAYS:
        assert (getattr(back, name) == getattr(data, name)).all()
    assert back.card == data.card
    with pytest.raises(InputError, match="already exists"):
        ds.save_dataset(tmp_path / "d", data)
    with pytest.raises(InputError, match="not a perception dataset"):
        ds.load_dataset(tmp_path / "nothing")


def test_auc_matches_pairwise_counting() -> None:
    rng = np.random.default_rng(3)
    s = rng.random(400).round(1)
    lab = rng.random(400) < s
    pos, neg = s[lab], s[~lab]
    ref = ((pos[:, None] > neg).sum() + 0.5 * (pos[:, None] == neg).sum()) / (len(pos) * len(neg))
    assert np.isclose(auc(s, lab), ref)
    w = rng.integers(0, 4, 400)
    assert np.isclose(auc(s, lab, w), auc(np.repeat(s, w), np.repeat(lab, w)))
    assert auc([0.1, 0.9], [False, True]) == 1.0 and auc([0.9, 0.1], [False, True]) == 0.0
    assert np.isnan(auc([0.2, 0.3], [True, True]))
    assert np.isclose(mae([0.0, 0.5], [0.2, 0.1]), 0.3)


def test_compare_and_partition_agreement(scene) -> None:
    frame = GridFrame.for_scene(scene, 0.1)
    geo = get_feasibility("geometric").heatmaps(scene, frame)
    masks = eval_masks(scene, frame)
    same = compare([geo], [geo], [masks])
    assert same["auc"] == 1.0 and same["mae"] == 0.0 and same["pixels"] == masks.sum()
    top = top1_groups(scene, geo, 0.1)
    assert sorted(o for g in top for o in g) == sorted(scene.goal)
    assert top1_groups(scene, FixedHeatmaps(geo).heat, 0.1) == top
    assert top1_groups(scene, np.zeros_like(geo), 0.1) is None
    assert agreement([top, None], [top, top]) == 0.5


def test_crop_probabilities_land_on_the_right_map_pixels() -> None:
    """`paste_crop` puts crop pixel (i, j) at world point (cx + off[j], cy - off[i])."""
    from s3o_compile.feasibility.learned import paste_crop

    frame = GridFrame(0.0, 0.0, 0.05, 200, 200)
    centre = (4.03, 5.51)
    rows, cols = np.mgrid[0:P, 0:P]
    crop = (rows * P + cols).astype(np.float32) / (P * P)  # a unique value per pixel
    out = np.zeros(frame.shape, np.float32)
    paste_crop(out, frame, crop, centre, SIZE)
    off = ds.crop_offsets(P, SIZE)
    for i, j in [(10, 20), (32, 32), (50, 5), (0, 63)]:
        xy = np.array([centre[0] + off[j], centre[1] - off[i]])
        r, c = frame.to_pixel(xy)
        x, y = frame.to_world(r, c)  # the map pixel centre, within half a map pixel of xy
        fi, fj = (centre[1] - y) / (SIZE / P) + P / 2 - 0.5, (x - centre[0]) / (SIZE / P) + P / 2 - 0.5
        expected = (np.clip(fi, 0, P - 1) * P + np.clip(fj, 0, P - 1)) / (P * P)
        assert abs(out[r, c] - expected) < 0.6 / P, (i, j)
    far = frame.to_pixel(np.array([centre[0] + 2.2, centre[1]]))
    assert out[far] == 0.0
