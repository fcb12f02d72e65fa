"""Figure fields: the trajectory-derived data of the panels that a scalar summary cannot carry
(snapshots, kymographs, distributions, correlation curves), computed once per figure into
``results/<figure>/fields.nc`` so that rendering stays a pure function of files on disk.

:data:`FIELDS` says, per figure, which sweep feeds which field; each field is a function
``field(paths) -> xarray.Dataset`` over the replicate trajectories of one grid point (see
:data:`FIELD_FUNCS`). :func:`figure_fields` evaluates them for every point of the sweep and
stacks the points along ``point`` (with the swept parameters as coordinates on ``point``);
:func:`write_fields` / :func:`read_fields` store ``{"<sweep>/<field>": Dataset}`` as netCDF
groups. The observables themselves live in :mod:`woundheal.observables`; this module only picks
replicates, frames and windows the way each panel of the paper shows them (spec section 1).
"""
from __future__ import annotations

import logging
import time as _time
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np
import xarray as xr

from .. import observables as obs

log = logging.getLogger(__name__)

__all__ = ["FIELDS", "FIELD_FUNCS", "figure_fields", "write_fields", "read_fields",
           "field_sweeps", "kymographs", "snapshots", "theta", "velocity_correlation",
           "median_replicate", "edge_curvature", "wound_outlines", "snapshot_at_fraction",
           "traction_maps", "traction_kymographs", "bond_angle_field", "adhesion_snapshot",
           "morphology", "traction_methods"]

#: Fig 1C snapshot times (min), as in the paper's panel (a shorter run shows the same fractions
#: of its own length, :func:`_distinct_frames`)
FIG1C_TIMES = (15.0, 33.0, 64.0)
#: kymograph radius range (um): the 150-cell patch radius is about 70 um (spec 4, S13 note)
KYMO_R_MAX = 70.0


