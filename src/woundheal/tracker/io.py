"""Reading time-lapse input and writing output files for the wound tracker.

Input forms (see :func:`open_frames`):

* a folder of single-frame images (TIFF, PNG, JPEG, BMP), in natural name order
  (``frame_2`` before ``frame_10``); a ``times.csv`` in the folder gives the frame times;
* a multi-page TIFF, OME-TIFF or ImageJ hyperstack (the time axis is T, or Z when T is absent -
  the EMBL screen stores its time points as slices); one channel is used (``channel``);
* a single image (one frame);
* a list of ``"file"`` / ``"file[k]"`` entries: frames picked from several files (a series split
  over stacks, like the EMBL screen's two 2-frame TIFFs that share their first frame).

Frames may be 8/16-bit or float, grey or RGB(A); they are converted to float32 grey. Every
problem is reported as :class:`TrackerInputError` naming the offending file (and frame).
"""
from __future__ import annotations

import csv
import os
import re
import shutil
import struct
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from ..io.atomic import atomic_write  # noqa: F401 - part of this module's API

__all__ = ["TrackerInputError", "FrameSource", "open_frames", "read_times", "natural_key",
           "read_imagej_rois", "staging_dir", "atomic_write", "write_frame_folder",
           "IMAGE_EXTENSIONS"]

IMAGE_EXTENSIONS = (".tif", ".tiff", ".png", ".jpg", ".jpeg", ".bmp")
TIME_COLUMNS = {"time": 1.0, "time_min": 1.0, "t": 1.0, "t_min": 1.0, "minutes": 1.0,
                "time_h": 60.0, "time_hr": 60.0, "hours": 60.0, "time_s": 1.0 / 60.0,
                "seconds": 1.0 / 60.0}


class TrackerInputError(ValueError):
    """Unusable input; the message names the file (and the frame) at fault."""


def natural_key(name: str):
    """Sort key that orders digit runs numerically ("f2" < "f10")."""
    return [int(t) if t.isdigit() else t.lower() for t in re.split(r"(\d+)", name)]


@dataclass
class FrameSource:
    """A sequence of frames read lazily. ``frame(i)`` returns a float32 grey 2-D array."""

    path: Path
    kind: str  # "folder", "stack" or "image"
    names: list[str]  # per-frame label: file name, or "file.tif[frame k]"
    _read: Callable[[int], np.ndarray]
    times: np.ndarray | None = None  # minutes, if the input carries them (times.csv)
    times_source: str | None = None
    meta: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.names)

    def frame(self, i: int) -> np.ndarray:
        """Frame ``i`` as float32 grey; raises TrackerInputError naming the file."""
        try:
            raw = self._read(i)
        except TrackerInputError:
            raise
        except Exception as e:  # decoder errors come in every flavour
            raise TrackerInputError(f"{self.names[i]}: cannot read image ({type(e).__name__}: {e})") from e
        from .segment import as_grey  # here: keeps `import woundheal.tracker.io` light

        try:
            g = as_grey(raw)
        except ValueError as e:
            raise TrackerInputError(f"{self.names[i]}: {e}") from e
        if not np.isfinite(g).all():
            raise TrackerInputError(f"{self.names[i]}: contains NaN or infinite pixel values")
        lo, hi = float(g.min()), float(g.max())
        if hi <= lo:
            what = "all-black" if hi == 0 else "blank"
            raise TrackerInputError(f"{self.names[i]}: frame {i} is {what} (every pixel is {lo:g}); "
                                    "no texture to segment")
        return g


def _read_any_image(path: Path) -> np.ndarray:
    if path.suffix.lower() in (".tif", ".tiff"):
        import tifffile

        with tifffile.TiffFile(path) as tf:
            s = tf.series[0]
            a = s.asarray()
            axes = s.axes
        squeezed = [ax for ax, n in zip(axes, a.shape) if n > 1]
        a = a.squeeze()
        if a.ndim == 3 and squeezed[-1] not in "S" and a.shape[-1] not in (3, 4):
            raise TrackerInputError(f"{path}: holds {a.shape[0]} frames; a folder must hold "
                                    "one frame per file (pass the stack itself instead)")
        return a
    import imageio.v3 as iio

    a = iio.imread(path)
    if a.ndim == 3 and a.shape[-1] not in (3, 4):
        raise TrackerInputError(f"{path}: holds {a.shape[0]} frames; a folder must hold one "
                                "frame per file")
    if a.ndim == 4:
        raise TrackerInputError(f"{path}: holds {a.shape[0]} frames; a folder must hold one "
                                "frame per file")
    return a


