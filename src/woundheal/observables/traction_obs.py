"""Traction-based observables: grid traction fields, total strain energy SE(t) and <SE>, edge
and band tractions, the effective friction mu_eff, traction kymographs, and the comparison of
the grid method with tractions taken directly from the spring mesh.

Figures: Fig 1C/1F (T field, T_r kymograph), Fig 2B/2D, 3B, S8 B/D, S11 (<SE>), Fig 3F (mu_eff),
S2 Fig A-E (maps, T_r and T_theta kymographs, SE(t)), S6 Fig (mean |T|), S10 Fig E (SE(t)),
S15 Fig (method comparison). Claims C09-C11, C16-C19, C33-C37, C84, C85.

Grid method and sign: :mod:`woundheal.model.traction` (Methods, spec A27). Tractions are the force
per area the cells exert on the substrate, T = -h_s div sigma (the paper writes +h_s div sigma
but describes cell-on-substrate directions), reported here in **Pa** (1 Pa = 1e-3 nN/um^2);
stresses and strain-energy density in Pa; forces in nN; SE in nN um. The figures use the
paper's stress law (``law="paper"``, spec A27); ``law="network"`` is the spring-network law.

Grid points are material points of the undeformed substrate; "under the tissue" and "under the
wound-edge cells" test them against the current cell polygons. T_r = T . r_hat with r_hat
outward from the wound centre (c_w(t) unless stated).
"""
from __future__ import annotations

import math

import numpy as np
import xarray as xr

from ..model import traction as TR
from . import _kernels as K
from ._frames import da, frames, time_window, trapezoid_mean
from .closure import edge_velocity

__all__ = ["NO_SUBSTRATE", "traction_field", "strain_energy_series", "mean_strain_energy",
           "traction_series", "effective_friction", "traction_kymograph", "direct_traction_field",
           "traction_comparison"]

PA = 1e3  # Pa per kPa (= per nN/um^2)
NO_SUBSTRATE = "substrate displacements not recorded (output_substrate was false)"


def _hg(f, h_g):
    return float(f.param("grid_spacing", 1.0) if h_g is None else h_g)


def _select_substrate_frames(f, times=None, stride=1, window=None):
    """Substrate-frame indices s (into node_ux) for explicit ``times`` (min, nearest stored
    frame) or every ``stride``-th stored frame within ``window`` (min, inclusive)."""
    if not f.has_substrate:
        return np.zeros(0, np.int64)
    st = f.time[f.substrate_frames]
    if times is not None:
        times = np.atleast_1d(np.asarray(times, dtype=float))
        return np.unique(np.abs(st[None, :] - times[:, None]).argmin(axis=1))
    s = np.arange(st.size)
    if window is not None:
        s = s[st <= window + 1e-9]
    return s[::max(1, int(stride))]


def _fields(f, s, law, h_g):
    E_s, nu, h_s = f.substrate_constants()
    ux, uy = f.displacement(s)
    return TR.grid_fields(ux, uy, f.lattice, E_s, nu, h_s, h_g, law)


def _labels(f, t, g):
    """Cell index under each grid point of frame t (flattened grid), -1 outside the tissue."""
    lab = np.full(g["x"].size, -1, np.int32)
    if f.has_geometry:
        K.rasterise(f.cv[t], f.vx[t], f.vy[t], float(g["x"][0, 0]), float(g["y"][0, 0]),
                    float(g["h_g"]), g["x"].shape[1], g["x"].shape[0], lab)
    return lab