# ---------------------------------------------------------------------------- helpers
def median_replicate(fr: list) -> int:
    """Index (into ``fr``) of the replicate with the median closure time; censored runs count as
    slower than every closed one (spec 1, Fig 1C: "the replicate with the median t_c")."""
    tc = np.array([f.closure["tc"] if np.isfinite(f.closure["tc"]) else np.inf for f in fr])
    order = np.argsort(tc, kind="stable")
    return int(order[(len(order) - 1) // 2])


def _nanmean_stack(parts: list[xr.Dataset], dim: str = "replicate") -> xr.Dataset:
    """Replicate mean of datasets on possibly different time axes (runs stop at closure): outer
    join, NaN-aware mean; ``n_replicates`` counts the replicates that reached each time."""
    st = xr.concat(parts, dim=dim, join="outer", combine_attrs="drop_conflicts")
    with np.errstate(all="ignore"):
        out = st.mean(dim, skipna=True, keep_attrs=True)
    for v in out.data_vars:
        out[v].attrs = dict(parts[0][v].attrs)
    return out


# ---------------------------------------------------------------------------- fields
def kymographs(paths, bin_width: float = 2.0, r_max: float = KYMO_R_MAX) -> xr.Dataset:
    """Replicate-mean kymographs over (time, r), r the distance (um) from the wound centre
    (c_w(0) for circles, spec 3.14): v_r and |v_theta| of cell centroids (um/hr, Fig 1D, 1E;
    S2 Fig B-D) and, where the runs stored the substrate, the grid-method tractions T_r,
    T_theta (Pa, cell on substrate; Fig 1F) on their own ``substrate_time`` axis (min)."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    vel = [obs.velocity_kymograph(f, by="centre", bin_width=bin_width, r_max=r_max) for f in fr]
    out = _nanmean_stack([v[["v_r", "abs_v_theta"]] for v in vel])
    sub = [f for f in fr if f.has_substrate]
    if sub:
        tr = [obs.traction_kymograph(f, by="centre", bin_width=bin_width, r_max=r_max)
              for f in sub]
        keep = [v for v in ("T_r", "T_theta") if v in tr[0]]
        t = _nanmean_stack([d[keep] for d in tr]).rename(time="substrate_time")
        t["substrate_time"].attrs.update(units="min", long_name="time of the substrate frames")
        out = xr.merge([out, t], compat="override", join="outer")
    out["time"].attrs.update(units="min")
    out.attrs.update(n_replicates=len(fr), bin_width=bin_width, r_max=r_max,
                     traction=int(bool(sub)))
    return out


def snapshots(paths, times: Sequence[float] = FIG1C_TIMES, replicate: str = "median",
              traction_stride: int = 3, interior: bool = False) -> xr.Dataset:
    """One replicate's tissue at the frames nearest ``times`` (min): cell polygons (um, NaN
    padded over ``corner``), cell modes (0 bulk, 1 crawling, 2 purse-string), centroids and
    centroid velocities (um/hr), and, with substrate output, the grid-method traction Tx, Ty
    (Pa, cell on substrate) subsampled every ``traction_stride`` grid points (Fig 1C, 4A).
    ``replicate="median"`` picks the replicate with the median closure time (spec 1, Fig 1C);
    an int picks that replicate (among the usable ones). A time past the end of the run takes
    its last frame, unless several times would then show one frame: the snapshots are then at
    the same fractions of the run (:func:`_distinct_frames`; ``requested_time`` keeps the times
    asked for, ``time`` is the frame's); ``interior=True`` keeps to the frames that have a
    velocity (the centroid velocity is a central difference, NaN on the first and last frame).
    Failed replicates are left out (:func:`_usable`)."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    k = _pick(fr, replicate)
    f = fr[k]
    f.require_geometry()
    want = np.asarray(times, dtype=float)
    return _snapshot(f, _distinct_frames(f, want, interior), want, k, traction_stride)


def _snapshot(f, idx, want, k: int, traction_stride: int = 3, traction: bool = True) -> xr.Dataset:
    """The :func:`snapshots` dataset of frames ``idx`` of one replicate's :class:`Frames` ``f``
    (``want``: the requested times, min; ``k``: the replicate's index, recorded)."""
    cv = f.cv[idx]                                        # (S, C, corner)
    vx_all, vy_all = f.vx[idx], f.vy[idx]
    S, C, M = cv.shape
    px = np.full((S, C, M), np.nan)
    py = np.full((S, C, M), np.nan)
    ok = cv >= 0
    for s in range(S):
        px[s][ok[s]] = vx_all[s][cv[s][ok[s]]]
        py[s][ok[s]] = vy_all[s][cv[s][ok[s]]]
    _, _, cx, cy = f.cells
    vx, vy = f.velocity(1)
    wx, wy = f.centre("current")
    c = {"snapshot": np.arange(S), "cell": np.arange(C), "corner": np.arange(M)}
    ds = xr.Dataset(dict(
        poly_x=(("snapshot", "cell", "corner"), px, {"units": "um"}),
        poly_y=(("snapshot", "cell", "corner"), py, {"units": "um"}),
        cell_mode=(("snapshot", "cell"), f.mode[idx].astype(np.int8),
              {"units": "1", "long_name": "0 bulk, 1 crawling, 2 purse-string"}),
        cx=(("snapshot", "cell"), cx[idx], {"units": "um"}),
        cy=(("snapshot", "cell"), cy[idx], {"units": "um"}),
        vx=(("snapshot", "cell"), vx[idx], {"units": "um hr-1"}),
        vy=(("snapshot", "cell"), vy[idx], {"units": "um hr-1"}),
        wound_cx=(("snapshot",), wx[idx], {"units": "um"}),
        wound_cy=(("snapshot",), wy[idx], {"units": "um"}),
        time=(("snapshot",), f.time[idx], {"units": "min", "long_name": "frame time"}),
        requested_time=(("snapshot",), want, {"units": "min"}),
    ), coords=c)
    if traction and f.has_substrate:
        # one call per snapshot: several requested times may share a stored frame
        tf = xr.concat([obs.traction_field(f, time=float(f.time[i]))[["Tx", "Ty"]].isel(time=0)
                        for i in idx], dim="snapshot", coords="minimal", compat="override")
        tf = tf.isel(x=slice(None, None, traction_stride), y=slice(None, None, traction_stride))
        tf = tf.drop_vars([v for v in ("time",) if v in tf.coords])
        tf = tf.assign_coords(snapshot=np.arange(S))
        tf = tf.rename(x="grid_x", y="grid_y")
        ds = xr.merge([ds, tf], compat="override")
    ds.attrs.update(replicate=k, seed=int(f.seed), closure_time=float(f.closure["tc"]),
                    traction=int(traction and f.has_substrate), t_end=float(f.time[-1]))
    return ds


def theta(paths, n_bins: int = 24) -> xr.Dataset:
    """P(theta) (1/rad) of the angle between cell velocity and the direction to the wound centre,
    pooled over the replicates (cells within 30 um of the wound boundary, frames in [0, t_c];
    Fig 4B, C64, C65), with the pooled guidance G (fraction with |theta| < pi/2)."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    th = np.concatenate([np.asarray(obs.theta_samples(f)["theta"].values, float) for f in fr])
    th = th[np.isfinite(th)]
    p = obs.theta_distribution(th, n_bins)
    ds = p.to_dataset(name="P_theta")
    ds["guidance"] = xr.DataArray(float(np.mean(np.abs(th) < np.pi / 2)) if th.size else np.nan,
                                  attrs={"units": "1"})
    ds.attrs.update(n_samples=int(th.size), n_replicates=len(fr))
    return ds


def velocity_correlation(paths, targets=(0.1, 0.3, 0.5, 0.7, 0.9), bin_width: float = 2.0,
                         r_max: float = 2 * KYMO_R_MAX) -> xr.Dataset:
    """Replicate-mean C_vv(r) (1) at the times t/t_c in ``targets`` (S13 Fig A-C; C26, C27),
    r in um; see :func:`woundheal.observables.velocity_correlation`."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    parts = [obs.velocity_correlation(f, targets=targets, bin_width=bin_width, r_max=r_max)
             .to_dataset(name="C_vv") for f in fr]
    out = _nanmean_stack(parts)
    out.attrs.update(n_replicates=len(fr))
    return out


# ---------------------------------------------------------------------------- fields, issue 4
#: Fig 2F curvature bins (1/um): the flower eps = 0.2 wound spans about -0.1 ... 0.2 /um at the
#: 3-um Menger stencil; samples outside are counted in ``n_outside`` but not binned
KAPPA_EDGES = np.round(np.linspace(-0.3, 0.3, 25), 6)
#: S2 Fig A snapshot times (min), as in the paper's panel
S2A_TIMES = (5.0, 30.0, 60.0)
#: S5 Fig snapshot times (min), as in the paper's panel
S5_TIMES = (6.0, 18.0, 30.0)
#: S15 Fig snapshot times (min), as in the paper's panel
S15_TIMES = (30.0, 36.0, 42.0)


def _usable(paths) -> tuple[list, list[str]]:
    """The Frames of the replicates that have per-frame geometry, and why the others were left
    out (runs the model could not complete are recorded without frames,
    woundheal.pipeline.runs.failed_run): a panel then draws the runs that exist instead of
    failing the whole figure."""
    fr, why = [], []
    for p in sorted(map(str, paths)):
        with xr.open_dataset(p) as ds:
            if int(ds.attrs.get("failed", 0)):
                why.append(f"{Path(p).name}: run failed ({ds.attrs.get('error_type', '?')})")
                continue
            if "vertex_x" not in ds or "time" not in ds.dims:
                why.append(f"{Path(p).name}: no geometry (output_geometry was false)")
                continue
        fr.append(obs.frames(p))
    return fr, why


def _empty(why: list[str], **attrs) -> xr.Dataset:
    """Placeholder of a point none of whose replicates could be used; the figure draws
    'not available' with the reason."""
    return xr.Dataset(attrs=dict(missing="; ".join(why) or "no usable replicate", **attrs))


def _pick(fr: list, replicate="median") -> int:
    return median_replicate(fr) if replicate == "median" else min(int(replicate), len(fr) - 1)


def _frames_at(f, times) -> np.ndarray:
    """Index of the frame nearest each time (min); past the end of the run, the last frame."""
    return np.array([int(np.argmin(np.abs(f.time - t))) for t in np.atleast_1d(times)])


def _distinct_frames(f, times, interior: bool = False) -> np.ndarray:
    """Frames of a row of snapshots at ``times`` (min): the frames nearest ``times`` when those
    are distinct. When two or more fall on one frame (a run that ends before the later times,
    e.g. at a reduced scale, so that every time past its end is its last frame), the frames
    nearest the same fractions of the run, ``times / max(times) * t_end``, kept off the initial
    frame for times > 0 and made distinct by stepping each earlier snapshot back to a frame
    before the next one (so that late, closely spaced times stay late and in order); a run with
    fewer frames than ``times`` repeats its last frames. ``interior`` keeps to the frames that
    have a central-difference velocity (not the first or last)."""
    want = np.asarray(times, dtype=float)
    lo, hi = (1, f.n_frames - 2) if interior and f.n_frames > 2 else (0, f.n_frames - 1)
    idx = np.clip(_frames_at(f, want), lo, hi)
    if want.size < 2 or np.unique(idx).size == idx.size:
        return idx
    top = float(np.nanmax(want))
    if top > 0 and hi - lo + 1 >= want.size:
        first = lo + 1 if hi - lo >= want.size else lo
        near = np.clip(_frames_at(f, want / top * float(f.time[hi])), lo, hi)
        near = np.where(want > 0, np.maximum(near, first), near)
        order = np.argsort(want, kind="stable")
        step = near[order].copy()
        for i in range(step.size - 2, -1, -1):
            step[i] = min(step[i], step[i + 1] - 1)
        if step.min() >= lo:
            out = np.empty_like(near)
            out[order] = step
            return out
    return np.minimum(lo + np.arange(want.size), hi)


def _padded(rows: list[np.ndarray], fill=np.nan) -> np.ndarray:
    """Stack 1-d arrays of different lengths into (len(rows), max length), padded with ``fill``."""
    n = max([r.size for r in rows] + [1])
    out = np.full((len(rows), n), fill, dtype=float)
    for i, r in enumerate(rows):
        out[i, :r.size] = r
    return out


def _add_shape_index(ds: xr.Dataset, f, idx) -> xr.Dataset:
    """Per-cell shape index q = P / sqrt(A) (1) of the snapshot frames, and its across-cell mean
    and SD (S9 Fig, S10 Fig C-D)."""
    q = np.asarray(obs.shape_index(f).values)[idx]
    ds["shape_index"] = (("snapshot", "cell"), q, {"units": "1", "long_name": "cell shape index P/sqrt(A)"})
    with np.errstate(all="ignore"):
        ds["mean_shape_index"] = (("snapshot",), np.nanmean(q, axis=1), {"units": "1"})
        ds["sd_shape_index"] = (("snapshot",), np.nanstd(q, axis=1, ddof=1), {"units": "1"})
    return ds


def edge_curvature(paths, s: float = 3.0, t_max_frac: float = 0.7, max_samples: int = 3000,
                   edges=KAPPA_EDGES) -> xr.Dataset:
    """Local normal edge velocity v_n (um/hr, advancing into the wound > 0) against local wound
    curvature kappa (1/um, convex > 0; Menger at arc length +-``s`` um) at the wound vertices,
    pooled over the replicates and the frames t <= ``t_max_frac`` t_c (Fig 2F; spec 3.14, A42;
    see :func:`woundheal.observables.edge_velocity_curvature`): bin means ``v_n_mean`` with
    ``v_n_sem`` and ``n`` over ``kappa_bin`` (bin centres, 1/um), the least-squares line
    v_n = slope kappa + intercept (um^2/hr, um/hr) over all samples, and at most
    ``max_samples`` samples (random, seed 0) for the scatter, with their vertex's cell mode
    (1 crawling, 2 purse-string)."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    parts = [obs.edge_velocity_curvature(f, s=s, t_max_frac=t_max_frac) for f in fr]
    kap = np.concatenate([np.asarray(p["kappa"].values, float) for p in parts])
    vn = np.concatenate([np.asarray(p["v_n"].values, float) for p in parts])
    md = np.concatenate([np.asarray(p["mode"].values, float) for p in parts])
    ok = np.isfinite(kap) & np.isfinite(vn)
    kap, vn, md = kap[ok], vn[ok], md[ok]
    nb = edges.size - 1
    b = np.searchsorted(edges, kap, side="right") - 1
    inb = (b >= 0) & (b < nb)
    n = np.bincount(b[inb], minlength=nb)
    s1 = np.bincount(b[inb], weights=vn[inb], minlength=nb)
    s2 = np.bincount(b[inb], weights=vn[inb] ** 2, minlength=nb)
    with np.errstate(all="ignore"):
        mean = np.where(n > 0, s1 / n, np.nan)
        var = np.where(n > 1, (s2 - n * mean ** 2) / (n - 1), np.nan)
        sem = np.sqrt(np.maximum(var, 0) / n)
    slope = intercept = np.nan
    if kap.size >= 3 and np.ptp(kap) > 0:
        slope, intercept = (float(v) for v in np.polyfit(kap, vn, 1))
    keep = np.arange(kap.size)
    if kap.size > max_samples:
        keep = np.sort(np.random.default_rng(0).choice(kap.size, max_samples, replace=False))
    centres = 0.5 * (edges[1:] + edges[:-1])
    ds = xr.Dataset(dict(
        v_n_mean=(("kappa_bin",), mean, {"units": "um hr-1", "long_name": "bin-mean normal edge velocity"}),
        v_n_sem=(("kappa_bin",), sem, {"units": "um hr-1", "long_name": "SEM of the bin mean"}),
        n=(("kappa_bin",), n, {"units": "1", "long_name": "samples per bin"}),
        kappa=(("sample",), kap[keep], {"units": "um-1", "long_name": "local wound curvature (convex > 0)"}),
        v_n=(("sample",), vn[keep], {"units": "um hr-1",
                                     "long_name": "normal edge velocity (into the wound > 0)"}),
        vertex_mode=(("sample",), md[keep], {"units": "1", "long_name": "1 crawling, 2 purse-string"}),
        slope=((), slope, {"units": "um2 hr-1", "long_name": "least-squares slope dv_n/dkappa"}),
        intercept=((), intercept, {"units": "um hr-1", "long_name": "least-squares v_n at kappa = 0"}),
    ), coords={"kappa_bin": ("kappa_bin", centres, {"units": "um-1"}), "sample": np.arange(keep.size)})
    ds.attrs.update(n_samples=int(kap.size), n_outside=int((~inb).sum()), n_replicates=len(fr),
                    stencil_um=s, t_max_frac=t_max_frac)
    return ds


def wound_outlines(paths, n_outlines: int = 8, replicate="median") -> xr.Dataset:
    """Wound outlines of one replicate (the median closure time) at ``n_outlines`` frames evenly
    spaced over [0, t_c] (t_end if censored) (Fig 2G): ``outline_x``, ``outline_y`` (um) over
    (outline, outline_vertex), each loop closed on itself and loops separated by NaN; the mode of
    the cell owning each vertex's outgoing wound edge, ``edge_mode`` (1 crawling, 2 purse-string,
    NaN between loops); and the wound ``roughness`` P/P_hull - 1 and ``negative_curvature_fraction``
    (1) at those frames (C63)."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    k = _pick(fr, replicate)
    f = fr[k]
    idx = np.unique(_frames_at(f, np.linspace(0.0, f.closure["window"], n_outlines)))
    xs, ys, ms = [], [], []
    for t in idx:
        lx, ly, start = f.loop_xy(t)
        own = f.wound_owner[t]
        md = np.where(own >= 0, f.mode[t, np.maximum(own, 0)], -1).astype(float)
        md[md < 0] = np.nan
        px, py, pm = [], [], []
        for q in range(start.size - 1):
            a, b = start[q], start[q + 1]
            if b - a < 2:
                continue
            px += [lx[a:b], lx[a:a + 1], [np.nan]]
            py += [ly[a:b], ly[a:a + 1], [np.nan]]
            pm += [md[a:b], md[a:a + 1], [np.nan]]
        cat = lambda v: np.concatenate(v) if v else np.zeros(0)  # noqa: E731
        xs.append(cat(px))
        ys.append(cat(py))
        ms.append(cat(pm))
    sh = obs.wound_shape(f)
    ds = xr.Dataset(dict(
        outline_x=(("outline", "outline_vertex"), _padded(xs), {"units": "um"}),
        outline_y=(("outline", "outline_vertex"), _padded(ys), {"units": "um"}),
        edge_mode=(("outline", "outline_vertex"), _padded(ms),
                   {"units": "1", "long_name": "1 crawling, 2 purse-string"}),
        time=(("outline",), f.time[idx], {"units": "min", "long_name": "frame time"}),
        roughness=(("outline",), np.asarray(sh["roughness"].values)[idx], {"units": "1"}),
        negative_curvature_fraction=(("outline",), np.asarray(sh["negative_curvature_fraction"].values)[idx],
                                     {"units": "1"}),
    ), coords={"outline": np.arange(idx.size), "outline_vertex": np.arange(max([x.size for x in xs] + [1]))})
    ds.attrs.update(replicate=k, seed=int(f.seed), closure_time=float(f.closure["tc"]),
                    window=float(f.closure["window"]))
    return ds


