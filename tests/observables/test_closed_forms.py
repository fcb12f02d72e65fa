"""The observables against inputs whose answer is known in closed form (issue 3, "How it is
tested"), through the public trajectory-level functions, so that units (Pa, nN, um/hr), the
frame selection and the sign conventions are checked along with the arithmetic:

- a uniform strain gives the stress law's stress, zero traction in the bulk and SE = h_s U A;
- a rigid translation or (infinitesimal) rotation gives zero strain, stress and traction;
- a point force on the spring mesh gives tractions that integrate to that force;
- a circle shrinking at a known speed gives the known closure time, normal velocity and both
  curvatures (Menger and the inscribed-circle CS rule);
- isotropic random velocities give G close to 1/2 and C_vv that falls to zero;
- a purely radial inward field gives G = 1;
- the paper's stress law against the spring network's (A27), both ways.
"""
import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import xarray as xr
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import woundheal.observables as O
from woundheal.model import traction as TR
from woundheal.observables.kinematics import guidance_from_arrays, signed_angle
from woundheal.model.substrate import boundary_nodes, lattice_springs, linear_stiffness
from synthetic import analytic_closure_time, make_gas_trajectory, make_trajectory

PA = 1e3  # Pa per kPa


def _zero(x, y, t):
    return np.zeros_like(x), np.zeros_like(y)


@pytest.fixture(scope="module")
def base():
    """A small static tissue (two rings of cells) over an unstrained ~3,000-node lattice,
    three frames; tests overwrite its displacements."""
    return make_trajectory(n_rings=2, v=0.0, t_max_min=1.2, displacement=_zero, t1_events=None,
                           clamp=False)


def with_displacement(ds, ux, uy):
    """A copy of ``ds`` (a new object, so no cached Frames) with the same node displacements
    (um) at every substrate frame."""
    out = ds.copy()
    n = ds.sizes["substrate_time"]
    out["node_ux"] = (("substrate_time", "node"), np.tile(np.asarray(ux, np.float64), (n, 1)), dict(units="um"))
    out["node_uy"] = (("substrate_time", "node"), np.tile(np.asarray(uy, np.float64), (n, 1)), dict(units="um"))
    return out


def lame_pa(ds, law):
    E_s, nu, h_s = O.frames(ds).substrate_constants()
    lam, mu = TR.lame(E_s, nu, law)
    return lam * PA, mu * PA, h_s


# ------------------------------------------------------------------ uniform strain, rigid motion

@pytest.mark.parametrize("law", ["paper", "network"])
def test_uniform_strain_gives_the_law_and_no_traction(base, law):
    f0 = O.frames(base)
    x0, y0 = f0.lattice.reference_positions()
    E = np.array([[1.2e-3, -0.4e-3], [-0.4e-3, 0.7e-3]])
    ds = with_displacement(base, E[0, 0] * x0 + E[0, 1] * y0 + 0.3, E[1, 0] * x0 + E[1, 1] * y0 - 0.2)
    fld = O.traction_field(ds, 0.6, law=law).isel(time=0)
    lam, mu, h_s = lame_pa(ds, law)
    sig = lam * np.trace(E) * np.eye(2) + 2 * mu * E  # Pa
    assert fld["sxx"].attrs["units"] == "Pa" and fld["exx"].attrs["units"] == "1"
    for k, v in (("exx", E[0, 0]), ("eyy", E[1, 1]), ("exy", E[0, 1])):
        assert np.allclose(fld[k].values, v, rtol=1e-9, atol=1e-15), k
    for k, v in (("sxx", sig[0, 0]), ("syy", sig[1, 1]), ("sxy", sig[0, 1])):
        assert np.allclose(fld[k].values, v, rtol=1e-9), k
    # zero traction everywhere (the one-sided edge differences are exact for a linear field)
    assert np.abs(fld["Tx"].values).max() < 1e-9 * np.abs(sig).max()
    assert np.abs(fld["Ty"].values).max() < 1e-9 * np.abs(sig).max()
    U = 0.5 * np.sum(E * sig)  # Pa
    assert np.allclose(fld["U"].values, U, rtol=1e-9)
    # SE = h_s U x (grid area); U in Pa = 1e-3 nN/um^2
    n_grid = fld["x"].size * fld["y"].size
    se = O.strain_energy_series(ds, law=law, source="displacements")
    assert se.attrs["units"] == "nN um"
    assert np.allclose(se.values, h_s * U / PA * n_grid * 1.0, rtol=1e-9)
    m = O.mean_strain_energy(ds, law=law, source="displacements")
    assert float(m["value"]) == pytest.approx(float(se.values[0]), rel=1e-9)
    assert m["value"].attrs["units"] == "nN um" and m.attrs["law"] == law
    # the kymograph of a traction-free field is zero in every annulus under the tissue
    k = O.traction_kymograph(ds, law=law)
    assert np.nanmax(np.abs(k["T_r"].values)) < 1e-9 * np.abs(sig).max()
    # the spring mesh carries no net force on any interior node either
    d = O.direct_traction_field(ds, 0.6).isel(time=0)
    assert np.nanmax(np.abs(d["Tx_direct"].values)) < 1e-6 * np.abs(sig).max()


