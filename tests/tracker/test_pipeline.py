"""track_dataset / CLI end to end on small synthetic frames: files, units, input forms."""
from __future__ import annotations

import io as _io
import json

import numpy as np
import pandas as pd
import pytest
import tifffile
import xarray as xr

from woundheal.cli import main
from woundheal.tracker import track_dataset
from woundheal.tracker.io import open_frames, write_frame_folder
from woundheal.tracker.progress import Progress


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory, small_series):
    base = tmp_path_factory.mktemp("pipe")
    d = write_frame_folder(small_series.images, base / "in", times=small_series.times)
    ds = track_dataset(d, base / "out", pixel_size=small_series.geometry.pixel_size, progress=False)
    return base / "out", ds, small_series


def test_output_files_and_units(run_folder):
    out, ds, s = run_folder
    n = len(s.images)
    names = {p.name for p in out.iterdir()}
    assert {"area.csv", "wound.nc", "fit.json", "area_vs_time.png", "overlays",
            "overlay_montage.png", "masks.tif"} <= names
    assert len(list((out / "overlays").glob("frame_*.png"))) == n
    assert not [p for p in out.rglob("*") if ".tmp" in p.name]
    nc = xr.open_dataset(out / "wound.nc")
    for v in list(nc.data_vars) + ["frame"]:
        assert "units" in nc[v].attrs, v
    assert nc["area"].attrs["units"] == "um^2" and nc["time"].attrs["units"] == "min"
    assert nc["tau"].attrs["units"] == "min"
    np.testing.assert_allclose(nc["area"].values, ds["area"].values)
    np.testing.assert_allclose(nc["area"].values, nc["area_px"].values * s.geometry.pixel_size**2)
    nc.close()
    df = pd.read_csv(out / "area.csv")
    assert list(df.columns[:5]) == ["frame", "file", "time_min", "area_um2", "area_px2"]
    np.testing.assert_allclose(df["time_min"], s.times)  # from times.csv in the folder
    assert df["closure_fraction"].iloc[0] == 0 and df["closure_fraction"].iloc[-1] > 0.5
    fit = json.loads((out / "fit.json").read_text())
    assert fit["tau_units"] == "min" and fit["tau"] > 0 and fit["tau_se"] > 0
    assert fit["fit_n_frames"] == n
    with tifffile.TiffFile(out / "masks.tif") as t:
        assert len(t.pages) == n
        assert set(np.unique(t.pages[0].asarray())) <= {0, 1, 2, 3}


def test_uncalibrated_output_says_so(tmp_path, small_series):
    d = write_frame_folder(small_series.images[:3], tmp_path / "in")
    ds = track_dataset(d, tmp_path / "out", progress=False, overlays=False, save_masks=False)
    assert ds.attrs["area_units"] == "px^2" and ds.attrs["time_units"] == "frame"
    assert "no pixel size" in ds.attrs["calibration_note"]
    assert "no interval" in ds.attrs["calibration_note"]
    df = pd.read_csv(tmp_path / "out" / "area.csv")
    assert "time_frame" in df.columns and "area_px2" in df.columns
    np.testing.assert_array_equal(df["time_frame"], [0, 1, 2])
    assert not (tmp_path / "out" / "overlays").exists()


def test_interval_and_calibration(tmp_path, small_series):
    d = write_frame_folder(small_series.images[:3], tmp_path / "in")
    ds = track_dataset(d, tmp_path / "out", pixel_size=0.5, interval=15, progress=False,
                       overlays=False)
    np.testing.assert_array_equal(ds["time"].values, [0, 15, 30])
    np.testing.assert_allclose(ds["area"].values, ds["area_px"].values * 0.25)


def test_input_forms_agree(tmp_path, small_series):
    imgs = small_series.images[:2]
    ref = track_dataset(write_frame_folder(imgs, tmp_path / "f"), tmp_path / "o1",
                        progress=False, overlays=False)["area_px"].values
    # plain multi-page TIFF
    tifffile.imwrite(tmp_path / "stack.tif", np.stack(imgs), photometric="minisblack")
    a2 = track_dataset(tmp_path / "stack.tif", tmp_path / "o2", progress=False,
                       overlays=False)["area_px"].values
    # ImageJ hyperstack with time as Z (as the EMBL screen stores it) and with T + 2 channels
    tifffile.imwrite(tmp_path / "ij_z.tif", np.stack(imgs), imagej=True, metadata={"axes": "ZYX"})
    a3 = track_dataset(tmp_path / "ij_z.tif", tmp_path / "o3", progress=False,
                       overlays=False)["area_px"].values
    two = np.stack([np.stack(imgs), np.stack(imgs)[:, ::-1]], axis=1)  # T C Y X
    tifffile.imwrite(tmp_path / "ij_tc.tif", two, imagej=True, metadata={"axes": "TCYX"})
    src = open_frames(tmp_path / "ij_tc.tif")
    assert len(src) == 2 and src.meta["time_axis"] == "T"
    a4 = track_dataset(tmp_path / "ij_tc.tif", tmp_path / "o4", channel=0, progress=False,
                       overlays=False)["area_px"].values
    # 8-bit RGB PNGs
    rgb = [np.repeat((im / 256).astype(np.uint8)[..., None], 3, axis=2) for im in imgs]
    a5 = track_dataset(write_frame_folder(rgb, tmp_path / "png", ext=".png"), tmp_path / "o5",
                       progress=False, overlays=False)["area_px"].values
    for a in (a2, a3, a4):
        np.testing.assert_array_equal(a, ref)
    np.testing.assert_allclose(a5, ref, rtol=0.03)  # 8-bit quantisation changes pixels a little


def test_binning_keeps_input_units(tmp_path, small_series):
    d = write_frame_folder(small_series.images[:2], tmp_path / "in")
    a1 = track_dataset(d, tmp_path / "o1", progress=False, overlays=False)["area_px"].values
    a2 = track_dataset(d, tmp_path / "o2", bin=2, progress=False, overlays=False)["area_px"].values
    # a units check: a missing b^2 factor would be off by 300 %; the rest is the coarser grid
    np.testing.assert_allclose(a2, a1, rtol=0.12)


def test_unknown_option_rejected(tmp_path, small_series):
    d = write_frame_folder(small_series.images[:2], tmp_path / "in")
    with pytest.raises(TypeError, match="unknown tracker option"):
        track_dataset(d, tmp_path / "out", progress=False, windw=3)


def test_cli_end_to_end(tmp_path, small_series, capsys):
    d = write_frame_folder(small_series.images, tmp_path / "in")
    rc = main(["track", str(d), "--out", str(tmp_path / "out"), "--pixel-size", "0.7",
               "--interval", "30", "--no-overlays"])
    assert rc == 0
    cap = capsys.readouterr()
    assert "tau =" in cap.out and "um^2" in cap.out
    assert "frames" in cap.err  # the periodic progress line (stderr is not a TTY here)
    assert (tmp_path / "out" / "wound.nc").exists()


def test_progress_modes():
    s = _io.StringIO()
    p = Progress(3, "x", stream=s, every=0.0)
    for _ in range(3):
        p.update()
    p.close()
    assert s.getvalue().count("\n") == 3 and "3/3" in s.getvalue()
    s2 = _io.StringIO()
    q = Progress(3, "x", enabled=False, stream=s2)
    q.update()
    assert s2.getvalue() == ""
