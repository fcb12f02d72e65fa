"""The renderer's geometry: exact areas, conventions, and the simulator trajectory layout."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from woundheal.tracker.polygons import clip_to_rect, clipped_area, signed_area
from woundheal.tracker.synthetic import (ImageGeometry, make_trajectory_dataset, render_frame,
                                         render_trajectory_frames, trajectory_polygons,
                                         wound_series)


def test_signed_area_orientation():
    sq = np.array([[0, 0], [2, 0], [2, 1], [0, 1]], float)
    assert signed_area(sq) == pytest.approx(2.0)
    assert signed_area(sq[::-1]) == pytest.approx(-2.0)


@settings(max_examples=25, deadline=None, database=None)
@given(st.integers(0, 10_000))
def test_clipping_matches_rasterisation(seed):
    # a random star polygon (non-convex), clipped to a window: exact area vs. a fine raster
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 12))
    th = np.sort(rng.uniform(0, 2 * np.pi, n))
    if np.max(np.diff(np.r_[th, th[0] + 2 * np.pi])) >= np.pi:  # keep it star-shaped, so simple
        th = np.linspace(0, 2 * np.pi, n, endpoint=False) + rng.uniform(0, 0.3, n)
    r = rng.uniform(0.5, 3.0, n)
    poly = np.column_stack([r * np.cos(th), r * np.sin(th)]) + rng.uniform(-1, 1, 2)
    rect = (-1.0, 1.5, -2.0, 0.7)
    exact = abs(signed_area(clip_to_rect(poly, *rect)))
    from skimage.draw import polygon

    h = 0.01
    g = ImageGeometry.from_fov(*rect, pixel_size=h)
    rr, cc = polygon(*g.to_pixel(poly), g.shape)
    assert exact == pytest.approx(len(rr) * h * h, abs=0.04 + 0.01 * exact)


def test_voronoi_wound_area_is_exact_and_shrinks():
    frames = wound_series([0, 40, 80], "ellipse", rect=(-60, 60, -60, 60), size=40, seed=2)
    areas = [f.wound_area for f in frames]
    assert areas[0] > areas[1] > areas[2] > 0
    for f in frames:  # the traced loops bound exactly the removed cells
        assert abs(sum(signed_area(w) for w in f.wounds)) == pytest.approx(f.wound_area, rel=1e-9)


def test_render_truth_and_conventions():
    frames = wound_series([0], "ellipse", rect=(-50, 50, -50, 50), size=30, seed=1)
    g = ImageGeometry.from_fov(-50, 50, -50, 50, pixel_size=0.5)
    r = render_frame(frames[0].cells, frames[0].wounds, g, noise=0.0)
    assert r.image.shape == (200, 200) and r.image.dtype == np.uint16
    assert r.true_area == pytest.approx(frames[0].wound_area)  # wound fully inside the field
    # the rasterised truth mask agrees with the polygon area to within the boundary pixels
    assert r.truth_mask.sum() * 0.25 == pytest.approx(r.true_area, rel=0.02)
    # row 0 is the top of the field: a wound shifted up appears in the upper half
    up = [w + [0, 25] for w in frames[0].wounds]
    cells_up = [c + [0, 25] for c in frames[0].cells]
    r2 = render_frame(cells_up, up, g, noise=0.0)
    rows = np.nonzero(r2.truth_mask)[0]
    assert rows.mean() < 100


def test_render_is_reproducible_and_noise_seeded():
    frames = wound_series([0], "ellipse", rect=(-30, 30, -30, 30), size=15, seed=1)
    g = ImageGeometry.from_fov(-30, 30, -30, 30, pixel_size=0.5)
    kw = dict(noise=0.05, scene_seed=3)
    a = render_frame(frames[0].cells, frames[0].wounds, g, noise_seed=1, **kw).image
    b = render_frame(frames[0].cells, frames[0].wounds, g, noise_seed=1, **kw).image
    c = render_frame(frames[0].cells, frames[0].wounds, g, noise_seed=2, **kw).image
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_render_trajectory_frames_reads_documented_layout():
    frames = wound_series([0, 30, 60], "split", rect=(-60, 60, -60, 60), size=40, seed=1)
    ds = make_trajectory_dataset(frames)
    # the layout of docs/trajectory-format.md: loops clockwise, wound_area = -sum(signed areas)
    cells, ids, loops = trajectory_polygons(ds, 0)
    assert all(signed_area(w) < 0 for w in loops)
    assert -sum(signed_area(w) for w in loops) == pytest.approx(float(ds["wound_area"][0]))
    out = render_trajectory_frames(ds, pixel_size=0.5, noise=0.02, seed=4)
    assert out.images.shape[0] == 3
    assert np.all(np.diff(out.true_area) < 0)
    x0, x1, y0, y1 = out.geometry.rect
    inside = all(w[:, 0].min() >= x0 and w[:, 0].max() <= x1 and w[:, 1].min() >= y0
                 and w[:, 1].max() <= y1 for f in frames for w in f.wounds)
    if inside:
        assert out.true_area == pytest.approx(out.reported_area, rel=1e-9)
    sub = render_trajectory_frames(ds, frames=[2], pixel_size=1.0)
    assert sub.images.shape[0] == 1 and sub.times[0] == 60
    with pytest.raises(IndexError):
        render_trajectory_frames(ds, frames=[5])


def test_clipped_area_when_wound_leaves_field():
    sq = np.array([[-1, -1], [-1, 1], [1, 1], [1, -1]], float)  # clockwise, like the simulator
    assert clipped_area([sq], (0, 5, -5, 5)) == pytest.approx(2.0)
