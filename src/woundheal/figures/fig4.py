"""Fig 4: A, representative cell-velocity fields (centroid velocities at 30 min, replicate 0) for
crawling (C) and purse-string (PS); B, P(theta) of the angle between cell velocity and the
direction to the wound centre (cells within 30 um of the wound, pooled over replicates and
frames in [0, t_c]) for C, PS and M; C-E, heat maps over (p0, k_p) of guidance G (C), the T1
rate in the whole tissue (D, events per hr over [0, t_c]) and closure time (E, starred fastest
k_p per p0)."""
from __future__ import annotations

import numpy as np

from ._common import MODE_COLORS, MODE_NAMES, TC, draw_tissue, heatmap, new_figure, panel_label, \
    select_point, unavailable


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(2, 3, w=4.4)
    vf = fields.get("AB/velocity_field")
    for k, mode in enumerate(("C", "PS")):
        ax = axes[0, k]
        if k == 0:
            panel_label(ax, "A")
        snap = select_point(vf, mode=mode)
        if snap is not None:
            draw_tissue(ax, snap, 0, traction=False, velocity=True, legend=(k == 0))
            ax.set_title(f"{MODE_NAMES[mode]}, t = {float(snap['time'].values[0]):.0f} min",
                         fontsize=9)
        else:
            unavailable(ax, f"velocity field ({mode})", "fields AB/velocity_field not built")
    ax = axes[0, 2]
    panel_label(ax, "B")
    th = fields.get("AB/theta")
    if th is not None and "P_theta" in th:
        for mode in ("C", "PS", "M"):
            d = select_point(th, mode=mode)
            if d is None:
                continue
            p = d["P_theta"]
            ax.plot(p[p.dims[0]].values, p.values, color=MODE_COLORS[mode],
                    label=f"{MODE_NAMES[mode]}, G = {float(d['guidance']):.2f}")
        ax.set_xlabel(r"$\theta$ (rad)")
        ax.set_ylabel(r"$P(\theta)$")
        ax.set_xlim(-np.pi, np.pi)
        ax.legend(fontsize=7)
    else:
        unavailable(ax, "P(theta)", "fields AB/theta not built")
    c = summary.get("CDE")
    panel_label(axes[1, 0], "C")
    heatmap(axes[1, 0], c, "guidance", "p0", "k_p", fmt="{:.2f}", cmap="magma")
    panel_label(axes[1, 1], "D")
    heatmap(axes[1, 1], c, "t1_rate", "p0", "k_p", fmt="{:.0f}", cmap="cividis")
    panel_label(axes[1, 2], "E")
    heatmap(axes[1, 2], c, TC, "p0", "k_p", star="min")
    return fig
