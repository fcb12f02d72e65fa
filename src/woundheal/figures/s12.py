"""S12-style figure: measured wound closure of real time-lapses beside the simulated closure,
both in units of their own closure time scale tau of A(t) = A(0) exp(-t / tau) (S12 Fig C inset;
claim C86's tau).

(A) A(t)/A(0) against t/tau on a log scale: every tracked dataset (markers, tau from its
tracker fit) and every replicate of the default simulated wound at k_p = 0, 4 and 1000 (Fig 1G's
runs; thin lines, each scaled by its own tau, fitted with :func:`woundheal.tracker.fit.
fit_exponential` exactly as the measured areas are: log-linear least squares over the frames
with A in [0.05, 1] A(0)), the replicate mean as a thick line, and exp(-t/tau) dashed.
(B) tau itself (hours, log axis), +- its standard error (measured) or the SEM over replicates
(simulated); datasets without a frame interval have tau in frames and are listed instead.

:func:`plot` is pure (datasets in, Figure out); :func:`table` gives the numbers drawn;
:func:`render` reads the pipeline's files and writes the PNG, PDF and CSV (rule ``render_s12``).
This figure is not in :data:`woundheal.figures.IMPLEMENTED`: it has no simulated sweep of its
own and no ``figures:`` entry in the config.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Mapping

import numpy as np

from ..tracker.fit import fit_exponential
from ._common import MODE_COLORS, kp_label, mode_of_kp, new_figure, panel_label, unavailable

__all__ = ["plot", "table", "render", "simulated_fits", "measured_fits", "read_measured"]

MEASURED_COLORS = ("tab:blue", "tab:purple", "tab:orange", "tab:brown", "tab:cyan", "tab:olive",
                   "tab:pink", "tab:gray")
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")
#: a mean curve is drawn where at least this fraction of the replicates is defined
MIN_REPLICATE_FRACTION = 0.5


def _finite(x) -> bool:
    return x is not None and isinstance(x, (int, float, np.floating)) and math.isfinite(float(x))


def measured_fits(measured: Mapping) -> list[dict]:
    """Per tracked dataset (``{name: wound.nc Dataset}``; a ``label`` attribute names it in the
    legend): its times, A/A(0) and the tracker's fit (tau, A0 with standard errors, R^2)."""
    out = []
    for name, ds in measured.items():
        t = np.asarray(ds["time"].values, float)
        rel = np.asarray(ds["relative_area"].values, float)
        def get(k):
            return float(ds[k]) if k in ds else float("nan")

        n_fit = get("fit_n_frames")
        out.append(dict(kind="measured", name=str(name), label=str(ds.attrs.get("label", name)),
                        t=t, rel=rel, tau=get("tau"), tau_se=get("tau_se"),
                        tau_units=ds.attrs.get("time_units", "min"), A0=get("A0"), A0_se=get("A0_se"),
                        A0_units=ds.attrs.get("area_units", ""), r2=get("tau_r2"),
                        n_frames=int(len(t)), n_fit=int(n_fit) if math.isfinite(n_fit) else 0))
    return out


