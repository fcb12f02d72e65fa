"""One dataset in, one output folder out: the function the Snakemake rule and the CLI call.

``track_dataset(input, out_dir, pixel_size=None, interval=None, times=None, **options)``
reads the frames, tracks the wound, fits A(t) = A(0) exp(-t/tau) and writes, into a temporary
folder next to ``out_dir`` that is renamed to ``out_dir`` only when everything succeeded:

* ``area.csv``           per-frame area (and closure fraction), units in the column names
* ``wound.nc``           the same as an xarray/netCDF dataset, every variable with ``units``
* ``fit.json``           tau and A(0) with standard errors (log-linear and nonlinear fits)
* ``area_vs_time.png``   area and ln(area) against time with the fit
* ``overlays/frame_NNNN.png`` and ``overlay_montage.png``   mask outlines on every frame
* ``masks.tif``          per-frame labels (0 cells, 1 wound, 2 other open, 3 ignored)

Without a pixel size areas are in px^2; without an interval (or times) times are frame
numbers; the attributes, column names and plot labels say so.
"""
from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import Sequence

import numpy as np

from . import io as tio
from .fit import ExpFit, fit_exponential, fit_window
from .progress import Progress
from .track import OPTION_NAMES, FrameResult, TrackOptions, WoundTracker

__all__ = ["track_dataset", "track_frames", "build_dataset", "bin_frame", "resolve_times"]