def test_uniform_strain_with_the_clamped_ring_is_traction_free_in_the_bulk():
    """The simulator clamps the outer lattice ring (A07), which bends the field in the last
    lattice cell; away from it the bulk still sees the uniform stress and no traction."""
    E = np.array([[1.0e-3, 0.3e-3], [0.3e-3, -0.5e-3]])
    ds = make_trajectory(n_rings=2, v=0.0, t_max_min=1.2, t1_events=None, clamp=True,
                         displacement=lambda x, y, t: (E[0, 0] * x + E[0, 1] * y, E[1, 0] * x + E[1, 1] * y))
    fld = O.traction_field(ds, 0.0).isel(time=0)
    lam, mu, _ = lame_pa(ds, "paper")
    sig = lam * np.trace(E) * np.eye(2) + 2 * mu * E
    lat = O.frames(ds).lattice
    x0, y0 = lat.reference_positions()
    X, Y = np.meshgrid(fld["x"].values, fld["y"].values)
    bulk = ((X > x0.min() + 4 * lat.a) & (X < x0.max() - 4 * lat.a)
            & (Y > y0.min() + 4 * lat.a) & (Y < y0.max() - 4 * lat.a))
    assert bulk.sum() > 0.7 * X.size
    # the file stores u as float32 (relative rounding 6e-8 of u ~ 0.06 um)
    assert np.allclose(fld["sxx"].values[bulk], sig[0, 0], rtol=1e-5)
    scale = np.abs(sig).max()  # Pa; a traction of this size per um of substrate thickness
    assert np.abs(fld["Tx"].values[bulk]).max() < 1e-4 * scale
    assert np.abs(fld["Ty"].values[bulk]).max() < 1e-4 * scale
    assert np.abs(fld["Tx"].values[~bulk]).max() > 1e-1 * scale  # the clamp shows at the rim


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(c=st.tuples(st.floats(-2, 2), st.floats(-2, 2)), w=st.floats(-2e-3, 2e-3),
       e=st.tuples(st.floats(-2e-3, 2e-3), st.floats(-2e-3, 2e-3), st.floats(-2e-3, 2e-3)))
def test_strain_is_the_symmetric_gradient_and_rigid_motion_is_strain_free(base, c, w, e):
    """u = c + w z x r + E r: strain = E (symmetric), the translation c and the infinitesimal
    rotation w drop out; traction 0; with E = 0 also SE = 0."""
    x0, y0 = O.frames(base).lattice.reference_positions()
    exx, eyy, exy = e
    for E in ((0.0, 0.0, 0.0), (exx, eyy, exy)):
        ux = c[0] - w * y0 + E[0] * x0 + E[2] * y0
        uy = c[1] + w * x0 + E[2] * x0 + E[1] * y0
        fld = O.traction_field(with_displacement(base, ux, uy), 0.0).isel(time=0)
        for k, v in zip(("exx", "eyy", "exy"), E):
            assert np.allclose(fld[k].values, v, atol=1e-12), k
        assert np.abs(fld["Tx"].values).max() < 1e-6 and np.abs(fld["Ty"].values).max() < 1e-6  # Pa
        if E == (0.0, 0.0, 0.0):
            assert np.abs(fld["sxx"].values).max() < 1e-6 and np.abs(fld["U"].values).max() < 1e-12
            se = O.strain_energy_series(with_displacement(base, ux, uy), source="displacements")
            assert np.abs(se.values).max() < 1e-12


