"""Traction stress and strain energy of the substrate by the paper's grid method (Methods,
"Traction stress computation"), plus tractions taken directly from the spring mesh (S15 Fig).

Grid method (spec 3.14, A27), used for every reproduced number (Fig 1C/F, Fig 2B/D, Fig 3B/F,
S2 Fig, S6 Fig, S8 Fig, S10 Fig E, S11 Fig):

1. node displacements u = r - r0 (um) are interpolated onto a square grid of spacing ``h_g``
   (default 1 um) by linear barycentric interpolation on the reference triangular lattice
   (Lagrangian: a grid point is a material point of the undeformed substrate). The grid is the
   set of points at integer multiples of ``h_g`` (so it is aligned with the wound centre at the
   origin) inside the rectangle that the lattice triangulates completely; the strips outside it
   are narrower than a/2 and lie next to the fixed outer ring, where u = 0.
2. strain eps_kl = (d_k u_l + d_l u_k)/2 by second-order finite differences (central inside,
   second-order one-sided on the grid edges, as ``numpy.gradient(edge_order=2)``).
3. stress, ``law="paper"`` (the paper's Eq., used by the figures, spec A27):
       sigma_kl = E_s nu/((1+nu)(1-2nu)) delta_kl eps_mm + E_s/(1+nu) eps_kl
   ``law="network"``: the 2-D law that the triangular spring network actually obeys (spec 3.16
   item 10): lambda_2D = mu_2D = (3/8) E_s h_s per unit thickness, i.e. divided by h_s
       sigma_kl = (3/8) E_s (delta_kl eps_mm + 2 eps_kl)
   (independent of ``nu``: the lattice fixes nu = 1/3). The shear terms of the two laws agree;
   the paper's dilational coefficient is twice the network's.
4. traction ``T_k = -h_s d_l sigma_kl``: the force per area that the **cells exert on the
   substrate**. The paper writes ``+h_s d_l sigma_kl``, which is the substrate's reaction on the
   cells; its stated directions (crawling tractions point outward, purse-string tractions into
   the gap) are those of the cell-on-substrate traction, so the sign is flipped here (spec
   section 0 and A27). Under a crawling edge T_r > 0 and u_r > 0.
5. strain-energy density U = eps_kl sigma_kl / 2 and SE = sum_grid h_s U h_g^2.

Units: lengths um, E_s in kPa = nN/um^2, so stresses sigma and tractions T in nN/um^2 (= kPa;
the observables layer reports tractions in Pa), U in nN/um^2 (energy per volume, nN um/um^3),
SE in nN um.

The grid-to-triangle map is computed once per (lattice, h_g) and cached; the kernels are numba
functions over flat arrays, so :func:`strain_energy` costs well under a millisecond for a
200 um x 200 um substrate (the simulator calls it every recorded frame).
"""
from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np
from numba import njit

from .substrate import Lattice, boundary_nodes, lattice_springs, spring_forces

__all__ = ["LAWS", "GridMap", "grid_map", "lame", "strain_energy", "grid_fields",
           "direct_tractions", "bond_tractions", "node_area", "sample_grid",
           "compare_tractions"]

LAWS = ("paper", "network")


def lame(E_s: float, nu: float, law: str = "paper") -> tuple[float, float]:
    """Lame coefficients (lambda, mu) in nN/um^2 of the stress law sigma = lambda tr(eps) I +
    2 mu eps (per unit volume; multiply by h_s for 2-D stress). ``law="paper"``: the paper's
    Methods formula (3-D, lambda = E nu/((1+nu)(1-2nu)), 2 mu = E/(1+nu)); ``law="network"``:
    the spring-network law lambda = mu = 3 E_s / 8 (spec 3.16 item 10)."""
    if law == "paper":
        if not nu < 0.5:
            raise ValueError(f"nu must be < 1/2 for the paper's stress law, got {nu}")
        return E_s * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E_s / (2.0 * (1.0 + nu))
    if law == "network":
        return 0.375 * E_s, 0.375 * E_s
    raise ValueError(f"law must be one of {LAWS}, got {law!r}")


