"""Synthetic microscopy of a healing wound with an exactly known wound area.

The renderer takes *geometry*, not a picture: a list of cell polygons (arrays of (x, y)
vertices in um) and the exact wound polygon(s), plus an :class:`ImageGeometry` (pixel size in
um, field of view in um). It paints each cell as a textured polygon (cytoplasm grain, nucleus,
junction lines, per-cell brightness), adds a phase halo, debris (dark specks and fibres),
uneven illumination (vignetting and slow shading), a Gaussian PSF and shot-like noise, and
returns the image together with the true wound area *inside the field of view* (um^2).

Because it only needs polygons, the same code renders frames from the simulator's trajectories
(:func:`render_trajectory_frames`, layout of ``docs/trajectory-format.md``) and from a synthetic
Voronoi tissue whose cells inside a shrinking shape are removed (:func:`voronoi_tissue`,
:func:`wound_series`), which is what the accuracy tests use while the simulator is being written.

Image convention: row 0 is the top of the field (largest y); pixel (i, j) has its centre at
x = x_min + (j + 0.5) * pixel_size, y = y_max - (i + 0.5) * pixel_size.

Noise level ``noise`` is the standard deviation of the per-pixel noise relative to the reference
intensity (the bare-substrate level in transmitted light, the mean cell signal in fluorescence).
Real frames in /work/shared/data measure 0.003-0.022 by this definition (docs/tracker.md).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np
from scipy import ndimage as ndi
from scipy.spatial import Voronoi
from skimage import draw

from .polygons import clipped_area, signed_area

__all__ = [
    "ImageGeometry", "Debris", "RenderedFrame", "RenderedSeries", "make_debris", "render_frame",
    "render_series", "render_trajectory_frames", "trajectory_polygons", "voronoi_tissue",
    "wound_series", "SyntheticFrame", "MODALITIES", "make_trajectory_dataset",
]

MODALITIES = ("brightfield", "phase", "dic", "fluorescence")


# ---------------------------------------------------------------------------------- geometry
@dataclass(frozen=True)
class ImageGeometry:
    """Pixel grid of a rendered field of view. Lengths in um."""

    pixel_size: float  # um per pixel
    x_min: float  # um, left edge of the field
    y_max: float  # um, top edge of the field (row 0)
    nx: int  # columns
    ny: int  # rows

    @classmethod
    def from_fov(cls, x_min: float, x_max: float, y_min: float, y_max: float,
                 pixel_size: float) -> "ImageGeometry":
        """The grid covering [x_min, x_max] x [y_min, y_max] um, rounded to whole pixels
        (the right/bottom edge moves outward to the next pixel boundary)."""
        if pixel_size <= 0:
            raise ValueError(f"pixel_size must be > 0 um, got {pixel_size}")
        nx = int(np.ceil((x_max - x_min) / pixel_size - 1e-9))
        ny = int(np.ceil((y_max - y_min) / pixel_size - 1e-9))
        if nx < 8 or ny < 8:
            raise ValueError(f"field of view of {nx} x {ny} px is too small (need >= 8 x 8)")
        return cls(float(pixel_size), float(x_min), float(y_max), nx, ny)

    @property
    def x_max(self) -> float:
        return self.x_min + self.nx * self.pixel_size

    @property
    def y_min(self) -> float:
        return self.y_max - self.ny * self.pixel_size

    @property
    def rect(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) in um."""
        return (self.x_min, self.x_max, self.y_min, self.y_max)

    @property
    def shape(self) -> tuple[int, int]:
        return (self.ny, self.nx)

    def to_pixel(self, xy, supersample: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """Continuous (row, col) coordinates of points (x, y) in um on a grid ``supersample``
        times finer; integer values are pixel centres (skimage.draw convention)."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        h = self.pixel_size / supersample
        return (self.y_max - xy[:, 1]) / h - 0.5, (xy[:, 0] - self.x_min) / h - 0.5


# ---------------------------------------------------------------------------------- debris
@dataclass(frozen=True)
class Debris:
    """Dirt fixed to the substrate (lab frame, um). Contrast < 0 darkens transmitted light."""

    spot_xy: np.ndarray  # (n, 2) um
    spot_radius: np.ndarray  # (n,) um, Gaussian sigma
    spot_contrast: np.ndarray  # (n,) relative intensity change at the centre
    fibres: tuple = ()  # each an (m, 2) polyline in um
    fibre_width: float = 1.0  # um, Gaussian sigma of the fibre profile x 2
    fibre_contrast: float = -0.35


def make_debris(geometry: ImageGeometry, density: float = 1.0, seed: int = 0) -> Debris:
    """Random dark specks (about 1 per 2000 um^2 at density 1, some twice the density of the
    EMBL frames) and fibres (about one per 2 x 10^4 um^2) scattered over the field,
    reproducible from ``seed``."""
    rng = np.random.default_rng([seed, 7])
    x0, x1, y0, y1 = geometry.rect
    area = (x1 - x0) * (y1 - y0)
    n = rng.poisson(density * area / 2000.0)
    xy = np.column_stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)])
    radius = rng.lognormal(np.log(0.8), 0.5, n).clip(0.3, 4.0)
    contrast = -rng.uniform(0.15, 0.6, n)
    fibres = []
    for _ in range(rng.poisson(density * area / 2.0e4)):
        p = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])
        ang = rng.uniform(0, 2 * np.pi)
        length = rng.uniform(15.0, 50.0)
        pts = [p]
        for _ in range(int(length / 2.0)):
            ang += rng.normal(0, 0.15)
            p = p + 2.0 * np.array([np.cos(ang), np.sin(ang)])
            pts.append(p)
        fibres.append(np.array(pts))
    return Debris(xy, radius, contrast, tuple(fibres))


# ---------------------------------------------------------------------------------- rendering
@dataclass
class RenderedFrame:
    image: np.ndarray  # (ny, nx), uint16/uint8/float32
    true_area: float  # um^2 of wound inside the field of view
    truth_mask: np.ndarray  # (ny, nx) bool, wound polygons rasterised at pixel centres
    geometry: ImageGeometry


def _cell_attributes(cell_ids, scene_seed):
    """Persistent per-cell appearance: (brightness offset, nucleus gain, nucleus size).

    Row k of one fixed random table belongs to cell id k, so a cell looks the same in every
    frame (a Generator fills arrays sequentially, so the first rows do not depend on the
    table's length)."""
    ids = np.asarray(cell_ids, int)
    if len(ids) == 0:
        return np.zeros((0, 3))
    u = np.random.default_rng([scene_seed, 11]).random((int(ids.max()) + 1, 3))[ids]
    from scipy.special import ndtri

    return np.column_stack([0.04 * ndtri(np.clip(u[:, 0], 1e-9, 1 - 1e-9)),
                            0.6 + 0.4 * u[:, 1], 0.35 + 0.15 * u[:, 2]])


def _smooth_field(shape, sigma_px, rng):
    f = ndi.gaussian_filter(rng.standard_normal(shape).astype(np.float32), sigma_px)
    return f / (f.std() + 1e-12)


def _illumination(geometry, X, Y, strength, rng):
    """Multiplicative illumination: off-centre radial vignette plus slow random shading."""
    if strength <= 0:
        return np.ones_like(X)
    x0, x1, y0, y1 = geometry.rect
    cx = 0.5 * (x0 + x1) + rng.uniform(-0.15, 0.15) * (x1 - x0)
    cy = 0.5 * (y0 + y1) + rng.uniform(-0.15, 0.15) * (y1 - y0)
    rmax = 0.5 * np.hypot(x1 - x0, y1 - y0)
    illum = 1.0 - strength * ((X - cx) ** 2 + (Y - cy) ** 2) / rmax**2
    size = max(x1 - x0, y1 - y0)
    shade = np.zeros_like(X)
    for _ in range(4):
        k = rng.uniform(0.5, 1.5) * 2 * np.pi / size
        th = rng.uniform(0, 2 * np.pi)
        shade += np.cos(k * (X * np.cos(th) + Y * np.sin(th)) + rng.uniform(0, 2 * np.pi))
    return (illum * (1.0 + 0.25 * strength * shade / 2.0)).astype(np.float32)


def _paint_debris(debris, geometry, ss, shape):
    """Additive debris contrast on the supersampled grid."""
    h = geometry.pixel_size / ss
    out = np.zeros(shape, np.float32)
    if debris is None:
        return out
    if len(debris.spot_xy):
        rows, cols = geometry.to_pixel(debris.spot_xy, ss)
        bins = np.geomspace(0.3, 4.0, 6)
        which = np.clip(np.searchsorted(bins, debris.spot_radius), 0, len(bins) - 1)
        for b in np.unique(which):
            sel = which == b
            r = np.rint(rows[sel]).astype(int)
            c = np.rint(cols[sel]).astype(int)
            ok = (r >= 0) & (r < shape[0]) & (c >= 0) & (c < shape[1])
            if not ok.any():
                continue
            imp = np.zeros(shape, np.float32)
            np.add.at(imp, (r[ok], c[ok]), debris.spot_contrast[sel][ok])
            s = bins[b] / h
            out += ndi.gaussian_filter(imp, s) * (2 * np.pi * s * s)
    if debris.fibres:
        imp = np.zeros(shape, np.float32)
        for pl in debris.fibres:
            rows, cols = geometry.to_pixel(pl, ss)
            for i in range(len(pl) - 1):
                rr, cc = draw.line(int(round(rows[i])), int(round(cols[i])),
                                   int(round(rows[i + 1])), int(round(cols[i + 1])))
                ok = (rr >= 0) & (rr < shape[0]) & (cc >= 0) & (cc < shape[1])
                imp[rr[ok], cc[ok]] = 1.0
        s = 0.5 * debris.fibre_width / h
        out += debris.fibre_contrast * np.minimum(ndi.gaussian_filter(imp, s) * np.sqrt(2 * np.pi) * s, 1.0)
    return out


def _flatten(polys):
    """Concatenated vertices (m, 2), start offset and length of each polygon."""
    lens = np.array([len(p) for p in polys], int)
    starts = np.concatenate([[0], np.cumsum(lens)[:-1]]) if len(polys) else np.zeros(0, int)
    v = np.concatenate([np.asarray(p, float).reshape(-1, 2) for p in polys]) if len(polys) \
        else np.zeros((0, 2))
    return v, starts, lens


def _area_centroid(v, starts, lens):
    """Signed areas and centroids of many polygons at once (shoelace, vectorised)."""
    nxt = np.arange(len(v)) + 1
    ends = starts + lens
    nxt[ends - 1] = starts  # wrap each polygon
    x, y = v[:, 0], v[:, 1]
    xn, yn = x[nxt], y[nxt]
    cr = x * yn - xn * y
    a = np.add.reduceat(cr, starts) / 2.0
    cx = np.add.reduceat((x + xn) * cr, starts)
    cy = np.add.reduceat((y + yn) * cr, starts)
    safe = np.where(np.abs(a) > 1e-12, a, 1.0)
    cen = np.column_stack([cx, cy]) / (6.0 * safe[:, None])
    mean = np.column_stack([np.add.reduceat(x, starts), np.add.reduceat(y, starts)]) / lens[:, None]
    cen[np.abs(a) <= 1e-12] = mean[np.abs(a) <= 1e-12]
    return a, cen


def _scanline_fill(rows, cols, starts, lens, shape):
    """Label image (0 = none, k + 1 = polygon k) of many polygons given in continuous pixel
    coordinates, filling pixel centres by the even-odd rule along each row; later polygons win
    where they overlap. Vectorised replacement for one skimage.draw.polygon call per cell."""
    ny, nx = shape
    lab = np.zeros(shape, np.int32)
    if len(rows) == 0:
        return lab
    nxt = np.arange(len(rows)) + 1
    ends = starts + lens
    nxt[ends - 1] = starts
    pid = np.repeat(np.arange(len(starts)), lens)
    r0, r1 = rows, rows[nxt]
    c0, c1 = cols, cols[nxt]
    lo, hi = np.minimum(r0, r1), np.maximum(r0, r1)
    # pixel-centre rows k with lo <= k < hi cross the edge (half-open: vertices count once)
    k0 = np.maximum(np.ceil(lo), 0).astype(np.int64)
    k1 = np.minimum(np.ceil(hi), ny).astype(np.int64)
    n = np.maximum(k1 - k0, 0)
    if n.sum() == 0:
        return lab
    e = np.repeat(np.arange(len(rows)), n)
    k = k0[e] + (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n))
    t = (k - r0[e]) / np.where(r1[e] != r0[e], r1[e] - r0[e], 1.0)
    xc = c0[e] + t * (c1[e] - c0[e])
    p = pid[e]
    order = np.lexsort((xc, k, p))
    p, k, xc = p[order], k[order], xc[order]
    # consecutive crossings of the same polygon and row pair up into spans
    a = np.arange(0, len(p) - 1, 2)
    ok = (p[a] == p[a + 1]) & (k[a] == k[a + 1])
    a = a[ok]
    cs = np.clip(np.ceil(xc[a]).astype(np.int64), 0, nx)
    ce = np.clip(np.floor(xc[a + 1]).astype(np.int64) + 1, 0, nx)
    w = np.maximum(ce - cs, 0)
    if w.sum() == 0:
        return lab
    sp = np.repeat(np.arange(len(a)), w)
    cc = cs[sp] + (np.arange(w.sum()) - np.repeat(np.cumsum(w) - w, w))
    lab[k[a][sp], cc] = p[a][sp] + 1
    return lab


def _rasterise_cells(cells, geometry, ss, shape):
    if not len(cells):
        return np.zeros(shape, np.int32), np.zeros((0, 2)), np.zeros(0)
    v, starts, lens = _flatten(cells)
    a, cent = _area_centroid(v, starts, lens)
    req = np.sqrt(np.abs(a) / np.pi)
    req[req == 0] = 1.0
    rows, cols = geometry.to_pixel(v, ss)
    labels = _scanline_fill(rows, cols, starts, lens, shape)
    return labels, cent, req


def render_frame(cells: Sequence[np.ndarray], wounds: Sequence[np.ndarray], geometry: ImageGeometry,
                 *, modality: str = "brightfield", noise: float = 0.02, blur: float = 0.6,
                 illumination: float = 0.3, debris: Debris | None | str = "auto",
                 debris_density: float = 1.0, scene_seed: int = 0, noise_seed: int | None = None,
                 cell_ids: Sequence[int] | None = None, supersample: int = 3,
                 dtype: str = "uint16", edge_contrast: float = 1.0,
                 _cache: dict | None = None) -> RenderedFrame:
    """Render one frame.

    cells: cell polygons, (n_i, 2) arrays of (x, y) um (any orientation). Cell-free space (the
        wound, and anything outside the tissue) is bare substrate.
    wounds: the exact wound loops, consistently oriented (the simulator writes them clockwise);
        the true area is |sum of signed areas| after clipping to the field of view, in um^2.
    geometry: pixel grid. modality: one of MODALITIES.
    noise: per-pixel noise SD relative to the reference intensity (see module docstring).
    blur: Gaussian PSF sigma in um. illumination: vignette depth (0 = flat; 0.3 = corners 30 %
        darker) and slow shading amplitude. debris: a :class:`Debris`, None for none, or "auto"
        for :func:`make_debris` (geometry, debris_density, scene_seed).
    scene_seed: fixes everything attached to the scene (cell looks, texture, debris, shading);
        noise_seed: the per-frame noise (defaults to scene_seed).
    cell_ids: persistent identities of ``cells`` (so a cell looks the same in every frame);
        default 0..n-1. supersample: rendering oversampling per axis (pixel integration).
    dtype: "uint16" (substrate at ~20000 counts), "uint8" (~150) or "float32" (reference = 1).
    edge_contrast: scales the junction lines (1 = default look; 0 = no lines).
    _cache: internal; lets :func:`render_series` compute the static scene fields once.
    """
    if modality not in MODALITIES:
        raise ValueError(f"modality must be one of {MODALITIES}, got {modality!r}")
    ss = int(supersample)
    shape = (geometry.ny * ss, geometry.nx * ss)
    h = geometry.pixel_size / ss
    scene = np.random.default_rng([scene_seed, 1])
    noise_rng = np.random.default_rng([scene_seed if noise_seed is None else noise_seed, 2])
    if isinstance(debris, str):
        debris = make_debris(geometry, debris_density, scene_seed) if debris_density > 0 else None
    ids = np.arange(len(cells)) if cell_ids is None else np.asarray(cell_ids)

    key = (geometry, ss, scene_seed, float(illumination), id(debris))
    if _cache is not None and _cache.get("key") == key:
        X, Y, grain, dirt, illum = _cache["fields"]
    else:
        xs = geometry.x_min + (np.arange(shape[1]) + 0.5) * h
        ys = geometry.y_max - (np.arange(shape[0]) + 0.5) * h
        X, Y = np.meshgrid(xs.astype(np.float32), ys.astype(np.float32))
        # cytoplasm grain ~0.5 um, fixed in the lab frame (cells move slowly between frames)
        grain = _smooth_field(shape, 0.5 / h, scene)
        dirt = _paint_debris(debris, geometry, ss, shape)
        illum = _illumination(geometry, X, Y, illumination, scene)
        if _cache is not None:
            _cache["key"], _cache["fields"] = key, (X, Y, grain, dirt, illum)

    labels, cent, req = _rasterise_cells(cells, geometry, ss, shape)
    cell = labels > 0
    lab = np.maximum(labels - 1, 0)
    attrs = _cell_attributes(ids, scene_seed) if len(cells) else np.zeros((0, 3))
    if len(cells):
        dn = np.hypot(X - cent[lab, 0], Y - cent[lab, 1]) / req[lab]
        nucleus = cell & (dn < attrs[lab, 2])
        offset = np.where(cell, attrs[lab, 0], 0.0).astype(np.float32)
        nuc_gain = attrs[lab, 1].astype(np.float32)
    else:
        dn = np.zeros(shape, np.float32)
        nucleus = np.zeros(shape, bool)
        offset = np.zeros(shape, np.float32)
        nuc_gain = np.zeros(shape, np.float32)
    # junctions: boundaries between labels (incl. cell | free), ~0.5 um wide after the PSF
    edge = np.zeros(shape, bool)
    edge[:, 1:] |= labels[:, 1:] != labels[:, :-1]
    edge[1:, :] |= labels[1:, :] != labels[:-1, :]
    edge &= cell | np.roll(cell, 1, 0) | np.roll(cell, 1, 1)
    junction = ndi.gaussian_filter(edge.astype(np.float32), 0.25 / h) * (0.25 / h) * 2.5
    junction = np.minimum(junction, 1.0) * np.float32(edge_contrast)
    cellf = cell.astype(np.float32)
    nucf = nucleus.astype(np.float32)

    if modality == "fluorescence":
        # cytoplasmic label: bright cells, brighter nuclei with a grain, dark substrate
        sig = cellf * (0.8 + offset * 3.0 + 0.18 * grain + 0.35 * nucf * nuc_gain) - 0.3 * junction * cellf
        sig = np.maximum(sig, 0) - 0.6 * dirt * 0.3  # autofluorescent specks (dirt < 0)
        img = 0.06 + illum * sig
    elif modality == "dic":
        # shadow-cast relief of the optical path: dome per cell, thicker nucleus
        thick = cellf * np.sqrt(np.clip(1.0 - dn**2, 0.0, 1.0)) * (1.0 + 0.5 * nucf)
        thick = ndi.gaussian_filter(thick, 0.4 / h)
        gy, gx = np.gradient(thick, h)
        relief = (gx - gy) / np.sqrt(2.0)  # shear along the (1, 1) diagonal, per um
        img = illum * (1.0 + 0.6 * relief + cellf * (0.5 * offset + 0.04 * grain) - 0.08 * junction + dirt)
    else:
        if modality == "phase":
            free_d = ndi.distance_transform_edt(~cell) * h
            halo = np.exp(-free_d / 0.8) * (~cell)
            c = (cellf * (-0.08 + offset + 0.10 * grain - 0.12 * nucf * nuc_gain)
                 + 0.15 * junction + 0.25 * halo)
        else:  # brightfield: low contrast, dark junctions and nuclei
            c = cellf * (offset + 0.12 * grain - 0.1 * nucf * nuc_gain) - 0.25 * junction
        img = illum * (1.0 + c + dirt)

    img = ndi.gaussian_filter(img.astype(np.float32), blur / h) if blur > 0 else img
    img = img.reshape(geometry.ny, ss, geometry.nx, ss).mean(axis=(1, 3))
    ref = 0.8 if modality == "fluorescence" else 1.0
    if noise > 0:
        # shot-like: SD scales with sqrt(intensity), equal to noise * ref at the reference level
        sd = noise * ref * np.sqrt(np.clip(img, 0.0, None) / ref + 1e-3)
        img = img + sd * noise_rng.standard_normal(img.shape).astype(np.float32)
    img = _quantise(img, dtype, ref)

    truth = np.zeros(geometry.shape, bool)
    for w in wounds:
        rows, cols = geometry.to_pixel(w, 1)
        rr, cc = draw.polygon(rows, cols, geometry.shape)
        m = np.zeros(geometry.shape, bool)
        m[rr, cc] = True
        truth ^= m  # even-odd, so a hole loop cuts a hole
    area = clipped_area(wounds, geometry.rect) if len(wounds) else 0.0
    return RenderedFrame(img, float(area), truth, geometry)


def _quantise(img, dtype, ref):
    if dtype == "float32":
        return img.astype(np.float32)
    if dtype == "uint16":
        return np.clip(np.rint(img / ref * 20000.0), 0, 65535).astype(np.uint16)
    if dtype == "uint8":
        return np.clip(np.rint(img / ref * 150.0), 0, 255).astype(np.uint8)
    raise ValueError(f"dtype must be uint16, uint8 or float32, got {dtype!r}")


# ---------------------------------------------------------------------------------- series
@dataclass
class SyntheticFrame:
    """Geometry of one frame: kept cells (with persistent ids) and the wound loops (um)."""

    time: float
    cells: list
    cell_ids: np.ndarray
    wounds: list
    wound_area: float  # um^2, whole wound (not clipped)


@dataclass
class RenderedSeries:
    images: np.ndarray  # (n, ny, nx)
    times: np.ndarray  # (n,) min
    true_area: np.ndarray  # (n,) um^2 inside the field of view
    truth_masks: np.ndarray  # (n, ny, nx) bool
    geometry: ImageGeometry
    reported_area: np.ndarray | None = None  # (n,) um^2 as stored in the source (unclipped)
    meta: dict = field(default_factory=dict)


def render_series(frames: Sequence[SyntheticFrame], geometry: ImageGeometry, *, seed: int = 0,
                  **render_kw) -> RenderedSeries:
    """Render a list of :class:`SyntheticFrame` with one scene (debris, cell looks) and
    independent noise per frame (noise seed = [seed, frame])."""
    imgs, areas, masks = [], [], []
    debris = render_kw.pop("debris", "auto")
    if isinstance(debris, str):
        debris = make_debris(geometry, render_kw.get("debris_density", 1.0), seed) \
            if render_kw.get("debris_density", 1.0) > 0 else None
    cache: dict = {}
    for k, fr in enumerate(frames):
        r = render_frame(fr.cells, fr.wounds, geometry, cell_ids=fr.cell_ids, debris=debris,
                         scene_seed=seed, noise_seed=int(seed) * 100003 + k, _cache=cache,
                         **render_kw)
        imgs.append(r.image)
        areas.append(r.true_area)
        masks.append(r.truth_mask)
    return RenderedSeries(np.stack(imgs), np.array([f.time for f in frames], float),
                          np.array(areas), np.stack(masks), geometry,
                          np.array([f.wound_area for f in frames]))


def voronoi_tissue(rect, cell_area: float = 100.0, seed: int = 0, lloyd: int = 3):
    """A confluent tissue of Voronoi cells tiling ``rect`` = (x0, x1, y0, y1) um.

    Seeds are uniform, relaxed by ``lloyd`` Lloyd iterations (for MDCK-like, fairly regular
    cells of mean area ``cell_area`` um^2); mirroring the seeds across the rectangle edges makes
    every cell finite and the tiling exact. Returns (vertices (m, 2) um, regions: list of CCW
    vertex-index arrays, centroids (n, 2) um).
    """
    x0, x1, y0, y1 = rect
    rng = np.random.default_rng([seed, 3])
    n = max(int(round((x1 - x0) * (y1 - y0) / cell_area)), 4)
    pts = np.column_stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)])
    for it in range(lloyd + 1):
        mirrored = np.concatenate([
            pts, np.column_stack([2 * x0 - pts[:, 0], pts[:, 1]]),
            np.column_stack([2 * x1 - pts[:, 0], pts[:, 1]]),
            np.column_stack([pts[:, 0], 2 * y0 - pts[:, 1]]),
            np.column_stack([pts[:, 0], 2 * y1 - pts[:, 1]])])
        vor = Voronoi(mirrored)
        regions = [np.array(vor.regions[vor.point_region[i]]) for i in range(n)]
        a, cents = _area_centroid(*_flatten([vor.vertices[r] for r in regions]))
        regions = [r[::-1] if ai < 0 else r for r, ai in zip(regions, a)]
        if it < lloyd:
            pts = cents
    return vor.vertices.copy(), regions, cents


