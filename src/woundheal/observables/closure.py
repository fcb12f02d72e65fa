"""Wound closure: A(t), closure times with censoring, effective radius, edge speed, purse-string
coverage, the closure time scale tau (Fig 1G, Fig 2A/C/E, Fig 3A, Fig 4E, S2 Fig F, S4 Fig,
S7 Fig B, S14 Fig; claims C01-C08, C24, C25, C86).

Units: areas um^2, lengths um, times min (the trajectory's), speeds um/hr.
"""
from __future__ import annotations

import math

import numpy as np
import xarray as xr

from ._frames import da, frames

__all__ = ["wound_area", "area_ratio", "closure_times", "effective_radius", "edge_velocity",
           "purse_string_coverage", "purse_string_coverage_geometric", "closure_timescale",
           "edge_speed_fit", "central_difference", "moving_average"]


def wound_area(traj) -> xr.DataArray:
    """Wound area A(t), um^2: shoelace area summed over all wound loops (spec 3.14; Fig 1G)."""
    f = frames(traj)
    return da(f.area, "time", {"time": f.time}, "um^2", "wound area A(t)", figure="Fig 1G")


def area_ratio(traj) -> xr.DataArray:
    """A(t)/A(0) (1), the quantity Fig 1G plots on a log axis."""
    f = frames(traj)
    return da(f.area / f.area[0], "time", {"time": f.time}, "1", "relative wound area A(t)/A(0)",
              figure="Fig 1G")


def closure_times(traj) -> xr.Dataset:
    """Closure time t_c (first recorded time with A <= closure_fraction A(0), default 1 %) and
    t_c5 (5 %), min (spec A04; Fig 1G, 2A/C/E, 3A, 4E, S4, S7 B, S14). A run that never reaches
    the threshold is censored: ``closure_time`` is NaN, ``censored`` is 1, and
    ``closure_time_capped`` is the last recorded time (T_max), which rank tests use (A32)."""
    f = frames(traj)
    c = f.closure
    out = xr.Dataset()
    out["closure_time"] = da(c["tc"], (), units="min", long_name="closure time t_c (A <= "
                             f"{c['fraction']:g} A0); NaN if censored", figure="Fig 1G, 2A, 3A, 4E")
    out["closure_time_5pct"] = da(c["tc5"], (), units="min", long_name="time to A <= 0.05 A0 (t_c5)")
    out["censored"] = da(np.int8(c["censored"]), (), units="1",
                         long_name="1 if the wound did not close by the end of the run (A04, A32)")
    out["closure_time_capped"] = da(c["window"], (), units="min",
                                    long_name="t_c, or the last recorded time for censored runs (rank tests, A32)")
    out["initial_wound_area"] = da(float(f.area[0]), (), units="um^2", long_name="A(0)")
    return out


def effective_radius(traj) -> xr.DataArray:
    """R_eff(t) = sqrt(A/pi), um (spec 3.14): the radius whose rate is the edge velocity of
    Fig 3F (mu_eff) and C24, C25."""
    f = frames(traj)
    return da(np.sqrt(np.maximum(f.area, 0.0) / math.pi), "time", {"time": f.time}, "um",
              "effective wound radius sqrt(A/pi)", figure="Fig 3F, C24, C25")


