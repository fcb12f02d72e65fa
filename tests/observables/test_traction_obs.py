import math

import numpy as np
import pytest

import woundheal.observables as O
from woundheal.model import traction as TR


def analytic_Tr(r, t_min, tc_min, law="paper", E_s=4.0, nu=1 / 3, h_s=5.0, amp=0.5, w=12.0):
    """T_r (Pa) of the synthetic field u = amp (1 - t/tc)/w (x, y) exp(-r^2/2w^2)."""
    lam, mu = TR.lame(E_s, nu, law)
    s = amp * max(0.0, 1 - t_min / tc_min) / w
    g = s * np.exp(-r ** 2 / (2 * w * w))
    return -h_s * (lam + 2 * mu) * g * r * (r ** 2 / w ** 2 - 4) / w ** 2 * 1e3


def test_strain_energy_series_recorded_vs_recomputed(traj):
    rec = O.strain_energy_series(traj, source="recorded")
    new = O.strain_energy_series(traj, source="displacements")
    assert rec.attrs["units"] == "nN um"
    assert np.allclose(rec.values, new.values, rtol=1e-5)  # float32 storage of u
    m = O.mean_strain_energy(traj)
    t = traj["time"].values
    assert m["value"] == pytest.approx(np.trapezoid(rec.values, t) / t[-1], rel=1e-5)
    assert not m["censored"] and m["window"] == pytest.approx(t[-1])
    net = O.strain_energy_series(traj, law="network")
    assert net.attrs["law"] == "network"
    assert np.all(net.values[:-1] < rec.values[:-1])  # network law is softer in dilation


def test_no_substrate_falls_back_to_recorded(traj, traj_nosub):
    s_full = O.summarize(traj)
    s = O.summarize(traj_nosub)
    assert float(s["mean_strain_energy"]) == pytest.approx(float(s_full["mean_strain_energy"]), rel=1e-6)
    assert s["mean_strain_energy"].attrs["source"].startswith("recorded")
    for k in ("mean_traction_magnitude", "mu_eff", "edge_traction_r_mean", "traction_rel_rms_paper"):
        assert np.isnan(float(s[k]))
        assert s[k].attrs["missing"] == O.traction_obs.NO_SUBSTRATE
    with pytest.raises(ValueError, match="not recorded"):
        O.traction_field(traj_nosub, 10.0)


def test_traction_field_units_and_shape(traj):
    fld = O.traction_field(traj, [0.0, 12.0])
    assert fld["Tx"].attrs["units"] == "Pa" and fld["U"].attrs["units"] == "Pa"
    assert fld["Tx"].dims == ("time", "y", "x")
    assert list(fld["time"].values) == pytest.approx([0.0, 12.0])
    # under_tissue marks an annulus: wound (hole) and outside the tissue are -1
    lab = fld["under_tissue"].isel(time=0)
    X, Y = np.meshgrid(fld["x"].values, fld["y"].values)
    r = np.hypot(X, Y)
    assert np.all(lab.values[r < 14.5] == -1) and np.all(lab.values[(r > 16) & (r < 55)] >= 0)
    # the grid T_r matches the continuum formula
    f = fld.isel(time=1)
    tr = (f["Tx"].values * X + f["Ty"].values * Y) / np.maximum(r, 1e-9)
    exact = analytic_Tr(r, 12.0, float(traj["closure_time"]))
    m = (r > 2) & (r < 40)
    assert np.sqrt(np.mean((tr[m] - exact[m]) ** 2)) < 0.03 * np.abs(exact[m]).max()


def test_edge_force_and_effective_friction(traj):
    """F_r under the ring-0 cells equals the integral of the analytic T_r over their annulus;
    the outward (crawling-like) traction with a closing wound gives mu_eff < 0."""
    ser = O.traction_series(traj)
    tc = float(traj["closure_time"])
    for t in (6.0, 24.0, 42.0):
        i = int(np.argmin(np.abs(ser["time"].values - t)))
        tm = float(ser["time"][i])
        R = 15 - 14 * tm / 60
        r1 = math.sqrt(24.0 ** 2 - 15 ** 2 + R ** 2)
        rr = np.linspace(R, r1, 2001)
        F = np.trapezoid(analytic_Tr(rr, tm, tc) * 1e-3 * 2 * np.pi * rr, rr)
        assert float(ser["F_r"][i]) == pytest.approx(F, rel=0.05)
    mu = O.effective_friction(traj)
    v = O.edge_velocity(traj, smooth=True).values
    F = ser["F_r"].values
    assert mu["mu_eff"] < 0 and mu["n_frames"] == F.size
    assert mu["mu_eff"] == pytest.approx(np.mean(F / v[ser["frame"].values]))
    assert mu["ratio"] == pytest.approx(F.mean() / v.mean())


def test_traction_kymograph_matches_continuum(traj):
    k = O.traction_kymograph(traj)
    assert k["T_r"].attrs["units"] == "Pa" and k.attrs["by"] == "centre"
    tc = float(traj["closure_time"])
    row = k.isel(time=10)
    tm = float(row["time"])
    occ = np.nonzero(row["n_points"].values > 30)[0][1:-1]  # annuli fully under the tissue
    exact = analytic_Tr(row["r"].values[occ], tm, tc)
    got = row["T_r"].values[occ]
    assert np.abs(got - exact).max() < 0.05 * np.abs(exact).max()
    assert np.nanmax(np.abs(row["T_theta"].values[occ])) < 0.03 * np.abs(exact).max()
    kb = O.traction_kymograph(traj, by="boundary")
    assert kb["r"].attrs["long_name"].endswith("boundary")


def test_method_comparison_smooth_field(traj):
    """For a smooth field the grid method with the network's own law reproduces the direct
    spring tractions (C09); the paper's law overweights dilation (spec A27)."""
    c = O.traction_comparison(traj, times=(12.0, 30.0))
    net = c.sel(law="network")
    assert np.all(net["rel_rms"].values < 0.1) and np.all(net["r_x"].values > 0.99)
    pap = c.sel(law="paper")
    assert np.all(pap["rel_rms"].values > net["rel_rms"].values)
    assert np.all(pap["r_y"].values > 0.95)
