"""S8 Fig: closure time (A, C) and time-averaged strain energy (B, D) over (v0, k_p) and
(p0, v0) at k_p = 4; replicate means; starred cell in A = fastest k_p at each v0."""
from __future__ import annotations

from ._common import TC, heatmap, new_figure, panel_label


def plot(summary, fields=None):
    fig, axes = new_figure(2, 2, w=4.4)
    ab, cd = summary.get("AB"), summary.get("CD")
    panel_label(axes[0, 0], "A")
    heatmap(axes[0, 0], ab, TC, "v0", "k_p", star="min")
    panel_label(axes[0, 1], "B")
    heatmap(axes[0, 1], ab, "mean_strain_energy", "v0", "k_p", log=True, fmt="{:.2g}")
    panel_label(axes[1, 0], "C")
    heatmap(axes[1, 0], cd, TC, "p0", "v0")
    panel_label(axes[1, 1], "D")
    heatmap(axes[1, 1], cd, "mean_strain_energy", "p0", "v0", log=True, fmt="{:.2g}")
    return fig
