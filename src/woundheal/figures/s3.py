"""S3 Fig: orientation of the focal adhesions of leading-edge cells. A, B: density (1/deg) of
the axial angle psi in [0, 90] deg between each bond's force and the radial direction from the
wound centre c_w(t), pooled over replicates and frames in [0, t_c], for crawling cells (A; runs
with k_p = 0 and k_p = 4) and purse-string cells (B; k_p = 4 and k_p = 1000), the fraction
with psi < 45 deg in the legend (spec A41: junctions shared by a crawling and a purse-string
cell excluded). C-E: snapshots at t_c / 2 of the crawling (C), mixed (D) and purse-string (E)
wounds, cells coloured by mode, arrows the bond forces on the substrate (dark red crawling,
dark green purse-string cells; keyed with the modes in C), same arrow scale in C-E with a scale
arrow (forces above the 99th percentile drawn at its length)."""
from __future__ import annotations

import textwrap

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from ._common import MODE_NAMES, arrow_key, draw_tissue, field_reason, mode_handles, nice, no_data, \
    note_handle, num, panel_label, point_has, point_reason, select_point, snapshot_title, \
    zoom_to_wound

#: histogram panel -> (cell type in the field, runs pooled for it, colour per run's mode)
HIST = (("A", "crawling", ("C", "M")), ("B", "purse_string", ("M", "PS")))
RUN_COLORS = {"C": "tab:red", "M": "black", "PS": "tab:green"}
BOND_COLORS = {1: "darkred", 2: "darkgreen"}


def psi_histogram(ax, ba, cell_type, modes):
    drew, notes = False, []
    kind = cell_type.replace("_", "-")
    for mode in modes:
        d = select_point(ba, mode=mode)
        if not point_has(d, "P_psi"):
            notes.append(f"{MODE_NAMES[mode]} runs: " + point_reason(ba, "AE/bond_angles", d, mode=mode))
            continue
        p = d["P_psi"].sel(cell_type=cell_type)
        n = int(d["n_bonds"].sel(cell_type=cell_type))
        if n == 0:
            notes.append(f"{MODE_NAMES[mode]} runs: no bound {kind} leading-edge vertex")
            continue
        f45 = num(float(d["below45"].sel(cell_type=cell_type)))
        w = float(np.diff(p["psi"].values[:2])[0]) if p.sizes["psi"] > 1 else 10.0
        ax.step(np.r_[p["psi"].values - w / 2, p["psi"].values[-1] + w / 2],
                np.r_[p.values, p.values[-1]], where="post", color=RUN_COLORS[mode], lw=1.4,
                label=f"{MODE_NAMES[mode]} runs: n = {n}, " + r"$\psi<45°$" + f": {f45}")
        drew = True
    if not drew:
        no_data(ax, f"psi histogram ({kind} cells)",
                field_reason(ba, "AE/bond_angles") if ba is None else "; ".join(notes))
        return
    ax.axhline(1 / 90, color="0.6", lw=0.6, ls=":", label="uniform density (1/90 per deg)")
    ax.set_ylim(bottom=0)
    ax.set_xlim(0, 90)
    ax.set_xticks(range(0, 91, 15))
    ax.set_xlabel(r"bond angle to the radial direction $\psi$ (deg)")
    ax.set_ylabel(r"probability density (deg$^{-1}$)")
    ax.set_title(f"{kind} leading-edge cells", fontsize=9)
    ax.legend(handles=ax.get_legend_handles_labels()[0] + [note_handle(textwrap.fill(t, 60)) for t in notes],
              fontsize=6)


def plot(summary, fields=None):
    fields = fields or {}
    fig = plt.figure(figsize=(13.0, 8.4), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=[1.0, 1.1])
    hax = top.subplots(1, 2, squeeze=False)[0]
    ba = fields.get("AE/bond_angles")
    for ax, (lab, ct, modes) in zip(hax, HIST):
        panel_label(ax, lab)
        psi_histogram(ax, ba, ct, modes)
    sax = bottom.subplots(1, 3, squeeze=False)[0]
    sn = fields.get("AE/adhesion_snapshot")
    snaps = {m: select_point(sn, mode=m) for m in ("C", "M", "PS")}
    forces = [np.hypot(d["bond_fx"].values, d["bond_fy"].values) for d in snaps.values()
              if point_has(d, "bond_fx")]
    forces = np.concatenate(forces) if forces else np.zeros(0)
    forces = forces[np.isfinite(forces)]
    # one arrow scale for C-E: a round force near the 95th percentile is drawn 4 um long; the few
    # bonds above the 99th percentile are drawn at that length so that they do not cross the wound
    ref = nice(np.percentile(forces, 95)) if forces.size else 0.0
    scale = ref / 4.0 if ref > 0 else None
    cap = float(np.percentile(forces, 99)) if forces.size else np.inf
    legend_done = False
    for ax, lab, mode in zip(sax, "CDE", ("C", "M", "PS")):
        panel_label(ax, lab)
        d = snaps[mode]
        if not point_has(d, "poly_x"):
            no_data(ax, f"adhesion snapshot ({mode})",
                    point_reason(sn, "AE/adhesion_snapshot", d, mode=mode))
            continue
        draw_tissue(ax, d, 0, traction=False, legend=False)
        q = None
        if point_has(d, "bond_fx"):
            bm = np.asarray(d["bond_mode"].values, float)
            fx, fy = d["bond_fx"].values, d["bond_fy"].values
            with np.errstate(all="ignore"):
                shrink = np.minimum(1.0, cap / np.hypot(fx, fy))
            for m, col in BOND_COLORS.items():
                k = (bm == m) & np.isfinite(shrink)
                if k.any():
                    q = ax.quiver(d["bond_x"].values[k], d["bond_y"].values[k], (fx * shrink)[k],
                                  (fy * shrink)[k], color=col, angles="xy", scale_units="xy",
                                  scale=scale, width=0.004)
        zoom_to_wound(ax, d, 0, margin=8.0)
        ax.set_title(snapshot_title(d, 0, f"{MODE_NAMES[mode]}, $t_c$/2: "), fontsize=9)
        if q is not None and ref > 0:
            arrow_key(ax, q, ref, "nN")
        if not legend_done:
            handles = mode_handles() + [
                Line2D([], [], color=c, marker=r"$\rightarrow$", ms=10, ls="none",
                       label=f"bond force, {('crawling', 'purse-string')[m - 1]} cell")
                for m, c in BOND_COLORS.items()]
            ax.legend(handles=handles, fontsize=6, loc="lower left", framealpha=0.85)
            legend_done = True
    return fig
