"""Cell removal below extrude_area A0: edge extrusion (topology.extrude_edge_cells) of an
outer-boundary cell, absorption into a neighbour (topology.absorb_small_cells) of any other.
The mesh stays valid, the wound loop is untouched, absorption conserves the covered area, and
a run that never hits the threshold is unchanged."""
import numpy as np
import pytest

from woundheal.model import topology
from woundheal.model.geometry import cell_geometry
from woundheal.model.mesh import check_topology
from woundheal.model.simulation import Simulation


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
    assert check_topology(st.cells, st.cell_n, st.alive) < 0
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


def test_absorbing_cells_keeps_the_mesh_the_wound_and_the_area(holed_patch):
    from woundheal.model.mesh import check_mesh

    st = holed_patch
    bs = topology.boundary(st)
    wound_before = np.sort(bs[5][bs[4] != 2])
    outer_before = np.sort(bs[5][bs[4] == 2])
    A, _, _, _ = cell_geometry(st.cells, st.cell_n, st.x, st.y)
    covered = A[st.cell_n > 0].sum()
    n_alive = int(st.alive[:st.n_vert].sum())
    on_wound = {i for i in range(st.n_cells) if np.any(bs[0][i, :st.cell_n[i]] == 1)}
    # the wound-edge cells first, then every cell is a candidate (interior and outer alike)
    out = topology.absorb_small_cells(st, 1e9, exclude=set(range(st.n_cells)) - on_wound)
    assert out, "no wound-edge cell was absorbed"
    out += topology.absorb_small_cells(st, 1e9)
    assert len(out) >= 10
    for c, area, nv, j in out:
        assert st.cell_n[c] == 0 and st.mode[c] == 0 and st.cell_n[j] > 0 and j != c
    check_mesh(st.cells, st.cell_n, st.x, st.y, st.alive, "after absorption")
    vc, vcn = st.vc.copy(), st.vcn.copy()
    st.rebuild_adjacency()
    for v in range(st.n_vert):
        assert sorted(vc[v, :vcn[v]]) == sorted(st.vc[v, :st.vcn[v]])
    after = topology.boundary(st)
    np.testing.assert_array_equal(np.sort(after[5][after[4] != 2]), wound_before)
    np.testing.assert_allclose(np.sort(after[5][after[4] == 2]), outer_before)
    A2, _, _, _ = cell_geometry(st.cells, st.cell_n, st.x, st.y)
    np.testing.assert_allclose(A2[st.cell_n > 0].sum(), covered, rtol=1e-12)
    assert int(st.alive[:st.n_vert].sum()) == n_alive - sum(e[2] for e in out)


def test_absorption_below_the_threshold_changes_nothing(holed_patch):
    st = holed_patch
    cells = st.cells.copy()
    assert topology.absorb_small_cells(st, 1e-6) == []
    np.testing.assert_array_equal(st.cells, cells)


@pytest.mark.slow
def test_fast_self_propulsion_absorbs_instead_of_inverting():
    """v0 = 30 um/hr, k_p = 1000, seed 1 (the extremes corner): an interior cell squeezed into
    a folded strip went through zero area at 80 min and stopped the run; with absorption the
    run goes on, the absorbed cells' loops are empty and their absorbers' are not."""
    from woundheal import Params

    # the literal reading, where this squeeze was measured (with mobility 10 the cell mechanics
    # resist v0 = 30 um/hr ten times better and no cell gets that small in 95 min)
    sim = Simulation(Params(v0=30.0, k_p=1000.0, t_max=95.0, reading="literal"), seed=1)
    sim.run()
    st = sim.st
    ev = [e for e in sim.extrusion_events if e[4] >= 0]
    assert ev and sim.st.t * 60.0 >= 95.0 - 1e-6
    assert check_topology(st.cells, st.cell_n, st.alive) < 0
    for _, c, area, _, j in ev:
        assert 0.0 < area < 2.0 and st.cell_n[c] == 0 and j != c


def test_absorption_that_would_retrace_the_loops_at_a_pinch_is_undone():
    """A hole touching the outer boundary at one vertex (a pinch): absorbing the square moves a
    boundary edge to another cell, and the loops traced through the pinch change (the wound
    would vanish), so the absorption is undone and the mesh is as before."""
    from woundheal.model.state import SimState

    P = {"p0": (0, 0), "p1": (2, 0), "p2": (2, 2), "p3": (0, 2), "u": (1, 2.5), "w": (2.5, 3),
         "t": (-1, 3), "s": (-1, 0), "r1": (4, 0), "r2": (4, 2)}
    idx = {k: i for i, k in enumerate(P)}
    xy = 10.0 * np.array(list(P.values()), float)
    polys = [["p0", "p1", "p2", "p3"], ["p0", "p3", "u", "p2", "w", "t", "s"],
             ["p1", "r1", "r2", "p2"]]
    st = SimState.from_polygons(xy[:, 0], xy[:, 1], [[idx[v] for v in p] for p in polys])
    before = topology.boundary(st)
    assert before[6] == 1 and sorted(before[4]) == [1, 2]
    cells, vcn = st.cells.copy(), st.vcn.copy()
    assert topology.absorb_small_cells(st, 1e9, exclude={1, 2}) == []
    np.testing.assert_array_equal(st.cells, cells)
    np.testing.assert_array_equal(st.vcn, vcn)
    assert sorted(topology.boundary(st)[4]) == [1, 2]


def test_an_inverted_cell_is_reported_not_removed():
    """A cell that went through zero area within one step (here: mirrored by hand) is not
    extruded or absorbed; the next force evaluation stops the run naming the step, the cell,
    its area and the advice."""
    from woundheal import Params
    from woundheal.model.simulation import SimulationError

    sim = Simulation(Params(N=40, R=5.0, relax_time=2.0, t_max=1.0), seed=1)
    st = sim.st
    bs = topology.boundary(st)
    interior = [i for i in range(st.n_cells) if st.cell_n[i] > 0 and not bs[0][i, :st.cell_n[i]].any()]
    c = interior[0]
    v = st.cells[c, :st.cell_n[c]]
    cx, cy = st.x[v].mean(), st.y[v].mean()
    # shrink towards the centroid and mirror: a small cell of negative area
    st.x[v] = cx - 0.05 * (st.x[v] - cx)
    assert topology.absorb_small_cells(st, 2.0) == []
    assert topology.extrude_edge_cells(st, bs, 2.0) == []
    with pytest.raises(SimulationError, match=r"step 0 \(t = 0\.00 min, seed 1\): cell \d+ inverted "
                                              r"\(area -[0-9.e-]+ um\^2\).*reduce dt"):
        sim.step()