def _boundary_loops(vertices, regions, removed):
    """Boundary loops of the union of removed cells, each traversed with the cells' CCW sense
    (outer loops CCW, holes CW), as (k, 2) arrays in um."""
    directed = {}
    for i in np.flatnonzero(removed):
        r = regions[i]
        for a, b in zip(r, np.roll(r, -1)):
            directed[(int(a), int(b))] = True
    nxt: dict[int, list[int]] = {}
    for (a, b) in directed:
        if (b, a) not in directed:
            nxt.setdefault(a, []).append(b)
    loops = []
    while nxt:
        start = next(iter(nxt))
        loop = [start]
        cur = start
        while True:
            outs = nxt[cur]
            b = outs.pop()
            if not outs:
                del nxt[cur]
            if b == start:
                break
            loop.append(b)
            cur = b
            if cur not in nxt:  # cannot happen for a closed edge set; guard against bad input
                break
        loops.append(vertices[loop])
    return loops


def wound_series(times, shape: str | Callable = "ellipse", rect=(-50.0, 50.0, -50.0, 50.0),
                 cell_area: float = 100.0, tau: float = 60.0, size: float = 35.0,
                 seed: int = 0, margin: float = 25.0) -> list[SyntheticFrame]:
    """A wound closing in a Voronoi tissue: at time t the cells whose centroid lies inside a
    shrinking shape are removed; the wound is the union of the removed cells, so its boundary is
    made of cell edges and its area is known exactly.

    shape: "ellipse" (centred, semi-axes size x 0.7 size, area ~ exp(-t/tau)), "scratch"
        (a vertical wavy band of half-width ``size`` crossing the whole field, so it touches the
        field edge), "split" (two lobes joined by a waist that closes first, so the wound
        splits), or a callable f(x, y, t) -> bool array (inside = removed).
    rect: field of view (um); the tissue extends ``margin`` um beyond it on every side.
    times: frame times (min). Returns one :class:`SyntheticFrame` per time.
    """
    x0, x1, y0, y1 = rect
    verts, regions, cents = voronoi_tissue((x0 - margin, x1 + margin, y0 - margin, y1 + margin),
                                           cell_area, seed)
    rng = np.random.default_rng([seed, 5])
    if callable(shape):
        inside = shape
    elif shape == "ellipse":
        th = rng.uniform(0, np.pi)

        def inside(x, y, t):
            s = np.exp(-t / (2 * tau))
            u = x * np.cos(th) + y * np.sin(th)
            v = -x * np.sin(th) + y * np.cos(th)
            return (u / (size * s)) ** 2 + (v / (0.7 * size * s)) ** 2 < 1.0
    elif shape == "scratch":
        ph = rng.uniform(0, 2 * np.pi)

        def inside(x, y, t):
            s = np.exp(-t / tau)
            xc = 0.15 * size * np.sin(2 * np.pi * y / 60.0 + ph)
            return np.abs(x - xc) < size * s
    elif shape == "split":
        def inside(x, y, t):
            s = np.exp(-t / (2 * tau))
            lobe = size * 0.55 * s
            d = size * 0.65
            waist = 0.35 * size * np.exp(-t / (0.6 * tau))
            a = np.hypot(x - d, y) < lobe
            b = np.hypot(x + d, y) < lobe
            c = (np.abs(x) < d) & (np.abs(y) < waist)
            return a | b | c
    else:
        raise ValueError(f"unknown wound shape {shape!r}")
    out = []
    ids = np.arange(len(regions))
    polys = [verts[r] for r in regions]
    areas, _ = _area_centroid(*_flatten(polys))
    for t in np.asarray(times, float):
        removed = inside(cents[:, 0], cents[:, 1], t)
        loops = _boundary_loops(verts, regions, removed)
        kept = np.flatnonzero(~removed)
        out.append(SyntheticFrame(float(t), [polys[i] for i in kept], ids[kept], loops,
                                  float(areas[removed].sum())))
    return out


