"""S9 Fig: tissue just before closure (the frame nearest 0.9 t_c, t_end if censored; one
replicate, the median t_c) for target shape index p0 from 3.0 (solid-like) to 4.0
(fluid-like), k_p = 4, cells coloured by their shape index q = P / sqrt(A) on one colour scale;
the title gives the across-cell mean +- SD of q (C73: rigidity transition near p0 = 3.81).
The last panel (not in the paper) is the mean shape index against time for each p0 from the
summary (replicate mean), the dotted line q = 3.81."""
from __future__ import annotations

import math

import numpy as np

import matplotlib.pyplot as plt

from ._common import LABELS, draw_cells_by, has, missing_reason, new_figure, no_data, num, \
    point_has, point_reason, rep_mean, select_point, snapshot_title, um_axes

Q_CMAP = "viridis"


def q_range(snaps):
    """Shared colour limits of q over the drawn snapshots (2nd-98th percentile)."""
    q = np.concatenate([np.asarray(d["shape_index"].values, float).ravel() for d in snaps
                        if point_has(d, "shape_index")] or [np.zeros(0)])
    q = q[np.isfinite(q)]
    return (float(np.percentile(q, 2)), float(np.percentile(q, 98))) if q.size else (3.5, 4.5)


def draw_q(ax, d, vmin, vmax, title):
    pc = draw_cells_by(ax, d, 0, "shape_index", cmap=Q_CMAP, vmin=vmin, vmax=vmax)
    um_axes(ax)
    m, s = float(d["mean_shape_index"].values[0]), float(d["sd_shape_index"].values[0])
    q = (f"q = {num(m)} $\\pm$ {num(s)} (mean $\\pm$ SD over cells)" if np.isfinite(s) else
         f"q = {num(m)} (one cell: no SD)" if np.isfinite(m) else "q undefined (no cell)")
    ax.set_title(snapshot_title(d, 0, f"{title}, ").split("\n")[0] + "\n" + q, fontsize=8)
    return pc


def plot(summary, fields=None):
    fields = fields or {}
    bc = fields.get("A/before_closure")
    if bc is not None and "p0" in bc.coords:
        p0s = [float(v) for v in np.atleast_1d(bc["p0"].values)]
    elif summary.get("A") is not None and "p0" in summary["A"].coords:
        p0s = [float(v) for v in summary["A"]["p0"].values]
    else:
        p0s = [3.0, 3.2, 3.4, 3.6, 3.8, 4.0]
    ncol = min(3, len(p0s) + 1)
    nrow = math.ceil((len(p0s) + 1) / ncol)
    fig, axes = new_figure(nrow, ncol, w=3.8, h=3.6)
    snaps = [select_point(bc, p0=p) for p in p0s]
    vmin, vmax = q_range(snaps)
    pc = None
    for ax, p, d in zip(axes.ravel(), p0s, snaps):
        if point_has(d, "poly_x"):
            pc = draw_q(ax, d, vmin, vmax, f"$p_0$ = {p:g}")
        else:
            no_data(ax, f"tissue at p0 = {p:g}", point_reason(bc, "A/before_closure", d, p0=p))
    for ax in axes.ravel()[len(p0s) + 1:]:
        ax.set_axis_off()
    if pc is not None:
        fig.colorbar(pc, ax=axes, shrink=0.7, label=r"cell shape index $q = P/\sqrt{A}$")
    shape_index_series(axes.ravel()[len(p0s)], summary.get("A"))
    return fig


def shape_index_series(ax, ds):
    """Replicate-mean <q>(t) per p0 (summary series), a reading aid for the snapshots."""
    var = "ts_mean_shape_index"
    if not has(ds, var) or "p0" not in ds[var].dims:
        no_data(ax, "mean shape index q(t)", missing_reason(ds, var))
        return
    cmap = plt.get_cmap("viridis")
    p0s = ds["p0"].values
    for i, p in enumerate(p0s):
        m = rep_mean(ds[var].sel(p0=p))
        ok = np.isfinite(m.values)
        ax.plot(m["t"].values[ok], m.values[ok], color=cmap(i / max(1, len(p0s) - 1)),
                label=f"$p_0$ = {float(p):g}")
    ax.axhline(3.81, color="0.5", lw=0.6, ls=":", label="rigidity transition q = 3.81")
    ax.set_xlabel(LABELS["t"])
    ax.set_ylabel(r"mean shape index $\langle q \rangle$")
    ax.legend(fontsize=6)
