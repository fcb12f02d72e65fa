"""S2 Fig A-F. A: grid-method traction (Pa, cell on substrate) around the mixed wound
(k_p = 4) at t = 5, 30 and 60 min (a shorter run: the same fractions of its length, distinct
frames), magnitude as colour with arrows on one scale (scale arrow), cell outlines; B: kymograph
of the tangential traction T_theta for the mixed mode; C, D: kymographs of the radial (T_r,
outward > 0) and tangential traction for crawling (k_p = 0) and purse-string (k_p = 1000); the
kymographs are over time (min) and distance from the wound centre (um), replicate means.
E: total substrate strain energy SE(t) per mode (mean +- SD over replicates); F: closure time
against purse-string tension gamma_ps (green, bottom axis) and protrusion force f_p (red, top
axis) at k_p = 4, mean +- SEM, censored points marked 'c' (keyed in the legend)."""
from __future__ import annotations

import numpy as np

from ._common import LABELS, MODE_COLORS, MODE_NAMES, NAMES, TC, all_censored, arrow_key, \
    cell_outlines, censoring, has, kymograph, mark_handles, missing_reason, new_figure, nice, \
    no_data, note_handle, panel_label, point_has, point_reason, rep_err, rep_mean, select_point, \
    series_band, snapshot_title, zoom_to_wound

T_LABELS = {"T_r": r"$T_r$ (Pa)", "T_theta": r"$T_\theta$ (Pa)"}


def traction_map(ax, snap, s, vmax=None, arrow_ref=None, arrow_every=3):
    """|T| (Pa) of snapshot ``s`` as colour, with arrows every ``arrow_every`` stored grid
    points (``arrow_ref`` Pa drawn as long as their spacing, shown by a scale arrow) and the
    cell outlines; returns the mesh (for a colour bar)."""
    gx, gy = snap["grid_x"].values, snap["grid_y"].values
    tx, ty = snap["Tx"].values[s], snap["Ty"].values[s]
    mag = np.hypot(tx, ty)
    m = ax.pcolormesh(gx, gy, mag, cmap="magma", shading="nearest", vmin=0, vmax=vmax,
                      rasterized=True)
    cell_outlines(ax, snap, s, color="0.85", lw=0.3)
    sl = slice(None, None, arrow_every)
    X, Y = np.meshgrid(gx[sl], gy[sl])
    spacing = arrow_every * float(np.median(np.diff(gx))) if gx.size > 1 else 1.0
    ref = arrow_ref or nice(vmax or np.nanmax(mag)) or 1.0
    q = ax.quiver(X, Y, tx[sl, sl], ty[sl, sl], color="c", angles="xy", scale_units="xy",
                  scale=ref / spacing, width=0.003)
    arrow_key(ax, q, ref, "Pa", X=0.78, Y=0.93)
    zoom_to_wound(ax, snap, s, margin=20.0)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(snapshot_title(snap, s, "mixed, "), fontsize=9)
    return m


def closure_vs_forces(ax, g, f):
    """S2 F: t_c against gamma_ps (green, bottom axis) and f_p (red, top axis), mean +- SEM;
    censored points marked 'c'; both curves keyed in one legend."""
    drew, marks, handles, notes, cmarks = [], set(), [], [], []
    for ds, x, col, mk, lab, top in (
            (g, "gamma_ps", "tab:green", "o", r"against $\gamma_{ps}$ (bottom axis)", False),
            (f, "f_p", "tab:red", "s", r"against $f_p$ (top axis)", True)):
        if not has(ds, TC):
            notes.append(f"t_c against {NAMES[x]}: " + missing_reason(ds, TC))
            continue
        if all_censored(ds, TC):
            notes.append(f"t_c against {NAMES[x]}: " + all_censored(ds, TC))
            continue
        a = ax.twiny() if top and drew else ax
        m, s = rep_mean(ds[TC]), rep_err(ds[TC])
        h = a.errorbar(m[x].values, m.values, s.values, color=col, marker=mk, ms=4, capsize=2,
                       label=lab)
        handles.append(h)
        a.set_xlabel(LABELS[x], color=col)
        if "censored" in ds:
            cen = (ds["censored"].fillna(0) > 0).any([d for d in ds["censored"].dims if d != x])
            cmarks += [(a, xv, yv) for xv, yv, c in zip(m[x].values, m.values,
                                                          np.asarray(cen.values)) if c]
        drew.append(ds)
        host = a
    if not drew:
        no_data(ax, "closure time against $\\gamma_{ps}$ and $f_p$", "; ".join(notes))
        return
    ax.set_ylabel(LABELS[TC])
    # the marks and the legend on the axes drawn last (on top), each mark in its own data units
    for a, xv, yv in cmarks:
        host.annotate("c", (xv, yv), xycoords=a.transData, textcoords="offset points",
                      xytext=(3, -9), fontsize=6, color="r")
        marks.add("c")
    tmax = max(censoring(d, TC)[2] if np.isfinite(censoring(d, TC)[2]) else 0 for d in drew)
    handles += mark_handles(marks, tmax) + [note_handle(n) for n in notes]
    host.legend(handles=handles, fontsize=6, loc="best")


