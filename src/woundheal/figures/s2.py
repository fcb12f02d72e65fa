"""S2 Fig E: total substrate strain energy SE(t) per mode (mean +- SD over replicates);
F: closure time against purse-string tension gamma_ps (green, bottom axis) and protrusion force
f_p (red, top axis) at k_p = 4, mean +- SEM. A-D (traction maps and kymographs) need
trajectories and are not drawn yet."""
from __future__ import annotations

from ._common import LABELS, MODE_COLORS, MODE_NAMES, TC, has, missing_reason, new_figure, \
    panel_label, rep_err, rep_mean, series_band, unavailable


def plot(summary, fields=None):
    fig, axes = new_figure(1, 2, w=4.6, h=3.6)
    ax = axes[0, 0]
    panel_label(ax, "E")
    e = summary.get("E")
    if has(e, "ts_strain_energy"):
        for m in e["mode"].values:
            series_band(ax, e["ts_strain_energy"].sel(mode=m), MODE_COLORS.get(str(m)),
                        MODE_NAMES.get(str(m), str(m)))
        ax.set_xlabel(LABELS["t"])
        ax.set_ylabel("strain energy SE (fJ)")
        ax.legend(fontsize=7)
    else:
        unavailable(ax, "SE(t)", missing_reason(e, "ts_strain_energy"))
    ax = axes[0, 1]
    panel_label(ax, "F")
    g, f = summary.get("F_gamma_ps"), summary.get("F_f_p")
    drew = False
    if has(g, TC):
        m, s = rep_mean(g[TC]), rep_err(g[TC])
        ax.errorbar(m["gamma_ps"].values, m.values, s.values, color="tab:green", marker="o", ms=4,
                    capsize=2, label=r"$\gamma_{ps}$")
        ax.set_xlabel(LABELS["gamma_ps"], color="tab:green")
        ax.set_ylabel(LABELS[TC])
        drew = True
    if has(f, TC):
        top = ax.twiny()
        m, s = rep_mean(f[TC]), rep_err(f[TC])
        top.errorbar(m["f_p"].values, m.values, s.values, color="tab:red", marker="s", ms=4,
                     capsize=2, label=r"$f_p$")
        top.set_xlabel(LABELS["f_p"], color="tab:red")
        drew = True
    if not drew:
        unavailable(ax, "t_c against gamma_ps, f_p", missing_reason(g, TC))
    return fig
