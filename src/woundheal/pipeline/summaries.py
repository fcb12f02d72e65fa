"""Summaries: every replicate of a point reduced to its scalar observables and resampled time
series (:func:`summarize_run`, :func:`point_summary`; in the workflow a batch of points per job,
:func:`summarize_batch`: ``results/summaries/<batch>.nc``, a group per point), and
a figure's points stacked into one Dataset per sweep with the swept keys as dimensions
(:func:`summarize_figure`: ``results/<figure>/summary.nc``, the file format of
:func:`woundheal.io.netcdf.write_summary`)."""
from __future__ import annotations

import itertools
import json
import math
import time
from pathlib import Path

from ..io.netcdf import netcdf_safe, read_groups, write_netcdf, write_summary
from .grid import run_id
from .joblog import job_log, log

__all__ = ["SERIES", "summarize_run", "point_summary", "summarize_point", "summarize_batch", "summarize_figure"]

#: time series kept in the per-run summaries (name in summary: trajectory variable)
#: (prefixed ``ts_`` so they never clash with the scalar observables of the same quantity)
SERIES = {
    "ts_area_fraction": "wound_area",           # divided by A(0)
    "ts_purse_string_fraction": "purse_string_fraction",
    "ts_strain_energy": "substrate_strain_energy",
    "ts_tissue_energy": "tissue_energy",
    "ts_adhesion_energy": "adhesion_energy",
    "ts_mean_shape_index": "mean_shape_index",
    "ts_sd_shape_index": "sd_shape_index",
}


# ============================================================================ summaries
def _fallback_summary(ds) -> "xarray.Dataset":
    """Minimal scalars when woundheal.observables is unavailable: t_c, t_c5, censoring, <SE>."""
    import numpy as np
    import xarray as xr

    t = ds["time"].values
    tc = float(ds["closure_time"]) if "closure_time" in ds else np.nan
    t_max = json.loads(ds.attrs.get("params", "{}")).get("t_max", float(t[-1]) if t.size else np.nan)
    censored = not math.isfinite(tc)
    end = tc if not censored else float(t[-1])
    out = dict(
        closure_time=((), tc, dict(units="min", long_name="closure time t_c (NaN if censored)")),
        closure_time_5pct=((), float(ds.get("closure_time_5pct", np.nan)), dict(units="min", long_name="time to 5 % area")),
        censored=((), int(censored), dict(units="1", long_name="1 if not closed by t_max")),
        closure_time_capped=((), tc if not censored else float(t_max),
                             dict(units="min", long_name="t_c with censored runs counted as t_max")),
    )
    se = ds["substrate_strain_energy"].values if "substrate_strain_energy" in ds else np.array([])
    m = np.isfinite(se) & (t <= end) if se.size else np.array([], bool)
    trapz = getattr(np, "trapezoid", None) or np.trapz  # numpy < 2 has only trapz
    if m.sum() > 1:
        mse = float(trapz(se[m], t[m]) / (t[m][-1] - t[m][0]))
    else:
        mse = float(se[m][0]) if m.any() else np.nan
    out["mean_strain_energy"] = ((), mse, dict(units="nN um", long_name="<SE> over [0, t_c]"))
    if "t1_time" in ds and end > 0:
        n = int(np.sum(ds["t1_time"].values <= end))
        out["t1_rate"] = ((), n / (end / 60.0), dict(units="hr-1", long_name="accepted T1s per hr (all kinds)"))
    return xr.Dataset({k: xr.Variable(d, v, a) for k, (d, v, a) in out.items()})


def _series(ds, dt: float, t_end: float) -> "xarray.Dataset":
    import numpy as np
    import xarray as xr

    grid = np.round(np.arange(0.0, t_end + 0.5 * dt, dt), 6)
    t = ds["time"].values.astype(float)
    out = {}
    for name, var in SERIES.items():
        y = np.full(grid.size, np.nan)
        if var in ds:
            v = ds[var].values.astype(float)
            if name == "ts_area_fraction":
                v = v / v[0] if v.size and v[0] > 0 else v * np.nan
            ok = np.isfinite(v)
            if ok.any():
                inside = (grid >= t[ok][0] - 1e-9) & (grid <= t[ok][-1] + 1e-9)
                y[inside] = np.interp(grid[inside], t[ok], v[ok])
            attrs = dict(ds[var].attrs)
            if name == "ts_area_fraction":
                attrs = dict(units="1", long_name="wound area A(t)/A(0)")
        else:
            attrs = dict(missing=f"{var} not in the trajectory")
        out[name] = xr.Variable(("t",), y, attrs)
    return xr.Dataset(out, coords=dict(t=("t", grid, dict(units="min", long_name="time since wounding"))))


