"""Speed against accuracy: resolution knobs measured against a converged reference (issue 7).

A *study* (``config/accuracy.yaml``) varies one knob at a time (time step, substrate node
density, edge refinement length, cell count, frame interval, substrate model) around a scenario,
with the same seeds at every value, so every error is a paired difference. For each run it
keeps the closure time t_c (min), the time-mean substrate strain energy <SE> (pJ, over the
recorded frames up to closure or the end of the run), the wound-area curve A(t)/A(0) resampled
every 0.6 min, and the simulation's wall time (s, the cached initial tissue excluded).

Errors against the knob's reference value (its finest setting), per seed then averaged:

- ``err_tc``: |t_c - t_c,ref| / t_c,ref (NaN when either run is censored or failed);
- ``err_se``: |<SE> - <SE>_ref| / <SE>_ref;
- ``err_area``: max over t of |a(t) - a_ref(t)| on the common time range (a = A/A(0)).

The observed order of convergence of a numeric knob is the least-squares slope of
log(error) against log(h) over the non-reference values with a finite, non-zero error, where h
is the resolution length: dt itself, the lattice spacing a ~ rho^(-1/2), and L_max.

Pure functions (study loading, errors, order, table, figure) plus one driver that simulates a
knob value's seeds (:func:`run_knob_value`); the Snakemake rules in ``workflow/rules/accuracy.smk``
call these, one function each.
"""
from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ..io.atomic import atomic_write

SERIES_DT = 0.6  # min, resampling step of A(t)

#: knob -> (direction of "finer", resolution length h(value) for the order of convergence)
KNOB_KIND = {
    "dt": ("min", lambda v: v),
    "rho": ("max", lambda v: v ** -0.5),
    "L_max": ("min", lambda v: v),
    "N": ("max", None),
    "frame_interval": ("min", None),
    "substrate": (None, None),
    # scene switches: recording never changes the dynamics (tested), so their cost is the point
    "output_geometry": (None, None),
    "output_substrate": (None, None),
}


class StudyError(ValueError):
    """A study configuration that cannot be run; the message names the key."""


def _fmt(v) -> str:
    """Value -> the file-name token used by the workflow (e.g. 0.45 -> '0.45', 150 -> '150')."""
    if isinstance(v, float) and v.is_integer():
        return str(int(v)) if not isinstance(v, bool) else str(v)
    return str(v)


def load_study(path, scale: str = "paper") -> dict:
    """Read and validate a study; ``scale`` (paper, quick, tiny, ci) selects its reduced values.

    Returns ``{"scenario": {...}, "knobs": {knob: {"values", "reference", "paper", "default",
    "params": {token: Params-override dict}, "seeds", "held"}}}``. Every parameter set is built
    through :class:`woundheal.Params`, so a wrong key or value fails here naming it."""
    import yaml

    from ..model.params import Params

    raw = yaml.safe_load(Path(path).read_text())
    if not isinstance(raw, dict) or "knobs" not in raw:
        raise StudyError(f"{path}: a study needs a 'knobs' mapping")
    for k in raw:
        if k not in ("scenario", "seeds", "knobs", "scales"):
            raise StudyError(f"{path}: unknown key '{k}' (allowed: scenario, seeds, knobs, scales)")
    scales = raw.get("scales") or {}
    # paper: the full study; a scale without its own reduction (ci) uses the quick one
    red = {} if scale == "paper" else scales.get(scale, scales.get("quick", {}))
    scenario = dict(raw.get("scenario") or {})
    seeds = [int(s) for s in red.get("seeds", raw.get("seeds", [1]))]
    knobs = {}
    for name, spec in raw["knobs"].items():
        if name not in KNOB_KIND:
            raise StudyError(f"{path}: knobs/{name}: unknown knob (allowed: {', '.join(KNOB_KIND)})")
        if name not in Params.__dataclass_fields__:
            raise StudyError(f"{path}: knobs/{name}: not a woundheal.Params field")
        unknown = set(spec) - {"values", "reference", "paper", "default", "linked", "held", "seeds"}
        if unknown:
            raise StudyError(f"{path}: knobs/{name}: unknown key(s) {sorted(unknown)}")
        full = list(spec["values"])
        values = list((red.get("values") or {}).get(name, full))
        ref = spec["reference"]
        if ref not in full:
            raise StudyError(f"{path}: knobs/{name}/reference {ref!r} is not one of its values {full}")
        if ref not in values:  # a reduced study: its finest value is its reference
            finer = KNOB_KIND[name][0]
            ref = (min if finer == "min" else max)(values) if finer else values[0]
        held = {**scenario, **(red.get("held") or {}), **(spec.get("held") or {})}
        params = {}
        for v in values:
            p = dict(held)
            p[name] = v
            for lk, factor in (spec.get("linked") or {}).items():
                p[lk] = float(v) * float(factor)
            try:
                Params.from_dict(p)
            except (ValueError, TypeError) as e:
                raise StudyError(f"{path}: knobs/{name} = {v!r}: {e}") from None
            params[_fmt(v)] = p
        knob_seeds = [int(s) for s in spec.get("seeds", seeds)]
        if red.get("seeds"):
            knob_seeds = knob_seeds[:len(seeds)]
        knobs[name] = dict(values=values, tokens=[_fmt(v) for v in values], reference=ref,
                           paper=spec.get("paper"), default=spec.get("default", ref),
                           params=params, seeds=knob_seeds)
    return dict(scenario=scenario, knobs=knobs, scale=scale)


