"""S10 Fig A, B, E, F: tissue mechanical energy (A), mean cell shape index (B; band = 1 SD
over replicates of the per-frame mean), substrate strain energy (E) and focal-adhesion spring
energy (F) against time, T1 transitions on (black) and off (red); mean +- 1 SD over replicates.
C and D (snapshots) need trajectories and are not drawn yet. With the default rigid-bond
integrator the adhesion energy is identically zero (docs/trajectory-format.md)."""
from __future__ import annotations

from ._common import LABELS, has, missing_reason, new_figure, panel_label, series_band, unavailable

PANELS = (("A", "ts_tissue_energy", "tissue energy (fJ)"),
          ("B", "ts_mean_shape_index", "mean shape index q"),
          ("E", "ts_strain_energy", "substrate strain energy (fJ)"),
          ("F", "ts_adhesion_energy", "focal-adhesion energy (fJ)"))


def plot(summary, fields=None):
    fig, axes = new_figure(2, 2, w=4.4)
    ds = summary.get("AF")
    for ax, (lab, var, ylab) in zip(axes.ravel(), PANELS):
        panel_label(ax, lab)
        if not has(ds, var):
            unavailable(ax, ylab, missing_reason(ds, var))
            continue
        for on, color in ((True, "black"), (False, "tab:red")):
            if on in list(ds["t1"].values):
                series_band(ax, ds[var].sel(t1=on), color, "T1 on" if on else "T1 off")
        ax.set_xlabel(LABELS["t"])
        ax.set_ylabel(ylab)
        ax.legend(fontsize=7)
    return fig