def simulated_fits(sweep) -> list[dict]:
    """Per k_p value of a figure-summary sweep with ``ts_area_fraction`` (dims k_p, replicate,
    t; Fig 1G's sweep ``G``): every replicate's A/A0 fitted like a measured series, and the
    mode's tau = mean of the replicates' finite taus (+- SEM)."""
    if sweep is None or "ts_area_fraction" not in sweep:
        return []
    da = sweep["ts_area_fraction"]
    if "k_p" not in da.dims:
        da = da.expand_dims(k_p=[float(sweep.attrs.get("k_p", 4.0))])
    if "replicate" not in da.dims:
        da = da.expand_dims(replicate=[0])
    t = np.asarray(da["t"].values, float)
    out = []
    for kp in da["k_p"].values:
        reps = da.sel(k_p=kp).transpose("replicate", "t").values.astype(float)
        fits = []
        for a in reps:
            ok = np.isfinite(a)
            if ok.sum() < 2:
                continue
            f = fit_exponential(t[ok], a[ok])["loglinear"]
            fits.append((t[ok], a[ok], f))
        taus = np.array([f.tau for _, _, f in fits if _finite(f.tau) and f.tau > 0])
        mode = mode_of_kp(kp)
        n = len(taus)
        out.append(dict(
            kind="simulated", name=f"k_p={float(kp):g}", mode=mode, k_p=float(kp),
            label=f"model, $k_p$ = {float(kp):g} hr$^{{-1}}$ ({mode or kp_label(kp)})",
            replicates=fits, tau=float(taus.mean()) if n else float("nan"),
            tau_se=float(taus.std(ddof=1) / math.sqrt(n)) if n > 1 else float("nan"),
            tau_units="min", A0=1.0, A0_se=float("nan"), A0_units="A/A0",
            r2=float(np.nanmean([f.r2 for _, _, f in fits])) if fits else float("nan"),
            n_frames=int(len(t)), n_fit=n, n_replicates=int(reps.shape[0]),
            t_end=float(np.nanmax([tt[-1] for tt, _, _ in fits])) if fits else float("nan"),
            rel_end=float(np.nanmean([a[-1] for _, a, _ in fits])) if fits else float("nan")))
    return out


def _tau_hours(row) -> float | None:
    u = row["tau_units"]
    if not _finite(row["tau"]) or row["tau"] <= 0:
        return None
    return row["tau"] / 60.0 if u == "min" else None


def table(measured: Mapping, simulated=None):
    """pandas.DataFrame, one row per dataset and per simulated k_p: tau (+- se) in its own time
    unit and in hours where known, A0, frames, frames (replicates) in the fit, R^2 of ln A, and
    how far each series reaches in units of tau (t_end / tau, A_end / A0)."""
    import pandas as pd

    rows = []
    for r in measured_fits(measured):
        rows.append(dict(kind="measured", name=r["name"], label=r["label"], tau=r["tau"],
                         tau_se=r["tau_se"], tau_units=r["tau_units"],
                         tau_h=_tau_hours(r), A0=r["A0"], A0_se=r["A0_se"], A0_units=r["A0_units"],
                         n_frames=r["n_frames"], n_fit=r["n_fit"], r2=r["r2"],
                         t_end_over_tau=(r["t"][-1] - r["t"][0]) / r["tau"] if _finite(r["tau"]) and r["tau"] > 0 else None,
                         rel_end=float(r["rel"][-1])))
    for r in simulated_fits(simulated):
        rows.append(dict(kind="simulated", name=r["name"], label=f"model k_p = {r['k_p']:g} ({r['mode'] or kp_label(r['k_p'])})",
                         tau=r["tau"], tau_se=r["tau_se"], tau_units="min", tau_h=_tau_hours(r),
                         A0=1.0, A0_se=None, A0_units="(A/A0)", n_frames=r["n_frames"],
                         n_fit=r["n_fit"], r2=r["r2"],
                         t_end_over_tau=r["t_end"] / r["tau"] if _finite(r["tau"]) and r["tau"] > 0 else None,
                         rel_end=r["rel_end"]))
    cols = ["kind", "name", "label", "tau", "tau_se", "tau_units", "tau_h", "A0", "A0_se", "A0_units",
            "n_frames", "n_fit", "r2", "t_end_over_tau", "rel_end"]
    return pd.DataFrame(rows, columns=cols)


def _mean_curve(fits, xmax: float, n: int = 200):
    """Replicate mean of A/A0 on a common grid of t/tau (each replicate by its own tau), where
    at least MIN_REPLICATE_FRACTION of the replicates reach."""
    usable = [(tt / f.tau, a) for tt, a, f in fits if _finite(f.tau) and f.tau > 0]
    if not usable or not xmax > 0:
        return None, None
    x = np.linspace(0.0, xmax, n)
    ys = np.full((len(usable), n), np.nan)
    for i, (xx, a) in enumerate(usable):
        inside = x <= xx[-1]
        ys[i, inside] = np.interp(x[inside], xx, a)
    fin = np.isfinite(ys)
    cnt = fin.sum(axis=0)
    keep = cnt >= max(1, math.ceil(MIN_REPLICATE_FRACTION * len(usable)))
    if not keep.any():
        return None, None
    m = np.where(fin, ys, 0.0).sum(axis=0) / np.maximum(cnt, 1)
    return x[keep], m[keep]


