"""S5 Fig A-C: morphology of an elongated wound (initial aspect ratio 4, area pi 15^2 um^2) at
t = 6, 18 and 30 min for crawling (A, k_p = 0), mixed (B, k_p = 4) and purse-string (C,
k_p = 1000) closure: one replicate each, cells coloured by mode (grey bulk, red crawling, green
purse-string); the title gives the wound's second-moment aspect ratio AR_w at that frame. The
same field of view (um) in each row."""
from __future__ import annotations

import numpy as np

from ._common import MODE_NAMES, draw_tissue, new_figure, panel_label, point_has, point_reason, \
    select_point, unavailable, zoom_to_wound

ROWS = (("A", "C"), ("B", "M"), ("C", "PS"))


def plot(summary, fields=None):
    fields = fields or {}
    mo = fields.get("AC/morphology")
    n = 3 if mo is None or "snapshot" not in mo.dims else mo.sizes["snapshot"]
    fig, axes = new_figure(3, n, w=3.6, h=2.6)
    for r, (lab, mode) in enumerate(ROWS):
        panel_label(axes[r, 0], lab)
        d = select_point(mo, mode=mode)
        if not point_has(d, "poly_x"):
            for k in range(n):
                unavailable(axes[r, k], f"morphology ({mode})",
                            point_reason(mo, "AC/morphology", d, mode=mode))
            continue
        # the first frame's wound sets the row's view, so the shrinking wound is seen to scale
        zoom_to_wound(axes[r, 0], d, 0, margin=15.0)
        lims = axes[r, 0].get_xlim(), axes[r, 0].get_ylim()
        for k in range(n):
            ax = axes[r, k]
            draw_tissue(ax, d, k, traction=False, legend=(r == 0 and k == 0))
            ax.set_xlim(*lims[0])
            ax.set_ylim(*lims[1])
            ar = float(d["wound_aspect_ratio"].values[k]) if "wound_aspect_ratio" in d else np.nan
            ax.set_title(f"{MODE_NAMES[mode]}, t = {float(d['time'].values[k]):.0f} min, "
                         f"AR$_w$ = {ar:.1f}", fontsize=8)
    return fig
