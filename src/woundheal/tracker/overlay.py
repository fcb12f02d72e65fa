"""Pictures for a person to check the tracker: mask outlines on frames, a contact sheet, and the
area-vs-time plot. Matplotlib is used through its Agg canvas directly (no pyplot, no global
backend switch), so this works headless and does not disturb an interactive session.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

__all__ = ["overlay_rgb", "thumbnail", "thumbnail_overlay", "save_png", "plot_area", "save_montage"]

WOUND_RGB = (255, 40, 40)
OPEN_RGB = (0, 170, 255)
INVALID_RGB = (90, 0, 140)


def _stretch(img: np.ndarray) -> np.ndarray:
    g = np.asarray(img, np.float32)
    lo, hi = np.percentile(g, [0.5, 99.5])
    if hi <= lo:
        hi = lo + 1.0
    return np.clip((g - lo) / (hi - lo), 0, 1)


def _outline(mask: np.ndarray, width: int) -> np.ndarray:
    inner = mask & ~ndi.binary_erosion(mask, border_value=1)
    if width > 1:
        inner = ndi.binary_dilation(inner, iterations=width - 1)
    return inner


def overlay_rgb(img: np.ndarray, wound: np.ndarray, open_mask: np.ndarray | None = None,
                valid: np.ndarray | None = None, width: int | None = None) -> np.ndarray:
    """uint8 RGB of the contrast-stretched frame with the wound outlined in red (and faintly
    tinted), other open regions outlined thinly in blue, and invalid pixels tinted purple.
    ``width``: outline width in px (default scales with the frame, 1 px per 600 px)."""
    g = _stretch(img)
    rgb = np.repeat(g[..., None], 3, axis=2)
    w = width or max(1, int(round(max(g.shape) / 600)))
    if valid is not None and not valid.all():
        rgb[~valid] = 0.6 * rgb[~valid] + 0.4 * np.array(INVALID_RGB) / 255
    if wound.any():
        rgb[wound] = 0.85 * rgb[wound] + 0.15 * np.array([1.0, 0.9, 0.2])
    if open_mask is not None:
        other = open_mask & ~wound
        if other.any():
            rgb[_outline(other, max(1, w // 2))] = np.array(OPEN_RGB) / 255
    if wound.any():
        rgb[_outline(wound, w)] = np.array(WOUND_RGB) / 255
    return (rgb * 255 + 0.5).astype(np.uint8)


def thumbnail(rgb: np.ndarray, max_side: int = 400) -> np.ndarray:
    """Block-averaged downscale of an RGB image to at most ``max_side`` px."""
    f = int(np.ceil(max(rgb.shape[:2]) / max_side))
    if f <= 1:
        return rgb
    ny, nx = (rgb.shape[0] // f) * f, (rgb.shape[1] // f) * f
    a = rgb[:ny, :nx].astype(np.float32).reshape(ny // f, f, nx // f, f, 3).mean(axis=(1, 3))
    return (a + 0.5).astype(np.uint8)


def thumbnail_overlay(img, wound, open_mask=None, valid=None, max_side: int = 320) -> np.ndarray:
    """Overlay drawn at thumbnail scale (outlines stay crisp, unlike a downscaled overlay):
    the frame is block-averaged, masks are downscaled by majority vote."""
    f = int(np.ceil(max(img.shape) / max_side))
    if f <= 1:
        return overlay_rgb(img, wound, open_mask, valid, width=1)
    ny, nx = (img.shape[0] // f) * f, (img.shape[1] // f) * f

    def down(a, majority=True):
        b = a[:ny, :nx].astype(np.float32).reshape(ny // f, f, nx // f, f).mean(axis=(1, 3))
        return b >= 0.5 if majority else b

    return overlay_rgb(down(img, False), down(wound), None if open_mask is None else down(open_mask),
                       None if valid is None else down(valid), width=1)


def save_png(path, rgb: np.ndarray) -> None:
    import imageio.v3 as iio

    iio.imwrite(path, rgb, extension=".png")


def _figure(w, h):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w, h), dpi=100)
    FigureCanvasAgg(fig)
    return fig


def save_montage(path, thumbs, titles, ncols: int = 4) -> None:
    """Contact sheet of overlay thumbnails with a title each."""
    n = len(thumbs)
    ncols = min(ncols, n)
    nrows = int(np.ceil(n / ncols))
    h0, w0 = thumbs[0].shape[:2]
    fig = _figure(3.2 * ncols, 3.2 * nrows * h0 / w0 + 0.3 * nrows)
    for k, (th, ti) in enumerate(zip(thumbs, titles)):
        ax = fig.add_subplot(nrows, ncols, k + 1)
        ax.imshow(th)
        ax.set_title(ti, fontsize=8)
        ax.set_axis_off()
    fig.tight_layout()
    fig.savefig(path, format="png")


def plot_area(path, time, area, *, time_label: str, area_label: str, fit=None,
              window=None, title: str = "") -> None:
    """Area vs time (left) and ln-area vs time (right) with the exponential fit and the frames
    it used; ``fit`` is an ExpFit (or None), ``window`` a bool array of fitted frames."""
    t = np.asarray(time, float)
    a = np.asarray(area, float)
    fig = _figure(10, 4)
    ax1 = fig.add_subplot(1, 2, 1)
    ax2 = fig.add_subplot(1, 2, 2)
    sel = np.zeros(len(a), bool) if window is None else np.asarray(window, bool)
    for ax, yv, lab in ((ax1, a, area_label), (ax2, np.log(np.where(a > 0, a, np.nan)), f"ln({area_label})")):
        ax.plot(t, yv, "o-", color="0.6", ms=4, label="measured")
        ax.plot(t[sel], yv[sel], "o", color="C0", ms=5, label="fitted (A in [0.05, 1] A(0))")
        ax.set_xlabel(time_label)
        ax.set_ylabel(lab)
    if fit is not None and np.isfinite(fit.tau) and np.isfinite(fit.A0):
        tt = np.linspace(t.min(), t.max(), 200)
        yy = fit.A0 * np.exp(-tt / fit.tau)
        lab = f"A0 exp(-t/tau), tau = {fit.tau:.3g} +/- {fit.tau_se:.2g}"
        ax1.plot(tt, yy, "-", color="C3", label=lab)
        ax2.plot(tt, np.log(yy), "-", color="C3", label=lab)
    ax1.legend(fontsize=7)
    ax2.legend(fontsize=7)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, format="png")
