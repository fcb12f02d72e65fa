"""Shared drawing helpers: heat maps with a starred optimum per row, lines with error bars,
time-series bands, labels in the paper's units and the mode colours of the paper's captions
(crawling red, purse-string green, mixed black).

Every figure explains itself on the canvas (issue 18, item 5): :func:`no_data` turns a panel with
too little data into one centred sentence saying why (e.g. "all 4 runs censored at t_max = 3
min"); :func:`mark_handles` gives the legend entries of the marks drawn over data (stars, the
censored "c", the failed "f", cells without a value); :func:`num` writes an undefined statistic
as words instead of "nan"; :func:`arrow_key` draws the scale arrow of a quiver."""
from __future__ import annotations

import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

MODE_COLORS = {"C": "tab:red", "PS": "tab:green", "M": "black", "CS": "tab:blue"}
MODE_NAMES = {"C": "crawling (C)", "PS": "purse-string (PS)", "M": "mixed (M)", "CS": "curvature sensing (CS)"}

LABELS = {
    "k_p": r"$k_p$ (hr$^{-1}$)",
    "E_s": r"$E_s$ (kPa)",
    "R": r"wound radius $R$ ($\mu$m)",
    "AR": "aspect ratio",
    "p0": r"target shape index $p_0$",
    "v0": r"$v_0$ ($\mu$m hr$^{-1}$)",
    "N": "cell count N",
    "rho": r"node density ($\mu$m$^{-2}$)",
    "k_off": r"$k_{off}$ (hr$^{-1}$)",
    "gamma_ps": r"$\gamma_{ps}$ (nN)",
    "f_p": r"$f_p$ ($\mu$N)",
    "kappa_star": r"$\kappa^*$ ($\mu$m$^{-1}$)",
    "flower_eps": r"concavity $\epsilon$",
    "t": "time (min)",
    "closure_time_capped": "closure time (min)",
    "mean_strain_energy": r"$\langle SE \rangle$ (fJ)",
    "guidance": "guidance G",
    "t1_rate": r"T1 rate (hr$^{-1}$)",
    "mean_traction_magnitude": r"mean $|T|$ (Pa)",
    "mu_eff": r"$\mu_{eff}$ (nN hr $\mu$m$^{-1}$)",
}

#: short names of the swept parameters and observables, for sentences and legend entries
NAMES = {
    "k_p": "$k_p$", "E_s": "$E_s$", "R": "radius", "AR": "aspect ratio", "p0": "$p_0$",
    "v0": "$v_0$", "N": "cell count", "rho": "node density", "k_off": "$k_{off}$",
    "gamma_ps": r"$\gamma_{ps}$", "f_p": "$f_p$", "kappa_star": r"$\kappa^*$",
    "flower_eps": r"$\epsilon$", "mode": "mode", "adhesion": "adhesion", "t1": "T1",
    "closure_time_capped": "closure time", "mean_strain_energy": r"$\langle SE \rangle$",
    "guidance": "guidance", "t1_rate": "T1 rate", "mean_traction_magnitude": "mean |T|",
    "mu_eff": r"$\mu_{eff}$",
}

#: closure time with censored runs counted as t_max (spec A32: never silently dropped)
TC = "closure_time_capped"


# ------------------------------------------------------------------ words instead of NaN
def num(x, fmt="{:.2f}", missing="undefined") -> str:
    """``fmt.format(x)``, or ``missing`` (words) when ``x`` is None, NaN or infinite."""
    try:
        xf = float(x)
    except (TypeError, ValueError):
        return missing
    return fmt.format(xf) if np.isfinite(xf) else missing


def g(x) -> str:
    """A number for a sentence: 3 significant digits, no float noise (3.000000000000002 -> 3)."""
    return num(x, "{:.3g}", "an unknown value")


def time_text(t) -> str:
    """A frame time (min) for a title: whole minutes from 10 min on, one decimal below."""
    t = float(t)
    return f"{t:.0f}" if t >= 10 or abs(t - round(t)) < 0.05 else f"{t:.1f}"


def _sentence(why: str) -> str:
    why = str(why or "").strip()
    return why + "." if why and why[-1] not in ".!?)" else why


def _runs(n: int) -> str:
    return "the only run" if n == 1 else f"all {n} runs"


