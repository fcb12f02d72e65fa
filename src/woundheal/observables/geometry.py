"""Wound and cell geometry: the two wound-edge curvatures, a discrete-geometry one (Menger, at
arc length +-s, per wound vertex) with the local normal velocity (Fig 2F; C55, C58-C60), and
the inscribed-circle one of the curvature-sensing rule (per wound cell, A17; Fig 2G, S7 Fig;
C62), wound shape descriptors (circularity, roughness, second-moment aspect ratio,
fraction of perimeter with kappa < 0; Fig 2G, S5 Fig; C23, C54, C63), cell shape index and
tissue energy (S9 Fig, S10 Fig A-B; C73, C77, C78).

Sign conventions (spec section 0, A17): kappa > 0 where the wound is locally convex, so a
circular wound of radius R has kappa = +1/R; the normal velocity v_n > 0 when the edge advances
into the wound. Both are computed for either loop orientation (the contract says clockwise).
Units: um, 1/um, um/hr, min.
"""
from __future__ import annotations

import math

import numpy as np
import xarray as xr

from . import _kernels as K
from ._frames import da, frames

__all__ = ["loop_curvature", "edge_velocity_curvature", "cell_wound_curvature", "wound_shape",
           "polygon_moments", "convex_hull_perimeter", "shape_index", "tissue_energy", "energies"]


def loop_curvature(x, y, s: float = 3.0):
    """Signed Menger curvature (1/um) at each vertex of one closed wound loop (x, y) in um, the
    discrete-geometry curvature of Fig 2F (spec 3.14): the inverse radius of the circle through
    the points at arc length -s, 0, +s (s = 3 um), > 0 where the wound is locally convex (a
    circle of radius R gives +1/R for either orientation of the loop); and each vertex's share
    of the perimeter (um). Returns (kappa, weight) arrays."""
    return K.menger_curvature(np.ascontiguousarray(x, dtype=np.float64),
                              np.ascontiguousarray(y, dtype=np.float64), float(s))


def _loop_next_prev(start, n):
    idx = np.arange(n)
    loop_of = np.searchsorted(start, idx, side="right") - 1
    lo = start[loop_of]
    hi = start[loop_of + 1]
    nxt = np.where(idx + 1 < hi, idx + 1, lo)
    prv = np.where(idx - 1 >= lo, idx - 1, hi - 1)
    return loop_of, nxt, prv