def plot(measured: Mapping, simulated=None, title: str | None = None):
    """The figure: ``measured`` = ``{name: Dataset}`` (the tracker's wound.nc; attribute
    ``label`` for the legend), ``simulated`` = the sweep with ``ts_area_fraction`` over k_p
    (Fig 1G's ``G``) or None."""
    import matplotlib.pyplot as plt  # noqa: F401  (backend set by _common)

    fig, axes = new_figure(1, 2, w=4.9, h=3.9)
    ax, axt = axes[0]
    panel_label(ax, "A")
    panel_label(axt, "B")
    meas = measured_fits(measured)
    sims = simulated_fits(simulated)
    xmax = 0.0
    drew = False
    for r in sims:
        c = MODE_COLORS.get(r["mode"], "0.4")
        ok = [(tt, a, f) for tt, a, f in r["replicates"] if _finite(f.tau) and f.tau > 0]
        for tt, a, f in ok:
            pos = a > 0
            ax.plot(tt[pos] / f.tau, a[pos], color=c, lw=0.6, alpha=0.35)
            xmax = max(xmax, float(tt[-1] / f.tau))
        x, m = _mean_curve(ok, max((tt[-1] / f.tau for tt, _, f in ok), default=0.0))
        lab = r["label"] + (f", $\\tau$ = {r['tau']:.3g} min" if _finite(r["tau"]) else ", $\\tau$ undefined")
        if m is not None and len(x):
            ax.plot(x, m, color=c, lw=2.0, label=lab)
            drew = True
        elif not ok:
            ax.plot([], [], color=c, lw=2.0, label=lab + " (area not falling)")
    for i, r in enumerate(meas):
        c, mk = MEASURED_COLORS[i % len(MEASURED_COLORS)], MARKERS[i % len(MARKERS)]
        unit = "min" if r["tau_units"] == "min" else "frames"
        if _finite(r["tau"]) and r["tau"] > 0:
            x = (r["t"] - r["t"][0]) / r["tau"]
            scale, u = (60.0, "h") if unit == "min" else (1.0, "frames")
            tau_txt = f"{r['tau'] / scale:.3g}"
            if _finite(r["tau_se"]):
                tau_txt += f" $\\pm$ {r['tau_se'] / scale:.2g}"
            tau_txt += f" {u}"
            pos = r["rel"] > 0
            ax.plot(x[pos], r["rel"][pos], color=c, marker=mk, ms=5, lw=1.0, mec="k", mew=0.4,
                    label=f"{r['label']} ({r['n_frames']} frames), $\\tau$ = {tau_txt}")
            xmax = max(xmax, float(x[-1]))
            drew = True
        else:
            ax.plot([], [], color=c, marker=mk, ls="none", label=f"{r['label']}: no fit ({r['n_fit']} frames in window)")
    if drew or meas or sims:
        xx = np.linspace(0.0, max(xmax, 1e-3) * 1.05, 100)
        ax.plot(xx, np.exp(-xx), color="k", ls="--", lw=1.0, label=r"$e^{-t/\tau}$")
        ax.set_yscale("log")
        lo = min([0.8] + [float(np.nanmin(r["rel"][r["rel"] > 0])) for r in meas if (r["rel"] > 0).any()]
                 + [float(np.nanmin(a[a > 0])) for s in sims for _, a, _ in s["replicates"] if (a > 0).any()])
        ax.set_ylim(max(lo * 0.8, 5e-3), 1.08)
        from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter

        ticks = [v for v in (0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)
                 if ax.get_ylim()[0] <= v <= 1.0]
        ax.yaxis.set_major_locator(FixedLocator(ticks))
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.set_xlim(0.0, max(xmax, 1e-3) * 1.05)
        ax.set_xlabel(r"time in units of the closure time scale, $t/\tau$")
        ax.set_ylabel(r"wound area $A(t)/A(0)$")
        ax.legend(fontsize=6, loc="lower left")
        if not meas:
            ax.text(0.98, 0.98, "no tracked datasets", transform=ax.transAxes, ha="right",
                    va="top", fontsize=8, color="0.4")
    else:
        unavailable(ax, "A(t)/A(0)", "no tracked datasets and no simulated sweep")
    # (B) tau in hours
    rows, notes = [], []
    for i, r in enumerate(meas):
        h = _tau_hours(r)
        c, mk = MEASURED_COLORS[i % len(MEASURED_COLORS)], MARKERS[i % len(MARKERS)]
        if h is not None:
            rows.append((r["label"], h, r["tau_se"] / 60 if _finite(r["tau_se"]) else 0.0, c, mk))
        elif _finite(r["tau"]):
            notes.append(f"{r['label']}: $\\tau$ = {r['tau']:.3g} {r['tau_units']}s"
                         + (f" $\\pm$ {r['tau_se']:.2g}" if _finite(r["tau_se"]) else "")
                         + " (no interval given)")
        else:
            notes.append(f"{r['label']}: no fit")
    for r in sims:
        h = _tau_hours(r)
        if h is not None:
            rows.append((f"model $k_p$ = {r['k_p']:g} ({r['mode'] or kp_label(r['k_p'])}), n = {r['n_fit']}", h,
                         r["tau_se"] / 60 if _finite(r["tau_se"]) else 0.0,
                         MODE_COLORS.get(r["mode"], "0.4"), "o"))
    if rows:
        for j, (lab, h, se, c, mk) in enumerate(rows):
            axt.errorbar([h], [j], xerr=[[min(se, 0.9 * h)], [se]], color=c, marker=mk, ms=6,
                         mec="k", mew=0.4, capsize=3, ls="none")
        axt.set_yticks(range(len(rows)), [r[0] for r in rows], fontsize=7)
        axt.set_ylim(-0.7, len(rows) - 0.3)
        axt.invert_yaxis()
        axt.set_xscale("log")
        axt.set_xlabel(r"closure time scale $\tau$ (h)")
        axt.grid(axis="x", which="both", color="0.9", lw=0.5)
        if notes:
            axt.text(0.02, 0.02, "\n".join(notes), transform=axt.transAxes, fontsize=6, va="bottom",
                     color="0.25")
    else:
        unavailable(axt, r"$\tau$", "; ".join(notes) or "no fits")
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def read_measured(track_dirs: Mapping, labels: Mapping | None = None) -> dict:
    """``{name: Dataset}`` from the tracker's output folders (their ``wound.nc``), labelled."""
    import xarray as xr

    out = {}
    for name, d in track_dirs.items():
        with xr.open_dataset(Path(d) / "wound.nc") as ds:
            ds = ds.load()
        ds.attrs["label"] = str((labels or {}).get(name, name))
        out[name] = ds
    return out


def render(track_dirs: Mapping, summary=None, out_png=None, out_pdf=None, out_csv=None,
           labels: Mapping | None = None, sweep: str = "G", dpi: int = 150):
    """Rule ``render_s12``: read the tracker folders (``{name: results/tracker/<name>}``) and
    the simulated figure summary (``results/fig1/summary.nc``, sweep ``G``; None to leave the
    model out), write the figure (PNG/PDF) and :func:`table` (CSV), atomically. Returns the table."""
    import matplotlib.pyplot as plt

    from ..io.atomic import atomic_write
    from ..io.netcdf import read_summary

    measured = read_measured(track_dirs, labels)
    sim = None
    if summary is not None and Path(summary).exists():
        sim = read_summary(summary).get(sweep)
    fig = plot(measured, sim)
    try:
        for out in (out_png, out_pdf):
            if out:
                atomic_write(out, lambda tmp: fig.savefig(tmp, dpi=dpi))
    finally:
        plt.close(fig)
    tab = table(measured, sim)
    if out_csv:
        atomic_write(out_csv, lambda tmp: tab.to_csv(tmp, index=False))
    return tab