# ------------------------------------------------------------------ panels without data
def no_data(ax, what, why=""):
    """A panel with too little data to draw: whatever data was drawn is removed, the axes are
    hidden and one centred sentence says what is missing and why ("<what> not available:
    <why>."). The panel label (a text) stays."""
    for a in list(ax.lines) + list(ax.collections) + list(ax.images) + list(ax.patches):
        a.remove()
    if ax.get_legend() is not None:
        ax.get_legend().remove()
    ax.set_title("")
    ax.set_axis_off()
    why = _sentence(why)
    s = f"{what} not available: {why}" if why else f"{what} not available."
    ax.text(0.5, 0.5, textwrap.fill(s, 46 if len(s) < 200 else 52), ha="center", va="center",
            transform=ax.transAxes, fontsize=8.5 if len(s) < 200 else 7.5, color="0.3",
            linespacing=1.4)


#: the former name of :func:`no_data`
unavailable = no_data


def not_drawn(ax, letter, what):
    """A panel of the paper that is a schematic (not a result): its letter and a sentence."""
    panel_label(ax, letter)
    ax.set_axis_off()
    ax.text(0.5, 0.5, textwrap.fill(f"{letter}: {what} (a schematic in the paper; not drawn "
                                    "from simulations).", 34),
            ha="center", va="center", transform=ax.transAxes, fontsize=8, color="0.45",
            style="italic", linespacing=1.4)


def censoring(ds, var=TC):
    """(runs with a value of ``var``, of which censored, t_max in min) over all of ``ds``; t_max
    is the largest ``t_end`` (or capped closure time) of the censored runs."""
    if ds is None or var not in ds:
        return 0, 0, np.nan
    v = ds[var]
    ok = np.isfinite(np.asarray(v.values, float))
    n = int(ok.sum())
    if "censored" not in ds or n == 0:
        return n, 0, np.nan
    cen = (ds["censored"].fillna(0) > 0).broadcast_like(v).transpose(*v.dims).values & ok
    src = ds["t_end"] if "t_end" in ds else ds[TC] if TC in ds else v
    te = np.asarray(src.broadcast_like(v).transpose(*v.dims).values, float)[cen]
    te = te[np.isfinite(te)]
    return n, int(cen.sum()), float(te.max()) if te.size else np.nan


def all_censored(ds, var=TC) -> str | None:
    """The sentence "all n runs censored at t_max = X min ..." when every run behind ``var`` was
    censored (no closure time to compare), else None."""
    n, nc, tmax = censoring(ds, var)
    if n and nc == n:
        return (f"{_runs(n)} censored at t_max = {g(tmax)} min (no wound closed), so there is no "
                "closure time to compare")
    return None


def has(ds, var) -> bool:
    return ds is not None and var in ds and bool(np.isfinite(ds[var].values).any())


def missing_reason(ds, var):
    """Why ``var`` has no value in the summary sweep ``ds`` (a phrase for :func:`no_data`)."""
    if ds is None:
        return "the sweep is not in the summary"
    if var not in ds:
        return f"'{var}' not in the summary ({ds.attrs.get('summary_source', '')})"
    return str(ds[var].attrs.get("missing", "")) or "it is undefined in every run of the sweep"


def empty_reason(ds, var):
    """:func:`all_censored` for closure times, else :func:`missing_reason`."""
    return (all_censored(ds, var) if var == TC else None) or missing_reason(ds, var)


# ------------------------------------------------------------------ legend entries of marks
def mark_handles(marks, tmax=np.nan, star_label=None, nan_label=None):
    """Legend handles of the marks drawn over data, in a fixed order: ``"star"`` (gold star,
    ``star_label``), ``"tie"`` (no star: the optimum is tied), ``"c"`` (red c: a censored run,
    t_c counted as t_max), ``"f"`` (magenta f: a failed run, left out of the mean), ``"nan"``
    (hatched cell: no value, ``nan_label``)."""
    h = []
    if "star" in marks:
        h.append(Line2D([], [], marker="*", ms=9, mec="k", mfc="gold", ls="none",
                        label=star_label or "optimum of the row"))
    if "tie" in marks:
        h.append(Line2D([], [], ls="none", label="no star: tie in the row"))
    if "c" in marks:
        h.append(Line2D([], [], marker="$c$", ms=6, color="r", ls="none",
                        label=f"c: censored run(s), $t_c$ counted as $t_{{max}}$ = {g(tmax)} min"))
    if "f" in marks:
        h.append(Line2D([], [], marker="$f$", ms=6, color="m", ls="none",
                        label="f: failed run(s), left out of the mean"))
    if "nan" in marks:
        h.append(Patch(facecolor="0.93", edgecolor="0.6", hatch="///",
                       label=nan_label or "no value"))
    return h


