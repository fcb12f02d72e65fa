"""S4 Fig: A mean adhesion lifetime 1/k_off against bond force for the catch bond (slip-signed,
spec A21; dotted: the formula as printed) and the constant rate; B, C closure time against E_s
per mode with catch-bond (B) and constant (C) adhesions, mean +- SD (n = 6); D closure time
against the duty ratio k_on/(k_on + k_off) per mode (mean +- SD)."""
from __future__ import annotations

import numpy as np

from ._common import MODE_COLORS, MODE_NAMES, TC, has, lines, missing_reason, new_figure, \
    no_data, panel_label


def lifetime_curves(f_uN):
    """Lifetimes (min) at forces f (uN): catch (slip-signed), catch as printed, constant."""
    from ..model.adhesion import catch_bond_koff
    from ..model.params import Params

    p = Params()
    fn = getattr(catch_bond_koff, "py_func", catch_bond_koff)
    k0, k1, f0, f1 = p.catch_k0, p.catch_k1, p.catch_f0 * 1e3, p.catch_f1 * 1e3
    slip = np.array([fn(x * 1e3, k0, k1, f0, f1, False) for x in f_uN])
    printed = np.array([fn(x * 1e3, k0, k1, f0, f1, True) for x in f_uN])
    return 60.0 / slip, 60.0 / printed, np.full_like(f_uN, 60.0 / p.k_off)


def plot(summary, fields=None):
    fig, axes = new_figure(2, 2, w=4.4)
    ax = axes[0, 0]
    panel_label(ax, "A")
    f = np.linspace(0, 8, 200)
    slip, printed, const = lifetime_curves(f)
    ax.plot(f, slip, color="tab:blue", label="catch bond (slip-signed)")
    ax.plot(f, printed, color="tab:blue", ls=":", label="catch bond (as printed)")
    ax.plot(f, const, color="goldenrod", label=r"constant $k_{off}$")
    ax.set_xlabel(r"force ($\mu$N)")
    ax.set_ylabel("mean adhesion lifetime (min)")
    ax.set_ylim(0, min(60, float(np.nanmax(slip)) * 1.6))
    ax.legend(fontsize=7)
    bc = summary.get("BC")
    for ax, adh, lab in ((axes[0, 1], "catch", "B"), (axes[1, 0], "constant", "C")):
        panel_label(ax, lab)
        if has(bc, TC) and adh in list(bc["adhesion"].values):
            if lines(ax, bc.sel(adhesion=adh), TC, "E_s", hue="mode", err="sd", colors=MODE_COLORS,
                     labels=MODE_NAMES, expect=("C", "PS", "M"),
                     what=f"closure time with {adh} adhesions"):
                ax.set_xscale("log")
                ax.set_title(f"{adh} adhesions", fontsize=9)
        else:
            no_data(ax, f"closure time ({adh} adhesions)",
                    missing_reason(bc, TC) if not has(bc, TC) else
                    f"no {adh}-adhesion point in this scale's grid")
    ax = axes[1, 1]
    panel_label(ax, "D")
    d = summary.get("D")
    if has(d, TC):
        from ..model.params import Params

        k_on = Params().k_on
        d = d.assign_coords(duty_ratio=("k_off", k_on / (k_on + d["k_off"].values)))
        d = d.swap_dims(k_off="duty_ratio")
        lines(ax, d, TC, "duty_ratio", hue="mode", err="sd", colors=MODE_COLORS, labels=MODE_NAMES,
              xlabel=r"duty ratio $k_{on}/(k_{on}+k_{off})$", expect=("C", "PS", "M"),
              what="closure time over the duty ratio")
    else:
        no_data(ax, "closure time over the duty ratio", missing_reason(d, TC))
    return fig