def snapshot_at_fraction(paths, fractions=(0.5,), replicate="median", traction: bool = False,
                         traction_stride: int = 3) -> xr.Dataset:
    """:func:`snapshots` of one replicate (the median closure time) at the frames nearest
    ``fractions`` of its t_c (t_end if censored): cell polygons (um), modes, centroid
    velocities (um/hr), with the grid traction (Pa) if ``traction`` and the run stored the
    substrate; plus each cell's shape index q (1) and its across-cell mean and SD. Fig 2F inset
    (velocity field of the purse-string wound at t_c / 2), S9 Fig and S10 Fig C-D (just before
    closure, 0.9 t_c)."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    k = _pick(fr, replicate)
    f = fr[k]
    want = np.asarray(fractions, dtype=float) * f.closure["window"]
    idx = _frames_at(f, want)
    ds = _snapshot(f, idx, want, k, traction_stride, traction=traction)
    ds = _add_shape_index(ds, f, idx)
    ds["fraction_of_tc"] = (("snapshot",), np.asarray(fractions, float), {"units": "1"})
    ds.attrs.update(censored=int(f.closure["censored"]), window=float(f.closure["window"]))
    return ds


def traction_maps(paths, times: Sequence[float] = S2A_TIMES, traction_stride: int = 2) -> xr.Dataset:
    """S2 Fig A: :func:`snapshots` of the median-t_c replicate at ``times`` (min) with the
    grid-method traction Tx, Ty (Pa, cell on substrate) every ``traction_stride`` grid points
    (h_g = 1 um), for the traction-magnitude maps."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    k = _pick(fr)
    f = fr[k]
    ds = _snapshot(f, _distinct_frames(f, times), np.asarray(times, float), k, traction_stride)
    if not f.has_substrate:
        ds.attrs["missing"] = "substrate displacements not recorded (output_substrate was false)"
    return ds