def legend_above(ax, handles, ncol=2, fontsize=6):
    """A frameless legend just above the axes (clear of heat-map cells)."""
    if handles:
        ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=ncol,
                  fontsize=fontsize, frameon=False, handletextpad=0.3, columnspacing=1.0,
                  borderaxespad=0.2)


def note_handle(label):
    """A legend entry without a symbol (a note: e.g. a mode with no data)."""
    return Patch(facecolor="none", edgecolor="none", label=label)


def nice(x) -> float:
    """1, 2 or 5 x 10^k nearest below ``x`` (> 0): a round reference length for a scale arrow."""
    x = float(x)
    if not np.isfinite(x) or x <= 0:
        return 0.0
    e = 10 ** np.floor(np.log10(x))
    return float(max(m for m in (1, 2, 5, 10) if m * e <= x * 1.0000001) * e)


def arrow_key(ax, q, ref, unit, X=0.80, Y=0.95):
    """Scale arrow of the quiver ``q``: an arrow of length ``ref`` labelled "<ref> <unit>" in the
    upper-right corner of ``ax`` (axes coordinates ``X``, ``Y``)."""
    if q is None or not ref or not np.isfinite(ref):
        return None
    qk = ax.quiverkey(q, X, Y, ref, f"{ref:g} {unit}", labelpos="W", coordinates="axes",
                      fontproperties={"size": 7}, zorder=5,
                      color=q.get_facecolor()[0] if len(q.get_facecolor()) else "k")
    qk.text.set_bbox(dict(facecolor="white", alpha=0.85, edgecolor="none", pad=1.0))
    return qk


def new_figure(nrows, ncols, w=4.0, h=3.4):
    fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols, h * nrows), squeeze=False,
                             layout="constrained")
    return fig, axes


def panel_label(ax, s):
    ax.text(-0.14, 1.04, s, transform=ax.transAxes, fontsize=13, fontweight="bold", va="bottom")


def kp_label(v) -> str:
    v = float(v)
    if v == 0:
        return "C"
    if v >= 1000:
        return "PS"
    return f"{v:g}"


def tick_label(dim, v) -> str:
    if dim == "k_p":
        return kp_label(v)
    if isinstance(v, (float, np.floating)):
        return f"{v:g}"
    return str(v)


def rep_mean(da):
    return da.mean("replicate", skipna=True) if "replicate" in da.dims else da


def rep_err(da, kind="sem"):
    if "replicate" not in da.dims:
        return da * 0
    n = np.isfinite(da).sum("replicate")
    sd = da.std("replicate", ddof=1, skipna=True) if da.sizes["replicate"] > 1 else da.isel(replicate=0) * 0
    return sd / np.sqrt(np.maximum(n, 1)) if kind == "sem" else sd


def _star_label(star, var, row, col):
    if star == "min" and var == TC:
        return f"fastest {NAMES.get(col, col)} at each {NAMES.get(row, row)}"
    return (f"{'smallest' if star == 'min' else 'largest'} {NAMES.get(var, var)} at each "
            f"{NAMES.get(row, row)}")


