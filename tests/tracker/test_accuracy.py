"""Accuracy against exactly known wound areas (synthetic frames), fixed seeds.

Goal of issue 6: median |area error| < 5 % and every frame < 15 % of the true initial area at
a realistic noise level. "Realistic": per-pixel noise of 3 % of the substrate level - above
every real frame in ../shared/data (0.3-2.2 %, docs/tracker.md) - with cells whose texture is
weaker than in those frames, i.e. on the hard side of real data.
"""
from __future__ import annotations

import numpy as np
import pytest

from woundheal.tracker.validation import synthetic_accuracy, synthetic_case

REALISTIC_NOISE = 0.03


@pytest.fixture(scope="module")
def brightfield_ellipse():
    return synthetic_case("ellipse", "brightfield", noise=REALISTIC_NOISE, seed=0)


def test_goal_brightfield_realistic_noise(brightfield_ellipse):
    acc = synthetic_accuracy(brightfield_ellipse)
    assert acc.median_abs_pct < 5.0, acc.error_pct
    assert acc.max_abs_pct < 15.0, acc.error_pct
    # the measured area follows the truth down to a few % of A(0)
    assert acc.measured_area[-1] < 0.2 * acc.measured_area[0]


def test_goal_fluorescence_realistic_noise():
    s = synthetic_case("ellipse", "fluorescence", noise=REALISTIC_NOISE, seed=1, fov=200.0,
                       size=50.0, times=[0, 40, 80, 120])
    acc = synthetic_accuracy(s, modality="fluorescence")
    assert acc.median_abs_pct < 5.0 and acc.max_abs_pct < 15.0, acc.error_pct


def test_split_wound_is_followed_not_repicked():
    # two lobes joined by a waist that closes first: after the split both pieces are kept
    from woundheal.tracker.pipeline import track_frames

    s = synthetic_case("split", "brightfield", noise=REALISTIC_NOISE, seed=3, fov=200.0,
                       size=55.0, times=[0, 30, 60, 90])
    ds, res = track_frames(list(s.images), pixel_size=s.geometry.pixel_size, times=s.times)
    assert res[0].n_regions == 1
    assert max(r.n_regions for r in res[1:]) >= 2
    err = (ds["area"].values - s.true_area) / s.true_area[0] * 100
    assert np.max(np.abs(err)) < 15.0, err


def test_scratch_touching_field_edge():
    s = synthetic_case("scratch", "brightfield", noise=REALISTIC_NOISE, seed=2, fov=200.0,
                       size=45.0, times=[0, 30, 60])
    acc = synthetic_accuracy(s)
    from woundheal.tracker.pipeline import track_frames

    ds, _ = track_frames(list(s.images[:1]), pixel_size=s.geometry.pixel_size)
    assert int(ds["touches_edge"][0]) == 1
    assert acc.max_abs_pct < 15.0, acc.error_pct


def test_seed_point_picks_the_wound_not_the_largest_gap():
    from woundheal.tracker.pipeline import track_frames
    from woundheal.tracker.synthetic import ImageGeometry, render_series, wound_series

    def two_holes(x, y, t):  # a big gap (not the wound) and a smaller wound, both shrinking
        s = np.exp(-t / 120.0)
        return (np.hypot(x + 45, y) < 35 * s) | (np.hypot(x - 55, y) < 16 * s)

    rect = (-100, 100, -70, 70)
    frames = wound_series([0, 40], two_holes, rect=rect, seed=4)
    true_small = [f.wound_area for f in wound_series([0, 40], lambda x, y, t: two_holes(x, y, t)
                                                     & (x > 0), rect=rect, seed=4)]
    g = ImageGeometry.from_fov(-100, 100, -70, 70, 0.7)
    s = render_series(frames, g, seed=4, noise=REALISTIC_NOISE)
    ds_big, _ = track_frames(list(s.images), pixel_size=0.7)
    # the small one, by a point inside it (x, y in px: x = 55 um right of the centre)
    ds_small, _ = track_frames(list(s.images), pixel_size=0.7,
                               seed_point=((55 + 100) / 0.7, 70 / 0.7))
    true_big = s.true_area - np.array(true_small)
    # by default the largest gap; with the seed the small wound, followed into the next frame
    np.testing.assert_allclose(ds_big["area"].values, true_big, rtol=0.15)
    np.testing.assert_allclose(ds_small["area"].values, true_small, rtol=0.15)