def _failed_summary(ds) -> "xarray.Dataset":
    import numpy as np
    import xarray as xr

    v = dict(units="min")
    return xr.Dataset(dict(
        closure_time=xr.Variable((), np.nan, v), closure_time_5pct=xr.Variable((), np.nan, v),
        closure_time_capped=xr.Variable((), np.nan, dict(v, long_name="NaN: the run failed")),
        censored=xr.Variable((), 0, dict(units="1")),
        failed=xr.Variable((), 1, dict(units="1", long_name="1 if the model could not complete the run",
                                       error=str(ds.attrs.get("error", ""))[:500]))))


def summarize_run(path, series_dt: float = 0.6, t_end: float | None = None) -> "xarray.Dataset":
    """Scalar observables of one trajectory plus resampled time series (dimension ``t``).

    Uses :func:`woundheal.observables.summarize`; if that is missing or fails, falls back to a
    minimal summary (closure times, censoring, <SE>, T1 rate) and says so in the attribute
    ``summary_source``."""
    import numpy as np
    import xarray as xr

    from ..model.trajectory import read

    ds = read(path)
    if int(ds.attrs.get("failed", 0)):
        s = _failed_summary(ds)
        params = json.loads(ds.attrs.get("params", "{}"))
        t_end = float(params.get("t_max", 0.0)) if t_end is None else t_end
        s = s.merge(_series(ds.assign_coords(time=("time", np.zeros(0))), series_dt, t_end))
        s["seed"] = xr.Variable((), int(ds.attrs.get("seed", -1)))
        s.attrs = dict(summary_source="failed run", run_id=str(ds.attrs.get("run_id", "")),
                       params=json.dumps(params, sort_keys=True), stop_reason=str(ds.attrs.get("stop_reason", "")),
                       error=str(ds.attrs.get("error", "")))
        return s
    try:
        from ..observables import summarize

        s = summarize(ds, coords=False)
        source = "woundheal.observables.summarize"
    except Exception as e:  # noqa: BLE001 - any failure of the observables falls back
        log.warning("observables.summarize failed on %s (%s: %s); using the minimal fallback summary",
                    path, type(e).__name__, e)
        s = _fallback_summary(ds)
        source = f"fallback ({type(e).__name__}: {e})"
    params = json.loads(ds.attrs.get("params", "{}"))
    if t_end is None:
        t_end = float(params.get("t_max", float(ds["time"].values[-1])))
    ser = _series(ds, series_dt, t_end)
    variables = {k: v.variable for k, v in s.data_vars.items()}
    variables.update((k, v.variable) for k, v in ser.data_vars.items())
    variables["t"] = ser["t"].variable  # named after its dimension: the index coordinate
    variables["failed"] = xr.Variable((), 0, dict(units="1", long_name="1 if the model could not complete the run"))
    variables["seed"] = xr.Variable((), int(ds.attrs.get("seed", -1)))
    attrs = dict(summary_source=source, run_id=str(ds.attrs.get("run_id", run_id(params))),
                 params=json.dumps(params, sort_keys=True), stop_reason=str(ds.attrs.get("stop_reason", "")))
    # one construction instead of merge + two item assignments (each a full merge): the result
    # is theirs, variable order included (tests/pipeline/test_summaries.py)
    return xr.Dataset(variables, coords={k: s[k].variable for k in s.coords}, attrs=attrs)


def _rep_of(path) -> int:
    stem = Path(path).name.split(".")[0]
    if not stem.startswith("rep"):
        raise ValueError(f"{path}: trajectory files are named rep<k>.nc")
    return int(stem[3:])


def point_summary(run_files, series_dt: float = 0.6) -> "xarray.Dataset":
    """Summaries of all replicates of one point (trajectory files ``rep<k>.nc``), stacked along
    ``replicate``; series of runs with different t_max aligned on the longest time axis."""
    import xarray as xr

    parts, reps = [], []
    for f in sorted(run_files, key=_rep_of):
        t0 = time.perf_counter()
        s = summarize_run(f, series_dt)
        parts.append(s)
        reps.append(_rep_of(f))
        log.info("summarized %s in %.1f s (%s)", f, time.perf_counter() - t0, s.attrs["summary_source"])
    ds = _stack_replicates(parts, reps)
    if ds is None:  # replicates that differ in variables or time axes: xarray aligns them
        ds = xr.concat([p.expand_dims(replicate=[k]) for p, k in zip(parts, reps)], dim="replicate",
                       join="outer", combine_attrs="drop_conflicts")
    ds.attrs["summary_source"] = ";".join(sorted({p.attrs["summary_source"] for p in parts}))
    return netcdf_safe(ds)


