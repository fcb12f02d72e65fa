"""Fig 4 (the paper's grid: A, B above; C, D, E below): A, representative cell-velocity fields
(centroid velocities at 30 min, replicate 0; a shorter run its last frame with a velocity) for
crawling (C) and purse-string (PS), one arrow scale with a scale arrow (the paper's definition
sketch of theta is not drawn); B, P(theta) of the angle between cell velocity and the direction
to the wound centre (cells within 30 um of the wound, pooled over replicates and frames in [0,
t_c]) for C, PS and M; C-E, heat maps over (p0, k_p) of guidance G (C), the T1 rate in the
whole tissue (D, events per hr over [0, t_c]) and closure time (E, starred fastest k_p per
p0)."""
from __future__ import annotations

import textwrap

import numpy as np

from ._common import MODE_COLORS, MODE_NAMES, TC, draw_tissue, field_reason, heatmap, \
    new_figure, no_data, note_handle, num, panel_label, point_has, point_reason, select_point, \
    snapshot_title, velocity_ref


def theta_panel(ax, th):
    """Fig 4B: P(theta) per mode, G in the legend; modes without samples listed as such."""
    if th is None or "P_theta" not in th:
        no_data(ax, "P(theta)", field_reason(th, "AB/theta"))
        return
    notes, drew = [], False
    for mode in ("C", "PS", "M"):
        d = select_point(th, mode=mode)
        if not point_has(d, "P_theta"):
            notes.append(f"{MODE_NAMES[mode]}: " + point_reason(th, "AB/theta", d, mode=mode))
            continue
        p = d["P_theta"]
        ax.plot(p[p.dims[0]].values, p.values, color=MODE_COLORS[mode],
                label=f"{MODE_NAMES[mode]}, G = {num(float(d['guidance']))}")
        drew = True
    if not drew:
        no_data(ax, "P(theta)", "; ".join(notes))
        return
    ax.set_xlabel(r"$\theta$ (rad)")
    ax.set_ylabel(r"$P(\theta)$")
    ax.set_xlim(-np.pi, np.pi)
    handles = ax.get_legend_handles_labels()[0] + [note_handle(textwrap.fill(n, 48)) for n in notes]
    ax.legend(handles=handles, fontsize=6)


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(2, 3, w=4.4)
    vf = fields.get("AB/velocity_field")
    snaps = {m: select_point(vf, mode=m) for m in ("C", "PS")}
    # one arrow scale for both fields
    refs = [velocity_ref(d) for d in snaps.values() if point_has(d, "vx")]
    ref = max(refs) if refs else None
    for k, mode in enumerate(("C", "PS")):
        ax = axes[0, k]
        if k == 0:
            panel_label(ax, "A")
        snap = snaps[mode]
        if point_has(snap, "poly_x"):
            draw_tissue(ax, snap, 0, traction=False, velocity=True, v_ref=ref, legend=(k == 0))
            ax.set_title(snapshot_title(snap, 0, f"{MODE_NAMES[mode]}, "), fontsize=9)
        else:
            no_data(ax, f"velocity field ({mode})",
                    point_reason(vf, "AB/velocity_field", snap, mode=mode))
    ax = axes[0, 2]
    panel_label(ax, "B")
    theta_panel(ax, fields.get("AB/theta"))
    c = summary.get("CDE")
    panel_label(axes[1, 0], "C")
    heatmap(axes[1, 0], c, "guidance", "p0", "k_p", fmt="{:.2f}", cmap="magma")
    panel_label(axes[1, 1], "D")
    heatmap(axes[1, 1], c, "t1_rate", "p0", "k_p", fmt="{:.0f}", cmap="cividis")
    panel_label(axes[1, 2], "E")
    heatmap(axes[1, 2], c, TC, "p0", "k_p", star="min")
    return fig