def traction_field(traj, time=None, law: str = "paper", h_g: float | None = None) -> xr.Dataset:
    """Grid fields of the paper's traction method at the stored substrate frames nearest to
    ``time`` (min; scalar or list; None = every stored frame), over (time, y, x): displacement
    ux, uy (um), strain exx, eyy, exy (1), stress sxx, syy, sxy (Pa), traction Tx, Ty (Pa,
    cell on substrate), strain-energy density U (Pa), and ``under_tissue`` (cell index under the
    grid point, -1 outside). Fig 1C, S2 Fig A, S15 Fig A. ``law``: "paper" (the stress law the
    figures use) or "network" (the spring lattice's own; spec A27). The grid is computed only
    at the frames asked for."""
    f = frames(traj)
    if not f.has_substrate:
        raise ValueError(NO_SUBSTRATE)
    h = _hg(f, h_g)
    sel = _select_substrate_frames(f, time)
    names = ("ux", "uy", "exx", "eyy", "exy", "sxx", "syy", "sxy", "Tx", "Ty", "U")
    units = dict(ux="um", uy="um", exx="1", eyy="1", exy="1")
    data = {k: [] for k in names}
    labs = []
    g = None
    for s in sel:
        g = _fields(f, s, law, h)
        for k in names:
            data[k].append(g[k] * (1.0 if k in units else PA))
        t = f.substrate_frames[s]
        labs.append(_labels(f, t, g).reshape(g["x"].shape))
    gm = TR.grid_map(f.lattice, h)
    c = {"time": f.time[f.substrate_frames[sel]], "y": gm.y, "x": gm.x}
    ln = dict(ux="displacement x", uy="displacement y", exx="strain xx", eyy="strain yy",
              exy="strain xy", sxx="stress xx", syy="stress yy", sxy="stress xy",
              Tx="traction x (cell on substrate, -h_s div sigma)",
              Ty="traction y (cell on substrate, -h_s div sigma)", U="strain-energy density")
    out = xr.Dataset({k: da(np.array(data[k]), ("time", "y", "x"), c, units.get(k, "Pa"), ln[k])
                      for k in names})
    out["under_tissue"] = da(np.array(labs), ("time", "y", "x"), c, "index",
                             "cell under the grid point (-1 outside the tissue)")
    out["x"].attrs["units"] = "um"
    out["y"].attrs["units"] = "um"
    out.attrs.update(law=law, grid_spacing_um=h, figure="Fig 1C, S2 Fig A, S15 Fig A")
    return out


# ------------------------------------------------------------------------ strain energy

def strain_energy_series(traj, law: str = "paper", h_g: float | None = None,
                         source: str = "auto") -> xr.DataArray:
    """Total substrate strain energy SE(t) = sum h_s U h_g^2 (nN um) (S2 Fig E, S10 Fig E,
    C84). ``source``: "displacements" recomputes it from ``node_ux/node_uy`` with ``law``;
    "recorded" uses the simulator's ``substrate_strain_energy`` series (the same function,
    paper's law, h_g = grid_spacing); "auto" uses the recorded series when it is the same
    method and has at least as many finite frames as there are stored displacements, else
    recomputes."""
    f = frames(traj)
    h = _hg(f, h_g)
    rec = np.asarray(f.ds["substrate_strain_energy"].values, dtype=float) \
        if "substrate_strain_energy" in f.ds else np.full(f.n_frames, np.nan)
    n_rec = int(np.isfinite(rec).sum())
    n_disp = int(f.substrate_frames.size)
    same_method = law == "paper" and math.isclose(h, float(f.param("grid_spacing", 1.0)))
    if source == "auto":
        # the recorded series is this module's strain_energy called by the simulator
        source = "recorded" if same_method and n_rec >= n_disp and n_rec else "displacements"
    if source == "recorded":
        if not same_method and n_rec:
            raise ValueError("the recorded series uses the paper's law at the run's grid_spacing")
        return da(rec, "time", {"time": f.time}, "nN um", "substrate strain energy SE(t)",
                  source="recorded substrate_strain_energy", law="paper", figure="S2 Fig E")
    if source != "displacements":
        raise ValueError(f"source must be auto, recorded or displacements, got {source!r}")
    if not n_disp:
        raise ValueError(NO_SUBSTRATE)
    E_s, nu, h_s = f.substrate_constants()
    se = np.array([TR.strain_energy(*f.displacement(s), f.lattice, E_s, nu, h_s, h, law)
                   for s in range(n_disp)])
    return da(se, "time", {"time": f.time[f.substrate_frames]}, "nN um",
              "substrate strain energy SE(t)", source="node displacements", law=law,
              grid_spacing_um=h, figure="S2 Fig E")