def traction_kymographs(paths, bin_width: float = 2.0, r_max: float = KYMO_R_MAX) -> xr.Dataset:
    """S2 Fig B-D: replicate-mean kymographs of the radial and tangential grid-method traction
    T_r, T_theta (Pa, cell on substrate; T_r > 0 outward) over (substrate_time min, r um), r the
    distance from the wound centre; the tractions of :func:`kymographs` without the velocity
    kymographs."""
    fr, why = _usable(paths)
    sub = [f for f in fr if f.has_substrate]
    if not sub:
        return _empty(why + ["substrate displacements not recorded (output_substrate was false)"])
    tr = [obs.traction_kymograph(f, by="centre", bin_width=bin_width, r_max=r_max)[["T_r", "T_theta"]]
          for f in sub]
    out = _nanmean_stack(tr).rename(time="substrate_time")
    out["substrate_time"].attrs.update(units="min", long_name="time of the substrate frames")
    out.attrs.update(n_replicates=len(sub), bin_width=bin_width, r_max=r_max)
    return out


def _leading_edge_bonds(f, t):
    """Bound vertices of frame t's leading-edge cells, excluding vertices shared by a crawling
    and a purse-string cell (A41, as :func:`woundheal.observables.bond_angles`): (slots, mode)."""
    from ..model.motility import CRAWL, PS

    md = f.mode[t]
    wc = np.nonzero(md > 0)[0]
    V = f.vx.shape[1]
    has = np.zeros((V, 3), bool)
    for c in wc:
        sl = f.cv[t, c][f.cv[t, c] >= 0]
        has[sl, md[c]] = True
    bound = np.asarray(f.ds["vertex_bound"].values[t]) > 0
    idx = np.nonzero((has[:, CRAWL] ^ has[:, PS]) & bound)[0]
    return idx, np.where(has[idx, CRAWL], CRAWL, PS)