def edge_velocity_curvature(traj, s: float = 3.0, t_max_frac: float = 0.7) -> xr.Dataset:
    """Samples (kappa, v_n) at every wound vertex of every frame with t <= ``t_max_frac`` t_c
    (t_end for censored runs), for the velocity-curvature plot Fig 2F (C58-C60; spec 3.14, A42)
    and the tip speeds of C55.

    kappa: signed Menger curvature at arc length +-``s`` (1/um). v_n: (x(t+1) - x(t-1))/(2 dt)
    . n_in (um/hr), with n_in the unit normal into the wound (perpendicular to the chord of the
    two neighbouring loop vertices); the vertex is followed by its persistent ``vertex_id`` and
    dropped if it is missing from either neighbouring frame. ``mode`` is the mode of the cell
    owning the vertex's outgoing wound edge; ``phi`` the polar angle about c_w(t) (rad).
    """
    f = frames(traj)
    win = f.closure["window"] * t_max_frac
    cwx, cwy = f.centre("current")
    cols = {k: [] for k in ("time", "vertex_id", "x", "y", "phi", "kappa", "v_n", "mode", "loop",
                            "arc_weight")}
    maps = {}

    def slot_map(t):
        if t not in maps:
            maps[t] = f.slot_of_id(t)
        return maps[t]

    for t in range(1, f.n_frames - 1):
        if f.time[t] > win + 1e-9:
            break
        slots, start = f.wound_loops[t]
        n = slots.size
        if n < 3:
            continue
        x = f.vx[t, slots]
        y = f.vy[t, slots]
        loop_of, nxt, prv = _loop_next_prev(start, n)
        kap = np.empty(n)
        wl = np.empty(n)
        sgn = np.empty(n)
        for q in range(start.size - 1):
            a, b = start[q], start[q + 1]
            kap[a:b], wl[a:b] = loop_curvature(x[a:b], y[a:b], s)
            sgn[a:b] = 1.0 if K.signed_area(x[a:b], y[a:b]) > 0 else -1.0
        tx = x[nxt] - x[prv]
        ty = y[nxt] - y[prv]
        tl = np.hypot(tx, ty)
        with np.errstate(invalid="ignore", divide="ignore"):
            nxn = -sgn * ty / tl  # into the wound: left of a CCW loop, right of a CW loop
            nyn = sgn * tx / tl
        ids = f.vid[t, slots]
        sm = slot_map(t - 1)
        sp = slot_map(t + 1)
        ok_id = (ids >= 0) & (ids < sm.size) & (ids < sp.size)
        s_m = np.where(ok_id, sm[np.minimum(ids, sm.size - 1)], -1)
        s_p = np.where(ok_id, sp[np.minimum(ids, sp.size - 1)], -1)
        ok = (s_m >= 0) & (s_p >= 0) & np.isfinite(kap) & (tl > 0)
        dt = f.t_hr[t + 1] - f.t_hr[t - 1]
        vxv = (f.vx[t + 1, s_p[ok]] - f.vx[t - 1, s_m[ok]]) / dt
        vyv = (f.vy[t + 1, s_p[ok]] - f.vy[t - 1, s_m[ok]]) / dt
        own = f.wound_owner[t][ok]
        md = np.where(own >= 0, f.mode[t, np.maximum(own, 0)], -1)
        cols["time"].append(np.full(ok.sum(), f.time[t]))
        cols["vertex_id"].append(ids[ok])
        cols["x"].append(x[ok])
        cols["y"].append(y[ok])
        cols["phi"].append(np.arctan2(y[ok] - cwy[t], x[ok] - cwx[t]))
        cols["kappa"].append(kap[ok])
        cols["v_n"].append(vxv * nxn[ok] + vyv * nyn[ok])
        cols["mode"].append(md)
        cols["loop"].append(loop_of[ok])
        cols["arc_weight"].append(wl[ok])
    cat = {k: (np.concatenate(v) if v else np.zeros(0)) for k, v in cols.items()}
    meta = dict(time=("min", "frame time"), vertex_id=("index", "persistent vertex id"),
                x=("um", "vertex x"), y=("um", "vertex y"), phi=("rad", "polar angle about c_w(t)"),
                kappa=("um-1", f"signed Menger curvature at arc length +-{s:g} um (convex > 0)"),
                v_n=("um hr-1", "normal edge velocity (advancing into the wound > 0)"),
                mode=("1", "mode of the owning cell (1 crawling, 2 purse-string)"),
                loop=("index", "wound loop"), arc_weight=("um", "perimeter share of the vertex"))
    out = xr.Dataset({k: da(cat[k], "sample", units=u, long_name=ln) for k, (u, ln) in meta.items()})
    out.attrs.update(figure="Fig 2F", stencil_um=s, t_max_frac=t_max_frac)
    return out


def _segments(own, start):
    """Runs of consecutive wound-loop entries owned by the same cell: list of (loop, k0, m)
    meaning entries k0 .. k0+m-1 (edges, cyclic within the loop)."""
    segs = []
    for q in range(start.size - 1):
        a, b = start[q], start[q + 1]
        n = b - a
        o = own[a:b]
        if n == 0:
            continue
        change = np.nonzero(o != np.roll(o, 1))[0]
        if change.size == 0:
            segs.append((q, a, n, True))
            continue
        for i, c in enumerate(change):
            e = change[(i + 1) % change.size]
            m = (e - c) % n or n
            segs.append((q, a + c, m, False))
    return segs