def mean_strain_energy(traj, law: str = "paper", h_g: float | None = None,
                       source: str = "auto") -> xr.Dataset:
    """Time-averaged strain energy <SE> = (1/T) int_0^T SE dt (nN um; Methods Eq.; Fig 2B/D,
    3B, S8 B/D, S11 Fig), trapezoid rule over the frames with SE, T = t_c; for a censored run
    T = t_end (= t_max) and ``censored`` is 1 (spec A27, A32). ``law="paper"`` is the law the
    figures use (spec A27). Returns a Dataset of 0-d variables ``value`` (nN um), ``window``
    (min) and ``censored`` (1); the ``source`` attribute says whether the recorded series or the
    displacements were used."""
    f = frames(traj)
    se = strain_energy_series(f, law, h_g, source)
    win = f.closure["window"]
    t = se["time"].values
    m = time_window(t, 0.0, win)
    src = se.attrs["source"]
    out = xr.Dataset(dict(
        value=da(trapezoid_mean(t[m], se.values[m]), (), units="nN um",
                 long_name="time-averaged substrate strain energy <SE>", figure="Fig 2B, 2D, 3B, S8 B/D, S11 Fig",
                 source=src, law=law),
        window=da(float(win), (), units="min", long_name="averaging window T (t_c, or t_end if censored)"),
        censored=da(np.int8(f.closure["censored"]), (), units="1", long_name="1 if the run did not close")))
    out.attrs.update(source=src, law=law)
    return out


# ------------------------------------------------------------------------ per-frame tractions

_SERIES_META = {
    "mean_abs_T": ("Pa", "mean |T| over grid points under the tissue", "S6 Fig, C85"),
    "edge_T_r": ("Pa", "mean T_r under the current wound-edge cells", "Fig 1F, C16-C18"),
    "edge_T_theta": ("Pa", "mean T_theta under the current wound-edge cells", "S2 Fig B"),
    "F_r": ("nN", "net radial traction force under the wound-edge cells, sum T_r h_g^2", "Fig 3F"),
    "band_T_r": ("Pa", "mean T_r under the tissue 10-30 um from the wound boundary", "C17"),
    "edge_band_ms_T_r": ("Pa^2", "mean T_r^2 under the tissue within 15 um of the wound", "C19"),
    "edge_band_ms_T_theta": ("Pa^2", "mean T_theta^2 under the tissue within 15 um of the wound", "C19"),
    "localisation": ("1", "mean |T| within 15 um of the wound / mean |T| at 30-45 um", "C10"),
    "azimuthal_cv": ("1", "CV over 24 sectors of the mean |T| within 15 um of the wound", "C10, C11"),
    "strain_energy": ("nN um", "total strain energy SE", "S2 Fig E"),
}


def _frame_reductions(f, s, law, h, centre):
    t = int(f.substrate_frames[s])
    g = _fields(f, s, law, h)
    res = dict.fromkeys(_SERIES_META, np.nan)
    E_s, nu, h_s = f.substrate_constants()
    res["strain_energy"] = float(h_s * g["U"].sum() * h * h)
    if not f.has_geometry:
        return res
    lab = _labels(f, t, g)
    under = lab >= 0
    if not under.any():
        return res
    X = g["x"].ravel()[under]
    Y = g["y"].ravel()[under]
    Tx = g["Tx"].ravel()[under]
    Ty = g["Ty"].ravel()[under]
    cx, cy = centre[0][t], centre[1][t]
    _, Tr, Tt = _radial(X, Y, Tx, Ty, cx, cy)
    mag = np.hypot(Tx, Ty)
    res["mean_abs_T"] = PA * mag.mean()
    edge = f.wound_cells[t][lab[under]]
    if edge.any():
        res["edge_T_r"] = PA * Tr[edge].mean()
        res["edge_T_theta"] = PA * Tt[edge].mean()
        res["F_r"] = float(Tr[edge].sum() * h * h)
    lx, ly, start = f.loop_xy(t)
    if lx.size >= 2:
        d = K.distance_to_loops(X, Y, lx, ly, start, False)  # grid points under cells: outside the wound
        band = (d >= 10) & (d <= 30)
        near = d < 15
        far = (d >= 30) & (d <= 45)
        if band.any():
            res["band_T_r"] = PA * Tr[band].mean()
        if near.any():
            res["edge_band_ms_T_r"] = PA ** 2 * np.mean(Tr[near] ** 2)
            res["edge_band_ms_T_theta"] = PA ** 2 * np.mean(Tt[near] ** 2)
            if far.any() and mag[far].mean() > 0:
                res["localisation"] = mag[near].mean() / mag[far].mean()
            sec = np.floor((np.arctan2(Y[near] - cy, X[near] - cx) + np.pi) / (2 * np.pi) * 24).astype(int) % 24
            cnt = np.bincount(sec, minlength=24)
            sm = np.bincount(sec, weights=mag[near], minlength=24)
            occ = cnt > 0
            if occ.sum() >= 2:
                mean_sec = sm[occ] / cnt[occ]
                if mean_sec.mean() > 0:
                    res["azimuthal_cv"] = float(mean_sec.std() / mean_sec.mean())
    return res


