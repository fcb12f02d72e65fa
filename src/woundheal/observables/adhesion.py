"""Orientation of cell-substrate adhesions of leading-edge cells (S3 Fig A-B; C20-C22; A41).

psi is the axial angle in [0, 90] deg between a bond's force vector (``vertex_bond_fx/fy``,
the force on the substrate node) and the local radial direction r_hat = (x - c_w(t))/|x - c_w(t)|
at the vertex: psi = arccos(|f . r_hat| / |f|). Only bound vertices of leading-edge cells
count, split by the owning cell's mode (1 crawling, 2 purse-string); vertices shared by a
crawling and a purse-string cell are excluded. Frames in [0, t_c].
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from ._frames import CRAWL, PS, da, frames, time_window

__all__ = ["bond_angles", "bond_angle_histogram", "bond_angle_fractions"]


def bond_angles(traj, geometric: bool = False) -> xr.Dataset:
    """Samples of psi (deg) with the owning cell's ``mode`` and the frame ``time`` (min)
    (S3 Fig A-B). ``geometric=True`` uses the bond vector instead of the force (the A41
    sensitivity variant; needs ``vertex_node`` and the substrate reference positions and
    displacements, so only frames with stored displacements are used)."""
    f = frames(traj)
    f.require_geometry()
    ds = f.ds
    for v in ("vertex_bound", "vertex_bond_fx", "vertex_bond_fy"):
        if v not in ds:
            raise ValueError(f"trajectory lacks {v}")
    bound = np.asarray(ds["vertex_bound"].values) > 0
    fx = np.asarray(ds["vertex_bond_fx"].values, dtype=float)
    fy = np.asarray(ds["vertex_bond_fy"].values, dtype=float)
    cwx, cwy = f.centre("current")
    win = f.closure["window"]
    T, C, S = f.cv.shape
    frames_used = np.nonzero(time_window(f.time, 0.0, win))[0]
    if geometric:
        if not f.has_substrate:
            raise ValueError("geometric bond angles need stored substrate displacements")
        sub = dict(zip(f.substrate_frames.tolist(), range(f.substrate_frames.size)))
        frames_used = [t for t in frames_used if t in sub]
        nx0 = np.asarray(ds["node_x0"].values, dtype=float)
        ny0 = np.asarray(ds["node_y0"].values, dtype=float)
        vnode = np.asarray(ds["vertex_node"].values)
    out_psi, out_mode, out_t = [], [], []
    V = f.vx.shape[1]
    for t in frames_used:
        md = f.mode[t]
        wc = np.nonzero(md > 0)[0]
        if wc.size == 0:
            continue
        has = np.zeros((V, 3), bool)  # vertex belongs to a bulk / crawling / PS wound cell
        loops = f.cv[t, wc]
        for j, c in enumerate(wc):
            sl = loops[j][loops[j] >= 0]
            has[sl, md[c]] = True
        cand = (has[:, CRAWL] ^ has[:, PS]) & bound[t]
        idx = np.nonzero(cand)[0]
        if idx.size == 0:
            continue
        if geometric:
            ux, uy = f.displacement(sub[t])
            nd = vnode[t, idx]
            ok = nd >= 0
            idx, nd = idx[ok], nd[ok]
            bx = f.vx[t, idx] - (nx0[nd] + ux[nd])
            by = f.vy[t, idx] - (ny0[nd] + uy[nd])
        else:
            bx, by = fx[t, idx], fy[t, idx]
        rx = f.vx[t, idx] - cwx[t]
        ry = f.vy[t, idx] - cwy[t]
        nb = np.hypot(bx, by)
        nr = np.hypot(rx, ry)
        ok = (nb > 0) & (nr > 0)
        c = np.abs(bx[ok] * rx[ok] + by[ok] * ry[ok]) / (nb[ok] * nr[ok])
        out_psi.append(np.degrees(np.arccos(np.clip(c, 0.0, 1.0))))
        out_mode.append(np.where(has[idx[ok], CRAWL], CRAWL, PS))
        out_t.append(np.full(ok.sum(), f.time[t]))
    cat = lambda a, dt: np.concatenate(a) if a else np.zeros(0, dt)  # noqa: E731
    return xr.Dataset(dict(
        psi=da(cat(out_psi, float), "sample", units="deg",
               long_name="axial angle between bond force and r_hat", figure="S3 Fig A-B"),
        mode=da(cat(out_mode, np.int64), "sample", units="1", long_name="owning cell mode (1 crawl, 2 PS)"),
        time=da(cat(out_t, float), "sample", units="min", long_name="frame time")),
        attrs=dict(geometric=int(geometric)))


def bond_angle_histogram(samples: xr.Dataset, bin_width: float = 10.0) -> xr.DataArray:
    """Normalised histogram of psi (1/deg) over [0, 90] deg per mode (S3 Fig A-B)."""
    edges = np.arange(0.0, 90.0 + 1e-9, bin_width)
    if edges[-1] < 90.0:
        edges = np.append(edges, 90.0)
    out = []
    for m in (CRAWL, PS):
        p = samples["psi"].values[samples["mode"].values == m]
        h, _ = np.histogram(p, bins=edges)
        out.append(h / (max(p.size, 1) * np.diff(edges)))
    c = {"mode": ["crawling", "purse_string"], "psi": 0.5 * (edges[1:] + edges[:-1])}
    res = da(np.array(out), ("mode", "psi"), c, "deg-1", "density of bond angle psi", figure="S3 Fig A-B")
    res["psi"].attrs["units"] = "deg"
    return res


def bond_angle_fractions(samples: xr.Dataset) -> xr.Dataset:
    """Fractions of bonds with psi < 45 deg (close to the radial direction, i.e. normal to a
    circular edge) per mode, ``crawling_below45`` and ``purse_string_below45`` (1), and the
    sample counts ``crawling_n``, ``purse_string_n`` (1), as 0-d variables (S3 Fig A-B;
    C20-C22)."""
    out = {}
    for m, name in ((CRAWL, "crawling"), (PS, "purse_string")):
        p = samples["psi"].values[samples["mode"].values == m]
        out[f"{name}_below45"] = da(float(np.mean(p < 45.0)) if p.size else np.nan, (), units="1",
                                    long_name=f"fraction of {name} bonds with psi < 45 deg", figure="S3 Fig A-B")
        out[f"{name}_n"] = da(int(p.size), (), units="1", long_name=f"{name} bond samples")
    return xr.Dataset(out)
