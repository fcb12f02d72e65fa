"""Figures explain themselves on the canvas (issue 18, item 5): a panel with too little data is
one centred sentence saying why (woundheal.figures._common.no_data), every mark drawn over data
(stars, the censored "c", the failed "f", hatched cells without a value, significance stars) has
a legend entry, no text of a rendered figure reads "nan", and snapshots are at distinct times
with a colour key of the modes and a scale arrow."""
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.text  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

from woundheal import figures  # noqa: E402
from woundheal.pipeline.render import render_figure
from woundheal.figures import _common as C  # noqa: E402
from woundheal.figures import fields as F  # noqa: E402

from .test_figures import synthetic_summary  # noqa: E402

NAN = re.compile(r"(?i)\bnan\b|\binf\b")


def quiver_keys(fig) -> list[str]:
    """Labels of the scale arrows (a QuiverKey's text is not among its children)."""
    from matplotlib.quiver import QuiverKey

    return [a.text.get_text() for a in fig.findobj(QuiverKey)]


def all_texts(fig) -> list[str]:
    fig.canvas.draw()   # tick labels exist once drawn
    return [t.get_text() for t in fig.findobj(matplotlib.text.Text) if t.get_text()] + quiver_keys(fig)


def nan_texts(fig) -> list[str]:
    return [t for t in all_texts(fig) if NAN.search(t)]


def legend_texts(ax) -> list[str]:
    leg = ax.get_legend()
    return [t.get_text() for t in leg.get_texts()] if leg is not None else []


def assert_marks_keyed(fig):
    """Every mark drawn over data has its legend entry in the same axes."""
    for ax in fig.axes:
        texts = [t.get_text() for t in ax.texts]
        keys = " | ".join(legend_texts(ax))
        if any(ln.get_marker() == "*" for ln in ax.lines):
            assert "at each" in keys, (ax.get_label(), keys)
        if "c" in texts:
            assert "c: censored" in keys, keys
        if "f" in texts:
            assert "f: failed" in keys, keys
        if any(t.startswith("*") for t in texts):
            assert "p < 0.05" in keys and "p < 0.001" in keys, keys


def sentences(fig) -> list[str]:
    """The sentences of the panels drawn by no_data, line breaks undone."""
    texts = [t.get_text().replace("\n", " ") for ax in fig.axes for t in ax.texts]
    return [t for t in texts if "not available:" in t]


def grid_ds(var, values, censored=None, t_end=None, **extra):
    """A summary sweep over (E_s, k_p, replicate) with ``var`` = ``values`` (2 x 3 x 1)."""
    z = np.asarray(values, float).reshape(2, 3, 1)
    coords = dict(E_s=[1.0, 4.0], k_p=[0.0, 4.0, 1000.0], replicate=[0])
    dims = ("E_s", "k_p", "replicate")
    data = {var: (dims, z)}
    if censored is not None:
        data["censored"] = (dims, np.asarray(censored, int).reshape(2, 3, 1))
    if t_end is not None:
        data["t_end"] = (dims, np.full(z.shape, float(t_end)))
    for k, v in extra.items():
        data[k] = (dims, np.asarray(v, float).reshape(2, 3, 1))
    return xr.Dataset(data, coords=coords)


# ------------------------------------------------------------------------------ the helpers
def test_no_data_is_one_centred_sentence_that_says_why():
    fig, ax = plt.subplots()
    C.panel_label(ax, "A")
    ax.plot([0, 1], [0, 1])
    C.no_data(ax, "closure time", "all 4 runs censored at t_max = 3 min")
    assert not ax.lines and not ax.axison
    (t,) = [t for t in ax.texts if t.get_text() != "A"]
    s = t.get_text().replace("\n", " ")
    assert "\n" not in t.get_text() or max(len(x) for x in t.get_text().split("\n")) <= 46
    assert s == "closure time not available: all 4 runs censored at t_max = 3 min."
    assert t.get_position() == (0.5, 0.5) and t.get_ha() == "center" and t.get_va() == "center"
    assert [t.get_text() for t in ax.texts].count("A") == 1        # the panel label stays
    plt.close(fig)


def test_numbers_and_times_in_words():
    assert C.num(np.nan) == "undefined" and C.num(None) == "undefined"
    assert C.num(0.123, "{:.2f}") == "0.12" and C.num(np.inf, missing="n/a") == "n/a"
    assert C.g(3.000000000000002) == "3" and C.g(np.nan) == "an unknown value"
    assert C.time_text(0.6) == "0.6" and C.time_text(33.2) == "33" and C.time_text(3.0) == "3"
    assert C.nice(568) == 500 and C.nice(34) == 20 and C.nice(0.3) == 0.2 and C.nice(0) == 0


