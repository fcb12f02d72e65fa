import numpy as np
import pytest
import xarray as xr

import woundheal.observables as O
from woundheal import Params
from woundheal.observables.cli import format_summary
from synthetic import make_trajectory


def small(k_p, seed):
    return make_trajectory(n_rings=3, displacement=None, with_substrate=False, seed=seed,
                           params=dict(k_p=k_p), v=20.0 + k_p)


def test_summary_is_scalar_with_units(traj):
    s = O.summarize(traj)
    for k, v in s.data_vars.items():
        assert v.ndim == 0, k
        assert "units" in v.attrs and "long_name" in v.attrs, k
    for k in ("closure_time", "closure_time_5pct", "censored", "mean_strain_energy", "t1_rate",
              "guidance", "guidance_all", "mu_eff", "mu_eff_ratio", "mean_traction_magnitude",
              "edge_traction_r_mean", "circularity", "roughness"):
        assert k in s, k
    assert float(s["closure_time"]) == pytest.approx(float(traj["closure_time"]))
    assert float(s["guidance"]) == 1.0
    assert s["mu_eff"].attrs["units"] == "nN hr um-1"
    # every parameter is a 0-d coordinate, plus seed and replicate
    for name in Params().to_dict():
        assert name in s.coords and s.coords[name].ndim == 0
    assert int(s["seed"]) == 3 and int(s["replicate"]) == 3
    assert "Fig" in s["mean_strain_energy"].attrs["figure"]


def test_summary_without_coords_is_the_summary_with_them_dropped(traj, traj_censored):
    """``coords=False`` builds the Dataset from the bare variables: the same variables, values,
    attributes and order as building it with the parameters' coordinates and dropping them."""
    for t in (traj, traj_censored):
        a = O.summarize(t)
        a = a.drop_vars(list(a.coords))
        b = O.summarize(t, coords=False)
        xr.testing.assert_identical(a, b)
        assert list(a.variables) == list(b.variables) and a.attrs == b.attrs
        assert not b.coords


def test_summaries_stack_into_a_grid(tmp_path):
    runs = [O.summarize(small(kp, seed)) for kp in (0.0, 4.0) for seed in (1, 2)]
    grid = O.stack_runs(runs, dims=("k_p",))
    assert grid["closure_time"].dims == ("k_p", "replicate")
    assert grid.sizes == {"k_p": 2, "replicate": 2}
    assert list(grid["k_p"].values) == [0.0, 4.0] and list(grid["replicate"].values) == [1, 2]
    # closing speed 20 + k_p um/hr: faster closure at k_p = 4, same for both replicates
    ct = grid["closure_time"].values
    assert np.all(ct[1] < ct[0]) and np.allclose(ct[:, 0], ct[:, 1])
    assert grid["closure_time"].attrs["units"] == "min"
    # the plain xarray route gives the same table
    cat = xr.concat(runs, dim="run").set_index(run=["k_p", "replicate"]).unstack("run")
    assert np.allclose(cat["closure_time"].transpose("k_p", "replicate").values, ct)
    # a summary survives netCDF, bool parameters included
    p = tmp_path / "s.nc"
    runs[0].to_netcdf(p)
    back = xr.open_dataset(p)
    assert bool(back["t1"]) is True and float(back["closure_time"]) == float(runs[0]["closure_time"])
    back.close()


def test_missing_geometry_is_explained():
    ds = make_trajectory(n_rings=3, displacement=None, with_substrate=False, with_geometry=False)
    s = O.summarize(ds)
    assert np.isfinite(float(s["closure_time"]))
    assert np.isnan(float(s["guidance"])) and "geometry" in s["guidance"].attrs["missing"]
    assert np.isfinite(float(s["t1_rate"]))
    # the printed line of a missing observable points to the note [k] that gives its reason
    text = format_summary(s).splitlines()
    line = next(ln for ln in text if ln.split()[:1] == ["guidance"])
    assert "nan" in line and line.rstrip().endswith("]"), line
    k = line.rstrip().rsplit("[", 1)[1].rstrip("]")
    note = next(ln for ln in text if ln.startswith(f"[{k}] "))
    assert s["guidance"].attrs["missing"] in note and "--set output_geometry=true" in note, note


def test_cli_observe(traj, tmp_path, capsys):
    from woundheal.cli import main

    run = tmp_path / "run.nc"
    traj.to_netcdf(run)
    out = tmp_path / "obs.nc"
    assert main(["observe", str(run), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "closure_time" in printed and "mu_eff" in printed
    s = xr.open_dataset(out)
    assert float(s["closure_time"]) == pytest.approx(float(traj["closure_time"]))
    s.close()
    assert not list(tmp_path.glob("*.tmp-*"))
    assert main(["observe", str(tmp_path / "missing.nc")]) == 2


def test_headline_states_censoring_and_checks_signs(traj, traj_censored):
    from woundheal.observables.cli import headline

    s = O.summarize(traj, traction_stride=10)
    h = headline(s)
    assert f"closure time {float(traj['closure_time']):.4g} min" in h[0]
    assert "nN um" in h[0] and "hr-1" in h[0] and "G = 1" in h[0]
    assert h[1].startswith("signs: finite and physically signed")
    assert float(s["area_ratio_final"]) <= 0.01 and s["area_ratio_final"].attrs["units"] == "1"
    c = O.summarize(traj_censored)
    hc = headline(c)
    assert "censored (not closed by t_end = 30 min" in hc[0]
    # the censored fixture records no strain energy: the check says so instead of passing
    assert "NOT finite" in hc[1] and "mean_strain_energy" in hc[1]
    bad = s.copy()
    bad["guidance"] = bad["guidance"] * 0 - 0.2
    assert "guidance" in headline(bad)[1]
