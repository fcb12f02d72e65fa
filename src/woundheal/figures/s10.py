"""S10 Fig A-F (the paper's order, two panels a row: A B / C D / E F): tissue mechanical energy
(A), mean cell shape index (B; band = 1 SD over replicates of the per-frame mean), substrate
strain energy (E) and focal-adhesion spring energy (F) against time, T1 transitions on (black,
solid) and off (red, dashed, so that coinciding curves stay visible), mean +- 1 SD over
replicates; C, D: the tissue just before closure with T1 transitions (C) and without (D; the
jammed state), the frame nearest 0.9 t_c (t_end if censored) of the median-t_c replicate, cells
coloured by their shape index q = P / sqrt(A) on one colour scale. With the default rigid-bond
integrator the adhesion energy is identically zero (docs/trajectory-format.md); the panel says
so."""
from __future__ import annotations

import numpy as np

from ._common import LABELS, has, missing_reason, new_figure, no_data, note_handle, panel_label, \
    point_has, point_reason, rep_mean, select_point, series_band
from .s9 import draw_q, q_range

PANELS = (("A", "ts_tissue_energy", "tissue energy (fJ)"),
          ("B", "ts_mean_shape_index", "mean shape index q"),
          ("E", "ts_strain_energy", "substrate strain energy (fJ)"),
          ("F", "ts_adhesion_energy", "focal-adhesion energy (fJ)"))
SNAPSHOTS = (("C", True, "T1 on, before closure"), ("D", False, "T1 off, jammed"))
#: panel letter -> (row, column) in the paper's grid
GRID = {"A": (0, 0), "B": (0, 1), "C": (1, 0), "D": (1, 1), "E": (2, 0), "F": (2, 1)}


def energy_panel(ax, ds, var, ylab):
    if not has(ds, var):
        no_data(ax, ylab, missing_reason(ds, var))
        return
    have = [bool(v) for v in ds["t1"].values]
    for on, color, ls in ((True, "black", "-"), (False, "tab:red", "--")):
        if on in have:
            series_band(ax, ds[var].sel(t1=on), color, "T1 on" if on else "T1 off")
            if not on:
                ax.get_lines()[-1].set_linestyle(ls)
    ax.set_xlabel(LABELS["t"])
    ax.set_ylabel(ylab)
    notes = [f"T1 {'on' if on else 'off'}: not in this scale's grid" for on in (True, False)
             if on not in have]
    m = np.asarray(rep_mean(ds[var]).values, float)
    if np.isfinite(m).any() and np.nanmax(np.abs(m)) == 0:
        notes.append("zero at every time (rigid-bond adhesions store no spring energy)"
                     if var == "ts_adhesion_energy" else "zero at every time")
    ax.legend(handles=ax.get_legend_handles_labels()[0] + [note_handle(n) for n in notes],
              fontsize=7 if not notes else 6)


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(3, 2, w=4.6, h=3.3)
    ds = summary.get("AF")
    for lab, var, ylab in PANELS:
        ax = axes[GRID[lab]]
        panel_label(ax, lab)
        energy_panel(ax, ds, var, ylab)
    bc = fields.get("AF/before_closure")
    snaps = {on: select_point(bc, t1=on) for _, on, _ in SNAPSHOTS}
    vmin, vmax = q_range(list(snaps.values()))
    pc = None
    for lab, on, title in SNAPSHOTS:
        ax = axes[GRID[lab]]
        panel_label(ax, lab)
        d = snaps[on]
        if point_has(d, "poly_x"):
            pc = draw_q(ax, d, vmin, vmax, title)
        else:
            no_data(ax, f"snapshot ({title})", point_reason(bc, "AF/before_closure", d, t1=on))
    if pc is not None:
        fig.colorbar(pc, ax=axes[1, :], shrink=0.8, label=r"cell shape index $q = P/\sqrt{A}$")
    return fig
