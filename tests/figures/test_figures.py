"""Every implemented figure module renders from a synthetic summary shaped like the paper-scale
grids (no simulation), and from a summary lacking the observables (placeholders, no crash)."""
import numpy as np
import pytest
import xarray as xr

from woundheal import figures
from woundheal.io.netcdf import read_summary, write_summary
from woundheal.pipeline.grid import sweeps_of
from woundheal.pipeline.render import render_figure
from woundheal.pipeline.summaries import SERIES, _coerce_dim

SCALARS = ("closure_time_capped", "mean_strain_energy", "guidance", "t1_rate", "mu_eff",
           "mean_traction_magnitude")


def synthetic_summary(config, figure, reps=3, seed=0, with_values=True):
    rng = np.random.default_rng(seed)
    out = {}
    for name, sw in sweeps_of(config, figure).items():
        coords = {d: _coerce_dim(v) for d, v in sw["grid"].items()}
        coords["replicate"] = np.arange(reps)
        shape = tuple(len(v) for v in coords.values())
        dims = list(coords)
        t = np.arange(0, 60.1, 0.6)
        data = {}
        if with_values:
            for v in SCALARS:
                data[v] = (dims, rng.uniform(20, 80, shape))
            data["censored"] = (dims, (rng.random(shape) < 0.05).astype(int))
            decay = np.exp(-t[None, :] / rng.uniform(10, 30, (int(np.prod(shape)), 1)))
            for v in SERIES:
                data[v] = (dims + ["t"], decay.reshape(shape + (t.size,)))
        else:
            data["closure_time"] = (dims, np.full(shape, np.nan))
        data["run_id"] = (dims[:-1], np.full(shape[:-1], "r0000000000"))
        out[name] = xr.Dataset(data, coords=dict(coords, t=t))
    return out


@pytest.mark.parametrize("figure", figures.IMPLEMENTED)
def test_figure_renders(quick, figure, tmp_path):
    summ = synthetic_summary(quick, figure)
    write_summary(summ, tmp_path / "summary.nc")
    back = read_summary(tmp_path / "summary.nc")
    assert set(back) == set(summ)
    pdf = tmp_path / f"{figure}.pdf" if figure == "fig3" else None
    render_figure(figure, back, tmp_path / f"{figure}.png", pdf, dpi=60)
    assert (tmp_path / f"{figure}.png").stat().st_size > 5_000
    if pdf:
        assert pdf.stat().st_size > 1_000


def placeholders(fig) -> list[str]:
    """The sentences of the panels drawn as "not available" (figures._common.no_data), with
    their line breaks undone."""
    texts = [t.get_text().replace("\n", " ") for ax in fig.axes for t in ax.texts]
    return [t for t in texts if "not available" in t]


def test_paper_scale_heat_maps_render(config, tmp_path):
    """Fig 4 C-E at the paper's grid: three heat maps of 7 p0 x 8 k_p cells (P0S x KP), drawn."""
    fig = render_figure("fig4", synthetic_summary(config, "fig4"), tmp_path / "fig4.png", dpi=60)
    shapes = [im.get_array().shape for ax in fig.axes for im in ax.images]
    assert shapes == [(7, 8)] * 3
    assert (tmp_path / "fig4.png").stat().st_size > 5_000


#: what a placeholder says when the summary has no observables (one panel per figure at least)
PLACEHOLDER_REASON = {"fig1": "fields CF/snapshots not built",
                      "fig3": "'closure_time_capped' not in the summary",
                      "s4": "'closure_time_capped' not in the summary",
                      "s11": "no run with both values"}


@pytest.mark.parametrize("figure", sorted(PLACEHOLDER_REASON))
def test_figure_without_observables_draws_placeholders(quick, figure, tmp_path):
    """Every panel without data is a "not available" placeholder that says why (no crash, no
    empty axes drawn as if they were data)."""
    summ = synthetic_summary(quick, figure, with_values=False)
    fig = render_figure(figure, summ, tmp_path / "x.png", dpi=40)
    texts = placeholders(fig)
    assert texts, "no placeholder drawn"
    assert all("not available:" in t and t.split("not available:", 1)[1].strip() for t in texts), texts
    assert any(PLACEHOLDER_REASON[figure] in t for t in texts), texts
    assert (tmp_path / "x.png").stat().st_size > 1_000


def test_heatmap_star_marks_the_row_minimum():
    import matplotlib.pyplot as plt

    from woundheal.figures._common import heatmap

    ds = xr.Dataset({"closure_time_capped": (("E_s", "k_p", "replicate"),
                                             np.array([[[3.0], [1.0], [2.0]], [[1.0], [5.0], [6.0]]]))},
                    coords=dict(E_s=[1.0, 4.0], k_p=[0.0, 4.0, 1000.0], replicate=[0]))
    fig, ax = plt.subplots()
    heatmap(ax, ds, "closure_time_capped", "E_s", "k_p", star="min")
    stars = [(round(l.get_xdata()[0]), round(l.get_ydata()[0])) for l in ax.lines if l.get_marker() == "*"]
    assert stars == [(1, 0), (0, 1)]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["C", "4", "PS"]
    plt.close(fig)


def test_unimplemented_figure_says_so():
    with pytest.raises(NotImplementedError, match="s99"):
        figures.plot("s99", {})