def test_rigid_translation_leaves_the_springs_unloaded(base):
    x0, _ = O.frames(base).lattice.reference_positions()
    d = O.direct_traction_field(with_displacement(base, np.full_like(x0, 1.7), np.full_like(x0, -0.9)))
    assert d["Tx_direct"].attrs["units"] == "Pa"
    assert np.nanmax(np.abs(d["Tx_direct"].values)) < 1e-9
    assert np.nanmax(np.abs(d["Ty_direct"].values)) < 1e-9


# ------------------------------------------------------------------ A27: paper's law vs network

def test_paper_law_against_the_spring_network_both_ways(base):
    """A27: the paper's law (used by the figures) and the network's law agree in shear and differ
    by 3/2 in dilation; the network law is the one the spring mesh obeys: its strain-energy
    density equals the springs' own energy per area."""
    f0 = O.frames(base)
    lat = f0.lattice
    x0, y0 = lat.reference_positions()
    E_s, nu, h_s = f0.substrate_constants()
    sa, sb = lattice_springs(lat)
    k_s = math.sqrt(3.0) * E_s * h_s / 2.0
    s = 1e-3
    ratios = {}
    for name, (ux, uy) in dict(dilation=(s * x0, s * y0), shear=(s * y0, s * x0)).items():
        ds = with_displacement(base, ux, uy)
        U = {law: float(O.traction_field(ds, 0.0, law=law)["U"].isel(time=0).mean()) for law in TR.LAWS}
        ratios[name] = U["paper"] / U["network"]
        # energy of the (nonlinear) springs per unit area, in Pa x um = nN/um
        dx = (x0[sb] + ux[sb]) - (x0[sa] + ux[sa])
        dy = (y0[sb] + uy[sb]) - (y0[sa] + uy[sa])
        e_spring = np.sum(0.5 * k_s * (np.hypot(dx, dy) - lat.a) ** 2)
        per_area = e_spring / (sa.size / 3.0 * TR.node_area(lat))  # three springs per node
        assert per_area == pytest.approx(h_s * U["network"] / PA, rel=5e-3), name
    assert ratios["shear"] == pytest.approx(1.0, rel=1e-9)
    assert ratios["dilation"] == pytest.approx(1.5, rel=1e-9)


# ------------------------------------------------------------------ point force

@pytest.fixture(scope="module")
def point_load():
    """The equilibrium of the (linearised) spring mesh, outer ring clamped, under a force F (nN)
    applied by the cells at one node under a ring-1 cell; one vertex is bound to that node and
    carries F as its bond force."""
    ds = make_trajectory(n_rings=2, v=0.0, t_max_min=1.2, displacement=_zero, t1_events=None, clamp=True)
    f = O.frames(ds)
    lat = f.lattice
    E_s, _, h_s = f.substrate_constants()
    x0, y0 = lat.reference_positions()
    _, _, cx, cy = f.cells
    load = int(np.argmin((x0 - cx[0, 15]) ** 2 + (y0 - cy[0, 15]) ** 2))
    F = np.array([4e-3, -3e-3])  # nN: small, so the nonlinear springs stay linear
    Kmat = linear_stiffness(x0, y0, *lattice_springs(lat), math.sqrt(3.0) * E_s * h_s / 2.0)
    free = np.repeat(~boundary_nodes(lat), 2)
    rhs = np.zeros(2 * lat.n_nodes)
    rhs[2 * load:2 * load + 2] = F
    u = np.zeros_like(rhs)
    u[free] = spla.spsolve(Kmat[free][:, free].tocsc(), rhs[free])
    out = with_displacement(ds, u[0::2], u[1::2])
    T, V = out["vertex_x"].shape
    node = np.full((T, V), -1, np.int64)
    fx = np.zeros((T, V))
    fy = np.zeros((T, V))
    node[:, 0], fx[:, 0], fy[:, 0] = load, F[0], F[1]
    out["vertex_node"] = (("time", "vertex"), node, dict(units="index"))
    out["vertex_bond_fx"] = (("time", "vertex"), fx, dict(units="nN"))
    out["vertex_bond_fy"] = (("time", "vertex"), fy, dict(units="nN"))
    return out, load, F