def _radial(x, y, vx, vy, cx, cy):
    dx = x - cx
    dy = y - cy
    r = np.hypot(dx, dy)
    with np.errstate(invalid="ignore", divide="ignore"):
        rx = np.where(r > 0, dx / r, 0.0)
        ry = np.where(r > 0, dy / r, 0.0)
    return r, vx * rx + vy * ry, -vx * ry + vy * rx


def traction_series(traj, law: str = "paper", h_g: float | None = None, stride: int = 1,
                    times=None, centre: str = "current", window: bool = True) -> xr.Dataset:
    """Per-frame traction reductions over ``time`` at the stored substrate frames (every
    ``stride``-th, or the frames nearest to ``times`` min), within [0, t_c] when ``window``
    (Fig 1F, Fig 3F, S2 Fig B/E, S6 Fig; C10, C16-C19, C85). Variables (``_SERIES_META``;
    tractions cell on substrate, T_r outward > 0 about c_w(t) unless ``centre`` says otherwise):
    ``mean_abs_T`` (Pa, S6 Fig), ``edge_T_r``, ``edge_T_theta`` (Pa, under the wound-edge cells,
    Fig 1F), ``F_r`` (nN, Fig 3F), ``band_T_r`` (Pa, 10-30 um from the edge), the C19 mean squares
    ``edge_band_ms_T_r``, ``edge_band_ms_T_theta`` (Pa^2), the C10 ``localisation`` and
    ``azimuthal_cv`` (1), ``strain_energy`` (nN um, S2 Fig E), and ``frame`` (index into
    ``time``). ``law="paper"`` is the figures' law (spec A27). Cached per (law, h_g, stride,
    times, centre, window) on the trajectory."""
    f = frames(traj)
    if not f.has_substrate:
        raise ValueError(NO_SUBSTRATE)
    h = _hg(f, h_g)
    key = (law, h, stride, None if times is None else tuple(np.atleast_1d(times)), centre, window)
    cache = f.__dict__.setdefault("_traction_series", {})
    if key in cache:
        return cache[key]
    sel = _select_substrate_frames(f, times, stride, f.closure["window"] if window else None)
    cen = f.centre(centre)
    rows = [_frame_reductions(f, s, law, h, cen) for s in sel]
    c = {"time": f.time[f.substrate_frames[sel]]}
    out = xr.Dataset({k: da(np.array([r[k] for r in rows], dtype=float), "time", c, u, ln, figure=fig)
                      for k, (u, ln, fig) in _SERIES_META.items()})
    out["frame"] = da(f.substrate_frames[sel], "time", c, "index", "index into the trajectory's time axis")
    out.attrs.update(law=law, grid_spacing_um=h, centre=centre)
    cache[key] = out
    return out


def effective_friction(traj, law: str = "paper", h_g: float | None = None, stride: int = 1,
                       v_min: float = 1.0) -> xr.Dataset:
    """Effective substrate friction (Fig 3F; C35-C37; spec A28): mu_eff = <F_r / v_r> over
    frames in [0, t_c] with |v_r| > ``v_min`` um/hr, F_r the net radial traction force under
    the current wound-edge cells (nN, cell on substrate, outward > 0) and v_r = dR_eff/dt
    smoothed over 5 frames (um/hr). Units nN hr/um; positive = resistive (purse-string),
    negative = assistive (crawling). Returns a Dataset of 0-d variables ``mu_eff`` and
    ``ratio`` = <F_r>/<v_r> (nN hr/um), ``n_frames`` (1), ``mean_F_r`` (nN) and ``mean_v_r``
    (um/hr), over the same frames."""
    f = frames(traj)
    ser = traction_series(f, law, h_g, stride)
    v = edge_velocity(f, smooth=True).values[ser["frame"].values]
    F = ser["F_r"].values
    ok = np.isfinite(F) & np.isfinite(v) & (np.abs(v) > v_min)
    vals = dict(mu_eff=np.nan, ratio=np.nan, n_frames=0, mean_F_r=np.nan, mean_v_r=np.nan)
    if ok.any():
        vals = dict(mu_eff=float(np.mean(F[ok] / v[ok])), ratio=float(F[ok].mean() / v[ok].mean()),
                    n_frames=int(ok.sum()), mean_F_r=float(F[ok].mean()), mean_v_r=float(v[ok].mean()))
    meta = dict(mu_eff=("nN hr um-1", f"effective friction <F_r / v_r> (|v_r| > {v_min:g} um/hr)"),
                ratio=("nN hr um-1", "<F_r> / <v_r> over the same frames"),
                n_frames=("1", "frames used"),
                mean_F_r=("nN", "mean net radial traction force under the wound-edge cells"),
                mean_v_r=("um hr-1", "mean smoothed dR_eff/dt"))
    out = xr.Dataset({k: da(vals[k], (), units=u, long_name=ln, figure="Fig 3F") for k, (u, ln) in meta.items()})
    out.attrs.update(law=law, v_min_um_per_hr=v_min, figure="Fig 3F", claims="C35-C37")
    return out