def _same_attr(a, b) -> bool:
    """Attribute equality as xarray's ``drop_conflicts`` tests it (``xarray.core.utils.
    equivalent``): arrays element by element with NaN equal to NaN, lists item by item,
    anything else by ``==`` or both null."""
    import numpy as np
    import pandas as pd

    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        try:
            np.broadcast_shapes(a.shape, b.shape)
        except ValueError:
            return False
        return bool(np.all((a == b) | (pd.isnull(a) & pd.isnull(b))))
    if isinstance(a, list) or isinstance(b, list):
        return (isinstance(a, list) and isinstance(b, list) and len(a) == len(b)
                and all(_same_attr(x, y) for x, y in zip(a, b)))
    eq = a == b
    return bool(eq) or bool(pd.isnull(a) and pd.isnull(b))


def _drop_conflicts(attr_dicts) -> dict:
    """xarray's ``combine_attrs="drop_conflicts"``: every key, first value, except the keys
    whose values differ between the dicts that have them."""
    out, bad = {}, set()
    for d in attr_dicts:
        for k, v in d.items():
            if k in bad:
                continue
            if k not in out:
                out[k] = v
            elif not _same_attr(out[k], v):
                bad.add(k)
                del out[k]
    return out


def _stack_replicates(parts, reps):
    """``xr.concat`` of the replicates' summaries along a new ``replicate`` dimension (values
    ``reps``), outer join and ``combine_attrs="drop_conflicts"``, for the usual case where
    the replicates share their variables (names, dims, shapes, dtypes, in the same order) and
    their coordinates: then no alignment is needed and the variables are stacked directly,
    a small part of xr.concat's per-variable cost. None otherwise. Tested identical to
    xr.concat (tests/pipeline/test_summaries.py)."""
    import numpy as np
    import xarray as xr

    first = parts[0]
    names = list(first.data_vars)
    coord_names = list(first.coords)
    if "replicate" in first.dims or "replicate" in coord_names:
        return None
    fv = first.variables
    for p in parts[1:]:
        pv = p.variables
        if list(p.data_vars) != names or list(p.coords) != coord_names:
            return None
        if any(not pv[c].identical(fv[c]) for c in coord_names):
            return None
        for n in names:
            a, b = fv[n], pv[n]
            if a.dims != b.dims or a.shape != b.shape or a.dtype != b.dtype:
                return None
    data = {}
    for n in names:
        vs = [p.variables[n] for p in parts]
        data[n] = xr.Variable(("replicate",) + vs[0].dims, np.stack([v.values for v in vs]),
                              _drop_conflicts(v.attrs for v in vs))
    coords = {"replicate": np.asarray(reps)}
    coords.update({c: fv[c] for c in coord_names})
    return xr.Dataset(data, coords=coords, attrs=_drop_conflicts(p.attrs for p in parts))


def summarize_point(run_files, out, series_dt: float = 0.6, log_path=None):
    """:func:`point_summary` of one point, written to ``out`` (one netCDF Dataset)."""
    with job_log(log_path):
        return write_netcdf(point_summary(run_files, series_dt), out)


def summarize_batch(points, out, series_dt: float = 0.6, log_path=None):
    """:func:`point_summary` of several points, written to ``out`` as one netCDF file with a
    group per point, named by run id (the workflow's ``results/summaries/<batch>.nc``,
    :mod:`woundheal.pipeline.batches`). ``points``: ``{run id: trajectory files}``. One process
    for many points: its start-up (about 1.3 s) was more than a paper-scale point's summary."""
    with job_log(log_path):
        t0 = time.perf_counter()
        out_ds = {}
        for rid, files in points.items():
            files = list(files)
            if not files:
                raise ValueError(f"point {rid}: no trajectory files")
            others = {Path(f).parent.name for f in files} - {rid}
            if others:
                raise ValueError(f"point {rid}: trajectory files of other points ({', '.join(sorted(others))})")
            out_ds[rid] = point_summary(files, series_dt)
        log.info("%d points summarized in %.1f s", len(out_ds), time.perf_counter() - t0)
        return write_summary(out_ds, out)


def _table_frame(table):
    import pandas as pd

    if isinstance(table, pd.DataFrame):
        return table
    if isinstance(table, (str, Path)):
        return pd.read_csv(table, sep="\t")
    return pd.DataFrame(list(table))


def _coerce_dim(values):
    """Grid values as a numpy array of one dtype (numbers float, bools bool, labels str)."""
    import numpy as np

    vals = list(values)
    if all(isinstance(v, (bool, np.bool_)) for v in vals):
        return np.array(vals, dtype=bool)
    try:
        return np.array([float(v) for v in vals])
    except (TypeError, ValueError):
        return np.array([str(v) for v in vals])


