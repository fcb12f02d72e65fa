"""Short runs of the full model: trajectory contents, reproducibility, clear errors."""
import json
import math

import numpy as np
import pytest
import xarray as xr

import woundheal
from woundheal import Params
from woundheal.model.simulation import Simulation, SimulationError
from woundheal.model.trajectory import read, write


@pytest.fixture(scope="module")
def short_run():
    return woundheal.simulate(Params(t_max=3.0, output_substrate=True), seed=7)


def test_trajectory_layout_and_units(short_run, tmp_path):
    ds = short_run
    for name in ("wound_area", "wound_perimeter", "purse_string_fraction", "tissue_energy",
                 "substrate_strain_energy", "substrate_spring_energy", "t1_count", "vertex_x",
                 "cell_vertices", "cell_mode", "vertex_bound", "node_ux", "closure_time"):
        assert name in ds, name
    for name, v in ds.variables.items():
        assert "units" in v.attrs, name
    assert ds.time.attrs["units"] == "min" and ds.time.values[0] == 0.0
    assert ds.attrs["censored"] == 1 and math.isnan(float(ds.closure_time))
    assert json.loads(ds.attrs["params"])["t_max"] == 3.0
    f0 = ds.isel(time=0)
    # the wound loop polygon reproduces the recorded area (CW loop, negative signed area)
    wv = f0.wound_loop_vertex.values
    wv = wv[wv >= 0]
    x, y = f0.vertex_x.values[wv], f0.vertex_y.values[wv]
    a = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    assert -a == pytest.approx(float(f0.wound_area), rel=1e-9)
    # the wound polygon is inscribed in the R = 15 um circle; at the calibrated reading's vertex
    # spacing (L_max = 20 um: junction vertices and one per segment) it covers 95-97 % of it
    assert 0.93 * math.pi * 15 ** 2 < float(f0.wound_area) < math.pi * 15 ** 2
    assert (f0.cell_mode.values == 1).sum() == int(f0.n_wound_cells)
    p = tmp_path / "run.nc"
    write(ds, p)
    back = read(p)
    assert not list(tmp_path.glob("*.tmp-*"))
    xr.testing.assert_identical(back.drop_attrs(), ds.drop_attrs())


@pytest.mark.parametrize("compression", ["integers", "all", "none"])
def test_compression_is_lossless_and_touches_only_its_arrays(short_run, tmp_path, compression):
    import netCDF4

    from woundheal.model.cli import COMPRESSION_CHOICES
    from woundheal.model.trajectory import COMPRESSION

    assert tuple(COMPRESSION) == COMPRESSION_CHOICES
    p = tmp_path / "run.nc"
    write(short_run, p, compression)
    xr.testing.assert_identical(read(p).drop_attrs(), short_run.drop_attrs())
    with netCDF4.Dataset(p) as nc:
        zlib = {k: bool(v.filters()["zlib"]) for k, v in nc.variables.items() if v.ndim >= 2}
    kinds = {k: short_run[k].dtype.kind for k in zlib}
    assert "f" in kinds.values() and "i" in kinds.values()
    want = {"integers": lambda k: k in "iub", "all": lambda k: True, "none": lambda k: False}[compression]
    assert zlib == {k: want(kind) for k, kind in kinds.items()}


def test_unknown_compression_is_refused_before_writing(short_run, tmp_path):
    with pytest.raises(ValueError, match="compression must be one of integers, all, none"):
        write(short_run, tmp_path / "run.nc", "zstd")
    assert not list(tmp_path.iterdir())


def test_rerun_is_bit_identical(short_run):
    again = woundheal.simulate(Params(t_max=3.0, output_substrate=True), seed=7)
    xr.testing.assert_identical(again.drop_attrs(), short_run.drop_attrs())
    other = woundheal.simulate(Params(t_max=3.0, output_substrate=True), seed=8)
    assert not np.array_equal(other.wound_area.values, short_run.wound_area.values)


def test_purse_string_switches_every_wound_cell_at_k_p_1000():
    ds = woundheal.simulate(Params(t_max=1.0, k_p=1000.0, output_geometry=False), seed=3)
    assert float(ds.purse_string_fraction[0]) == 0.0
    assert (ds.purse_string_fraction.values[1:] >= 0.95).all()


def test_crawling_never_switches():
    ds = woundheal.simulate(Params(t_max=2.0, k_p=0.0, output_geometry=False), seed=3)
    assert (ds.purse_string_fraction.values == 0).all()


def test_runaway_displacement_stops_with_advice():
    sim = Simulation(Params(reading="literal", f_p=60.0, k_on=0.0, k_off=1e4, dt=36.0), seed=1)
    with pytest.raises(SimulationError) as e:
        for _ in range(20):
            sim.step()
    msg = str(e.value)
    assert "step" in msg and "um in one step" in msg and "f_p" in msg and "try dt <=" in msg


def test_nan_stops_with_the_step_named():
    sim = Simulation(Params(), seed=1)
    sim.st.x[5] = np.nan
    with pytest.raises(SimulationError, match=r"step 0 .*NaN"):
        sim.step()
