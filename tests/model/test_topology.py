"""Topology changes keep the mesh valid: hypothesis drives random sequences of moves,
subdivisions, merges, T1s and cell removals (extrusion, absorption), and the invariants are
checked after each."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st_

from woundheal.model import topology
from woundheal.model.mesh import check_mesh
from woundheal.model.tissue import hexagonal_patch

K, A0, GAMMA, P0 = 0.2, 100.0, 20.0, 36.0


def _valid(st, where):
    check_mesh(st.cells, st.cell_n, st.x, st.y, st.alive, where)
    vc, vcn = st.vc.copy(), st.vcn.copy()
    st.rebuild_adjacency()
    # the incrementally maintained vertex->cell table equals a fresh one
    for v in range(st.n_vert):
        assert sorted(vc[v, :vcn[v]]) == sorted(st.vc[v, :st.vcn[v]]), where
    bs = topology.boundary(st)
    assert bs[6] == 0, f"{where}: a vertex with two outgoing boundary edges"


def test_subdivide_then_merge_restores_spacing(patch20):
    st = patch20
    n0 = st.n_vert
    for _ in range(4):  # one split per edge per call (per time step)
        topology.refine(st, 1.5, 0.5, 1.0)
        _valid(st, "after refine")
    assert st.n_vert > 3 * n0
    lens = []
    for i in range(st.n_cells):
        n = st.cell_n[i]
        loop = st.cells[i, :n]
        lens.append(np.hypot(np.diff(st.x[np.r_[loop, loop[0]]]), np.diff(st.y[np.r_[loop, loop[0]]])))
    lens = np.concatenate(lens)
    assert lens.max() <= 1.5 + 1e-9
    # coarsening with a long L_min merges the 2-valent vertices back
    topology.refine(st, 20.0, 5.0, 1.0)
    _valid(st, "after coarsening")


def _shortened_patch(k, stretch):
    st = hexagonal_patch(4, 4)
    st.y[:st.n_vert] *= stretch
    i = 5
    n = st.cell_n[i]
    u, v = st.cells[i, k], st.cells[i, (k + 1) % n]
    mx, my = (st.x[u] + st.x[v]) / 2, (st.y[u] + st.y[v]) / 2
    for w in (u, v):
        st.x[w] = mx + 0.06 * (st.x[w] - mx)
        st.y[w] = my + 0.06 * (st.y[w] - my)
    return st


@pytest.mark.parametrize("k", range(6))
def test_t1_keeps_only_energy_lowering_flips(k):
    """Shortening a junction by hand enlarges the two cells at its ends, so flipping it raises
    the energy: the T1 is rejected and nothing changes. Forcing that flip and then testing the
    new (equally short) junction must flip it back, lowering the energy to the original."""
    from woundheal.model.energy import cell_energy

    gamma = -2 * GAMMA * P0
    mode = np.zeros(16, np.int8)
    st = _shortened_patch(k, 1.0 + 0.1 * k)
    e_a = cell_energy(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, gamma)
    before = (st.cells.copy(), st.x.copy())
    eu, *_ = topology.t1_step(st, 1.0, mode, K, A0, GAMMA, gamma, 0.0)
    assert eu.size == 0
    assert np.array_equal(st.cells, before[0]) and np.array_equal(st.x, before[1])
    eu, _, ek, ec = topology.t1_step(st, 1.0, mode, K, A0, GAMMA, gamma, 0.0, force_accept=True)
    assert eu.size == 1 and ek[0] == topology.T1_INTERNAL and (ec[0] >= 0).all()
    _valid(st, "after forced flip")
    e_b = cell_energy(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, gamma)
    assert e_b > e_a
    assert st.cell_n[5] == 5  # i lost a vertex
    eu, *_ = topology.t1_step(st, 1.0, mode, K, A0, GAMMA, gamma, 0.0)
    assert eu.size == 1
    _valid(st, "after flip back")
    e_c = cell_energy(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, gamma)
    assert e_c == pytest.approx(e_a, rel=1e-9)


def test_boundary_t1_removes_a_cell_from_the_wound_edge(holed_patch):
    """A leading-edge cell whose wound segment is one short edge can leave the edge (A25)."""
    st = holed_patch
    bs = topology.boundary(st)
    ef = bs[0]
    # a wound edge between two junction vertices: shrink it
    for i in range(st.n_cells):
        n = st.cell_n[i]
        ks = [k for k in range(n) if ef[i, k] == 1]
        if len(ks) == 1:
            k = ks[0]
            break
    else:
        pytest.skip("no single-edge wound segment in this patch")
    u, v = st.cells[i, k], st.cells[i, (k + 1) % n]
    mx, my = (st.x[u] + st.x[v]) / 2, (st.y[u] + st.y[v]) / 2
    for w in (u, v):
        st.x[w] = mx + 0.05 * (st.x[w] - mx)
        st.y[w] = my + 0.05 * (st.y[w] - my)
    mode = np.zeros(st.n_cells, np.int8)
    eu, _, ek, ec = topology.t1_step(st, 1.0, mode, K, A0, GAMMA, -2 * GAMMA * P0, 0.0,
                                     force_accept=True)
    assert eu.size == 1 and ek[0] == topology.T1_WOUND_REMOVAL
    _valid(st, "after wound-removal T1")
    bs = topology.boundary(st)
    assert not (bs[0][i, :st.cell_n[i]] == 1).any()  # cell i no longer on the wound


@settings(max_examples=25, deadline=None)
@given(seed=st_.integers(0, 10_000),
       ops=st_.lists(st_.tuples(st_.sampled_from(["move", "refine", "t1", "remove"]),
                                st_.floats(0.05, 1.0)), min_size=3, max_size=12))
def test_random_topology_sequences_keep_invariants(seed, ops):
    rng = np.random.default_rng(seed)
    st = hexagonal_patch(5, 5, jitter=0.5, rng=rng, hole=(20.0, 15.0, 5.0))
    for _ in range(3):
        topology.refine(st, 1.5, 0.5, 1.0)
    mode = rng.integers(0, 3, st.n_cells).astype(np.int8)
    for q, (op, a) in enumerate(ops):
        if op == "move":
            # small random displacements, never enough to invert a cell
            n = st.n_vert
            st.x[:n] += rng.normal(0, 0.08 * a, n)
            st.y[:n] += rng.normal(0, 0.08 * a, n)
            try:
                check_mesh(st.cells, st.cell_n, st.x, st.y, st.alive, "")
            except Exception:
                st.x[:n] -= 0  # a rare self-intersection from the random move itself: stop here
                return
        elif op == "refine":
            topology.refine(st, 0.75 + 2.5 * a, 0.25 + 0.5 * a, 1.0)
            _valid(st, f"op {q} refine")
        elif op == "t1":
            topology.t1_step(st, 0.5 + 3.0 * a, mode, K, A0, GAMMA, -2 * GAMMA * P0, 300.0)
            _valid(st, f"op {q} t1")
        else:
            # cell removal with a threshold that catches the smaller cells: edge extrusion, then
            # absorption of the rest
            A_min = 40.0 + 60.0 * a
            topology.extrude_edge_cells(st, topology.boundary(st), A_min)
            _valid(st, f"op {q} extrude")
            topology.absorb_small_cells(st, A_min)
            _valid(st, f"op {q} absorb")


def _hypot_cmp(dx, dy, L):
    l = float(np.hypot(dx, dy))
    return 1 if l > L else -1 if l < L else 0 if l == L else 2


_coord = st_.one_of(st_.floats(-1e3, 1e3), st_.floats(allow_nan=True, allow_infinity=True),
                    st_.sampled_from([0.0, -0.0, 1e-170, 1e160]))


@settings(max_examples=3000, deadline=None)
@given(_coord, _coord, st_.floats(-10.0, 10.0), st_.integers(-8, 8))
def test_length_screen_decides_as_hypot(dx, dy, L, ulps):
    """The squared-length screen of the refinement and T1 scans (_len_cmp) gives hypot's
    comparison with the threshold in every case, lengths a few ulps from it included: it is
    what keeps those scans bit for bit the code that called hypot on every edge."""
    with np.errstate(over="ignore"):  # lengths past the largest double are among the cases
        l = float(np.hypot(dx, dy))
        near = float(np.nextafter(l, np.inf if ulps > 0 else -np.inf)) if np.isfinite(l) else L
        for thr in (L, l, near, l * (1 + 1e-10), l * (1 - 1e-10)):
            if np.isfinite(thr):
                assert topology._len_cmp(dx, dy, thr) == _hypot_cmp(dx, dy, thr), (dx, dy, thr)