def traction_kymograph(traj, by: str = "centre", bin_width: float = 2.0, r_max=None,
                       law: str = "paper", h_g: float | None = None, stride: int = 1,
                       centre: str = "auto") -> xr.Dataset:
    """Kymographs of the bin-mean radial and tangential traction T_r, T_theta (Pa) over the grid
    points under the tissue (Fig 1F, S2 Fig B-D; spec 3.14), over (time, r) at the stored
    substrate frames in [0, t_c]. ``by="centre"``: r = distance from the wound centre
    (``centre="auto"``: c_w(0) for circles, c_w(t) otherwise); ``by="boundary"``: r = distance
    from the wound boundary. 2-um bins by default; coordinate = bin centre. T_r > 0 outward
    (cell on substrate: crawling edges pull outward, purse-string cables inward). ``law``:
    "paper" (the figures' law) or "network" (spec A27)."""
    f = frames(traj)
    if not f.has_substrate:
        raise ValueError(NO_SUBSTRATE)
    h = _hg(f, h_g)
    sel = _select_substrate_frames(f, None, stride, f.closure["window"])
    cx, cy = f.centre(centre)
    rows = []
    for s in sel:
        t = int(f.substrate_frames[s])
        g = _fields(f, s, law, h)
        lab = _labels(f, t, g)
        under = lab >= 0 if f.has_geometry else np.ones(lab.size, bool)
        X = g["x"].ravel()[under]
        Y = g["y"].ravel()[under]
        r, Tr, Tt = _radial(X, Y, g["Tx"].ravel()[under], g["Ty"].ravel()[under], cx[t], cy[t])
        if by == "boundary":
            lx, ly, start = f.loop_xy(t)
            r = K.distance_to_loops(X, Y, lx, ly, start) if lx.size >= 2 else np.full(X.size, np.nan)
        elif by != "centre":
            raise ValueError(f"by must be 'centre' or 'boundary', got {by!r}")
        rows.append((r, Tr * PA, Tt * PA))
    if r_max is None:
        r_max = max([np.nanmax(r[0]) for r in rows if r[0].size] + [bin_width])
    nb = max(1, int(math.ceil(r_max / bin_width)))
    out_r = np.full((len(rows), nb), np.nan)
    out_t = np.full((len(rows), nb), np.nan)
    cnt = np.zeros((len(rows), nb), np.int64)
    for i, (r, Tr, Tt) in enumerate(rows):
        ok = np.isfinite(r) & (r >= 0)
        b = np.floor(r[ok] / bin_width).astype(np.int64)
        keep = b < nb
        b = b[keep]
        n = np.bincount(b, minlength=nb)
        with np.errstate(invalid="ignore", divide="ignore"):
            out_r[i] = np.where(n > 0, np.bincount(b, weights=Tr[ok][keep], minlength=nb) / np.maximum(n, 1), np.nan)
            out_t[i] = np.where(n > 0, np.bincount(b, weights=Tt[ok][keep], minlength=nb) / np.maximum(n, 1), np.nan)
        cnt[i] = n
    c = {"time": f.time[f.substrate_frames[sel]], "r": (np.arange(nb) + 0.5) * bin_width}
    out = xr.Dataset(dict(
        T_r=da(out_r, ("time", "r"), c, "Pa", "bin-mean radial traction (outward > 0)", figure="Fig 1F, S2 Fig C-D"),
        T_theta=da(out_t, ("time", "r"), c, "Pa", "bin-mean tangential traction", figure="S2 Fig B-D"),
        n_points=da(cnt, ("time", "r"), c, "1", "grid points per bin")))
    out["r"].attrs.update(units="um", long_name="distance from the wound " + ("centre" if by == "centre" else "boundary"))
    out.attrs.update(by=by, centre=centre, law=law, grid_spacing_um=h)
    return out