# ---------------------------------------------------------------------------------- simulator
def trajectory_polygons(ds, frame: int):
    """Cell polygons, cell ids and wound loops (um) of one frame of a simulator trajectory
    (``docs/trajectory-format.md``: vertex_x/vertex_y, cell_vertices, wound_loop_vertex,
    wound_loop_id; padding -1 / NaN)."""
    vx = np.asarray(ds["vertex_x"].isel(time=frame).values, float)
    vy = np.asarray(ds["vertex_y"].isel(time=frame).values, float)
    cv = np.asarray(ds["cell_vertices"].isel(time=frame).values)
    cells, ids = [], []
    for c, row in enumerate(cv):
        idx = row[row >= 0].astype(int)
        if len(idx) < 3:
            continue
        p = np.column_stack([vx[idx], vy[idx]])
        if not np.isfinite(p).all():
            raise ValueError(f"frame {frame}: cell {c} refers to padding vertices (NaN positions)")
        cells.append(p)
        ids.append(c)
    wv = np.asarray(ds["wound_loop_vertex"].isel(time=frame).values)
    wid = np.asarray(ds["wound_loop_id"].isel(time=frame).values)
    ok = wv >= 0
    loops = []
    for lid in np.unique(wid[ok]):
        idx = wv[ok & (wid == lid)].astype(int)
        if len(idx) >= 3:
            loops.append(np.column_stack([vx[idx], vy[idx]]))
    return cells, np.array(ids, int), loops