def test_all_censored_heat_map_says_why():
    ds = grid_ds(C.TC, np.full(6, 3.0), censored=np.ones(6), t_end=3.000000000000002)
    assert C.censoring(ds) == (6, 6, pytest.approx(3.0))
    fig, ax = plt.subplots()
    assert C.heatmap(ax, ds, C.TC, "E_s", "k_p", star="min") is None
    (s,) = sentences(fig)
    assert "all 6 runs censored at t_max = 3 min" in s.replace("\n", " ")
    assert not ax.images and not nan_texts(fig)
    plt.close(fig)


def test_heat_map_marks_have_legend_entries():
    # row E_s = 1: unique optimum at k_p = 4; row E_s = 4: a tie (no star); one censored, one
    # failed cell, one cell without a value
    ds = grid_ds(C.TC, [50.0, 30.0, 60.0, 40.0, 40.0, np.nan], censored=[0, 0, 1, 0, 0, 0],
                 t_end=60.0, failed=[0, 0, 0, 1, 0, 0])
    ds[C.TC].attrs["missing"] = "the run failed"
    fig, ax = plt.subplots()
    C.heatmap(ax, ds, C.TC, "E_s", "k_p", star="min")
    stars = [(round(ln.get_xdata()[0]), round(ln.get_ydata()[0])) for ln in ax.lines
             if ln.get_marker() == "*"]
    assert stars == [(1, 0)]
    keys = legend_texts(ax)
    assert keys[0] == "fastest $k_p$ at each $E_s$"
    assert "no star: tie in the row" in keys
    assert any(k.startswith("c: censored") and "t_{max}$ = 60 min" in k for k in keys)
    assert any(k.startswith("f: failed") for k in keys)
    assert any(k.startswith("no value: the run failed") for k in keys)
    assert_marks_keyed(fig)
    plt.close(fig)


def test_heat_map_without_marks_has_no_legend():
    ds = grid_ds("guidance", np.linspace(0.1, 0.6, 6))
    fig, ax = plt.subplots()
    C.heatmap(ax, ds, "guidance", "E_s", "k_p")
    assert ax.get_legend() is None
    plt.close(fig)


def test_lines_list_an_empty_hue_and_key_the_censored_points():
    mode = xr.Dataset({"mu_eff": (("E_s", "mode", "replicate"),
                                  np.array([[[1.0], [np.nan], [2.0]], [[1.5], [np.nan], [2.5]]]))},
                      coords=dict(E_s=[1.0, 4.0], mode=["C", "PS", "M"], replicate=[0]))
    fig, ax = plt.subplots()
    assert C.lines(ax, mode, "mu_eff", "E_s", hue="mode", colors=C.MODE_COLORS, labels=C.MODE_NAMES)
    keys = legend_texts(ax)
    assert "purse-string (PS)" not in keys                 # no line drawn for it ...
    assert any(k.startswith("purse-string (PS): no value") for k in keys)   # ... it says so
    assert {"crawling (C)", "mixed (M)"} <= set(keys)
    plt.close(fig)

    ds = grid_ds(C.TC, [30.0, 20.0, 60.0, 35.0, 25.0, 60.0], censored=[0, 0, 1, 0, 0, 1], t_end=60)
    fig, ax = plt.subplots()
    C.lines(ax, ds, C.TC, "E_s", hue="k_p")
    assert [t.get_text() for t in ax.texts].count("c") == 2
    assert_marks_keyed(fig)
    plt.close(fig)

    ds = grid_ds(C.TC, np.full(6, 60.0), censored=np.ones(6), t_end=60)
    fig, ax = plt.subplots()
    assert not C.lines(ax, ds, C.TC, "E_s", hue="k_p")
    assert "censored at t_max = 60 min" in sentences(fig)[0].replace("\n", " ")
    plt.close(fig)


def test_point_reason_lists_the_grid():
    ds = xr.Dataset({"v": (("point",), [1.0, 2.0])}, coords={"mode": ("point", ["C", "M"])})
    why = C.point_reason(ds, "AB/theta", None, mode="PS")
    assert why == "no point with mode = PS in the sweep (this scale's grid has mode = C, M only)"


