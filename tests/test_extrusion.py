"""Edge extrusion (topology.extrude_edge_cells): an outer-boundary cell squeezed below
extrude_area A0 leaves the tissue instead of inverting; the mesh stays valid, the wound loop is
untouched, and a run that never hits the threshold is unchanged."""
import numpy as np
import pytest

from woundheal import topology
from woundheal.mesh import _check_topology


def _outer_cells(st, bs):
    ef = bs[0]
    return [i for i in range(st.n_cells) if st.cell_n[i] > 0
            and np.any(ef[i, :st.cell_n[i]] == 2) and not np.any(ef[i, :st.cell_n[i]] == 1)]


def test_extruding_outer_cells_keeps_the_mesh_and_the_wound(holed_patch):
    st = holed_patch
    bs = topology.boundary(st)
    wound_before = np.sort(bs[5][bs[4] != 2])
    outer = _outer_cells(st, bs)
    assert outer
    n_alive = int(st.alive[:st.n_vert].sum())
    # a threshold above every area makes every outer, non-wound cell a candidate
    ext = topology.extrude_edge_cells(st, bs, 1e9)
    assert ext, "no cell could be extruded"
    done = {e[0] for e in ext}
    assert done <= set(outer)
    for c, area, nv, nbrs in ext:
        assert st.cell_n[c] == 0 and st.mode[c] == 0 and area > 0 and c not in nbrs
    assert _check_topology(st.cells, st.cell_n, st.alive) < 0
    after = topology.boundary(st)
    np.testing.assert_array_equal(np.sort(after[5][after[4] != 2]), wound_before)
    assert int(st.alive[:st.n_vert].sum()) == n_alive - sum(e[2] for e in ext)
    # every live vertex still belongs to a cell
    used = np.zeros(st.n_vert, bool)
    for i in range(st.n_cells):
        used[st.cells[i, :st.cell_n[i]]] = True
    assert not np.any(st.alive[:st.n_vert] & ~used)


def test_nothing_below_the_threshold_changes_nothing(holed_patch):
    st = holed_patch
    cells = st.cells.copy()
    assert topology.extrude_edge_cells(st, topology.boundary(st), 1e-6) == []
    np.testing.assert_array_equal(st.cells, cells)


@pytest.mark.slow
def test_extrusion_off_is_bit_identical_when_no_cell_collapses():
    from woundheal import Params, simulate

    a = simulate(Params(t_max=6.0, N=60, R=8.0, relax_time=2.0), seed=3)
    b = simulate(Params(t_max=6.0, N=60, R=8.0, relax_time=2.0, extrude_area=0.0), seed=3)
    np.testing.assert_array_equal(a["wound_area"].values, b["wound_area"].values)
    assert int(a.attrs.get("n_extruded", 0)) == 0