def _default_fov(ds):
    """A square centred on the initial wound, as large as fits well inside the tissue's bounding
    box (so the cell-free space outside the tissue stays out of the field)."""
    vx = np.asarray(ds["vertex_x"].isel(time=0).values, float)
    vy = np.asarray(ds["vertex_y"].isel(time=0).values, float)
    ok = np.isfinite(vx) & np.isfinite(vy)
    vx, vy = vx[ok], vy[ok]
    if "wound_centroid_x" in ds:
        cx = float(ds["wound_centroid_x"].isel(time=0))
        cy = float(ds["wound_centroid_y"].isel(time=0))
    else:
        cx, cy = float(np.mean(vx)), float(np.mean(vy))
    half = 0.65 * min(vx.max() - cx, cx - vx.min(), vy.max() - cy, cy - vy.min())
    return (cx - half, cx + half, cy - half, cy + half)


def render_trajectory_frames(ds, frames=None, *, pixel_size: float = 0.5, fov=None, seed: int = 0,
                             **render_kw) -> RenderedSeries:
    """Render frames of a simulator trajectory Dataset (``docs/trajectory-format.md``).

    ds: xarray.Dataset with time, vertex_x, vertex_y (um), cell_vertices, wound_loop_vertex,
        wound_loop_id (and optionally wound_area, wound_centroid_x/y).
    frames: indices along ``time`` (default all). pixel_size: um per pixel.
    fov: (x_min, x_max, y_min, y_max) um; default a square centred on the initial wound that
        stays inside the tissue. Other keywords go to :func:`render_frame` (modality, noise...).
    Returns a :class:`RenderedSeries`; ``true_area`` is clipped to the field, ``reported_area``
    is the trajectory's own ``wound_area`` (NaN if absent).
    """
    nt = ds.sizes["time"]
    frames = list(range(nt)) if frames is None else [int(f) for f in frames]
    for f in frames:
        if not -nt <= f < nt:
            raise IndexError(f"frame {f} out of range for a trajectory of {nt} frames")
    fov = _default_fov(ds) if fov is None else fov
    geom = ImageGeometry.from_fov(*fov, pixel_size=pixel_size)
    syn = []
    for f in frames:
        cells, ids, loops = trajectory_polygons(ds, f)
        wa = float(ds["wound_area"].isel(time=f)) if "wound_area" in ds else float("nan")
        syn.append(SyntheticFrame(float(ds["time"].isel(time=f)), cells, ids, loops, wa))
    out = render_series(syn, geom, seed=seed, **render_kw)
    out.meta["frames"] = frames
    return out


