"""Fig 3: A closure time and B time-averaged strain energy over (E_s, k_p), replicate means,
starred cell = fastest k_p at each E_s; C Pearson r(t_c, E_s) per mode over the replicate-level
values at k_p = 0, 4, 1000 (n = 5 E_s x 5 replicates), stars for p < 0.05, 0.01, 0.001;
F effective friction mu_eff against E_s per mode (mean +- SD, n = 5)."""
from __future__ import annotations

import numpy as np

from ._common import MODE_COLORS, MODE_NAMES, TC, has, heatmap, lines, missing_reason, \
    new_figure, panel_label, unavailable


def pearson_by_mode(ds, var=TC):
    """{mode: (r, p, n)} of var against E_s at k_p = 0 (C), 1000 (PS), 4 (M)."""
    from scipy import stats

    out = {}
    for mode, kp in (("C", 0.0), ("PS", 1000.0), ("M", 4.0)):
        if kp not in list(ds["k_p"].values):
            continue
        da = ds[var].sel(k_p=kp)
        es = np.broadcast_to(da["E_s"].values[:, None], da.shape).ravel()
        y = da.values.ravel()
        ok = np.isfinite(y)
        if ok.sum() >= 3 and np.ptp(es[ok]) > 0 and np.ptp(y[ok]) > 0:
            r, p = stats.pearsonr(es[ok], y[ok])
        else:
            r, p = np.nan, np.nan
        out[mode] = (float(r), float(p), int(ok.sum()))
    return out


def _stars(p):
    return "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < 0.05 else ""


def plot(summary, fields=None):
    fig, axes = new_figure(2, 2, w=4.4)
    ab, f = summary.get("AB"), summary.get("F")
    panel_label(axes[0, 0], "A")
    heatmap(axes[0, 0], ab, TC, "E_s", "k_p", star="min")
    panel_label(axes[0, 1], "B")
    heatmap(axes[0, 1], ab, "mean_strain_energy", "E_s", "k_p", star="max", log=True, fmt="{:.2g}")
    ax = axes[1, 0]
    panel_label(ax, "C")
    if has(ab, TC):
        res = pearson_by_mode(ab)
        names = list(res)
        rs = [res[m][0] for m in names]
        ax.bar(range(len(names)), rs, color=[MODE_COLORS[m] for m in names])
        for i, m in enumerate(names):
            r, p, n = res[m]
            if np.isfinite(r):
                ax.text(i, r + (0.03 if r >= 0 else -0.08), _stars(p) + f"\nn={n}", ha="center",
                        fontsize=7, va="bottom" if r >= 0 else "top")
            else:
                ax.text(i, 0.05, f"n/a\n(n={n}, no spread)", ha="center", fontsize=7, color="0.4")
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xticks(range(len(names)), names)
        ax.set_ylabel(r"Pearson $r$($t_c$, $E_s$)")
        ax.set_ylim(-1, 1)
    else:
        unavailable(ax, "Pearson r", missing_reason(ab, TC))
    panel_label(axes[1, 1], "F")
    if f is not None:
        lines(axes[1, 1], f, "mu_eff", "E_s", hue="mode", err="sd", colors=MODE_COLORS,
              labels=MODE_NAMES)
        if has(f, "mu_eff"):
            axes[1, 1].set_xscale("log")
            axes[1, 1].axhline(0, color="k", lw=0.6)
    else:
        unavailable(axes[1, 1], "mu_eff", "sweep F missing")
    return fig
