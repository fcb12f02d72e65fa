"""S5 Fig A-C: morphology of an elongated wound (initial aspect ratio 4, area pi 15^2 um^2) at
t = 6, 18 and 30 min (a shorter run: the same fractions of its length, distinct frames, the
paper's time under each title) for crawling (A, k_p = 0), mixed (B, k_p = 4) and purse-string (C,
k_p = 1000) closure: one replicate each, cells coloured by mode (grey bulk, red crawling, green
purse-string); the title gives the wound's second-moment aspect ratio AR_w at that frame. The
same field of view (um) in each row."""
from __future__ import annotations

import numpy as np

from ._common import MODE_NAMES, draw_tissue, mode_handles, new_figure, no_data, num, \
    panel_label, point_has, point_reason, select_point, snapshot_title, time_text, zoom_to_wound

ROWS = (("A", "C"), ("B", "M"), ("C", "PS"))


def plot(summary, fields=None):
    fields = fields or {}
    mo = fields.get("AC/morphology")
    n = 3 if mo is None or "snapshot" not in mo.dims else mo.sizes["snapshot"]
    fig, axes = new_figure(3, n, w=3.6, h=2.6)
    legend_done = False
    for r, (lab, mode) in enumerate(ROWS):
        panel_label(axes[r, 0], lab)
        d = select_point(mo, mode=mode)
        if not point_has(d, "poly_x"):
            why = point_reason(mo, "AC/morphology", d, mode=mode)
            for k in range(n):
                no_data(axes[r, k], f"{MODE_NAMES[mode]} morphology", why)
            continue
        # the first frame's wound sets the row's view, so the shrinking wound is seen to scale
        zoom_to_wound(axes[r, 0], d, 0, margin=15.0)
        lims = axes[r, 0].get_xlim(), axes[r, 0].get_ylim()
        seen = {}
        for k in range(n):
            ax = axes[r, k]
            t = float(d["time"].values[k])
            if t in seen:
                no_data(ax, "snapshot", f"the run has no further frame: t = {time_text(t)} min is "
                                        f"shown in column {seen[t] + 1} already")
                continue
            seen[t] = k
            draw_tissue(ax, d, k, traction=False, legend=False, title=False)
            ax.set_xlim(*lims[0])
            ax.set_ylim(*lims[1])
            ar = float(d["wound_aspect_ratio"].values[k]) if "wound_aspect_ratio" in d else np.nan
            ar = "AR$_w$ = " + num(ar, "{:.1f}", "undefined (wound closed)")
            ax.set_title(snapshot_title(d, k, f"{MODE_NAMES[mode]}, ").replace(" min", f" min, {ar}", 1),
                         fontsize=8)
            if not legend_done:
                ax.legend(handles=mode_handles(), fontsize=6, loc="lower left", framealpha=0.8)
                legend_done = True
    return fig
