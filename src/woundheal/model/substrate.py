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
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["Lattice", "make_lattice", "crop_lattice", "lattice_springs", "linear_stiffness", "spring_forces",
           "lattice_spring_forces", "lattice_spring_forces_rows", "lattice_spring_energy",
           "SpringWorkspace", "RowWorkspace",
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


def crop_lattice(lat: Lattice, x_lo: float, x_hi: float, y_lo: float, y_hi: float) -> Lattice:
    """The part of ``lat`` that covers the box [x_lo, x_hi] x [y_lo, y_hi] with one spare column
    and row on every side (as ``make_lattice`` leaves): the same nodes, so a smaller lattice keeps
    the registration of the larger one on the tissue. Rows are cropped in pairs, which keeps the
    odd rows' half-spacing shift on the same rows. Never larger than ``lat``."""
    dy = lat.a * math.sqrt(3.0) / 2.0
    i0 = max(0, int(math.floor((x_lo - lat.x_min) / lat.a)) - 1)
    i1 = min(lat.nx - 1, int(math.ceil((x_hi - lat.x_min) / lat.a)) + 1)
    j0 = max(0, int(math.floor((y_lo - lat.y_min) / dy)) - 1)
    j0 -= j0 % 2
    j1 = min(lat.ny - 1, int(math.ceil((y_hi - lat.y_min) / dy)) + 1)
    if i0 == 0 and j0 == 0 and i1 == lat.nx - 1 and j1 == lat.ny - 1:
        return lat
    return Lattice(lat.x_min + i0 * lat.a, lat.y_min + j0 * dy, lat.a, i1 - i0 + 1, j1 - j0 + 1)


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


@intrinsic
def _fma(typingctx, a, b, c):
    """a * b + c rounded once (LLVM's fma), for kernels that must reproduce a contraction the
    compiler made in a fastmath kernel without giving the compiler that freedom elsewhere."""
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        d = ir.DoubleType()
        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(d, [d, d, d]),
                                            "llvm.fma.f64")
        return builder.call(fn, args)

    return sig, codegen


class SpringWorkspace:
    """Per-spring scratch of :func:`lattice_spring_forces` (one array per spring family and
    component, indexed by the spring's first node), allocated once per lattice."""

    def __init__(self, n_nodes: int):
        self.g = np.zeros((6, n_nodes))


@njit(cache=True, error_model="numpy")
def _spring_row(x0, y0, x1, y1, k_s, a, gx, gy):
    # spring_forces' arithmetic as compiled with fastmath: l^2 = fma(dy, dy, dx dx), no other
    # contraction (its c * dx has two uses); contiguous rows and no ZeroDivisionError branch
    # (error_model numpy: a zero-length spring gives inf, where spring_forces raises), so this
    # loop vectorises
    for k in range(gx.shape[0]):
        dx = x1[k] - x0[k]
        dy = y1[k] - y0[k]
        l = math.sqrt(_fma(dy, dy, dx * dx))
        c = k_s * (l - a) / l
        gx[k] = c * dx
        gy[k] = c * dy


