"""Fig 2 A-E: closure time (A, C: heat maps, starred optimum k_p per row) and time-averaged
strain energy (B, D: lines, hue k_p) over wound radius and aspect ratio; E: closure time of the
three concave shapes for each mode (mean +- SEM, n = 5). F and G (curvature-speed samples,
outlines) need trajectories and are not drawn yet."""
from __future__ import annotations

import numpy as np

from ._common import LABELS, MODE_COLORS, MODE_NAMES, TC, has, heatmap, kp_label, lines, \
    missing_reason, new_figure, panel_label, rep_err, rep_mean, unavailable


def _kp_colors(ds):
    import matplotlib.pyplot as plt

    cmap = plt.get_cmap("viridis")
    kps = list(ds["k_p"].values)
    return {float(k): cmap(i / max(1, len(kps) - 1)) for i, k in enumerate(kps)}, \
        {float(k): kp_label(k) for k in kps}


def bars(ax, ds, var, x, hue, order=None, err="sem"):
    if not has(ds, var):
        unavailable(ax, LABELS.get(var, var), missing_reason(ds, var))
        return
    m, e = rep_mean(ds[var]), rep_err(ds[var], err)
    hues = order or list(m[hue].values)
    hues = [h for h in hues if h in list(m[hue].values)]
    xs = np.arange(m.sizes[x])
    w = 0.8 / max(1, len(hues))
    for i, h in enumerate(hues):
        ax.bar(xs + (i - (len(hues) - 1) / 2) * w, m.sel({hue: h}).values, w,
               yerr=e.sel({hue: h}).values, capsize=2, color=MODE_COLORS.get(h, None),
               label=MODE_NAMES.get(h, h))
    ax.set_xticks(xs, [f"{v:g}" for v in m[x].values])
    ax.set_xlabel(LABELS.get(x, x))
    ax.set_ylabel(LABELS.get(var, var))
    ax.legend(fontsize=7)


def plot(summary, fields=None):
    fig, axes = new_figure(2, 3)
    ab, cd, e = summary.get("AB"), summary.get("CD"), summary.get("E")
    panel_label(axes[0, 0], "A")
    heatmap(axes[0, 0], ab, TC, "R", "k_p", star="min")
    panel_label(axes[0, 1], "B")
    if ab is not None:
        c, l = _kp_colors(ab)
        lines(axes[0, 1], ab, "mean_strain_energy", "R", hue="k_p", colors=c, labels=l, logy=True)
    else:
        unavailable(axes[0, 1], "<SE>", "sweep AB missing")
    panel_label(axes[1, 0], "C")
    heatmap(axes[1, 0], cd, TC, "AR", "k_p", star="min")
    panel_label(axes[1, 1], "D")
    if cd is not None:
        c, l = _kp_colors(cd)
        lines(axes[1, 1], cd, "mean_strain_energy", "AR", hue="k_p", colors=c, labels=l, logy=True)
    else:
        unavailable(axes[1, 1], "<SE>", "sweep CD missing")
    panel_label(axes[0, 2], "E")
    bars(axes[0, 2], e, TC, "flower_eps", "mode", order=["C", "PS", "M", "CS"])
    unavailable(axes[1, 2], "F, G (curvature-speed, outlines)", "need trajectories: not drawn yet")
    return fig
