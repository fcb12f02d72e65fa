"""S2 Fig A-F. A: grid-method traction (Pa, cell on substrate) around the mixed wound
(k_p = 4) at t = 5, 30 and 60 min, magnitude as colour with arrows, cell outlines; B: kymograph
of the tangential traction T_theta for the mixed mode; C, D: kymographs of the radial (T_r,
outward > 0) and tangential traction for crawling (k_p = 0) and purse-string (k_p = 1000); the
kymographs are over time (min) and distance from the wound centre (um), replicate means.
E: total substrate strain energy SE(t) per mode (mean +- SD over replicates); F: closure time
against purse-string tension gamma_ps (green, bottom axis) and protrusion force f_p (red, top
axis) at k_p = 4, mean +- SEM."""
from __future__ import annotations

import numpy as np

from ._common import LABELS, MODE_COLORS, MODE_NAMES, TC, cell_outlines, has, \
    kymograph, missing_reason, new_figure, panel_label, point_has, point_reason, rep_err, rep_mean, \
    select_point, series_band, unavailable, zoom_to_wound

T_LABELS = {"T_r": r"$T_r$ (Pa)", "T_theta": r"$T_\theta$ (Pa)"}


def traction_map(ax, snap, s, vmax=None, arrow_ref=None, arrow_every=3):
    """|T| (Pa) of snapshot ``s`` as colour, with arrows every ``arrow_every`` stored grid
    points (``arrow_ref`` Pa drawn as long as their spacing) and the cell outlines; returns the
    mesh (for a colour bar)."""
    gx, gy = snap["grid_x"].values, snap["grid_y"].values
    tx, ty = snap["Tx"].values[s], snap["Ty"].values[s]
    mag = np.hypot(tx, ty)
    m = ax.pcolormesh(gx, gy, mag, cmap="magma", shading="nearest", vmin=0, vmax=vmax,
                      rasterized=True)
    cell_outlines(ax, snap, s, color="0.85", lw=0.3)
    sl = slice(None, None, arrow_every)
    X, Y = np.meshgrid(gx[sl], gy[sl])
    spacing = arrow_every * float(np.median(np.diff(gx))) if gx.size > 1 else 1.0
    scale = (arrow_ref or vmax or np.nanmax(mag) or 1.0) / spacing
    ax.quiver(X, Y, tx[sl, sl], ty[sl, sl], color="c", angles="xy", scale_units="xy", scale=scale,
              width=0.003)
    zoom_to_wound(ax, snap, s, margin=20.0)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(f"mixed, t = {float(snap['time'].values[s]):.0f} min", fontsize=9)
    return m


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(2, 5, w=3.9, h=3.5)
    tm = fields.get("AD/traction_maps")
    snap = select_point(tm, mode="M")
    if point_has(snap, "Tx"):
        mag = np.hypot(snap["Tx"].values, snap["Ty"].values)
        vmax = float(np.nanpercentile(mag, 99.5))
        # one arrow scale in the three maps: the 95th-percentile |T| spans the arrow spacing
        ref = float(np.nanpercentile(mag, 95))
        for k in range(3):
            m = traction_map(axes[0, k], snap, k, vmax=vmax if vmax > 0 else None,
                             arrow_ref=ref if ref > 0 else None)
        fig.colorbar(m, ax=axes[0, :3], shrink=0.85, label=r"traction $|T|$ (Pa)")
    else:
        for k in range(3):
            unavailable(axes[0, k], "traction map (M)", point_reason(tm, "AD/traction_maps", snap, mode="M"))
    panel_label(axes[0, 0], "A")
    ky = fields.get("AD/traction_kymographs")
    for ax, lab, mode, var in ((axes[0, 3], "B", "M", "T_theta"),
                               (axes[1, 0], "C", "C", "T_r"), (axes[1, 1], None, "C", "T_theta"),
                               (axes[1, 2], "D", "PS", "T_r"), (axes[1, 3], None, "PS", "T_theta")):
        if lab:
            panel_label(ax, lab)
        d = select_point(ky, mode=mode)
        if point_has(d, var):
            kymograph(ax, d[var], time="substrate_time", label=T_LABELS[var])
            ax.set_title(MODE_NAMES[mode], fontsize=9)
        else:
            unavailable(ax, f"{T_LABELS[var]} kymograph ({mode})",
                        point_reason(ky, "AD/traction_kymographs", d, mode=mode))
    ax = axes[0, 4]
    panel_label(ax, "E")
    e = summary.get("E")
    if has(e, "ts_strain_energy"):
        for m in e["mode"].values:
            series_band(ax, e["ts_strain_energy"].sel(mode=m), MODE_COLORS.get(str(m)),
                        MODE_NAMES.get(str(m), str(m)))
        ax.set_xlabel(LABELS["t"])
        ax.set_ylabel("strain energy SE (fJ)")
        ax.legend(fontsize=7)
    else:
        unavailable(ax, "SE(t)", missing_reason(e, "ts_strain_energy"))
    ax = axes[1, 4]
    panel_label(ax, "F")
    g, f = summary.get("F_gamma_ps"), summary.get("F_f_p")
    drew = False
    if has(g, TC):
        m, s = rep_mean(g[TC]), rep_err(g[TC])
        ax.errorbar(m["gamma_ps"].values, m.values, s.values, color="tab:green", marker="o", ms=4,
                    capsize=2, label=r"$\gamma_{ps}$")
        ax.set_xlabel(LABELS["gamma_ps"], color="tab:green")
        ax.set_ylabel(LABELS[TC])
        drew = True
    if has(f, TC):
        top = ax.twiny()
        m, s = rep_mean(f[TC]), rep_err(f[TC])
        top.errorbar(m["f_p"].values, m.values, s.values, color="tab:red", marker="s", ms=4,
                     capsize=2, label=r"$f_p$")
        top.set_xlabel(LABELS["f_p"], color="tab:red")
        drew = True
    if not drew:
        unavailable(ax, "t_c against gamma_ps, f_p", missing_reason(g, TC))
    return fig
