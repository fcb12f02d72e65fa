"""One module per paper figure, each a function ``plot(summary, fields=None) -> Figure`` from the
figure's summary (``{sweep: xarray.Dataset}``, written by
:func:`woundheal.pipeline.summaries.summarize_figure`) and, for panels drawn from whole trajectories
(snapshots, kymographs, distributions), its fields (``{"<sweep>/<field>": Dataset}``, written by
:func:`woundheal.figures.fields.figure_fields`) to a matplotlib Figure laid out like the paper's
panels, axes in the paper's units, explaining itself on the canvas (:mod:`._common`: a panel
with too little data says why in a sentence, every mark has a legend entry, no "nan").

:data:`IMPLEMENTED` lists the figures with a module; :data:`PANELS` says which of their panels
are drawn and :data:`MISSING` which are not yet (the workflow builds only the summary for the
figures without a module).
"""
from __future__ import annotations

import importlib

__all__ = ["plot", "new_figure", "IMPLEMENTED", "PANELS", "MISSING"]

#: figure -> panels drawn by its module
PANELS = {
    "fig1": "C (snapshots at distinct times with tractions, mode key and scale arrow), D-F (v_r, "
            "|v_theta|, T_r kymographs), G (log A(t) for k_p = 0, 4, 1000) with its inset (PS "
            "coverage over k_p); A, B (schematics) named, not drawn",
    "fig2": "A, B, C, D (closure time and <SE> over R and AR), E (concave shapes x mode), F (edge "
            "speed against curvature per mode), F inset (PS velocity field), G (wound outlines)",
    "fig3": "A, B (heat maps of t_c and <SE> over E_s x k_p), C (Pearson r per mode), F (mu_eff); "
            "D, E (schematics) named, not drawn",
    "fig4": "A (velocity fields, C and PS), B (P(theta)), C, D, E (guidance, T1 rate, t_c over "
            "p0 x k_p)",
    "s2": "A (traction maps at 5, 30, 60 min), B-D (T_r, T_theta kymographs for M, C, PS), E (SE(t) "
          "per mode), F (t_c against gamma_ps and f_p)",
    "s3": "A, B (bond-angle histograms, crawling and PS leading-edge cells), C-E (adhesion "
          "snapshots, C, M, PS)",
    "s4": "A (analytic adhesion lifetime), B, C (t_c over E_s, catch / constant), D (duty ratio)",
    "s5": "A-C (AR = 4 wound morphology at 6, 18, 30 min, C, M, PS)",
    "s6": "A-D (mean traction magnitude over the Fig 3A, 2A, 2C, 4C grids)",
    "s7": "B (t_c against kappa*, dashed C, PS, M); A (schematic) named, not drawn",
    "s8": "A-D (t_c and <SE> over v0 x k_p and p0 x v0)",
    "s9": "the tissue snapshots over p0, coloured by shape index",
    "s10": "A, B, E, F (tissue energy, shape index, SE, adhesion energy over time, T1 on/off), "
           "C, D (snapshots before closure, T1 on / off)",
    "s11": "the pooled scatter of <SE> against t_c",
    "s14": "A, B (t_c against cell count and substrate node density)",
    "s13": "A-C (C_vv(r) at five times, per mode)",
    "s15": "A-D (grid, grid-at-nodes, direct spring-mesh tractions and their difference at 30, 36, "
           "42 min)",
}
#: panels not drawn yet (they need whole trajectories: kymographs, snapshots, distributions)
MISSING: dict[str, str] = {}
IMPLEMENTED = tuple(PANELS)


def plot(figure: str, summary, fields=None):
    """The matplotlib Figure of ``figure`` (a key of :data:`IMPLEMENTED`); ``fields`` defaults to
    none (the trajectory panels then say so on the canvas)."""
    if figure not in PANELS:
        raise NotImplementedError(f"figure '{figure}' has no module yet (missing: {MISSING.get(figure, 'all')})")
    mod = importlib.import_module(f".{figure}", __name__)
    return mod.plot(summary, fields=fields or {})


def __getattr__(name):
    # the house style's canvas, for the studies' own figures; loaded (with matplotlib) only when
    # used, so that the workflow can read IMPLEMENTED at DAG build without matplotlib
    if name == "new_figure":
        from ._common import new_figure

        return new_figure
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