def plot(summary, fields=None):
    fields = fields or {}
    fig, axes = new_figure(2, 5, w=3.9, h=3.5)
    tm = fields.get("AD/traction_maps")
    snap = select_point(tm, mode="M")
    if point_has(snap, "Tx"):
        mag = np.hypot(snap["Tx"].values, snap["Ty"].values)
        vmax = float(np.nanpercentile(mag, 99.5))
        # one arrow scale in the three maps: a round value near the 95th-percentile |T| spans the
        # arrow spacing
        ref = nice(np.nanpercentile(mag, 95))
        seen = {}
        m = None
        for k in range(3):
            if k >= snap.sizes["snapshot"]:
                no_data(axes[0, k], "traction map", "the fields hold fewer snapshots")
                continue
            t = float(snap["time"].values[k])
            if t in seen:
                no_data(axes[0, k], "traction map", f"the run has no further frame: t = {t:g} "
                                                   f"min is shown in map {seen[t] + 1} already")
                continue
            seen[t] = k
            m = traction_map(axes[0, k], snap, k, vmax=vmax if vmax > 0 else None,
                             arrow_ref=ref if ref > 0 else None)
        if m is not None:
            fig.colorbar(m, ax=axes[0, :3], shrink=0.85, label=r"traction $|T|$ (Pa)")
    else:
        for k in range(3):
            no_data(axes[0, k], "traction map (M)", point_reason(tm, "AD/traction_maps", snap, mode="M"))
    panel_label(axes[0, 0], "A")
    ky = fields.get("AD/traction_kymographs")
    for ax, lab, mode, var in ((axes[0, 3], "B", "M", "T_theta"),
                               (axes[1, 0], "C", "C", "T_r"), (axes[1, 1], None, "C", "T_theta"),
                               (axes[1, 2], "D", "PS", "T_r"), (axes[1, 3], None, "PS", "T_theta")):
        if lab:
            panel_label(ax, lab)
        d = select_point(ky, mode=mode)
        if point_has(d, var):
            kymograph(ax, d[var], time="substrate_time", label=T_LABELS[var])
            ax.set_title(MODE_NAMES[mode], fontsize=9)
        else:
            no_data(ax, f"{T_LABELS[var]} kymograph ({mode})",
                    point_reason(ky, "AD/traction_kymographs", d, mode=mode))
    ax = axes[0, 4]
    panel_label(ax, "E")
    e = summary.get("E")
    if has(e, "ts_strain_energy"):
        for m in e["mode"].values:
            series_band(ax, e["ts_strain_energy"].sel(mode=m), MODE_COLORS.get(str(m)),
                        MODE_NAMES.get(str(m), str(m)))
        ax.set_xlabel(LABELS["t"])
        ax.set_ylabel("strain energy SE (fJ)")
        have = [str(m) for m in e["mode"].values]
        handles = ax.get_legend_handles_labels()[0]
        handles += [note_handle(f"{MODE_NAMES[m]}: not in this scale's grid")
                    for m in ("C", "PS", "M") if m not in have]
        ax.legend(handles=handles, fontsize=7)
    else:
        no_data(ax, "SE(t)", missing_reason(e, "ts_strain_energy"))
    ax = axes[1, 4]
    panel_label(ax, "F")
    closure_vs_forces(ax, summary.get("F_gamma_ps"), summary.get("F_f_p"))
    return fig