def _folder_source(path: Path) -> FrameSource:
    files = sorted((p for p in path.iterdir()
                    if p.is_file() and not p.name.startswith(".")
                    and p.suffix.lower() in IMAGE_EXTENSIONS), key=lambda p: natural_key(p.name))
    if not files:
        raise TrackerInputError(f"{path}: folder contains no images "
                                f"({', '.join(IMAGE_EXTENSIONS)})")
    names = [str(p) for p in files]
    src = FrameSource(path, "folder", names, lambda i: _read_any_image(files[i]))
    times_csv = path / "times.csv"
    if times_csv.is_file():
        src.times = read_times(times_csv, [p.name for p in files])
        src.times_source = str(times_csv)
    return src


def _stack_axes(axes: str, shape: tuple, path: Path, channel: int | None):
    """Index plan for a TIFF series: (time axis, channel axis, samples axis) positions."""
    sizes = dict(zip(axes, shape))
    t_ax = None
    for cand in ("T", "Z", "I", "Q"):
        if sizes.get(cand, 1) > 1:
            t_ax = cand
            break
    extra = [ax for ax in axes if ax not in ("Y", "X", "S", "C", t_ax) and sizes[ax] > 1]
    if extra:
        raise TrackerInputError(f"{path}: cannot tell the time axis among {axes} {shape} "
                                f"(extra non-singleton axes {''.join(extra)})")
    nc = sizes.get("C", 1)
    if nc > 1 and channel is None:
        channel = 0
    if channel is not None and not 0 <= channel < nc:
        raise TrackerInputError(f"{path}: channel {channel} requested, the file has {nc}")
    return t_ax, channel


def _stack_source(path: Path, channel: int | None) -> FrameSource:
    import tifffile

    try:
        tf = tifffile.TiffFile(path)
    except Exception as e:
        raise TrackerInputError(f"{path}: cannot read TIFF ({type(e).__name__}: {e})") from e
    with tf:
        series = tf.series
        if not series:
            raise TrackerInputError(f"{path}: TIFF holds no images")
        if len(series) > 1 and all(len(s.shape) >= 2 for s in series) and \
                len({tuple(s.shape) for s in series}) > 1:
            bad = next(i for i, s in enumerate(series) if tuple(s.shape) != tuple(series[0].shape))
            raise TrackerInputError(f"{path}: frames of different sizes (page/series {bad} is "
                                    f"{series[bad].shape}, the first is {series[0].shape})")
        s = series[0]
        axes, shape = s.axes, s.shape
        try:
            data = s.asarray()
        except Exception as e:
            raise TrackerInputError(f"{path}: cannot read TIFF ({type(e).__name__}: {e})") from e
        if len(series) > 1 and all(tuple(x.shape) == tuple(shape) for x in series) \
                and len(shape) == 2:
            # several single-image series of the same size (a plain multi-page TIFF written
            # page by page) - stack them as time
            data = np.stack([x.asarray() for x in series])
            axes, shape = "T" + axes, data.shape
        ij = tf.imagej_metadata or {}
    t_ax, ch = _stack_axes(axes, shape, path, channel)
    # move to (T, [C,] Y, X[, S])
    order = [a for a in axes]
    idx = []
    for ax, n in zip(order, shape):
        if ax == t_ax or ax in "YXS":
            idx.append(slice(None))
        elif ax == "C":
            idx.append(ch if ch is not None else 0)
        else:
            idx.append(0)
    arr = data[tuple(idx)]
    kept = [ax for ax in order if ax == t_ax or ax in "YXS"]
    if t_ax is None:
        arr = arr[None]
        kept = ["T"] + kept
        t_ax = "T"
    arr = np.moveaxis(arr, kept.index(t_ax), 0)
    n = arr.shape[0]
    labels = ij.get("Labels") if isinstance(ij.get("Labels"), (list, tuple)) else None
    names = [f"{path}[frame {i}]" + (f" ({labels[i]})" if labels and i < len(labels) else "")
             for i in range(n)]
    src = FrameSource(path, "stack", names, lambda i: arr[i])
    src.meta = {"axes": axes, "shape": list(shape), "time_axis": t_ax, "channel": ch,
                "imagej": bool(ij)}
    if ij.get("finterval"):
        src.meta["imagej_finterval"] = ij.get("finterval")
    return src


