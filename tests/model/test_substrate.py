"""The substrate lattice: layout, nearest-node search on a deformed mesh."""
import numpy as np
from hypothesis import given, settings, strategies as st

from woundheal.model.substrate import (build_node_grid, lattice_springs, make_lattice, nearest_node,
                                 nearest_node_lattice)


def test_lattice_springs_are_nearest_neighbours():
    lat = make_lattice(-20, 20, -20, 20, 1.387)
    x, y = lat.reference_positions()
    a, b = lattice_springs(lat)
    d = np.hypot(x[a] - x[b], y[a] - y[b])
    assert np.allclose(d, lat.a)
    deg = np.bincount(a, minlength=x.size) + np.bincount(b, minlength=x.size)
    inner = (np.abs(x) < 15) & (np.abs(y) < 15)
    assert (deg[inner] == 6).all()


@settings(max_examples=30, deadline=None)
@given(amp=st.floats(0.0, 2.0), wave=st.floats(8.0, 40.0), seed=st.integers(0, 1000))
def test_lattice_walk_finds_the_nearest_node_on_a_deformed_mesh(amp, wave, seed):
    """The O(1) walk used for binding agrees with an exhaustive bin search under smooth
    deformations of up to 2 um (1.4 lattice spacings)."""
    lat = make_lattice(-30, 30, -30, 30, 1.387)
    x, y = lat.reference_positions()
    rx = x + amp * np.sin(x / wave) * np.cos(y / (1.3 * wave))
    ry = y + amp * np.cos(x / (0.7 * wave))
    g = build_node_grid(rx, ry, lat)
    rng = np.random.default_rng(seed)
    for px, py in rng.uniform(-25, 25, (200, 2)):
        i = nearest_node(px, py, rx, ry, g.x0, g.y0, g.h, g.nbx, g.nby, g.start, g.items)
        j = nearest_node_lattice(px, py, rx, ry, lat.x_min, lat.y_min, lat.a, lat.nx, lat.ny)
        assert np.isclose(np.hypot(rx[i] - px, ry[i] - py), np.hypot(rx[j] - px, ry[j] - py))


@settings(max_examples=25, deadline=None)
@given(x_lo=st.floats(-40.0, -5.0), y_hi=st.floats(5.0, 40.0), amp=st.sampled_from([0.0, 1e-3, 0.3]),
       seed=st.integers(0, 1000))
def test_lattice_spring_forces_are_bit_identical_to_the_spring_list(x_lo, y_hi, amp, seed):
    """The row-wise kernel of the step gives spring_forces' sums bit for bit (both row
    parities at the edges, odd and even widths, rest and deformed)."""
    from woundheal.model.substrate import SpringWorkspace, lattice_spring_forces, spring_forces

    lat = make_lattice(x_lo, 20.0, -20.0, y_hi, 1.387)
    x, y = lat.reference_positions()
    rng = np.random.default_rng(seed)
    rx = x + amp * rng.standard_normal(x.size)
    ry = y + amp * rng.standard_normal(x.size)
    a, b = lattice_springs(lat)
    fx, fy = np.zeros(x.size), np.zeros(x.size)
    spring_forces(rx, ry, a, b, 17.3, lat.a, fx, fy)
    gx, gy = np.full(x.size, np.nan), np.full(x.size, np.nan)
    lattice_spring_forces(rx, ry, lat.nx, lat.ny, 17.3, lat.a, gx, gy, SpringWorkspace(x.size).g)
    assert np.array_equal(fx.view(np.int64), gx.view(np.int64))
    assert np.array_equal(fy.view(np.int64), gy.view(np.int64))
    from woundheal.model.substrate import RowWorkspace, lattice_spring_forces_rows

    rw = RowWorkspace(lat.nx)
    hx, hy = np.full(x.size, np.nan), np.full(x.size, np.nan)
    lattice_spring_forces_rows(rx, ry, lat.nx, lat.ny, 17.3, lat.a, hx, hy, rw.gE, rw.gL, rw.gR)
    assert np.array_equal(fx.view(np.int64), hx.view(np.int64))
    assert np.array_equal(fy.view(np.int64), hy.view(np.int64))
    from woundheal.model.substrate import lattice_spring_energy, spring_energy

    e = lattice_spring_energy(rx, ry, lat.nx, lat.ny, 17.3, lat.a, np.empty(lat.nx))
    assert e == spring_energy(rx, ry, a, b, 17.3, lat.a)


def test_crop_lattice_keeps_the_nodes_and_covers_the_box():
    from woundheal.model.substrate import crop_lattice

    lat = make_lattice(-80, 70, -60, 75, 1.387)
    x, y = lat.reference_positions()
    for box in ((-70, 60, -50, 65), (-80, 70, -60, 75), (-20, 3, 10, 11)):
        c = crop_lattice(lat, *box)
        cx, cy = c.reference_positions()
        # every cropped node is a node of the full lattice (to rounding; the first 200 checked)
        k = np.argmin(np.abs(x[None, :] - cx[:200, None]) + np.abs(y[None, :] - cy[:200, None]), axis=1)
        assert np.allclose(x[k], cx[:200], atol=1e-9) and np.allclose(y[k], cy[:200], atol=1e-9)
        assert cx.min() <= box[0] and cx.max() >= box[1] and cy.min() <= box[2] and cy.max() >= box[3]
        assert c.nx <= lat.nx and c.ny <= lat.ny