# ------------------------------------------------------------------------------ figures
def degenerate_summary(config, figure, reps=1):
    """A reduced-scale summary whose closure-time panels have nothing to compare: every run
    censored at t_max = 10 min, one replicate, and mu_eff undefined for purse-string."""
    out = synthetic_summary(config, figure, reps=reps)
    for ds in out.values():
        shape = ds[C.TC].shape
        ds[C.TC] = (ds[C.TC].dims, np.full(shape, 10.000000000000002))
        ds["censored"] = (ds[C.TC].dims, np.ones(shape, int))
        ds["t_end"] = (ds[C.TC].dims, np.full(shape, 10.000000000000002))
        if "mode" in ds.dims and "PS" in list(ds["mode"].values):
            ds["mu_eff"] = ds["mu_eff"].where(ds["mode"] != "PS")
    return distinct_runs(out)


def distinct_runs(summ):
    """A run id of its own for every grid point (S11 pools distinct runs only)."""
    for name, ds in summ.items():
        rid = ds["run_id"]
        ds["run_id"] = (rid.dims, np.array([f"r{name}{i}" for i in range(rid.size)]).reshape(rid.shape))
    return summ


@pytest.mark.parametrize("figure", figures.IMPLEMENTED)
def test_no_nan_in_any_rendered_figure(quick, figure, tmp_path):
    """Synthetic values, a summary with nothing to compare and one without observables: no text
    of the figure reads 'nan' (or 'inf'), every mark has its legend entry."""
    for name, summ in (("values", synthetic_summary(quick, figure)),
                       ("degenerate", degenerate_summary(quick, figure)),
                       ("empty", synthetic_summary(quick, figure, with_values=False))):
        fig = render_figure(figure, summ, tmp_path / f"{name}.png", dpi=40)
        assert not nan_texts(fig), (name, nan_texts(fig))
        assert_marks_keyed(fig)
        plt.close(fig)


@pytest.mark.parametrize("figure", ["fig2", "fig3", "fig4", "s2", "s4", "s7", "s8", "s14"])
def test_all_censored_closure_panels_say_so(quick, figure, tmp_path):
    """Every closure-time panel of a summary whose runs were all censored is the sentence
    "all n runs censored at t_max = 10 min ..."."""
    fig = render_figure(figure, degenerate_summary(quick, figure), tmp_path / "x.png", dpi=40)
    said = [s.replace("\n", " ") for s in sentences(fig)]
    assert any("censored at t_max = 10 min" in s for s in said), said
    plt.close(fig)


def test_fig3_c_keys_the_significance_stars(quick, tmp_path):
    summ = synthetic_summary(quick, "fig3", reps=5, seed=3)
    ab = summ["AB"]
    # closure time rising with E_s at PS: a significant positive r
    es = ab["E_s"].broadcast_like(ab[C.TC])
    ab[C.TC] = ab[C.TC].where(ab["k_p"] != 1000.0, 10 * es + ab[C.TC] * 0.01)
    fig = render_figure("fig3", summ, tmp_path / "x.png", dpi=40)
    ax = [a for a in fig.axes if any(t.get_text() == "C" for t in a.texts)][0]
    assert any(t.get_text().startswith("***") for t in ax.texts)
    keys = legend_texts(ax)
    assert "*  p < 0.05" in keys and "no star: p >= 0.05" in keys
    assert_marks_keyed(fig)
    plt.close(fig)


def test_fig3_c_says_why_r_is_undefined(quick, tmp_path):
    fig = render_figure("fig3", degenerate_summary(quick, "fig3"), tmp_path / "x.png", dpi=40)
    said = " ".join(s.replace("\n", " ") for s in sentences(fig))
    assert "r undefined, only 2 runs, too few for a correlation" in said      # 2 E_s x 1 replicate
    fig = render_figure("fig3", degenerate_summary(quick, "fig3", reps=3), tmp_path / "x.png",
                                 dpi=40)
    said = " ".join(s.replace("\n", " ") for s in sentences(fig))
    assert "r undefined, no spread in t_c: all 6 runs censored at t_max = 10 min" in said
    assert "n/a" not in " ".join(all_texts(fig))
    plt.close(fig)


def test_s11_title_in_words(quick, tmp_path):
    fig = render_figure("s11", degenerate_summary(quick, "s11"), tmp_path / "x.png", dpi=40)
    title = fig.axes[0].get_title()
    assert title.startswith(r"Spearman $\rho$ undefined: all") and "censored at t_max = 10 min" in title
    assert any("hollow: censored" in k for k in legend_texts(fig.axes[0]))
    plt.close(fig)
    fig = render_figure("s11", distinct_runs(synthetic_summary(quick, "s11")), tmp_path / "y.png",
                                 dpi=40)
    assert re.match(r"Spearman \$\\rho\$ = -?\d\.\d\d \(p = ", fig.axes[0].get_title())
    plt.close(fig)