FRAME_PICK = re.compile(r"^(?P<file>.+?)\[(?P<k>\d+)\]$")


def _list_source(items: Sequence, base: Path | None, channel: int | None) -> FrameSource:
    """Frames picked from several files, in the order given: ``"file"`` (every frame of it) or
    ``"file[k]"`` (its frame k, 0-based). Relative names are taken inside ``base``. For series
    split over files, e.g. the EMBL stacks that share their first frame."""
    if not items:
        raise TrackerInputError(f"{base or '.'}: empty list of frames")
    picks = []  # (source, frame index)
    for item in items:
        s = str(item)
        m = FRAME_PICK.match(s)
        name, k = (m["file"], int(m["k"])) if m else (s, None)
        path = Path(name)
        if base is not None and not path.is_absolute():
            path = Path(base) / path
        src = open_frames(path, channel=channel)
        if k is None:
            picks.extend((src, i) for i in range(len(src)))
        elif k >= len(src):
            raise TrackerInputError(f"{path}: frame {k} requested, the file holds {len(src)}")
        else:
            picks.append((src, k))
    names = [src.names[i] for src, i in picks]
    parent = Path(base) if base is not None else Path(str(items[0])).parent
    out = FrameSource(parent, "list", names, lambda j: picks[j][0]._read(picks[j][1]))
    out.meta = {"frames": [str(x) for x in items]}
    return out


def open_frames(input, channel: int | None = None, base=None) -> FrameSource:
    """Open a folder, a (multi-page) TIFF or a single image as a :class:`FrameSource`; a list
    or tuple picks frames from several files (``"file"`` or ``"file[k]"``, relative to
    ``base``; see :func:`_list_source`)."""
    if isinstance(input, (list, tuple)):
        return _list_source(input, Path(base) if base is not None else None, channel)
    path = Path(input)
    if base is not None and not path.is_absolute():
        path = Path(base) / path
    if not path.exists():
        raise TrackerInputError(f"{path}: no such file or folder")
    if path.is_dir():
        return _folder_source(path)
    suf = path.suffix.lower()
    if suf in (".tif", ".tiff"):
        return _stack_source(path, channel)
    if suf in IMAGE_EXTENSIONS:
        return FrameSource(path, "image", [str(path)], lambda i: _read_any_image(path))
    raise TrackerInputError(f"{path}: not a folder or an image file ({', '.join(IMAGE_EXTENSIONS)})")


