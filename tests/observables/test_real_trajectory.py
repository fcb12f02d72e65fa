"""The observables on a real short simulation: the trajectory contract, seen from the analysis
side (slow: runs the simulator)."""
import numpy as np
import pytest

import woundheal
import woundheal.observables as O

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def real():
    return woundheal.simulate(woundheal.Params(t_max=10, output_substrate=True), seed=1)


def test_contract_geometry(real):
    f = O.frames(real)
    assert f.has_geometry and f.has_substrate
    _ = f.wound_cells
    assert f.edge_issues == dict(reversed_wound_edges=0, unowned_wound_edges=0)
    # leading-edge cells by geometry are exactly the cells with a wound mode
    assert np.array_equal(f.wound_cells, f.mode > 0)
    assert np.array_equal(f.wound_cells.sum(axis=1), real["n_wound_cells"].values)
    A, _, _, _ = f.cells
    assert np.nanmin(A) > 0  # CCW cells
    from woundheal.observables import _kernels as K
    for t in range(f.n_frames):
        lx, ly, st = f.loop_xy(t)
        for q in range(st.size - 1):
            assert K.signed_area(lx[st[q]:st[q + 1]], ly[st[q]:st[q + 1]]) < 0  # clockwise wound
    cov = O.purse_string_coverage_geometric(real).values
    assert np.allclose(cov, real["purse_string_fraction"].values, atol=0.01)
    assert np.allclose(O.tissue_energy(real).values, real["tissue_energy"].values, rtol=1e-9)


def test_contract_strain_energy(real):
    rec = O.strain_energy_series(real, source="recorded").values
    new = O.strain_energy_series(real, source="displacements").values
    assert np.allclose(new, rec, rtol=1e-5, atol=1e-9)


def test_summary_runs(real):
    s = O.summarize(real)
    assert int(s["censored"]) == int(real.attrs["censored"])
    ct = float(real["closure_time"])
    assert (np.isnan(ct) and np.isnan(float(s["closure_time"]))) or float(s["closure_time"]) == ct
    for k in ("mean_strain_energy", "mean_traction_magnitude", "guidance", "t1_rate"):
        assert np.isfinite(float(s[k])), k
