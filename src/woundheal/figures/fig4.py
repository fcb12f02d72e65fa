"""Fig 4 C-E: heat maps over (p0, k_p) of guidance G (C), the T1 rate in the whole tissue (D,
events per hr over [0, t_c]) and closure time (E, starred fastest k_p per p0). A and B
(velocity fields, P(theta)) need trajectories and are not drawn yet."""
from __future__ import annotations

from ._common import TC, heatmap, new_figure, panel_label


def plot(summary, runs=None):
    fig, axes = new_figure(1, 3, w=4.4)
    c = summary.get("CDE")
    panel_label(axes[0, 0], "C")
    heatmap(axes[0, 0], c, "guidance", "p0", "k_p", fmt="{:.2f}", cmap="magma")
    panel_label(axes[0, 1], "D")
    heatmap(axes[0, 1], c, "t1_rate", "p0", "k_p", fmt="{:.0f}", cmap="cividis")
    panel_label(axes[0, 2], "E")
    heatmap(axes[0, 2], c, TC, "p0", "k_p", star="min")
    return fig