def summarize_figure(inputs, table, out=None, series_dt: float = 0.6, reuse=None):
    """One figure's summary: per sweep a Dataset with the swept keys and ``replicate`` as
    dimensions (plus ``t`` for time series), written to ``out`` as netCDF groups (one per
    sweep). ``inputs``: summaries of point batches (:func:`summarize_batch`), of single points
    (:func:`summarize_point`, named by their folder) or trajectory files (``rep<k>.nc``,
    summarised on the fly); ``table``: the figure's rows of
    :func:`expand_grid` (DataFrame, records or TSV path). ``reuse``: ``{sweep: (figure summary
    path, its sweep)}`` for sweeps that are copies of another figure's sweep
    (:func:`woundheal.pipeline.grid.reused_sweeps`): read from there, with this figure's name.
    Returns ``{sweep: Dataset}``."""
    import numpy as np
    import xarray as xr

    df = _table_frame(table)
    reuse = dict(reuse or {})
    cache: dict[str, xr.Dataset] = {}
    runs_by_id: dict[str, dict[int, Path]] = {}
    reused_paths = {str(Path(path)) for path, _ in reuse.values()}
    for f in inputs:
        f = Path(f)
        if str(f) in reused_paths:
            continue
        if f.name.startswith("rep"):
            runs_by_id.setdefault(f.parent.name, {})[_rep_of(f)] = f
            continue
        groups = read_groups(f)
        if groups:  # a batch of point summaries (summarize_batch): a group per point
            cache.update(groups)
        else:  # one point's summary (summarize_point), named by its folder
            with xr.open_dataset(f) as d:
                cache[f.parent.name] = d.load()

    def point(rid, reps):
        if rid not in cache:
            files = runs_by_id.get(rid)
            if not files:
                raise FileNotFoundError(f"no summary or trajectory given for run {rid}")
            parts = [summarize_run(p, series_dt).expand_dims(replicate=[k]) for k, p in sorted(files.items())]
            cache[rid] = xr.concat(parts, dim="replicate", join="outer", combine_attrs="drop_conflicts")
        # replicates missing from a point's summary raise KeyError, as a table/summary mismatch
        return cache[rid].sel(replicate=reps)

    result = {}
    for sname, g in df.groupby("sweep", sort=False):
        if sname in reuse:
            path, ref = reuse[sname]
            with xr.open_dataset(path, group=ref) as d:
                copy = d.load()
            copy.attrs.update(figure=str(g["figure"].iloc[0]), sweep=sname)
            result[sname] = netcdf_safe(copy)
            continue
        spec = g["dims"].iloc[0] if "dims" in g else ""
        dims = [d for d in spec.split(",") if d] if isinstance(spec, str) else []
        # one piece per block of consecutive rows of one point (its replicates, in row order):
        # xarray's cost is per piece, and a point's replicates already share their axes
        pieces = []
        rows = zip(g["run_id"].tolist(), g["replicate"].astype(int).tolist())
        for rid, block in itertools.groupby(rows, key=lambda r: r[0]):
            reps = [rep for _, rep in block]
            s = point(rid, reps)
            s = s.drop_vars([c for c in s.coords if c not in ("t",)], errors="ignore")
            s = s.rename_dims(replicate="row")
            s = s.assign(run_id=xr.Variable(("row",), np.array([str(rid)] * len(reps))))
            pieces.append(s)
        stacked = xr.concat(pieces, dim="row", join="outer", combine_attrs="drop_conflicts")
        coords = {"replicate": ("row", g["replicate"].astype(int).to_numpy())}
        for d in dims:
            coords[d] = ("row", _coerce_dim(g[d].tolist()))
        stacked = stacked.assign_coords(coords)
        if dims:
            stacked = stacked.set_index(row=dims + ["replicate"]).unstack("row")
        else:
            stacked = stacked.swap_dims(row="replicate")
        for d in dims:  # config order, not sorted order
            order = list(dict.fromkeys(_coerce_dim(g[d].tolist()).tolist()))
            stacked = stacked.reindex({d: order})
        stacked = stacked.transpose(*dims, "replicate", ...)
        used = {cache[r].attrs.get("summary_source", "") for r in g["run_id"].unique() if r in cache}
        stacked.attrs = dict(figure=str(g["figure"].iloc[0]), sweep=sname, dims=",".join(dims),
                             summary_source=";".join(sorted(str(u) for u in used)))
        # run_id depends on the grid cell only; keep one per cell
        if "run_id" in stacked:
            rid = stacked["run_id"].astype(str)
            stacked["run_id"] = rid.isel(replicate=0) if "replicate" in rid.dims else rid
        result[sname] = netcdf_safe(stacked)
    if out is not None:
        write_summary(result, out)
    return result
