"""S13 Fig A-C: velocity-velocity correlation C_vv(r) of cell-centroid velocities (no mean
subtraction, spec A30) against pair distance r (um) at t/t_c = 0.1 ... 0.9 (hue), replicate
means, for crawling (A), purse-string (B) and mixed (C) closure. Five cell diameters (about
56 um, C26) are marked."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ._common import MODE_NAMES, new_figure, panel_label, select_point, unavailable


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(1, 3, w=4.2)
    cv = fields.get("AC/cvv")
    cmap = plt.get_cmap("viridis")
    for k, mode in enumerate(("C", "PS", "M")):
        ax = axes[0, k]
        panel_label(ax, "ABC"[k])
        d = select_point(cv, mode=mode)
        if d is None or "C_vv" not in d:
            unavailable(ax, f"C_vv ({mode})", "fields AC/cvv not built")
            continue
        c = d["C_vv"]
        tt = c["t_over_tc"].values
        for i, g in enumerate(tt):
            y = c.sel(t_over_tc=g).values
            ok = np.isfinite(y)
            ax.plot(c["r"].values[ok], y[ok], color=cmap(i / max(1, len(tt) - 1)),
                    label=f"t/t$_c$ = {g:g}")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.axvline(56.0, color="0.6", lw=0.6, ls=":")
        ax.set_xlabel(r"pair distance $r$ ($\mu$m)")
        ax.set_ylabel(r"$C_{vv}(r)$")
        ax.set_title(MODE_NAMES[mode], fontsize=9)
        ax.legend(fontsize=6)
    return fig
