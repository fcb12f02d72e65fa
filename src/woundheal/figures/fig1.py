"""Fig 1 (the paper's grid: A, B schematics, then C; D-G below): C, tissue snapshots of the
default mixed wound (k_p = 4) at 15, 33 and 64 min (the replicate with the median closure time;
a shorter run shows the same fractions of its own length, the paper's time under each title),
cells coloured by mode with a colour key, traction arrows (cell on substrate) on one scale with
a scale arrow; D-F, kymographs over time and distance from the wound centre of the bin-mean
radial velocity v_r, |v_theta| (um/hr) and radial traction T_r (Pa), replicate means; G, wound
area A(t)/A(0) on a log scale for k_p = 0 (C), 4 (M) and 1000 (PS), mean +- SD over
replicates; G inset, purse-string coverage of the wound perimeter against time over the k_p
grid. A and B (model schematics) are not drawn."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ._common import LABELS, MODE_COLORS, draw_tissue, has, kp_label, kymograph, \
    missing_reason, mode_of_kp, no_data, not_drawn, note_handle, panel_label, rep_mean, \
    series_band, time_text, traction_floor, traction_ref

#: the k_p of panel G (C, M, PS)
G_KP = (0.0, 4.0, 1000.0)


def snapshots_row(axes, snap):
    """Fig 1C: the snapshots at distinct frames, one traction scale, a colour key in the first."""
    if snap is None or "snapshot" not in snap.dims or "poly_x" not in snap:
        why = "fields CF/snapshots not built" if snap is None else \
            str(snap.attrs.get("missing", "")) or "no usable replicate"
        for ax in axes:
            no_data(ax, "snapshot", why)
        return
    ref, floor = traction_ref(snap), traction_floor(snap)
    seen = {}
    for k, ax in enumerate(axes):
        if k >= snap.sizes["snapshot"]:
            no_data(ax, "snapshot", f"the fields hold {snap.sizes['snapshot']} snapshots only")
            continue
        t = float(snap["time"].values[k])
        if t in seen:  # fields built before the snapshots were made distinct, or a 1-2 frame run
            no_data(ax, "snapshot", f"the run has no further frame: t = {time_text(t)} min is "
                                    f"shown in panel {seen[t] + 1} already")
            continue
        seen[t] = k
        draw_tissue(ax, snap, k, t_ref=ref, t_floor=floor, legend=(k == 0))


def area_panel(ax, g):
    """Fig 1G: log A(t)/A(0) per mode, +-1 SD bands; modes missing from the grid are listed."""
    if not has(g, "ts_area_fraction"):
        no_data(ax, "wound area A(t)", missing_reason(g, "ts_area_fraction"))
        return False
    kps = [float(v) for v in g["k_p"].values]
    for kp in kps:
        mode = mode_of_kp(kp)
        series_band(ax, g["ts_area_fraction"].sel(k_p=kp), MODE_COLORS.get(mode, "0.5"),
                    f"{kp:g} ({mode_of_kp(kp) or kp_label(kp)})", logy=True)
    ax.set_ylim(0.008, 1.2)
    ax.axhline(0.01, color="0.6", lw=0.6, ls=":", label="1 % closure threshold")
    ax.set_xlabel(LABELS["t"])
    ax.set_ylabel(r"wound area $A/A_0$")
    handles = ax.get_legend_handles_labels()[0]
    handles.append(plt.Rectangle((0, 0), 1, 1, color="0.5", alpha=0.2, lw=0, label=r"$\pm$1 SD"))
    handles += [note_handle(f"{kp:g} ({mode_of_kp(kp)}): not in grid") for kp in G_KP if kp not in kps]
    # beside the panel: inside, it would hide either the curves or the inset
    ax.legend(handles=handles, fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              title=LABELS["k_p"], title_fontsize=6, borderaxespad=0.0)
    return True


def coverage_inset(ax, gi):
    """Fig 1G inset: % of the wound perimeter covered by purse-string over the k_p grid, with a
    categorical colour key of k_p beside it."""
    axi = ax.inset_axes([0.22, 0.08, 0.5, 0.4])
    if not has(gi, "ts_purse_string_fraction"):
        no_data(axi, "PS coverage", missing_reason(gi, "ts_purse_string_fraction"))
        return axi
    from matplotlib.colors import BoundaryNorm, ListedColormap

    kps = [float(v) for v in gi["k_p"].values]
    cmap = plt.get_cmap("viridis")
    cols = [cmap(i / max(1, len(kps) - 1)) for i in range(len(kps))]
    for kp, c in zip(kps, cols):
        m = rep_mean(gi["ts_purse_string_fraction"].sel(k_p=kp))
        ok = np.isfinite(m.values)
        axi.plot(m["t"].values[ok], 100 * m.values[ok], color=c, lw=1)
    axi.set_ylim(-3, 103)
    axi.set_xlabel(LABELS["t"], fontsize=6, labelpad=1)
    axi.set_ylabel("perimeter\ncovered by PS (%)", fontsize=6, labelpad=1)
    axi.tick_params(labelsize=5, pad=1)
    axi.patch.set_alpha(0.9)
    sm = plt.cm.ScalarMappable(cmap=ListedColormap(cols),
                               norm=BoundaryNorm(np.arange(len(kps) + 1) - 0.5, len(kps)))
    cax = axi.inset_axes([1.04, 0.0, 0.06, 1.0])
    cb = ax.figure.colorbar(sm, cax=cax, ticks=range(len(kps)))
    cb.ax.set_yticklabels([kp_label(k) for k in kps], fontsize=5)
    cb.ax.set_title(r"$k_p$", fontsize=6, pad=2)
    return axi


def plot(summary, fields=None):
    fields = fields or {}
    fig = plt.figure(figsize=(17.0, 8.6), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=[1.05, 1.0])
    tax = top.subplots(1, 4, width_ratios=[0.5, 1, 1, 1])
    not_drawn(tax[0], "A-B", "the model's forces and elements, and the self-propulsion and "
                             "polarity of a cell")
    panel_label(tax[1], "C")
    snapshots_row(tax[1:], fields.get("CF/snapshots"))

    bax = bottom.subplots(1, 4, width_ratios=[1, 1, 1, 1.25])
    ky = fields.get("CF/kymographs")
    for k, (var, t, lab, sym) in enumerate([
            ("v_r", "time", r"$v_r$ ($\mu$m hr$^{-1}$)", True),
            ("abs_v_theta", "time", r"$|v_\theta|$ ($\mu$m hr$^{-1}$)", False),
            ("T_r", "substrate_time", r"$T_r$ (Pa)", True)]):
        ax = bax[k]
        panel_label(ax, "DEF"[k])
        if ky is not None and var in ky:
            kymograph(ax, ky[var], time=t, label=lab, symmetric=sym,
                      cmap="RdBu_r" if sym else "viridis")
        else:
            no_data(ax, lab, "fields CF/kymographs not built" if ky is None else
                    str(ky.attrs.get("missing", "")) or f"no {var} in fields CF/kymographs")
    ax = bax[3]
    panel_label(ax, "G")
    if area_panel(ax, summary.get("G")):
        coverage_inset(ax, summary.get("G_inset"))
    return fig
