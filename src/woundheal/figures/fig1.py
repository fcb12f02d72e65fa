"""Fig 1G: wound area A(t)/A(0) on a log scale for k_p = 0 (C), 4 (M) and 1000 (PS), mean +- SD
over replicates; inset: purse-string coverage of the wound perimeter against time over the k_p
grid. Panels C-F (snapshots, kymographs) need trajectories and are not drawn yet."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ._common import LABELS, MODE_COLORS, has, kp_label, mode_of_kp, new_figure, panel_label, \
    rep_mean, series_band, unavailable


def plot(summary, runs=None):
    fig, axes = new_figure(1, 2, w=4.6, h=3.6)
    ax, axi = axes[0]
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
