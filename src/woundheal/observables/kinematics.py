"""Cell kinematics: centroid velocities, velocity kymographs (Fig 1D-E; C13-C15), the angle
theta between cell velocity and the direction to the wound centre and guidance G (Fig 4A-C;
C64-C67), and the velocity-velocity correlation C_vv(r) (S13 Fig; C26, C27).

Conventions (spec section 0): r_hat points outward from the wound centre, theta_hat = z x r_hat,
v_r = v . r_hat (< 0 for a cell moving toward the wound), v_theta = v . theta_hat. Cell
velocities are centroid central differences over +-1 frame (spec 3.14), um/hr; NaN on the
first and last frame. Distances um, times min.
"""
from __future__ import annotations

import math

import numpy as np
import xarray as xr

from . import _kernels as K
from ._frames import da, frames, time_window

__all__ = ["cell_centroids", "cell_velocities", "velocity_kymograph", "signed_angle",
           "theta_samples", "theta_distribution", "theta_bin_index", "guidance",
           "guidance_all", "guidance_from_arrays", "circular_variance", "velocity_correlation",
           "velocity_correlation_arrays", "correlation_length", "radial_components",
           "speed_profile", "radial_band_width", "near_edge_speeds"]


def cell_centroids(traj) -> xr.Dataset:
    """Cell area centroids (um), areas (um^2) and perimeters (um) over (time, cell): the
    positions behind every velocity observable (Fig 1D-E, Fig 4, S13 Fig) and the shape index
    (S9, S10 Fig B)."""
    f = frames(traj)
    A, P, cx, cy = f.cells
    c = {"time": f.time}
    return xr.Dataset(dict(
        cx=da(cx, ("time", "cell"), c, "um", "cell area centroid x"),
        cy=da(cy, ("time", "cell"), c, "um", "cell area centroid y"),
        area=da(A, ("time", "cell"), c, "um^2", "cell area"),
        perimeter=da(P, ("time", "cell"), c, "um", "cell perimeter")))


def cell_velocities(traj, delta: int = 1) -> xr.Dataset:
    """Cell-centroid velocities (vx, vy), um/hr, central difference over +-``delta`` frames
    (spec 3.14 proposes one frame, 36 s; Fig 1D-E, Fig 4A, S13 Fig)."""
    f = frames(traj)
    vx, vy = f.velocity(delta)
    c = {"time": f.time}
    return xr.Dataset(dict(vx=da(vx, ("time", "cell"), c, "um hr-1", "cell velocity x"),
                           vy=da(vy, ("time", "cell"), c, "um hr-1", "cell velocity y")))


def radial_components(x, y, vx, vy, cx, cy):
    """(r, v_r, v_theta) of vectors (vx, vy) at points (x, y) about centre (cx, cy):
    r_hat outward, theta_hat = z x r_hat (spec section 0); r in the units of x, the components
    in those of v (Fig 1D-E kymographs)."""
    dx = x - cx
    dy = y - cy
    r = np.hypot(dx, dy)
    with np.errstate(invalid="ignore", divide="ignore"):
        rx = dx / r
        ry = dy / r
    return r, vx * rx + vy * ry, -vx * ry + vy * rx


def _binned_means(tidx, dist, values, T, bw, nb):
    ok = np.isfinite(dist) & (dist >= 0)
    for v in values:
        ok &= np.isfinite(v)
    b = np.floor(dist[ok] / bw).astype(np.int64)
    keep = b < nb
    key = tidx[ok][keep] * nb + b[keep]
    cnt = np.bincount(key, minlength=T * nb).reshape(T, nb)
    out = []
    for v in values:
        s = np.bincount(key, weights=v[ok][keep], minlength=T * nb).reshape(T, nb)
        with np.errstate(invalid="ignore", divide="ignore"):
            out.append(np.where(cnt > 0, s / np.maximum(cnt, 1), np.nan))
    return cnt, out