class GridMap(NamedTuple):
    """The square grid and, per grid point, the three lattice nodes of its reference triangle
    with barycentric weights. Grid arrays are (ny_g, nx_g), row = y, flattened C-order."""

    x: np.ndarray  # (nx_g,) um
    y: np.ndarray  # (ny_g,) um
    h: float
    tri: np.ndarray  # (ny_g*nx_g, 3) int64 node indices
    w: np.ndarray  # (ny_g*nx_g, 3) float64 weights


@njit(cache=True)
def _locate(px, py, x_min, y_min, a, nx, ny, tri, w, k):
    """Reference triangle of point (px, py) on the lattice and its barycentric weights."""
    dy = a * math.sqrt(3.0) / 2.0
    tr = (py - y_min) / dy
    j = int(math.floor(tr))
    if j < 0:
        j = 0
    if j > ny - 2:
        j = ny - 2
    t = tr - j
    o_l = 0.5 * (j % 2)
    o_u = 0.5 * ((j + 1) % 2)
    s = (px - x_min) / a
    il = int(math.floor(s - o_l))
    xi = s - o_l - il
    iu = il + (1 if j % 2 == 1 else 0)  # upper node above the midpoint of lower edge (il, il+1)
    if xi < 0.5 * t:
        ja, ia = j, il
        jb, ib = j + 1, iu - 1
        jc, ic = j + 1, iu
    elif xi > 1.0 - 0.5 * t:
        ja, ia = j, il + 1
        jb, ib = j + 1, iu
        jc, ic = j + 1, iu + 1
    else:
        ja, ia = j, il
        jb, ib = j, il + 1
        jc, ic = j + 1, iu
    ia = min(max(ia, 0), nx - 1)
    ib = min(max(ib, 0), nx - 1)
    ic = min(max(ic, 0), nx - 1)
    xa = x_min + (ia + 0.5 * (ja % 2)) * a
    ya = y_min + ja * dy
    xb = x_min + (ib + 0.5 * (jb % 2)) * a
    yb = y_min + jb * dy
    xc = x_min + (ic + 0.5 * (jc % 2)) * a
    yc = y_min + jc * dy
    det = (yb - yc) * (xa - xc) + (xc - xb) * (ya - yc)
    wa = ((yb - yc) * (px - xc) + (xc - xb) * (py - yc)) / det
    wb = ((yc - ya) * (px - xc) + (xa - xc) * (py - yc)) / det
    tri[k, 0] = ja * nx + ia
    tri[k, 1] = jb * nx + ib
    tri[k, 2] = jc * nx + ic
    w[k, 0] = wa
    w[k, 1] = wb
    w[k, 2] = 1.0 - wa - wb


@njit(cache=True)
def _build_map(gx, gy, x_min, y_min, a, nx, ny):
    n = gx.shape[0] * gy.shape[0]
    tri = np.empty((n, 3), np.int64)
    w = np.empty((n, 3), np.float64)
    k = 0
    for iy in range(gy.shape[0]):
        for ix in range(gx.shape[0]):
            _locate(gx[ix], gy[iy], x_min, y_min, a, nx, ny, tri, w, k)
            k += 1
    return tri, w