# ------------------------------------------------------------------------ method comparison

def direct_traction_field(traj, time=None, law: str = "paper", h_g: float | None = None) -> xr.Dataset:
    """The three traction fields of S15 Fig at the lattice nodes, over (time, node), in Pa, at
    the stored substrate frames nearest ``time`` (min; scalar or list; None = every stored
    frame). All are the force per area the **cells exert on the substrate** (spec section 0,
    A27), so the three can be compared component by component:

    - ``Tx_grid, Ty_grid`` (S15 Fig B): the paper's grid method (``law``; "paper" is the law
      the figures use, "network" the spring lattice's own, spec A27) carried from the grid to
      the node reference positions by bilinear interpolation; NaN outside the grid.
    - ``Tx_direct, Ty_direct`` (S15 Fig C): -(net spring force on the node) / (node area
      1/rho), read straight off the simulator's nonlinear springs; NaN on the fixed outer ring,
      whose spring force is the clamp's reaction. With node friction it includes the node drag.
    - ``Tx_bond, Ty_bond`` (S15 Fig C cross-check, needs ``vertex_node`` and
      ``vertex_bond_fx/fy``): the focal-adhesion forces on each node / node area; equal to the
      direct tractions when the substrate is quasi-static (spec 3.14).

    Also ``under_tissue`` (1 where the node's current position is inside a cell, the C09 node
    set) and the node coordinates ``x0, y0`` (um, reference). Summing a component times the
    node area (``node_area_um2`` attribute) gives a force in pN (1 Pa um^2 = 1 pN)."""
    f = frames(traj)
    if not f.has_substrate:
        raise ValueError(NO_SUBSTRATE)
    h = _hg(f, h_g)
    sel = _select_substrate_frames(f, time)
    E_s, nu, h_s = f.substrate_constants()
    lat = f.lattice
    x0, y0 = lat.reference_positions()
    n = lat.n_nodes
    names = ("Tx_grid", "Ty_grid", "Tx_direct", "Ty_direct", "Tx_bond", "Ty_bond")
    data = {k: np.full((sel.size, n), np.nan) for k in names}
    under = np.zeros((sel.size, n), np.int8)
    has_bonds = f.has_geometry and "vertex_node" in f.ds and "vertex_bond_fx" in f.ds
    for j, s in enumerate(sel):
        t = int(f.substrate_frames[s])
        ux, uy = f.displacement(s)
        g = TR.grid_fields(ux, uy, lat, E_s, nu, h_s, h, law)
        data["Tx_grid"][j] = PA * TR.sample_grid(g["Tx"], g["x"], g["y"], x0, y0)
        data["Ty_grid"][j] = PA * TR.sample_grid(g["Ty"], g["x"], g["y"], x0, y0)
        tx, ty = TR.direct_tractions(ux, uy, lat, E_s, h_s)
        data["Tx_direct"][j], data["Ty_direct"][j] = PA * tx, PA * ty
        if has_bonds:
            bx, by = TR.bond_tractions(f.ds["vertex_node"].values[t], f.ds["vertex_bond_fx"].values[t],
                                       f.ds["vertex_bond_fy"].values[t], lat)
            data["Tx_bond"][j], data["Ty_bond"][j] = PA * bx, PA * by
        if f.has_geometry:
            under[j] = K.points_in_cells(x0 + ux, y0 + uy, f.cv[t], f.vx[t], f.vy[t]) >= 0
    c = {"time": f.time[f.substrate_frames[sel]], "node": np.arange(n)}
    ln = dict(Tx_grid=f"grid-method traction x at the node ({law} law)",
              Ty_grid=f"grid-method traction y at the node ({law} law)",
              Tx_direct="direct spring-mesh traction x, -(net spring force)/node area",
              Ty_direct="direct spring-mesh traction y, -(net spring force)/node area",
              Tx_bond="bond-force traction x, sum of adhesion forces on the node / node area",
              Ty_bond="bond-force traction y, sum of adhesion forces on the node / node area")
    fig = dict(Tx_grid="S15 Fig B", Ty_grid="S15 Fig B", Tx_direct="S15 Fig C", Ty_direct="S15 Fig C",
               Tx_bond="S15 Fig C", Ty_bond="S15 Fig C")
    out = xr.Dataset({k: da(data[k], ("time", "node"), c, "Pa", ln[k] + " (cell on substrate)", figure=fig[k])
                      for k in names})
    out["under_tissue"] = da(under, ("time", "node"), c, "1",
                             "1 if the node's current position is inside a cell (C09 node set)")
    out = out.assign_coords(x0=("node", x0), y0=("node", y0))
    out["x0"].attrs.update(units="um", long_name="node reference position x")
    out["y0"].attrs.update(units="um", long_name="node reference position y")
    out.attrs.update(law=law, grid_spacing_um=h, node_area_um2=TR.node_area(lat),
                     bonds_recorded=int(has_bonds), figure="S15 Fig B-C", claim="C09")
    return out