def cell_wound_curvature(traj) -> xr.DataArray:
    """Per-cell wound curvature kappa_i of the curvature-sensing rule (A17; Fig 2G, S7 Fig,
    C62), 1/um over (time, cell): the paper's "inverse of the radius of a circle inscribed to
    that cell edge" (Methods), made concrete as the signed inverse radius of the circle through
    the two end points of the cell's wound segment and the point at half its arc length
    (convex > 0, a circular wound of radius R gives +1/R).
    0 for a segment of one edge; NaN for non-wound cells and for a cell owning a whole loop (no
    end points). A cell with several segments gets their length-weighted mean, as the
    simulator's rule does."""
    f = frames(traj)
    out = np.full((f.n_frames, f.n_cells), np.nan)
    for t in range(f.n_frames):
        slots, start = f.wound_loops[t]
        if slots.size < 2:
            continue
        own = f.wound_owner[t]
        x = f.vx[t, slots]
        y = f.vy[t, slots]
        ksum = {}
        wsum = {}
        for q, k0, m, whole in _segments(own, start):
            c = own[k0]
            if c < 0 or whole:
                continue
            a, b = start[q], start[q + 1]
            n = b - a
            idx = a + (np.arange(k0 - a, k0 - a + m + 1) % n)
            sx, sy = x[idx], y[idx]
            el = np.hypot(np.diff(sx), np.diff(sy))
            L = el.sum()
            if m < 2 or L <= 0:
                kap = 0.0
            else:
                cum = np.concatenate([[0.0], np.cumsum(el)])
                j = min(np.searchsorted(cum, 0.5 * L, side="right") - 1, m - 1)
                fr = (0.5 * L - cum[j]) / el[j] if el[j] > 0 else 0.0
                mx = sx[j] + fr * (sx[j + 1] - sx[j])
                my = sy[j] + fr * (sy[j + 1] - sy[j])
                sgn = 1.0 if K.signed_area(x[a:b], y[a:b]) > 0 else -1.0
                kap = K.circle_curvature(sx[0], sy[0], mx, my, sx[-1], sy[-1], sgn)
            ksum[c] = ksum.get(c, 0.0) + kap * L
            wsum[c] = wsum.get(c, 0.0) + L
        for c, w in wsum.items():
            out[t, c] = ksum[c] / w if w > 0 else 0.0
    return da(out, ("time", "cell"), {"time": f.time}, "um-1",
              "curvature-sensing wound curvature of each wound cell (A17)", figure="Fig 2G, S7 Fig")


