"""Pure numerics: the exponential fit, morphology helpers, smoothing, texture scale, ROI parsing."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi

from woundheal.tracker import segment as seg
from woundheal.tracker.fit import fit_exponential, fit_window


@settings(max_examples=30, deadline=None, database=None)
@given(st.floats(50, 5e5), st.floats(5, 500), st.integers(0, 1000))
def test_fit_recovers_tau_and_A0(A0, tau, seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 3 * tau, 12)
    a = A0 * np.exp(-t / tau) * np.exp(0.01 * rng.standard_normal(t.size))
    f = fit_exponential(t, a)
    ll = f["loglinear"]
    assert ll.n_points == int(fit_window(a).sum()) >= 3
    assert ll.tau == pytest.approx(tau, rel=0.05) and ll.A0 == pytest.approx(A0, rel=0.05)
    assert 0 < ll.tau_se < 0.05 * tau and 0 < ll.A0_se < 0.05 * A0
    assert f["nls"].tau == pytest.approx(tau, rel=0.05)


def test_fit_window_is_the_spec_one():
    a = np.array([100.0, 120, 80, 40, 10, 5, 4, 0])
    # A in [0.05, 1] A(0): the 120 (> A(0)) and the 4 and 0 (< 5 % of A(0)) are left out
    np.testing.assert_array_equal(fit_window(a), [1, 0, 1, 1, 1, 1, 0, 0])


def test_fit_degenerate_cases():
    assert math.isnan(fit_exponential([0], [10])["loglinear"].tau)
    two = fit_exponential([0, 10], [100, 50])["loglinear"]
    assert two.tau == pytest.approx(10 / math.log(2)) and math.isnan(two.tau_se)
    flat = fit_exponential([0, 1, 2], [100, 100, 100])["loglinear"]
    assert math.isinf(flat.tau) and "does not fall" in flat.note


@settings(max_examples=40, deadline=None, database=None)
@given(st.integers(0, 10_000), st.floats(0.5, 7.0))
def test_disk_morphology_is_exact(seed, r):
    rng = np.random.default_rng(seed)
    m = ndi.gaussian_filter(rng.random((48, 57)), 3) > 0.5
    m[:, :4] |= rng.random() < 0.3  # sometimes touch the border
    assert (seg.dilate(m, r, exact=True) == (ndi.distance_transform_edt(~m) <= r)).all() or not m.any()
    # the image border is not background: erosion equals the transform on the frame itself
    assert (seg.erode(m, r, exact=True) == (ndi.distance_transform_edt(m) > r)).all()


def test_box_morphology_and_holes():
    m = np.zeros((30, 30), bool)
    m[10:20, 10:20] = True
    assert seg.dilate(m, 2).sum() == 14 * 14 and seg.erode(m, 2).sum() == 6 * 6
    edge = np.zeros((30, 30), bool)
    edge[:, :10] = True  # touching the border: not eroded from the border side
    assert seg.erode(edge, 3)[:, :7].all()
    ring = np.ones((30, 30), bool)
    ring[12:15, 12:15] = False  # a 9 px hole
    ring[0:3, 0:3] = False  # open to the border: not a hole
    out = seg.fill_small_holes(ring, 9)
    assert out[12:15, 12:15].all() and not out[0:3, 0:3].any()
    assert not seg.fill_small_holes(ring, 8)[12:15, 12:15].any()
    assert seg.remove_small(m, 101).sum() == 0 and seg.remove_small(m, 100).sum() == 100


def test_smooth_matches_gaussian():
    rng = np.random.default_rng(0)
    a = ndi.gaussian_filter(rng.random((300, 257)).astype(np.float32), 2) + np.linspace(0, 1, 257)
    for s in (2.0, 9.0, 30.0):
        ref = ndi.gaussian_filter(a, s, mode="reflect")
        assert np.abs(seg.smooth(a, s) - ref).mean() < 0.002 * np.ptp(ref)


def test_texture_scale_follows_the_grain():
    rng = np.random.default_rng(1)
    for grain in (1.5, 3.0):
        img = 100 + 10 * ndi.gaussian_filter(rng.standard_normal((256, 256)), grain)
        est = seg.estimate_texture_sigma(img)
        assert 0.6 * grain < est < 2.0 * grain, (grain, est)


def test_padding_is_ignored_but_not_a_saturated_wound():
    rng = np.random.default_rng(2)
    img = 1000 + 50 * rng.standard_normal((100, 100))
    img[:, :15] = 0  # black registration border
    img[40:60, 40:100] = 65535  # saturated region touching the border: must stay valid
    v = seg.valid_mask(img, 3.0, dark_fraction=0.0)
    assert not v[:, :15].any() and v[40:60, 50:100].all() and v[:, 20:].mean() > 0.99


def test_imagej_roi_roundtrip(tmp_path):
    # an ImageJ polygon ROI written by hand in the documented binary layout
    import struct

    import tifffile

    from woundheal.tracker.io import read_imagej_rois

    xs, ys = np.array([10, 40, 40, 10]), np.array([5, 5, 30, 30])
    left, top = int(xs.min()), int(ys.min())
    hdr = bytearray(64)
    hdr[0:4] = b"Iout"
    struct.pack_into(">h", hdr, 4, 227)
    hdr[6] = 0  # polygon
    struct.pack_into(">5h", hdr, 8, top, left, int(ys.max()), int(xs.max()), len(xs))
    body = struct.pack(f">{len(xs)}h", *(xs - left)) + struct.pack(f">{len(ys)}h", *(ys - top))
    tifffile.imwrite(tmp_path / "r.tif", np.zeros((2, 40, 50), np.uint16), imagej=True,
                     metadata={"axes": "ZYX", "ROI": bytes(hdr) + body})
    (kind, xy), = read_imagej_rois(tmp_path / "r.tif")
    assert kind == "polygon"
    np.testing.assert_array_equal(xy, np.column_stack([xs, ys]))
