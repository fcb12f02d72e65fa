"""The grid traction method (woundheal.model.traction) against closed forms."""
import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from woundheal.model import traction as TR
from woundheal.model.substrate import boundary_nodes, lattice_springs, linear_stiffness, make_lattice

E_S, NU, H_S = 4.0, 1.0 / 3.0, 5.0
A_DEF = math.sqrt(2.0 / (math.sqrt(3.0) * 0.6))


@pytest.fixture(scope="module")
def lat():
    return make_lattice(-30, 30, -30, 30, A_DEF)


def test_lame_coefficients():
    lam, mu = TR.lame(E_S, NU, "paper")
    assert lam == pytest.approx(0.75 * E_S)
    assert 2 * mu == pytest.approx(0.75 * E_S)
    lam, mu = TR.lame(E_S, NU, "network")  # spec 3.16 item 10: lambda_2D = mu_2D = 3/8 E_s h_s
    assert lam == pytest.approx(0.375 * E_S) and mu == pytest.approx(0.375 * E_S)
    with pytest.raises(ValueError):
        TR.lame(E_S, NU, "plane_strain")


def test_grid_map_weights(lat):
    g = TR.grid_map(lat, 1.0)
    assert np.allclose(g.w.sum(axis=1), 1.0)
    assert g.w.min() > -1e-9 and g.w.max() < 1 + 1e-9  # every grid point inside its triangle
    x0, y0 = lat.reference_positions()
    assert g.x[0] >= x0.min() and g.x[-1] <= x0.max()
    assert np.allclose(np.diff(g.x), 1.0) and np.all(np.abs(g.x - np.round(g.x)) < 1e-12)
    assert TR.grid_map(lat, 1.0) is g  # cached


@pytest.mark.parametrize("law", ["paper", "network"])
def test_uniform_strain(lat, law):
    """A uniform strain gives the law's stress everywhere and zero traction (also at the edges,
    where the one-sided differences are exact for linear fields)."""
    x0, y0 = lat.reference_positions()
    E = np.array([[0.012, -0.004], [-0.004, 0.007]])
    ux = E[0, 0] * x0 + E[0, 1] * y0 + 0.2
    uy = E[1, 0] * x0 + E[1, 1] * y0 - 0.1
    g = TR.grid_fields(ux, uy, lat, E_S, NU, H_S, 1.0, law)
    lam, mu = TR.lame(E_S, NU, law)
    sig = lam * np.trace(E) * np.eye(2) + 2 * mu * E
    assert np.allclose(g["exx"], E[0, 0]) and np.allclose(g["eyy"], E[1, 1]) and np.allclose(g["exy"], E[0, 1])
    assert np.allclose(g["sxx"], sig[0, 0]) and np.allclose(g["syy"], sig[1, 1]) and np.allclose(g["sxy"], sig[0, 1])
    assert np.abs(g["Tx"]).max() < 1e-10 and np.abs(g["Ty"]).max() < 1e-10
    U = 0.5 * np.sum(E * sig)
    assert np.allclose(g["U"], U)
    se = TR.strain_energy(ux, uy, lat, E_S, NU, H_S, 1.0, law)
    assert se == pytest.approx(H_S * U * g["x"].size)
    assert se == pytest.approx(H_S * g["U"].sum())


def test_rigid_motion_has_no_strain(lat):
    x0, y0 = lat.reference_positions()
    w = 1e-3  # small rotation: u = w z x r is linear with zero symmetric gradient
    for ux, uy in ((np.full_like(x0, 0.7), np.full_like(x0, -0.3)), (-w * y0, w * x0)):
        g = TR.grid_fields(ux, uy, lat, E_S, NU, H_S)
        for k in ("exx", "eyy", "exy", "Tx", "Ty", "U"):
            assert np.abs(g[k]).max() < 1e-12, k
        assert TR.strain_energy(ux, uy, lat, E_S, NU, H_S) == pytest.approx(0.0, abs=1e-20)


def test_float32_input_and_shape_check(lat):
    x0, y0 = lat.reference_positions()
    ux = (0.01 * x0).astype(np.float32)
    uy = np.zeros_like(ux)
    assert TR.strain_energy(ux, uy, lat, E_S, NU, H_S) == pytest.approx(
        TR.strain_energy(ux.astype(float), uy.astype(float), lat, E_S, NU, H_S), rel=1e-6)
    with pytest.raises(ValueError):
        TR.strain_energy(ux[:-1], uy[:-1], lat, E_S, NU, H_S)


@pytest.mark.parametrize("law", ["paper", "network"])
def test_smooth_radial_field_matches_continuum(law):
    """u_r = s r exp(-r^2/2w^2): T_r = -h_s (lam + 2 mu) s g r (r^2/w^2 - 4)/w^2 (cell on
    substrate); T_theta = 0."""
    lat = make_lattice(-60, 60, -60, 60, A_DEF)
    x0, y0 = lat.reference_positions()
    s, w = 0.05, 12.0
    g0 = s * np.exp(-(x0 ** 2 + y0 ** 2) / (2 * w * w))
    f = TR.grid_fields(g0 * x0, g0 * y0, lat, E_S, NU, H_S, 1.0, law)
    lam, mu = TR.lame(E_S, NU, law)
    X, Y = f["x"], f["y"]
    r = np.hypot(X, Y)
    gg = s * np.exp(-r ** 2 / (2 * w * w))
    tr_exact = -H_S * (lam + 2 * mu) * gg * r * (r ** 2 / w ** 2 - 4) / w ** 2
    with np.errstate(invalid="ignore"):
        tr = (f["Tx"] * X + f["Ty"] * Y) / r
        tt = (-f["Tx"] * Y + f["Ty"] * X) / r
    m = (r > 1) & (r < 40)
    scale = np.abs(tr_exact[m]).max()
    # linear interpolation at h_g ~ a leaves an aliasing error whose second differences scale
    # like the traction itself (a few per cent, independent of the field's length scale)
    err = tr[m] - tr_exact[m]
    assert np.sqrt(np.mean(err ** 2)) < 0.03 * scale
    assert np.abs(err).max() < 0.10 * scale
    assert np.sqrt(np.mean(tt[m] ** 2)) < 0.03 * scale
    # near the centre the cells pull the substrate outward, where u_r > 0 too (spec A27 check)
    near = (r > 2) & (r < 10)
    assert np.all(tr[near] > 0)


