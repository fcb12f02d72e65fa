"""Shared drawing helpers: heat maps with a starred optimum per row, lines with error bars,
time-series bands, labels in the paper's units and the mode colours of the paper's captions
(crawling red, purse-string green, mixed black)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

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

#: closure time with censored runs counted as t_max (spec A32: never silently dropped)
TC = "closure_time_capped"


def new_figure(nrows, ncols, w=4.0, h=3.4):
    fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols, h * nrows), squeeze=False,
                             layout="constrained")
    return fig, axes


def panel_label(ax, s):
    ax.text(-0.14, 1.04, s, transform=ax.transAxes, fontsize=13, fontweight="bold", va="bottom")


def unavailable(ax, what, why=""):
    ax.set_axis_off()
    ax.text(0.5, 0.5, f"{what}\nnot available" + (f":\n{why}" if why else ""), ha="center",
            va="center", transform=ax.transAxes, fontsize=9, color="0.4", wrap=True)


def has(ds, var) -> bool:
    return ds is not None and var in ds and bool(np.isfinite(ds[var].values).any())


def missing_reason(ds, var):
    if ds is None:
        return "sweep not in the summary"
    if var not in ds:
        return f"'{var}' not in the summary ({ds.attrs.get('summary_source', '')})"
    return ds[var].attrs.get("missing", "all values NaN")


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


def heatmap(ax, ds, var, row, col, star=None, label=None, cmap="viridis", log=False, fmt="{:.0f}"):
    """Replicate-mean heat map of ``var`` over (row, col); ``star='min'|'max'`` marks the
    optimum along ``col`` in each row; cells with a censored run get a small 'c'."""
    if not has(ds, var):
        unavailable(ax, LABELS.get(var, var), missing_reason(ds, var))
        return None
    da = rep_mean(ds[var]).transpose(row, col)
    z = da.values.astype(float)
    norm = matplotlib.colors.LogNorm() if log and np.nanmin(z) > 0 else None
    im = ax.imshow(z, origin="lower", aspect="auto", cmap=cmap, norm=norm)
    ax.set_xticks(range(da.sizes[col]), [tick_label(col, v) for v in da[col].values])
    ax.set_yticks(range(da.sizes[row]), [tick_label(row, v) for v in da[row].values])
    ax.set_xlabel(LABELS.get(col, col))
    ax.set_ylabel(LABELS.get(row, row))
    cb = ax.figure.colorbar(im, ax=ax, shrink=0.9)
    cb.set_label(label or LABELS.get(var, var))
    finite = z[np.isfinite(z)]
    mid = np.nanmedian(finite) if finite.size else 0
    for i in range(z.shape[0]):
        for j in range(z.shape[1]):
            if np.isfinite(z[i, j]) and z.shape[1] <= 10:
                ax.text(j, i, fmt.format(z[i, j]), ha="center", va="center", fontsize=6,
                        color="w" if z[i, j] < mid else "k")
    if star:  # in the cell's upper-left corner, clear of its number
        for i in range(z.shape[0]):
            r = z[i]
            if np.isfinite(r).any():
                j = int(np.nanargmin(r) if star == "min" else np.nanargmax(r))
                ax.plot(j - 0.28, i + 0.22, marker="*", ms=10, mec="k", mfc="gold", ls="none")
    if "failed" in ds:  # runs the model could not complete: excluded from the mean, marked "f"
        fl = ds["failed"].fillna(0) > 0
        fl = fl.any([d for d in fl.dims if d not in (row, col)]).transpose(row, col)
        for i, j in zip(*np.nonzero(np.asarray(fl.values))):
            ax.text(j - 0.45, i - 0.45, "f", ha="left", va="bottom", fontsize=6, color="m")
    if var == TC and "censored" in ds:
        cen = ds["censored"].transpose(row, col, ...)
        c = (cen.fillna(0) > 0).any([d for d in cen.dims if d not in (row, col)]) if cen.ndim > 2 else cen > 0
        for i, j in zip(*np.nonzero(np.asarray(c.values))):
            ax.text(j + 0.45, i - 0.45, "c", ha="right", va="bottom", fontsize=6, color="r")
    return im


def lines(ax, ds, var, x, hue=None, err="sem", colors=None, labels=None, logy=False, marker="o",
          xlabel=None, ylabel=None):
    """Replicate mean +- SEM (or SD) of ``var`` against ``x``, one line per ``hue`` value."""
    if not has(ds, var):
        unavailable(ax, LABELS.get(var, var), missing_reason(ds, var))
        return
    da = ds[var]
    m, e = rep_mean(da), rep_err(da, err)
    hues = list(m[hue].values) if hue else [None]
    cmap = plt.get_cmap("viridis")
    for i, h in enumerate(hues):
        mm = m.sel({hue: h}) if hue else m
        ee = e.sel({hue: h}) if hue else e
        c = (colors or {}).get(h if not isinstance(h, np.generic) else h.item()) if colors else None
        if c is None and hue:
            c = cmap(i / max(1, len(hues) - 1))
        lab = (labels or {}).get(h, None) if labels else (tick_label(hue, h) if hue else None)
        ax.errorbar(mm[x].values, mm.values, yerr=ee.values, color=c, marker=marker, ms=4,
                    capsize=2, label=lab)
        if "failed" in ds:  # points with runs the model could not complete (mean over the rest)
            fl = ds["failed"].sel({hue: h}) if hue else ds["failed"]
            fl = (fl.fillna(0) > 0).any([d for d in fl.dims if d != x])
            for xv, yv, bad in zip(mm[x].values, mm.values, np.asarray(fl.values)):
                if bad:
                    ax.annotate("f", (xv, yv), textcoords="offset points", xytext=(3, 3),
                                fontsize=6, color="m")
    ax.set_xlabel(xlabel or LABELS.get(x, x))
    ax.set_ylabel(ylabel or LABELS.get(var, var))
    if logy:
        ax.set_yscale("log")
    if hue:
        ax.legend(fontsize=7, title=LABELS.get(hue, hue) if hue != "mode" else None, title_fontsize=7)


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


def draw_tissue(ax, snap, s: int, traction: bool = True, velocity: bool = False,
                t_scale: float | None = None, v_scale: float | None = None, legend: bool = True):
    """Draw snapshot ``s`` of a :func:`woundheal.figures.fields.snapshots` dataset: cells as
    polygons coloured by mode, the purse-string cable (edges of PS cells on the wound) is not
    drawn separately (the green cells carry it), optional traction arrows (Pa, cell on
    substrate) and centroid velocities (um/hr). Returns the quiver of the arrows, if any."""
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Patch

    polys, cells = cell_polygons(snap, s)
    mode = snap["cell_mode"].values[s]
    cols = [CELL_MODE_COLORS.get(int(mode[c]), "white") for c in cells]
    ax.add_collection(PolyCollection(polys, facecolors=cols, edgecolors="0.35", linewidths=0.3))
    q = None
    if traction and "Tx" in snap:
        gx, gy = snap["grid_x"].values, snap["grid_y"].values
        tx, ty = snap["Tx"].values[s], snap["Ty"].values[s]
        X, Y = np.meshgrid(gx, gy)
        mag = np.hypot(tx, ty)
        keep = np.isfinite(mag) & (mag > 0.15 * np.nanmax(mag)) if np.isfinite(mag).any() else mag > 0
        q = ax.quiver(X[keep], Y[keep], tx[keep], ty[keep], color="tab:blue", angles="xy",
                      scale_units="xy", scale=t_scale, width=0.003)
    if velocity:
        cx, cy = snap["cx"].values[s], snap["cy"].values[s]
        vx, vy = snap["vx"].values[s], snap["vy"].values[s]
        ok = np.isfinite(vx) & np.isfinite(vy)
        q = ax.quiver(cx[ok], cy[ok], vx[ok], vy[ok], color="k", angles="xy", scale_units="xy",
                      scale=v_scale, width=0.004)
    tissue_limits(ax, snap, s)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(f"t = {float(snap['time'].values[s]):.0f} min", fontsize=9)
    if legend:
        ax.legend(handles=[Patch(facecolor=CELL_MODE_COLORS[k], edgecolor="0.35", label=v)
                           for k, v in CELL_MODE_NAMES.items()], fontsize=6, loc="lower left",
                  framealpha=0.8)
    return q


def kymograph(ax, da, time="time", cmap="RdBu_r", symmetric=True, label=""):
    """Kymograph of ``da`` over (time, r): x = time (min), y = r (um), colour = value."""
    v = da.transpose(time, "r").values
    t = da[time].values
    r = da["r"].values
    if not np.isfinite(v).any():
        unavailable(ax, label or da.name, "no finite values")
        return None
    lim = np.nanpercentile(np.abs(v), 98) if symmetric else None
    kw = dict(vmin=-lim, vmax=lim) if symmetric else {}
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
    """Why a trajectory panel cannot be drawn (for :func:`unavailable`)."""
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
    sweep has no such point (reduced-scale grids drop some), or the point has no data (``d``:
    the selected point, if any)."""
    if ds is None:
        return f"fields {name} not built"
    if d is None:
        what = ", ".join(f"{k} = {v}" for k, v in coords.items())
        return f"no point with {what} in the sweep"
    return field_reason(d, name)
