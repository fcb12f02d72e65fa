"""S7 Fig (A, the curvature-sensing schematic, is not drawn) B: closure time against the
curvature-sensing threshold kappa* on the right-most concave shape (mean +- SEM); dashed lines:
crawling (red), purse-string (green) and stochastic mixed (black) on the same shape; censored
points marked 'c' (keyed in the legend)."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ._common import LABELS, MODE_COLORS, MODE_NAMES, TC, all_censored, censoring, has, \
    mark_handles, missing_reason, no_data, not_drawn, note_handle, panel_label, rep_err, rep_mean


def plot(summary, fields=None):
    fig, axes = plt.subplots(1, 2, figsize=(7.6, 3.6), width_ratios=[0.55, 1], squeeze=False,
                             layout="constrained")
    not_drawn(axes[0, 0], "A", "purse-string on wound edges with curvature above $\\kappa^*$, "
                             "crawling below")
    ax = axes[0, 1]
    panel_label(ax, "B")
    b, bm = summary.get("B"), summary.get("B_modes")
    if not has(b, TC) or all_censored(b, TC):
        no_data(ax, "closure time over $\\kappa^*$", all_censored(b, TC) or missing_reason(b, TC))
        return fig
    m, e = rep_mean(b[TC]), rep_err(b[TC])
    ax.errorbar(m["kappa_star"].values, m.values, e.values, color=MODE_COLORS["CS"], marker="o",
                ms=4, capsize=2, label=MODE_NAMES["CS"])
    marks = set()
    if "censored" in b:
        cen = (b["censored"].fillna(0) > 0).any([d for d in b["censored"].dims if d != "kappa_star"])
        for xv, yv, c in zip(m["kappa_star"].values, m.values, np.asarray(cen.values)):
            if c:
                ax.annotate("c", (xv, yv), textcoords="offset points", xytext=(3, -9), fontsize=6,
                            color="r")
                marks.add("c")
    notes = []
    if has(bm, TC):
        have = [str(v) for v in bm["mode"].values]
        mm = rep_mean(bm[TC])
        for mode in ("C", "PS", "M"):
            if mode not in have:
                notes.append(f"{MODE_NAMES[mode]}: not in this scale's grid")
                continue
            cen = "censored" in bm and bool((bm["censored"].sel(mode=mode).fillna(0) > 0).any())
            ax.axhline(float(mm.sel(mode=mode)), color=MODE_COLORS[mode], ls="--", lw=1,
                       label=MODE_NAMES[mode] + (" (censored: t_max)" if cen else ""))
    else:
        notes.append(f"dashed C, PS, M lines: {missing_reason(bm, TC)}")
    ax.set_xlabel(LABELS["kappa_star"])
    ax.set_ylabel(LABELS[TC])
    tmax = censoring(b, TC)[2]
    handles = ax.get_legend_handles_labels()[0] + mark_handles(marks, tmax)
    ax.legend(handles=handles + [note_handle(t) for t in notes], fontsize=6)
    return fig