def heatmap(ax, ds, var, row, col, star=None, label=None, cmap="viridis", log=False, fmt="{:.0f}",
            star_label=None):
    """Replicate-mean heat map of ``var`` over (row, col); ``star='min'|'max'`` marks the
    optimum along ``col`` in each row (no star where the optimum is tied); cells with a censored
    run get a small red 'c', with a failed run a magenta 'f', cells without a value are hatched;
    every mark drawn has an entry in the legend above the axes. Closure times of runs that were
    all censored are a sentence (:func:`no_data`), not a uniform map."""
    what = label or LABELS.get(var, var)
    if not has(ds, var):
        no_data(ax, NAMES.get(var, what), missing_reason(ds, var))
        return None
    if var == TC and all_censored(ds, var):
        no_data(ax, NAMES.get(var, what), all_censored(ds, var))
        return None
    da = rep_mean(ds[var]).transpose(row, col)
    z = da.values.astype(float)
    marks = set()
    finite = z[np.isfinite(z)]
    norm = matplotlib.colors.LogNorm() if log and finite.size and finite.min() > 0 \
        and finite.max() > finite.min() else None
    im = ax.imshow(z, origin="lower", aspect="auto", cmap=cmap, norm=norm)
    if not np.isfinite(z).all():  # hatched behind the transparent NaN pixels
        from matplotlib.patches import Rectangle

        ax.add_patch(Rectangle((-0.5, -0.5), z.shape[1], z.shape[0], facecolor="0.93",
                               edgecolor="0.6", hatch="///", lw=0, zorder=-1))
        marks.add("nan")
    ax.set_xticks(range(da.sizes[col]), [tick_label(col, v) for v in da[col].values])
    ax.set_yticks(range(da.sizes[row]), [tick_label(row, v) for v in da[row].values])
    ax.set_xlabel(LABELS.get(col, col))
    ax.set_ylabel(LABELS.get(row, row))
    cb = ax.figure.colorbar(im, ax=ax, shrink=0.9)
    cb.set_label(what)
    mid = np.nanmedian(finite) if finite.size else 0
    for i in range(z.shape[0]):
        for j in range(z.shape[1]):
            if np.isfinite(z[i, j]) and z.shape[1] <= 10:
                txt = fmt.format(z[i, j])
                if "e+0" in txt:   # 1.4e+02 -> 140 (3-digit values read better without exponent)
                    txt = f"{float(txt):g}"
                ax.text(j, i, txt, ha="center", va="center", fontsize=6,
                        color="w" if z[i, j] < mid else "k")
    if star:  # in the cell's upper-left corner, clear of its number
        for i in range(z.shape[0]):
            r = z[i]
            ok = np.isfinite(r)
            if ok.sum() < 2:
                continue
            best = np.nanmin(r) if star == "min" else np.nanmax(r)
            hits = np.flatnonzero(ok & np.isclose(r, best, rtol=1e-9, atol=0.0))
            if hits.size != 1:
                marks.add("tie")
                continue
            ax.plot(hits[0] - 0.28, i + 0.22, marker="*", ms=10, mec="k", mfc="gold", ls="none")
            marks.add("star")
    if "failed" in ds:  # runs the model could not complete: excluded from the mean, marked "f"
        fl = ds["failed"].fillna(0) > 0
        fl = fl.any([d for d in fl.dims if d not in (row, col)]).transpose(row, col)
        for i, j in zip(*np.nonzero(np.asarray(fl.values))):
            ax.text(j - 0.45, i - 0.45, "f", ha="left", va="bottom", fontsize=6, color="m")
            marks.add("f")
    if var == TC and "censored" in ds:
        cen = ds["censored"].transpose(row, col, ...)
        c = (cen.fillna(0) > 0).any([d for d in cen.dims if d not in (row, col)]) if cen.ndim > 2 else cen > 0
        for i, j in zip(*np.nonzero(np.asarray(c.values))):
            ax.text(j + 0.45, i - 0.45, "c", ha="right", va="bottom", fontsize=6, color="r")
            marks.add("c")
    nan_label = textwrap.fill("no value: " + _sentence(missing_reason(ds, var)).rstrip("."), 48)
    legend_above(ax, mark_handles(marks, censoring(ds, var)[2],
                                  star_label or _star_label(star, var, row, col), nan_label), ncol=1)
    return im


