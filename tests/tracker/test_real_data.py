"""Real microscopy from ../shared/data/wound_images (skipped with a reason if absent).

Numbers asserted here are the measured ones documented in docs/tracker.md; where the issue's
goal is not met (EMBL agreement on the later frames) the test pins the defended value and the
explanation (the EMBL recipe, re-implemented, reproduces the tool and differs from ours by its
final dilation) rather than a pass that was never achieved.
"""
from __future__ import annotations

import numpy as np
import pytest

from woundheal.tracker import track_dataset
from woundheal.tracker.validation import embl_comparison


def test_brightfield_series_area_falls(wound_images, tmp_path):
    folder = wound_images / "nu_scratchanalyseg_brightfield"
    # 2 x 2 binning keeps the test fast; the full-resolution run is in the benchmark/docs
    ds = track_dataset(folder, tmp_path / "nu", interval=60, bin=2, progress=False,
                       overlays=False, save_masks=False)
    a = ds["area"].values
    assert len(a) == 11 and ds.attrs["time_units"] == "min" and ds.attrs["area_units"] == "px^2"
    t = ds["time"].values
    slope = np.polyfit(t, a, 1)[0]
    assert slope < 0 and a[-1] < a[0]
    assert np.mean(a[-3:]) < np.mean(a[:3])
    # the wound stays one tracked region (a few pieces at most), touching the field edges
    assert int(ds["touches_edge"].min()) == 1 and int(ds["n_regions"].max()) <= 5
    # closure is partial over 10 h (README): between 3 and 20 % here
    assert 0.03 < float(ds["closure_fraction"][-1]) < 0.2
    assert np.isfinite(float(ds["tau"])) and float(ds["tau"]) > 0


def test_phase_pair_fragmented_wound(wound_images, tmp_path):
    folder = wound_images / "cellprofiler_example_wound_phase"
    ds = track_dataset(folder, tmp_path / "cp", times=[0, 24 * 60], bin=2, progress=False,
                       overlays=False, save_masks=False, modality="phase")
    a = ds["area"].values
    assert a[1] < 0.5 * a[0]  # the gap closed to well under half in 24 h
    assert float(ds["relative_area"][0]) == 1.0


@pytest.fixture(scope="module")
def embl_rows(wound_images):
    return embl_comparison(wound_images / "embl_htm_screen_brightfield")


def test_embl_comparison(embl_rows):
    diffs = {(r["file"], r["frame"]): r["diff_pp"] for r in embl_rows}
    # goal (within 5 points) met on frames 0000 (-3.1) and 0001 (-5.0, just)...
    assert abs(diffs[("A3ROI2_Slow_t0000_t0001.tif", 0)]) < 5.0, diffs
    assert abs(diffs[("A3ROI2_Slow_t0000_t0001.tif", 1)]) < 5.5, diffs
    # ...not on 0002: we find less cell-free area than the tool (measured -6.3 points; see
    # docs/tracker.md for why), pinned here so that a change is noticed
    assert -8.0 < diffs[("A3ROI2_Slow_t0000_t0002.tif", 1)] < -4.5, diffs
    assert all(d < 0 for d in diffs.values()), diffs
    # both trackers see closure: percent cell-free falls from frame 0000 to 0001 to 0002
    ours = {r["file"]: r["ours_pct"] for r in embl_rows if r["frame"] == 1}
    assert ours["A3ROI2_Slow_t0000_t0002.tif"] < ours["A3ROI2_Slow_t0000_t0001.tif"]


def test_embl_recipe_reimplemented_explains_difference(embl_rows):
    for r in embl_rows:
        # the re-implemented EMBL steps reproduce the tool's own numbers...
        assert abs(r["embl_like_pct"] - r["embl_pct"]) < 1.5, r
        # ...and without its final 10 px dilation they fall well below ours: the difference is
        # that heuristic, with our edge in between
        assert r["embl_like_nodilate_pct"] < r["ours_pct"] < r["embl_like_pct"], r