def velocity_kymograph(traj, by: str = "centre", bin_width: float = 2.0, r_max=None,
                       centre: str = "auto", delta: int = 1) -> xr.Dataset:
    """Kymographs of bin-mean v_r and |v_theta| of cell centroids (um/hr) over (time, r)
    (Fig 1D, 1E; C13-C15).

    ``by="centre"``: r is the distance from the wound centre (``centre="auto"``: c_w(0) for a
    circular wound, c_w(t) otherwise; spec 3.14); ``by="boundary"``: r is the distance of the
    centroid from the wound boundary (C13-C15). Bins [k bw, (k+1) bw), coordinate = bin centre.
    ``n_cells`` counts the cells per bin. The velocity components are always about the centre.
    ``delta``: velocity stencil, +-frames.
    """
    f = frames(traj)
    _, _, cx, cy = f.cells
    vx, vy = f.velocity(delta)
    wx, wy = f.centre(centre)
    r, vr, vt = radial_components(cx, cy, vx, vy, wx[:, None], wy[:, None])
    if by == "centre":
        dist = r
    elif by == "boundary":
        dist = f.centroid_wound_distance
    else:
        raise ValueError(f"by must be 'centre' or 'boundary', got {by!r}")
    if r_max is None:
        r_max = float(np.nanmax(dist)) if np.isfinite(dist).any() else bin_width
    nb = max(1, int(math.ceil(r_max / bin_width)))
    T = f.n_frames
    tidx = np.broadcast_to(np.arange(T)[:, None], dist.shape).ravel()
    cnt, (mvr, mvt) = _binned_means(tidx, dist.ravel(), [vr.ravel(), np.abs(vt).ravel()], T,
                                    bin_width, nb)
    rc = (np.arange(nb) + 0.5) * bin_width
    c = {"time": f.time, "r": rc}
    rname = "distance from the wound centre" if by == "centre" else "distance from the wound boundary"
    out = xr.Dataset(dict(
        v_r=da(mvr, ("time", "r"), c, "um hr-1", "bin-mean radial velocity v_r (outward > 0)",
               figure="Fig 1D"),
        abs_v_theta=da(mvt, ("time", "r"), c, "um hr-1", "bin-mean |v_theta|", figure="Fig 1E"),
        n_cells=da(cnt, ("time", "r"), c, "1", "cells per bin")))
    out["r"].attrs.update(units="um", long_name=rname)
    out.attrs.update(by=by, centre=centre, bin_width=bin_width)
    return out


def signed_angle(ux, uy, vx, vy):
    """Signed angle (rad, in (-pi, pi]) from vector u to vector v (CCW positive); theta of
    Fig 4A-B when u = c_w - c_i and v = v_i."""
    th = np.arctan2(ux * vy - uy * vx, ux * vx + uy * vy)
    return np.where(th <= -np.pi, np.pi, th)


def guidance_from_arrays(x, y, vx, vy, cx, cy) -> float:
    """Guidance G (1, float) of one set of cells at (x, y) um with velocities (vx, vy) about the
    wound centre (cx, cy): the fraction with v . (c_w - c) > 0 over finite, non-zero velocities
    (Fig 4C; the array form of :func:`guidance`)."""
    d = (cx - x) * vx + (cy - y) * vy
    ok = np.isfinite(d) & ((vx != 0) | (vy != 0))
    return float(np.mean(d[ok] > 0)) if ok.any() else np.nan


