"""Surface Evolver, the paper's own engine, evaluates the same cell energy: its vertex forces
(`m 0; g`, then `v_force`) must match ours on one of our tissues."""
import numpy as np
import pytest

from woundheal.model import topology
from woundheal.model.energy import cell_forces
from woundheal.studies.evolver import evolver_available, evolver_forces

K, A0, GAMMA, P0 = 0.2, 100.0, 20.0, 36.0


@pytest.mark.skipif(evolver_available() is None,
                    reason="Surface Evolver not installed (apt-get install evolver-nox failed or not run)")
def test_forces_match_surface_evolver(holed_patch):
    st = holed_patch
    topology.refine(st, 3.0, 1.0, 1.0)  # add 2-valent vertices, as in a run
    st.compact()
    n = st.n_vert
    polys = [list(st.cells[i, :st.cell_n[i]]) for i in range(st.n_cells)]
    fx = np.zeros(st.capacity)
    fy = np.zeros(st.capacity)
    cell_forces(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, -2 * GAMMA * P0, fx, fy)
    ev = evolver_forces(st.x[:n], st.y[:n], polys, K, A0, GAMMA, -2 * GAMMA * P0)
    ours = np.column_stack([fx[:n], fy[:n]])
    scale = np.abs(ours).max()
    assert scale > 1.0
    assert np.allclose(ev, ours, atol=1e-6 * scale, rtol=1e-6), np.abs(ev - ours).max()
