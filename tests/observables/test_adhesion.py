import numpy as np
import pytest

import woundheal.observables as O


def test_bond_angles_by_mode(traj):
    """Synthetic bonds: crawling-only vertices pull 5 deg off radial, purse-string-only ones
    80 deg off; vertices shared by a crawling and a PS cell are excluded (A41)."""
    s = O.bond_angles(traj)
    assert s["psi"].attrs["units"] == "deg"
    psi, mode = s["psi"].values, s["mode"].values
    assert set(np.unique(mode)) == {1, 2}
    assert np.allclose(psi[mode == 1], 5.0, atol=1e-6)
    assert np.allclose(psi[mode == 2], 80.0, atol=1e-6)
    assert psi.min() >= 0 and psi.max() <= 90
    fr = O.bond_angle_fractions(s)
    assert fr["crawling_below45"] == 1.0 and fr["purse_string_below45"] == 0.0
    h = O.bond_angle_histogram(s)
    assert h.sizes == {"mode": 2, "psi": 9}
    assert float(h.sel(mode="crawling").sum() * 10) == pytest.approx(1.0)
    assert float(h.sel(mode="crawling", psi=5.0)) * 10 == pytest.approx(1.0)


def test_bond_angles_window_and_exclusion(traj):
    s = O.bond_angles(traj)
    assert s["time"].max() <= float(traj["closure_time"]) + 1e-9
    # t = 0: cell 0 is PS, cells 1-11 crawl. Ring 0 has 12 x 22 - 12 x 4 = 216 distinct vertices
    # (neighbours share a radial side of 4); the 2 x 4 on cell 0's sides are crawl/PS-shared
    t0 = s["time"].values == 0
    assert int(t0.sum()) == 216 - 8
    assert int((s["mode"].values[t0] == 2).sum()) == 22 - 8


def test_geometric_bond_angle_variant(traj):
    """The A41 variant reads the bond's geometric vector (vertex minus its node's current position),
    not the planted force directions (5 and 80 deg), on the frames with stored displacements only,
    and refuses a run without them."""
    s = O.bond_angles(traj, geometric=True)
    assert s.attrs["geometric"] == 1 and s["psi"].size > 0
    psi, mode = s["psi"].values, s["mode"].values
    force = O.bond_angles(traj)
    assert not np.allclose(psi[mode == 1], 5.0, atol=1e-3) or not np.allclose(psi[mode == 2], 80.0, atol=1e-3)
    sub_t = np.asarray(traj["substrate_time"].values, float)
    assert set(np.unique(s["time"].values)) <= set(sub_t.tolist())
    no_sub = traj.drop_vars([v for v in ("node_ux", "node_uy") if v in traj])
    with pytest.raises(ValueError, match="substrate displacements"):
        O.bond_angles(no_sub, geometric=True)