def targets(study: Mapping, root: str = "results/accuracy") -> list[str]:
    """Every per-value output file of a study."""
    return [f"{root}/{k}/{t}.nc" for k, kn in study["knobs"].items() for t in kn["tokens"]]


# ----------------------------------------------------------------------------------- running
def _run_record(ds) -> dict:
    """The scalars and A(t) of one trajectory (``xarray.Dataset``) that the errors need."""
    t = ds["time"].values
    a = ds["wound_area"].values / ds["wound_area"].values[0]
    grid = np.arange(0.0, float(t[-1]) + 1e-9, SERIES_DT)
    se = ds["substrate_strain_energy"].values
    ok = np.isfinite(se)
    return dict(tc=float(ds["closure_time"].values), mean_se=float(np.mean(se[ok])) if ok.any() else math.nan,
                wall=float(ds.attrs["wall_time_s"]) - float(ds.attrs.get("tissue_time_s", 0.0)),
                steps=int(ds.attrs["n_steps"]), t_end=float(t[-1]),
                area=np.interp(grid, t, a), error="")


def run_knob_value(params: Mapping, seeds, out, tissue_cache=None, progress=None) -> Path:
    """Simulate ``params`` (Params overrides) for every seed and write the records to ``out``
    (netCDF, dims ``seed`` and ``t``; atomic). A run the model stops (SimulationError: an
    unstable step, an inverted cell) is kept as a failure with its message."""
    import xarray as xr

    from ..model.params import Params
    from ..model import model_errors
    from ..model.simulation import simulate

    p = Params.from_dict(dict(params))
    # load every compiled kernel this configuration uses before timing anything: the first run
    # of a process would otherwise carry the numba cache load (about 1-2 s)
    import dataclasses

    try:
        simulate(dataclasses.replace(p, N=20, R=4.0, t_max=min(p.t_max, 0.3), relax_time=0.0), seed=0)
    except model_errors():
        pass
    recs = []
    for s in seeds:
        t0 = time.perf_counter()
        try:
            ds = simulate(p, seed=int(s), tissue_cache=tissue_cache)
            r = _run_record(ds)
        except model_errors() as e:  # model failures, recorded
            r = dict(tc=math.nan, mean_se=math.nan, wall=time.perf_counter() - t0, steps=-1,
                     t_end=math.nan, area=np.zeros(0), error=str(e).splitlines()[0][:400])
        recs.append(r)
        if progress:
            progress(s, r)
    n_t = max(len(r["area"]) for r in recs)
    area = np.full((len(recs), n_t), np.nan)
    for i, r in enumerate(recs):
        area[i, :len(r["area"])] = r["area"]
    out_ds = xr.Dataset(
        {
            "closure_time": ("seed", [r["tc"] for r in recs], {"units": "min"}),
            "mean_strain_energy": ("seed", [r["mean_se"] for r in recs], {"units": "pJ"}),
            "wall_time": ("seed", [r["wall"] for r in recs], {"units": "s", "long_name": "simulation wall time, tissue build excluded"}),
            "n_steps": ("seed", [r["steps"] for r in recs], {"units": "1"}),
            "area_fraction": (("seed", "t"), area, {"units": "1", "long_name": "A(t)/A(0)"}),
            "error": ("seed", np.array([r["error"] for r in recs], dtype=object)),
        },
        coords={"seed": list(map(int, seeds)), "t": ("t", np.arange(n_t) * SERIES_DT, {"units": "min"})},
        attrs={"params": json.dumps(dict(params), sort_keys=True)},
    )
    return atomic_write(out, out_ds.to_netcdf)