def traction_comparison(traj, times=(30.0, 36.0, 42.0), laws=("paper", "network"),
                        h_g: float | None = None, threshold: float = 0.1) -> xr.Dataset:
    """S15 Fig / claim C09: grid tractions carried to the lattice nodes by bilinear
    interpolation (B) against tractions read directly off the spring mesh (C, -(net spring
    force)/node area), over nodes under the tissue with |T_C| > ``threshold`` max |T_C|, at the
    stored substrate frames nearest ``times`` (min), for each stress law. Variables over
    (law, time): ``rel_rms`` ||T_B - T_C||/||T_C||, ``r_x``, ``r_y`` (Pearson per component),
    ``n_nodes``; and, law-independent, ``bond_rel_rms``: the direct spring tractions against the
    bond forces spread to nodes (they differ by the node drag, spec A27). All are ratios, units 1.
    The figures use the paper's law (spec A27); C09 asks which of the two laws agrees better
    with the springs."""
    f = frames(traj)
    # the node fields of each law (direct_traction_field) are the two sides of the comparison
    nodes = {law: direct_traction_field(f, times, law, h_g) for law in laws}
    d0 = nodes[laws[0]]
    h = float(d0.attrs["grid_spacing_um"])
    T = d0.sizes["time"]
    res = {k: np.full((len(laws), T), np.nan) for k in ("rel_rms", "r_x", "r_y", "n_nodes")}
    bond = np.full(T, np.nan)
    tcx, tcy = d0["Tx_direct"].values, d0["Ty_direct"].values
    for j in range(T):
        mask = (d0["under_tissue"].values[j].astype(bool) if f.has_geometry
                else np.ones(d0.sizes["node"], bool))
        if d0.attrs["bonds_recorded"]:
            bond[j] = TR.compare_tractions(tcx[j], tcy[j], d0["Tx_bond"].values[j],
                                           d0["Ty_bond"].values[j], mask, threshold)["rel_rms"]
        for i, law in enumerate(laws):
            c = TR.compare_tractions(nodes[law]["Tx_grid"].values[j], nodes[law]["Ty_grid"].values[j],
                                     tcx[j], tcy[j], mask, threshold)
            for k in ("rel_rms", "r_x", "r_y"):
                res[k][i, j] = c[k]
            res["n_nodes"][i, j] = c["n"]
    co = {"law": list(laws), "time": d0["time"].values}
    out = xr.Dataset(dict(
        rel_rms=da(res["rel_rms"], ("law", "time"), co, "1", "||T_grid - T_direct|| / ||T_direct||", figure="S15 Fig D"),
        r_x=da(res["r_x"], ("law", "time"), co, "1", "Pearson r of Tx, grid vs direct"),
        r_y=da(res["r_y"], ("law", "time"), co, "1", "Pearson r of Ty, grid vs direct"),
        n_nodes=da(res["n_nodes"], ("law", "time"), co, "1", "nodes compared"),
        bond_rel_rms=da(bond, "time", {"time": co["time"]}, "1",
                        "||T_direct - T_bonds|| / ||T_bonds||: spring vs bond-force tractions")))
    out.attrs.update(threshold=threshold, grid_spacing_um=h, figure="S15 Fig", claim="C09")
    return out