# ------------------------------------------------------------------------------ snapshots
class _Frames:
    def __init__(self, times):
        self.time = np.asarray(times, float)
        self.n_frames = self.time.size


@pytest.mark.parametrize("times, frames, want", [
    (np.arange(0, 3.01, 0.6), (15.0, 33.0, 64.0), [1, 3, 5]),      # a 3-min run: its fractions
    (np.arange(0, 100.1, 1.0), (15.0, 33.0, 64.0), [15, 33, 64]),  # long enough: the paper's
    (np.arange(0, 50.1, 1.0), (15.0, 33.0, 64.0), [15, 33, 50]),   # distinct: last frame for 64
    (np.arange(0, 3.01, 0.6), (30.0, 36.0, 42.0), [3, 4, 5]),      # late and close: stay late
    (np.arange(0, 3.01, 0.6), (5.0, 30.0, 60.0), [1, 3, 5]),       # t > 0: not the initial frame
    (np.arange(0, 3.01, 0.6), (0.0, 100.0), [0, 5]),
    (np.array([0.0, 1.0]), (5.0, 30.0, 60.0), [0, 1, 1]),          # too few frames: repeats
])
def test_distinct_frames(times, frames, want):
    assert list(F._distinct_frames(_Frames(times), frames)) == want


def test_distinct_frames_interior():
    idx = F._distinct_frames(_Frames(np.arange(0, 3.01, 0.6)), (15.0, 33.0, 64.0), interior=True)
    assert len(set(idx)) == 3 and idx.min() >= 1 and idx.max() <= 4


def snapshot_ds(times, requested, t_end=3.0):
    """Three square cells per snapshot with tractions on a 3 x 3 grid."""
    S = len(times)
    sq = np.array([[0, 1, 1, 0], [0, 0, 1, 1]], float)
    px = np.stack([np.stack([sq[0] + 2 * c for c in range(3)])] * S)
    py = np.stack([np.stack([sq[1] for c in range(3)])] * S)
    g = np.arange(3.0) * 2
    rng = np.random.default_rng(0)
    return xr.Dataset(dict(
        poly_x=(("snapshot", "cell", "corner"), px), poly_y=(("snapshot", "cell", "corner"), py),
        cell_mode=(("snapshot", "cell"), np.tile([0, 1, 2], (S, 1))),
        time=(("snapshot",), np.asarray(times, float)),
        requested_time=(("snapshot",), np.asarray(requested, float)),
        Tx=(("snapshot", "grid_y", "grid_x"), rng.normal(0, 100, (S, 3, 3))),
        Ty=(("snapshot", "grid_y", "grid_x"), rng.normal(0, 100, (S, 3, 3))),
        wound_cx=(("snapshot",), np.ones(S)), wound_cy=(("snapshot",), np.ones(S)),
    ), coords=dict(grid_x=g, grid_y=g), attrs=dict(t_end=t_end))


def test_fig1_snapshots_distinct_keyed_and_scaled(quick):
    snap = snapshot_ds([0.6, 1.8, 3.0], [15.0, 33.0, 64.0])
    fig = figures.plot("fig1", synthetic_summary(quick, "fig1"), fields={"CF/snapshots": snap})
    titles = [ax.get_title() for ax in fig.axes if ax.get_title().startswith("t = ")]
    assert [t.split("\n")[0] for t in titles] == ["t = 0.6 min", "t = 1.8 min", "t = 3 min"]
    assert "(paper: 15 min; run ends at 3 min)" in titles[0]
    keyed = [ax for ax in fig.axes if {"bulk", "crawling", "purse-string"} <= set(legend_texts(ax))]
    assert len(keyed) == 1 and "traction (cells on substrate)" in legend_texts(keyed[0])
    keys = quiver_keys(fig)
    assert len(keys) == 3 and len(set(keys)) == 1 and keys[0].endswith(" Pa")   # one scale
    assert not nan_texts(fig)
    plt.close(fig)


def test_fig1_repeated_frame_says_why():
    snap = snapshot_ds([3.0, 3.0, 3.0], [15.0, 33.0, 64.0])
    fig = figures.plot("fig1", {}, fields={"CF/snapshots": snap})
    said = " ".join(s.replace("\n", " ") for s in sentences(fig))
    assert said.count("the run has no further frame: t = 3 min is shown in panel 1 already") == 2
    plt.close(fig)