def test_point_force_direct_and_bond_tractions_integrate_to_the_force(point_load):
    ds, load, F = point_load
    d = O.direct_traction_field(ds, 0.0).isel(time=0)
    A = d.attrs["node_area_um2"]
    assert d.attrs["bonds_recorded"] == 1 and int(d["under_tissue"][load]) == 1
    # sum T dA (Pa um^2 = pN) is the applied force, concentrated on the loaded node and pointing
    # along it (cell-on-substrate sign)
    for k, Fk in (("Tx_direct", F[0]), ("Ty_direct", F[1]), ("Tx_bond", F[0]), ("Ty_bond", F[1])):
        assert np.nansum(d[k].values) * A == pytest.approx(Fk * 1e3, rel=2e-3), k
        assert float(d[k][load]) * A == pytest.approx(Fk * 1e3, rel=2e-3), k
    others = np.ones(d.sizes["node"], bool)
    others[load] = False
    assert np.nanmax(np.hypot(d["Tx_direct"].values[others], d["Ty_direct"].values[others])) * A < 2e-3 * np.hypot(*F) * 1e3
    c = O.traction_comparison(ds, times=(0.0,))
    assert float(c["bond_rel_rms"][0]) < 2e-3  # springs and bonds agree (quasi-static)


@pytest.mark.parametrize("law,lo,hi", [("network", 0.95, 1.05), ("paper", 1.05, 1.25)])
def test_point_force_grid_tractions_integrate_to_the_force(point_load, law, lo, hi):
    """Summed over a disk around the load, the grid tractions give the force: with the network's
    own law to a few per cent, with the paper's law about 7/6 of it (its dilational modulus is
    twice the network's, A27); in both cases along the force."""
    ds, load, F = point_load
    fld = O.traction_field(ds, 0.0, law=law).isel(time=0)
    x0, y0 = O.frames(ds).lattice.reference_positions()
    X, Y = np.meshgrid(fld["x"].values, fld["y"].values)
    r = np.hypot(X - x0[load], Y - y0[load])
    for R in (6.0, 10.0):
        m = r <= R
        Fx = fld["Tx"].values[m].sum() * 1.0 / PA  # Pa x h_g^2 um^2 -> nN
        Fy = fld["Ty"].values[m].sum() * 1.0 / PA
        proj = (Fx * F[0] + Fy * F[1]) / np.dot(F, F)
        assert lo < proj < hi, (law, R, proj)
        assert abs(Fx * F[1] - Fy * F[0]) / np.dot(F, F) < 0.1  # along F (within ~6 deg)
    # carried to the nodes (S15 Fig B) the grid field still sums to about F over the disk
    d = O.direct_traction_field(ds, 0.0, law=law).isel(time=0)
    near = np.hypot(x0 - x0[load], y0 - y0[load]) <= 10.0
    tot = np.nansum(d["Tx_grid"].values[near]) * d.attrs["node_area_um2"] / PA
    assert lo - 0.05 < tot / F[0] < hi + 0.05


# ------------------------------------------------------------------ shrinking circle

@pytest.mark.parametrize("R0,v,centre,frame_min", [(10.0, 20.0, (7.0, -4.0), 0.6),
                                                   (25.0, 9.0, (0.0, 0.0), 1.2)])
def test_shrinking_circle(R0, v, centre, frame_min):
    """A circular wound of radius R(t) = R0 - v t (a regular 96-gon): closure at the first frame
    with R^2 <= 0.01 R0^2 (and 0.05), v_n = v everywhere, Menger kappa = 1/R and the CS-rule
    kappa_i = 1/R for every wound cell, edge velocity -v R_eff/R."""
    ds = make_trajectory(R0=R0, v=v, centre=centre, frame_min=frame_min, n_rings=2,
                         displacement=None, with_substrate=False, t1_events=None)
    c = O.closure_times(ds)
    assert float(c["closure_time"]) == pytest.approx(analytic_closure_time(R0, v, frame_min))
    assert float(c["closure_time_5pct"]) == pytest.approx(analytic_closure_time(R0, v, frame_min, 0.05))
    assert int(c["censored"]) == 0
    s = O.edge_velocity_curvature(ds)
    assert s.sizes["sample"] > 1000
    assert np.allclose(s["v_n"].values, v, rtol=1e-6)
    R = R0 - v * s["time"].values / 60.0
    # the +-3 um stencil end points lie on the polygon's chords, inside the circle by up to
    # h^2/8R (edge h), against a sagitta s^2/2R: a relative excess of up to h^2/(4 s^2)
    h = 2 * R0 * math.sin(math.pi / 96)
    tol = h * h / (4 * 3.0 ** 2)
    rel = s["kappa"].values * R - 1.0
    assert rel.min() > -1e-6 and rel.max() < 1.05 * tol
    k = O.cell_wound_curvature(ds)
    Rt = R0 - v * ds["time"].values / 60.0
    assert k.attrs["units"] == "um-1"
    assert np.allclose(k.values[:, :12], (1.0 / Rt)[:, None], rtol=1e-9)
    M = 96
    poly = math.sqrt(M * math.sin(2 * math.pi / M) / (2 * math.pi))
    assert np.allclose(O.edge_velocity(ds).values, -v * poly, rtol=1e-9)
    vfit, r2 = O.edge_speed_fit(ds)
    assert float(vfit) == pytest.approx(v * poly, rel=1e-6) and vfit.attrs["units"] == "um hr-1"


