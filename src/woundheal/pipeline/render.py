"""The figure jobs: a figure's trajectory-derived panel data (:mod:`woundheal.figures.fields`,
``results/<figure>/fields.nc``) and the rendering of its module (``woundheal.figures.<figure>``)
to PNG and PDF."""
from __future__ import annotations

import time
from pathlib import Path

from ..io.atomic import atomic_write
from ..io.netcdf import read_summary
from .joblog import job_log, log

__all__ = ["figure_fields", "render_figure"]


def figure_fields(figure: str, table, inputs, out, log_path=None):
    """Trajectory-derived panel data of ``figure`` (:mod:`woundheal.figures.fields`) from the
    trajectories ``inputs`` of its field sweeps, written to ``out`` (netCDF groups)."""
    from ..figures import fields

    with job_log(log_path):
        t0 = time.perf_counter()
        fl = fields.figure_fields(figure, table, inputs)
        log.info("%s fields (%s) in %.1f s", figure, ", ".join(fl), time.perf_counter() - t0)
        return fields.write_fields(fl, out)


def render_figure(figure: str, summary, out_png, out_pdf=None, fields=None, dpi: int = 150):
    """Render one figure module (``woundheal.figures.<figure>``) from its summary (path or
    ``{sweep: Dataset}``) and its trajectory fields (path, dict or None) to PNG (and PDF)."""
    import matplotlib

    matplotlib.use("Agg")
    from .. import figures
    from ..figures.fields import read_fields

    summ = read_summary(summary) if isinstance(summary, (str, Path)) else summary
    fl = read_fields(fields) if isinstance(fields, (str, Path)) else (fields or {})
    fig = figures.plot(figure, summ, fields=fl)
    for out in [p for p in (out_png, out_pdf) if p]:
        atomic_write(out, lambda tmp: fig.savefig(tmp, dpi=dpi))
    import matplotlib.pyplot as plt

    plt.close(fig)
    return fig
