"""S11 Fig: time-averaged strain energy <SE> against closure time, one point per simulation,
pooled over every sweep (Fig 2A, 2C, 3A, 4C; S8 A, C; S4; S2 F), coloured by the sweep it
belongs to (a run shared by several sweeps is drawn once, in the first); censored runs (t_c
counted as t_max) hollow; Spearman rho over all points in the title (claim C81)."""
from __future__ import annotations

import numpy as np

from ._common import LABELS, TC, new_figure, unavailable


def pooled(summary):
    """(t_c, <SE>, sweep) arrays, one entry per distinct run (run_id, replicate)."""
    seen, tc, se, lab, cen = set(), [], [], [], []
    for name, ds in summary.items():
        if TC not in ds or "mean_strain_energy" not in ds:
            continue
        st = [d for d in ds[TC].dims]
        a = ds[TC].transpose(*st).values.ravel()
        b = ds["mean_strain_energy"].transpose(*st).values.ravel()
        rid = ds["run_id"].broadcast_like(ds[TC]).transpose(*st).values.ravel() if "run_id" in ds else \
            np.array([f"{name}{i}" for i in range(a.size)])
        rep = ds["replicate"].broadcast_like(ds[TC]).transpose(*st).values.ravel()
        c = ds["censored"].transpose(*st).values.ravel() if "censored" in ds else np.zeros(a.size)
        for x, y, r, k, cc in zip(a, b, rid, rep, c):
            if (r, k) in seen or not (np.isfinite(x) and np.isfinite(y)):
                continue
            seen.add((r, k))
            tc.append(x)
            se.append(y)
            lab.append(name)
            cen.append(bool(cc > 0))
    return np.array(tc), np.array(se), np.array(lab), np.array(cen, bool)


def plot(summary, fields=None):
    import matplotlib.pyplot as plt
    from scipy import stats

    fig, axes = new_figure(1, 1, w=5.6, h=4.2)
    ax = axes[0, 0]
    tc, se, lab, cen = pooled(summary)
    if tc.size == 0:
        unavailable(ax, "<SE> against t_c", "no run with both values")
        return fig
    names = list(dict.fromkeys(lab))
    cmap = plt.get_cmap("tab10")
    for i, n in enumerate(names):
        m = (lab == n) & ~cen
        ax.scatter(tc[m], se[m], s=10, color=cmap(i % 10), label=n, alpha=0.8)
        m = (lab == n) & cen  # censored: t_c counted as t_max, drawn hollow
        ax.scatter(tc[m], se[m], s=12, facecolors="none", edgecolors=cmap(i % 10), alpha=0.8)
    ax.set_yscale("log")
    ax.set_xlabel(LABELS[TC])
    ax.set_ylabel(LABELS["mean_strain_energy"])
    if tc.size >= 3:
        rho, p = stats.spearmanr(tc, se)
        ax.set_title(rf"Spearman $\rho$ = {rho:.2f} (p = {p:.1g}), {tc.size} runs", fontsize=9)
    ax.legend(fontsize=6, ncol=2)
    return fig
