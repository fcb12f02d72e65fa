"""Checks of the tracker against known truths, shared by tests/tracker and
benchmarks/bench_tracker.py.

* :func:`synthetic_case` / :func:`synthetic_accuracy`: render a closing wound with an exactly
  known area and measure the tracker's error per frame, in % of the true initial area.
* :func:`embl_comparison`: the tracker's percent cell-free inside the EMBL tool's own lesion ROI
  (stored in the EMBL TIFFs) against the tool's reported ``%Area1``.
* :func:`embl_like_cell_free`: a re-implementation of the EMBL tool's steps (Fiji script
  ``measureWoundClosing.groovy``: Sobel edges, SD/mean over a radius-10 disk, contrast stretch
  to 8 bit, Huang threshold x 0.8 from the first frame, square dilation by 10 px), used only to
  *explain* the difference (docs/tracker.md); it reproduces the tool's numbers within ~1 point.

Areas in um^2 when a pixel size is known; errors in % of the true A(0).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["synthetic_case", "synthetic_accuracy", "Accuracy", "embl_comparison",
           "embl_like_cell_free", "huang_threshold", "shared_data_dir", "EMBL_REFERENCE"]

# %Area1 of the EMBL anchor tool for the frames in the two galaxy TIFFs (their CSVs)
EMBL_REFERENCE = {
    "A3ROI2_Slow_t0000_t0001.tif": (90.880, 85.506),
    "A3ROI2_Slow_t0000_t0002.tif": (90.880, 80.706),
}


def shared_data_dir() -> Path:
    """``$WOUNDHEAL_SHARED_DATA`` or ``<repo>/../shared/data`` (may not exist)."""
    import os

    env = os.environ.get("WOUNDHEAL_SHARED_DATA")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[3] / ".." / "shared" / "data"


# ---------------------------------------------------------------------------------- synthetic
def synthetic_case(shape: str = "ellipse", modality: str = "brightfield", noise: float = 0.03,
                   seed: int = 0, pixel_size: float = 0.65, fov: float = 280.0, size: float = 70.0,
                   times=None, cell_area: float = 110.0, supersample: int = 2, **render_kw):
    """Render a closing wound in a Voronoi tissue (see :func:`synthetic.wound_series`).

    Defaults mimic a 20x objective on MDCK: 0.65 um pixels, cells of 110 um^2 (~17 px across),
    a 280 um field and a wound of ~10^4 um^2 (equivalent radius ~57 um); frames every 20 min
    with tau = 60 min of the shape's scale. Returns a RenderedSeries (true_area in um^2).
    """
    from .synthetic import ImageGeometry, render_series, wound_series

    times = np.arange(0, 181, 20.0) if times is None else np.asarray(times, float)
    half = fov / 2.0
    frames = wound_series(times, shape, rect=(-half, half, -half, half), size=size,
                          cell_area=cell_area, seed=seed)
    geom = ImageGeometry.from_fov(-half, half, -half, half, pixel_size)
    return render_series(frames, geom, seed=seed, modality=modality, noise=noise,
                         supersample=supersample, **render_kw)


@dataclass
class Accuracy:
    true_area: np.ndarray  # um^2
    measured_area: np.ndarray  # um^2
    error_pct: np.ndarray  # (measured - true) / true A(0) x 100
    median_abs_pct: float
    max_abs_pct: float
    seconds_per_frame: float


def synthetic_accuracy(series, modality: str = "brightfield", **options) -> Accuracy:
    """Track a rendered series and compare with its true areas."""
    import time

    from .pipeline import track_frames

    mode = "fluorescence" if modality == "fluorescence" else options.pop("track_modality", "transmitted")
    t0 = time.perf_counter()
    ds, _ = track_frames(list(series.images), pixel_size=series.geometry.pixel_size,
                         times=series.times, modality=mode, **options)
    dt = (time.perf_counter() - t0) / len(series.images)
    meas = ds["area"].values
    err = (meas - series.true_area) / series.true_area[0] * 100.0
    return Accuracy(series.true_area, meas, err, float(np.median(np.abs(err))),
                    float(np.max(np.abs(err))), dt)


# ---------------------------------------------------------------------------------- EMBL
def huang_threshold(hist: np.ndarray) -> int:
    """Huang & Wang (1995) fuzzy-entropy threshold of a histogram, as in ImageJ's
    Auto_Threshold.Huang (returns the bin index)."""
    data = np.asarray(hist, float)
    nz = np.flatnonzero(data)
    first, last = int(nz[0]), int(nz[-1])
    if first == last:
        return first
    term = 1.0 / (last - first)
    idx = np.arange(len(data), dtype=float)
    S, W = np.cumsum(data), np.cumsum(idx * data)
    mu0 = W / np.maximum(S, 1e-300)
    Sr, Wr = S[-1] - S, W[-1] - W
    mu1 = np.where(Sr > 0, Wr / np.maximum(Sr, 1e-300), 0.0)
    ih = idx[first:last + 1]
    d = data[first:last + 1]
    best, thr = np.inf, first
    for it in range(first, last + 1):
        mux = np.where(ih <= it, 1 / (1 + term * np.abs(ih - mu0[it])),
                       1 / (1 + term * np.abs(ih - mu1[it])))
        ok = (mux >= 1e-6) & (mux <= 0.999999)
        m = mux[ok]
        ent = float(np.sum(d[ok] * (-m * np.log(m) - (1 - m) * np.log(1 - m))))
        if ent < best:
            best, thr = ent, it
    return thr


def embl_like_cell_free(stack, radius: int = 10, dilate=(10,), factor: float = 0.8):
    """Cell-free masks by the EMBL tool's recipe (see module docstring).

    ``dilate``: half-sides (px) of its final square dilation to return results for (0 = none;
    the tool uses 10). Returns {half_side: [mask per frame]}.
    """
    from scipy import ndimage as ndi
    from skimage.morphology import disk

    from .segment import dilate as box_dilate

    k = disk(radius).astype(float)
    k /= k.sum()
    sob_x = np.array([[1, 0, -1], [2, 0, -2], [1, 0, -1]], float)
    shape = np.asarray(stack[0]).shape
    padded = (shape[0] + 2 * radius, shape[1] + 2 * radius)
    kf = np.fft.rfft2(k, padded)

    def mean_disk(a):  # ImageJ-like circular mean, edge pixels repeated
        f = np.fft.irfft2(np.fft.rfft2(np.pad(a, radius, mode="edge")) * kf, padded)
        return f[2 * radius:, 2 * radius:][: shape[0], : shape[1]]

    covs = []
    for img in stack:
        g = np.asarray(img, np.float64)
        e = np.hypot(ndi.correlate(g, sob_x, mode="nearest"), ndi.correlate(g, sob_x.T, mode="nearest"))
        m1, m2 = mean_disk(e), mean_disk(e * e)
        covs.append(np.sqrt(np.maximum(m2 - m1 * m1, 0)) / mean_disk(g))
    lo, hi = np.percentile(covs[0], [0.175, 100 - 0.175])  # "Enhance Contrast saturated=0.35"
    c8 = [np.clip(np.floor((c - lo) / (hi - lo) * 256), 0, 255).astype(int) for c in covs]
    thr = huang_threshold(np.bincount(c8[0].ravel(), minlength=256)) * factor
    free = [c <= thr for c in c8]
    return {d: [box_dilate(m, d) if d else m for m in free] for d in dilate}


def _roi_mask(path, shape):
    from skimage.draw import polygon

    from .io import read_imagej_rois

    rois = read_imagej_rois(path)
    if not rois:
        raise ValueError(f"{path}: no ImageJ ROI stored")
    _, xy = rois[0]
    m = np.zeros(shape, bool)
    rr, cc = polygon(xy[:, 1], xy[:, 0], shape)
    m[rr, cc] = True
    return m


def embl_comparison(folder=None, emulate: bool = True, **options) -> list[dict]:
    """Per frame of the two EMBL TIFFs: our wound % of the lesion ROI vs the tool's %Area1.

    Rows: file, frame, ours_pct, embl_pct, diff_pp (ours - EMBL) and, with ``emulate``, the
    re-implemented EMBL recipe with its 10 px dilation (embl_like_pct) and without it
    (embl_like_nodilate_pct).
    """
    from .io import open_frames
    from .track import TrackOptions, WoundTracker

    folder = Path(folder) if folder else shared_data_dir() / "wound_images" / "embl_htm_screen_brightfield"
    rows = []
    for name, ref in EMBL_REFERENCE.items():
        path = folder / name
        src = open_frames(path)
        frames = [src.frame(i) for i in range(len(src))]
        roi = _roi_mask(path, frames[0].shape)
        tr = WoundTracker(TrackOptions(**options))
        res = [tr.step(f) for f in frames]
        if emulate:
            em = embl_like_cell_free(frames, dilate=(10, 0))
            emu, emu0 = em[10], em[0]
        for i, r in enumerate(res):
            row = dict(file=name, frame=i, ours_pct=100.0 * (r.wound & roi).sum() / roi.sum(),
                       embl_pct=ref[i])
            row["diff_pp"] = row["ours_pct"] - ref[i]
            if emulate:
                row["embl_like_pct"] = 100.0 * (emu[i] & roi).sum() / roi.sum()
                row["embl_like_nodilate_pct"] = 100.0 * (emu0[i] & roi).sum() / roi.sum()
            rows.append(row)
    return rows