def theta_samples(traj, within: float = 30.0, cells: str = "near", delta: int = 1) -> xr.Dataset:
    """Samples of theta, the signed angle (rad, (-pi, pi]) from the direction c_i -> c_w(t) to
    the cell velocity v_i (Fig 4A-B; C64, C65; spec A29), over frames in [0, t_c] (t_end for
    censored runs). ``cells="near"``: centroids within ``within`` um of the wound boundary;
    ``cells="all"``: every cell not on the tissue's outer boundary. ``delta``: velocity
    stencil, +-frames."""
    f = frames(traj)
    _, _, cx, cy = f.cells
    vx, vy = f.velocity(delta)
    wx, wy = f.centre("current")
    tm = time_window(f.time, 0.0, f.closure["window"])[:, None]
    if cells == "near":
        d = f.centroid_wound_distance
        sel = tm & (d <= within)
    elif cells == "all":
        sel = tm & ~f.outer_cells
    else:
        raise ValueError(f"cells must be 'near' or 'all', got {cells!r}")
    ux = wx[:, None] - cx
    uy = wy[:, None] - cy
    sel &= np.isfinite(vx) & np.isfinite(vy) & ((vx != 0) | (vy != 0)) & np.isfinite(ux)
    ti, ci = np.nonzero(sel)
    th = signed_angle(ux[ti, ci], uy[ti, ci], vx[ti, ci], vy[ti, ci])
    return xr.Dataset(dict(
        theta=da(th, "sample", units="rad", long_name="angle from c_i->c_w to v_i", figure="Fig 4B"),
        time=da(f.time[ti], "sample", units="min", long_name="frame time"),
        cell=da(ci, "sample", units="index", long_name="cell"),
        speed=da(np.hypot(vx[ti, ci], vy[ti, ci]), "sample", units="um hr-1", long_name="|v_i|")),
        attrs=dict(cells=cells, within_um=within))


def theta_bin_index(theta, n_bins: int = 24):
    """Bin index (0 .. n_bins-1) of each angle (rad) for n_bins bins centred on k 2pi/n_bins (so
    one bin is centred on theta = 0 and one on +-pi); the binning of P(theta), Fig 4B."""
    w = 2 * np.pi / n_bins
    return np.mod(np.round(np.asarray(theta) / w).astype(np.int64), n_bins)


def theta_distribution(theta, n_bins: int = 24) -> xr.DataArray:
    """Normalised density P(theta) (1/rad) in ``n_bins`` bins (Fig 4B), integrating to 1;
    bin centres in (-pi, pi], one centred on 0 and one on pi."""
    theta = np.asarray(theta, dtype=float)
    theta = theta[np.isfinite(theta)]
    w = 2 * np.pi / n_bins
    cnt = np.bincount(theta_bin_index(theta, n_bins), minlength=n_bins).astype(float)
    centres = np.arange(n_bins) * w
    centres = np.where(centres > np.pi + 1e-12, centres - 2 * np.pi, centres)
    order = np.argsort(centres)
    dens = cnt / (max(theta.size, 1) * w)
    return da(dens[order], "theta", {"theta": centres[order]}, "rad-1",
              "probability density of theta", figure="Fig 4B", n_samples=int(theta.size))


def circular_variance(theta) -> xr.DataArray:
    """Circular variance 1 - |<exp(i theta)>| of angles ``theta`` (rad), 0-d, units 1: 0 for a
    delta peak, 1 for a uniform distribution (the width of P(theta) in Fig 4B; C65)."""
    theta = np.asarray(theta, dtype=float)
    theta = theta[np.isfinite(theta)]
    cv = float(1.0 - np.hypot(np.cos(theta).mean(), np.sin(theta).mean())) if theta.size else np.nan
    return da(cv, (), units="1", long_name="circular variance of theta", figure="Fig 4B, C65")


def _guidance(th, long_name):
    g = float(np.mean(np.abs(th) < np.pi / 2)) if th.size else np.nan
    return da(g, (), units="1", long_name=long_name, figure="Fig 4C", n_samples=int(th.size))


def guidance(traj, within: float = 30.0, delta: int = 1) -> xr.DataArray:
    """Collective guidance G (0-d, units 1, in [0, 1]; 1/2 for undirected motion, 1 when every
    cell moves toward the wound) = fraction of samples with v_i . (c_w - c_i) > 0, i.e. the
    integral of P(theta) over (-pi/2, pi/2), over cells within ``within`` um of the wound
    boundary and frames in [0, t_c] (t_end if censored) (Fig 4C; C66, C67; spec A29).
    ``n_samples`` attribute: the (cell, frame) samples behind it."""
    th = theta_samples(traj, within=within, cells="near", delta=delta)["theta"].values
    return _guidance(th, f"guidance G, cells within {within:g} um of the wound")