def bond_angle_field(paths, bin_width: float = 10.0) -> xr.Dataset:
    """S3 Fig A-B: density (1/deg) of the axial angle psi in [0, 90] deg between each
    leading-edge bond's force and the radial direction from c_w(t), pooled over the replicates
    and the frames in [0, t_c], per owning cell type (``cell_type`` crawling / purse_string;
    A41, :func:`woundheal.observables.bond_angles`), with the fraction below 45 deg and the
    sample counts."""
    fr, why = _usable(paths)
    fr = [f for f in fr if "vertex_bond_fx" in f.ds]
    if not fr:
        return _empty(why + ["no bond forces recorded"])
    smp = [obs.bond_angles(f) for f in fr]
    pooled = xr.concat(smp, dim="sample")
    # the histogram's "mode" dimension would clash with the swept ``mode`` coordinate of ``point``
    h = obs.bond_angle_histogram(pooled, bin_width).rename(mode="cell_type")
    fr45 = obs.bond_angle_fractions(pooled)
    ds = h.to_dataset(name="P_psi")
    ds["below45"] = (("cell_type",), [float(fr45["crawling_below45"]), float(fr45["purse_string_below45"])],
                     {"units": "1", "long_name": "fraction of bonds with psi < 45 deg"})
    ds["n_bonds"] = (("cell_type",), [int(fr45["crawling_n"]), int(fr45["purse_string_n"])], {"units": "1"})
    ds.attrs.update(n_replicates=len(fr), bin_width=bin_width)
    return ds


