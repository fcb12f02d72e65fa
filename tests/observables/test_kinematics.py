import numpy as np
import pytest

import woundheal.observables as O
from woundheal.observables.kinematics import (guidance_from_arrays, signed_angle, theta_bin_index,
                                              velocity_correlation_arrays)
from synthetic import make_trajectory


def test_radial_inflow_gives_full_guidance(traj):
    """A purely radial inward flow: theta = 0 for every cell, G = 1 (Fig 4C upper bound)."""
    th = O.theta_samples(traj)
    assert th["theta"].size > 100
    assert np.abs(th["theta"].values).max() < 1e-6
    assert O.guidance(traj) == 1.0
    assert O.guidance_all(traj) == 1.0
    p = O.theta_distribution(th["theta"].values)
    assert p.sizes["theta"] == 24
    assert float(p.sel(theta=0.0)) * (2 * np.pi / 24) == pytest.approx(1.0)
    assert float((p * (2 * np.pi / 24)).sum()) == pytest.approx(1.0)
    assert O.circular_variance(th["theta"].values) == pytest.approx(0.0, abs=1e-12)


def test_near_wound_selection(traj):
    th = O.theta_samples(traj, within=10.0)
    f = O.frames(traj)
    d = f.centroid_wound_distance
    # only ring-0 cells (centroids 4.6-11 um from the edge as ring 0 thickens) are ever chosen
    assert set(np.unique(th["cell"].values)) == set(range(12))
    t_idx = np.searchsorted(f.time, th["time"].values)
    assert np.all(d[t_idx, th["cell"].values] <= 10)
    expect = np.isfinite(f.centroid_velocity[0]) & (d <= 10)
    assert th["theta"].size == expect.sum()


def test_isotropic_random_velocities():
    rng = np.random.default_rng(7)
    n = 4000
    x, y = rng.uniform(-100, 100, n), rng.uniform(-100, 100, n)
    vx, vy = rng.normal(size=n), rng.normal(size=n)
    G = guidance_from_arrays(x, y, vx, vy, 0.0, 0.0)
    assert abs(G - 0.5) < 4 * 0.5 / np.sqrt(n)
    th = signed_angle(-x, -y, vx, vy)
    cnt = np.bincount(theta_bin_index(th), minlength=24)
    assert cnt.min() > 0.7 * n / 24  # flat
    num, npairs, v2, nv = velocity_correlation_arrays(x, y, vx, vy, 2.0, 40)
    c = num / np.maximum(npairs, 1) / (v2 / nv)
    assert np.all(np.abs(c[npairs > 2000]) < 0.06)  # no correlation at any r > 0


def test_signed_angle_convention():
    assert signed_angle(1.0, 0.0, 0.0, 1.0) == pytest.approx(np.pi / 2)  # CCW positive
    assert signed_angle(1.0, 0.0, -1.0, 0.0) == pytest.approx(np.pi)  # (-pi, pi]
    assert signed_angle(1.0, 0.0, -1.0, -1e-300) == pytest.approx(np.pi)


def test_velocity_kymograph_radial_flow(traj):
    k = O.velocity_kymograph(traj)
    assert k["v_r"].attrs["units"] == "um hr-1" and k["r"].attrs["units"] == "um"
    vr = k["v_r"].values[1:-1]
    ok = np.isfinite(vr)
    assert np.all(vr[ok] < 0)  # inward
    assert np.nanmax(k["abs_v_theta"].values) < 1e-9  # no swirl
    # incompressible inflow: v_r = -R v / r; compare at a frame and bin occupied by ring 2
    f = 20
    t = traj["time"].values[f] / 60
    R = 15 - 14 * t
    row = k.isel(time=f)
    occ = np.nonzero(np.isfinite(row["v_r"].values))[0]
    for b in occ:
        r = float(row["r"][b])
        assert float(row["v_r"][b]) == pytest.approx(-R * 14 / r, rel=0.12)
    kb = O.velocity_kymograph(traj, by="boundary")
    a = np.abs(kb["v_r"].values[1:-1])
    occ = np.isfinite(a).any(axis=0)
    prof = np.array([np.mean(col[np.isfinite(col)]) for col in a[:, occ].T])
    assert np.argmax(prof) == 0  # fastest next to the wound (C13 shape)


