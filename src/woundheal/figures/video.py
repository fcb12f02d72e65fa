"""Videos S1-S6 of the paper rendered from trajectories (docs/pipeline.md, "Videos").

A video is a row (or grid) of *panels*, one trajectory each, played on a common clock: at video
time t every panel shows its last recorded frame at or before t (a run that closed or stopped
earlier holds its last frame and says so). Each frame draws

- the cells as polygons coloured by their mode (``cell_mode``: bulk grey, crawling orange,
  purse-string blue);
- the wound (the holes' loops, ``wound_loop_vertex``) filled in a light colour with its outline;
- the purse-string cable: the wound edges owned by purse-string cells, as a thick red line;
- where the trajectory stored substrate displacements and the video asks for them, the traction
  field (cell on substrate, Pa; :func:`woundheal.observables.traction_field`, the paper's grid
  method) as arrows on a coarse grid, one fixed arrow scale per video, with a key;
- the time since wounding in minutes.

The split: :func:`panel_frame` extracts one frame's drawing data (pure numpy, no matplotlib);
:class:`PanelArtists` creates one panel's matplotlib artists once and updates them in place
(fixed axis limits, no re-layout, so a frame costs one Agg draw); :func:`render_video` plays the
panels through a writer, :func:`video_writer`: MP4 (H.264) through the ``ffmpeg`` binary when
one is found (:func:`find_ffmpeg`), otherwise an animated GIF through Pillow. Output goes to a
temporary name and is renamed (:func:`woundheal.io.atomic.atomic_write`).

Frames are subsampled to at most ``max_frames`` video frames (150 by default, at 12 fps: 12.5 s
of video) spread evenly over the longest panel's duration.

Which runs a video shows, and its workflow job: :mod:`woundheal.pipeline.videos`.
"""
from __future__ import annotations

import logging
import math
import shutil
import time as _time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

__all__ = ["MODE_COLOURS", "MODE_NAMES", "find_ffmpeg", "video_format", "PanelSpec",
           "panel_frame", "traction_arrows", "video_times", "PanelArtists", "video_writer",
           "render_video"]

log = logging.getLogger("woundheal.video")

BULK, CRAWL, PS = 0, 1, 2  # cell_mode codes (docs/trajectory-format.md)
#: face colour per cell_mode code
MODE_COLOURS = {BULK: "#d5d5d5", CRAWL: "#f0a04b", PS: "#5b8fd1"}
MODE_NAMES = {BULK: "bulk", CRAWL: "crawling", PS: "purse-string"}
MIN_WIDTH_IN = 6.4  # figure width floor (inches)
CABLE_COLOUR = "#c0262d"
WOUND_FACE = "#fff3e8"
EDGE_COLOUR = "#4d4d4d"
ARROW_COLOUR = "#1a1a1a"


# ============================================================================ encoder
def find_ffmpeg() -> str | None:
    """Path of an ffmpeg binary: on PATH, else the one shipped by the ``imageio-ffmpeg`` package
    if installed; None if there is none (videos are then written as GIF)."""
    exe = shutil.which("ffmpeg")
    if exe:
        return exe
    try:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()
    except Exception:  # noqa: BLE001 - not installed, or its binary is missing
        return None


def video_format(requested: str = "auto") -> str:
    """File extension of the videos: ``mp4`` or ``gif``; ``auto`` = mp4 if ffmpeg is found."""
    if requested not in ("auto", "mp4", "gif"):
        raise ValueError(f"video format must be auto, mp4 or gif, got {requested!r}")
    if requested == "auto":
        return "mp4" if find_ffmpeg() else "gif"
    return requested


# ============================================================================ frame data
@dataclass
class PanelSpec:
    """One panel of a video: a trajectory (path or Dataset) and its label."""

    trajectory: object
    label: str = ""
    source: str = ""  # where it comes from (e.g. "fig1/CF k_p=4.0, run r183f5a6ae2 rep0")
    extra: dict = field(default_factory=dict)


def _loop_segments(slots, start):
    """(from_slot, to_slot) of every wound edge: consecutive loop entries, each loop closed."""
    nxt = np.arange(1, slots.size + 1)
    for a, b in zip(start[:-1], start[1:]):
        if b > a:
            nxt[b - 1] = a
    return slots, slots[nxt[: slots.size]] if slots.size else slots