@njit(cache=True)
def lattice_spring_forces(rx, ry, nx, ny, k_s, a, fx, fy, g):
    """Spring forces (nN) on every node of the triangular lattice ``make_lattice`` lays out,
    with the springs ``lattice_springs`` lists, written to ``fx, fy`` (not added): bit for bit
    :func:`spring_forces` into zeroed arrays (each node sums its six springs in the order of
    the spring list), without the scatter. ``g``: (6, n_nodes) scratch (``SpringWorkspace``)."""
    gEx, gEy, gLx, gLy, gRx, gRy = g[0], g[1], g[2], g[3], g[4], g[5]
    # each spring once, stored at its first node: east (p, p+1), upper-left, upper-right
    for j in range(ny):
        b = j * nx
        _spring_row(rx[b:b + nx - 1], ry[b:b + nx - 1], rx[b + 1:b + nx], ry[b + 1:b + nx], k_s, a,
                    gEx[b:b + nx - 1], gEy[b:b + nx - 1])
        if j + 1 < ny:
            sh = j % 2
            # upper-left of (i, j) is (i - 1 + sh, j + 1), for i >= 1 - sh
            s0 = b + 1 - sh
            n = nx - 1 + sh
            q0 = s0 + nx - 1 + sh
            _spring_row(rx[s0:s0 + n], ry[s0:s0 + n], rx[q0:q0 + n], ry[q0:q0 + n], k_s, a,
                        gLx[s0:s0 + n], gLy[s0:s0 + n])
            # upper-right of (i, j) is (i + sh, j + 1), for i <= nx - 1 - sh
            n = nx - sh
            q0 = b + nx + sh
            _spring_row(rx[b:b + n], ry[b:b + n], rx[q0:q0 + n], ry[q0:q0 + n], k_s, a,
                        gRx[b:b + n], gRy[b:b + n])
    # each node sums its springs in spring-list order: east (as second node, then first), then
    # upper-left (from the row below, then its own), then upper-right likewise
    for j in range(ny):
        base = j * nx
        shd = (j - 1) % 2  # parity of the row below
        sh = j % 2
        for i in range(nx):
            p = base + i
            ax = 0.0
            ay = 0.0
            if i >= 1:
                ax -= gEx[p - 1]
                ay -= gEy[p - 1]
            if i <= nx - 2:
                ax += gEx[p]
                ay += gEy[p]
            if j >= 1 and i <= nx - 2 + shd:
                q = p - nx + 1 - shd
                ax -= gLx[q]
                ay -= gLy[q]
            if j + 1 < ny and i >= 1 - sh:
                ax += gLx[p]
                ay += gLy[p]
            if j >= 1 and i >= shd:
                q = p - nx - shd
                ax -= gRx[q]
                ay -= gRy[q]
            if j + 1 < ny and i <= nx - 1 - sh:
                ax += gRx[p]
                ay += gRy[p]
            fx[p] = ax
            fy[p] = ay


class RowWorkspace:
    """Row scratch of :func:`lattice_spring_forces_rows` for a lattice ``nx`` nodes wide: the
    east springs of one row and the upper-left / upper-right springs of two (this row's and the
    one below), so the scratch stays in cache whatever the lattice's size."""

    def __init__(self, nx: int):
        self.gE = np.zeros((2, nx))
        self.gL = np.zeros((2, 2, nx))
        self.gR = np.zeros((2, 2, nx))


@njit(cache=True, error_model="numpy")
def _sum_interior(fx, fy, eX, eY, lpX, lpY, lcX, lcY, rpX, rpY, rcX, rcY):
    # the nodes 1 .. nx-2 of an interior row (fx, fy: the row's): all six springs, in
    # spring-list order (east in, east out, upper-left from below, own, upper-right from below,
    # own). The caller passes the springs from the row below shifted by the row's parity shd
    # (lpX[i] is the row's lpX[i + 1 - shd], rpX[i - 1] its rpX[i - shd]), so that no index
    # carries a runtime offset: numba's negative-index wraparound on such an index turns each
    # load into a scalar one and the loop no longer vectorises
    for i in range(1, fx.shape[0] - 1):
        ax = 0.0
        ay = 0.0
        ax -= eX[i - 1]
        ay -= eY[i - 1]
        ax += eX[i]
        ay += eY[i]
        ax -= lpX[i]
        ay -= lpY[i]
        ax += lcX[i]
        ay += lcY[i]
        ax -= rpX[i - 1]
        ay -= rpY[i - 1]
        ax += rcX[i]
        ay += rcY[i]
        fx[i] = ax
        fy[i] = ay


