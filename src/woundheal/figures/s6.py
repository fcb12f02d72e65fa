"""S6 Fig A-D: temporal mean of the spatially averaged traction magnitude |T| under the tissue
over (A) E_s x k_p (Fig 3A runs), (B) R x k_p (Fig 2A), (C) AR x k_p (Fig 2C), (D) p0 x k_p
(Fig 4C); replicate means."""
from __future__ import annotations

from ._common import heatmap, new_figure, panel_label

PANELS = (("A", "E_s"), ("B", "R"), ("C", "AR"), ("D", "p0"))


def plot(summary, fields=None):
    fig, axes = new_figure(2, 2, w=4.4)
    for ax, (name, row) in zip(axes.ravel(), PANELS):
        panel_label(ax, name)
        heatmap(ax, summary.get(name), "mean_traction_magnitude", row, "k_p", fmt="{:.0f}",
                cmap="inferno")
    return fig