def panel_frame(f, t: int) -> dict:
    """Drawing data of frame ``t`` of a trajectory's :class:`~woundheal.observables.Frames`.

    Returns ``cells`` (list of (n_i, 2) arrays, um, one per cell: empty for a cell with fewer
    than 3 vertices), ``mode`` (cell_mode codes), ``wound`` (list of (n, 2) loop arrays, um),
    ``cable`` ((S, 2, 2) wound-edge segments owned by purse-string cells, um) and ``time``
    (min)."""
    vx, vy = f.vx[t], f.vy[t]
    cv = f.cv[t]
    mode = f.mode[t]
    cells = []
    for c in range(cv.shape[0]):
        s = cv[c][cv[c] >= 0]
        cells.append(np.column_stack([vx[s], vy[s]]) if s.size >= 3 else np.zeros((0, 2)))
    slots, start = f.wound_loops[t]
    wound = [np.column_stack([vx[slots[a:b]], vy[slots[a:b]]])
             for a, b in zip(start[:-1], start[1:]) if b - a >= 3]
    cable = np.zeros((0, 2, 2))
    if slots.size:
        a, b = _loop_segments(slots, start)
        owner = np.asarray(f.wound_owner[t])
        ok = owner >= 0
        ps = np.zeros(slots.size, bool)
        ps[ok] = mode[owner[ok]] == PS
        if ps.any():
            cable = np.stack([np.column_stack([vx[a[ps]], vy[a[ps]]]),
                              np.column_stack([vx[b[ps]], vy[b[ps]]])], axis=1)
    return dict(cells=cells, mode=mode, wound=wound, cable=cable, time=float(f.time[t]))