def lines(ax, ds, var, x, hue=None, err="sem", colors=None, labels=None, logy=False, marker="o",
          xlabel=None, ylabel=None, expect=(), what=None):
    """Replicate mean +- SEM (or SD) of ``var`` against ``x``, one line per ``hue`` value; a hue
    without any value is listed in the legend as such (not as a line), and so is each hue of
    ``expect`` that the grid lacks; points with a censored run get a red 'c' and with a failed
    run a magenta 'f', each with a legend entry. Returns False if the panel had too little data
    (then a sentence, :func:`no_data`, naming the panel ``what``)."""
    what = what or NAMES.get(var, ylabel or LABELS.get(var, var))
    if not has(ds, var):
        no_data(ax, what, missing_reason(ds, var))
        return False
    if var == TC and all_censored(ds, var):
        no_data(ax, what, all_censored(ds, var))
        return False
    da = ds[var]
    m, e = rep_mean(da), rep_err(da, err)
    hues = list(m[hue].values) if hue else [None]
    cmap = plt.get_cmap("viridis")
    marks, empty = set(), []
    for i, h in enumerate(hues):
        mm = m.sel({hue: h}) if hue else m
        ee = e.sel({hue: h}) if hue else e
        c = (colors or {}).get(h if not isinstance(h, np.generic) else h.item()) if colors else None
        if c is None and hue:
            c = cmap(i / max(1, len(hues) - 1))
        lab = (labels or {}).get(h, None) if labels else (tick_label(hue, h) if hue else None)
        if not np.isfinite(mm.values).any():
            empty.append(lab if lab is not None else str(h))
            continue
        ax.errorbar(mm[x].values, mm.values, yerr=ee.values, color=c, marker=marker, ms=4,
                    capsize=2, label=lab)
        for flag, txt, col, off in (("failed", "f", "m", (3, 3)), ("censored", "c", "r", (3, -9))):
            if flag not in ds or (flag == "censored" and var != TC):
                continue
            fl = ds[flag].sel({hue: h}) if hue else ds[flag]
            fl = (fl.fillna(0) > 0).any([d for d in fl.dims if d != x])
            for xv, yv, bad in zip(mm[x].values, mm.values, np.asarray(fl.values)):
                if bad and np.isfinite(yv):
                    ax.annotate(txt, (xv, yv), textcoords="offset points", xytext=off,
                                fontsize=6, color=col)
                    marks.add(txt)
    ax.set_xlabel(xlabel or LABELS.get(x, x))
    ax.set_ylabel(ylabel or LABELS.get(var, var))
    if logy:
        ax.set_yscale("log")
    handles = ax.get_legend_handles_labels()[0] if hue else []
    handles += mark_handles(marks, censoring(ds, var)[2])
    why = _sentence(missing_reason(ds, var)).rstrip(".")
    handles += [note_handle(textwrap.fill(f"{lab}: no value ({why})", 40)) for lab in empty]
    present = [str(h) for h in hues]
    handles += [note_handle(f"{(labels or {}).get(h, h)}: not in this scale's grid")
                for h in expect if str(h) not in present]
    if handles:
        ax.legend(handles=handles, fontsize=6 if empty or marks else 7,
                  title=LABELS.get(hue, hue) if hue and hue != "mode" else None, title_fontsize=7)
    return True


def series_band(ax, da, color, label, err="sd", logy=False):
    """Mean over replicates of a time series (dimension ``t``) with a +-1 SD band."""
    m = rep_mean(da)
    sd = rep_err(da, err)
    t = da["t"].values
    ok = np.isfinite(m.values)
    if not ok.any():
        return
    ax.plot(t[ok], m.values[ok], color=color, label=label)
    lo, hi = (m - sd).values[ok], (m + sd).values[ok]
    if logy:
        lo = np.where(lo > 0, lo, m.values[ok] * 0.5)
    ax.fill_between(t[ok], lo, hi, color=color, alpha=0.2, lw=0)
    if logy:
        ax.set_yscale("log")


def mode_of_kp(v):
    v = float(v)
    return "C" if v == 0 else "PS" if v >= 1000 else "M" if v == 4 else None


#: colours of a cell's mode in tissue snapshots (0 bulk, 1 crawling, 2 purse-string), as in the
#: paper's Fig 1C legend
CELL_MODE_COLORS = {0: "#d9d9d9", 1: "#f4a3a3", 2: "#9bd69b"}
CELL_MODE_NAMES = {0: "bulk", 1: "crawling", 2: "purse-string"}


def snapshot_title(snap, s: int, prefix: str = "") -> str:
    """"<prefix>t = <frame time> min", with the paper's time on a second line when the frame
    stands for a different one (a run that ends before the paper's time: :mod:`.fields` then
    takes the same fractions of the run)."""
    t = float(snap["time"].values[s])
    out = f"{prefix}t = {time_text(t)} min"
    if "requested_time" in snap:
        req = float(np.atleast_1d(snap["requested_time"].values)[s])
        if np.isfinite(req) and abs(req - t) > max(0.5, 0.05 * abs(req)):
            end = snap.attrs.get("t_end")
            out += f"\n(paper: {time_text(req)} min" + (
                f"; run ends at {time_text(end)} min)" if end is not None and np.isfinite(end) else ")")
    return out


