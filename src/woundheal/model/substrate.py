"""The elastic substrate: a triangular lattice of harmonic springs (Methods, "Cell-substrate
interactions"), its node dynamics, and the quasi-static and rigid variants.

Lattice layout (also in ``docs/trajectory-format.md``): node (i, j), i in [0, nx), j in [0, ny),
has index ``j * nx + i`` and reference position

    x = x_min + (i + (j % 2) / 2) a,     y = y_min + j a sqrt(3) / 2.

Each node is joined to its six nearest neighbours by springs of rest length ``a`` and stiffness
``k_s = sqrt(3) E_s h_s / 2`` (so that E_s = 2 k_s / (sqrt(3) h_s)); the outermost ring of nodes
is fixed (A07). Units: um, nN, hr.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

__all__ = ["Lattice", "make_lattice", "lattice_springs", "linear_stiffness", "spring_forces",
           "spring_energy",
           "NodeGrid", "build_node_grid", "nearest_node", "nearest_node_lattice", "boundary_nodes"]


class Lattice(NamedTuple):
    """Geometry of the triangular lattice (um)."""

    x_min: float
    y_min: float
    a: float
    nx: int
    ny: int

    @property
    def n_nodes(self) -> int:
        return self.nx * self.ny

    def reference_positions(self) -> tuple[np.ndarray, np.ndarray]:
        j, i = np.divmod(np.arange(self.nx * self.ny), self.nx)
        x = self.x_min + (i + 0.5 * (j % 2)) * self.a
        y = self.y_min + j * self.a * math.sqrt(3.0) / 2.0
        return x, y


def make_lattice(x_lo: float, x_hi: float, y_lo: float, y_hi: float, a: float) -> Lattice:
    """A lattice of spacing ``a`` (um) covering the box [x_lo, x_hi] x [y_lo, y_hi]."""
    dy = a * math.sqrt(3.0) / 2.0
    nx = int(math.ceil((x_hi - x_lo) / a)) + 2
    ny = int(math.ceil((y_hi - y_lo) / dy)) + 2
    if ny % 2 == 0:  # odd row count keeps the lattice symmetric top to bottom
        ny += 1
    x_min = 0.5 * (x_lo + x_hi) - 0.5 * (nx - 0.5) * a
    y_min = 0.5 * (y_lo + y_hi) - 0.5 * (ny - 1) * dy
    return Lattice(x_min, y_min, a, nx, ny)


def lattice_springs(lat: Lattice) -> tuple[np.ndarray, np.ndarray]:
    """Node index pairs (a, b) of the nearest-neighbour springs, each pair once."""
    nx, ny = lat.nx, lat.ny
    j, i = np.divmod(np.arange(nx * ny), nx)
    idx = j * nx + i
    pairs = []
    # east neighbour
    m = i + 1 < nx
    pairs.append((idx[m], idx[m] + 1))
    # the two neighbours in the row above: odd rows are shifted right by a/2
    up = j + 1 < ny
    shift = j % 2  # on an odd row, the upper-left neighbour has the same i, upper-right i+1
    ul_i = i - 1 + shift
    ur_i = i + shift
    m = up & (ul_i >= 0)
    pairs.append((idx[m], (j[m] + 1) * nx + ul_i[m]))
    m = up & (ur_i < nx)
    pairs.append((idx[m], (j[m] + 1) * nx + ur_i[m]))
    a = np.concatenate([p[0] for p in pairs]).astype(np.int64)
    b = np.concatenate([p[1] for p in pairs]).astype(np.int64)
    return a, b


def linear_stiffness(r0x, r0y, sa, sb, k_s):
    """Small-strain stiffness matrix K (nN/um, scipy CSR, 2n x 2n, rows and columns ordered
    x0, y0, x1, y1, ...) of the springs (sa, sb) about the node positions (r0x, r0y): the
    spring force on the nodes is -K u for displacements u (um)."""
    import scipy.sparse as sp

    n = r0x.size
    ex = r0x[sb] - r0x[sa]
    ey = r0y[sb] - r0y[sa]
    L = np.hypot(ex, ey)
    ex, ey = ex / L, ey / L
    rows, cols, vals = [], [], []
    for val, di, dj in ((ex * ex, 0, 0), (ex * ey, 0, 1), (ey * ex, 1, 0), (ey * ey, 1, 1)):
        v = k_s * val
        for (p, q, sgn) in ((sa, sa, 1.0), (sb, sb, 1.0), (sa, sb, -1.0), (sb, sa, -1.0)):
            rows.append(2 * p + di)
            cols.append(2 * q + dj)
            vals.append(sgn * v)
    return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                         shape=(2 * n, 2 * n))


def boundary_nodes(lat: Lattice) -> np.ndarray:
    """Boolean mask of the outermost ring (fixed, A07)."""
    j, i = np.divmod(np.arange(lat.nx * lat.ny), lat.nx)
    return (i == 0) | (i == lat.nx - 1) | (j == 0) | (j == lat.ny - 1)


@njit(cache=True, fastmath=True)
def spring_forces(rx, ry, sa, sb, k_s, a, fx, fy):
    """Add the harmonic spring forces (nN) on every node to ``fx, fy``.

    E_sub = sum (k_s/2)(|r_a - r_b| - a)^2; the force on node a is
    k_s (l - a) (r_b - r_a)/l.
    """
    for s in range(sa.shape[0]):
        p = sa[s]
        q = sb[s]
        dx = rx[q] - rx[p]
        dy = ry[q] - ry[p]
        l = math.sqrt(dx * dx + dy * dy)
        c = k_s * (l - a) / l
        fx[p] += c * dx
        fy[p] += c * dy
        fx[q] -= c * dx
        fy[q] -= c * dy


@njit(cache=True)
def spring_energy(rx, ry, sa, sb, k_s, a):
    """Total spring energy (nN um)."""
    e = 0.0
    for s in range(sa.shape[0]):
        dx = rx[sb[s]] - rx[sa[s]]
        dy = ry[sb[s]] - ry[sa[s]]
        d = math.sqrt(dx * dx + dy * dy) - a
        e += 0.5 * k_s * d * d
    return e


class NodeGrid(NamedTuple):
    """A bin grid over current node positions for nearest-node queries."""

    x0: float
    y0: float
    h: float
    nbx: int
    nby: int
    start: np.ndarray  # (nbx*nby + 1,) CSR offsets
    items: np.ndarray  # node indices sorted by bin


@njit(cache=True)
def _bin_nodes(rx, ry, x0, y0, h, nbx, nby):
    n = rx.shape[0]
    b = np.empty(n, np.int64)
    counts = np.zeros(nbx * nby + 1, np.int64)
    for k in range(n):
        bx = int((rx[k] - x0) / h)
        by = int((ry[k] - y0) / h)
        bx = min(max(bx, 0), nbx - 1)
        by = min(max(by, 0), nby - 1)
        b[k] = by * nbx + bx
        counts[b[k] + 1] += 1
    for q in range(nbx * nby):
        counts[q + 1] += counts[q]
    fill = counts[:-1].copy()
    items = np.empty(n, np.int64)
    for k in range(n):
        items[fill[b[k]]] = k
        fill[b[k]] += 1
    return counts, items


def build_node_grid(rx, ry, lat: Lattice) -> NodeGrid:
    h = lat.a
    x0 = lat.x_min - lat.a
    y0 = lat.y_min - lat.a
    nbx = int((lat.nx + 2) * lat.a / h) + 2
    nby = int((lat.ny * lat.a * math.sqrt(3) / 2 + 2 * lat.a) / h) + 2
    start, items = _bin_nodes(rx, ry, x0, y0, h, nbx, nby)
    return NodeGrid(x0, y0, h, nbx, nby, start, items)


@njit(cache=True)
def nearest_node(px, py, rx, ry, x0, y0, h, nbx, nby, start, items):
    """Index of the node nearest to (px, py), searching bin rings outward until no closer node
    can exist. Returns -1 if the grid is empty."""
    bx = int((px - x0) / h)
    by = int((py - y0) / h)
    bx = min(max(bx, 0), nbx - 1)
    by = min(max(by, 0), nby - 1)
    best = -1
    bd = 1e300
    ring = 0
    maxring = max(nbx, nby)
    while ring <= maxring:
        for qy in range(by - ring, by + ring + 1):
            if qy < 0 or qy >= nby:
                continue
            for qx in range(bx - ring, bx + ring + 1):
                if qx < 0 or qx >= nbx:
                    continue
                if abs(qx - bx) != ring and abs(qy - by) != ring:
                    continue
                q = qy * nbx + qx
                for t in range(start[q], start[q + 1]):
                    k = items[t]
                    dx = rx[k] - px
                    dy = ry[k] - py
                    d = dx * dx + dy * dy
                    if d < bd:
                        bd = d
                        best = k
        # every point outside ring r is at least r*h away from the query
        if best >= 0 and math.sqrt(bd) <= ring * h:
            break
        ring += 1
    return best


@njit(cache=True)
def nearest_node_lattice(px, py, rx, ry, x_min, y_min, a, nx, ny):
    """Index of the node nearest to (px, py) on the deformed lattice: start from the reference
    lattice site under the point and walk to closer neighbours until none is closer. Exact for a
    deformed lattice that remains a Delaunay-like triangulation (small strain); O(1) per query."""
    dy = a * math.sqrt(3.0) / 2.0
    j = int(round((py - y_min) / dy))
    j = min(max(j, 0), ny - 1)
    i = int(round((px - x_min) / a - 0.5 * (j % 2)))
    i = min(max(i, 0), nx - 1)
    best = j * nx + i
    bd = (rx[best] - px) ** 2 + (ry[best] - py) ** 2
    for _ in range(nx + ny):
        improved = False
        jj = best // nx
        ii = best - jj * nx
        sh = jj % 2
        for t in range(6):
            if t == 0:
                qi, qj = ii + 1, jj
            elif t == 1:
                qi, qj = ii - 1, jj
            elif t == 2:
                qi, qj = ii - 1 + sh, jj + 1
            elif t == 3:
                qi, qj = ii + sh, jj + 1
            elif t == 4:
                qi, qj = ii - 1 + sh, jj - 1
            else:
                qi, qj = ii + sh, jj - 1
            if qi < 0 or qi >= nx or qj < 0 or qj >= ny:
                continue
            q = qj * nx + qi
            d = (rx[q] - px) ** 2 + (ry[q] - py) ** 2
            if d < bd:
                bd = d
                best = q
                improved = True
        if not improved:
            break
    return best