@functools.lru_cache(maxsize=32)
def grid_map(lat: Lattice, h_g: float = 1.0) -> GridMap:
    """The square grid of spacing ``h_g`` (um) for lattice ``lat`` and its interpolation map
    (cached per (lattice, h_g))."""
    lat = Lattice(float(lat.x_min), float(lat.y_min), float(lat.a), int(lat.nx), int(lat.ny))
    h = float(h_g)
    if not h > 0:
        raise ValueError(f"grid spacing must be positive, got {h_g}")
    dy = lat.a * math.sqrt(3.0) / 2.0
    # rectangle triangulated by the lattice: odd rows start a/2 right, even rows end a/2 left
    x_lo, x_hi = lat.x_min + 0.5 * lat.a, lat.x_min + (lat.nx - 1) * lat.a
    y_lo, y_hi = lat.y_min, lat.y_min + (lat.ny - 1) * dy
    eps = 1e-9 * h
    x = h * np.arange(math.ceil((x_lo - eps) / h), math.floor((x_hi + eps) / h) + 1)
    y = h * np.arange(math.ceil((y_lo - eps) / h), math.floor((y_hi + eps) / h) + 1)
    if x.size < 3 or y.size < 3:
        raise ValueError(f"grid spacing {h_g} um leaves fewer than 3 grid points across the lattice")
    tri, w = _build_map(x, y, lat.x_min, lat.y_min, lat.a, lat.nx, lat.ny)
    for arr in (x, y, tri, w):
        arr.setflags(write=False)
    return GridMap(x, y, h, tri, w)


@njit(cache=True)
def _interp(ux, uy, tri, w, gx, gy):
    for k in range(tri.shape[0]):
        a, b, c = tri[k, 0], tri[k, 1], tri[k, 2]
        gx[k] = w[k, 0] * ux[a] + w[k, 1] * ux[b] + w[k, 2] * ux[c]
        gy[k] = w[k, 0] * uy[a] + w[k, 1] * uy[b] + w[k, 2] * uy[c]


@njit(cache=True, inline="always")
def _dx(f, iy, ix, nyg, nxg, h):
    r = iy * nxg
    if ix == 0:
        return (-3.0 * f[r] + 4.0 * f[r + 1] - f[r + 2]) / (2.0 * h)
    if ix == nxg - 1:
        k = r + ix
        return (3.0 * f[k] - 4.0 * f[k - 1] + f[k - 2]) / (2.0 * h)
    return (f[r + ix + 1] - f[r + ix - 1]) / (2.0 * h)


@njit(cache=True, inline="always")
def _dy(f, iy, ix, nyg, nxg, h):
    if iy == 0:
        return (-3.0 * f[ix] + 4.0 * f[nxg + ix] - f[2 * nxg + ix]) / (2.0 * h)
    if iy == nyg - 1:
        k = iy * nxg + ix
        return (3.0 * f[k] - 4.0 * f[k - nxg] + f[k - 2 * nxg]) / (2.0 * h)
    return (f[(iy + 1) * nxg + ix] - f[(iy - 1) * nxg + ix]) / (2.0 * h)


@njit(cache=True, error_model="numpy")
def _se_row_interior(xc, xd, xu, yc, yd, yu, h, lam, mu, u):
    # the interior points of one interior grid row: _strain_energy's density, branch-free so it
    # vectorises (the same operations per point; error_model numpy only drops the h = 0 check).
    # xc, xd, xu: gx on the row, the row below and the row above (likewise y), each its own
    # slice, so that no index carries a runtime offset: numba's negative-index wraparound on
    # such an index (r + ix - nxg) turns each load into a scalar one
    for ix in range(1, xc.shape[0] - 1):
        exx = (xc[ix + 1] - xc[ix - 1]) / (2.0 * h)
        eyy = (yu[ix] - yd[ix]) / (2.0 * h)
        exy = 0.5 * ((xu[ix] - xd[ix]) / (2.0 * h) + (yc[ix + 1] - yc[ix - 1]) / (2.0 * h))
        tr = exx + eyy
        u[ix] = 0.5 * lam * tr * tr + mu * (exx * exx + eyy * eyy + 2.0 * exy * exy)


