"""Wound-tracker benchmark: accuracy on synthetic frames with known area, agreement with the
EMBL tool, the real brightfield series, and time per frame. Prints tables; asserts nothing.

    python benchmarks/bench_tracker.py            # full table (~10-15 min on 2 cores)
    python benchmarks/bench_tracker.py --quick    # brightfield only, 4 noise levels
    python benchmarks/bench_tracker.py --out DIR  # also keep the real-data output folders

Synthetic geometry (woundheal.tracker.validation.synthetic_case): 0.65 um pixels, 280 um
field, MDCK-like cells of 110 um^2, wound of ~10^4 um^2, 10 frames 20 min apart. Errors are
(measured - true) / true A(0), in %; "median" and "max" are over the 10 frames.
Noise: per-pixel SD relative to the substrate level (real frames here: 0.003-0.022).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path


from woundheal.tracker import track_dataset
from woundheal.tracker.validation import (embl_comparison, shared_data_dir, synthetic_accuracy,
                                          synthetic_case)

SEEDS = {"ellipse": 0, "scratch": 2, "split": 3}


def accuracy_table(modalities, shapes, noises):
    print("\n## Synthetic accuracy: |area error| in % of the true A(0)\n")
    print(f"{'modality':13s} {'shape':8s} {'noise':>6s} {'median':>7s} {'max':>7s} "
          f"{'frame0':>7s} {'s/frame':>8s}")
    rows = []
    for mod in modalities:
        for shape in shapes:
            for nz in noises:
                s = synthetic_case(shape, mod, noise=nz, seed=SEEDS.get(shape, 0))
                a = synthetic_accuracy(s, modality=mod)
                rows.append((mod, shape, nz, a.median_abs_pct, a.max_abs_pct, a.error_pct[0],
                             a.seconds_per_frame))
                print(f"{mod:13s} {shape:8s} {nz:6.3f} {a.median_abs_pct:7.2f} {a.max_abs_pct:7.2f} "
                      f"{a.error_pct[0]:+7.2f} {a.seconds_per_frame:8.3f}", flush=True)
    return rows


def embl_table(folder):
    print("\n## EMBL screen: percent cell-free inside the tool's lesion ROI\n")
    print(f"{'file':30s} {'frame':>5s} {'ours':>7s} {'EMBL':>7s} {'diff':>7s} "
          f"{'EMBL-like':>9s} {'no-dilate':>9s}")
    rows = embl_comparison(folder)
    for r in rows:
        print(f"{r['file']:30s} {r['frame']:5d} {r['ours_pct']:7.2f} {r['embl_pct']:7.2f} "
              f"{r['diff_pp']:+7.2f} {r['embl_like_pct']:9.2f} {r['embl_like_nodilate_pct']:9.2f}")
    return rows


def real_series(data, out_root):
    print("\n## Real series (full resolution)\n")
    cases = [
        ("nu_scratchanalyseg_brightfield", dict(interval=60.0)),
        ("cellprofiler_example_wound_phase", dict(times=[0.0, 24 * 60.0], modality="phase")),
        ("embl_htm_screen_brightfield/A3ROI2_Slow_t0000_t0002.tif", dict()),
    ]
    for name, kw in cases:
        inp = data / name
        out = out_root / Path(name).stem
        t0 = time.perf_counter()
        ds = track_dataset(inp, out, progress=False, overwrite=True, **kw)
        dt = (time.perf_counter() - t0) / ds.sizes["frame"]
        a = ds["area"].values
        print(f"{name}: {ds.sizes['frame']} frames, {dt:.2f} s/frame (incl. I/O and overlays)")
        print("  area (" + ds.attrs["area_units"] + "): " + " ".join(f"{x:.4g}" for x in a))
        print("  closure fraction at the end: %.3f" % float(ds["closure_fraction"][-1]))
        print(f"  tau = {float(ds['tau']):.4g} +/- {float(ds['tau_se']):.2g} {ds.attrs['time_units']}"
              f" (log-linear, {int(ds['fit_n_frames'])} frames); nls tau = {float(ds['tau_nls']):.4g}"
              f" +/- {float(ds['tau_nls_se']):.2g}")
        print(f"  texture_sigma = {ds.attrs['texture_sigma_px']:.2f} px; output in {out}")


def simulator_check():
    """Frames rendered from a short simulator run (if the simulator is importable)."""
    try:
        from woundheal import Params, simulate
    except Exception as e:  # the simulator is optional for this benchmark
        print(f"\n(simulator not available: {e})")
        return
    from woundheal.tracker.pipeline import track_frames
    from woundheal.tracker.synthetic import render_trajectory_frames

    print("\n## Simulator trajectory (Params(t_max=30 min), seed 1) rendered, brightfield, noise 0.03\n")
    ds = simulate(Params(t_max=30.0, frame_interval=100), seed=1)
    for ps in (0.25, 0.5):
        s = render_trajectory_frames(ds, pixel_size=ps, noise=0.03, seed=1)
        out, _ = track_frames(list(s.images), pixel_size=ps, times=s.times)
        err = (out["area"].values - s.true_area) / s.true_area[0] * 100
        print(f"pixel {ps} um: true A (um^2) " + " ".join(f"{a:.0f}" for a in s.true_area)
              + " | error % of A(0): " + " ".join(f"{e:+.1f}" for e in err))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path, help="keep the real-data output folders here")
    ap.add_argument("--skip-synthetic", action="store_true")
    ap.add_argument("--skip-simulator", action="store_true")
    args = ap.parse_args(argv)
    if args.quick:
        mods, shapes, noises = ["brightfield"], ["ellipse", "scratch", "split"], [0.0, 0.03, 0.1, 0.2]
    else:
        mods = ["brightfield", "phase", "dic", "fluorescence"]
        shapes = ["ellipse", "scratch", "split"]
        noises = [0.0, 0.01, 0.02, 0.03, 0.05, 0.1, 0.2]
    if not args.skip_synthetic:
        accuracy_table(mods, shapes, noises)
    if not args.skip_simulator:
        simulator_check()
    data = shared_data_dir() / "wound_images"
    if not data.is_dir():
        print(f"\n(real images not found at {data}; set WOUNDHEAL_SHARED_DATA)")
        return 0
    embl_table(data / "embl_htm_screen_brightfield")
    if args.out:
        real_series(data, args.out)
    else:
        with tempfile.TemporaryDirectory() as d:
            real_series(data, Path(d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