def traction_arrows(f, t: int, spacing: float = 3.0, window=None) -> dict | None:
    """Traction field (Pa, cell on substrate) at the last stored substrate frame at or before
    frame ``t``, block-averaged onto a grid of ``spacing`` um: ``x``, ``y``, ``tx``, ``ty`` (1-D
    arrays) and ``time`` (min) of the substrate frame. ``window`` = (x0, x1, y0, y1) keeps the
    arrows inside it. None if the trajectory has no substrate frame up to ``t``."""
    from ..observables import traction_field

    if not f.has_substrate:
        return None
    sf = np.asarray(f.substrate_frames)
    k = np.nonzero(sf <= t)[0]
    if k.size == 0:
        return None
    ts = float(f.time[sf[k[-1]]])
    tf = traction_field(f, time=[ts])
    h = float(tf.attrs.get("grid_spacing_um", 1.0))
    b = max(1, int(round(spacing / h)))
    x = tf["x"].values
    y = tf["y"].values
    tx = np.nan_to_num(tf["Tx"].values[0])
    ty = np.nan_to_num(tf["Ty"].values[0])
    ny, nx = (tx.shape[0] // b) * b, (tx.shape[1] // b) * b

    def block(a):
        return a[:ny, :nx].reshape(ny // b, b, nx // b, b).mean(axis=(1, 3))

    gx = x[:nx].reshape(-1, b).mean(axis=1)
    gy = y[:ny].reshape(-1, b).mean(axis=1)
    X, Y = np.meshgrid(gx, gy)
    out = dict(x=X.ravel(), y=Y.ravel(), tx=block(tx).ravel(), ty=block(ty).ravel(), time=ts)
    if window is not None:
        x0, x1, y0, y1 = window
        keep = (out["x"] >= x0) & (out["x"] <= x1) & (out["y"] >= y0) & (out["y"] <= y1)
        out.update({k2: out[k2][keep] for k2 in ("x", "y", "tx", "ty")})
    return out


def video_times(end_times: Sequence[float], n_frames: Sequence[int], max_frames: int = 150) -> np.ndarray:
    """Video clock (min): evenly spaced from 0 to the longest panel's end, with as many frames as
    the longest-recorded panel has, at most ``max_frames`` (at least 1)."""
    t_end = max([float(t) for t in end_times if np.isfinite(t)] or [0.0])
    n = max(1, min(int(max_frames), max([int(k) for k in n_frames] or [1])))
    return np.linspace(0.0, t_end, n) if n > 1 else np.zeros(1)


def _frame_at(time, t):
    """Index of the last recorded frame at or before video time t (min)."""
    return int(np.clip(np.searchsorted(time, t + 1e-9, side="right") - 1, 0, time.size - 1))


# ============================================================================ artists
class PanelArtists:
    """One panel's matplotlib artists, created once and updated per frame."""

    def __init__(self, ax, n_cells: int, label: str, window, arrows: bool, arrow_scale: float,
                 arrow_length: float):
        from matplotlib.collections import LineCollection, PolyCollection

        self.ax = ax
        x0, x1, y0, y1 = window
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_facecolor("white")
        ax.set_title(label, fontsize=10)
        self.wound = PolyCollection([], facecolors=WOUND_FACE, edgecolors="black", linewidths=0.8,
                                    zorder=1)
        self.cells = PolyCollection([np.zeros((0, 2))] * n_cells, edgecolors=EDGE_COLOUR,
                                    linewidths=0.4, zorder=2)
        self.cable = LineCollection([], colors=CABLE_COLOUR, linewidths=2.4, capstyle="round",
                                    zorder=4)
        ax.add_collection(self.wound)
        ax.add_collection(self.cells)
        ax.add_collection(self.cable)
        self.status = ax.text(0.02, 0.02, "", transform=ax.transAxes, fontsize=8, zorder=6,
                              bbox=dict(facecolor="white", alpha=0.75, edgecolor="none", pad=1.5))
        self.quiver = None
        self._qxy = None
        self.arrow_scale = arrow_scale
        self.arrow_length = arrow_length
        self.want_arrows = arrows
        self.colours = {k: _rgba(c) for k, c in MODE_COLOURS.items()}

    def update(self, data: dict, status: str = "", arrows: dict | None = None):
        self.cells.set_verts(data["cells"])
        rgba = np.array([self.colours.get(int(m), self.colours[BULK]) for m in data["mode"]])
        self.cells.set_facecolors(rgba)
        self.wound.set_verts(data["wound"])
        self.cable.set_segments(list(data["cable"]))
        self.status.set_text(status)
        if self.want_arrows and arrows is not None and arrows["x"].size:
            self._update_arrows(arrows)

    def _update_arrows(self, a):
        mag = np.hypot(a["tx"], a["ty"])
        # arrows below 5 % of the reference traction are hidden (masked): the field is mostly
        # near zero away from the cells, and a forest of dots hides the tissue
        mask = mag < 0.05 * self.arrow_scale
        u = np.ma.masked_array(a["tx"], mask)
        v = np.ma.masked_array(a["ty"], mask)
        xy = (a["x"].size, float(a["x"][0]), float(a["y"][0]))
        if self.quiver is None or xy != self._qxy:
            if self.quiver is not None:
                self.quiver.remove()
            # scale: a traction of arrow_scale Pa is an arrow of arrow_length um
            self.quiver = self.ax.quiver(a["x"], a["y"], u, v, color=ARROW_COLOUR, angles="xy",
                                         scale_units="xy", scale=self.arrow_scale / self.arrow_length,
                                         width=0.004, headwidth=3.5, headlength=4, minlength=0,
                                         zorder=5)
            self._qxy = xy
        else:
            self.quiver.set_UVC(u, v)


def _rgba(c):
    from matplotlib.colors import to_rgba

    return to_rgba(c)


# ============================================================================ writers
class _GifWriter:
    """Collects RGB frames and saves an animated GIF with Pillow (the fallback encoder)."""

    def __init__(self, fig, out, fps, dpi):
        self.fig, self.out, self.fps, self.dpi = fig, Path(out), fps, dpi
        self.frames = []

    def grab(self):
        from PIL import Image

        self.fig.canvas.draw()
        buf = np.asarray(self.fig.canvas.buffer_rgba())
        # an adaptive palette per frame; the cell colours are few, so quantising loses nothing
        self.frames.append(Image.fromarray(buf[..., :3].copy()).quantize(colors=64))

    def finish(self):
        if not self.frames:
            raise ValueError("no frames to write")
        self.frames[0].save(self.out, format="GIF", save_all=True, append_images=self.frames[1:],
                            duration=max(20, int(round(1000.0 / self.fps))), loop=0, optimize=False)


class _FFMpegPipe:
    """Pipes raw RGBA frames into ffmpeg, which encodes H.264 MP4 (yuv420p, even dimensions)."""

    def __init__(self, fig, out, fps, dpi, exe, title=""):
        import subprocess

        self.fig = fig
        fig.canvas.draw()
        w, h = fig.canvas.get_width_height()
        self.size = (w, h)
        cmd = [exe, "-y", "-loglevel", "error", "-f", "rawvideo", "-vcodec", "rawvideo",
               "-s", f"{w}x{h}", "-pix_fmt", "rgba", "-r", str(fps), "-i", "-",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-vcodec", "libx264", "-pix_fmt", "yuv420p",
               "-crf", "20", "-preset", "medium", "-movflags", "+faststart"]
        if title:
            cmd += ["-metadata", f"title={title}"]
        cmd += ["-f", "mp4", str(out)]
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE)

    def grab(self):
        self.fig.canvas.draw()
        w, h = self.fig.canvas.get_width_height()
        if (w, h) != self.size:
            raise RuntimeError(f"figure size changed during the video: {self.size} -> {(w, h)}")
        self.proc.stdin.write(bytes(self.fig.canvas.buffer_rgba()))

    def finish(self):
        _, err = self.proc.communicate()
        if self.proc.returncode != 0:
            msg = err.decode(errors="replace")[-2000:]
            raise RuntimeError(f"ffmpeg failed ({self.proc.returncode}): {msg}")

    def abort(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def video_writer(fig, out, fps: float = 12, dpi: int = 100, title: str = ""):
    """A frame writer for ``out`` chosen by its extension: ``.mp4`` through ffmpeg (raises if
    there is no ffmpeg), ``.gif`` through Pillow. Methods ``grab()`` (the figure's current
    state as the next frame) and ``finish()``."""
    out = Path(out)
    if out.suffix.lower() == ".gif":
        return _GifWriter(fig, out, fps, dpi)
    if out.suffix.lower() == ".mp4":
        exe = find_ffmpeg()
        if exe is None:
            raise RuntimeError("no ffmpeg found for an MP4 video (install ffmpeg, or "
                               "imageio-ffmpeg, or write a .gif)")
        return _FFMpegPipe(fig, out, fps, dpi, exe, title)
    raise ValueError(f"{out}: video files are .mp4 or .gif")


# ============================================================================ rendering
def _load(traj, tractions: bool):
    """A trajectory as a loaded Dataset; without tractions the node displacements (the bulk of
    a run that stored them every frame: about 200 kB per frame at N = 150) are not read."""
    import xarray as xr

    from ..observables import open_trajectory

    if tractions or not isinstance(traj, (str, Path)):
        return open_trajectory(traj)
    with xr.open_dataset(traj) as ds:
        return ds.drop_vars(["node_ux", "node_uy"], errors="ignore").load()


def _window(f, view_radii):
    """Square (x0, x1, y0, y1) centred on the initial wound: ``view_radii`` times the largest
    wound-vertex distance from its centroid; None or 0 = the whole tissue."""
    vx, vy = f.vx[0], f.vy[0]
    ok = np.isfinite(vx) & np.isfinite(vy)
    if view_radii:
        lx, ly, _ = f.loop_xy(0)
        if lx.size >= 3:
            cx, cy = float(f.ds["wound_centroid_x"].values[0]), float(f.ds["wound_centroid_y"].values[0])
            return cx, cy, float(view_radii) * float(np.max(np.hypot(lx - cx, ly - cy)))
    x0, x1, y0, y1 = vx[ok].min(), vx[ok].max(), vy[ok].min(), vy[ok].max()
    return 0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.52 * max(x1 - x0, y1 - y0)


def _status(f, t_video):
    """A panel's status line at video time ``t_video`` (min): A/A(0), or how its run ended."""
    tc = f.closure["tc"]
    if np.isfinite(tc) and t_video >= tc - 1e-9:
        return f"closed at {tc:.1f} min"
    if f.area is None or not f.area[0] > 0:
        return ""
    if t_video > f.time[-1] + 1e-9:
        return f"run ended at {f.time[-1]:.1f} min (A = {f.area[-1] / f.area[0]:.0%} of A(0))"
    return f"A/A(0) = {f.area[_frame_at(f.time, t_video)] / f.area[0]:.2f}"


def render_video(panels: Sequence[PanelSpec], out, title: str = "", columns: int | None = None,
                 fps: float = 12, max_frames: int = 150, dpi: int = 100, panel_size: float = 4.0,
                 tractions: bool = True, view_radii: float | None = 2.5, arrow_spacing: float = 3.0,
                 log_every: int = 25) -> Path:
    """Render a video of ``panels`` (trajectories with geometry) to ``out`` (.mp4 or .gif).

    ``columns``: panels per row (default all in one row); ``panel_size`` (inches) x ``dpi`` =
    pixels per panel; ``tractions``: draw traction arrows for panels whose trajectory stored
    substrate displacements; ``view_radii``: half-width of the (common, square) view in units of
    the largest initial wound radius (None/0: the whole tissue); ``arrow_spacing``: um between
    arrows. An ``.mp4`` without an ffmpeg binary falls back to a GIF beside it (same stem,
    ``.gif``; logged). Returns the path written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    from ..io.atomic import atomic_write
    from ..observables import frames

    out = Path(out)
    if out.suffix.lower() == ".mp4" and find_ffmpeg() is None:
        out = out.with_suffix(".gif")
        log.warning("no ffmpeg found: writing a GIF instead, %s", out)
    t_start = _time.perf_counter()
    opened = []
    for p in panels:
        ds = _load(p.trajectory, tractions)
        if int(ds.attrs.get("failed", 0)) or "time" not in ds:
            # a failed run's record (woundheal.pipeline.runs.failed_run) has no frames
            opened.append((p, None, f"run failed:\n{ds.attrs.get('error_type', '')}"))
            log.warning("panel %r: the run failed (%s: %s)", p.label, ds.attrs.get("error_type", ""),
                        str(ds.attrs.get("error", ""))[:200])
            continue
        f = frames(ds)
        if not f.has_geometry:
            raise ValueError(f"panel {p.label!r} ({p.source or 'trajectory'}): no per-frame geometry "
                             "(the run was simulated with output_geometry false)")
        opened.append((p, f, ""))
    live = [f for _, f, _ in opened if f is not None]
    if not live:
        raise ValueError("no panel has a trajectory to draw (every run failed)")
    clock = video_times([f.time[-1] for f in live], [f.n_frames for f in live], max_frames)
    # one square view size for every panel (equal scale), each centred on its own wound
    centres = [_window(f, view_radii) if f is not None else None for _, f, _ in opened]
    half = max(c[2] for c in centres if c is not None)
    windows = [(c[0] - half, c[0] + half, c[1] - half, c[1] + half) if c else (-half, half, -half, half)
               for c in centres]
    # frame data and tractions first: the arrow scale is one per video (the 99th percentile of
    # the block-averaged traction magnitude over every drawn frame)
    plan = []
    for (p, f, _), win in zip(opened, windows):
        if f is None:
            plan.append(None)
            continue
        idx = [_frame_at(f.time, t) for t in clock]
        arrows = {}
        if tractions and f.has_substrate:
            for i in sorted(set(idx)):
                arrows[i] = traction_arrows(f, i, arrow_spacing, win)
        plan.append((idx, arrows))
    mags = [np.hypot(a["tx"], a["ty"]) for pl in plan if pl for a in pl[1].values() if a is not None]
    mags = np.concatenate(mags) if mags else np.zeros(0)
    arrow_scale = float(np.percentile(mags, 99)) if mags.size and np.any(mags > 0) else 0.0
    arrow_scale = _nice(arrow_scale) if arrow_scale > 0 else 0.0
    log.info("video %s: %d panels, %d frames (0-%.1f min), tractions %s, prepared in %.1f s",
             out.name, len(panels), clock.size, clock[-1],
             f"{arrow_scale:g} Pa reference" if arrow_scale else "not drawn",
             _time.perf_counter() - t_start)

    n = len(panels)
    ncol = max(1, min(int(columns or n), n))
    nrow = math.ceil(n / ncol)
    n_handles = 5 + bool(arrow_scale)
    # at least 6.4 inches wide, so that the title and the legend fit above and below one panel
    width = max(ncol * panel_size, MIN_WIDTH_IN)
    per_row = max(1, min(n_handles, int(width / 1.9)))
    head, foot = 0.45, 0.25 * math.ceil(n_handles / per_row) + 0.1  # inches: title + clock, legend
    w_px = _even(width * dpi)
    h_px = _even((nrow * panel_size + head + foot) * dpi)
    fig = plt.figure(figsize=(w_px / dpi, h_px / dpi), dpi=dpi)
    H, W = h_px / dpi, w_px / dpi
    x_margin = 0.5 * (W - ncol * panel_size)
    artists = []
    for k, ((p, f, why), win) in enumerate(zip(opened, windows)):
        r, c = divmod(k, ncol)
        ax = fig.add_axes([(x_margin + (c + 0.02) * panel_size) / W,
                           (H - head - (r + 1) * panel_size + 0.02 * panel_size) / H,
                           0.96 * panel_size / W, 0.88 * panel_size / H])
        if f is None:
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(p.label, fontsize=10)
            ax.text(0.5, 0.5, why, ha="center", va="center", transform=ax.transAxes, fontsize=9)
            artists.append(None)
            continue
        artists.append(PanelArtists(ax, f.n_cells, p.label, win, bool(arrow_scale and plan[k][1]),
                                    arrow_scale, 1.5 * arrow_spacing))
    clock_text = fig.text(0.5, 1 - 0.72 * head / H, "", ha="center", va="center", fontsize=11)
    if title:
        fig.text(0.5, 1 - 0.28 * head / H, title, ha="center", va="center", fontsize=11,
                 fontweight="bold")
    handles = [Patch(facecolor=MODE_COLOURS[m], edgecolor=EDGE_COLOUR, label=MODE_NAMES[m])
               for m in (BULK, CRAWL, PS)]
    handles += [Line2D([], [], color=CABLE_COLOUR, lw=2.4, label="purse-string cable"),
                Patch(facecolor=WOUND_FACE, edgecolor="black", label="wound")]
    if arrow_scale:
        handles.append(Line2D([], [], color=ARROW_COLOUR, marker=r"$\rightarrow$", lw=0, markersize=12,
                              label=f"traction ({arrow_scale:g} Pa = {1.5 * arrow_spacing:g} um)"))
    fig.legend(handles=handles, loc="lower center", ncol=per_row, frameon=False, fontsize=8,
               bbox_to_anchor=(0.5, 0.0), borderaxespad=0.2, handlelength=1.5, columnspacing=1.0)

    def write(tmp):
        writer = video_writer(fig, tmp, fps, dpi, title)
        try:
            t0 = _time.perf_counter()
            for j, tv in enumerate(clock):
                for (p, f, _), art, pl in zip(opened, artists, plan):
                    if art is None:
                        continue
                    i = pl[0][j]
                    art.update(panel_frame(f, i), _status(f, tv), pl[1].get(i))
                clock_text.set_text(f"t = {tv:5.1f} min")
                writer.grab()
                if log_every and ((j + 1) % log_every == 0 or j + 1 == clock.size):
                    el = _time.perf_counter() - t0
                    log.info("  frame %d/%d (t = %.1f min), %.1f s, %.0f ms/frame", j + 1, clock.size,
                             tv, el, 1e3 * el / (j + 1))
            writer.finish()
        except BaseException:
            if hasattr(writer, "abort"):
                writer.abort()
            raise

    try:
        atomic_write(out, write)
    finally:
        plt.close(fig)
    log.info("wrote %s (%d frames, %.0f kB) in %.1f s", out, clock.size, out.stat().st_size / 1e3,
             _time.perf_counter() - t_start)
    return out


def _even(px: float) -> int:
    n = int(round(px))
    return n + (n % 2)


def _nice(x: float) -> float:
    """x rounded to 1, 2 or 5 times a power of ten (an arrow key that reads well)."""
    e = math.floor(math.log10(x))
    m = x / 10 ** e
    m = 1 if m < 1.5 else 2 if m < 3.5 else 5 if m < 7.5 else 10
    return float(m * 10 ** e)
