"""Cell energy (Eq. 1), purse-string line tension, and their analytic forces, side by side.

    E_i  = K (A_i - A0)^2 + Gamma P_i^2 + gamma P_i,      gamma = -2 Gamma P0   (Eq. 1, A37)
    E_ps = gamma_ps * sum of the wound-edge lengths of purse-string cells     (A14)

Forces are F = -dE/dx (nN) with, for a CCW cell and its vertex k between k-1 and k+1,
    dA/dx_k = (y_{k+1} - y_{k-1}, x_{k-1} - x_{k+1}) / 2,
    dP/dx_k = e(k-1 -> k) - e(k -> k+1).
Energies in nN um. The tissue energy reported in trajectories is the non-negative form
sum_i K (A_i - A0)^2 + Gamma (P_i - P0)^2 (A40), which differs from Eq. 1 by -Gamma P0^2 per cell.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .geometry import cell_geometry

__all__ = ["cell_energy", "cell_forces", "cell_forces_centroids", "purse_string_energy",
           "purse_string_forces", "tissue_energy"]


@njit(cache=True)
def cell_energy(cells, cell_n, x, y, K, A0, Gamma, gamma):
    """Total Eq. 1 energy sum_i K (A_i - A0)^2 + Gamma P_i^2 + gamma P_i (nN um); extruded cells
    (empty loops) contribute nothing."""
    A, P, _, _ = cell_geometry(cells, cell_n, x, y)
    return np.sum(np.where(cell_n > 0, K * (A - A0) ** 2 + Gamma * P * P + gamma * P, 0.0))


@njit(cache=True)
def tissue_energy(cells, cell_n, x, y, K, A0, Gamma, P0):
    """sum_i K (A_i - A0)^2 + Gamma (P_i - P0)^2 (nN um; A40) over the cells still in the tissue."""
    A, P, _, _ = cell_geometry(cells, cell_n, x, y)
    return np.sum(np.where(cell_n > 0, K * (A - A0) ** 2 + Gamma * (P - P0) ** 2, 0.0))


@njit(cache=True)
def cell_forces(cells, cell_n, x, y, K, A0, Gamma, gamma, fx, fy):
    """Add -dE/dx of Eq. 1 (nN) to ``fx, fy``; returns the cell areas (um^2)."""
    none = np.empty(0)
    return _cell_forces(cells, cell_n, x, y, K, A0, Gamma, gamma, fx, fy, False, none, none)


@njit(cache=True)
def cell_forces_centroids(cells, cell_n, x, y, K, A0, Gamma, gamma, fx, fy):
    """:func:`cell_forces` and, from the same loop sums, the area centroids (um) that
    :func:`woundheal.model.geometry.cell_geometry` computes, bit for bit: (areas, cx, cy)."""
    nc = cell_n.shape[0]
    cx = np.zeros(nc)
    cy = np.zeros(nc)
    areas = _cell_forces(cells, cell_n, x, y, K, A0, Gamma, gamma, fx, fy, True, cx, cy)
    return areas, cx, cy


@njit(cache=True)
def _cell_forces(cells, cell_n, x, y, K, A0, Gamma, gamma, fx, fy, centroids, cx, cy):
    nc = cell_n.shape[0]
    areas = np.zeros(nc)
    # each edge's vector and length, computed once and used by both of its vertices (the same
    # expressions as recomputing them per vertex, so bit for bit the same forces)
    cmax = cells.shape[1]
    ex = np.empty(cmax)
    ey = np.empty(cmax)
    le = np.empty(cmax)
    for i in range(nc):
        n = cell_n[i]
        if n == 0:
            continue
        a2 = 0.0
        per = 0.0
        sx = 0.0
        sy = 0.0
        for k in range(n):
            u = cells[i, k]
            v = cells[i, k + 1 if k + 1 < n else 0]
            cr = x[u] * y[v] - x[v] * y[u]
            a2 += cr
            if centroids:  # cell_geometry's sums
                sx += (x[u] + x[v]) * cr
                sy += (y[u] + y[v]) * cr
            dx = x[v] - x[u]
            dy = y[v] - y[u]
            l = math.sqrt(dx * dx + dy * dy)
            per += l
            ex[k] = dx
            ey[k] = dy
            le[k] = l
        A = 0.5 * a2
        areas[i] = A
        if centroids and a2 != 0.0:
            cx[i] = sx / (3.0 * a2)
            cy[i] = sy / (3.0 * a2)
        ca = 2.0 * K * (A - A0)
        cp = 2.0 * Gamma * per + gamma
        for k in range(n):
            u = cells[i, k]
            km = k - 1 if k > 0 else n - 1
            vp = cells[i, km]
            vn = cells[i, k + 1 if k + 1 < n else 0]
            dAx = 0.5 * (y[vn] - y[vp])
            dAy = 0.5 * (x[vp] - x[vn])
            # the edges vp -> u and u -> vn
            ex1 = ex[km]
            ey1 = ey[km]
            l1 = le[km]
            ex2 = ex[k]
            ey2 = ey[k]
            l2 = le[k]
            # a zero-length edge (two coincident vertices) has no direction; it contributes no
            # perimeter gradient rather than a division by zero
            dPx = (ex1 / l1 if l1 > 0.0 else 0.0) - (ex2 / l2 if l2 > 0.0 else 0.0)
            dPy = (ey1 / l1 if l1 > 0.0 else 0.0) - (ey2 / l2 if l2 > 0.0 else 0.0)
            fx[u] -= ca * dAx + cp * dPx
            fy[u] -= ca * dAy + cp * dPy
    return areas


@njit(cache=True)
def purse_string_energy(ps_u, ps_v, n_ps, x, y, gamma_ps):
    """gamma_ps times the total length of the purse-string edges (nN um)."""
    e = 0.0
    for s in range(n_ps):
        dx = x[ps_v[s]] - x[ps_u[s]]
        dy = y[ps_v[s]] - y[ps_u[s]]
        e += math.sqrt(dx * dx + dy * dy)
    return gamma_ps * e


@njit(cache=True)
def purse_string_forces(ps_u, ps_v, n_ps, x, y, gamma_ps, fx, fy, anchored_ends=False):
    """Add the cable force gamma_ps e(u->v) at u and gamma_ps e(v->u) at v for each PS edge (nN):
    minus the gradient of :func:`purse_string_energy`.

    ``anchored_ends``: a vertex on exactly one PS edge (where the cable of a PS run ends at a
    crawling neighbour) takes no cable force: the end is held by the junction it is anchored to,
    so the cable pulls its interior vertices towards the wound centre (gamma_ps times the turning
    angle) but does not reel the junction, and with it the neighbour's wound edge, along the
    wound. Not the gradient of an energy at those vertices; a run of PS cells keeps a continuous
    cable, and a wound covered all round has no ends (unchanged)."""
    deg = np.zeros(max(ps_u[:n_ps].max(), ps_v[:n_ps].max()) + 1 if anchored_ends and n_ps else 0, np.int64)
    if anchored_ends:
        for s in range(n_ps):
            deg[ps_u[s]] += 1
            deg[ps_v[s]] += 1
    for s in range(n_ps):
        u = ps_u[s]
        v = ps_v[s]
        dx = x[v] - x[u]
        dy = y[v] - y[u]
        l = math.sqrt(dx * dx + dy * dy)
        if l == 0.0:
            continue
        c = gamma_ps / l
        if not anchored_ends or deg[u] > 1:
            fx[u] += c * dx
            fy[u] += c * dy
        if not anchored_ends or deg[v] > 1:
            fx[v] -= c * dx
            fy[v] -= c * dy