@njit(cache=True)
def _strain_energy(ux, uy, tri, w, nyg, nxg, h, lam, mu, h_s):
    n = nyg * nxg
    gx = np.empty(n)
    gy = np.empty(n)
    _interp(ux, uy, tri, w, gx, gy)
    u = np.empty(nxg)
    tot = 0.0
    for iy in range(nyg):
        interior = 0 < iy < nyg - 1 and nxg > 2
        if interior:
            r = iy * nxg
            _se_row_interior(gx[r:r + nxg], gx[r - nxg:r], gx[r + nxg:r + 2 * nxg],
                             gy[r:r + nxg], gy[r - nxg:r], gy[r + nxg:r + 2 * nxg], h, lam, mu, u)
        for ix in range(nxg):
            if interior and 0 < ix < nxg - 1:
                tot += u[ix]
                continue
            exx = _dx(gx, iy, ix, nyg, nxg, h)
            eyy = _dy(gy, iy, ix, nyg, nxg, h)
            exy = 0.5 * (_dy(gx, iy, ix, nyg, nxg, h) + _dx(gy, iy, ix, nyg, nxg, h))
            tr = exx + eyy
            tot += 0.5 * lam * tr * tr + mu * (exx * exx + eyy * eyy + 2.0 * exy * exy)
    return tot * h_s * h * h


@njit(cache=True)
def _fields(ux, uy, tri, w, nyg, nxg, h, lam, mu, h_s, out):
    # out rows: ux uy exx eyy exy sxx syy sxy Tx Ty U
    gx = out[0]
    gy = out[1]
    _interp(ux, uy, tri, w, gx, gy)
    for iy in range(nyg):
        for ix in range(nxg):
            k = iy * nxg + ix
            exx = _dx(gx, iy, ix, nyg, nxg, h)
            eyy = _dy(gy, iy, ix, nyg, nxg, h)
            exy = 0.5 * (_dy(gx, iy, ix, nyg, nxg, h) + _dx(gy, iy, ix, nyg, nxg, h))
            tr = exx + eyy
            sxx = lam * tr + 2.0 * mu * exx
            syy = lam * tr + 2.0 * mu * eyy
            sxy = 2.0 * mu * exy
            out[2, k] = exx
            out[3, k] = eyy
            out[4, k] = exy
            out[5, k] = sxx
            out[6, k] = syy
            out[7, k] = sxy
            out[10, k] = 0.5 * (exx * sxx + eyy * syy + 2.0 * exy * sxy)
    sxx = out[5]
    syy = out[6]
    sxy = out[7]
    for iy in range(nyg):
        for ix in range(nxg):
            k = iy * nxg + ix
            # cell-on-substrate sign: T = -h_s div(sigma) (module docstring, spec A27)
            out[8, k] = -h_s * (_dx(sxx, iy, ix, nyg, nxg, h) + _dy(sxy, iy, ix, nyg, nxg, h))
            out[9, k] = -h_s * (_dx(sxy, iy, ix, nyg, nxg, h) + _dy(syy, iy, ix, nyg, nxg, h))


def _prep(ux, uy, lat):
    ux = np.ascontiguousarray(ux, dtype=np.float64).ravel()
    uy = np.ascontiguousarray(uy, dtype=np.float64).ravel()
    n = int(lat.nx) * int(lat.ny)
    if ux.shape[0] != n or uy.shape[0] != n:
        raise ValueError(f"displacements must have lat.nx*lat.ny = {n} entries, got "
                         f"{ux.shape[0]} and {uy.shape[0]}")
    return ux, uy


def strain_energy(ux, uy, lat: Lattice, E_s: float, nu: float, h_s: float, h_g: float = 1.0,
                  law: str = "paper") -> float:
    """Total substrate strain energy SE = sum_grid h_s U h_g^2 (nN um) by the paper's grid method
    (Methods Eq. for <SE>; Fig 2B/D, Fig 3B, S2 Fig E, S10 Fig E, S11 Fig).

    ``ux, uy``: node displacements (um), length ``lat.nx * lat.ny`` in lattice index order;
    ``E_s`` in kPa (nN/um^2); ``h_s`` and ``h_g`` in um; ``law`` "paper" (the figures' law,
    spec A27) or "network" (see module docstring).
    """
    lam, mu = lame(E_s, nu, law)
    ux, uy = _prep(ux, uy, lat)
    g = grid_map(lat, h_g)
    return float(_strain_energy(ux, uy, g.tri, g.w, g.y.size, g.x.size, g.h, lam, mu, float(h_s)))


