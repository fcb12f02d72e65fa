"""Fig 1: C, tissue snapshots of the default mixed wound (k_p = 4) at 15, 33 and 64 min (the
replicate with the median closure time), cells coloured by mode, traction arrows (cell on
substrate); D-F, kymographs over time and distance from the wound centre of the bin-mean
radial velocity v_r, |v_theta| (um/hr) and radial traction T_r (Pa), replicate means; G, wound
area A(t)/A(0) on a log scale for k_p = 0 (C), 4 (M) and 1000 (PS), mean +- SD over replicates;
G inset, purse-string coverage of the wound perimeter against time over the k_p grid."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ._common import LABELS, MODE_COLORS, draw_tissue, has, kp_label, kymograph, mode_of_kp, \
    new_figure, panel_label, rep_mean, series_band, unavailable


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(3, 3, w=4.2, h=3.6)
    snap = fields.get("CF/snapshots")
    for k in range(3):
        ax = axes[0, k]
        if k == 0:
            panel_label(ax, "C")
        if snap is not None and k < snap.sizes["snapshot"]:
            draw_tissue(ax, snap, k, legend=(k == 0))
        else:
            unavailable(ax, "snapshot", "fields CF/snapshots not built")
    ky = fields.get("CF/kymographs")
    for k, (var, t, lab, sym) in enumerate([
            ("v_r", "time", r"$v_r$ ($\mu$m hr$^{-1}$)", True),
            ("abs_v_theta", "time", r"$|v_\theta|$ ($\mu$m hr$^{-1}$)", False),
            ("T_r", "substrate_time", r"$T_r$ (Pa)", True)]):
        ax = axes[1, k]
        panel_label(ax, "DEF"[k])
        if ky is not None and var in ky:
            kymograph(ax, ky[var], time=t, label=lab, symmetric=sym,
                      cmap="RdBu_r" if sym else "viridis")
        else:
            unavailable(ax, lab, "fields CF/kymographs not built")
    axes[2, 2].set_axis_off()
    ax, axi = axes[2, 0], axes[2, 1]
    g = summary.get("G")
    panel_label(ax, "G")
    if has(g, "ts_area_fraction"):
        for kp in g["k_p"].values:
            mode = mode_of_kp(kp)
            series_band(ax, g["ts_area_fraction"].sel(k_p=kp), MODE_COLORS.get(mode, "0.5"),
                        f"$k_p$ = {kp:g} hr$^{{-1}}$ ({kp_label(kp)})", logy=True)
        ax.set_ylim(0.008, 1.2)
        ax.axhline(0.01, color="0.6", lw=0.6, ls=":")
        ax.set_xlabel(LABELS["t"])
        ax.set_ylabel(r"wound area $A/A_0$")
        ax.legend(fontsize=7)
    else:
        unavailable(ax, "A(t)", "sweep G missing")
    gi = summary.get("G_inset")
    panel_label(axi, "G inset")
    if has(gi, "ts_purse_string_fraction"):
        cmap = plt.get_cmap("viridis")
        kps = gi["k_p"].values
        for i, kp in enumerate(kps):
            m = rep_mean(gi["ts_purse_string_fraction"].sel(k_p=kp))
            ok = np.isfinite(m.values)
            axi.plot(m["t"].values[ok], 100 * m.values[ok], color=cmap(i / max(1, len(kps) - 1)),
                     label=kp_label(kp))
        axi.set_xlabel(LABELS["t"])
        axi.set_ylabel("perimeter covered by PS (%)")
        axi.set_ylim(-3, 103)
        axi.legend(fontsize=7, title=LABELS["k_p"], title_fontsize=7, ncol=2)
    else:
        unavailable(axi, "PS coverage", "sweep G_inset missing")
    return fig
