import math

import numpy as np
import pytest

import woundheal.observables as O
from synthetic import analytic_closure_time, make_trajectory

R0, V, M = 15.0, 14.0, 96  # radius um, closing speed um/hr, wound polygon vertices
POLY = math.sqrt(M * math.sin(2 * math.pi / M) / (2 * math.pi))  # R_eff / R of a regular M-gon


def test_closure_time_matches_analytic(traj):
    c = O.closure_times(traj)
    assert float(c["closure_time"]) == pytest.approx(analytic_closure_time(R0, V))
    assert float(c["closure_time_5pct"]) == pytest.approx(analytic_closure_time(R0, V, fraction=0.05))
    assert int(c["censored"]) == 0
    assert c["closure_time"].attrs["units"] == "min"
    # agrees with the scalar the simulator writes
    assert float(c["closure_time"]) == pytest.approx(float(traj["closure_time"]))


def test_censored_run(traj_censored):
    c = O.closure_times(traj_censored)
    assert np.isnan(float(c["closure_time"])) and int(c["censored"]) == 1
    assert float(c["closure_time_capped"]) == pytest.approx(30.0)
    s = O.summarize(traj_censored)
    assert int(s["censored"]) == 1 and np.isnan(float(s["closure_time"]))
    assert s["mean_strain_energy"].attrs.get("missing")  # no displacements and no SE series
    assert float(s["t_end"]) == pytest.approx(30.0)


def test_area_ratio_and_effective_radius(traj):
    t = traj["time"].values / 60.0
    R = R0 - V * t
    assert np.allclose(O.area_ratio(traj).values, (R / R0) ** 2)
    assert np.allclose(O.effective_radius(traj).values, POLY * R)


@pytest.mark.parametrize("smooth", [False, True])
def test_edge_velocity_is_the_closing_speed(traj, smooth):
    v = O.edge_velocity(traj, smooth=smooth)
    assert v.attrs["units"] == "um hr-1"
    assert np.allclose(v.values, -V * POLY, rtol=1e-9)  # R_eff is linear in t: every stencil exact


def test_central_difference_stencils():
    from woundheal.observables.closure import central_difference, moving_average

    t = np.arange(10.0)
    y = t ** 2
    d = central_difference(t, y, 2)
    assert np.allclose(d[2:-2], 2 * t[2:-2])  # exact for a quadratic
    assert d[1] == pytest.approx(2.0) and d[0] == pytest.approx(1.0) and d[-1] == pytest.approx(17.0)
    assert np.allclose(moving_average(np.ones(7)), 1.0)


def test_purse_string_coverage(traj):
    cov = O.purse_string_coverage(traj).values
    geo = O.purse_string_coverage_geometric(traj).values
    assert np.allclose(cov, geo)
    t = traj["time"].values
    # 12 equal wound segments, cell s switching at 5 s min
    expect = np.minimum(np.floor(t / 5.0 + 1e-9) + 1, 12) / 12
    assert np.allclose(cov, expect)


def test_closure_timescale_and_edge_speed_fit(traj):
    v, r2 = O.edge_speed_fit(traj)
    assert v == pytest.approx(V * POLY, rel=1e-6) and r2 == pytest.approx(1.0)
    tau = float(O.closure_timescale(traj))
    # the analytic area of the synthetic wound, A(t)/A(0) = (1 - V t / R0)^2 (the polygon factor
    # cancels), fitted the way the spec's S12 analog says: ln A over A in [0.05, 1] A(0)
    t = np.asarray(traj["time"].values, float)               # min
    a = (1 - V * t / 60.0 / R0) ** 2
    m = (a >= 0.05) & (t <= analytic_closure_time(R0, V))
    expect = -1.0 / np.polyfit(t[m], np.log(a[m]), 1)[0]
    assert tau == pytest.approx(expect, rel=1e-3)
    assert O.closure_timescale(traj).attrs["units"] == "min"


def test_no_closure_threshold_violation_when_area_grows():
    ds = make_trajectory(v=-5.0, t_max_min=6.0, displacement=None, with_substrate=False, t1_events=None)
    c = O.closure_times(ds)
    assert int(c["censored"]) == 1
