"""Figure fields of Fig 2F-G, S2 A-D, S3, S5, S9, S10 C-D and S15 (woundheal.figures.fields), on
tiny trajectories simulated once per module (40 cells, 3 simulated minutes, geometry and
substrate stored every frame), and the figures drawn from them."""
import shutil

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from woundheal import observables as obs
from woundheal.pipeline.render import render_figure
from woundheal.pipeline.runs import failed_run
from woundheal.figures import fields as F

pytestmark = pytest.mark.slow

BASE = dict(N=40, t_max=3.0, relax_time=2.0, output_geometry=True, output_substrate=True,
            substrate_every=1)
SCENES = {
    "M": dict(k_p=4.0),
    "C": dict(k_p=0.0),
    "PS": dict(k_p=1000.0),
    "flower_PS": dict(k_p=1000.0, shape="flower", flower_eps=0.2),
    "ellipse": dict(k_p=0.0, shape="ellipse", AR=4.0, N=100),   # 40 cells cannot hold AR = 4
    "no_t1": dict(k_p=4.0, t1=False),
}


@pytest.fixture(scope="module")
def trajs(tmp_path_factory):
    """{scene: path} of the tiny trajectories, plus "failed": the record of a failed run."""
    from woundheal import Params, simulate
    from woundheal.model.tissue import TissueError

    d = tmp_path_factory.mktemp("fields_more")
    out = {}
    for name, kw in SCENES.items():
        p = Params(**{**BASE, **kw})
        out[name] = d / f"{name}.nc"
        simulate(p, seed=1).to_netcdf(out[name])
    p = Params(**BASE)
    out["failed"] = d / "failed.nc"
    failed_run(p, 1, "rfailed", 0, TissueError("no annulus")).to_netcdf(out["failed"])
    return out


def _two_replicates(tmp_path, src):
    """The same trajectory under two replicate names (pooling doubles every count)."""
    paths = [tmp_path / "rep0.nc", tmp_path / "rep1.nc"]
    for p in paths:
        shutil.copy(src, p)
    return paths


# ------------------------------------------------------------------------- Fig 2F, 2G
def test_edge_curvature_bins_and_pools_the_samples(trajs, tmp_path):
    one = F.edge_curvature([trajs["flower_PS"]])
    s = obs.edge_velocity_curvature(trajs["flower_PS"])
    k, v = s["kappa"].values, s["v_n"].values
    ok = np.isfinite(k) & np.isfinite(v)
    k, v = k[ok], v[ok]
    assert one.attrs["n_samples"] == k.size > 50
    assert int(one["n"].sum()) + one.attrs["n_outside"] == k.size
    # a bin mean is the mean of the samples whose curvature falls in the bin
    b = int(np.argmax(one["n"].values))
    lo, hi = F.KAPPA_EDGES[b], F.KAPPA_EDGES[b + 1]
    sel = (k >= lo) & (k < hi)
    assert float(one["v_n_mean"][b]) == pytest.approx(v[sel].mean())
    assert float(one["slope"]) == pytest.approx(np.polyfit(k, v, 1)[0])
    assert one["v_n_mean"].attrs["units"] == "um hr-1" and one["kappa_bin"].attrs["units"] == "um-1"
    two = F.edge_curvature(_two_replicates(tmp_path, trajs["flower_PS"]), max_samples=100)
    assert two.attrs["n_samples"] == 2 * k.size and two.attrs["n_replicates"] == 2
    assert two.sizes["sample"] == 100
    np.testing.assert_allclose(two["v_n_mean"].values, one["v_n_mean"].values, equal_nan=True)


def test_wound_outlines_are_the_closed_wound_loops(trajs):
    wo = F.wound_outlines([trajs["flower_PS"]], n_outlines=4)
    f = obs.frames(trajs["flower_PS"])
    lx, ly, start = f.loop_xy(0)
    n = start[1] - start[0]
    assert float(wo["time"][0]) == 0.0 and float(wo["time"][-1]) == pytest.approx(f.closure["window"])
    x = wo["outline_x"].values[0]
    np.testing.assert_array_equal(x[:n], lx[:n])
    assert x[n] == x[0] and np.isnan(x[n + 1])          # closed on itself, then a separator
    m = wo["edge_mode"].values
    assert set(np.unique(m[np.isfinite(m)])) <= {1.0, 2.0}
    assert np.isfinite(wo["roughness"].values).all()


def test_snapshot_at_fraction_takes_the_frame_and_shape_index(trajs):
    sn = F.snapshot_at_fraction([trajs["M"]], (0.5, 0.9))
    f = obs.frames(trajs["M"])
    want = np.array([0.5, 0.9]) * f.closure["window"]
    idx = [int(np.argmin(np.abs(f.time - t))) for t in want]
    np.testing.assert_allclose(sn["time"].values, f.time[idx])
    q = obs.shape_index(trajs["M"]).values[idx]
    np.testing.assert_allclose(sn["shape_index"].values, q)
    assert float(sn["mean_shape_index"][0]) == pytest.approx(np.nanmean(q[0]))
    assert "Tx" not in sn                                 # no tractions unless asked for


