"""Topology: T1 rates from the event log (Fig 4D; C68-C70, C73; spec 3.14, A26) and the
leading-edge cell count and its loss by intercalation (S12 Fig analog; C86).

T1 kinds (trajectory contract): 0 internal, 1 wound removal (a cell leaves the leading edge),
2 wound insertion (a cell joins it), 3 outer boundary. Rates are events/hr over [0, t_c]
(t_end for censored runs).
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from ._frames import da, first_crossing, frames, time_window
from . import _kernels as K

__all__ = ["t1_log", "t1_rates", "leading_edge_count", "leading_edge_loss"]


def _reversal_pairs(t, kind, va, vb, cells, window):
    """Indices matched as (flip, flip-back) pairs: a later event within ``window`` (same time
    units as t) on the same junction (same unordered vertex pair, or the two cell pairs
    swapped), each event used at most once."""
    order = np.argsort(t, kind="stable")
    used = np.zeros(t.size, bool)
    partner = np.full(t.size, -1, np.int64)
    for a_pos, i in enumerate(order):
        if used[i]:
            continue
        pi = {int(va[i]), int(vb[i])}
        lose_i = frozenset(int(c) for c in cells[i, :2] if c >= 0)
        gain_i = frozenset(int(c) for c in cells[i, 2:] if c >= 0)
        for j in order[a_pos + 1:]:
            if t[j] - t[i] > window:
                break
            if used[j]:
                continue
            same_edge = {int(va[j]), int(vb[j])} == pi
            lose_j = frozenset(int(c) for c in cells[j, :2] if c >= 0)
            gain_j = frozenset(int(c) for c in cells[j, 2:] if c >= 0)
            swapped = bool(lose_i) and lose_j == gain_i and gain_j == lose_i
            if same_edge or swapped:
                used[i] = used[j] = True
                partner[i], partner[j] = j, i
                break
    return partner


def t1_log(traj, reversal_steps: int = 10) -> xr.Dataset:
    """The T1 event log over ``t1_event`` (time min, kind, vertex ids) with a ``reversal_of``
    column: the index of the event this one undoes or is undone by (within ``reversal_steps``
    steps), -1 otherwise (spec 3.14 "net" T1s); the events behind the rates of Fig 4D."""
    f = frames(traj)
    ds = f.ds
    if "t1_time" not in ds:
        raise ValueError("trajectory has no T1 event log")
    t = np.asarray(ds["t1_time"].values, dtype=float)
    kind = np.asarray(ds["t1_kind"].values, dtype=np.int64)
    va = np.asarray(ds["t1_vertex_a"].values, dtype=np.int64)
    vb = np.asarray(ds["t1_vertex_b"].values, dtype=np.int64)
    cells = np.asarray(ds["t1_cells"].values, dtype=np.int64).reshape(-1, 4) if t.size else np.zeros((0, 4), np.int64)
    win = reversal_steps * f.dt_hr * 60.0 * (1 + 1e-9)
    partner = _reversal_pairs(t, kind, va, vb, cells, win)
    return xr.Dataset(dict(
        time=da(t, "t1_event", units="min", long_name="time of the T1"),
        kind=da(kind, "t1_event", units="1", long_name="0 internal, 1 wound removal, 2 wound insertion, 3 outer"),
        vertex_a=da(va, "t1_event", units="index", long_name="persistent vertex id"),
        vertex_b=da(vb, "t1_event", units="index", long_name="persistent vertex id"),
        reversal_of=da(partner, "t1_event", units="index",
                       long_name=f"matched flip/flip-back event within {reversal_steps} steps, -1 if none")))


def _event_wound_distance(f, t_ev, va, vb):
    """Distance (um) of each T1 from the wound boundary: the junction midpoint (or whichever
    vertex is present) in the first frame at or after the event."""
    out = np.full(t_ev.size, np.nan)
    if not f.has_geometry or t_ev.size == 0:
        return out
    fr = np.clip(np.searchsorted(f.time, t_ev - 1e-9), 0, f.n_frames - 1)
    maps = {}
    for e in range(t_ev.size):
        t = int(fr[e])
        if t not in maps:
            maps[t] = f.slot_of_id(t)
        m = maps[t]
        pts = [m[i] for i in (va[e], vb[e]) if 0 <= i < m.size and m[i] >= 0]
        if not pts:
            continue
        px = np.array([f.vx[t, pts].mean()])
        py = np.array([f.vy[t, pts].mean()])
        lx, ly, start = f.loop_xy(t)
        if lx.size >= 2:
            out[e] = K.distance_to_loops(px, py, lx, ly, start)[0]
    return out


def t1_rates(traj, reversal_steps: int = 10, near: float = 30.0) -> xr.Dataset:
    """T1 rates in the wounded tissue over [0, t_c] (Fig 4D; C68-C70, C73; spec 3.14, A26):

    - ``t1_rate``: accepted T1s excluding outer-boundary ones, per hr (primary);
    - ``t1_rate_per_cell``: the same per cell, per cell per hr;
    - ``t1_rate_wound_boundary``: wound insertions and removals, per hr;
    - ``t1_rate_net``: excluding every flip/flip-back pair on the same junction within
      ``reversal_steps`` steps, per hr;
    - ``t1_rate_near_wound_per_cell``: non-outer T1s within ``near`` um of the wound boundary,
      net of flip-backs, per cell (mean count of cells with centroids within ``near`` um) per hr;
    - ``t1_count``: the number behind ``t1_rate``.
    """
    f = frames(traj)
    log = t1_log(f, reversal_steps)
    win = f.closure["window"]
    hr = win / 60.0
    t = log["time"].values
    kind = log["kind"].values
    inwin = time_window(t, 0.0, win)
    inner = inwin & (kind != 3)
    partner = log["reversal_of"].values
    net = inner & ~((partner >= 0) & inner[np.maximum(partner, 0)])
    n_cells = max(f.n_cells, 1)
    rate = lambda n: float(n) / hr if hr > 0 else np.nan  # noqa: E731
    out = xr.Dataset()
    out["t1_rate"] = da(rate(inner.sum()), (), units="hr-1",
                        long_name="T1s per hr over [0, t_c], outer boundary excluded", figure="Fig 4D")
    out["t1_rate_per_cell"] = da(rate(inner.sum()) / n_cells, (), units="cell-1 hr-1",
                                 long_name="T1s per cell per hr (outer excluded)")
    out["t1_rate_wound_boundary"] = da(rate((inner & ((kind == 1) | (kind == 2))).sum()), (),
                                       units="hr-1", long_name="wound-boundary T1s per hr")
    out["t1_rate_net"] = da(rate(net.sum()), (), units="hr-1",
                            long_name=f"T1s per hr net of flip-backs within {reversal_steps} steps")
    out["t1_count"] = da(int(inner.sum()), (), units="1", long_name="T1s over [0, t_c], outer excluded")
    near_rate = np.nan
    if f.has_geometry:
        va = log["vertex_a"].values
        vb = log["vertex_b"].values
        d = _event_wound_distance(f, t, va, vb)
        n_near = (net & (d <= near)).sum()
        dc = f.centroid_wound_distance
        tm = time_window(f.time, 0.0, win)
        cells_near = np.nanmean(np.sum(dc[tm] <= near, axis=1)) if tm.any() else np.nan
        if cells_near and cells_near > 0 and hr > 0:
            near_rate = float(n_near) / cells_near / hr
    out["t1_rate_near_wound_per_cell"] = da(near_rate, (), units="cell-1 hr-1",
                                            long_name=f"net T1s within {near:g} um of the wound per near-wound cell per hr (A26)")
    return out


def leading_edge_count(traj) -> xr.DataArray:
    """Number of distinct leading-edge (wound-edge) cells per frame (1), from the geometry when
    recorded, else the ``n_wound_cells`` series (S12 Fig analog, C86)."""
    f = frames(traj)
    if f.has_geometry:
        n = f.wound_cells.sum(axis=1)
    else:
        n = np.asarray(f.ds["n_wound_cells"].values)
    return da(n, "time", {"time": f.time}, "1", "leading-edge cells", figure="S12 Fig")


def leading_edge_loss(traj, at_fraction: float = 0.2) -> xr.Dataset:
    """Leading-edge cell loss by intercalation (S12 Fig analog, C86), a Dataset of 0-d
    variables: ``initial`` leading-edge cells (1), ``fractional_loss`` = (initial leading-edge
    cells no longer on the edge) / initial (1), measured at the first frame with
    A <= ``at_fraction`` A(0) (``reached`` = 0 if the wound never got there; then at the last
    frame), that frame's ``time`` (min), and ``removal_t1s`` = wound-removal T1s up to it (1)."""
    f = frames(traj)
    f.require_geometry()
    t_at = first_crossing(f.time, f.area, at_fraction)
    reached = bool(np.isfinite(t_at))
    k = int(np.searchsorted(f.time, t_at)) if reached else f.n_frames - 1
    w0 = f.wound_cells[0]
    n0 = int(w0.sum())
    lost = int((w0 & ~f.wound_cells[k]).sum())
    rem = 0
    if "t1_time" in f.ds:
        tt = np.asarray(f.ds["t1_time"].values)
        kk = np.asarray(f.ds["t1_kind"].values)
        rem = int(((kk == 1) & (tt <= f.time[k] + 1e-9)).sum())
    vals = dict(initial=(n0, "1", "leading-edge cells at t = 0"),
                fractional_loss=(lost / n0 if n0 else np.nan, "1",
                                 f"fraction of the initial leading-edge cells off the edge at A = {at_fraction:g} A(0)"),
                reached=(np.int8(reached), "1", f"1 if A reached {at_fraction:g} A(0)"),
                time=(float(f.time[k]), "min", "time of the measurement"),
                removal_t1s=(rem, "1", "wound-removal T1s up to that time"))
    return xr.Dataset({k: da(v, (), units=u, long_name=ln, figure="S12 Fig, C86") for k, (v, u, ln) in vals.items()})