# ---------------------------------------------------------------------------------- analysis
def paired_errors(run, ref) -> dict:
    """Errors of one knob value's records against the reference's, per seed then averaged.
    ``run`` and ``ref`` are the Datasets written by :func:`run_knob_value`."""
    seeds = [s for s in run["seed"].values if s in set(ref["seed"].values)]
    e_tc, e_se, e_a = [], [], []
    for s in seeds:
        a, b = run.sel(seed=s), ref.sel(seed=s)
        tc, tr = float(a.closure_time), float(b.closure_time)
        e_tc.append(abs(tc - tr) / tr if np.isfinite(tc) and np.isfinite(tr) and tr > 0 else math.nan)
        se, sr = float(a.mean_strain_energy), float(b.mean_strain_energy)
        e_se.append(abs(se - sr) / abs(sr) if np.isfinite(se) and np.isfinite(sr) and sr != 0 else math.nan)
        x, y = a.area_fraction.values, b.area_fraction.values
        n = min(x.size, y.size)  # files of different run lengths: the common time range
        x, y = x[:n], y[:n]
        m = np.isfinite(x) & np.isfinite(y)
        e_a.append(float(np.max(np.abs(x[m] - y[m]))) if m.any() else math.nan)

    def mean(v):
        v = np.asarray(v, float)
        return float(np.nanmean(v)) if np.isfinite(v).any() else math.nan

    return dict(err_tc=mean(e_tc), err_se=mean(e_se), err_area=mean(e_a), n_paired=len(seeds))


def observed_order(h, err) -> float:
    """Least-squares slope of log(err) against log(h) over points with finite, positive err."""
    h, err = np.asarray(h, float), np.asarray(err, float)
    m = np.isfinite(err) & (err > 0) & np.isfinite(h) & (h > 0)
    if m.sum() < 2:
        return math.nan
    return float(np.polyfit(np.log(h[m]), np.log(err[m]), 1)[0])


