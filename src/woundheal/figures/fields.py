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
           "median_replicate"]

#: Fig 1C snapshot times (min), as in the paper's panel
FIG1C_TIMES = (15.0, 33.0, 64.0)
#: kymograph radius range (um): the 150-cell patch radius is about 70 um (spec 4, S13 note)
KYMO_R_MAX = 70.0


# ---------------------------------------------------------------------------- helpers
def _open(paths: Sequence) -> list:
    return [obs.frames(p) for p in sorted(map(str, paths))]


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
    fr = _open(paths)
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
              traction_stride: int = 3) -> xr.Dataset:
    """One replicate's tissue at the frames nearest ``times`` (min): cell polygons (um, NaN
    padded over ``corner``), cell modes (0 bulk, 1 crawling, 2 purse-string), centroids and
    centroid velocities (um/hr), and, with substrate output, the grid-method traction Tx, Ty
    (Pa, cell on substrate) subsampled every ``traction_stride`` grid points (Fig 1C, 4A).
    ``replicate="median"`` picks the replicate with the median closure time (spec 1, Fig 1C);
    an int picks that replicate. Times past the end of the run take its last frame."""
    fr = _open(paths)
    k = median_replicate(fr) if replicate == "median" else int(replicate)
    f = fr[k]
    f.require_geometry()
    want = np.asarray(times, dtype=float)
    idx = np.array([int(np.argmin(np.abs(f.time - t))) for t in want])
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
    if f.has_substrate:
        # one call per snapshot: several requested times may share a stored frame
        tf = xr.concat([obs.traction_field(f, time=float(f.time[i]))[["Tx", "Ty"]].isel(time=0)
                        for i in idx], dim="snapshot", coords="minimal", compat="override")
        tf = tf.isel(x=slice(None, None, traction_stride), y=slice(None, None, traction_stride))
        tf = tf.drop_vars([v for v in ("time",) if v in tf.coords])
        tf = tf.assign_coords(snapshot=np.arange(S))
        tf = tf.rename(x="grid_x", y="grid_y")
        ds = xr.merge([ds, tf], compat="override")
    ds.attrs.update(replicate=k, seed=int(f.seed), closure_time=float(f.closure["tc"]),
                    traction=int(f.has_substrate))
    return ds


def theta(paths, n_bins: int = 24) -> xr.Dataset:
    """P(theta) (1/rad) of the angle between cell velocity and the direction to the wound centre,
    pooled over the replicates (cells within 30 um of the wound boundary, frames in [0, t_c];
    Fig 4B, C64, C65), with the pooled guidance G (fraction with |theta| < pi/2)."""
    fr = _open(paths)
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
    fr = _open(paths)
    parts = [obs.velocity_correlation(f, targets=targets, bin_width=bin_width, r_max=r_max)
             .to_dataset(name="C_vv") for f in fr]
    out = _nanmean_stack(parts)
    out.attrs.update(n_replicates=len(fr))
    return out


#: field name -> function over one point's replicate trajectories
FIELD_FUNCS: dict[str, Callable] = {
    "kymographs": kymographs,
    "snapshots": snapshots,
    "theta": theta,
    "cvv": velocity_correlation,
    "velocity_field": lambda paths: snapshots(paths, times=(30.0,), replicate=0),
}

#: figure -> {sweep: fields} (the sweeps must declare ``output_geometry: true``)
FIELDS: dict[str, dict[str, tuple[str, ...]]] = {
    "fig1": {"CF": ("snapshots", "kymographs")},
    "fig4": {"AB": ("theta", "velocity_field")},
    "s13": {"AC": ("cvv",)},
}


def field_sweeps(figure: str) -> dict[str, tuple[str, ...]]:
    return FIELDS.get(figure, {})


# ---------------------------------------------------------------------------- assembly
def figure_fields(figure: str, table, inputs: Sequence | None = None) -> dict[str, xr.Dataset]:
    """``{"<sweep>/<field>": Dataset}`` for ``figure`` from its grid table (rows with ``sweep``,
    ``run_id``, ``replicate`` and the swept columns, as in :func:`woundheal.pipeline.expand_grid`)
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
                ds = xr.concat(parts, dim="point", join="outer", combine_attrs="drop_conflicts")
                vals = {d: [rows[rows["run_id"] == r][d].iloc[0] for r in points] for d in dims}
                ds = ds.assign_coords({d: ("point", v) for d, v in vals.items()})
            else:
                ds = parts[0]
            ds.attrs.update(figure=figure, sweep=sweep, field=name)
            out[f"{sweep}/{name}"] = ds
    return out


def write_fields(fields: Mapping[str, xr.Dataset], out) -> Path:
    """Write ``{"<sweep>/<field>": Dataset}`` as one netCDF file with a group each (atomically)."""
    from ..pipeline import _atomic_netcdf, _sanitize_attrs

    tree = xr.DataTree.from_dict({f"/{k}": _sanitize_attrs(v.copy()) for k, v in fields.items()})
    tree.attrs["fields"] = ",".join(fields)
    return _atomic_netcdf(tree, out)


def read_fields(path) -> dict[str, xr.Dataset]:
    """``{"<sweep>/<field>": Dataset}`` from :func:`write_fields` (empty if ``path`` is None)."""
    if path is None:
        return {}
    with xr.open_datatree(path) as tree:
        names = str(tree.attrs.get("fields", "")).split(",")
        return {k: tree[k].to_dataset().load() for k in names if k}