_FIELD_NAMES = ("ux", "uy", "exx", "eyy", "exy", "sxx", "syy", "sxy", "Tx", "Ty", "U")


def grid_fields(ux, uy, lat: Lattice, E_s: float, nu: float, h_s: float, h_g: float = 1.0,
                law: str = "paper") -> dict:
    """All grid fields of the paper's traction method (Fig 1C/F, S2 Fig A-D, S15 Fig A).

    Returns a dict of 2-D arrays of shape (ny_g, nx_g) (row index = y): ``x``, ``y`` (grid
    coordinates, um), ``ux``, ``uy`` (um), ``exx``, ``eyy``, ``exy`` (1), ``sxx``, ``syy``, ``sxy``
    (nN/um^2 = kPa), ``Tx``, ``Ty`` (cell-on-substrate traction T = -h_s div sigma, nN/um^2 =
    kPa), ``U`` (strain-energy density, nN/um^2); plus ``h_g`` (um). Summing ``h_s * U * h_g**2``
    gives :func:`strain_energy`.
    """
    lam, mu = lame(E_s, nu, law)
    ux, uy = _prep(ux, uy, lat)
    g = grid_map(lat, h_g)
    nyg, nxg = g.y.size, g.x.size
    out = np.empty((len(_FIELD_NAMES), nyg * nxg))
    _fields(ux, uy, g.tri, g.w, nyg, nxg, g.h, lam, mu, float(h_s), out)
    res = {name: out[i].reshape(nyg, nxg) for i, name in enumerate(_FIELD_NAMES)}
    X, Y = np.meshgrid(g.x, g.y)
    res["x"] = X
    res["y"] = Y
    res["h_g"] = g.h
    return res


# ----------------------------------------------------------------------------- direct method

def node_area(lat: Lattice) -> float:
    """Area per lattice node, sqrt(3)/2 a^2 = 1/rho (um^2)."""
    return math.sqrt(3.0) / 2.0 * lat.a * lat.a


@functools.lru_cache(maxsize=8)
def _springs(lat: Lattice):
    sa, sb = lattice_springs(lat)
    x0, y0 = lat.reference_positions()
    fixed = boundary_nodes(lat)
    return sa, sb, x0, y0, fixed


def direct_tractions(ux, uy, lat: Lattice, E_s: float, h_s: float):
    """Tractions read directly off the spring mesh (S15 Fig C): at every node,
    T = -(net spring force on the node) / (node area 1/rho), in nN/um^2 (= kPa).

    In mechanical equilibrium the springs balance the force the cells apply through their
    bonds, so -F_spring is the cell-on-substrate force (same sign as the grid method). With
    node friction (mu_s > 0) it also contains the node drag (spec A27). The springs are the
    simulator's nonlinear ones, k_s = sqrt(3) E_s h_s / 2 with rest length a. Nodes of the fixed
    outer ring (A07) carry the clamp's reaction, not a cell force: they are NaN.
    Returns (Tx, Ty), arrays over nodes.
    """
    ux, uy = _prep(ux, uy, lat)
    sa, sb, x0, y0, fixed = _springs(Lattice(*lat))
    k_s = math.sqrt(3.0) * E_s * h_s / 2.0
    fx = np.zeros_like(ux)
    fy = np.zeros_like(uy)
    spring_forces(x0 + ux, y0 + uy, sa, sb, k_s, lat.a, fx, fy)
    inv = 1.0 / node_area(lat)
    tx = -fx * inv
    ty = -fy * inv
    tx[fixed] = np.nan
    ty[fixed] = np.nan
    return tx, ty


