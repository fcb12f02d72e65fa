"""The example time-lapse shipped with the package (issue 18): where it is, and the script that
made it from the shared datasets.

``woundheal/data/example_wound/`` is a data folder in the pipeline's sense (every sub-folder is
one dataset) and the default ``tracker/data`` of config/config.yaml, so a fresh clone renders
S12 without ``../shared``. It holds one dataset, :data:`EXAMPLE_DATASET`: the Nazarbayev
University brightfield scratch assay (everypidigit/ScratchAnalySEG, MIT licence; 11 frames, 1 h
apart), 2 x 2 block-averaged to 765 x 765 px and re-encoded as JPEG (quality 90), 2.1 MB in all.
Its README.md gives the provenance and the numbers, LICENSE the source's licence text,
times.csv the frame times (so ``woundheal track`` picks up the 1 h interval by itself).

From Python (also after a plain ``pip install``: the files are package data)::

    from woundheal.tracker import example_dataset, track_dataset
    ds = track_dataset(example_dataset(), "out/", modality="brightfield")

Rebuild it from the shared copy (byte-identical to the source repository's files)::

    python -m woundheal.tracker.example ../shared/data/wound_images/nu_scratchanalyseg_brightfield \\
        src/woundheal/data/example_wound/nu_scratchanalyseg_brightfield_bin2

which writes the frames and times.csv (README.md and LICENSE are kept as they are) and prints
each file's SHA-256.
"""
from __future__ import annotations

import argparse
import hashlib
from pathlib import Path

__all__ = ["EXAMPLE_DATASET", "EXAMPLE_FACTOR", "EXAMPLE_QUALITY", "EXAMPLE_INTERVAL",
           "example_data", "example_dataset", "make_example"]

#: name of the shipped dataset (a sub-folder of :func:`example_data`)
EXAMPLE_DATASET = "nu_scratchanalyseg_brightfield_bin2"
#: block size of the downsampling (2: the tracker's texture scale, 2.8 px at full resolution,
#: stays above 1 px; 3 would bring it to 0.9 px, below the finest scale it looks for)
EXAMPLE_FACTOR = 2
#: JPEG quality of the re-encoding (85-95 give the same areas within 0.1 %; 90 is 2.1 MB)
EXAMPLE_QUALITY = 90
#: minutes between frames (source README: one frame per hour, 0-10 h)
EXAMPLE_INTERVAL = 60.0


def example_data() -> Path:
    """The folder of shipped example datasets (``woundheal/data/example_wound``), a data folder
    for ``tracker/data``: every sub-folder is one dataset."""
    return Path(__file__).resolve().parents[1] / "data" / "example_wound"


def example_dataset() -> Path:
    """The shipped example time-lapse: a folder of 11 JPEG frames plus times.csv (minutes)."""
    return example_data() / EXAMPLE_DATASET


def _sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def make_example(source, dest, factor: int = EXAMPLE_FACTOR, quality: int = EXAMPLE_QUALITY,
                 interval: float = EXAMPLE_INTERVAL) -> dict[str, str]:
    """Write the example from the full-resolution frames in ``source`` into ``dest``.

    Each frame (8-bit grey JPEG, 1531 x 1531 px) is decoded, averaged over ``factor`` x
    ``factor`` blocks (the remainder row and column dropped, as ``--bin`` does:
    :func:`woundheal.tracker.pipeline.bin_frame`), rounded to 8 bit and saved by Pillow as
    JPEG at ``quality`` (optimised Huffman tables) under its own name; ``times.csv`` gets
    ``interval`` minutes per frame in name order. Returns ``{file name: SHA-256}``.
    """
    import numpy as np
    from PIL import Image

    from .io import natural_key
    from .pipeline import bin_frame

    source, dest = Path(source), Path(dest)
    frames = sorted((p for p in source.iterdir() if p.suffix.lower() in (".jpg", ".jpeg")),
                    key=lambda p: natural_key(p.name))
    if not frames:
        raise FileNotFoundError(f"{source}: no JPEG frames")
    dest.mkdir(parents=True, exist_ok=True)
    out = {}
    for p in frames:
        with Image.open(p) as im:
            grey = np.asarray(im.convert("L"), dtype=np.float64)
        small = np.clip(np.rint(bin_frame(grey, factor)), 0, 255).astype(np.uint8)
        Image.fromarray(small, "L").save(dest / p.name, "JPEG", quality=quality, optimize=True)
        out[p.name] = _sha256(dest / p.name)
    with open(dest / "times.csv", "w") as fh:
        fh.write("file,time_min\n")
        for k, p in enumerate(frames):
            fh.write(f"{p.name},{k * interval:g}\n")
    out["times.csv"] = _sha256(dest / "times.csv")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m woundheal.tracker.example",
                                 description="Rebuild the shipped example time-lapse from the "
                                             "full-resolution frames.")
    ap.add_argument("source", help="folder of the full-resolution JPEG frames")
    ap.add_argument("dest", nargs="?", default=None,
                    help=f"output folder (default: {example_dataset()})")
    ap.add_argument("--factor", type=int, default=EXAMPLE_FACTOR)
    ap.add_argument("--quality", type=int, default=EXAMPLE_QUALITY)
    args = ap.parse_args(argv)
    dest = Path(args.dest) if args.dest else example_dataset()
    for name, digest in make_example(args.source, dest, args.factor, args.quality).items():
        print(f"{digest}  {name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