def bin_frame(img: np.ndarray, b: int) -> np.ndarray:
    """b x b block mean (the remainder rows/columns are dropped)."""
    if b <= 1:
        return img
    ny, nx = (img.shape[0] // b) * b, (img.shape[1] // b) * b
    return img[:ny, :nx].reshape(ny // b, b, nx // b, b).mean(axis=(1, 3)).astype(np.float32)


def resolve_times(n: int, interval=None, times=None, source_times=None, names=None,
                  what: str = "times") -> tuple[np.ndarray, str, str]:
    """(times, unit, origin): explicit ``times`` (sequence in min, or a CSV path) win over
    ``interval`` (min per frame), which wins over times that came with the input
    (``times.csv`` in the folder); otherwise frame numbers."""
    if times is not None:
        if isinstance(times, (str, Path)):
            t = tio.read_times(times, names)
            return t, "min", f"csv:{times}"
        t = np.asarray(times, float).ravel()
        if len(t) != n:
            raise tio.TrackerInputError(f"{what}: {len(t)} times given for {n} frames")
        tio.check_times(t, what)
        return t, "min", "argument"
    if interval is not None:
        if not (isinstance(interval, (int, float)) and math.isfinite(interval) and interval > 0):
            raise ValueError(f"interval must be a positive number of minutes, got {interval!r}")
        return float(interval) * np.arange(n, dtype=float), "min", f"interval {interval} min"
    if source_times is not None:
        return np.asarray(source_times, float), "min", "times.csv"
    return np.arange(n, dtype=float), "frame", "frame index (no interval given)"


def _split_options(options: dict) -> TrackOptions:
    unknown = sorted(set(options) - set(OPTION_NAMES))
    if unknown:
        raise TypeError(f"unknown tracker option(s) {', '.join(unknown)}; valid: {', '.join(OPTION_NAMES)}")
    return TrackOptions(**options)


def build_dataset(results: Sequence[FrameResult], times, *, time_unit: str,
                  pixel_size: float | None, names: Sequence[str] | None = None,
                  attrs: dict | None = None):
    """xarray.Dataset of per-frame results plus the exponential fit (see module docstring).

    pixel_size: um per (processed) pixel, or None for px units. times in ``time_unit``.
    """
    import xarray as xr

    n = len(results)
    t = np.asarray(times, float)
    px = np.array([r.area_px for r in results], float)
    scale = pixel_size**2 if pixel_size else 1.0
    lscale = pixel_size if pixel_size else 1.0
    aunit = "um^2" if pixel_size else "px^2"
    lunit = "um" if pixel_size else "px"
    area = px * scale
    a0 = area[0] if n else float("nan")
    rel = area / a0 if a0 > 0 else np.full(n, np.nan)
    fits = fit_exponential(t, area)
    win = fit_window(area)
    ll, nl = fits["loglinear"], fits["nls"]
    fr = np.arange(n)

    def v(data, units, long_name, dims=("frame",)):
        return (dims, np.asarray(data), {"units": units, "long_name": long_name})

    cen = np.array([r.centroid_px for r in results], float).reshape(n, 2)
    data = {
        "time": v(t, time_unit, "frame time" if time_unit != "frame" else "frame number"),
        "area": v(area, aunit, "tracked wound area inside the field of view"),
        "area_px": v(px, "px^2", "tracked wound area in input pixels"),
        "relative_area": v(rel, "1", "A(t) / A(0)"),
        "closure_fraction": v(1.0 - rel, "1", "1 - A(t) / A(0)"),
        "perimeter": v(np.array([r.perimeter_px for r in results]) * lscale, lunit,
                       "wound boundary length (image-border edges excluded)"),
        "centroid_x": v(cen[:, 0] * lscale, lunit, "wound centroid, column direction"),
        "centroid_y": v(cen[:, 1] * lscale, lunit, "wound centroid, row direction"),
        "n_regions": v([r.n_regions for r in results], "1", "connected pieces of the wound"),
        "touches_edge": v([int(r.touches_edge) for r in results], "1",
                          "1 if the wound reaches the field edge (area is the visible part)"),
        "lost": v([int(r.lost) for r in results], "1", "1 if no wound was found (closed or lost)"),
        "valid_fraction": v([r.info.get("valid_fraction", 1.0) for r in results], "1",
                            "fraction of the frame that carries image information"),
        "window_multiple": v([r.info.get("window_multiple", np.nan) for r in results], "1",
                             "coarse window used, as a multiple of texture_sigma"),
        "fitted": v(win.astype(int), "1", "1 if the frame is in the fit window A in [0.05, 1] A(0)"),
    }
    if names is not None:
        data["file"] = (("frame",), np.array([str(s) for s in names], dtype=object),
                        {"units": "1", "long_name": "source of the frame"})
    tunit = time_unit
    scal = {
        "tau": ((), ll.tau, {"units": tunit, "long_name": "closure time, log-linear fit of ln A on t"}),
        "tau_se": ((), ll.tau_se, {"units": tunit, "long_name": "standard error of tau"}),
        "A0": ((), ll.A0, {"units": aunit, "long_name": "fitted A(0), log-linear fit"}),
        "A0_se": ((), ll.A0_se, {"units": aunit, "long_name": "standard error of A0"}),
        "fit_n_frames": ((), ll.n_points, {"units": "1", "long_name": "frames in the fit window"}),
        "tau_r2": ((), ll.r2, {"units": "1", "long_name": "R^2 of the log-linear fit (ln A on t)"}),
        "tau_nls": ((), nl.tau, {"units": tunit, "long_name": "closure time, nonlinear LSQ on A"}),
        "tau_nls_se": ((), nl.tau_se, {"units": tunit, "long_name": "standard error of tau_nls"}),
        "A0_nls": ((), nl.A0, {"units": aunit, "long_name": "fitted A(0), nonlinear LSQ"}),
        "A0_nls_se": ((), nl.A0_se, {"units": aunit, "long_name": "standard error of A0_nls"}),
    }
    data.update(scal)
    ds = xr.Dataset(data, coords={"frame": ("frame", fr, {"units": "index", "long_name": "frame index"})})
    ds.attrs.update({
        "area_units": aunit, "time_units": tunit,
        "pixel_size_um": float(pixel_size) if pixel_size else "none",
        "spatially_calibrated": int(bool(pixel_size)),
        "temporally_calibrated": int(tunit != "frame"),
        "calibration_note": (("areas in um^2" if pixel_size else "no pixel size given: areas in px^2")
                             + "; " + ("times in min" if tunit != "frame"
                                       else "no interval given: times are frame numbers")),
        "fit_note": ll.note or "",
        "nls_note": nl.note or "",
    })
    if attrs:
        ds.attrs.update(attrs)
    return ds


def track_frames(frames, *, pixel_size: float | None = None, interval=None, times=None,
                 progress: bool | None = False, **options):
    """Track in-memory frames (iterable of 2-D arrays); returns (Dataset, list[FrameResult])
    without writing anything - handy for notebooks, tests and the benchmark."""
    from .segment import as_grey

    opt = _split_options(options)
    frames = list(frames)
    t, tunit, origin = resolve_times(len(frames), interval, times)
    tr = WoundTracker(opt)
    pr = Progress(len(frames), "woundheal track", progress)
    res = []
    for im in frames:
        res.append(tr.step(as_grey(im)))
        pr.update()
    pr.close()
    ds = build_dataset(res, t, time_unit=tunit, pixel_size=pixel_size,
                       attrs={"times_from": origin, "texture_sigma_px": float(tr.sigma),
                              "options": json.dumps(dataclasses.asdict(opt))})
    return ds, res


def _mask_labels(r: FrameResult) -> np.ndarray:
    lab = np.zeros(r.wound.shape, np.uint8)
    lab[r.open & ~r.wound] = 2
    lab[r.wound] = 1
    lab[~r.valid] = 3
    return lab


def track_dataset(input, out_dir, pixel_size: float | None = None, interval: float | None = None,
                  times=None, *, channel: int | None = None, bin: int = 1,
                  overwrite: bool = False, overlays: bool = True, save_masks: bool = True,
                  progress: bool | None = None, **options):
    """Track the wound in one dataset and write the output folder; returns the Dataset.

    input: folder of frames, multi-page TIFF / ImageJ hyperstack, one image, or a list of
        ``"file"`` / ``"file[k]"`` entries picking frames from several files (see
        :func:`woundheal.tracker.io.open_frames`).
    out_dir: output folder (created; must not exist or be empty unless ``overwrite``).
    pixel_size: um per pixel of the input (None: areas in px^2).
    interval: minutes between frames (None: frame numbers, unless ``times``/times.csv).
    times: frame times in minutes (sequence) or a CSV path (see :func:`woundheal.tracker.io.read_times`).
    channel: channel of a multi-channel stack (default 0). bin: process b x b binned frames
        (faster on large frames; areas are still reported in input units).
    options: :class:`woundheal.tracker.track.TrackOptions` fields (modality, texture_sigma,
        window, seed_point (x, y in input px), ...).
    Raises TrackerInputError (a ValueError) naming the file for unusable input; nothing is
    left in ``out_dir``'s parent in that case.
    """
    import xarray as xr  # noqa: F401  (fail early if missing)

    if pixel_size is not None and not (isinstance(pixel_size, (int, float)) and pixel_size > 0
                                       and math.isfinite(pixel_size)):
        raise ValueError(f"pixel_size must be a positive number of um, got {pixel_size!r}")
    b = int(bin)
    if b < 1:
        raise ValueError(f"bin must be >= 1, got {bin!r}")
    if b > 1:  # lengths given in input px -> processed (binned) px
        options = dict(options)
        if options.get("seed_point") is not None:
            x, y = options["seed_point"]
            options["seed_point"] = (x / b, y / b)
        for k in ("texture_sigma", "fine_sigma", "edge_offset"):
            if options.get(k):
                options[k] = options[k] / b
    opt = _split_options(options)
    src = tio.open_frames(input, channel=channel)
    label = src.path.name if isinstance(input, (list, tuple)) else Path(input).name
    where = (f"{src.path.absolute()}: {', '.join(str(x) for x in input)}"
             if isinstance(input, (list, tuple)) else str(Path(input).absolute()))
    n = len(src)
    t, tunit, origin = resolve_times(n, interval, times, src.times, src.names,
                                     what=str(times) if times is not None else str(src.path))
    eff_px = pixel_size * b if pixel_size else None  # um per processed pixel

    with tio.staging_dir(out_dir, overwrite) as tmp:
        ov_dir = tmp / "overlays"
        if overlays:
            ov_dir.mkdir()
        tr = WoundTracker(opt)
        pr = Progress(n, f"woundheal track {label}", progress)
        results, thumbs, titles = [], [], []
        shape0 = None
        mask_writer = None
        mask_tmp = tmp / ".masks.tmp.tif"
        try:
            if save_masks:
                import tifffile

                mask_writer = tifffile.TiffWriter(mask_tmp)
            for i in range(n):
                g = src.frame(i)
                if shape0 is None:
                    shape0 = g.shape
                elif g.shape != shape0:
                    raise tio.TrackerInputError(
                        f"{src.names[i]}: frames of different sizes ({g.shape[1]} x {g.shape[0]} px; "
                        f"the first frame, {src.names[0]}, is {shape0[1]} x {shape0[0]} px)")
                gb = bin_frame(g, b)
                try:
                    r = tr.step(gb)
                except ValueError as e:  # e.g. a frame without any contrast in the texture
                    raise tio.TrackerInputError(f"{src.names[i]}: {e}") from e
                results.append(_slim(r))
                if mask_writer is not None:
                    mask_writer.write(_mask_labels(r), compression="zlib")
                if overlays:
                    from .overlay import overlay_rgb, save_png, thumbnail_overlay

                    rgb = overlay_rgb(gb, r.wound, r.open, r.valid)
                    tio.atomic_write(ov_dir / f"frame_{i:04d}.png", lambda p, rgb=rgb: save_png(p, rgb))
                    thumbs.append(thumbnail_overlay(gb, r.wound, r.open, r.valid, 320))
                    titles.append(f"frame {i}  t = {t[i]:g} {tunit}\n"
                                  f"A = {r.area_px * (eff_px**2 if eff_px else b * b):.4g} "
                                  f"{'um^2' if eff_px else 'px^2'}")
                pr.update()
        finally:
            if mask_writer is not None:
                mask_writer.close()
            pr.close()
        if save_masks:
            mask_tmp.rename(tmp / "masks.tif")
        elif mask_tmp.exists():
            mask_tmp.unlink()

        # report in input pixels: binned px^2 x b^2
        if b > 1:
            for r in results:
                r.area_px *= b * b
                r.perimeter_px *= b
                r.centroid_px = (r.centroid_px[0] * b, r.centroid_px[1] * b)
        ds = build_dataset(results, t, time_unit=tunit, pixel_size=pixel_size, names=src.names,
                           attrs={
                               "input": where, "input_kind": src.kind,
                               "times_from": origin, "bin": b,
                               "texture_sigma_px": float(tr.sigma) * b,
                               "options": json.dumps(dataclasses.asdict(opt)),
                               "input_meta": json.dumps(src.meta, default=str),
                               "woundheal_version": _version(),
                           })
        _write_outputs(tmp, ds, thumbs, titles, overlays)
    return ds


def _slim(r: FrameResult) -> FrameResult:
    # per-frame scalars only: the masks are already on disk, and a long series must not keep
    # every frame's arrays in memory
    return dataclasses.replace(r, wound=np.zeros((1, 1), bool), open=np.zeros((1, 1), bool),
                               valid=np.ones((1, 1), bool))


def _version() -> str:
    try:
        from woundheal import __version__

        return str(__version__)
    except Exception:  # pragma: no cover
        return "unknown"


def _write_outputs(folder: Path, ds, thumbs, titles, overlays: bool) -> None:
    import pandas as pd

    from .overlay import plot_area, save_montage

    aunit = ds.attrs["area_units"].replace("^", "")
    tunit = ds.attrs["time_units"]
    df = pd.DataFrame({
        "frame": ds["frame"].values,
        "file": ds["file"].values if "file" in ds else "",
        f"time_{tunit}": ds["time"].values,
        f"area_{aunit}": ds["area"].values,
        "area_px2": ds["area_px"].values,
        "relative_area": ds["relative_area"].values,
        "closure_fraction": ds["closure_fraction"].values,
        "n_regions": ds["n_regions"].values,
        "touches_edge": ds["touches_edge"].values,
        "lost": ds["lost"].values,
        "fitted": ds["fitted"].values,
    })
    tio.atomic_write(folder / "area.csv", lambda p: df.to_csv(p, index=False))

    fit = {k: _num(ds[k].values) for k in ("tau", "tau_se", "A0", "A0_se", "fit_n_frames",
                                           "tau_nls", "tau_nls_se", "A0_nls", "A0_nls_se")
           if k in ds}
    fit["r2"] = _num(ds["tau_r2"].values) if "tau_r2" in ds else None
    fit["n_frames"] = int(ds.sizes["frame"])
    fit.update({"tau_units": tunit, "A0_units": ds.attrs["area_units"],
                "model": "A(t) = A0 exp(-t / tau)",
                "window": "frames with A in [0.05, 1] x A(first frame)",
                "primary": "log-linear least squares of ln A on t (tau, A0); nls = nonlinear LSQ on A",
                "note": ds.attrs.get("fit_note", ""),
                "calibration_note": ds.attrs["calibration_note"]})
    tio.atomic_write(folder / "fit.json", lambda p: p.write_text(json.dumps(fit, indent=2) + "\n"))

    enc = {k: {"zlib": True} for k in ds.data_vars if ds[k].dtype != object}
    tio.atomic_write(folder / "wound.nc", lambda p: ds.to_netcdf(p, engine="netcdf4", encoding=enc))

    ll = ExpFit(*(float(ds[k]) for k in ("tau", "tau_se", "A0", "A0_se")),
                int(ds["fit_n_frames"]), "loglinear")
    tio.atomic_write(folder / "area_vs_time.png", lambda p: plot_area(
        p, ds["time"].values, ds["area"].values,
        time_label=f"time ({tunit})" if tunit != "frame" else "frame number (no interval given)",
        area_label=f"wound area ({ds.attrs['area_units']})", fit=ll,
        window=ds["fitted"].values.astype(bool),
        title=ds.attrs.get("input", "") + "\n" + ds.attrs["calibration_note"]))
    if overlays and thumbs:
        tio.atomic_write(folder / "overlay_montage.png", lambda p: save_montage(p, thumbs, titles))


def _num(x):
    x = np.asarray(x).item()
    if isinstance(x, float) and not math.isfinite(x):
        return None if math.isnan(x) else ("inf" if x > 0 else "-inf")
    return x