def adhesion_snapshot(paths, fraction: float = 0.5, replicate="median") -> xr.Dataset:
    """S3 Fig C-E: one replicate's tissue (median t_c) at the frame nearest ``fraction`` t_c
    (:func:`snapshots` variables) with the focal adhesions of its leading-edge cells: vertex
    position ``bond_x``, ``bond_y`` (um), the force on the substrate node ``bond_fx``,
    ``bond_fy`` (nN), the owning cell's ``bond_mode`` (1 crawling, 2 purse-string) and
    ``bond_psi`` (deg, axial angle to the radial direction from c_w(t)), over ``bond``."""
    fr, why = _usable(paths)
    fr = [f for f in fr if "vertex_bond_fx" in f.ds]
    if not fr:
        return _empty(why + ["no bond forces recorded"])
    k = _pick(fr, replicate)
    f = fr[k]
    want = np.array([fraction * f.closure["window"]])
    idx = _frames_at(f, want)
    ds = _snapshot(f, idx, want, k, traction=False)
    t = int(idx[0])
    sl, md = _leading_edge_bonds(f, t)
    x, y = f.vx[t, sl], f.vy[t, sl]
    fx = np.asarray(f.ds["vertex_bond_fx"].values[t, sl], float)
    fy = np.asarray(f.ds["vertex_bond_fy"].values[t, sl], float)
    cwx, cwy = f.centre("current")
    rx, ry = x - cwx[t], y - cwy[t]
    with np.errstate(all="ignore"):
        c = np.abs(fx * rx + fy * ry) / (np.hypot(fx, fy) * np.hypot(rx, ry))
    psi = np.degrees(np.arccos(np.clip(c, 0.0, 1.0)))
    b = {"bond": np.arange(sl.size)}
    ds = ds.assign(
        bond_x=xr.DataArray(x, b, ("bond",), attrs={"units": "um"}),
        bond_y=xr.DataArray(y, b, ("bond",), attrs={"units": "um"}),
        bond_fx=xr.DataArray(fx, b, ("bond",), attrs={"units": "nN", "long_name": "bond force on the node"}),
        bond_fy=xr.DataArray(fy, b, ("bond",), attrs={"units": "nN", "long_name": "bond force on the node"}),
        bond_mode=xr.DataArray(md.astype(np.int8), b, ("bond",), attrs={"units": "1"}),
        bond_psi=xr.DataArray(psi, b, ("bond",), attrs={"units": "deg"}))
    ds["fraction_of_tc"] = (("snapshot",), [fraction], {"units": "1"})
    return ds


def morphology(paths, times: Sequence[float] = S5_TIMES) -> xr.Dataset:
    """S5 Fig A-C: :func:`snapshots` (no tractions) of the median-t_c replicate of the AR = 4
    wound at ``times`` (min), with the wound's second-moment aspect ratio and circularity (1)
    at those frames (C54, C55)."""
    fr, why = _usable(paths)
    if not fr:
        return _empty(why)
    k = _pick(fr)
    f = fr[k]
    idx = _distinct_frames(f, times)
    ds = _snapshot(f, idx, np.asarray(times, float), k, traction=False)
    sh = obs.wound_shape(f)
    ds["wound_aspect_ratio"] = (("snapshot",), np.asarray(sh["aspect_ratio"].values)[idx], {"units": "1"})
    ds["circularity"] = (("snapshot",), np.asarray(sh["circularity"].values)[idx], {"units": "1"})
    return ds


def _block_mean(values: np.ndarray, block: np.ndarray, n_blocks: int) -> np.ndarray:
    """NaN-aware mean of ``values`` (..., n) over the groups ``block`` (n,) in [0, n_blocks)."""
    ok = np.isfinite(values)
    num = np.zeros(values.shape[:-1] + (n_blocks,))
    cnt = np.zeros_like(num)
    np.add.at(num, (..., block), np.where(ok, values, 0.0))
    np.add.at(cnt, (..., block), ok.astype(float))
    with np.errstate(all="ignore"):
        return np.where(cnt > 0, num / cnt, np.nan)