def test_speed_profile_band_width_and_near_edge_speeds_of_radial_inflow(traj):
    """Incompressible inflow v_r = -R v / r (R = 15 - 14 t um, v = 14 um/hr): the early profile
    falls with distance from the boundary as R v / (R + d), no swirl, and the band where |v_r|
    exceeds half its edge value ends near d = R + 2 d_first (a 5-um bin)."""
    lo, hi = 0.0, 10.0
    prof = O.speed_profile(traj, lo, hi)
    assert prof["abs_v_r"].attrs["units"] == "um hr-1" and prof["d"].attrs["units"] == "um"
    occ = np.nonzero(prof["n"].values > 0)[0]
    assert occ.size >= 3
    vr = prof["abs_v_r"].values[occ]
    assert np.all(np.diff(vr) < 0)
    R = 15 - 14 * 5.0 / 60  # mid-window
    for b, v in zip(occ, vr):
        d = float(prof["d"][b])
        assert v == pytest.approx(R * 14 / (R + d), rel=0.25)
    assert np.nanmax(prof["abs_v_theta"].values) < 1e-9
    w = O.radial_band_width(traj)
    assert w.attrs["units"] == "um"
    wv = w.values[1:30]
    assert np.isfinite(wv).all()
    # |v_r| halves where R + d = 2 (R + d_1), d_1 ~ 4.5 um the first ring's centroid distance:
    # d ~ 23 um at R = 14, and the band narrows as R shrinks (C14's trend)
    assert np.all((wv >= 17.5) & (wv <= 32.5))
    assert np.all(np.diff(wv) <= 0) and wv[-1] < wv[0]
    ne = O.near_edge_speeds(traj, lo, hi, d_near=10.0)
    assert float(ne["abs_v_theta"]) < 1e-9 and float(ne["ratio"]) < 1e-9
    assert float(ne["abs_v_r"]) == pytest.approx(float(np.average(vr[prof["d"].values[occ] < 10],
                                                                  weights=prof["n"].values[occ][prof["d"].values[occ] < 10])), rel=1e-6)


def test_swirl_gives_azimuthal_velocity():
    ds = make_trajectory(omega=0.5, t_max_min=6.0, displacement=None, with_substrate=False)
    k = O.velocity_kymograph(ds)
    assert np.nanmin(k["abs_v_theta"].values[1:-1]) > 0
    assert O.guidance(ds) == 1.0  # radial component still inward
    assert float(O.near_edge_speeds(ds, 0.0, 6.0, d_near=20.0)["ratio"]) > 0


def test_velocity_correlation_radial_flow(traj):
    c = O.velocity_correlation(traj)
    assert c.dims == ("t_over_tc", "r") and c.attrs["units"] == "1"
    row = c.sel(t_over_tc=0.3).values
    fin = np.isfinite(row)
    assert row[fin][0] > 0.8  # neighbours move together
    assert row[fin].min() < -0.3  # opposite sides of the wound move oppositely (C27)
    xi = O.correlation_length(c.sel(t_over_tc=0.3))
    assert 10 < xi < 60


def test_correlation_length_interpolation():
    import xarray as xr

    cv = xr.DataArray([np.nan, 0.5, 0.2, -0.1], dims="r", coords={"r": [1.0, 3.0, 5.0, 7.0]})
    assert O.correlation_length(cv) == pytest.approx(5.0 + 2 * 0.2 / 0.3)
    assert O.correlation_length(cv, np.exp(-1)) == pytest.approx(3 + 2 * (0.5 - np.exp(-1)) / 0.3)
    # an anti-correlated sub-cellular bin before the peak is skipped; a sparse bin is ignored
    cv = xr.DataArray([-0.5, 0.4, 0.3, -0.2], dims="r", coords={"r": [1.0, 3.0, 5.0, 7.0]})
    assert O.correlation_length(cv) == pytest.approx(5.0 + 2 * 0.3 / 0.5)
    assert O.correlation_length(cv, 0.45) == pytest.approx(3 * 0.55 / 0.6)  # peak below level
    cv = cv.assign_coords(n_pairs=("r", [3, 50, 50, 50]))
    assert O.correlation_length(cv) == pytest.approx(5.0 + 2 * 0.3 / 0.5)
    # several leading anti-correlated bins, the second lower than the first (as on a crawling
    # simulator run): they are skipped, not taken for the peak
    cv = xr.DataArray([-0.2, -0.21, 0.11, 0.25, 0.2, -0.1], dims="r",
                      coords={"r": [1.0, 3.0, 5.0, 7.0, 9.0, 11.0]})
    assert O.correlation_length(cv) == pytest.approx(9.0 + 2 * 0.2 / 0.3)
    assert O.correlation_length(cv, np.exp(-1)) == pytest.approx(7.0 * (1 - np.exp(-1)) / 0.75)
    # nothing positive at all: from C_vv(0) = 1 to the first bin
    cv = xr.DataArray([-0.1, -0.2], dims="r", coords={"r": [1.0, 3.0]})
    assert O.correlation_length(cv) == pytest.approx(1.0 / 1.1)
