import math

import numpy as np
import pytest

import woundheal.observables as O
from woundheal.observables.geometry import convex_hull_perimeter, polygon_moments


def flower(eps=0.2, n=2000, R=15.0):
    R0 = R / math.sqrt(1 + eps ** 2 / 2)
    phi = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = R0 * (1 + eps * np.cos(4 * phi))
    return r * np.cos(phi), r * np.sin(phi)


@pytest.mark.parametrize("orient", [1, -1])
def test_menger_curvature_of_a_circle(orient):
    phi = np.linspace(0, 2 * np.pi, 200, endpoint=False)[::orient]
    R = 12.0
    kap, w = O.loop_curvature(R * np.cos(phi), R * np.sin(phi), 3.0)
    assert np.allclose(kap, 1 / R, rtol=2e-3)  # convex wound positive, either orientation
    assert w.sum() == pytest.approx(2 * np.pi * R, rel=1e-3)


def test_flower_curvature_matches_spec_numbers():
    """Spec section 0 (SHAPES): for eps = 0.20 the minimum curvature is -0.252 /um and 23-25 % of
    the perimeter has kappa < 0; a clockwise loop as the wound contract lists it."""
    x, y = flower()
    kap, w = O.loop_curvature(x[::-1], y[::-1], 0.2)
    assert kap.min() == pytest.approx(-0.252, rel=0.02)
    assert 0.23 <= w[kap < 0].sum() / w.sum() <= 0.25


def test_normal_velocity_and_curvature_of_a_shrinking_circle(traj):
    s = O.edge_velocity_curvature(traj, s=3.0)
    assert s["v_n"].attrs["units"] == "um hr-1"
    assert np.allclose(s["v_n"].values, 14.0, rtol=1e-6)  # advancing into the wound at 14 um/hr
    R = 15.0 - 14.0 * s["time"].values / 60.0
    # stencil end points lie on the polygon chords, inside the circle by <= h^2/8R: <= 3 %
    assert np.allclose(s["kappa"].values, 1 / R, rtol=0.03)
    tc = float(traj["closure_time"])
    assert s["time"].max() <= 0.7 * tc + 1e-9  # pooled over t <= 0.7 t_c (A42)
    assert set(np.unique(s["mode"].values)) <= {1, 2}
    # persistent ids: the synthetic trajectory shuffles vertex slots every frame
    assert np.unique(s["vertex_id"].values).size == 96


def test_cell_wound_curvature_is_one_over_R(traj):
    k = O.cell_wound_curvature(traj)
    R = 15.0 - 14.0 * traj["time"].values / 60.0
    assert np.allclose(k.values[:, :12], (1 / R)[:, None], rtol=1e-9)
    assert np.all(np.isnan(k.values[:, 12:]))


def test_wound_shape_circle(traj):
    shp = O.wound_shape(traj)
    n = 96
    assert np.allclose(shp["circularity"].values, np.pi / (n * np.tan(np.pi / n)))
    assert np.allclose(shp["roughness"].values, 0.0, atol=1e-12)
    assert np.allclose(shp["aspect_ratio"].values, 1.0)
    assert np.all(shp["negative_curvature_fraction"].values == 0)


def test_ellipse_moments_and_hull():
    phi = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    a, b = 2 * 15 / math.sqrt(2), 15 / math.sqrt(2)
    x, y = 3 + a * np.cos(phi), -1 + b * np.sin(phi)
    A, Sx, Sy, Ixx, Ixy, Iyy = polygon_moments(x, y)
    cx, cy = Sx / A, Sy / A
    cov = np.array([[Ixx / A - cx * cx, Ixy / A - cx * cy], [Ixy / A - cx * cy, Iyy / A - cy * cy]])
    ev = np.linalg.eigvalsh(cov)
    assert math.sqrt(ev[1] / ev[0]) == pytest.approx(2.0, rel=1e-3)
    assert (cx, cy) == pytest.approx((3.0, -1.0))
    fx, fy = flower()
    assert convex_hull_perimeter(fx, fy) < np.hypot(np.diff(np.r_[fx, fx[0]]), np.diff(np.r_[fy, fy[0]])).sum()


def test_shape_index_and_tissue_energy_match_series(traj):
    q = O.shape_index(traj)
    assert np.allclose(q.mean("cell").values, traj["mean_shape_index"].values)
    assert np.allclose(O.tissue_energy(traj).values, traj["tissue_energy"].values)


def test_wound_and_outer_cells(traj):
    f = O.frames(traj)
    assert np.all(f.wound_cells[:, :12]) and not f.wound_cells[:, 12:].any()
    assert np.all(f.outer_cells[:, 48:]) and not f.outer_cells[:, :48].any()
    assert f.edge_issues == dict(reversed_wound_edges=0, unowned_wound_edges=0)
    assert np.all(O.leading_edge_count(traj).values == 12)


def test_energy_series(traj):
    e = O.energies(traj)
    assert e["tissue_energy"].attrs["units"] == "nN um"
    assert np.allclose(e["substrate_strain_energy"].values, traj["substrate_strain_energy"].values)
