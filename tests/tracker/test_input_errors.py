"""Bad input: a clear error naming the file, and no partial output left behind."""
from __future__ import annotations

import numpy as np
import pytest
import tifffile

from woundheal.cli import main
from woundheal.tracker import TrackerInputError, track_dataset
from woundheal.tracker.io import write_frame_folder


def _frames(small_series, k=3):
    return list(small_series.images[:k])


def _check_fails(inp, tmp_path, match, no_leftovers, **kw):
    out = tmp_path / "out"
    with pytest.raises(TrackerInputError, match=match):
        track_dataset(inp, out, progress=False, **kw)
    assert no_leftovers(tmp_path, "out"), sorted(p.name for p in tmp_path.iterdir())


def test_unreadable_file_named(tmp_path, small_series, no_leftovers):
    d = write_frame_folder(_frames(small_series), tmp_path / "in")
    (d / "frame_0001.tif").write_bytes(b"this is not a TIFF")
    _check_fails(d, tmp_path, r"frame_0001\.tif.*cannot read", no_leftovers)


def test_frames_of_different_sizes_named(tmp_path, small_series, no_leftovers):
    fr = _frames(small_series)
    fr[2] = fr[2][:-10, :]
    d = write_frame_folder(fr, tmp_path / "in")
    _check_fails(d, tmp_path, r"frame_0002\.tif.*different sizes", no_leftovers)


def test_empty_folder_named(tmp_path, no_leftovers):
    d = tmp_path / "empty"
    d.mkdir()
    (d / "notes.txt").write_text("no images here")
    _check_fails(d, tmp_path, r"empty.*no images", no_leftovers)


def test_all_black_frame_named(tmp_path, small_series, no_leftovers):
    fr = _frames(small_series)
    fr[1] = np.zeros_like(fr[1])
    d = write_frame_folder(fr, tmp_path / "in")
    _check_fails(d, tmp_path, r"frame_0001\.tif.*all-black", no_leftovers)


def test_missing_input_named(tmp_path, no_leftovers):
    _check_fails(tmp_path / "nope.tif", tmp_path, r"nope\.tif.*no such file", no_leftovers)


def test_tiff_pages_of_different_sizes_named(tmp_path, small_series, no_leftovers):
    p = tmp_path / "stack.tif"
    with tifffile.TiffWriter(p) as w:
        w.write(small_series.images[0])
        w.write(small_series.images[1][:-8])
    _check_fails(p, tmp_path, r"stack\.tif.*different sizes", no_leftovers)


def test_bad_times_csv_named(tmp_path, small_series, no_leftovers):
    d = write_frame_folder(_frames(small_series), tmp_path / "in")
    (tmp_path / "t.csv").write_text("time_min\n0\n10\n")
    _check_fails(d, tmp_path, r"t\.csv.*2 times for 3 frames", no_leftovers, times=tmp_path / "t.csv")
    (tmp_path / "t2.csv").write_text("time_min\n0\n10\n5\n")
    _check_fails(d, tmp_path, r"t2\.csv.*increase", no_leftovers, times=tmp_path / "t2.csv")


def test_existing_output_not_clobbered(tmp_path, small_series, no_leftovers):
    d = write_frame_folder(_frames(small_series, 2), tmp_path / "in")
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("precious")
    with pytest.raises(TrackerInputError, match="not empty"):
        track_dataset(d, out, progress=False)
    assert (out / "keep.txt").read_text() == "precious"
    track_dataset(d, out, progress=False, overwrite=True, overlays=False)
    assert (out / "area.csv").exists() and not (out / "keep.txt").exists()
    assert no_leftovers(tmp_path, "out") is False  # the final folder exists...
    assert not any(p.name.startswith(".out.") for p in tmp_path.iterdir())  # ...and no temp


def test_cli_reports_error_and_exit_code(tmp_path, small_series, capsys, no_leftovers):
    fr = _frames(small_series)
    fr[0] = np.full_like(fr[0], 7)
    d = write_frame_folder(fr, tmp_path / "in")
    rc = main(["track", str(d), "--out", str(tmp_path / "out"), "--quiet"])
    assert rc == 2
    err = capsys.readouterr().err
    assert "frame_0000.tif" in err and "blank" in err
    assert no_leftovers(tmp_path, "out")
