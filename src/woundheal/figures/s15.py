"""S15 Fig A-D: traction vectors (Pa, force per area the cells exert on the substrate) around
the default mixed wound (k_p = 4, one replicate) at t = 30, 36 and 42 min (columns; a shorter
run: the same fractions of its length, distinct frames), within
+-40 um of the initial wound centre: (A) the continuum grid method (paper's stress law, h_g =
1 um); (B) A carried to the substrate's triangular-mesh nodes; (C) tractions computed directly
from the spring-mesh displacements, -(net spring force)/node area; (D) the error B - C. Every
field is drawn as means over blocks of 3 x 3 grid points or lattice nodes (the direct tractions
sit on the single nodes that carry a bond). One arrow scale in every panel (scale arrow in the
last column); the D titles give
the relative RMS error ||B - C||/||C|| over all single nodes under the tissue (claim C09) and
over the drawn blocks."""
from __future__ import annotations

import numpy as np

from ._common import arrow_key, cell_outlines, field_reason, new_figure, nice, no_data, num, panel_label, \
    point_has, snapshot_title, um_axes

ROWS = (("A", "grid method"), ("B", "grid method at the mesh nodes"),
        ("C", "direct spring-mesh tractions"), ("D", "error B - C"))


def _vectors(d, row, s):
    """(x, y, Tx, Ty) of panel row ``row`` at snapshot ``s``."""
    if row == "A":
        X, Y = np.meshgrid(d["grid_x"].values, d["grid_y"].values)
        return X.ravel(), Y.ravel(), d["Tx"].values[s].ravel(), d["Ty"].values[s].ravel()
    x, y = d["node_x"].values, d["node_y"].values
    if row == "B":
        return x, y, d["Tx_grid"].values[s], d["Ty_grid"].values[s]
    if row == "C":
        return x, y, d["Tx_direct"].values[s], d["Ty_direct"].values[s]
    return x, y, d["Tx_grid"].values[s] - d["Tx_direct"].values[s], \
        d["Ty_grid"].values[s] - d["Ty_direct"].values[s]


def plot(summary, fields=None):
    fields = fields or {}
    d = fields.get("AD/traction_methods")
    if d is not None and "point" in d.dims:
        d = d.isel(point=0)
    n = d.sizes["snapshot"] if point_has(d, "Tx_direct") else 3
    fig, axes = new_figure(4, n, w=3.5, h=3.4)
    for r, (lab, what) in enumerate(ROWS):
        panel_label(axes[r, 0], lab)
    if not point_has(d, "Tx_direct"):
        for ax in axes.ravel():
            no_data(ax, "traction methods", field_reason(d, "AD/traction_methods"))
        return fig
    mags = np.concatenate([np.hypot(*_vectors(d, r, s)[2:]) for r in "ABC" for s in range(n)])
    mags = mags[np.isfinite(mags)]
    # one scale everywhere (as the paper): a round value near the 98th-percentile |T| is drawn
    # 5 um long (the scale arrow of row A)
    ref = nice(np.percentile(mags, 98)) if mags.size else 0.0
    scale = ref / 5.0 if ref > 0 else None
    cx, cy, view = (float(d.attrs.get(k, v)) for k, v in
                    (("wound_cx0", 0.0), ("wound_cy0", 0.0), ("view_um", 40.0)))
    for r, (lab, what) in enumerate(ROWS):
        for s in range(n):
            ax = axes[r, s]
            cell_outlines(ax, d, s, color="0.7", lw=0.3)
            x, y, tx, ty = _vectors(d, lab, s)
            # zero-length arrows would draw as dots over the whole view
            ok = np.isfinite(tx) & np.isfinite(ty) & (np.hypot(tx, ty) > 0.02 * ref)
            q = ax.quiver(x[ok], y[ok], tx[ok], ty[ok], color="tab:red" if lab == "D" else "tab:blue",
                          angles="xy", scale_units="xy", scale=scale, width=0.004)
            if s == n - 1 and ref > 0:
                arrow_key(ax, q, ref, "Pa", X=0.84, Y=0.05)
            ax.set_xlim(cx - view, cx + view)
            ax.set_ylim(cy - view, cy + view)
            um_axes(ax)
            title = snapshot_title(d, s, f"{what}, ")
            if lab == "D" and "rel_rms" in d:
                rr = d["rel_rms"].sel(law="paper").values[s] if "paper" in list(d["law"].values) \
                    else d["rel_rms"].values[0, s]
                _, _, bx, by = _vectors(d, "B", s)
                _, _, cx_, cy_ = _vectors(d, "C", s)
                ok = np.isfinite(bx) & np.isfinite(cx_)
                den = np.sqrt(np.sum(cx_[ok] ** 2 + cy_[ok] ** 2))
                err = np.sqrt(np.sum((bx[ok] - cx_[ok]) ** 2 + (by[ok] - cy_[ok]) ** 2))
                rb = err / den if den > 0 else np.nan
                title += (f"\nrel. RMS error: nodes {num(rr, '{:.2f}', 'undefined')}, blocks "
                          f"{num(rb, '{:.2f}', 'undefined (no direct traction)')}")
            ax.set_title(title, fontsize=8)
    return fig
