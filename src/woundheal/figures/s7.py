"""S7 Fig B: closure time against the curvature-sensing threshold kappa* on the right-most
concave shape (mean +- SEM); dashed lines: crawling (red), purse-string (green) and stochastic
mixed (black) on the same shape."""
from __future__ import annotations

from ._common import LABELS, MODE_COLORS, MODE_NAMES, TC, has, missing_reason, new_figure, \
    panel_label, rep_err, rep_mean, unavailable


def plot(summary, fields=None):
    fig, axes = new_figure(1, 1, w=4.8, h=3.6)
    ax = axes[0, 0]
    panel_label(ax, "B")
    b, bm = summary.get("B"), summary.get("B_modes")
    if not has(b, TC):
        unavailable(ax, "t_c over kappa*", missing_reason(b, TC))
        return fig
    m, s = rep_mean(b[TC]), rep_err(b[TC])
    ax.errorbar(m["kappa_star"].values, m.values, s.values, color=MODE_COLORS["CS"], marker="o",
                ms=4, capsize=2, label=MODE_NAMES["CS"])
    if has(bm, TC):
        mm = rep_mean(bm[TC])
        for mode in mm["mode"].values:
            ax.axhline(float(mm.sel(mode=mode)), color=MODE_COLORS.get(str(mode)), ls="--", lw=1,
                       label=MODE_NAMES.get(str(mode), str(mode)))
    ax.set_xlabel(LABELS["kappa_star"])
    ax.set_ylabel(LABELS[TC])
    ax.legend(fontsize=7)
    return fig
