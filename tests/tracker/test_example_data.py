"""The example time-lapse shipped with the package (issue 18): it exists with its provenance and
licence, is package data and the pipeline's default, tracks to the full-resolution curve, and
is what its script makes from the shared copy."""
from __future__ import annotations

import fnmatch
import hashlib
import re
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from woundheal.tracker import datasets as tds
from woundheal.tracker import example

ROOT = Path(__file__).resolve().parents[2]

#: full-resolution areas (px^2) of the shared series at 0, 1, ..., 10 h (bin 1, brightfield,
#: 2026-12-18; docs/tracker.md, "Real series"), tau 8.9e3 min
FULL_RES_AREA = np.array([8.012e5, 7.702e5, 7.685e5, 7.860e5, 7.800e5, 7.727e5, 7.680e5,
                          7.763e5, 7.431e5, 7.413e5, 7.330e5])
FULL_RES_TAU = 8924.0


def _frames(folder: Path) -> list[Path]:
    return sorted(folder.glob("frame_*h.jpeg"))


def test_example_is_shipped_with_provenance_and_licence():
    folder = example.example_dataset()
    assert folder == ROOT / tds.DEFAULT_DATA / example.EXAMPLE_DATASET and folder.is_dir()
    assert [p.name for p in example.example_data().iterdir() if p.is_dir()] == [example.EXAMPLE_DATASET]
    frames = _frames(folder)
    assert [p.name for p in frames] == [f"frame_{h:02d}h.jpeg" for h in range(11)]
    from PIL import Image

    for p in frames:
        with Image.open(p) as im:
            assert im.mode == "L" and im.size == (765, 765), p.name
    total = sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())
    assert total < 3e6, total  # "a few MB at most"
    times = (folder / "times.csv").read_text().split()
    assert times[0] == "file,time_min" and times[1:] == [f"frame_{h:02d}h.jpeg,{60 * h}" for h in range(11)]
    readme = (folder / "README.md").read_text()
    for needle in ("https://github.com/everypidigit/ScratchAnalySEG",
                   "b488486c049a7360baefa7a855ea52bbaf7da101", "MIT", "Daniyar Kakimbekov",
                   "python -m woundheal.tracker.example", "2 x 2", "quality 90"):
        assert needle in readme, needle
    # every shipped file's checksum is the one the README records
    for p in frames + [folder / "times.csv"]:
        digest = hashlib.sha256(p.read_bytes()).hexdigest()
        assert re.search(rf"\| {re.escape(p.name)} \|.*\| {digest} \|", readme), p.name
    lic = (folder / "LICENSE").read_text()
    assert lic.startswith("MIT License") and "Copyright (c) 2024 Daniyar Kakimbekov" in lic
    assert "The above copyright notice and this permission notice shall be included" in lic


def test_example_is_package_data():
    """pyproject's package-data globs take every file of the example into a wheel."""
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover
        tomllib = pytest.importorskip("tomli")
    with open(ROOT / "pyproject.toml", "rb") as fh:
        globs = tomllib.load(fh)["tool"]["setuptools"]["package-data"]["woundheal"]
    pkg = ROOT / "src" / "woundheal"
    files = [p.relative_to(pkg).as_posix() for p in example.example_data().rglob("*") if p.is_file()]
    assert len(files) == 14  # 11 frames, times.csv, README.md, LICENSE
    for f in files:
        assert any(fnmatch.fnmatch(f, g) for g in globs), f


def test_repository_config_tracks_the_example_by_default():
    with open(ROOT / "config" / "config.yaml") as fh:
        cfg = yaml.safe_load(fh)["tracker"]
    assert cfg["data"] == tds.DEFAULT_DATA and cfg["enabled"] is True
    info = []
    found, msgs = tds.discover(cfg, ROOT, info=info)
    assert list(found) == [example.EXAMPLE_DATASET] and msgs == []
    d = found[example.EXAMPLE_DATASET]
    assert d.options["interval"] == example.EXAMPLE_INTERVAL and d.options["modality"] == "brightfield"
    assert len(d.files) == 11
    # the shared set's options stay in the config, unused here (said at info level)
    assert set(info[1].split(": ")[-1].split(", ")) == {
        "nu_scratchanalyseg_brightfield", "cellprofiler_example_wound_phase", "embl_htm_screen_brightfield"}


def test_example_tracks_to_the_full_resolution_curve(tmp_path):
    """The shipped copy (times from its times.csv) gives a falling curve within ~1 % of the
    full-resolution one, frame by frame (areas x 4: the copy has 2 x 2 fewer pixels)."""
    from woundheal.tracker import track_dataset

    ds = track_dataset(example.example_dataset(), tmp_path / "out", modality="brightfield",
                       overlays=False, save_masks=False, progress=False)
    assert ds.attrs["time_units"] == "min" and ds.sizes["frame"] == 11
    t = ds["time"].values
    a = ds["area"].values * example.EXAMPLE_FACTOR ** 2
    assert np.allclose(t, 60.0 * np.arange(11))
    assert np.polyfit(t, a, 1)[0] < 0 and a[-1] < a[0]
    assert 0.05 < 1 - a[-1] / a[0] < 0.12  # 8 % in 10 h (full resolution: 8.5 %)
    assert np.all(np.abs(a / FULL_RES_AREA - 1) < 0.02), a / FULL_RES_AREA - 1
    assert np.all(np.abs(a / a[0] - FULL_RES_AREA / FULL_RES_AREA[0]) < 0.015)
    tau, se = float(ds["tau"]), float(ds["tau_se"])
    assert np.isfinite(tau) and tau > 0 and abs(tau - FULL_RES_TAU) < 2 * se


def test_make_example_rebuilds_the_shipped_copy(wound_images, tmp_path):
    """The script on the shared copy writes the same pixels (the same bytes with the same
    Pillow/libjpeg) and the same times.csv."""
    from PIL import Image

    made = example.make_example(wound_images / "nu_scratchanalyseg_brightfield", tmp_path)
    assert sorted(made) == sorted([p.name for p in _frames(example.example_dataset())] + ["times.csv"])
    for p in _frames(example.example_dataset()):
        with Image.open(p) as a, Image.open(tmp_path / p.name) as b:
            diff = np.abs(np.asarray(a, dtype=int) - np.asarray(b, dtype=int))
        assert diff.max() <= 2 and diff.mean() < 0.05, p.name
    assert (tmp_path / "times.csv").read_text() == (example.example_dataset() / "times.csv").read_text()
