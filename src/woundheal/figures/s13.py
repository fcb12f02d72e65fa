"""S13 Fig A-C: velocity-velocity correlation C_vv(r) of cell-centroid velocities (no mean
subtraction, spec A30) against pair distance r (um) at t/t_c = 0.1 ... 0.9 (hue), replicate
means, for crawling (A), purse-string (B) and mixed (C) closure. Five cell diameters (about
56 um, C26) are marked (dotted, in the legend). A time without a frame in its window is listed
as such; a mode without any says why."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ._common import MODE_NAMES, new_figure, no_data, note_handle, panel_label, point_reason, \
    select_point

#: half-width of the window of frames around each t/t_c (woundheal.observables.velocity_correlation)
HALF_WINDOW = 0.05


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
            no_data(ax, f"C_vv of {MODE_NAMES[mode]}", point_reason(cv, "AC/cvv", d, mode=mode))
            continue
        c = d["C_vv"]
        tt = c["t_over_tc"].values
        empty = []
        for i, g in enumerate(tt):
            y = c.sel(t_over_tc=g).values
            ok = np.isfinite(y)
            if not ok.any():
                empty.append(f"{g:g}")
                continue
            ax.plot(c["r"].values[ok], y[ok], color=cmap(i / max(1, len(tt) - 1)),
                    label=f"t/t$_c$ = {g:g}")
        if len(empty) == len(tt):
            no_data(ax, f"C_vv of {MODE_NAMES[mode]}",
                    f"no recorded frame falls within +-{HALF_WINDOW:g} t_c of any of t/t_c = "
                    f"{', '.join(empty)} (too few frames for the run's length; censored runs use "
                    "t_end for t_c)")
            continue
        ax.axhline(0, color="0.6", lw=0.6)
        ax.axvline(56.0, color="0.6", lw=0.6, ls=":", label=r"5 cell diameters (56 $\mu$m)")
        ax.set_xlabel(r"pair distance $r$ ($\mu$m)")
        ax.set_ylabel(r"$C_{vv}(r)$")
        ax.set_title(MODE_NAMES[mode], fontsize=9)
        handles = ax.get_legend_handles_labels()[0]
        if empty:
            handles.append(note_handle(f"t/t$_c$ = {', '.join(empty)}: no frame in the window"))
        ax.legend(handles=handles, fontsize=6)
    return fig
