"""Fig 2 A-G: closure time (A, C: heat maps, starred optimum k_p per row) and time-averaged
strain energy (B, D: lines, hue k_p) over wound radius and aspect ratio; E: closure time of the
three concave shapes for each mode (mean +- SEM, n = 5); F: local normal edge velocity v_n
(um/hr) against local wound curvature kappa (1/um) on the flower eps = 0.2 wound, samples
pooled over replicates and t <= 0.7 t_c, bin means +- SEM per mode (C, PS, M, CS); F inset:
cell-velocity field of the purse-string wound at t_c / 2; G: wound outlines of one replicate
per mode, black to red with time ((i) C, (ii) PS, (iii) M, (iv) CS). Heat-map marks (star, 'c',
'f', hatched) are keyed above each map; a panel without data says why."""
from __future__ import annotations

import textwrap

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from ._common import LABELS, MODE_COLORS, MODE_NAMES, NAMES, TC, all_censored, censoring, draw_tissue, \
    field_reason, has, heatmap, kp_label, lines, mark_handles, missing_reason, no_data, \
    note_handle, num, panel_label, point_has, point_reason, rep_err, rep_mean, select_point, \
    snapshot_title, time_colors, um_axes, zoom_to_wound

#: the modes of panels F and G, in the paper's order ((i) ... (iv))
FG_MODES = ("C", "PS", "M", "CS")


def _kp_colors(ds):
    import matplotlib.pyplot as plt

    cmap = plt.get_cmap("viridis")
    kps = list(ds["k_p"].values)
    return {float(k): cmap(i / max(1, len(kps) - 1)) for i, k in enumerate(kps)}, \
        {float(k): kp_label(k) for k in kps}


def bars(ax, ds, var, x, hue, order=None, err="sem"):
    """Grouped bars of the replicate mean +- SEM of ``var`` over ``x`` per ``hue`` (Fig 2E): a
    red 'c' over a bar with a censored run, modes absent from the grid listed in the legend."""
    what = LABELS.get(var, var)
    if not has(ds, var):
        no_data(ax, NAMES.get(var, what), missing_reason(ds, var))
        return
    if var == TC and all_censored(ds, var):
        no_data(ax, NAMES.get(var, what), all_censored(ds, var))
        return
    m, e = rep_mean(ds[var]), rep_err(ds[var], err)
    present = [str(h) for h in m[hue].values]
    hues = [h for h in (order or present) if h in present]
    xs = np.arange(m.sizes[x])
    w = 0.8 / max(1, len(hues))
    marks = set()
    for i, h in enumerate(hues):
        pos = xs + (i - (len(hues) - 1) / 2) * w
        y = m.sel({hue: h}).values
        ax.bar(pos, y, w, yerr=e.sel({hue: h}).values, capsize=2, color=MODE_COLORS.get(h, None),
               label=MODE_NAMES.get(h, h))
        if var == TC and "censored" in ds:
            cen = (ds["censored"].sel({hue: h}).fillna(0) > 0).any([d for d in ds["censored"].dims
                                                                     if d not in (x, hue)])
            for px, py, c in zip(pos, y, np.asarray(cen.values)):
                if c and np.isfinite(py):
                    ax.annotate("c", (px, py), textcoords="offset points", xytext=(0, 4),
                                ha="center", fontsize=7, color="r")
                    marks.add("c")
    ax.set_xticks(xs, [f"{v:g}" for v in m[x].values])
    ax.set_xlabel(LABELS.get(x, x))
    ax.set_ylabel(what)
    handles = ax.get_legend_handles_labels()[0] + mark_handles(marks, censoring(ds, var)[2])
    handles += [note_handle(f"{MODE_NAMES.get(h, h)}: not in this scale's grid")
                for h in (order or []) if h not in present]
    ax.legend(handles=handles, fontsize=6)


def edge_speed_curvature(ax, ec):
    """Fig 2F: v_n against kappa, faint samples and bin means +- SEM (bins with >= 5 samples)."""
    drew, absent = False, []
    for mode in FG_MODES:
        d = select_point(ec, mode=mode)
        if not point_has(d, "v_n_mean"):
            absent.append(f"{MODE_NAMES[mode]}: " + point_reason(ec, "FG/edge_curvature", d, mode=mode))
            continue
        c = MODE_COLORS[mode]
        if point_has(d, "kappa"):
            ax.scatter(d["kappa"].values, d["v_n"].values, s=2, color=c, alpha=0.12, lw=0,
                       rasterized=True)
        n = np.asarray(d["n"].values)
        ok = (n >= 5) & np.isfinite(d["v_n_mean"].values)
        slope = float(d["slope"]) if "slope" in d else np.nan
        ax.errorbar(d["kappa_bin"].values[ok], d["v_n_mean"].values[ok], d["v_n_sem"].values[ok],
                    color=c, marker="o", ms=3, capsize=2, lw=1.2,
                    label=f"{MODE_NAMES[mode]}, slope " + (
                        num(slope, "{:.0f}") + r" $\mu$m$^2$/hr" if np.isfinite(slope)
                        else "undefined (too few samples)"))
        drew = True
    if not drew:
        no_data(ax, "v_n against curvature", field_reason(ec, "FG/edge_curvature") if ec is None
                else "; ".join(absent))
        return
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    ax.set_xlabel(r"local wound curvature $\kappa$ ($\mu$m$^{-1}$)")
    ax.set_ylabel(r"local edge velocity $v_n$ ($\mu$m hr$^{-1}$)")
    handles = ax.get_legend_handles_labels()[0]
    handles.append(Line2D([], [], marker="o", ms=3, ls="none", color="0.5", alpha=0.5,
                          label="dots: samples (wound vertices, frames)"))
    handles.append(Line2D([], [], marker="o", ms=3, color="0.2", label="bin mean $\\pm$ SEM (>= 5 samples)"))
    handles += [note_handle(textwrap.fill(a, 60)) for a in absent]
    ax.legend(handles=handles, fontsize=6, loc="best")
    lo, hi = np.nanpercentile(ec["v_n"].values, [1, 99]) if point_has(ec, "v_n") else (None, None)
    if lo is not None and hi > lo:
        pad = 0.15 * (hi - lo)
        ax.set_ylim(lo - pad, hi + pad)


