import numpy as np
import pytest

import woundheal.observables as O
from synthetic import make_trajectory


def test_t1_rates_from_the_log(traj):
    """Default synthetic log: 8 events, one outer-boundary (excluded), one flip/flip-back pair
    3 steps apart (excluded from the net rate), one pair 30 steps apart (kept), two
    wound-boundary events."""
    tc_hr = float(traj["closure_time"]) / 60.0
    r = O.t1_rates(traj)
    assert int(r["t1_count"]) == 7
    assert float(r["t1_rate"]) == pytest.approx(7 / tc_hr)
    assert float(r["t1_rate_per_cell"]) == pytest.approx(7 / tc_hr / 60)
    assert float(r["t1_rate_wound_boundary"]) == pytest.approx(2 / tc_hr)
    assert float(r["t1_rate_net"]) == pytest.approx(5 / tc_hr)
    assert r["t1_rate"].attrs["units"] == "hr-1"
    log = O.t1_log(traj)
    assert list(log["reversal_of"].values[:2]) == [1, 0]
    assert np.all(log["reversal_of"].values[2:] == -1)


def test_reversal_by_cell_swap_and_window():
    dt = 3.6 / 60
    ev = [(1.0, 0, 10, 11, (1, 2, 3, 4)), (1.0 + 2 * dt, 0, 12, 13, (3, 4, 1, 2)),  # cells swapped
          (5.0, 0, 20, 21, (5, 6, 7, 8)), (5.0 + 11 * dt, 0, 20, 21, (7, 8, 5, 6))]  # 11 steps: too late
    ds = make_trajectory(t_max_min=12.0, displacement=None, with_substrate=False, t1_events=ev)
    log = O.t1_log(ds)
    assert list(log["reversal_of"].values) == [1, 0, -1, -1]
    r = O.t1_rates(ds)
    assert float(r["t1_rate_net"]) == pytest.approx(2 / (float(ds["time"][-1]) / 60))


def test_window_excludes_events_after_closure():
    ev = [(1.0, 0, 1, 2, (0, 1, 2, 3)), (500.0, 0, 3, 4, (0, 1, 2, 3))]
    ds = make_trajectory(displacement=None, with_substrate=False, t1_events=ev)
    assert int(O.t1_rates(ds)["t1_count"]) == 1


def test_leading_edge_loss(traj):
    le = O.leading_edge_loss(traj)
    assert le["initial"] == 12 and le["fractional_loss"] == 0 and le["reached"]
    assert le["removal_t1s"] == 1  # the kind-1 event at 20 min precedes A = 0.2 A0


def test_empty_log():
    ds = make_trajectory(n_rings=3, t_max_min=6.0, displacement=None, with_substrate=False, t1_events=None)
    r = O.t1_rates(ds)
    assert int(r["t1_count"]) == 0 and float(r["t1_rate"]) == 0.0 and float(r["t1_rate_net"]) == 0.0