def guidance_all(traj, delta: int = 1) -> xr.DataArray:
    """Guidance G (0-d, units 1) over all cells not on the tissue's outer boundary (Fig 4C
    variant; spec 3.14)."""
    th = theta_samples(traj, cells="all", delta=delta)["theta"].values
    return _guidance(th, "guidance G, all cells off the outer boundary")


def _boundary_samples(f, delta: int = 1):
    """Per (frame, cell): distance from the wound boundary (um), |v_r| and |v_theta| (um/hr)
    about the kymograph centre (``auto``), each (T, C)."""
    _, _, cx, cy = f.cells
    vx, vy = f.velocity(delta)
    wx, wy = f.centre("auto")
    _, vr, vt = radial_components(cx, cy, vx, vy, wx[:, None], wy[:, None])
    return f.centroid_wound_distance, np.abs(vr), np.abs(vt)


def speed_profile(traj, lo: float, hi: float, bin_width: float = 5.0, d_max: float = 50.0,
                  delta: int = 1) -> xr.Dataset:
    """Bin-mean |v_r| and |v_theta| (um/hr) of cell centroids against their distance d (um) from
    the wound boundary, pooled over the cell-frame samples with t in [lo, hi] (min); bins
    [k bw, (k+1) bw) up to ``d_max``, coordinate = bin centre; ``n`` counts samples (C13)."""
    f = frames(traj)
    d, ar, at = _boundary_samples(f, delta)
    m = time_window(f.time, lo, hi)
    nb = max(1, int(math.ceil(d_max / bin_width)))
    dd, rr, tt = d[m].ravel(), ar[m].ravel(), at[m].ravel()
    cnt, (mr, mt) = _binned_means(np.zeros(dd.size, np.int64), dd, [rr, tt], 1, bin_width, nb)
    c = {"d": (np.arange(nb) + 0.5) * bin_width}
    out = xr.Dataset(dict(
        abs_v_r=da(mr[0], ("d",), c, "um hr-1", "bin-mean |v_r|", figure="Fig 1D, C13"),
        abs_v_theta=da(mt[0], ("d",), c, "um hr-1", "bin-mean |v_theta|", figure="Fig 1E, C13"),
        n=da(cnt[0], ("d",), c, "1", "cell-frame samples per bin")))
    out["d"].attrs.update(units="um", long_name="distance from the wound boundary")
    out.attrs.update(window_min=f"[{lo:g}, {hi:g}]", bin_width=bin_width)
    return out


def radial_band_width(traj, bin_width: float = 5.0, d_max: float = 50.0, min_count: int = 3,
                      delta: int = 1) -> xr.DataArray:
    """Width w(t) (um) of the band of high radial speed (Fig 1D, C14): per frame, the centre of
    the first distance bin (from the wound boundary) whose bin-mean |v_r| drops below half that
    of the first occupied bin (>= ``min_count`` cells); ``d_max`` if none does within it; NaN
    where no bin is occupied or the first occupied one has zero speed. The first occupied bin,
    because wound-edge centroids sit about half a cell (5-6 um) from the boundary, so [0, 5) um
    is usually empty or holds one or two cells (docs/claims.md)."""
    f = frames(traj)
    d, ar, _ = _boundary_samples(f, delta)
    T = f.n_frames
    nb = max(1, int(math.ceil(d_max / bin_width)))
    tidx = np.broadcast_to(np.arange(T)[:, None], d.shape).ravel()
    cnt, (mr,) = _binned_means(tidx, d.ravel(), [ar.ravel()], T, bin_width, nb)
    centres = (np.arange(nb) + 0.5) * bin_width
    w = np.full(T, np.nan)
    for t in range(T):
        occ = np.nonzero(cnt[t] >= min_count)[0]
        if occ.size == 0 or not mr[t, occ[0]] > 0:
            continue
        k = occ[0]
        below = np.nonzero(mr[t, k + 1:] < 0.5 * mr[t, k])[0]
        w[t] = centres[k + 1 + below[0]] if below.size else float(d_max)
    return da(w, ("time",), {"time": f.time}, "um", "band width of high |v_r| (half the first-bin value)",
              figure="Fig 1D, C14")