def outlines(ax, wo, mode, label):
    """Fig 2G: the wound outlines of one replicate, black (t = 0) to red (t_c)."""
    d = select_point(wo, mode=mode)
    if not point_has(d, "outline_x"):
        ax.text(0.02, 0.98, label, transform=ax.transAxes, va="top", fontsize=9)
        no_data(ax, f"{MODE_NAMES[mode]} outlines", point_reason(wo, "FG/wound_outlines", d, mode=mode))
        return None
    ax.text(0.02, 0.98, label, transform=ax.transAxes, va="top", fontsize=9)
    t = np.asarray(d["time"].values, float)
    keep = np.isfinite(t)
    cols, cm = time_colors(int(keep.sum()))
    for j, i in enumerate(np.flatnonzero(keep)):
        ax.plot(d["outline_x"].values[i], d["outline_y"].values[i], color=cols[j], lw=1.0)
    um_axes(ax)
    ax.set_title(f"{MODE_NAMES[mode]}, t = 0-{num(np.nanmax(t), '{:.0f}')} min", fontsize=9)
    return cm


def plot(summary, fields=None):
    fields = fields or {}
    fig = plt.figure(figsize=(15.5, 11.5), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=[2.0, 1.0])
    axes = top.subplots(2, 3, squeeze=False)
    ab, cd, e = summary.get("AB"), summary.get("CD"), summary.get("E")
    panel_label(axes[0, 0], "A")
    heatmap(axes[0, 0], ab, TC, "R", "k_p", star="min")
    panel_label(axes[0, 1], "B")
    if ab is not None:
        c, l = _kp_colors(ab)
        lines(axes[0, 1], ab, "mean_strain_energy", "R", hue="k_p", colors=c, labels=l, logy=True)
    else:
        no_data(axes[0, 1], LABELS["mean_strain_energy"], "sweep AB is not in the summary")
    panel_label(axes[1, 0], "C")
    heatmap(axes[1, 0], cd, TC, "AR", "k_p", star="min")
    panel_label(axes[1, 1], "D")
    if cd is not None:
        c, l = _kp_colors(cd)
        lines(axes[1, 1], cd, "mean_strain_energy", "AR", hue="k_p", colors=c, labels=l, logy=True)
    else:
        no_data(axes[1, 1], LABELS["mean_strain_energy"], "sweep CD is not in the summary")
    panel_label(axes[0, 2], "E")
    bars(axes[0, 2], e, TC, "flower_eps", "mode", order=["C", "PS", "M", "CS"])
    panel_label(axes[1, 2], "F")
    edge_speed_curvature(axes[1, 2], fields.get("FG/edge_curvature"))

    low = bottom.subplots(1, 5, squeeze=False)[0]
    ax = low[0]
    panel_label(ax, "F inset")
    vfs = fields.get("FG/velocity_field_half")
    vf = select_point(vfs, mode="PS")
    if point_has(vf, "poly_x"):
        draw_tissue(ax, vf, 0, traction=False, velocity=True, legend=True)
        zoom_to_wound(ax, vf, 0, margin=20.0)
        ax.set_title(snapshot_title(vf, 0, f"{MODE_NAMES['PS']}, $t_c$/2: "), fontsize=9)
    else:
        no_data(ax, "PS velocity field", point_reason(vfs, "FG/velocity_field_half", vf, mode="PS"))
    wo = fields.get("FG/wound_outlines")
    cm = None
    for k, mode in enumerate(FG_MODES):
        ax = low[k + 1]
        if k == 0:
            panel_label(ax, "G")
        cm = outlines(ax, wo, mode, f"({('i', 'ii', 'iii', 'iv')[k]})") or cm
    if cm is not None:
        sm = plt.cm.ScalarMappable(cmap=cm, norm=plt.Normalize(0, 1))
        bottom.colorbar(sm, ax=low[1:], shrink=0.8, label=r"time / $t_{end}$ of the panel")
    return fig