def _ref(mag) -> float:
    """Reference arrow length: the 95th percentile of the non-zero magnitudes, rounded down to
    1, 2 or 5 x 10^k (0 if there are none)."""
    mag = np.asarray(mag, float)
    mag = mag[np.isfinite(mag) & (mag > 0)]
    return nice(np.percentile(mag, 95)) if mag.size else 0.0


def traction_floor(snap, s=None) -> float:
    """Smallest traction (Pa) drawn as an arrow over snapshot ``s`` (all snapshots if None): 15 %
    of the largest, so that the arrows show where the cells pull, not the noise floor."""
    if snap is None or "Tx" not in snap:
        return 0.0
    sel = slice(None) if s is None else s
    mag = np.hypot(snap["Tx"].values[sel], snap["Ty"].values[sel])
    return 0.15 * float(np.nanmax(mag)) if np.isfinite(mag).any() else 0.0


def traction_ref(snap, s=None) -> float:
    """Reference traction (Pa) for the arrows of snapshot ``s`` (all snapshots if None): the
    round value near the 95th percentile of the arrows drawn (above :func:`traction_floor`)."""
    if snap is None or "Tx" not in snap:
        return 0.0
    sel = slice(None) if s is None else s
    mag = np.hypot(snap["Tx"].values[sel], snap["Ty"].values[sel])
    return _ref(mag[np.isfinite(mag) & (mag > traction_floor(snap, s))])


def velocity_ref(snap, s=None) -> float:
    """Reference speed (um/hr) for the centroid-velocity arrows of snapshot ``s`` (all if None)."""
    if snap is None or "vx" not in snap:
        return 0.0
    sel = slice(None) if s is None else s
    return _ref(np.hypot(snap["vx"].values[sel], snap["vy"].values[sel]))


def mode_handles(traction=False, velocity=False, modes=(0, 1, 2)):
    """Legend handles of the cell-mode colours (and of the arrows drawn over the cells)."""
    h = [Patch(facecolor=CELL_MODE_COLORS[k], edgecolor="0.35", label=CELL_MODE_NAMES[k]) for k in modes]
    if traction:
        h.append(Line2D([], [], color=TRACTION_COLOR, marker=r"$\rightarrow$", ms=10, ls="none",
                        label="traction (cells on substrate)"))
    if velocity:
        h.append(Line2D([], [], color="k", marker=r"$\rightarrow$", ms=10, ls="none",
                        label="cell velocity"))
    return h


#: colour of the traction arrows over tissue snapshots
TRACTION_COLOR = "tab:blue"


def draw_tissue(ax, snap, s: int, traction: bool = True, velocity: bool = False,
                t_ref: float | None = None, v_ref: float | None = None, arrow_um: float = 6.0,
                legend: bool = True, title: bool = True, key: bool = True,
                t_floor: float | None = None):
    """Draw snapshot ``s`` of a :func:`woundheal.figures.fields.snapshots` dataset: cells as
    polygons coloured by mode (grey bulk, red crawling, green purse-string; the purse-string
    cable is carried by the green cells), optional traction arrows (Pa, cell on substrate; those
    above ``t_floor``, default :func:`traction_floor` of this snapshot) and centroid velocities
    (um/hr). Arrows share one scale given by
    ``t_ref`` / ``v_ref`` (drawn ``arrow_um`` um long; default: this snapshot's
    :func:`traction_ref` / :func:`velocity_ref`), shown by a scale arrow (``key``). ``legend``:
    the colour key of the modes (and arrows). Returns the quiver of the arrows, if any."""
    from matplotlib.collections import PolyCollection

    polys, cells = cell_polygons(snap, s)
    mode = snap["cell_mode"].values[s]
    cols = [CELL_MODE_COLORS.get(int(mode[c]), "white") if np.isfinite(mode[c]) else "white"
            for c in cells]
    ax.add_collection(PolyCollection(polys, facecolors=cols, edgecolors="0.35", linewidths=0.3))
    q, drew_t, drew_v = None, False, False
    if traction and point_has(snap, "Tx"):
        gx, gy = snap["grid_x"].values, snap["grid_y"].values
        tx, ty = snap["Tx"].values[s], snap["Ty"].values[s]
        X, Y = np.meshgrid(gx, gy)
        mag = np.hypot(tx, ty)
        floor = traction_floor(snap, s) if t_floor is None else t_floor
        keep = np.isfinite(mag) & (mag > floor)
        ref = t_ref if t_ref else traction_ref(snap, s)
        q = ax.quiver(X[keep], Y[keep], tx[keep], ty[keep], color=TRACTION_COLOR, angles="xy",
                      scale_units="xy", scale=ref / arrow_um if ref > 0 else None, width=0.003)
        if key:
            arrow_key(ax, q, ref, "Pa")
        drew_t = True
    if velocity and point_has(snap, "vx"):
        cx, cy = snap["cx"].values[s], snap["cy"].values[s]
        vx, vy = snap["vx"].values[s], snap["vy"].values[s]
        ok = np.isfinite(vx) & np.isfinite(vy)
        ref = v_ref if v_ref else velocity_ref(snap, s)
        q = ax.quiver(cx[ok], cy[ok], vx[ok], vy[ok], color="k", angles="xy", scale_units="xy",
                      scale=ref / arrow_um if ref > 0 else None, width=0.004)
        if key:
            arrow_key(ax, q, ref, r"$\mu$m/hr")
        drew_v = True
    tissue_limits(ax, snap, s)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(snapshot_title(snap, s), fontsize=9)
    if legend:
        ax.legend(handles=mode_handles(drew_t, drew_v), fontsize=6, loc="lower left",
                  framealpha=0.8)
    return q