@njit(cache=True)
def lattice_spring_forces_rows(rx, ry, nx, ny, k_s, a, fx, fy, gE, gL, gR):
    """:func:`lattice_spring_forces` (bit for bit the same forces, written to ``fx, fy``) with
    row-sized scratch (``RowWorkspace``): each row's springs are computed, then its nodes' sums,
    before the next row, so no spring array the size of the lattice is written and read back."""
    for j in range(ny):
        b = j * nx
        cur = j % 2
        prv = 1 - cur
        sh = j % 2
        shd = (j - 1) % 2
        _spring_row(rx[b:b + nx - 1], ry[b:b + nx - 1], rx[b + 1:b + nx], ry[b + 1:b + nx], k_s, a,
                    gE[0, :nx - 1], gE[1, :nx - 1])
        if j + 1 < ny:
            s0 = b + 1 - sh
            n = nx - 1 + sh
            q0 = s0 + nx - 1 + sh
            _spring_row(rx[s0:s0 + n], ry[s0:s0 + n], rx[q0:q0 + n], ry[q0:q0 + n], k_s, a,
                        gL[cur, 0, 1 - sh:1 - sh + n], gL[cur, 1, 1 - sh:1 - sh + n])
            n = nx - sh
            q0 = b + nx + sh
            _spring_row(rx[b:b + n], ry[b:b + n], rx[q0:q0 + n], ry[q0:q0 + n], k_s, a,
                        gR[cur, 0, :n], gR[cur, 1, :n])
        interior = 0 < j < ny - 1 and nx > 2
        if interior:
            o = 1 - shd
            _sum_interior(fx[b:b + nx], fy[b:b + nx], gE[0], gE[1], gL[prv, 0, o:],
                          gL[prv, 1, o:], gL[cur, 0], gL[cur, 1], gR[prv, 0, o:], gR[prv, 1, o:],
                          gR[cur, 0], gR[cur, 1])
        # the nodes _sum_interior has not summed: the row's two ends, or all of a first or last row
        n_edge = 2 if interior else nx
        for q in range(n_edge):
            i = q if not interior or q == 0 else nx - 1
            ax = 0.0
            ay = 0.0
            if i >= 1:
                ax -= gE[0, i - 1]
                ay -= gE[1, i - 1]
            if i <= nx - 2:
                ax += gE[0, i]
                ay += gE[1, i]
            if j >= 1 and i <= nx - 2 + shd:
                ax -= gL[prv, 0, i + 1 - shd]
                ay -= gL[prv, 1, i + 1 - shd]
            if j + 1 < ny and i >= 1 - sh:
                ax += gL[cur, 0, i]
                ay += gL[cur, 1, i]
            if j >= 1 and i >= shd:
                ax -= gR[prv, 0, i - shd]
                ay -= gR[prv, 1, i - shd]
            if j + 1 < ny and i <= nx - 1 - sh:
                ax += gR[cur, 0, i]
                ay += gR[cur, 1, i]
            fx[b + i] = ax
            fy[b + i] = ay


@njit(cache=True, error_model="numpy")
def _energy_row(x0, y0, x1, y1, k_s, a, e):
    # spring_energy's arithmetic (no fastmath there: no contraction) per spring, vectorised
    for k in range(e.shape[0]):
        dx = x1[k] - x0[k]
        dy = y1[k] - y0[k]
        d = math.sqrt(dx * dx + dy * dy) - a
        e[k] = 0.5 * k_s * d * d


@njit(cache=True)
def lattice_spring_energy(rx, ry, nx, ny, k_s, a, buf):
    """:func:`spring_energy` of the ``lattice_springs`` of a ``make_lattice`` layout, bit for
    bit: each row's spring energies (vectorised) into ``buf`` (at least ``nx`` long), then added
    one by one in spring-list order (east springs row by row, then upper-left, then
    upper-right)."""
    e = 0.0
    for j in range(ny):
        b = j * nx
        _energy_row(rx[b:b + nx - 1], ry[b:b + nx - 1], rx[b + 1:b + nx], ry[b + 1:b + nx], k_s, a,
                    buf[:nx - 1])
        for i in range(nx - 1):
            e += buf[i]
    for j in range(ny - 1):
        b = j * nx
        sh = j % 2
        s0 = b + 1 - sh
        n = nx - 1 + sh
        q0 = s0 + nx - 1 + sh
        _energy_row(rx[s0:s0 + n], ry[s0:s0 + n], rx[q0:q0 + n], ry[q0:q0 + n], k_s, a, buf[:n])
        for i in range(n):
            e += buf[i]
    for j in range(ny - 1):
        b = j * nx
        sh = j % 2
        n = nx - sh
        q0 = b + nx + sh
        _energy_row(rx[b:b + n], ry[b:b + n], rx[q0:q0 + n], ry[q0:q0 + n], k_s, a, buf[:n])
        for i in range(n):
            e += buf[i]
    return e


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
