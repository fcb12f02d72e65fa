"""Following one wound through a time-lapse. Numerics only (no files): frames in, masks out.

Lengths in pixels, areas in px^2. The first frame fixes the texture scale, the thresholds and
the wound (largest open region, or the one under ``seed_point``); every later frame keeps the
open components that overlap the previous wound, clipped to the previous wound grown by at most
``max_growth`` windows, so a neighbouring gap in the monolayer is never re-picked as "the
wound", fragments of a split wound are all kept, and debris holes are filled. See
docs/tracker.md for the reasons behind each default.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage as ndi

from . import segment as seg

__all__ = ["TrackOptions", "FrameResult", "WoundTracker", "track_arrays", "OPTION_NAMES"]

MODES = ("transmitted", "fluorescence")


@dataclass(frozen=True)
class TrackOptions:
    """Segmentation and tracking options (lengths in px unless stated)."""

    modality: str = "transmitted"  # brightfield, phase contrast, DIC -> transmitted; or fluorescence
    texture_sigma: float | None = None  # texture scale (px); None: estimated on the first frame
    window: float = 3.0  # averaging window as a multiple of texture_sigma
    threshold: str = "otsu"  # core split of log(feature): otsu, li or triangle
    refine: bool = True  # move the edge to the fine-scale midpoint (unbiased on a straight edge)
    fine_sigma: float | None = None  # fine texture scale (px); None: max(1, texture_sigma / 3)
    fine_window: float = 1.5  # fine averaging window as a multiple of fine_sigma
    debris: bool | None = None  # leave dark specks/fibres out of the texture; None: on for
    # transmitted light, off for fluorescence (where cells themselves are the bright objects)
    debris_contrast: float = 0.25  # relative darkness (brightness in fluorescence) of debris
    edge_offset: float = 0.0  # px added to (> 0) or taken from (< 0) the wound edge; calibration
    drift: bool = True  # follow multiplicative drift of the monolayer texture over time
    seed_point: tuple | None = None  # (x, y) px of a point inside the wound in the first frame
    min_fragment: float = 0.25  # first frame: other open regions >= this x largest also count
    max_hole: float = 6.0  # fill holes (debris, loose cells) up to pi (max_hole window)^2 px
    max_growth: float = 4.0  # the wound may grow by at most this many windows between frames
    min_overlap: float = 0.5  # a region joins if this fraction of it overlapped the last wounds
    memory: int = 3  # how many past wounds a region may overlap to be followed
    dark_fraction: float | None = None  # vignette cut-off; None: 0.15 transmitted, 0 fluorescence

    def __post_init__(self):
        if self.modality not in MODES + ("brightfield", "phase", "dic"):
            raise ValueError(f"modality must be brightfield, phase, dic, transmitted or "
                             f"fluorescence, got {self.modality!r}")
        if self.texture_sigma is not None and not self.texture_sigma > 0:
            raise ValueError(f"texture_sigma must be > 0 px, got {self.texture_sigma}")
        for name in ("window", "max_hole", "max_growth"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if not 0 < self.min_fragment <= 1 or not 0 < self.min_overlap <= 1:
            raise ValueError("min_fragment and min_overlap must be in (0, 1]")
        if int(self.memory) < 1:
            raise ValueError(f"memory must be >= 1 frame, got {self.memory}")
        if self.threshold not in ("otsu", "li", "triangle"):
            raise ValueError(f"threshold must be otsu, li or triangle, got {self.threshold!r}")

    @property
    def fluorescence(self) -> bool:
        return self.modality == "fluorescence"

    def replace(self, **kw) -> "TrackOptions":
        return dataclasses.replace(self, **kw)


OPTION_NAMES = tuple(f.name for f in dataclasses.fields(TrackOptions))


@dataclass
class FrameResult:
    """Outcome for one frame (px units)."""

    wound: np.ndarray  # bool (Y, X): the tracked wound
    open: np.ndarray  # bool (Y, X): every open (cell-free) pixel found
    valid: np.ndarray  # bool (Y, X): pixels that carry information
    area_px: float
    n_regions: int
    touches_edge: bool
    perimeter_px: float
    centroid_px: tuple  # (x, y); NaN if closed
    thresholds: seg.Thresholds
    texture_sigma: float
    lost: bool = False  # no overlapping open region (closed, or lost)
    info: dict = field(default_factory=dict)


def _perimeter(mask: np.ndarray) -> float:
    """Boundary length (px) from the crack count with the 4-connected to Euclidean correction
    pi/4 (unbiased on average over edge orientations); image-border edges are not counted."""
    m = mask.astype(np.int8)
    cracks = np.abs(np.diff(m, axis=0)).sum() + np.abs(np.diff(m, axis=1)).sum()
    return float(cracks) * np.pi / 4.0


class WoundTracker:
    """Stateful frame-by-frame tracker; call :meth:`step` with each frame in time order.

    Scale ladder: the coarse window is ``window * texture_sigma`` on the first frame; once the
    wound is too small for it (its inradius below two windows) the next smaller rung
    (window / 1.5, window / 2.25, ... down to 1) is used, with thresholds computed lazily on the
    *first* frame at that rung - so the split between cells and open substrate keeps meaning the
    same thing while the wound shrinks to a few cells across.
    """

    def __init__(self, options: TrackOptions | None = None):
        self.opt = options or TrackOptions()
        self.sigma: float | None = self.opt.texture_sigma
        self.reference: np.ndarray | None = None  # last non-empty wound
        self.shape: tuple | None = None
        self.n = 0
        self.offset = 0.0  # fluorescence intensity offset (fixed on the first frame)
        self._first: dict | None = None  # first-frame image, valid, debris for lazy thresholds
        self._levels: dict[float, tuple[seg.Thresholds, float]] = {}
        self._drift_idx: np.ndarray | None = None
        self._fine_m0 = 0.0
        self.fine_threshold = float("nan")
        self._history: list[np.ndarray] = []
        self._use_debris: bool | None = None
        self._recent: np.ndarray | None = None  # union of the last ``opt.memory`` non-empty wounds

    # -------------------------------------------------------------------- scales
    @property
    def window_px(self) -> float:
        """Base (first-frame) coarse window in px."""
        return self.opt.window * self.sigma

    @property
    def fine_sigma(self) -> float:
        return self.opt.fine_sigma or max(1.0, self.sigma / 3.0)

    @property
    def ladder(self) -> list[float]:
        m, out = self.opt.window, []
        while True:
            out.append(m)
            if m <= 1.0 + 1e-9:
                break
            m = max(m / 1.5, 1.0)
        return out

    # -------------------------------------------------------------------- features
    def _coarse(self, img, mult, debris):
        if self.opt.fluorescence:
            return seg.intensity_feature(img, self.sigma, mult, debris, self.offset)
        return seg.texture_feature(img, self.sigma, mult, exclude=debris)

    def _fine(self, img, debris):
        if self.opt.fluorescence:
            return seg.intensity_feature(img, self.fine_sigma, self.opt.fine_window, debris,
                                         self.offset)
        return seg.texture_feature(img, self.fine_sigma, self.opt.fine_window, exclude=debris)

    def _masks(self, img):
        """(valid, debris or None) of one frame."""
        o = self.opt
        dark = o.dark_fraction if o.dark_fraction is not None else (0.0 if o.fluorescence else 0.15)
        valid = seg.valid_mask(img, self.window_px, dark_fraction=dark, padding=not o.fluorescence)
        debris = None
        if o.debris if o.debris is not None else not o.fluorescence:
            debris = seg.debris_mask(img, self.fine_sigma, self.window_px, o.debris_contrast,
                                     bright=o.fluorescence) & valid
            # dirt is sparse; a "debris" mask over a fifth of the frame is real structure
            # (dense dark cells, the dark gaps between bright phase-contrast cells), and masking
            # it would blind the texture measure. Off if so on the first frame (for all
            # frames), and skipped on any later frame where it happens.
            frac = float(debris.mean())
            if self._use_debris is None:
                self._use_debris = frac <= 0.2
            if not self._use_debris or frac > 0.2:
                debris = None
        return valid, debris

    def _median_at(self, lf: np.ndarray, valid: np.ndarray | None) -> float | None:
        idx = self._drift_idx
        if idx is None or len(idx) == 0:
            return None
        if valid is not None:
            idx = idx[valid.ravel()[idx]]
        if len(idx) < 100:
            return None
        return float(np.median(lf.ravel()[idx]))

    def _levels_for(self, mult: float) -> tuple[seg.Thresholds, float]:
        """Thresholds and monolayer drift reference at a ladder rung, from the first frame."""
        if mult not in self._levels:
            fr = self._first
            f0 = self._coarse(fr["img"], mult, fr["debris"])
            th = seg.thresholds(f0, fr["valid"], self.opt.threshold)
            m0 = self._median_at(np.log(f0), None)
            self._levels[mult] = (th, m0 if m0 is not None else 0.0)
        return self._levels[mult]

    def _shift(self, lf, valid, m0) -> float:
        if not self.opt.drift:
            return 0.0
        m = self._median_at(lf, valid)
        return 0.0 if m is None else m - m0

    # -------------------------------------------------------------------- selection
    def _select_initial(self, open_m: np.ndarray, window_px: float) -> np.ndarray:
        lab, n = ndi.label(open_m)
        if n == 0:
            return np.zeros_like(open_m)
        sizes = np.bincount(lab.ravel())
        sizes[0] = 0
        if self.opt.seed_point is not None:
            x, y = self.opt.seed_point
            r, c = int(round(y)), int(round(x))
            if not (0 <= r < lab.shape[0] and 0 <= c < lab.shape[1]):
                raise ValueError(f"seed_point {self.opt.seed_point} is outside the "
                                 f"{lab.shape[1]} x {lab.shape[0]} px frame")
            k = lab[r, c]
            if k == 0:  # nearest open pixel, if within two windows
                d, (ir, ic) = ndi.distance_transform_edt(lab == 0, return_indices=True)
                if d[r, c] > 2 * window_px:
                    return np.zeros_like(open_m)
                k = lab[ir[r, c], ic[r, c]]
            return lab == k
        keep = sizes >= self.opt.min_fragment * sizes.max()
        keep[0] = False
        return keep[lab]

    def _follow(self, open_m: np.ndarray) -> np.ndarray:
        # the last few wounds, so that a piece missed in one frame can be picked up again
        prev = self._recent
        reach = seg.dilate(prev, self.opt.max_growth * self.window_px)
        lab, n = ndi.label(open_m & reach)
        if n == 0:
            return np.zeros_like(open_m)
        size = np.bincount(lab.ravel(), minlength=n + 1)
        over = np.bincount(lab.ravel(), weights=prev.ravel(), minlength=n + 1)
        keep = over >= self.opt.min_overlap * np.maximum(size, 1)
        keep[0] = False
        return keep[lab]

    def _start_rung(self) -> int:
        """First ladder rung whose window fits twice into the reference wound's inradius."""
        ref = self.reference
        win = seg._bbox(ref, 1)
        r_in = float(ndi.distance_transform_edt(ref[win]).max())
        for i, m in enumerate(self.ladder):
            if 2.0 * m * self.sigma <= r_in:
                return i
        return len(self.ladder) - 1

    # -------------------------------------------------------------------- main
    def step(self, img: np.ndarray) -> FrameResult:
        """Segment and track one frame (2-D float array, any intensity scale)."""
        img = np.asarray(img, np.float32)
        if self.shape is None:
            self.shape = img.shape
        elif img.shape != self.shape:
            raise ValueError(f"frame {self.n} is {img.shape[1]} x {img.shape[0]} px, the first "
                             f"frame was {self.shape[1]} x {self.shape[0]} px")
        o = self.opt
        first = self._first is None
        if first:
            if self.sigma is None:
                region = None
                if o.fluorescence:  # bright cells away from the wound edge
                    sm = seg.smooth(img, 4.0)
                    region = seg.erode(sm > _otsu(sm), 12)
                self.sigma = seg.estimate_texture_sigma(img, region=region)
            if o.fluorescence:
                self.offset = seg.intensity_offset(img)
        valid, debris = self._masks(img)
        hole_px = np.pi * (o.max_hole * self.window_px) ** 2

        if first:
            mult = self.ladder[0]
            fc = self._coarse(img, mult, debris)
            lc = np.log(fc)
            th = seg.thresholds(fc, valid, o.threshold)
            open_m = seg.open_mask(fc, th, mult * self.sigma, valid)
            wound = seg.fill_small_holes(self._select_initial(open_m, mult * self.sigma), hole_px) & valid
            # drift reference: monolayer pixels well away from the first wound
            far = valid & ~seg.dilate(wound | open_m, 2 * self.window_px) & (lc >= th.core)
            if debris is not None:
                far &= ~debris
            idx = np.flatnonzero(far.ravel())
            if len(idx) > 200_000:
                idx = idx[:: int(np.ceil(len(idx) / 200_000))]
            self._drift_idx = idx
            self._first = dict(img=img, valid=valid, debris=debris)
            m0 = self._median_at(lc, None)
            self._levels[mult] = (th, m0 if m0 is not None else 0.0)
            used = mult
        else:
            wound = np.zeros(img.shape, bool)
            open_m = wound
            th = self._levels_for(self.ladder[0])[0]
            used = float("nan")
            if self.reference is not None:
                ref = self.reference
                for mult in self.ladder[self._start_rung():]:
                    th0, m0 = self._levels_for(mult)
                    fc = self._coarse(img, mult, debris)
                    th = th0.shifted(self._shift(np.log(fc), valid, m0))
                    om = seg.open_mask(fc, th, mult * self.sigma, valid)
                    wound = wound | self._follow(om)
                    open_m = open_m | om
                    used = mult
                    # parts of the last wound with nothing found near them: the wound has
                    # become too thin there for this window, so look again one rung finer
                    # (only where the last wound was itself thin: a wide part that is gone has
                    # been covered by advancing cells, which a finer window will not undo)
                    win = mult * self.sigma
                    thin = ref & ~seg.opening(ref, win)
                    missing = thin & ~seg.dilate(wound, 2 * win)
                    if missing.sum() <= 0.05 * ref.sum():
                        break
                wound = seg.fill_small_holes(wound, hole_px) & valid
        coarse_area = float(wound.sum())

        if o.refine and wound.any():
            ff = self._fine(img, debris)
            lff = np.log(ff)
            if first:
                self._fine_m0 = self._median_at(lff, None) or 0.0
                a = float(np.exp(self._fine_m0)) if self._drift_idx is not None and len(self._drift_idx) \
                    else float(np.median(ff[~wound]))
                inside = seg.erode(wound, 2 * self.window_px)
                if inside.sum() < 100:
                    inside = wound
                b = float(np.median(ff[inside]))
                # the linear midpoint of the two class medians
                self.fine_threshold = float(np.log(0.5 * (a + b))) if a > b else float("nan")
            if np.isfinite(self.fine_threshold):
                shift_f = self._shift(lff, valid, self._fine_m0)
                band = (used if np.isfinite(used) else self.ladder[-1]) * self.sigma
                wound = seg.refine_boundary(ff, wound, self.fine_threshold + shift_f, band,
                                            valid, debris)
                wound = seg.fill_small_holes(wound, hole_px) & valid
        if o.edge_offset and wound.any():
            wound = (seg.dilate(wound, o.edge_offset, exact=True) if o.edge_offset > 0
                     else seg.erode(wound, -o.edge_offset, exact=True)) & valid

        area = float(wound.sum())
        lost = area == 0
        if not lost:
            self.reference = wound
            self._history = (self._history + [wound])[-self.opt.memory:]
            self._recent = np.logical_or.reduce(self._history)
        lab, nreg = ndi.label(wound)
        edge = bool(wound[0].any() or wound[-1].any() or wound[:, 0].any() or wound[:, -1].any())
        if lost:
            cen = (float("nan"), float("nan"))
        else:
            cy, cx = ndi.center_of_mass(wound)
            cen = (float(cx), float(cy))
        self.n += 1
        info = dict(valid_fraction=float(valid.mean()), coarse_area_px=coarse_area,
                    window_multiple=float(used),
                    debris_fraction=float(debris.mean()) if debris is not None else 0.0)
        return FrameResult(wound, open_m, valid, area, int(nreg), edge, _perimeter(wound), cen,
                           th, float(self.sigma), lost, info=info)


def _otsu(a: np.ndarray) -> float:
    from skimage.filters import threshold_otsu

    return float(threshold_otsu(a))


def track_arrays(images, options: TrackOptions | None = None, **kw) -> list[FrameResult]:
    """Track a sequence of 2-D frames (any iterable of arrays); ``kw`` override ``options``."""
    opt = (options or TrackOptions()).replace(**kw) if kw else (options or TrackOptions())
    tr = WoundTracker(opt)
    return [tr.step(seg.as_grey(im)) for im in images]
