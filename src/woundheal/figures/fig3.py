"""Fig 3 (the paper's grid: A, B, C above; D, E, F below): A closure time and B time-averaged
strain energy over (E_s, k_p), replicate means, starred cell = fastest k_p (A) / largest <SE>
(B) at each E_s; C Pearson r(t_c, E_s) per mode over the replicate-level values at k_p = 0, 4,
1000 (n = 5 E_s x 5 replicates), stars for p < 0.05, 0.01, 0.001 (keyed in the legend); a mode
whose r is undefined says why in words; D, E the force-balance schematics (not drawn); F
effective friction mu_eff against E_s per mode (mean +- SD, n = 5)."""
from __future__ import annotations

import textwrap

import numpy as np

from ._common import MODE_COLORS, MODE_NAMES, TC, all_censored, g, has, heatmap, lines, \
    missing_reason, new_figure, no_data, not_drawn, note_handle, panel_label

#: the modes of panel C and their k_p
C_MODES = (("C", 0.0), ("PS", 1000.0), ("M", 4.0))


def pearson_by_mode(ds, var=TC):
    """{mode: (r, p, n)} of var against E_s at k_p = 0 (C), 1000 (PS), 4 (M), for the modes whose
    k_p is in the grid; r and p are NaN when undefined (see :func:`why_undefined`)."""
    from scipy import stats

    out = {}
    for mode, kp in C_MODES:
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


def why_undefined(ds, kp, var=TC) -> str:
    """Why Pearson r(t_c, E_s) is undefined at ``kp``: too few runs, one E_s, or no spread of t_c
    (every run censored at t_max, or all closure times equal)."""
    da = ds[var].sel(k_p=kp)
    y = np.asarray(da.values, float)
    n = int(np.isfinite(y).sum())
    if n < 3:
        return f"only {n} run{'s' if n != 1 else ''}, too few for a correlation"
    if da.sizes.get("E_s", 1) < 2:
        return "one E_s value only"
    sub = ds.sel(k_p=kp)
    cen = all_censored(sub, var)
    if cen:
        return f"no spread in t_c: all {n} runs censored at t_max = {g(np.nanmax(y))} min"
    return f"no spread in t_c: all {n} closure times equal ({g(np.nanmax(y))} min)"


def _stars(p):
    return "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < 0.05 else ""


def pearson_panel(ax, ab):
    """Fig 3C: bars of r per mode with significance stars and n; undefined r in words."""
    if not has(ab, TC):
        no_data(ax, "Pearson r", missing_reason(ab, TC))
        return
    res = pearson_by_mode(ab)
    defined = {m: v for m, v in res.items() if np.isfinite(v[0])}
    why = {}   # reason -> modes, so that a reason shared by every mode is said once
    for m, kp in C_MODES:
        if m not in defined:
            r = f"$k_p$ = {kp:g} not in this scale's grid" if m not in res else \
                f"r undefined, {why_undefined(ab, kp)}"
            why.setdefault(r, []).append(MODE_NAMES[m])
    notes = [f"{', '.join(ms)}: {r}" for r, ms in why.items()]
    if not defined:
        no_data(ax, "Pearson r($t_c$, $E_s$)", "; ".join(notes) or "no mode to correlate")
        return
    names = [m for m, _ in C_MODES if m in defined]
    rs = [defined[m][0] for m in names]
    ax.bar(range(len(names)), rs, color=[MODE_COLORS[m] for m in names], width=0.6)
    for i, m in enumerate(names):
        r, p, n = defined[m]
        ax.text(i, r + (0.03 if r >= 0 else -0.03), _stars(p) + f"\nn = {n}", ha="center",
                fontsize=7, va="bottom" if r >= 0 else "top")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xticks(range(len(names)), names)
    ax.set_xlim(-0.6, len(names) - 0.4)
    ax.set_ylabel(r"Pearson $r$($t_c$, $E_s$)")
    ax.set_ylim(-1.15, 1.15)
    handles = [note_handle(lab) for lab in ("*  p < 0.05", "**  p < 0.01", "***  p < 0.001",
                                            "no star: p >= 0.05")]
    handles += [note_handle(textwrap.fill(t, 50)) for t in notes]
    ax.legend(handles=handles, fontsize=6, loc="lower left", handlelength=0, handletextpad=0,
              title="significance of r != 0", title_fontsize=6)


def plot(summary, fields=None):
    fig, axes = new_figure(2, 3, w=4.4, h=3.6)
    ab, f = summary.get("AB"), summary.get("F")
    panel_label(axes[0, 0], "A")
    heatmap(axes[0, 0], ab, TC, "E_s", "k_p", star="min")
    panel_label(axes[0, 1], "B")
    heatmap(axes[0, 1], ab, "mean_strain_energy", "E_s", "k_p", star="max", log=True, fmt="{:.2g}")
    panel_label(axes[0, 2], "C")
    pearson_panel(axes[0, 2], ab)
    not_drawn(axes[1, 0], "D", "force balance of purse-string driven motility on an elastic "
                              "substrate")
    not_drawn(axes[1, 1], "E", "force balance of crawling on an elastic substrate")
    ax = axes[1, 2]
    panel_label(ax, "F")
    if f is not None:
        if lines(ax, f, "mu_eff", "E_s", hue="mode", err="sd", colors=MODE_COLORS,
                 labels=MODE_NAMES, expect=("C", "PS", "M")):
            ax.set_xscale("log")
            ax.axhline(0, color="k", lw=0.6)
    else:
        no_data(ax, "mu_eff", "sweep F is not in the summary")
    return fig
