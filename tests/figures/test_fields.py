"""Figure fields (woundheal.figures.fields): the trajectory-derived panel data, from the tiny
fig1 DAG of the end-to-end test (3 runs of 3 simulated minutes) and from hand-made inputs."""
import numpy as np
import pytest
import xarray as xr

from woundheal import observables as obs
from woundheal.io.netcdf import read_summary
from woundheal.figures import fields as F

pytestmark = pytest.mark.slow


def _cf_runs(wd):
    s = read_summary(wd / "results" / "fig1" / "summary.nc")
    rid = str(s["CF"].attrs.get("run_id", "")) or None
    runs = sorted((wd / "results" / "runs").glob("*/rep0.nc"))
    for r in runs:
        with xr.open_dataset(r) as ds:
            if "node_ux" in ds and "vertex_x" in ds:
                return [r]
    raise AssertionError(f"no run with geometry and substrate among {runs} ({rid})")


def test_fig1_fields_written(tiny_run):
    wd, _ = tiny_run
    fl = F.read_fields(wd / "results" / "fig1" / "fields.nc")
    assert set(fl) == {"CF/snapshots", "CF/kymographs"}
    snap, ky = fl["CF/snapshots"], fl["CF/kymographs"]
    assert snap.sizes["snapshot"] == 3
    assert {"poly_x", "poly_y", "cell_mode", "Tx", "Ty"} <= set(snap.data_vars)
    assert {"v_r", "abs_v_theta", "T_r"} <= set(ky.data_vars)
    assert ky["v_r"].attrs["units"] == "um hr-1" and ky["T_r"].attrs["units"] == "Pa"


def test_snapshot_polygons_are_the_trajectory_cells(tiny_run):
    wd, _ = tiny_run
    paths = _cf_runs(wd)
    snap = F.snapshots(paths, times=(0.0, 100.0), replicate=0)
    f = obs.frames(paths[0])
    for s, t in ((0, 0), (1, f.n_frames - 1)):   # 100 min is past the 3-min run: its last frame
        assert float(snap["time"][s]) == pytest.approx(f.time[t])
        c = 5
        slots = f.cv[t, c][f.cv[t, c] >= 0]
        np.testing.assert_array_equal(snap["poly_x"].values[s, c, :slots.size], f.vx[t, slots])
        assert np.isnan(snap["poly_x"].values[s, c, slots.size:]).all()
        np.testing.assert_array_equal(snap["cell_mode"].values[s], f.mode[t])
    # the area of the drawn polygons is the cells' area (shoelace on the padded rows)
    A, _, _, _ = f.cells
    x, y = snap["poly_x"].values[0], snap["poly_y"].values[0]
    for c in range(5):
        ok = np.isfinite(x[c])
        xs, ys = x[c][ok], y[c][ok]
        area = 0.5 * abs(np.dot(xs, np.roll(ys, -1)) - np.dot(ys, np.roll(xs, -1)))
        assert area == pytest.approx(abs(A[0, c]), rel=1e-9)


def test_replicate_mean_of_one_is_the_replicate(tiny_run):
    wd, _ = tiny_run
    paths = _cf_runs(wd)
    ky = F.kymographs(paths)
    one = obs.velocity_kymograph(paths[0], by="centre", bin_width=2.0, r_max=F.KYMO_R_MAX)
    np.testing.assert_allclose(ky["v_r"].values, one["v_r"].values, equal_nan=True)
    assert ky.attrs["n_replicates"] == 1


def test_nanmean_stack_outer_joins_time():
    a = xr.Dataset({"v": (("time",), [1.0, 2.0, 3.0])}, coords={"time": [0.0, 1.0, 2.0]})
    b = xr.Dataset({"v": (("time",), [3.0, 4.0])}, coords={"time": [0.0, 1.0]})
    m = F._nanmean_stack([a, b])
    np.testing.assert_allclose(m["v"].values, [2.0, 3.0, 3.0])   # the longer run alone at t=2


def test_median_replicate():
    class R:
        def __init__(self, tc):
            self.closure = {"tc": tc}
    fr = [R(50.0), R(np.nan), R(30.0), R(40.0), R(np.nan)]
    # sorted: 30, 40, 50, censored, censored -> the median is 50 (index 0)
    assert F.median_replicate(fr) == 0
    assert F.median_replicate([R(10.0), R(20.0)]) == 0


def test_figures_without_fields_say_so(config):
    """A trajectory panel whose fields are missing is drawn as 'not available', not an error."""
    import matplotlib.pyplot as plt

    from woundheal.figures import plot

    from .test_figures import placeholders, synthetic_summary

    for fig, sweep in (("fig1", "CF"), ("fig4", "AB"), ("s13", "AC")):
        f = plot(fig, synthetic_summary(config, fig), fields={})
        texts = placeholders(f)
        assert any(f"fields {sweep}/" in t and "not built" in t for t in texts), (fig, texts)
        plt.close(f)


def test_velocity_field_has_velocities_past_the_end_of_a_short_run(tiny_run):
    """Fig 4A asks for 30 min; a 3-minute run gives its last frame with a velocity (the central
    difference is NaN on the very last frame)."""
    wd, _ = tiny_run
    paths = _cf_runs(wd)
    snap = F.FIELD_FUNCS["velocity_field"](paths)
    f = obs.frames(paths[0])
    assert float(snap["time"][0]) == pytest.approx(f.time[-2])
    assert np.isfinite(snap["vx"].values[0]).sum() > 0.9 * f.n_cells