# ------------------------------------------------------------------------- S2 A-D
def test_traction_maps_are_the_grid_tractions(trajs):
    tm = F.traction_maps([trajs["M"]], times=(0.0, 5.0), traction_stride=2)
    f = obs.frames(trajs["M"])
    assert float(tm["time"][1]) == pytest.approx(f.time[-1])   # 5 min is past the 3-min run
    tf = obs.traction_field(trajs["M"], time=float(f.time[-1]))
    np.testing.assert_allclose(tm["Tx"].values[1], tf["Tx"].values[0, ::2, ::2])
    assert tm["Tx"].attrs["units"] == "Pa"


def test_traction_kymographs_are_the_replicate_mean(trajs, tmp_path):
    ky = F.traction_kymographs(_two_replicates(tmp_path, trajs["C"]))
    one = obs.traction_kymograph(trajs["C"], by="centre", bin_width=2.0, r_max=F.KYMO_R_MAX)
    np.testing.assert_allclose(ky["T_r"].values, one["T_r"].values, equal_nan=True)
    np.testing.assert_allclose(ky["T_theta"].values, one["T_theta"].values, equal_nan=True)
    assert set(ky.data_vars) == {"T_r", "T_theta"} and "substrate_time" in ky.dims


# ------------------------------------------------------------------------- S3
def test_bond_angle_field_histograms(trajs):
    ba = F.bond_angle_field([trajs["M"]])
    s = obs.bond_angles(trajs["M"])
    assert "mode" not in ba.dims                          # would clash with the swept mode
    for ct, m in (("crawling", 1), ("purse_string", 2)):
        n = int((s["mode"].values == m).sum())
        assert int(ba["n_bonds"].sel(cell_type=ct)) == n
        if n:
            p = ba["P_psi"].sel(cell_type=ct)
            assert float((p * ba.attrs["bin_width"]).sum()) == pytest.approx(1.0)
    # stacking two points with a swept "mode" coordinate, as figure_fields does
    st = xr.concat([ba, ba], dim="point").assign_coords(mode=("point", ["C", "M"]))
    assert st["P_psi"].dims == ("point", "cell_type", "psi")


def test_adhesion_snapshot_bonds_match_bond_angles(trajs):
    sn = F.adhesion_snapshot([trajs["M"]], fraction=0.5)
    t = float(sn["time"][0])
    s = obs.bond_angles(trajs["M"])
    at = s["time"].values == t
    np.testing.assert_allclose(np.sort(sn["bond_psi"].values), np.sort(s["psi"].values[at]))
    assert sn["bond_fx"].attrs["units"] == "nN"
    assert set(np.unique(sn["bond_mode"].values)) <= {1, 2}


# ------------------------------------------------------------------------- S5, S9, S10
def test_morphology_of_the_elongated_wound(trajs):
    mo = F.morphology([trajs["ellipse"]], times=(0.0, 6.0))
    assert float(mo["wound_aspect_ratio"][0]) == pytest.approx(4.0, rel=0.15)
    assert mo.sizes["snapshot"] == 2 and "Tx" not in mo


def test_before_closure_registered_at_nine_tenths(trajs):
    bc = F.FIELD_FUNCS["before_closure"]([trajs["no_t1"]])
    assert float(bc["fraction_of_tc"][0]) == 0.9
    assert {"shape_index", "poly_x", "cell_mode"} <= set(bc.data_vars)


# ------------------------------------------------------------------------- S15
def test_traction_methods_blocks_and_comparison(trajs):
    tm = F.traction_methods([trajs["M"]], times=(3.0,), view=20.0, block=1)
    f = obs.frames(trajs["M"])
    dt = obs.direct_traction_field(trajs["M"], time=3.0)
    x0, y0 = dt["x0"].values, dt["y0"].values
    cx, cy = (float(v[0]) for v in f.centre("initial"))
    inside = (np.abs(x0 - cx) <= 20.0) & (np.abs(y0 - cy) <= 20.0)
    # one node per block: the nodes themselves, in lattice order
    np.testing.assert_allclose(np.sort(tm["node_x"].values), np.sort(x0[inside]))
    np.testing.assert_allclose(np.sort(tm["Tx_direct"].values[0]),
                               np.sort(dt["Tx_direct"].values[0][inside]), equal_nan=True)
    cmp = obs.traction_comparison(trajs["M"], times=(3.0,))
    np.testing.assert_allclose(tm["rel_rms"].values[:, 0], cmp["rel_rms"].values[:, 0])
    big = F.traction_methods([trajs["M"]])                 # the S15 times, 3x3 blocks
    assert big.sizes["snapshot"] == 3 and big["Tx_grid"].attrs["units"] == "Pa"
    assert big.sizes["lattice_block"] < tm.sizes["lattice_block"] * 9


def test_block_mean_ignores_nan():
    v = np.array([[1.0, np.nan, 3.0, 5.0]])
    np.testing.assert_allclose(F._block_mean(v, np.array([0, 0, 1, 1]), 2), [[1.0, 4.0]])


