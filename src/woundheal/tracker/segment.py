"""Per-frame segmentation of the open (cell-free) region. Pure functions over 2-D arrays.

All lengths here are in **pixels** (the tracker converts to um only when it reports areas).
Images are float arrays of any scale; features are dimensionless.

Method (the reasons are in docs/tracker.md):

1. ``texture_feature``: the scale-normalised gradient magnitude at the texture scale
   ``sigma`` (px), averaged over a Gaussian window ``window * sigma`` and, for transmitted
   light, divided by the local mean intensity over the same window (a local coefficient of
   variation: cells are textured, bare substrate is smooth, and a multiplicative vignette cancels).
2. ``thresholds``: Otsu on log(feature) over the valid pixels gives a robust *core* split; the
   wound *edge* threshold is the midpoint, in the linear feature, of the two class medians - the
   level a windowed feature takes exactly on a straight edge, so the edge is not biased inwards.
3. ``open_mask``: core pixels (opened to cut thin channels between cells), grown by hysteresis
   up to the edge threshold within a band of two windows, small specks removed.
4. ``valid_mask``: padding (constant regions touching the border) and deep vignette corners are
   excluded from both classes.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage as ndi
from skimage import filters

__all__ = ["as_grey", "estimate_noise", "estimate_texture_sigma", "texture_feature",
           "intensity_feature", "intensity_offset", "debris_mask", "refine_boundary", "valid_mask",
           "Thresholds", "thresholds", "open_mask", "dilate", "erode", "opening", "closing",
           "remove_small", "fill_small_holes", "smooth"]


def as_grey(frame: np.ndarray) -> np.ndarray:
    """A 2-D float32 image from grey (Y, X) or colour (Y, X, 3|4) data (Rec. 601 luma;
    alpha dropped). Values keep their original scale (e.g. 0-65535 for 16-bit)."""
    a = np.asarray(frame)
    if a.ndim == 3 and a.shape[-1] in (3, 4):
        a = a[..., :3].astype(np.float32) @ np.array([0.299, 0.587, 0.114], np.float32)
    elif a.ndim != 2:
        raise ValueError(f"expected a 2-D grey or (Y, X, 3|4) colour frame, got shape {a.shape}")
    return np.ascontiguousarray(a, dtype=np.float32)


def smooth(img: np.ndarray, sigma: float) -> np.ndarray:
    """Gaussian smoothing (sigma in px, reflecting borders), float32.

    Up to sigma = 6 px this is the separable filter (truncated at 3 sigma). Wider windows (4-window debris
    levels, big-cell images) are computed on a grid downsampled by f = sigma // 3 (block mean),
    filtered with the remaining sigma and interpolated back bilinearly, which costs ~1/f^2 as
    much and differs from the exact filter by well under 1 % of the signal for these uses.
    """
    g = np.asarray(img, np.float32)
    if sigma <= 6.0:
        # 3 sigma keeps 99.7 % of the weight and a quarter fewer taps than scipy's default 4
        return ndi.gaussian_filter(g, sigma, mode="reflect", truncate=3.0)
    f = int(sigma // 3)
    ny, nx = g.shape
    py, px = (-ny) % f, (-nx) % f
    gp = np.pad(g, ((0, py), (0, px)), mode="reflect") if (py or px) else g
    small = gp.reshape(gp.shape[0] // f, f, gp.shape[1] // f, f).mean(axis=(1, 3))
    # block mean ~ box of variance f^2/12, bilinear upsampling ~ f^2/6 more; remove both
    s_low = np.sqrt(max(sigma**2 - f**2 / 4.0, (0.5 * f) ** 2)) / f
    small = ndi.gaussian_filter(small, s_low, mode="reflect")
    # separable linear interpolation back to the fine pixel centres
    out = _lerp_axis(_lerp_axis(small, ny, f, 0), nx, f, 1)
    return out.astype(np.float32)


def _lerp_axis(a: np.ndarray, n: int, f: int, axis: int) -> np.ndarray:
    pos = np.clip((np.arange(n) + 0.5) / f - 0.5, 0, a.shape[axis] - 1)
    i0 = np.minimum(pos.astype(int), a.shape[axis] - 2) if a.shape[axis] > 1 else np.zeros(n, int)
    w = (pos - i0).astype(np.float32)
    i1 = np.minimum(i0 + 1, a.shape[axis] - 1)
    if axis == 0:
        return a[i0] * (1 - w)[:, None] + a[i1] * w[:, None]
    return a[:, i0] * (1 - w)[None, :] + a[:, i1] * w[None, :]


# Binary morphology. Two flavours: exact Euclidean disks via distance transforms (used where a
# length is reported, e.g. ``edge_offset``), and fast square ("box") structuring elements via
# running sums (``uniform_filter``, O(N) whatever the radius), used for search bands, reach and
# clean-up, where the shape of the neighbourhood does not matter but a 2 Mpx frame needs a
# dozen of them. In both, the image border is not background, so a wound touching the field
# edge is not eroded from it.
def _bbox(mask: np.ndarray, pad: int):
    rows = np.flatnonzero(mask.any(axis=1))
    cols = np.flatnonzero(mask.any(axis=0))
    r0, r1 = max(rows[0] - pad, 0), min(rows[-1] + pad + 1, mask.shape[0])
    c0, c1 = max(cols[0] - pad, 0), min(cols[-1] + pad + 1, mask.shape[1])
    return slice(r0, r1), slice(c0, c1)


def _box_sum(mask: np.ndarray, radius: int) -> np.ndarray:
    return ndi.uniform_filter(mask.astype(np.float32), 2 * radius + 1, mode="nearest")


def dilate(mask: np.ndarray, radius: float, exact: bool = False) -> np.ndarray:
    """Dilation by a disk (``exact``) or a square of half-side ``radius`` px."""
    if radius <= 0 or not mask.any():
        return mask.copy()
    # only the mask's bounding box grown by the radius can change: work on that window
    win = _bbox(mask, int(np.ceil(radius)) + 1)
    out = np.zeros_like(mask)
    if exact:
        out[win] = ndi.distance_transform_edt(~mask[win]) <= radius
    else:
        out[win] = _box_sum(mask[win], int(round(radius))) > 1e-4
    return out


def erode(mask: np.ndarray, radius: float, exact: bool = False) -> np.ndarray:
    """Erosion by a disk (``exact``) or a square of half-side ``radius`` px."""
    if radius <= 0 or not mask.any() or mask.all():
        return mask.copy()
    # a 1 px background ring around the bounding box is nearer than anything beyond it, so the
    # window is exact (except where the box meets the image border, which must not count as
    # background anyway)
    win = _bbox(mask, 1)
    sub = mask[win]
    out = np.zeros_like(mask)
    if sub.all():
        out[win] = True
        return out
    if exact:
        out[win] = ndi.distance_transform_edt(sub) > radius
    else:
        out[win] = _box_sum(sub, int(round(radius))) > 1 - 1e-4
    return out


def opening(mask: np.ndarray, radius: float, exact: bool = False) -> np.ndarray:
    """Removes parts of ``mask`` narrower than 2 ``radius`` px."""
    if radius <= 0:
        return mask.copy()
    return dilate(erode(mask, radius, exact), radius, exact) & mask


def closing(mask: np.ndarray, radius: float, exact: bool = False) -> np.ndarray:
    """Fills gaps in ``mask`` narrower than 2 ``radius`` px."""
    if radius <= 0:
        return mask.copy()
    return erode(dilate(mask, radius, exact), radius, exact) | mask


def remove_small(mask: np.ndarray, min_px: float) -> np.ndarray:
    """Drops 4-connected components of fewer than ``min_px`` pixels."""
    lab, n = ndi.label(mask)
    if n == 0:
        return mask.copy()
    sizes = np.bincount(lab.ravel())
    keep = sizes >= min_px
    keep[0] = False
    return keep[lab]


def fill_small_holes(mask: np.ndarray, max_px: float) -> np.ndarray:
    """Fills holes of ``mask`` (background components not touching the image border) of at
    most ``max_px`` pixels; a background region open to the border is never a hole."""
    lab, n = ndi.label(~mask)
    if n == 0:
        return mask.copy()
    sizes = np.bincount(lab.ravel())
    border = np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]]))
    fill = sizes <= max_px
    fill[border] = False
    fill[0] = False
    return mask | fill[lab]


def estimate_noise(img: np.ndarray, block: int = 32) -> float:
    """Per-pixel noise SD (image units): the 10th percentile over 32x32 blocks of the MAD of
    the normalised second difference. Flat regions (the wound, bare substrate) give the noise
    alone; the percentile keeps textured blocks from inflating it."""
    g = np.asarray(img, np.float64)
    d = (g[:, 2:] - 2.0 * g[:, 1:-1] + g[:, :-2]) / np.sqrt(6.0)
    ny, nx = d.shape[0] // block, d.shape[1] // block
    if ny == 0 or nx == 0:
        return float(1.4826 * np.median(np.abs(d - np.median(d))))
    b = d[: ny * block, : nx * block].reshape(ny, block, nx, block).transpose(0, 2, 1, 3)
    b = b.reshape(ny * nx, -1)
    mad = 1.4826 * np.median(np.abs(b - np.median(b, axis=1, keepdims=True)), axis=1)
    return float(np.percentile(mad, 10))


_LOG_NORM: dict[float, float] = {}


def _log_kernel_energy(s: float) -> float:
    """sum of squares of the scale-normalised LoG kernel s^2 * LoG_s (white-noise gain)."""
    if s not in _LOG_NORM:
        n = int(8 * s) | 1
        d = np.zeros((n, n))
        d[n // 2, n // 2] = 1.0
        _LOG_NORM[s] = float(((s * s * ndi.gaussian_laplace(d, s)) ** 2).sum())
    return _LOG_NORM[s]


def _tiles(shape, max_pixels: int, tile: int = 256):
    """Up to max_pixels / tile^2 tiles (r0, r1, c0, c1) on an even grid over the frame."""
    ny, nx = shape
    if ny * nx <= max_pixels:
        return [(0, ny, 0, nx)]
    k = max(int(np.sqrt(max_pixels / tile**2)), 1)
    t_r, t_c = min(tile, ny), min(tile, nx)
    rows = np.linspace(0, ny - t_r, k).astype(int)
    cols = np.linspace(0, nx - t_c, k).astype(int)
    return [(r, r + t_r, c, c + t_c) for r in rows for c in cols]


def estimate_texture_sigma(img: np.ndarray, sigmas=None, max_pixels: int = 9 * 256 * 256,
                           region: np.ndarray | None = None) -> float:
    """Texture scale (px): the scale of maximal scale-normalised Laplacian-of-Gaussian energy
    (Lindeberg scale selection) after subtracting the energy that pixel noise alone would give.

    The result tracks the grain of the cells (roughly cell diameter / 8 on the data here) and is
    the ``sigma`` of :func:`texture_feature`. Frames above ``max_pixels`` are sampled by a
    3 x 3 grid of 256 px tiles spread over the whole frame.
    ``region`` restricts the energy average (fluorescence: the cell area away from the wound
    edge, whose large intensity step would otherwise pull the estimate to the largest scale).
    The finest local maximum is taken (a rise towards large scales is the wound layout, not
    texture). Returns a value in [1, 12] px; 2 px if no texture rises above the noise.
    """
    g = np.asarray(img, np.float64)
    scale = np.median(np.abs(g)) or 1.0
    g = g / scale
    sigmas = np.geomspace(1.0, 12.0, 8) if sigmas is None else np.asarray(sigmas, float)
    # large frames: a grid of tiles spread over the whole frame (a central crop could be all
    # wound), each filtered with a margin so that tile borders do not add energy
    tiles = _tiles(g.shape, max_pixels)
    if region is not None and region.sum() < 1000:
        region = None
    noise = estimate_noise(g)
    sums = np.zeros(len(sigmas))
    count = 0
    for (r0, r1, c0, c1) in tiles:
        sel = None if region is None else region[r0:r1, c0:c1]
        if sel is not None and not sel.any():
            continue
        for k, s_ in enumerate(sigmas):
            m = int(np.ceil(4 * s_))  # margin: the filter's reach, so tile borders add nothing
            a0, a1 = max(r0 - m, 0), min(r1 + m, g.shape[0])
            b0, b1 = max(c0 - m, 0), min(c1 + m, g.shape[1])
            sub = g[a0:a1, b0:b1]
            resp = ((s_ * s_ * ndi.gaussian_laplace(sub, s_)) ** 2)[r0 - a0:r1 - a0, c0 - b0:c1 - b0]
            sums[k] += float(resp[sel].sum() if sel is not None else resp.sum())
        count += int(sel.sum()) if sel is not None else (r1 - r0) * (c1 - c0)
    energy = []
    for k, s_ in enumerate(sigmas):
        energy.append(sums[k] / max(count, 1) - noise**2 * _log_kernel_energy(float(s_)))
    energy = np.array(energy)
    # scales beyond min(shape) / 40 would make the window a sizeable part of the frame, where
    # the wound itself (a smooth blob) rather than the cells' grain dominates the energy
    ok = sigmas <= max(min(g.shape) / 40.0, sigmas[0])
    sigmas, energy = sigmas[ok], energy[ok]
    if not np.any(energy > 0):
        return 2.0
    # the finest local maximum (the lower end counts): the cells' grain. A rise towards the
    # largest scales is the wound/monolayer layout, not texture.
    n = len(energy)
    peaks = [i for i in range(n)
             if energy[i] > 0 and (i == 0 or energy[i] >= energy[i - 1])
             and (i == n - 1 or energy[i] > energy[i + 1])]
    interior = [i for i in peaks if i < n - 1]
    i = interior[0] if interior else (peaks[0] if peaks else int(np.argmax(energy)))
    if i == n - 1 and n > 1 and energy[0] > 0 and not interior:
        i = int(np.argmax(energy))  # texture genuinely coarse (no finer maximum exists)
    # parabolic refinement of the peak in log-sigma
    if 0 < i < n - 1:
        y0, y1, y2 = energy[i - 1:i + 2]
        den = y0 - 2 * y1 + y2
        off = 0.5 * (y0 - y2) / den if den < 0 else 0.0
        ls = np.log(sigmas)
        return float(np.exp(ls[i] + np.clip(off, -0.5, 0.5) * (ls[1] - ls[0])))
    return float(sigmas[i])


def texture_feature(img: np.ndarray, sigma: float, window: float = 3.0,
                    normalize: bool = True, exclude: np.ndarray | None = None) -> np.ndarray:
    """Local texture strength, dimensionless, float32, same shape as ``img``.

    sigma: texture scale in px (Gaussian derivative scale); window: averaging window as a
    multiple of sigma; normalize: divide by the local mean intensity (transmitted light, where
    illumination multiplies both texture and level). exclude: bool mask of pixels (debris) left
    out of the averages (normalised convolution), so a speck next to the wound edge does not
    make the edge look textured; an excluded pixel gets the average of its neighbourhood.
    Borders use reflection so the feature is defined up to the image edge.
    """
    g = np.asarray(img, np.float32)
    gm = ndi.gaussian_gradient_magnitude(g, sigma, mode="reflect", truncate=3.0) * np.float32(sigma)
    w = window * sigma
    if exclude is not None and exclude.any():
        keep = (~exclude).astype(np.float32)
        wsum = np.maximum(smooth(keep, w), 1e-3)
        f = smooth(gm * keep, w) / wsum
        mean = smooth(g * keep, w) / wsum if normalize else None
    else:
        f = smooth(gm, w)
        mean = smooth(g, w) if normalize else None
    if normalize:
        floor = max(float(np.percentile(mean, 50)) * 1e-3, 1e-12)
        f = f / np.maximum(mean, floor)
    return np.maximum(f, np.float32(1e-12)).astype(np.float32)


def intensity_feature(img: np.ndarray, sigma: float, window: float = 3.0,
                      exclude: np.ndarray | None = None, offset: float = 0.0) -> np.ndarray:
    """Smoothed intensity over ``window * sigma`` px plus ``offset`` (fluorescence: cells
    bright, the wound dark), floored at a tiny positive value so that it can be thresholded in
    log like the texture feature. The tracker fixes ``offset`` on the first frame (see
    :func:`intensity_offset`) so that the feature means the same thing in every frame."""
    g = np.asarray(img, np.float32)
    w = window * sigma
    if exclude is not None and exclude.any():
        keep = (~exclude).astype(np.float32)
        f = smooth(g * keep, w) / np.maximum(smooth(keep, w), 1e-3)
    else:
        f = smooth(g, w)
    return np.maximum(f + np.float32(offset), np.float32(1e-12)).astype(np.float32)


def intensity_offset(img: np.ndarray) -> float:
    """Offset that lifts the darkest 0.1 % of a frame to 1 % of its 0.1-99.9 % range above 0,
    so that log(intensity) is defined and not dominated by the noise of the darkest pixels."""
    lo, hi = np.percentile(np.asarray(img, np.float32), [0.1, 99.9])
    return float(-lo + 0.01 * max(hi - lo, 1e-12))


def debris_mask(img: np.ndarray, sigma: float, window_px: float, contrast: float = 0.25,
                max_area_px: float | None = None, bright: bool = False) -> np.ndarray:
    """Specks and fibres of dirt: small compact regions much darker (or, with ``bright``,
    brighter, as autofluorescent dirt is) than their surroundings.

    A pixel is a candidate when the image smoothed at ``sigma`` differs from the local level
    (Gaussian over 4 windows, computed without the candidates themselves) by more than
    ``contrast`` (relative; 0.25 = 25 %, well outside cell texture, nuclei and junctions, which
    stay within ~15 % here). Candidate components larger than ``max_area_px`` (default
    pi (2 window)^2) are not debris (dark vignette blobs, dense clusters) and are kept. Each
    speck is grown by 2 sigma + 1 px plus 0.6 of its own radius, which covers the blurred
    gradient halo of a Gaussian-profile speck.
    """
    g = smooth(img, sigma)
    big = 4.0 * window_px
    level = smooth(g, big)
    for _ in range(2):  # re-estimate the level without the outliers
        out = (g > level * (1 + contrast)) if bright else (g < level * (1 - contrast))
        keep = (~out).astype(np.float32)
        level = smooth(g * keep, big) / np.maximum(smooth(keep, big), 1e-3)
    cand = (g > level * (1 + contrast)) if bright else (g < level * (1 - contrast))
    amax = np.pi * (2 * window_px) ** 2 if max_area_px is None else max_area_px
    lab, n = ndi.label(cand)
    if n == 0:
        return cand
    sizes = np.bincount(lab.ravel())
    ok = sizes <= amax
    ok[0] = False
    base = 2 * sigma + 1
    extra = 0.6 * np.sqrt(sizes / np.pi)
    # a few radius classes keep this to a handful of (windowed) dilations
    cls = np.minimum(np.floor(extra / 1.5), 4).astype(int)
    out = np.zeros(g.shape, bool)
    for c in np.unique(cls[ok]):
        sel = ok & (cls == c)
        out |= dilate(sel[lab], base + 1.5 * c)
    return out


def valid_mask(img: np.ndarray, window_px: float, dark_fraction: float = 0.15,
               min_padding_px: int = 64, padding: bool = True) -> np.ndarray:
    """Pixels that carry image information.

    Excluded: (a) regions at the frame's minimum value touching the image border that cover at
    least ``min_padding_px`` pixels (black padding from registration, stitching or rotation;
    the maximum is not tested, because a saturated bright wound in transmitted light would be
    a constant region too);
    (b) when ``dark_fraction`` > 0, pixels whose local mean (over ``window_px``) is below that
    fraction of the median local mean - deep vignette corners where texture is all noise.
    (Use dark_fraction=0 and padding=False for fluorescence, where the wound itself is dark and,
    after background subtraction, may be clipped to a constant 0 that touches the border.)
    """
    g = np.asarray(img)
    valid = np.ones(g.shape, bool)
    if not padding:
        border_vals = np.zeros(0)
    else:
        border_vals = np.unique(np.concatenate([g[0], g[-1], g[:, 0], g[:, -1]]))
    for v in {g.min()} & set(border_vals.tolist()):
        same = g == v
        if same.sum() < min_padding_px:
            continue
        lab, n = ndi.label(same)
        edge_labels = np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]]))
        edge_labels = edge_labels[edge_labels > 0]
        if len(edge_labels):
            sizes = ndi.sum_labels(np.ones_like(lab), lab, edge_labels)
            pad = np.isin(lab, edge_labels[sizes >= min_padding_px])
            valid &= ~ndi.binary_dilation(pad, iterations=2)
    if dark_fraction > 0:
        mean = smooth(g, window_px)
        ref = np.median(mean[valid]) if valid.any() else np.median(mean)
        valid &= mean >= dark_fraction * ref
    return valid


@dataclass(frozen=True)
class Thresholds:
    """Levels in log(feature): ``core`` (Otsu) and ``edge`` (linear midpoint of class medians),
    plus the class medians (linear feature) they came from."""

    core: float
    edge: float
    open_level: float
    cell_level: float

    def shifted(self, d: float) -> "Thresholds":
        """All levels moved by ``d`` in log units (a multiplicative drift of the texture)."""
        k = float(np.exp(d))
        return Thresholds(self.core + d, self.edge + d, self.open_level * k, self.cell_level * k)


def thresholds(feature: np.ndarray, valid: np.ndarray | None = None, method: str = "otsu",
               max_samples: int = 2_000_000) -> Thresholds:
    """Core and edge thresholds from one frame's feature (normally the first frame, where the
    open area is largest and the histogram most bimodal).

    method: "otsu" (default), "li" or "triangle" for the core split of log(feature).
    """
    f = feature if valid is None else feature[valid]
    f = f[np.isfinite(f)]
    if f.size > max_samples:  # a regular subsample keeps this fast and deterministic
        f = f[:: int(np.ceil(f.size / max_samples))]
    lf = np.log(f)
    if lf.size < 16 or lf.max() - lf.min() < 1e-6:
        raise ValueError("feature has no contrast (blank or constant frame?)")
    fn = {"otsu": filters.threshold_otsu, "li": filters.threshold_li,
          "triangle": filters.threshold_triangle}.get(method)
    if fn is None:
        raise ValueError(f"threshold method must be otsu, li or triangle, got {method!r}")
    core = float(fn(lf))
    lo = float(np.median(f[lf < core])) if np.any(lf < core) else float(np.exp(core))
    hi = float(np.median(f[lf >= core])) if np.any(lf >= core) else float(np.exp(core))
    edge = float(np.log(0.5 * (lo + hi)))
    return Thresholds(core, max(edge, core), lo, hi)


def open_mask(feature: np.ndarray, th: Thresholds, window_px: float, valid: np.ndarray | None = None,
              refine: bool = True, min_area_px: float | None = None) -> np.ndarray:
    """Open (cell-free) pixels of one frame, bool.

    feature: from :func:`texture_feature`; th: :class:`Thresholds`; window_px: the feature's
    window (px), which sets the clean-up scales: the core is opened with a disk of half that
    radius (cuts channels between cells narrower than one window), hysteresis growth to
    ``th.edge`` is limited to a band of 2 windows around the core, and components smaller than
    ``min_area_px`` (default pi window^2) are dropped.
    """
    lf = np.log(feature)
    ok = np.ones(feature.shape, bool) if valid is None else valid
    core = (lf < th.core) & ok
    core = opening(core, 0.5 * window_px)
    if refine and th.edge > th.core:
        band = dilate(core, 2 * window_px)
        grow = (lf < th.edge) & ok & band
        lab, n = ndi.label(grow | core)
        keep = np.zeros(n + 1, bool)
        keep[np.unique(lab[core])] = True
        keep[0] = False
        core = keep[lab]
    amin = np.pi * window_px**2 if min_area_px is None else min_area_px
    return remove_small(core, amin)


def refine_boundary(feature: np.ndarray, coarse: np.ndarray, threshold: float, band_px: float,
                    valid: np.ndarray | None = None, debris: np.ndarray | None = None,
                    grow: float = 2.0) -> np.ndarray:
    """Moves the edge of a coarse wound mask to where a fine-scale feature crosses
    ``threshold`` (a level in log(feature)), from ``band_px`` inside the coarse edge to
    ``grow * band_px`` outside it (the coarse edge lies inside the true one - its window blurs
    the cells' texture into the wound - so the search reaches further out than in).

    The interior (coarse eroded by the band) is kept as it is; band pixels below the threshold
    join if connected to it. Debris pixels are then given to whichever side holds most of the
    ring around each debris component, and holes up to pi (2 band)^2 px are filled.
    """
    lf = np.log(feature)
    ok = np.ones(feature.shape, bool) if valid is None else valid
    inner = erode(coarse, band_px)
    outer = dilate(coarse, grow * band_px) & ok
    cand = (lf < threshold) & outer
    if debris is not None:
        cand &= ~debris
    seeds = inner if inner.any() else (coarse & cand)
    lab, n = ndi.label(cand | seeds)
    keep = np.zeros(n + 1, bool)
    keep[np.unique(lab[seeds])] = True
    keep[0] = False
    m = keep[lab]
    if debris is not None and debris.any():
        dl, nd = ndi.label(debris & outer)
        if nd:
            # the 2 px ring around each debris component (touching components share a ring;
            # the larger label wins, which is harmless for a majority vote)
            rl = ndi.grey_dilation(dl, footprint=np.ones((5, 5), bool))
            rl[dl > 0] = 0
            tot = np.bincount(rl.ravel(), minlength=nd + 1)
            wnd = np.bincount(rl.ravel(), weights=m.ravel(), minlength=nd + 1)
            give = wnd >= 0.5 * np.maximum(tot, 1)
            give[0] = False
            m |= give[dl]
    return fill_small_holes(m, np.pi * (2 * band_px) ** 2) & ok
