"""S10 Fig A-F: tissue mechanical energy (A), mean cell shape index (B; band = 1 SD over
replicates of the per-frame mean), substrate strain energy (E) and focal-adhesion spring energy
(F) against time, T1 transitions on (black) and off (red), mean +- 1 SD over replicates; C, D:
the tissue just before closure with T1 transitions (C) and without (D; the jammed state), the
frame nearest 0.9 t_c (t_end if censored) of the median-t_c replicate, cells coloured by their
shape index q = P / sqrt(A) on one colour scale. With the default rigid-bond integrator the
adhesion energy is identically zero (docs/trajectory-format.md)."""
from __future__ import annotations

from ._common import LABELS, has, missing_reason, new_figure, panel_label, \
    point_has, point_reason, select_point, series_band, unavailable
from .s9 import draw_q, q_range

PANELS = (("A", "ts_tissue_energy", "tissue energy (fJ)"),
          ("B", "ts_mean_shape_index", "mean shape index q"),
          ("E", "ts_strain_energy", "substrate strain energy (fJ)"),
          ("F", "ts_adhesion_energy", "focal-adhesion energy (fJ)"))
SNAPSHOTS = (("C", True, "T1 on, before closure"), ("D", False, "T1 off, jammed"))


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(2, 3, w=4.4)
    ds = summary.get("AF")
    for ax, (lab, var, ylab) in zip(axes[:, :2].ravel(), PANELS):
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
    bc = fields.get("AF/before_closure")
    snaps = {on: select_point(bc, t1=on) for _, on, _ in SNAPSHOTS}
    vmin, vmax = q_range(list(snaps.values()))
    pc = None
    for ax, (lab, on, title) in zip(axes[:, 2], SNAPSHOTS):
        panel_label(ax, lab)
        d = snaps[on]
        if point_has(d, "poly_x"):
            pc = draw_q(ax, d, vmin, vmax, title)
        else:
            unavailable(ax, f"snapshot ({title})", point_reason(bc, "AF/before_closure", d, t1=on))
    if pc is not None:
        fig.colorbar(pc, ax=axes[:, 2], shrink=0.7, label=r"cell shape index $q = P/\sqrt{A}$")
    return fig