def kymograph(ax, da, time="time", cmap="RdBu_r", symmetric=True, label=""):
    """Kymograph of ``da`` over (time, r): x = time (min), y = r (um), colour = value."""
    v = da.transpose(time, "r").values
    t = da[time].values
    r = da["r"].values
    if not np.isfinite(v).any():
        no_data(ax, label or da.name, "no value in any (time, r) bin")
        return None
    lim = np.nanpercentile(np.abs(v), 98) if symmetric else None
    kw = dict(vmin=-lim, vmax=lim) if symmetric and lim > 0 else {}
    m = ax.pcolormesh(t, r, v.T, cmap=cmap, shading="nearest", **kw)
    ax.set_xlabel(LABELS["t"])
    ax.set_ylabel(r"distance from wound centre $r$ ($\mu$m)")
    plt.colorbar(m, ax=ax, label=label)
    return m


# ------------------------------------------------------------------ trajectory-field helpers
def _same_value(a, b) -> bool:
    if isinstance(b, (bool, np.bool_)):
        try:
            return bool(int(a)) == bool(b)
        except (TypeError, ValueError):
            return str(a) == str(b)
    if isinstance(b, (int, float, np.integer, np.floating)):
        try:
            return bool(np.isclose(float(a), float(b)))
        except (TypeError, ValueError):
            return False
    return str(a) == str(b)


def select_point(ds, **coords):
    """The point of a fields dataset (:func:`woundheal.figures.fields.figure_fields`) whose
    swept coordinates equal ``coords`` (strings, booleans and floats compared as such); a sweep
    of one point has no ``point`` dimension and is returned as is. None if absent."""
    if ds is None:
        return None
    if "point" not in ds.dims:
        return ds
    hit = np.ones(ds.sizes["point"], bool)
    for k, v in coords.items():
        if k not in ds.coords:
            return None
        hit &= np.array([_same_value(a, v) for a in np.asarray(ds[k].values)])
    idx = np.flatnonzero(hit)
    return ds.isel(point=int(idx[0])) if idx.size else None


def point_has(d, var) -> bool:
    """True if the (point of a) fields dataset ``d`` has finite values of ``var``."""
    return d is not None and var in d and bool(np.isfinite(np.asarray(d[var].values, float)).any())


def field_reason(ds, name) -> str:
    """Why a trajectory panel cannot be drawn (for :func:`no_data`)."""
    if ds is None:
        return f"fields {name} not built"
    return str(ds.attrs.get("missing", "")) or f"no data in fields {name}"