def make_trajectory_dataset(frames: Sequence[SyntheticFrame], vertices: np.ndarray | None = None):
    """A minimal xarray.Dataset in the simulator's trajectory layout (docs/trajectory-format.md)
    built from :func:`wound_series` frames: time (min), vertex_x/vertex_y (um), cell_vertices,
    wound_loop_vertex / wound_loop_id (loops clockwise, as the simulator writes them) and
    wound_area (um^2). Cells removed into the wound are all-padding rows. For testing
    :func:`render_trajectory_frames` before real trajectories exist."""
    import xarray as xr

    # a shared vertex table: every polygon vertex of every frame, deduplicated by position
    allv = np.concatenate([np.concatenate(f.cells + f.wounds) for f in frames])
    key = np.round(allv, 9)
    uniq, _ = np.unique(key, axis=0, return_index=True)
    lookup = {tuple(p): i for i, p in enumerate(uniq)}
    ncell = int(max(f.cell_ids.max() for f in frames if len(f.cell_ids))) + 1
    nslot = max(len(c) for f in frames for c in f.cells)
    nw = max(sum(len(w) for w in f.wounds) for f in frames) or 1
    nt = len(frames)
    cv = -np.ones((nt, ncell, nslot), np.int32)
    wv = -np.ones((nt, nw), np.int32)
    wid = -np.ones((nt, nw), np.int32)
    for t, f in enumerate(frames):
        for cid, poly in zip(f.cell_ids, f.cells):
            idx = [lookup[tuple(p)] for p in np.round(poly, 9)]
            cv[t, cid, :len(idx)] = idx
        k = 0
        for lid, loop in enumerate(f.wounds):
            idx = [lookup[tuple(p)] for p in np.round(loop[::-1], 9)]  # clockwise
            wv[t, k:k + len(idx)] = idx
            wid[t, k:k + len(idx)] = lid
            k += len(idx)
    vx = np.broadcast_to(uniq[:, 0], (nt, len(uniq))).copy()
    vy = np.broadcast_to(uniq[:, 1], (nt, len(uniq))).copy()
    area = [abs(sum(signed_area(w) for w in f.wounds)) for f in frames]
    return xr.Dataset({
        "vertex_x": (("time", "vertex"), vx, {"units": "um"}),
        "vertex_y": (("time", "vertex"), vy, {"units": "um"}),
        "cell_vertices": (("time", "cell", "cell_slot"), cv, {"units": "index"}),
        "wound_loop_vertex": (("time", "wound_slot"), wv, {"units": "index"}),
        "wound_loop_id": (("time", "wound_slot"), wid, {"units": "index"}),
        "wound_area": (("time",), np.array(area), {"units": "um^2"}),
    }, coords={"time": ("time", np.array([f.time for f in frames]), {"units": "min"})})