def polygon_moments(x, y):
    """(signed area um^2, int x dA um^3, int y dA um^3, int x^2 dA, int xy dA, int y^2 dA um^4)
    of a polygon (vertices in um), about the origin (signs follow the orientation); behind the
    second-moment aspect ratio of :func:`wound_shape` (S5 Fig, C54)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cr = x * yn - xn * y
    A = cr.sum() / 2
    Sx = ((x + xn) * cr).sum() / 6
    Sy = ((y + yn) * cr).sum() / 6
    Ixx = ((x * x + x * xn + xn * xn) * cr).sum() / 12
    Iyy = ((y * y + y * yn + yn * yn) * cr).sum() / 12
    Ixy = ((x * yn + 2 * x * y + 2 * xn * yn + xn * y) * cr).sum() / 24
    return A, Sx, Sy, Ixx, Ixy, Iyy


def convex_hull_perimeter(x, y) -> float:
    """Perimeter (um) of the convex hull of points (um; monotone chain); P_hull of the edge
    roughness in :func:`wound_shape` (C23, C63)."""
    return float(K.hull_perimeter(np.ascontiguousarray(x, dtype=np.float64),
                                  np.ascontiguousarray(y, dtype=np.float64)))


def wound_shape(traj, s: float = 3.0) -> xr.Dataset:
    """Wound shape over time (Fig 2G, S5 Fig; C23, C54, C63):

    - ``circularity`` 4 pi A / P^2 (1) from the recorded total area and perimeter;
    - ``roughness`` P / P_hull - 1 (1), P_hull summed over the loops' convex hulls;
    - ``aspect_ratio`` sqrt(l_max / l_min) of the second-moment tensor of the wound region
      (1; an ellipse of semi-axes a >= b gives a/b);
    - ``negative_curvature_fraction``: fraction of the perimeter (vertex shares) with Menger
      kappa < 0 at stencil ``s`` um;
    - ``n_loops``.
    Geometry-based entries are NaN when the trajectory has no geometry.
    """
    f = frames(traj)
    T = f.n_frames
    A = f.area
    P = np.asarray(f.ds["wound_perimeter"].values, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        circ = 4 * np.pi * A / P ** 2
    rough = np.full(T, np.nan)
    ar = np.full(T, np.nan)
    neg = np.full(T, np.nan)
    nl = np.zeros(T, np.int64)
    if f.has_geometry:
        for t in range(T):
            lx, ly, start = f.loop_xy(t)
            nl[t] = start.size - 1
            if lx.size < 3:
                continue
            Ph = 0.0
            Pl = 0.0
            mom = np.zeros(6)
            negw = 0.0
            totw = 0.0
            for q in range(start.size - 1):
                a, b = start[q], start[q + 1]
                x, y = lx[a:b], ly[a:b]
                if x.size < 3:
                    continue
                Pl += np.hypot(np.diff(np.r_[x, x[0]]), np.diff(np.r_[y, y[0]])).sum()
                Ph += convex_hull_perimeter(x, y)
                m = np.array(polygon_moments(x, y))
                mom += m * np.sign(m[0])  # every loop counts as positive area
                kap, w = loop_curvature(x, y, s)
                negw += w[kap < 0].sum()
                totw += w.sum()
            rough[t] = Pl / Ph - 1.0 if Ph > 0 else np.nan
            neg[t] = negw / totw if totw > 0 else np.nan
            Aw, Sx, Sy, Ixx, Ixy, Iyy = mom
            if Aw > 0:
                cx, cy = Sx / Aw, Sy / Aw
                cov = np.array([[Ixx - Aw * cx * cx, Ixy - Aw * cx * cy],
                                [Ixy - Aw * cx * cy, Iyy - Aw * cy * cy]])
                ev = np.linalg.eigvalsh(cov)
                ar[t] = math.sqrt(ev[1] / ev[0]) if ev[0] > 0 else np.nan
    c = {"time": f.time}
    return xr.Dataset(dict(
        circularity=da(circ, "time", c, "1", "wound circularity 4 pi A / P^2", figure="C23"),
        roughness=da(rough, "time", c, "1", "edge roughness P / P_hull - 1", figure="C23, C63"),
        aspect_ratio=da(ar, "time", c, "1", "second-moment aspect ratio of the wound", figure="S5 Fig, C54"),
        negative_curvature_fraction=da(neg, "time", c, "1",
                                       f"fraction of perimeter with kappa < 0 (stencil {s:g} um)",
                                       figure="Fig 2G, C63"),
        n_loops=da(nl, "time", c, "1", "wound loops in the geometry")))


def shape_index(traj) -> xr.DataArray:
    """Cell shape index q_i = P_i / sqrt(A_i) (1) over (time, cell) (S9 Fig, S10 Fig B; C73,
    C78)."""
    f = frames(traj)
    A, P, _, _ = f.cells
    with np.errstate(invalid="ignore", divide="ignore"):
        q = P / np.sqrt(A)
    return da(q, ("time", "cell"), {"time": f.time}, "1", "cell shape index P/sqrt(A)", figure="S10 Fig B")


def tissue_energy(traj) -> xr.DataArray:
    """Tissue mechanical energy sum_i K (A_i - A0)^2 + Gamma (P_i - P0)^2 (nN um) from the
    geometry (A40; S10 Fig A, C77); compare the recorded ``tissue_energy`` series."""
    f = frames(traj)
    A, P, _, _ = f.cells
    Kc, A0, P0, G = (float(f.param(k)) for k in ("K", "A0", "P0", "Gamma"))
    e = np.nansum(Kc * (A - A0) ** 2 + G * (P - P0) ** 2, axis=1)
    return da(e, "time", {"time": f.time}, "nN um", "tissue mechanical energy (A40)", figure="S10 Fig A")



def energies(traj) -> xr.Dataset:
    """The recorded energy series over time, nN um: tissue mechanical energy (A40; S10 Fig A,
    C77), purse-string energy, focal-adhesion spring energy E_FA (S10 Fig F, C80; 0 with rigid
    bonds, which store none), substrate spring energy, and the grid strain energy SE (S2 Fig E,
    S10 Fig E). Series the file lacks are omitted."""
    f = frames(traj)
    meta = dict(tissue_energy="tissue mechanical energy sum K(A-A0)^2 + Gamma(P-P0)^2 (A40)",
                purse_string_energy="purse-string energy gamma_ps x PS wound length",
                adhesion_energy="focal-adhesion spring energy E_FA",
                substrate_spring_energy="substrate spring-mesh energy",
                substrate_strain_energy="substrate strain energy SE (grid method)")
    c = {"time": f.time}
    return xr.Dataset({k: da(np.asarray(f.ds[k].values, dtype=float), "time", c, "nN um", ln)
                       for k, ln in meta.items() if k in f.ds})