def near_edge_speeds(traj, lo: float, hi: float, d_near: float = 10.0, delta: int = 1) -> xr.Dataset:
    """Mean |v_theta| and |v_r| (um/hr) over the cell-frame samples within ``d_near`` um of the
    wound boundary with t in [lo, hi] (min), and their ratio (Fig 1E, C15)."""
    f = frames(traj)
    d, ar, at = _boundary_samples(f, delta)
    m = time_window(f.time, lo, hi)[:, None] & np.isfinite(d) & (d >= 0) & (d < d_near) \
        & np.isfinite(ar) & np.isfinite(at)
    vt = float(at[m].mean()) if m.any() else np.nan
    vr = float(ar[m].mean()) if m.any() else np.nan
    ratio = vt / vr if m.any() and vr > 0 else np.nan
    return xr.Dataset(dict(
        abs_v_theta=da(vt, (), units="um hr-1", long_name=f"mean |v_theta|, d < {d_near:g} um", figure="C15"),
        abs_v_r=da(vr, (), units="um hr-1", long_name=f"mean |v_r|, d < {d_near:g} um", figure="C15"),
        ratio=da(ratio, (), units="1", long_name="mean |v_theta| / mean |v_r|", figure="C15"),
        n=da(int(m.sum()), (), units="1", long_name="cell-frame samples")))


def velocity_correlation_arrays(x, y, vx, vy, bin_width: float = 2.0, n_bins: int = 50):
    """Pair sums for C_vv (S13 Fig) of one frame, positions in um, velocities in any unit u:
    (sum of v_i.v_j per ``bin_width``-um bin over pairs i < j (u^2), pair counts per bin, sum of
    |v|^2 (u^2), number of velocities). Non-finite velocities are dropped."""
    ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(vx) & np.isfinite(vy)
    x, y, vx, vy = (np.ascontiguousarray(a[ok], dtype=np.float64) for a in (x, y, vx, vy))
    num = np.zeros(n_bins)
    cnt = np.zeros(n_bins, np.int64)
    K.pair_correlation(x, y, vx, vy, float(bin_width), n_bins, num, cnt)
    return num, cnt, float(np.sum(vx * vx + vy * vy)), int(x.size)