def central_difference(t, y, half_width: int = 2):
    """dy/dt (units of y per unit of t) by central differences over +-``half_width`` samples; the
    stencil shrinks near the ends (down to a one-sided first difference at the first and last
    sample) so that every sample has an estimate. Helper of :func:`edge_velocity` (Fig 3F)."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    n = t.size
    out = np.full(n, np.nan)
    if n < 2:
        return out
    idx = np.arange(n)
    h = np.minimum(np.minimum(idx, n - 1 - idx), half_width)
    lo = idx - h
    hi = idx + h
    one = h == 0  # end points: one-sided
    lo[one & (idx == 0)] = 0
    hi[one & (idx == 0)] = 1
    lo[one & (idx == n - 1)] = n - 2
    hi[one & (idx == n - 1)] = n - 1
    out = (y[hi] - y[lo]) / (t[hi] - t[lo])
    return out


def moving_average(y, width: int = 5):
    """Centred moving average (units of y) over ``width`` samples (odd), window shrinking at the
    ends; NaNs are skipped. Helper of :func:`edge_velocity` (smoothed v_r of Fig 3F, A28)."""
    y = np.asarray(y, dtype=float)
    n = y.size
    h = width // 2
    out = np.full(n, np.nan)
    for i in range(n):
        w = y[max(0, i - h):min(n, i + h + 1)]
        w = w[np.isfinite(w)]
        if w.size:
            out[i] = w.mean()
    return out


def edge_velocity(traj, smooth: bool = False) -> xr.DataArray:
    """Wound-edge radial velocity v_r,edge = dR_eff/dt, um/hr (negative while closing): central
    differences over +-2 frames (spec 3.14); ``smooth=True`` additionally averages over 5
    frames (spec A28, used by mu_eff for Fig 3F and by C25)."""
    f = frames(traj)
    R = np.sqrt(np.maximum(f.area, 0.0) / math.pi)
    v = central_difference(f.t_hr, R, 2)
    name = "dR_eff/dt, central difference +-2 frames"
    if smooth:
        v = moving_average(v, 5)
        name += ", 5-frame moving average"
    return da(v, "time", {"time": f.time}, "um hr-1", name, figure="Fig 3F")


def purse_string_coverage(traj) -> xr.DataArray:
    """Purse-string coverage(t): wound perimeter on PS cells / total wound perimeter (1), as the
    simulator records it (``purse_string_fraction``; Fig 1G inset, C04-C06)."""
    f = frames(traj)
    return da(np.asarray(f.ds["purse_string_fraction"].values, dtype=float), "time",
              {"time": f.time}, "1", "purse-string coverage of the wound perimeter", figure="Fig 1G inset")


def purse_string_coverage_geometric(traj) -> xr.DataArray:
    """Purse-string coverage recomputed from the recorded geometry (wound edges owned by cells
    with ``cell_mode`` = 2, by length), 1; a check of ``purse_string_fraction`` (Fig 1G inset,
    C04-C06)."""
    f = frames(traj)
    out = np.full(f.n_frames, np.nan)
    for t in range(f.n_frames):
        slots, start = f.wound_loops[t]
        if slots.size < 2:
            continue
        own = f.wound_owner[t]
        x = f.vx[t, slots]
        y = f.vy[t, slots]
        nxt = np.arange(slots.size) + 1
        loop_of = np.searchsorted(start, np.arange(slots.size), side="right") - 1
        wrap = nxt == start[1:][loop_of]
        nxt[wrap] = start[loop_of[wrap]]
        el = np.hypot(x[nxt] - x, y[nxt] - y)
        ps = np.zeros(slots.size, bool)
        ok = own >= 0
        ps[ok] = f.mode[t, own[ok]] == 2
        tot = el.sum()
        out[t] = el[ps].sum() / tot if tot > 0 else np.nan
    return da(out, "time", {"time": f.time}, "1", "purse-string coverage (from geometry)",
              figure="Fig 1G inset")


def closure_timescale(traj, lo: float = 0.05, hi: float = 1.0) -> xr.DataArray:
    """Closure time scale tau (min, 0-d) from a linear fit of ln A(t) over A in [lo, hi] A(0),
    i.e. A(t) = A(0) exp(-t/tau) (the S12 Fig analog of the experiments' time scale, C86). NaN
    with fewer than 3 frames in the range or a non-decreasing area."""
    f = frames(traj)
    a = f.area / f.area[0]
    m = (a >= lo) & (a <= hi) & (a > 0)
    tau = np.nan
    if m.sum() >= 3:
        slope = np.polyfit(f.time[m], np.log(a[m]), 1)[0]
        tau = float(-1.0 / slope) if slope < 0 else np.nan
    return da(tau, (), units="min", long_name=f"tau of A(t) = A(0) exp(-t/tau), fit over A in [{lo:g}, {hi:g}] A(0)",
              figure="S12 Fig, C86")


def edge_speed_fit(traj, skip_min: float = 3.0, lo: float = 0.05):
    """Linear fit R_eff(t) = R0 - v t over A in [lo, 1] A(0) after the first ``skip_min`` min
    (C24, the constant crawling edge speed behind Fig 1G and S5 Fig A). Returns the pair
    (v, R^2) as 0-d DataArrays: v in um/hr (> 0 while closing), R^2 in 1."""
    f = frames(traj)
    R = np.sqrt(np.maximum(f.area, 0.0) / math.pi)
    a = f.area / f.area[0]
    m = (a >= lo) & (f.time >= skip_min)
    v = r2 = np.nan
    if m.sum() >= 3:
        th = f.t_hr[m]
        coef = np.polyfit(th, R[m], 1)
        res = R[m] - np.polyval(coef, th)
        ss = np.sum((R[m] - R[m].mean()) ** 2)
        v = float(-coef[0])
        r2 = float(1.0 - np.sum(res ** 2) / ss) if ss > 0 else np.nan
    return (da(v, (), units="um hr-1", long_name="closing speed -dR_eff/dt of the linear fit", figure="C24"),
            da(r2, (), units="1", long_name="R^2 of the linear R_eff(t) fit", figure="C24"))