def traction_methods(paths, times: Sequence[float] = S15_TIMES, view: float = 40.0,
                     block: int = 3) -> xr.Dataset:
    """S15 Fig A-D at ``times`` (min), replicate 0, within +-``view`` um of the initial wound
    centre, every field averaged over blocks of ``block`` x ``block`` points (the direct
    tractions are concentrated on the single nodes that carry a bond, so a plain subsample would
    show which nodes it hit rather than the field): (A) grid-method traction ``Tx``, ``Ty`` (Pa,
    cell on substrate; h_g = 1 um grid); (B) the same carried to the lattice nodes,
    ``Tx_grid``, ``Ty_grid``; (C) the direct spring-mesh tractions -(net spring force)/node area,
    ``Tx_direct``, ``Ty_direct`` (Pa), the node blocks over (``block`` lattice columns x rows) at
    the blocks' mean reference positions ``node_x``, ``node_y`` (um); (D) is B - C, drawn by the
    figure. With the cell polygons of the frames, and the C09 comparison over all single nodes
    under the tissue (:func:`woundheal.observables.traction_comparison`): ``rel_rms``, ``r_x``,
    ``r_y`` (1) over (law, snapshot)."""
    fr, why = _usable(paths)
    fr = [f for f in fr if f.has_substrate]
    if not fr:
        return _empty(why + ["substrate displacements not recorded (output_substrate was false)"])
    f = fr[0]
    idx = _distinct_frames(f, times)
    ds = _snapshot(f, idx, np.asarray(times, float), 0, traction=False)
    cx0, cy0 = (float(v[0]) for v in f.centre("initial"))
    # per requested time: several times may share one stored frame (short runs)
    tg = xr.concat([obs.traction_field(f, time=float(f.time[i]))[["Tx", "Ty"]].isel(time=0, drop=True)
                    for i in idx], dim="snapshot")
    gx, gy = tg["x"].values, tg["y"].values
    kx = np.nonzero(np.abs(gx - cx0) <= view)[0]
    ky = np.nonzero(np.abs(gy - cy0) <= view)[0]
    tg = tg.isel(x=kx, y=ky).coarsen(x=block, y=block, boundary="trim").mean()
    tg = tg.rename(x="grid_x", y="grid_y").assign_coords(snapshot=ds["snapshot"])
    lat = f.lattice
    j, i = np.divmod(np.arange(lat.n_nodes), lat.nx)
    x0, y0 = lat.reference_positions()
    inside = np.nonzero((np.abs(x0 - cx0) <= view) & (np.abs(y0 - cy0) <= view))[0]
    bi, bj = i[inside] // block, j[inside] // block
    key = (bj - bj.min()) * (bi.max() - bi.min() + 1) + (bi - bi.min())
    uniq, grp = np.unique(key, return_inverse=True)
    nb = uniq.size
    names = ("Tx_grid", "Ty_grid", "Tx_direct", "Ty_direct")
    vals = {k: [] for k in names}
    for t in idx:
        dt = obs.direct_traction_field(f, time=float(f.time[t]))
        for k in names:
            vals[k].append(_block_mean(np.asarray(dt[k].values[0], float)[inside], grp, nb))
    c = {"snapshot": ds["snapshot"].values, "lattice_block": np.arange(nb)}
    suffix = f", {block}x{block} node block mean"
    dn = xr.Dataset({k: (("snapshot", "lattice_block"), np.array(v),
                         {"units": "Pa", "long_name": dt[k].attrs.get("long_name", k) + suffix})
                     for k, v in vals.items()}, coords=c)
    dn = dn.assign_coords(node_x=("lattice_block", _block_mean(x0[inside], grp, nb), {"units": "um"}),
                          node_y=("lattice_block", _block_mean(y0[inside], grp, nb), {"units": "um"}))
    cmp = obs.traction_comparison(f, times=[float(f.time[t]) for t in idx])
    # traction_comparison reports each distinct stored frame once: map them back per snapshot
    ct = cmp["time"].values
    pos = [int(np.argmin(np.abs(ct - f.time[t]))) for t in idx]
    cmp = cmp[["rel_rms", "r_x", "r_y"]].isel(time=pos).rename(time="snapshot")
    cmp = cmp.drop_vars([v for v in ("snapshot",) if v in cmp.coords]).assign_coords(snapshot=ds["snapshot"])
    out = xr.merge([ds, tg, dn, cmp], compat="override", combine_attrs="override")
    out.attrs.update(view_um=view, block=block, wound_cx0=cx0, wound_cy0=cy0,
                     node_area_um2=float(dt.attrs.get("node_area_um2", np.nan)))
    return out