def bond_tractions(node, fx, fy, lat: Lattice):
    """The force that focal adhesions apply to the substrate (``vertex_bond_fx/fy``, nN,
    cell-on-substrate) spread onto their nodes and divided by the node area (S15 Fig C
    cross-check): (Tx, Ty) over nodes in nN/um^2. ``node`` is each bond's node index (-1 for
    unbound vertices, which are skipped)."""
    node = np.asarray(node).ravel()
    fx = np.asarray(fx, dtype=np.float64).ravel()
    fy = np.asarray(fy, dtype=np.float64).ravel()
    ok = (node >= 0) & np.isfinite(fx) & np.isfinite(fy)
    n = int(lat.nx) * int(lat.ny)
    inv = 1.0 / node_area(lat)
    tx = np.bincount(node[ok].astype(np.int64), weights=fx[ok], minlength=n) * inv
    ty = np.bincount(node[ok].astype(np.int64), weights=fy[ok], minlength=n) * inv
    return tx, ty


def sample_grid(field, gx, gy, px, py):
    """Bilinear interpolation of a grid field (ny_g, nx_g) at points (px, py); NaN outside the
    grid. Used to carry grid tractions onto the lattice nodes (S15 Fig B)."""
    field = np.asarray(field, dtype=np.float64)
    gx = np.asarray(gx, dtype=np.float64)
    gy = np.asarray(gy, dtype=np.float64)
    if gx.ndim == 2:
        gx, gy = gx[0], gy[:, 0]
    px = np.asarray(px, dtype=np.float64)
    py = np.asarray(py, dtype=np.float64)
    h = gx[1] - gx[0]
    fx = (px - gx[0]) / h
    fy = (py - gy[0]) / (gy[1] - gy[0])
    inside = (fx >= -1e-9) & (fx <= gx.size - 1 + 1e-9) & (fy >= -1e-9) & (fy <= gy.size - 1 + 1e-9)
    ix = np.clip(np.floor(fx).astype(np.int64), 0, gx.size - 2)
    iy = np.clip(np.floor(fy).astype(np.int64), 0, gy.size - 2)
    tx = np.clip(fx - ix, 0.0, 1.0)
    ty = np.clip(fy - iy, 0.0, 1.0)
    v = ((1 - tx) * (1 - ty) * field[iy, ix] + tx * (1 - ty) * field[iy, ix + 1]
         + (1 - tx) * ty * field[iy + 1, ix] + tx * ty * field[iy + 1, ix + 1])
    return np.where(inside, v, np.nan)


def compare_tractions(tx_b, ty_b, tx_c, ty_c, mask=None, threshold: float = 0.1) -> dict:
    """Agreement of grid tractions carried to the nodes (B) with direct spring-mesh tractions
    (C), the S15 Fig / claim C09 statistic.

    Nodes used: ``mask`` (e.g. under the tissue) and |T_C| > ``threshold`` * max |T_C| over the
    mask. Returns ``rel_rms`` = ||T_B - T_C|| / ||T_C|| and Pearson ``r_x``, ``r_y`` per
    Cartesian component, and ``n`` (nodes used). Units cancel (1).
    """
    tx_b, ty_b, tx_c, ty_c = (np.asarray(a, dtype=np.float64).ravel() for a in (tx_b, ty_b, tx_c, ty_c))
    ok = np.isfinite(tx_b) & np.isfinite(ty_b) & np.isfinite(tx_c) & np.isfinite(ty_c)
    if mask is not None:
        ok &= np.asarray(mask, dtype=bool).ravel()
    mag = np.hypot(tx_c, ty_c)
    if not ok.any() or not np.nanmax(np.where(ok, mag, np.nan)) > 0:
        return dict(rel_rms=np.nan, r_x=np.nan, r_y=np.nan, n=0)
    ok &= mag > threshold * np.max(mag[ok])
    db = np.hypot(tx_b[ok] - tx_c[ok], ty_b[ok] - ty_c[ok])
    rel = float(np.sqrt(np.sum(db ** 2) / np.sum(mag[ok] ** 2)))

    def _r(a, b):
        if a.size < 3 or np.std(a) == 0 or np.std(b) == 0:
            return np.nan
        return float(np.corrcoef(a, b)[0, 1])

    return dict(rel_rms=rel, r_x=_r(tx_b[ok], tx_c[ok]), r_y=_r(ty_b[ok], ty_c[ok]), n=int(ok.sum()))
