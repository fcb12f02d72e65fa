"""The rigid-bond scheme (A03a) against explicit Euler on the finite-stiffness bonds at a step
small enough to be stable (dt/40 = 0.09 s): wound area at 20 min must agree within 2 %."""
import numpy as np
import pytest

import woundheal
from woundheal import Params
from woundheal.model.integrate import rigid_bond_step


def test_rigid_bond_keeps_rod_length_and_balances_forces():
    # one node, one vertex on a rod of length 0.5 along x; a force along the rod drags the node
    # (friction mu + mu_s), a force across it swings the vertex (friction mu)
    x = np.array([0.5]); y = np.array([0.0])
    rx = np.array([0.0]); ry = np.array([0.0])
    bound = np.array([1], np.int8); node = np.array([0]); l0 = np.array([0.5])
    alive = np.array([True]); fixed = np.array([False])
    bfx = np.zeros(1); bfy = np.zeros(1)
    mu, mu_s, dt = 20.0, 30.0, 1e-3
    rigid_bond_step(1, alive, bound, node, l0, x, y, rx, ry, np.array([100.0]), np.array([10.0]),
                    np.zeros(1), np.zeros(1), fixed, mu, mu_s, True, dt, bfx, bfy)
    assert rx[0] == pytest.approx(100.0 / (mu + mu_s) * dt)
    assert np.hypot(x[0] - rx[0], y[0] - ry[0]) == pytest.approx(0.5, rel=1e-12)
    # bond force on the node = P (F - mu V): the part of the load the node carries
    assert bfx[0] == pytest.approx(100.0 - mu * 100.0 / (mu + mu_s))
    assert bfy[0] == pytest.approx(0.0)


@pytest.mark.slow
def test_rigid_bonds_match_explicit_substeps_at_20_min():
    """The literal reading (docs/model.md: 0.67 % on seed 1)."""
    common = dict(t_max=20.0, output_geometry=False, strain_energy_every=100000, reading="literal")
    a = woundheal.simulate(Params(**common), seed=1)
    b = woundheal.simulate(Params(integrator="explicit", explicit_substeps=40, **common), seed=1)
    ra = float(a.wound_area[-1] / a.wound_area[0])
    rb = float(b.wound_area[-1] / b.wound_area[0])
    assert abs(ra / rb - 1) < 0.02, (ra, rb)


@pytest.mark.slow
def test_rigid_bonds_match_explicit_substeps_at_the_calibrated_reading():
    """Mobility 10 makes the explicit bond springs ten times stiffer per step: 420 sub-steps
    (twice the stated limit of 201, the literal test's margin; several bonds can share a node)
    against the rigid rods, over the first 3 minutes of the default."""
    fp = Params().resolved().f_p
    common = dict(t_max=3.0, output_geometry=False, strain_energy_every=100000, f_p=fp)
    a = woundheal.simulate(Params(**common), seed=1)
    b = woundheal.simulate(Params(integrator="explicit", explicit_substeps=420, **common), seed=1)
    ra = float(a.wound_area[-1] / a.wound_area[0])
    rb = float(b.wound_area[-1] / b.wound_area[0])
    assert ra < 0.99 and abs(ra / rb - 1) < 0.02, (ra, rb)


def test_quasistatic_substrate_is_in_equilibrium_where_unbound():
    """With no node friction, the spring force on every free node without bonds vanishes after
    each step (the implicit solve), while bound nodes carry their vertices' loads."""
    from woundheal.model.simulation import Simulation

    sim = Simulation(Params(substrate="quasistatic"), seed=2)  # the calibrated reading
    for _ in range(2):
        sim.step()
    st = sim.st
    fsx, fsy = sim.quasistatic.spring_forces(st.rx, st.ry, st.r0x, st.r0y)
    has_bond = np.zeros(st.rx.size, bool)
    n = st.n_vert
    has_bond[st.node[:n][(st.bound[:n] == 1) & st.alive[:n]]] = True
    free = ~has_bond & ~st.node_fixed
    f_unbound = np.hypot(fsx[free], fsy[free]).max()
    f_bound = np.hypot(fsx[has_bond], fsy[has_bond]).max()
    assert f_bound > 1.0
    assert f_unbound < 1e-3 * f_bound


@pytest.mark.parametrize("moves", [True, False])
def test_rigid_bond_step_ws_is_bit_identical_to_rigid_bond_step(moves):
    """The allocation-free step (only bonded nodes assembled) reproduces rigid_bond_step bit for
    bit, with shared nodes, pinned bonds (l0 = 0), fixed nodes and dead vertices, twice in a row
    (the workspace's marks and slots are cleared)."""
    from woundheal.model.integrate import NodeWorkspace, rigid_bond_step_ws

    rng = np.random.default_rng(4)
    nn, nv = 400, 120
    r0x, r0y = rng.random(nn) * 30, rng.random(nn) * 30
    fixed = rng.random(nn) < 0.1
    node = rng.integers(0, 60, nv)  # many vertices per node
    bound = (rng.random(nv) < 0.7).astype(np.int8)
    alive = rng.random(nv) < 0.95
    l0 = np.where(rng.random(nv) < 0.3, 0.0, 0.2 + rng.random(nv))
    x0 = r0x[node] + 0.5 * rng.standard_normal(nv)
    y0 = r0y[node] + 0.5 * rng.standard_normal(nv)
    loads = [(50 * rng.standard_normal(nv), 50 * rng.standard_normal(nv), rng.standard_normal(nn),
              rng.standard_normal(nn)) for _ in range(2)]
    out = []
    for ws in (None, NodeWorkspace(nn)):
        x, y, rx, ry = x0.copy(), y0.copy(), r0x.copy(), r0y.copy()
        bfx, bfy = np.zeros(nv), np.zeros(nv)
        d = []
        for fx, fy, fnx, fny in loads:
            args = (nv, alive, bound, node, l0, x, y, rx, ry, fx, fy, fnx, fny, fixed, 2.7, 2.7,
                    moves, 1e-3, bfx, bfy)
            if ws is None:
                d.append(rigid_bond_step(*args))
            else:
                d.append(rigid_bond_step_ws(*args, ws.slot, ws.mark))
                assert not ws.mark.any() and (ws.slot == -1).all()
        out.append((x, y, rx, ry, bfx, bfy, d))
    for a, b in zip(out[0][:6], out[1][:6]):
        assert np.array_equal(a.view(np.int64), b.view(np.int64))
    assert out[0][6] == out[1][6]