# ------------------------------------------------------------------------- robustness, assembly
NEW = ("edge_curvature", "wound_outlines", "velocity_field_half", "traction_maps",
       "traction_kymographs", "bond_angles", "adhesion_snapshot", "morphology", "before_closure",
       "traction_methods", "kymographs", "snapshots", "theta", "cvv", "velocity_field")


@pytest.mark.parametrize("name", NEW)
def test_failed_runs_give_a_placeholder(trajs, name):
    ds = F.FIELD_FUNCS[name]([trajs["failed"]])
    assert not ds.data_vars and "failed" in ds.attrs["missing"]


def test_failed_replicate_is_skipped(trajs):
    ds = F.edge_curvature([trajs["failed"], trajs["flower_PS"]])
    assert ds.attrs["n_replicates"] == 1


def _runs_table(root, trajs, sweep, dim, points):
    """A grid table and runs directory like the workflow's, one replicate per point."""
    rows = []
    for i, (value, scene) in enumerate(points):
        rid = f"r{sweep}{i}"
        (root / rid).mkdir(parents=True)
        shutil.copy(trajs[scene], root / rid / "rep0.nc")
        row = dict(sweep=sweep, run_id=rid, replicate=0, dims=dim or "")
        if dim:
            row[dim] = value
        rows.append(row)
    return rows


FIGURE_POINTS = {
    "fig1": ("CF", None, [(None, "M")]),
    "fig2": ("FG", "mode", [("C", "flower_PS"), ("PS", "flower_PS"), ("M", "flower_PS"),
                            ("CS", "flower_PS")]),
    "s2": ("AD", "mode", [("C", "C"), ("PS", "PS"), ("M", "M")]),
    "s3": ("AE", "mode", [("C", "C"), ("PS", "PS"), ("M", "M")]),
    "s5": ("AC", "mode", [("C", "ellipse"), ("PS", "ellipse"), ("M", "failed")]),
    "s9": ("A", "p0", [(3.0, "M"), (4.0, "no_t1")]),
    "s10": ("AF", "t1", [(True, "M"), (False, "no_t1")]),
    "s15": ("AD", None, [(None, "M")]),
}


@pytest.mark.parametrize("figure", sorted(FIGURE_POINTS))
def test_figure_fields_and_render(trajs, tmp_path, config, figure):
    """figure_fields stacks the new fields over the sweep's points, they survive netCDF, and the
    figure renders from them (a failed point draws its placeholder)."""
    from .test_figures import synthetic_summary

    sweep, dim, points = FIGURE_POINTS[figure]
    root = tmp_path / "runs"
    table = pd.DataFrame(_runs_table(root, trajs, sweep, dim, points))
    inputs = sorted(root.glob("*/rep0.nc"))
    fl = F.figure_fields(figure, table, inputs)
    assert set(fl) == {f"{sweep}/{n}" for n in F.FIELDS[figure][sweep]}
    for ds in fl.values():
        if dim:
            assert ds.sizes["point"] == len(points) and dim in ds.coords
        assert ds.nbytes < 2e6
    F.write_fields(fl, tmp_path / "fields.nc")
    back = F.read_fields(tmp_path / "fields.nc")
    summ = synthetic_summary(dict(config, scale="quick"), figure)
    fig = render_figure(figure, summ, tmp_path / f"{figure}.png", dpi=50, fields=back)
    assert (tmp_path / f"{figure}.png").stat().st_size > 5_000
    # drawn from real trajectories: no "nan" on the canvas, every mark keyed (issue 18, item 5)
    from .test_figure_texts import assert_marks_keyed, nan_texts

    assert not nan_texts(fig), nan_texts(fig)
    assert_marks_keyed(fig)


def test_snapshot_rows_are_at_distinct_times(trajs):
    """The paper's Fig 1C, S2 A, S5 and S15 times lie past the end of a 3-minute run: the
    snapshots are then at the same fractions of the run, at distinct frames, in order."""
    f = obs.frames(trajs["M"])
    for field, kw in ((F.snapshots, dict(replicate=0)), (F.traction_maps, {}),
                      (F.traction_methods, {})):
        ds = field([trajs["M"]], **kw)
        t = ds["time"].values
        assert t.size == 3 and np.all(np.diff(t) > 0) and t[-1] == pytest.approx(f.time[-1]), (field, t)
        assert float(ds.attrs["t_end"]) == pytest.approx(f.time[-1])
    mo = F.morphology([trajs["ellipse"]])
    assert np.all(np.diff(mo["time"].values) > 0)


@pytest.mark.parametrize("figure", sorted(FIGURE_POINTS))
def test_new_figures_without_fields_say_so(config, tmp_path, figure):
    from .test_figures import synthetic_summary

    from .test_figures import placeholders

    summ = synthetic_summary(dict(config, scale="quick"), figure, with_values=False)
    fig = render_figure(figure, summ, tmp_path / "x.png", dpi=40, fields={})
    # the trajectory panels say which fields are missing (not an empty or crashed panel)
    sweep = FIGURE_POINTS[figure][0]
    texts = placeholders(fig)
    assert any(f"fields {sweep}/" in t and "not built" in t for t in texts), texts
    assert (tmp_path / "x.png").stat().st_size > 1_000