def zoom_to_wound(ax, snap, s: int = 0, margin: float = 12.0, min_half: float = 20.0):
    """Limit ``ax`` (um, equal aspect) to the leading-edge cells of snapshot ``s`` plus
    ``margin`` um (at least +-``min_half`` um about the wound centre); the wound is otherwise
    lost in the whole-tissue view."""
    mode = np.asarray(snap["cell_mode"].values[s], float)
    px = np.asarray(snap["poly_x"].values[s])
    py = np.asarray(snap["poly_y"].values[s])
    wc = np.isfinite(mode) & (mode > 0)
    cx, cy = float(snap["wound_cx"].values[s]), float(snap["wound_cy"].values[s])
    if wc.any() and np.isfinite(px[wc]).any():
        x0, x1 = np.nanmin(px[wc]) - margin, np.nanmax(px[wc]) + margin
        y0, y1 = np.nanmin(py[wc]) - margin, np.nanmax(py[wc]) + margin
    else:
        x0, x1, y0, y1 = cx - min_half, cx + min_half, cy - min_half, cy + min_half
    x0, x1 = min(x0, cx - min_half), max(x1, cx + min_half)
    y0, y1 = min(y0, cy - min_half), max(y1, cy + min_half)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")


def cell_polygons(snap, s: int):
    """(polygons, cell indices) of snapshot ``s``: the cells with at least three corners."""
    px = np.asarray(snap["poly_x"].values[s])
    py = np.asarray(snap["poly_y"].values[s])
    polys, cells = [], []
    for c in range(px.shape[0]):
        ok = np.isfinite(px[c])
        if ok.sum() >= 3:
            polys.append(np.column_stack([px[c][ok], py[c][ok]]))
            cells.append(c)
    return polys, np.array(cells, int)


def tissue_limits(ax, snap, s: int, margin: float = 2.0):
    """Axis limits around the whole tissue of snapshot ``s`` (um), equal aspect."""
    allx = np.asarray(snap["poly_x"].values[s])
    ally = np.asarray(snap["poly_y"].values[s])
    if np.isfinite(allx).any():
        ax.set_xlim(np.nanmin(allx) - margin, np.nanmax(allx) + margin)
        ax.set_ylim(np.nanmin(ally) - margin, np.nanmax(ally) + margin)
    ax.set_aspect("equal")


def draw_cells_by(ax, snap, s: int, var: str, cmap="viridis", vmin=None, vmax=None):
    """Cells of snapshot ``s`` filled by the per-cell value ``var`` (e.g. the shape index q);
    returns the PolyCollection (for a colour bar). Axes in um, equal aspect, limits = tissue."""
    from matplotlib.collections import PolyCollection

    polys, cells = cell_polygons(snap, s)
    vals = np.asarray(snap[var].values[s], float)[cells] if cells.size else np.zeros(0)
    pc = PolyCollection(polys, array=vals, cmap=cmap, edgecolors="0.25", linewidths=0.3)
    pc.set_clim(vmin, vmax)
    ax.add_collection(pc)
    tissue_limits(ax, snap, s)
    return pc


def cell_outlines(ax, snap, s: int, color="0.3", lw=0.4, alpha=1.0):
    """Unfilled cell outlines of snapshot ``s`` (context for arrow and colour maps)."""
    from matplotlib.collections import PolyCollection

    polys, _ = cell_polygons(snap, s)
    ax.add_collection(PolyCollection(polys, facecolors="none", edgecolors=color, linewidths=lw,
                                     alpha=alpha))


def um_axes(ax):
    ax.set_xlabel(r"x ($\mu$m)")
    ax.set_ylabel(r"y ($\mu$m)")
    ax.set_aspect("equal")


def time_colors(n: int):
    """Colours from black to red for ``n`` successive times (Fig 2G)."""
    from matplotlib.colors import LinearSegmentedColormap

    cm = LinearSegmentedColormap.from_list("black_red", ["black", "red"])
    return [cm(i / max(1, n - 1)) for i in range(n)], cm


def point_reason(ds, name, d=None, **coords) -> str:
    """Why the point ``coords`` of fields ``name`` cannot be drawn: the fields are missing, the
    sweep has no such point (reduced-scale grids drop some; the values it has are listed), or
    the point has no data (``d``: the selected point, if any)."""
    if ds is None:
        return f"fields {name} not built"
    if d is None:
        what = ", ".join(f"{k} = {v}" for k, v in coords.items())
        have = []
        for k in coords:
            if k in ds.coords:
                vals = list(dict.fromkeys(str(tick_label(k, v)) for v in np.atleast_1d(ds[k].values)))
                have.append(f"{k} = {', '.join(vals)}")
        return f"no point with {what} in the sweep" + (
            f" (this scale's grid has {'; '.join(have)} only)" if have else "")
    return field_reason(d, name)
