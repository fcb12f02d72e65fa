import numpy as np

from woundheal.observables import _kernels as K


def _brute_distance(px, py, lx, ly, start):
    out = []
    for x, y in zip(px, py):
        best, inside = np.inf, False
        for q in range(start.size - 1):
            X, Y = lx[start[q]:start[q + 1]], ly[start[q]:start[q + 1]]
            Xn, Yn = np.roll(X, -1), np.roll(Y, -1)
            ex, ey = Xn - X, Yn - Y
            f = np.clip(((x - X) * ex + (y - Y) * ey) / (ex * ex + ey * ey), 0, 1)
            best = min(best, np.min((X + f * ex - x) ** 2 + (Y + f * ey - y) ** 2))
            cr = ((Y <= y) & (y < Yn)) | ((Yn <= y) & (y < Y))
            xc = X[cr] + (y - Y[cr]) / (Yn[cr] - Y[cr]) * (Xn[cr] - X[cr])
            inside ^= bool(np.sum(xc > x) % 2)
        out.append(-np.sqrt(best) if inside else np.sqrt(best))
    return np.array(out)


def test_distance_to_two_loops_matches_brute_force():
    rng = np.random.default_rng(1)
    phi = np.linspace(0, 2 * np.pi, 120, endpoint=False)
    r = 15 * (1 + 0.2 * np.cos(4 * phi))
    lx = np.r_[r * np.cos(phi), 40 + 3 * np.cos(phi[::4])]
    ly = np.r_[r * np.sin(phi), 3 * np.sin(phi[::4])]
    start = np.array([0, 120, 150])
    px, py = rng.uniform(-70, 70, 2000), rng.uniform(-70, 70, 2000)
    d = K.distance_to_loops(px, py, lx, ly, start)
    assert np.allclose(d, _brute_distance(px, py, lx, ly, start))
    assert (d < 0).sum() > 0
    assert np.allclose(K.distance_to_loops(px, py, lx, ly, start, False), np.abs(d))


def _two_squares():
    # vertices 0-5: a 2 x 1 rectangle split into two unit squares, both CCW
    vx = np.array([0.0, 1.0, 2.0, 2.0, 1.0, 0.0])
    vy = np.array([0.0, 0.0, 0.0, 1.0, 1.0, 1.0])
    cv = np.array([[0, 1, 4, 5], [1, 2, 3, 4]])
    return cv, vx, vy


def test_rasterise_and_points_in_cells_agree():
    cv, vx, vy = _two_squares()
    vx = vx * 10 + 0.3
    vy = vy * 10 + 0.2
    lab = np.full(25 * 15, -1, np.int32)
    K.rasterise(cv, vx, vy, -1.0, -1.0, 1.0, 25, 15, lab)
    gx, gy = np.meshgrid(-1.0 + np.arange(25), -1.0 + np.arange(15))
    ref = K.points_in_cells(gx.ravel(), gy.ravel(), cv, vx, vy)
    assert np.array_equal(lab, ref)
    assert (lab == 0).sum() == 100 and (lab == 1).sum() == 100


def test_edge_tables_wound_and_outer():
    cv, vx, vy = _two_squares()
    # pretend the bottom edges (0->1, 1->2) are a "wound" traversed in the cells' CCW order
    owner, wound, outer, n_rev, n_none = K.edge_tables(cv, 6, np.array([0, 1, 2]), np.array([0, 3]))
    assert list(owner[:2]) == [0, 1] and owner[2] == -1 and n_none == 1 and n_rev == 0
    assert list(wound) == [True, True] and list(outer) == [True, True]
    owner, *_ , n_rev, n_none = K.edge_tables(cv, 6, np.array([1, 0]), np.array([0, 2]))
    assert n_rev == 1  # edge 1->0 exists only as 0->1


def test_hull_perimeter_square_with_interior_points():
    x = np.array([0, 1, 1, 0, 0.5, 0.2, 1.0])
    y = np.array([0, 0, 1, 1, 0.5, 0.9, 0.4])
    assert K.hull_perimeter(x.astype(float), y.astype(float)) == 4.0