#: field name -> function over one point's replicate trajectories
FIELD_FUNCS: dict[str, Callable] = {
    "kymographs": kymographs,
    "snapshots": snapshots,
    "theta": theta,
    "cvv": velocity_correlation,
    "velocity_field": lambda paths: snapshots(paths, times=(30.0,), replicate=0, interior=True),
    "edge_curvature": edge_curvature,
    "wound_outlines": wound_outlines,
    "velocity_field_half": lambda paths: snapshot_at_fraction(paths, (0.5,)),
    "traction_maps": traction_maps,
    "traction_kymographs": traction_kymographs,
    "bond_angles": bond_angle_field,
    "adhesion_snapshot": adhesion_snapshot,
    "morphology": morphology,
    "before_closure": lambda paths: snapshot_at_fraction(paths, (0.9,)),
    "traction_methods": traction_methods,
}

#: figure -> {sweep: fields} (the sweeps must declare ``output_geometry: true``)
FIELDS: dict[str, dict[str, tuple[str, ...]]] = {
    "fig1": {"CF": ("snapshots", "kymographs")},
    "fig4": {"AB": ("theta", "velocity_field")},
    "s13": {"AC": ("cvv",)},
    "fig2": {"FG": ("edge_curvature", "wound_outlines", "velocity_field_half")},
    "s2": {"AD": ("traction_maps", "traction_kymographs")},
    "s3": {"AE": ("bond_angles", "adhesion_snapshot")},
    "s5": {"AC": ("morphology",)},
    "s9": {"A": ("before_closure",)},
    "s10": {"AF": ("before_closure",)},
    "s15": {"AD": ("traction_methods",)},
}


def field_sweeps(figure: str) -> dict[str, tuple[str, ...]]:
    return FIELDS.get(figure, {})


# ---------------------------------------------------------------------------- assembly
def figure_fields(figure: str, table, inputs: Sequence | None = None) -> dict[str, xr.Dataset]:
    """``{"<sweep>/<field>": Dataset}`` for ``figure`` from its grid table (rows with ``sweep``,
    ``run_id``, ``replicate`` and the swept columns, as in :func:`woundheal.pipeline.grid.expand_grid`)
    and the trajectory files ``results/runs/<run_id>/rep<k>.nc`` (``inputs``: the files, to
    locate the runs directory; default ``results/runs``). Points are stacked along ``point``
    with their swept values as coordinates; a sweep of one point has no ``point`` dimension."""
    import pandas as pd

    df = pd.DataFrame(list(table)) if not isinstance(table, pd.DataFrame) else table
    root = Path("results/runs")
    if inputs:
        root = Path(inputs[0]).parent.parent
    out = {}
    for sweep, names in field_sweeps(figure).items():
        rows = df[df["sweep"] == sweep]
        if rows.empty:
            raise ValueError(f"{figure}: fields need sweep {sweep!r}, which the config does not define")
        dims = [d for d in str(rows["dims"].iloc[0]).split(",") if d]
        points = list(dict.fromkeys(rows["run_id"]))
        for name in names:
            parts = []
            for rid in points:
                pr = rows[rows["run_id"] == rid]
                paths = [root / rid / f"rep{int(k)}.nc" for k in sorted(pr["replicate"])]
                t0 = _time.perf_counter()
                ds = FIELD_FUNCS[name](paths)
                log.info("%s/%s/%s %s: %.1f s", figure, sweep, name, rid, _time.perf_counter() - t0)
                parts.append(ds)
            if dims:
                parts = _fill_placeholders(parts)
                ds = xr.concat(parts, dim="point", join="outer", combine_attrs="drop_conflicts")
                vals = {d: [rows[rows["run_id"] == r][d].iloc[0] for r in points] for d in dims}
                ds = ds.assign_coords({d: ("point", v) for d, v in vals.items()})
            else:
                ds = parts[0]
            ds.attrs.update(figure=figure, sweep=sweep, field=name)
            out[f"{sweep}/{name}"] = ds
    return out


def _fill_placeholders(parts: list[xr.Dataset]) -> list[xr.Dataset]:
    """Points without data (:func:`_empty`: every replicate failed) as all-NaN copies of a point
    with data, keeping their ``missing`` reason: ``xr.concat`` cannot stack a dataset that lacks
    the others' coordinates."""
    good = next((p for p in parts if p.data_vars), None)
    if good is None:
        return parts
    out = []
    for p in parts:
        if p.data_vars:
            out.append(p)
            continue
        blank = good.copy()
        for v in blank.data_vars:
            if blank[v].dtype.kind in "biuf":
                blank[v] = xr.full_like(blank[v], np.nan, dtype=float)
        blank.attrs = dict(p.attrs)
        out.append(blank)
    return out


def write_fields(fields: Mapping[str, xr.Dataset], out) -> Path:
    """Write ``{"<sweep>/<field>": Dataset}`` as one netCDF file with a group each (atomically)."""
    from ..io.netcdf import netcdf_safe, write_netcdf

    tree = xr.DataTree.from_dict({f"/{k}": netcdf_safe(v.copy()) for k, v in fields.items()})
    tree.attrs["fields"] = ",".join(fields)
    return write_netcdf(tree, out)


def read_fields(path) -> dict[str, xr.Dataset]:
    """``{"<sweep>/<field>": Dataset}`` from :func:`write_fields` (empty if ``path`` is None)."""
    if path is None:
        return {}
    with xr.open_datatree(path) as tree:
        names = str(tree.attrs.get("fields", "")).split(",")
        return {k: tree[k].to_dataset().load() for k in names if k}
