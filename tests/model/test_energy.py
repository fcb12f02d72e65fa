"""Analytic forces against central finite differences of the energy, term by term."""
import math

import numpy as np
import pytest

from woundheal.model import topology
from woundheal.model.energy import (cell_energy, cell_forces, cell_forces_centroids,
                                   purse_string_energy, purse_string_forces, tissue_energy)
from woundheal.model.geometry import cell_geometry
from woundheal.model.motility import PS, purse_string_edges
from woundheal.model.substrate import lattice_springs, make_lattice, spring_energy, spring_forces

K, A0, GAMMA, P0 = 0.2, 100.0, 20.0, 36.0
gamma = -2 * GAMMA * P0


def fd_grad(energy, x, y, idx, h=1e-5):
    gx = np.zeros(idx.size)
    gy = np.zeros(idx.size)
    for q, v in enumerate(idx):
        for arr, g in ((x, gx), (y, gy)):
            old = arr[v]
            arr[v] = old + h
            ep = energy()
            arr[v] = old - h
            em = energy()
            arr[v] = old
            g[q] = (ep - em) / (2 * h)
    return gx, gy


@pytest.mark.parametrize("fixture", ["three_cells", "patch20", "holed_patch"])
def test_cell_forces_match_finite_differences(fixture, request):
    st = request.getfixturevalue(fixture)
    x, y = st.x, st.y
    fx = np.zeros(st.capacity)
    fy = np.zeros(st.capacity)
    cell_forces(st.cells, st.cell_n, x, y, K, A0, GAMMA, gamma, fx, fy)
    idx = np.arange(st.n_vert)
    gx, gy = fd_grad(lambda: cell_energy(st.cells, st.cell_n, x, y, K, A0, GAMMA, gamma), x, y, idx)
    scale = np.abs(np.r_[gx, gy]).max()
    assert np.allclose(fx[idx], -gx, atol=1e-5 * scale, rtol=1e-5)
    assert np.allclose(fy[idx], -gy, atol=1e-5 * scale, rtol=1e-5)


@pytest.mark.parametrize("fixture", ["three_cells", "holed_patch"])
def test_cell_forces_centroids_is_cell_forces_and_cell_geometry_bit_for_bit(fixture, request):
    """The step takes forces and centroids from one loop (cell_forces_centroids): the same
    numbers as the two kernels it replaces, an extruded cell (empty loop) included."""
    st = request.getfixturevalue(fixture)
    st.cell_n[0] = 0
    cap = st.x.shape[0]
    f1 = [np.zeros(cap), np.zeros(cap)]
    f2 = [np.zeros(cap), np.zeros(cap)]
    a1 = cell_forces(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, gamma, *f1)
    a2, cx, cy = cell_forces_centroids(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, gamma, *f2)
    _, _, gx, gy = cell_geometry(st.cells, st.cell_n, st.x, st.y)
    for got, want in ((a2, a1), (f2[0], f1[0]), (f2[1], f1[1]), (cx, gx), (cy, gy)):
        assert np.array_equal(got, want)


def test_tissue_energy_differs_from_eq1_by_constant(patch20):
    st = patch20
    e1 = cell_energy(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, gamma)
    e2 = tissue_energy(st.cells, st.cell_n, st.x, st.y, K, A0, GAMMA, P0)
    assert e2 - e1 == pytest.approx(st.n_cells * GAMMA * P0 ** 2, rel=1e-12)


def test_purse_string_forces_match_finite_differences(holed_patch):
    st = holed_patch
    bs = topology.boundary(st)
    mode = np.full(st.n_cells, PS, np.int8)
    pu, pv, n = purse_string_edges(st.cells, st.cell_n, bs[0], mode)
    assert n > 5
    fx = np.zeros(st.capacity)
    fy = np.zeros(st.capacity)
    purse_string_forces(pu, pv, n, st.x, st.y, 300.0, fx, fy)
    idx = np.unique(np.r_[pu[:n], pv[:n]])
    gx, gy = fd_grad(lambda: purse_string_energy(pu, pv, n, st.x, st.y, 300.0), st.x, st.y, idx)
    assert np.allclose(fx[idx], -gx, atol=1e-4)
    assert np.allclose(fy[idx], -gy, atol=1e-4)
    # the cable pulls a convex wound inward: net force on the wound vertices points to its centre
    cx, cy = st.x[idx].mean(), st.y[idx].mean()
    radial = (st.x[idx] - cx) * fx[idx] + (st.y[idx] - cy) * fy[idx]
    assert radial.sum() < 0


def test_spring_forces_match_finite_differences():
    lat = make_lattice(0, 6, 0, 6, 1.3)
    x, y = lat.reference_positions()
    rng = np.random.default_rng(0)
    x = x + rng.normal(0, 0.1, x.size)
    y = y + rng.normal(0, 0.1, y.size)
    a, b = lattice_springs(lat)
    fx = np.zeros(x.size)
    fy = np.zeros(x.size)
    spring_forces(x, y, a, b, 17.3, lat.a, fx, fy)
    gx, gy = fd_grad(lambda: spring_energy(x, y, a, b, 17.3, lat.a), x, y, np.arange(x.size))
    assert np.allclose(fx, -gx, atol=1e-5)
    assert np.allclose(fy, -gy, atol=1e-5)


def test_lattice_modulus_gives_youngs_modulus():
    """E_s = 2 k_s / (sqrt(3) h_s): a uniaxially stretched lattice free laterally carries
    sigma_xx h_s = E_s h_s eps (2D plane stress, nu = 1/3)."""
    from scipy.optimize import minimize

    lat = make_lattice(0, 20, 0, 20, 1.0)
    x0, y0 = lat.reference_positions()
    a, b = lattice_springs(lat)
    k_s, h_s = 10.0, 5.0
    E_s = 2 * k_s / (math.sqrt(3) * h_s)
    eps = 1e-3
    # affine stretch in x with lateral contraction -nu eps (nu = 1/3) is the equilibrium of a
    # triangular central-force lattice; the energy density then equals E_s h_s eps^2 / 2
    x = x0 * (1 + eps)
    y = y0 * (1 - eps / 3)
    e = spring_energy(x, y, a, b, k_s, lat.a)
    # count the area per node from the bulk: density 2/(sqrt(3) a^2)
    area_per_spring = math.sqrt(3) / 2 * lat.a ** 2 / 3
    e_bulk = 0.5 * E_s * h_s * eps ** 2
    per_spring = e / a.size
    assert per_spring / area_per_spring == pytest.approx(e_bulk, rel=0.05)
