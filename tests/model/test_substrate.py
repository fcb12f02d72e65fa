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