@pytest.fixture(scope="module")
def point_load():
    lat = make_lattice(-35, 35, -35, 35, A_DEF)
    k_s = math.sqrt(3.0) * E_S * H_S / 2.0
    x0, y0 = lat.reference_positions()
    Kmat = linear_stiffness(x0, y0, *lattice_springs(lat), k_s)
    fixed = boundary_nodes(lat)
    load = int(np.argmin(x0 ** 2 + y0 ** 2))
    F = np.array([3e-3, -2e-3])  # nN; small so the nonlinear springs stay linear
    free = np.repeat(~fixed, 2)
    rhs = np.zeros(2 * lat.n_nodes)
    rhs[2 * load:2 * load + 2] = F
    u = np.zeros_like(rhs)
    u[free] = spla.spsolve(Kmat[free][:, free].tocsc(), rhs[free])
    return lat, u[0::2], u[1::2], load, F


def test_point_force_direct_tractions(point_load):
    lat, ux, uy, load, F = point_load
    tx, ty = TR.direct_tractions(ux, uy, lat, E_S, H_S)
    area = TR.node_area(lat)
    assert area == pytest.approx(1 / 0.6)
    # the direct tractions are the applied force at the loaded node and nothing elsewhere
    assert np.nansum(tx) * area == pytest.approx(F[0], rel=1e-3)
    assert np.nansum(ty) * area == pytest.approx(F[1], rel=1e-3)
    assert tx[load] * area == pytest.approx(F[0], rel=1e-3)
    other = np.ones(lat.n_nodes, bool)
    other[load] = False
    assert np.nanmax(np.hypot(tx[other], ty[other])) * area < 1e-3 * np.hypot(*F)
    assert np.all(np.isnan(tx[boundary_nodes(lat)]))
    # one bond carrying F to that node gives the same traction (quasi-static, spec 3.14)
    bx, by = TR.bond_tractions(np.array([load, -1]), np.array([F[0], 5.0]), np.array([F[1], 5.0]), lat)
    assert bx[load] == pytest.approx(tx[load], rel=1e-3) and by[load] == pytest.approx(ty[load], rel=1e-3)
    c = TR.compare_tractions(tx, ty, bx, by)
    assert c["rel_rms"] < 1e-3 and c["n"] == 1


@pytest.mark.parametrize("law,tol", [("network", 0.05), ("paper", 0.25)])
def test_point_force_grid_tractions_integrate_to_force(point_load, law, tol):
    """Grid tractions spread the point force over a few grid points; summed over a disk around
    the load they give the force: closely with the network's own law, to within the expected
    ~1/6 with the paper's (its dilational modulus is twice the network's, spec A27)."""
    lat, ux, uy, load, F = point_load
    g = TR.grid_fields(ux, uy, lat, E_S, NU, H_S, 1.0, law)
    x0, y0 = lat.reference_positions()
    r = np.hypot(g["x"] - x0[load], g["y"] - y0[load])
    for R in (6.0, 10.0):
        m = r <= R
        Fx = g["Tx"][m].sum()
        Fy = g["Ty"][m].sum()
        err = np.hypot(Fx - F[0], Fy - F[1]) / np.hypot(*F)
        assert err < tol, (law, R, Fx, Fy)
        # direction: the traction sums point along the applied (cell-on-substrate) force
        assert (Fx * F[0] + Fy * F[1]) / (np.hypot(Fx, Fy) * np.hypot(*F)) > 0.99


def test_sample_grid_bilinear_exact_for_linear(lat):
    g = TR.grid_map(lat, 1.0)
    X, Y = np.meshgrid(g.x, g.y)
    field = 2.0 * X - 3.0 * Y + 1.0
    px = np.array([0.3, -5.7, 10.01, 1e3])
    py = np.array([0.1, 4.2, -7.5, 0.0])
    v = TR.sample_grid(field, g.x, g.y, px, py)
    assert np.allclose(v[:3], 2.0 * px[:3] - 3.0 * py[:3] + 1.0)
    assert np.isnan(v[3])


def test_compare_tractions_statistics():
    rng = np.random.default_rng(0)
    tcx, tcy = rng.normal(size=200), rng.normal(size=200)
    c = TR.compare_tractions(tcx, tcy, tcx, tcy, threshold=0.0)
    assert c["rel_rms"] == 0 and c["r_x"] == pytest.approx(1) and c["n"] == 200
    c = TR.compare_tractions(2 * tcx, 2 * tcy, tcx, tcy, threshold=0.0)
    assert c["rel_rms"] == pytest.approx(1.0) and c["r_y"] == pytest.approx(1)