def read_times(path, names: Sequence[str] | None = None) -> np.ndarray:
    """Frame times in minutes from a small CSV.

    The CSV needs a header with one time column: ``time`` or ``time_min`` (minutes),
    ``time_h`` (hours) or ``time_s`` (seconds). With a ``file`` column and ``names`` given, rows
    are matched to the frames by file name; otherwise rows are taken in order and their number
    must equal the number of frames. Times must be finite and strictly increasing.
    """
    path = Path(path)
    try:
        with open(path, newline="") as fh:
            rows = [r for r in csv.DictReader(fh)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise TrackerInputError(f"{path}: cannot read times CSV ({e})") from e
    if not rows:
        raise TrackerInputError(f"{path}: times CSV has no rows")
    header = {k.strip().lower(): k for k in rows[0] if k is not None}
    col = next((c for c in TIME_COLUMNS if c in header), None)
    if col is None:
        raise TrackerInputError(f"{path}: times CSV needs a column named one of "
                                f"{', '.join(TIME_COLUMNS)} (found {', '.join(header) or 'none'})")
    scale = TIME_COLUMNS[col]
    try:
        vals = [float(r[header[col]]) * scale for r in rows]
    except (TypeError, ValueError) as e:
        raise TrackerInputError(f"{path}: non-numeric value in column {header[col]} ({e})") from e
    if "file" in header and names is not None:
        by = {Path(r[header["file"]]).name: v for r, v in zip(rows, vals)}
        missing = [n for n in names if Path(n).name not in by]
        if missing:
            raise TrackerInputError(f"{path}: no time for frame file {missing[0]}")
        vals = [by[Path(n).name] for n in names]
    elif names is not None and len(vals) != len(names):
        raise TrackerInputError(f"{path}: {len(vals)} times for {len(names)} frames")
    t = np.asarray(vals, float)
    check_times(t, str(path))
    return t


def check_times(t: np.ndarray, what: str) -> None:
    if not np.isfinite(t).all():
        raise TrackerInputError(f"{what}: frame times must be finite")
    if len(t) > 1 and np.any(np.diff(t) <= 0):
        k = int(np.flatnonzero(np.diff(t) <= 0)[0])
        raise TrackerInputError(f"{what}: frame times must increase (time {k + 1} = {t[k + 1]:g} "
                                f"after {t[k]:g})")


# ---------------------------------------------------------------------------------- ImageJ ROIs
_ROI_TYPES = {0: "polygon", 1: "rect", 2: "oval", 3: "line", 4: "freeline", 5: "polyline",
              7: "freehand", 8: "traced", 10: "point"}


def _parse_roi(b: bytes):
    if b[:4] != b"Iout":
        raise ValueError("not an ImageJ ROI (missing 'Iout' magic)")
    version = struct.unpack(">h", b[4:6])[0]
    rtype = b[6]
    top, left, bottom, right, n = struct.unpack(">5h", b[8:18])
    options = struct.unpack(">h", b[50:52])[0]
    shape_size = struct.unpack(">i", b[36:40])[0]
    if shape_size > 0:
        raise ValueError("composite (shape) ROIs are not supported")
    name = _ROI_TYPES.get(rtype, str(rtype))
    if name == "rect":
        return name, np.array([[left, top], [right, top], [right, bottom], [left, bottom]], float)
    if name == "oval":
        cx, cy = (left + right) / 2, (top + bottom) / 2
        th = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        return name, np.column_stack([cx + (right - left) / 2 * np.cos(th),
                                      cy + (bottom - top) / 2 * np.sin(th)])
    if options & 128 and version >= 222:  # sub-pixel resolution: float coordinates follow
        base = 64 + 4 * n
        xs = np.frombuffer(b[base:base + 4 * n], ">f4").astype(float)
        ys = np.frombuffer(b[base + 4 * n:base + 8 * n], ">f4").astype(float)
    else:
        xs = np.frombuffer(b[64:64 + 2 * n], ">i2").astype(float) + left
        ys = np.frombuffer(b[64 + 2 * n:64 + 4 * n], ">i2").astype(float) + top
    return name, np.column_stack([xs, ys])


def read_imagej_rois(path) -> list[tuple[str, np.ndarray]]:
    """ROIs stored in an ImageJ TIFF's metadata ('ROI' and 'Overlays'), as (type, (n, 2) array
    of (x, y) px) - e.g. the lesion ROI the EMBL tool stores in its output movie."""
    import tifffile

    with tifffile.TiffFile(path) as tf:
        md = tf.imagej_metadata or {}
    blobs = []
    for key in ("ROI", "Overlays"):
        v = md.get(key)
        if isinstance(v, bytes):
            blobs.append(v)
        elif isinstance(v, (list, tuple)):
            blobs.extend(x for x in v if isinstance(x, bytes))
    return [_parse_roi(b) for b in blobs]


# ---------------------------------------------------------------------------------- output
@contextmanager
def staging_dir(out_dir, overwrite: bool = False):
    """Yield a temporary folder next to ``out_dir``; on success it is renamed to ``out_dir``,
    on any error it is removed, so a folder with the final name is always complete."""
    out = Path(out_dir).absolute()
    if out.exists() and not out.is_dir():
        raise TrackerInputError(f"{out}: exists and is not a folder")
    if out.exists() and any(out.iterdir()) and not overwrite:
        raise TrackerInputError(f"{out}: output folder exists and is not empty "
                                "(use overwrite=True / --force to replace it)")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes it private; the result is an ordinary folder
    try:
        yield tmp
        if out.exists():
            old = out.parent / f".{out.name}.old-{os.getpid()}"
            os.replace(out, old)
            os.replace(tmp, out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def write_frame_folder(images, folder, times=None, prefix: str = "frame_", ext: str = ".tif") -> Path:
    """Write frames as single images (``frame_0000.tif``, ...) plus ``times.csv`` (minutes) if
    ``times`` is given - the folder layout :func:`open_frames` reads. Used by tests and the
    benchmark to feed rendered frames through the file path of the tracker."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    names = []
    for i, im in enumerate(images):
        name = f"{prefix}{i:04d}{ext}"
        if ext in (".tif", ".tiff"):
            import tifffile

            tifffile.imwrite(folder / name, np.asarray(im))
        else:
            import imageio.v3 as iio

            iio.imwrite(folder / name, np.asarray(im))
        names.append(name)
    if times is not None:
        with open(folder / "times.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["file", "time_min"])
            for n, t in zip(names, times):
                w.writerow([n, f"{float(t):.6g}"])
    return folder