def accuracy_table(study: Mapping, files: Mapping[tuple[str, str], Any]):
    """One row per (knob, value): wall time, steps, errors, failures; ``files[(knob, token)]``
    is the path of :func:`run_knob_value`'s output. Returns (table, orders): a pandas DataFrame
    and ``{knob: {metric: order}}`` for the knobs with a resolution length."""
    import pandas as pd
    import xarray as xr

    rows, orders = [], {}
    for knob, kn in study["knobs"].items():
        ref_tok = _fmt(kn["reference"])
        data = {tok: xr.load_dataset(files[(knob, tok)]) for tok in kn["tokens"]}
        ref = data[ref_tok]
        for v, tok in zip(kn["values"], kn["tokens"]):
            d = data[tok]
            errs = [str(e) for e in d["error"].values if str(e)]
            r = dict(knob=knob, value=tok, reference=tok == ref_tok,
                     paper=kn["paper"] is not None and _fmt(kn["paper"]) == tok,
                     default=_fmt(kn["default"]) == tok,
                     n=int(d.sizes["seed"]), n_failed=len(errs),
                     wall_s=float(np.nanmean(d.wall_time.values)),
                     steps=float(np.nanmean(np.where(d.n_steps.values >= 0, d.n_steps.values, np.nan))),
                     tc_mean=float(np.nanmean(d.closure_time.values)) if np.isfinite(d.closure_time.values).any() else math.nan,
                     failure=errs[0] if errs else "")
            r.update(paired_errors(d, ref) if tok != ref_tok else dict(err_tc=0.0, err_se=0.0, err_area=0.0, n_paired=r["n"]))
            rows.append(r)
        hfun = KNOB_KIND[knob][1]
        if hfun is not None:
            sub = [r for r in rows if r["knob"] == knob and not r["reference"]]
            h = [hfun(float(r["value"])) for r in sub]
            orders[knob] = {m: observed_order(h, [r[m] for r in sub]) for m in ("err_tc", "err_se", "err_area")}
    return pd.DataFrame(rows), orders


def plot_accuracy(table, orders=None):
    """Error against wall time per knob (a Pareto view): one panel per knob, the three error
    measures as markers, each point labelled with its value; paper (P) and default (D) marked."""
    from ..figures import new_figure

    knobs = list(dict.fromkeys(table["knob"]))
    ncol = 3
    nrow = int(math.ceil(len(knobs) / ncol))
    fig, axes = new_figure(nrow, ncol, w=3.3, h=2.7)
    styles = {"err_tc": ("o", "closure time"), "err_se": ("s", "<SE>"), "err_area": ("^", "max |ΔA/A0|")}
    for ax in axes.flat[len(knobs):]:
        ax.set_visible(False)
    from matplotlib.ticker import NullFormatter

    for ax, knob in zip(axes.flat, knobs):
        sub = table[table.knob == knob]
        ref = sub[sub.reference]
        sub = sub[~sub.reference]  # the reference has zero error by definition: named in the title
        floor = 1e-4
        for m, (mk, lab) in styles.items():
            y = np.clip(sub[m].to_numpy(float), floor, None)
            ax.plot(sub.wall_s, y, mk, ms=5, alpha=0.8, label=lab)
        for _, r in sub.iterrows():
            tag = r.value + (" P" if r.paper else "") + (" D" if r.default and not r.paper else "")
            tag += " failed" if r.n_failed else ""
            y = r.err_tc if np.isfinite(r.err_tc) else (r.err_se if np.isfinite(r.err_se) else floor)
            ax.annotate(tag, (r.wall_s, max(y, floor)), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())
        title = f"{knob} (ref {ref.value.iloc[0] if len(ref) else '?'})"
        if orders and knob in orders and np.isfinite(orders[knob].get("err_tc", math.nan)):
            title += f", order {orders[knob]['err_tc']:.1f} in t_c"
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("wall time per run (s)")
        ax.set_ylabel(f"error vs reference (floor {floor:g})")
    axes.flat[0].legend(fontsize=6)
    fig.suptitle("Speed against accuracy: error of each setting against the finest (P paper, D default)", fontsize=9)
    return fig


def write_accuracy(study: Mapping, files: Mapping, out_png, out_csv, out_pdf=None) -> None:
    """Table (CSV, with the orders as comment lines) and figure, written atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    table, orders = accuracy_table(study, files)
    header = "".join(f"# observed order {k}: " + ", ".join(f"{m} {v:.2f}" for m, v in o.items()) + "\n"
                     for k, o in orders.items())
    atomic_write(out_csv, lambda tmp: tmp.write_text(header + table.to_csv(index=False)))
    fig = plot_accuracy(table, orders)
    for out in (out_png, out_pdf):
        if out:
            atomic_write(out, lambda tmp: fig.savefig(tmp, dpi=150))
    plt.close(fig)