def velocity_correlation(traj, targets=(0.1, 0.3, 0.5, 0.7, 0.9), half_window: float = 0.05,
                         bin_width: float = 2.0, r_max: float | None = None,
                         windows=None, delta: int = 1) -> xr.DataArray:
    """Velocity-velocity correlation C_vv(r) = <v_i . v_j>_{|r_ij| in bin} / <|v|^2> (1), with no
    mean subtraction (S13 Fig caption, spec A30), over all pairs of cell-centroid velocities in
    the same frame, ``bin_width`` um bins (coordinate = bin centre), pooled over the frames
    within +-``half_window`` t_c of each target time t/t_c (spec 3.14; C26, C27).
    ``windows``: explicit list of (lo, hi) in units of t_c instead of the targets (e.g.
    [(0.1, 0.5)] for C26's correlation length). Censored runs use t_end for t_c. ``delta``:
    velocity stencil, +-frames."""
    f = frames(traj)
    _, _, cx, cy = f.cells
    vx, vy = f.velocity(delta)
    if r_max is None:
        span = np.nanmax(cx) - np.nanmin(cx), np.nanmax(cy) - np.nanmin(cy)
        r_max = float(np.hypot(*span))
    nb = max(1, int(math.ceil(r_max / bin_width)))
    tc = f.closure["window"]
    if windows is None:
        windows = [(g - half_window, g + half_window) for g in targets]
        coord = ("t_over_tc", np.asarray(targets, dtype=float))
    else:
        coord = ("window", np.arange(len(windows)))
    out = np.full((len(windows), nb), np.nan)
    pairs = np.zeros((len(windows), nb), np.int64)
    for w, (lo, hi) in enumerate(windows):
        num = np.zeros(nb)
        cnt = np.zeros(nb, np.int64)
        v2 = 0.0
        nv = 0
        for t in np.nonzero(time_window(f.time, lo * tc, hi * tc))[0]:
            a, b, c, d = velocity_correlation_arrays(cx[t], cy[t], vx[t], vy[t], bin_width, nb)
            num += a
            cnt += b
            v2 += c
            nv += d
        pairs[w] = cnt
        if nv and v2 > 0:
            with np.errstate(invalid="ignore", divide="ignore"):
                out[w] = np.where(cnt > 0, num / np.maximum(cnt, 1), np.nan) / (v2 / nv)
    rc = (np.arange(nb) + 0.5) * bin_width
    res = da(out, (coord[0], "r"), {coord[0]: coord[1], "r": rc}, "1",
             "velocity-velocity correlation C_vv(r)", figure="S13 Fig")
    res = res.assign_coords(n_pairs=((coord[0], "r"), pairs))
    res["r"].attrs.update(units="um", long_name="pair separation")
    if windows is not None and coord[0] == "window":
        res = res.assign_coords(window_lo=("window", [w[0] for w in windows]),
                                window_hi=("window", [w[1] for w in windows]))
    return res


def correlation_length(cvv: xr.DataArray, level: float = 0.0, min_pairs: int = 20) -> xr.DataArray:
    """Distance r (um, 0-d DataArray) at which C_vv(r) drops to ``level`` (0: zero crossing xi;
    1/e: xi_1/e; S13 Fig, C26), by linear interpolation between bin centres.

    The search starts at the first local maximum of C_vv over r > 0 after the leading bins with
    C_vv <= 0: below one cell diameter the few close centroid pairs (small cells around a T1)
    are often anti-correlated, and a literal "first crossing" would report that sub-cellular
    distance. If the curve is already at or below
    ``level`` at its peak, the length is interpolated from C_vv(0) = 1 (a velocity with itself).
    Bins with fewer than ``min_pairs`` pairs are skipped when the DataArray carries
    ``n_pairs``. NaN if the curve never drops to ``level``."""
    c = np.asarray(cvv.values, dtype=float)
    r = np.asarray(cvv["r"].values, dtype=float)
    ok = np.isfinite(c)
    if "n_pairs" in cvv.coords:
        ok &= np.asarray(cvv["n_pairs"].values) >= min_pairs
    if not ok.any():
        return _length(np.nan, level)
    c = np.r_[1.0, c[ok]]
    r = np.r_[0.0, r[ok]]
    # the leading anti-correlated bins (C_vv <= 0) are skipped before climbing to the first
    # local maximum; a global argmax could pick a sparse far bin
    pos = np.nonzero(c[1:] > 0)[0]
    p = 1 + int(pos[0]) if pos.size else 1
    while p + 1 < c.size and c[p + 1] > c[p]:
        p += 1
    below = np.nonzero(c[p:] <= level)[0]
    if below.size == 0:
        return _length(np.nan, level)
    k = p + below[0]
    j = 0 if k == p else k - 1
    return _length(float(r[j] + (c[j] - level) / (c[j] - c[k]) * (r[k] - r[j])), level)


def _length(value, level):
    return da(value, (), units="um", long_name=f"distance where C_vv(r) falls to {level:.3g}",
              figure="S13 Fig, C26")
