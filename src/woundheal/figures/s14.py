"""S14 Fig: closure time against the cell count N (A, k_p = 4, R = 15 um) and the substrate
node density (B); mean +- SEM over replicates; a point with a censored run is marked 'c'
(keyed in the legend), and a panel whose runs were all censored says so."""
from __future__ import annotations

from ._common import TC, lines, new_figure, panel_label


def plot(summary, fields=None):
    fig, axes = new_figure(1, 2, w=4.2)
    panel_label(axes[0, 0], "A")
    lines(axes[0, 0], summary.get("A"), TC, "N", what="closure time over the cell count")
    panel_label(axes[0, 1], "B")
    lines(axes[0, 1], summary.get("B"), TC, "rho", what="closure time over the node density")
    return fig