# ------------------------------------------------------------------ guidance and C_vv

@pytest.fixture(scope="module")
def gas():
    return make_gas_trajectory()


def test_isotropic_random_velocities_give_half_guidance_and_no_correlation(gas, traj):
    G = O.guidance(gas, within=100.0)
    n = G.attrs["n_samples"]
    assert n == 400 * 10  # every cell in every frame with a central difference
    assert G.attrs["units"] == "1"
    assert abs(float(G) - 0.5) < 4 * 0.5 / math.sqrt(n / 2)  # frames overlap in the stencil
    th = O.theta_samples(gas, within=100.0)["theta"].values
    p = O.theta_distribution(th)
    assert np.all(np.abs(p.values * 2 * np.pi - 1.0) < 0.4)  # flat P(theta)
    assert float(O.circular_variance(th)) > 0.95
    c = O.velocity_correlation(gas, windows=[(0.0, 1.0)]).isel(window=0)
    well = c["n_pairs"].values > 2000
    assert well.sum() > 20
    assert np.all(np.abs(c.values[well]) < 0.06)  # C_vv(r > 0) = 0
    # falls to zero within a couple of bins; 1/e before the first bin centre with enough pairs
    assert float(O.correlation_length(c, np.exp(-1))) < 3.0
    assert float(O.correlation_length(c)) < 10.0
    # against a coherent flow (the radial inflow fixture) whose neighbours move together
    cr = O.velocity_correlation(traj, windows=[(0.1, 0.5)]).isel(window=0)
    assert float(O.correlation_length(cr, np.exp(-1))) > 3 * float(O.correlation_length(c, np.exp(-1)))


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 2 ** 31 - 1), cx=st.floats(-50, 50), cy=st.floats(-50, 50),
       n=st.integers(1, 200))
def test_radial_inward_field_gives_full_guidance(seed, cx, cy, n):
    """Any purely radial inward velocity field (random positions, speeds and wound centre):
    theta = 0 for every cell and G = 1; reversed (outward), G = 0."""
    rng = np.random.default_rng(seed)
    r = rng.uniform(1.0, 100.0, n)
    ph = rng.uniform(-np.pi, np.pi, n)
    x, y = cx + r * np.cos(ph), cy + r * np.sin(ph)
    speed = rng.uniform(0.1, 50.0, n)
    vx, vy = -speed * np.cos(ph), -speed * np.sin(ph)
    assert guidance_from_arrays(x, y, vx, vy, cx, cy) == 1.0
    assert np.abs(signed_angle(cx - x, cy - y, vx, vy)).max() < 1e-9
    assert guidance_from_arrays(x, y, -vx, -vy, cx, cy) == 0.0


def test_radial_inward_trajectory_gives_full_guidance(traj):
    G = O.guidance(traj)
    assert float(G) == 1.0 and G.attrs["units"] == "1" and G.attrs["n_samples"] > 100
    assert float(O.guidance_all(traj)) == 1.0


def test_scalar_observables_are_xarray_with_units(traj):
    """Scalars come back as 0-d DataArrays (or Datasets of them) that carry units."""
    for obj, units in ((O.guidance(traj), "1"), (O.closure_timescale(traj), "min"),
                       (O.circular_variance([0.1, -0.1]), "1")):
        assert isinstance(obj, xr.DataArray) and obj.ndim == 0 and obj.attrs["units"] == units
    mu = O.effective_friction(traj)
    assert mu["mu_eff"].attrs["units"] == "nN hr um-1" and mu["mean_F_r"].attrs["units"] == "nN"
    le = O.leading_edge_loss(traj)
    assert le["fractional_loss"].attrs["units"] == "1" and le["time"].attrs["units"] == "min"
    fr = O.bond_angle_fractions(O.bond_angles(traj))
    assert float(fr["crawling_below45"]) == 1.0 and fr["crawling_n"].attrs["units"] == "1"
