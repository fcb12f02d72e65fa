"""``woundheal track INPUT --out DIR [--pixel-size UM] [--interval MIN] ...``"""
from __future__ import annotations

import argparse
import sys

__all__ = ["add_subparser", "run"]


def _seed(s: str):
    try:
        x, y = (float(v) for v in s.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seed-point must be X,Y in pixels, got {s!r}")
    return (x, y)


def add_subparser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "track", help="track the wound area in a microscopy time-lapse",
        description="Segment and follow the open (cell-free) wound region through a time-lapse, "
                    "fit A(t) = A(0) exp(-t/tau), and write area.csv, wound.nc, fit.json, "
                    "area_vs_time.png, overlays/ and masks.tif into DIR. Without --pixel-size "
                    "areas are in px^2; without --interval/--times, times are frame numbers. "
                    "Method: docs/tracker.md.")
    p.add_argument("input", help="folder of frames (name order; optional times.csv), "
                                 "multi-page TIFF / ImageJ hyperstack, or one image")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (must not exist "
                                                              "or be empty, unless --force)")
    p.add_argument("--pixel-size", type=float, metavar="UM", help="um per pixel")
    p.add_argument("--interval", type=float, metavar="MIN", help="minutes between frames")
    p.add_argument("--times", metavar="CSV", help="CSV of frame times (column time / time_min, "
                                                  "time_h or time_s; optional file column)")
    p.add_argument("--modality", default="transmitted",
                   choices=["transmitted", "brightfield", "phase", "dic", "fluorescence"],
                   help="transmitted light (brightfield, phase, DIC: texture) or fluorescence "
                        "(intensity); default transmitted")
    p.add_argument("--texture-sigma", type=float, metavar="PX",
                   help="texture scale in input px (default: estimated on the first frame)")
    p.add_argument("--seed-point", type=_seed, metavar="X,Y",
                   help="a point inside the wound in the first frame (px); default: the largest "
                        "open region")
    p.add_argument("--edge-offset", type=float, metavar="PX",
                   help="grow (> 0) or shrink (< 0) the found wound by this many input px; a "
                        "calibration knob, default 0 (docs/tracker.md: measured edge bias)")
    p.add_argument("--channel", type=int, help="channel of a multi-channel stack (default 0)")
    p.add_argument("--bin", type=int, default=1, metavar="N",
                   help="process N x N binned frames (faster for large frames)")
    p.add_argument("--no-overlays", action="store_true", help="skip the per-frame overlay PNGs")
    p.add_argument("--force", action="store_true", help="replace an existing output folder")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)
    return p


def run(args) -> int:
    from .io import TrackerInputError
    from .pipeline import track_dataset

    opts = {"modality": args.modality}
    if args.texture_sigma is not None:
        opts["texture_sigma"] = args.texture_sigma
    if args.seed_point is not None:
        opts["seed_point"] = args.seed_point
    if args.edge_offset:
        opts["edge_offset"] = args.edge_offset
    try:
        ds = track_dataset(args.input, args.out, pixel_size=args.pixel_size,
                           interval=args.interval, times=args.times, channel=args.channel,
                           bin=args.bin, overwrite=args.force, overlays=not args.no_overlays,
                           progress=False if args.quiet else None, **opts)
    except (TrackerInputError, ValueError, TypeError) as e:
        print(f"woundheal track: error: {e}", file=sys.stderr)
        return 2
    if not args.quiet:
        tau, se = float(ds["tau"]), float(ds["tau_se"])
        print(f"{args.out}: {ds.sizes['frame']} frames, A(0) = {float(ds['area'][0]):.4g} "
              f"{ds.attrs['area_units']}, tau = {tau:.4g} +/- {se:.2g} {ds.attrs['time_units']} "
              f"({ds.attrs['calibration_note']})")
    return 0
