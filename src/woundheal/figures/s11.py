"""S11 Fig: time-averaged strain energy <SE> against closure time, one point per simulation,
pooled over every sweep (Fig 2A, 2C, 3A, 4C; S8 A, C; S4; S2 F), coloured by the sweep it
belongs to, labelled by the parameters that sweep varies (a run shared by several sweeps is drawn
once, in the first); censored runs (t_c counted as t_max) hollow, keyed in the legend; Spearman
rho over all points in the title, or in words why it is undefined (claim C81)."""
from __future__ import annotations

import numpy as np

from ._common import LABELS, NAMES, TC, g, new_figure, no_data, num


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


#: where each pooled sweep comes from (the legend says which parameter was varied, as the
#: paper's colours do)
SOURCES = {"fig2_AB": "Fig 2A", "fig2_CD": "Fig 2C", "fig3_AB": "Fig 3A", "fig4_CDE": "Fig 4C",
           "s8_AB": "S8 A", "s8_CD": "S8 C", "s4_BC": "S4 B-C", "s4_D": "S4 D",
           "s2_F_gamma_ps": "S2 F", "s2_F_f_p": "S2 F"}


def sweep_label(name, ds) -> str:
    """"<varied parameters> (<panel>)" of a pooled sweep, e.g. "radius, $k_p$ (Fig 2A)"."""
    dims = [d for d in str(ds.attrs.get("dims", "")).split(",") if d] if ds is not None else []
    what = ", ".join(NAMES.get(d, d) for d in dims) or name
    return f"{what} ({SOURCES.get(name, name)})"


def spearman_title(tc, se, cen) -> str:
    """Spearman rho of <SE> against t_c over the pooled runs, or in words why it is undefined."""
    from scipy import stats

    n = tc.size
    if n < 3:
        return f"Spearman $\\rho$ undefined: {n} run{'s' if n != 1 else ''}, too few for a correlation"
    if np.ptp(tc) == 0 or np.ptp(se) == 0:
        what = "closure times" if np.ptp(tc) == 0 else "strain energies"
        why = (f"all {n} runs censored at t_max = {g(tc.max())} min" if np.ptp(tc) == 0 and cen.all()
               else f"all {n} {what} equal")
        return f"Spearman $\\rho$ undefined: {why}, no spread to rank"
    rho, p = stats.spearmanr(tc, se)
    if not np.isfinite(rho):
        return f"Spearman $\\rho$ undefined over {n} runs"
    return f"Spearman $\\rho$ = {rho:.2f} (p = {num(p, '{:.1g}')}), {n} runs"


def plot(summary, fields=None):
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    fig, axes = new_figure(1, 1, w=7.4, h=4.4)
    ax = axes[0, 0]
    tc, se, lab, cen = pooled(summary)
    if tc.size == 0:
        no_data(ax, "<SE> against closure time", "no run with both values")
        return fig
    names = list(dict.fromkeys(lab))
    cmap = plt.get_cmap("tab10")
    for i, n in enumerate(names):
        closed = (lab == n) & ~cen
        name = sweep_label(n, summary.get(n))
        ax.scatter(tc[closed], se[closed], s=10, color=cmap(i % 10), alpha=0.8,
                   label=name if closed.any() else None)
        m = (lab == n) & cen  # censored: t_c counted as t_max, drawn hollow
        ax.scatter(tc[m], se[m], s=12, facecolors="none", edgecolors=cmap(i % 10), alpha=0.8,
                   label=None if closed.any() else name)
    ax.set_yscale("log")
    ax.set_xlabel(LABELS[TC])
    ax.set_ylabel(LABELS["mean_strain_energy"])
    ax.set_title(spearman_title(tc, se, cen), fontsize=9)
    handles = ax.get_legend_handles_labels()[0]
    if cen.any():
        handles.append(Line2D([], [], marker="o", ls="none", mfc="none", mec="0.4",
                              label=f"hollow: censored, $t_c$ counted as $t_{{max}}$"))
        handles.append(Line2D([], [], marker="o", ls="none", color="0.4", label="filled: closed"))
    ax.legend(handles=handles, fontsize=6, title="varied in the sweep (panel)", title_fontsize=6,
              loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig
