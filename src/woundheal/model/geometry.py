"""Cell and polygon geometry: areas, perimeters, centroids, curvature (numba kernels).

Cells are CCW vertex loops stored as rows of a padded integer array ``cells`` (``-1`` padding)
with lengths ``cell_n``; vertex positions are flat arrays ``x, y`` (um).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["cell_geometry", "polygon_area", "polygon_signed_area", "polygon_centroid",
           "three_point_curvature", "polygon_is_simple", "cell_is_simple"]


@njit(cache=True)
def cell_geometry(cells, cell_n, x, y):
    """Areas (um^2, shoelace, positive for CCW), perimeters (um) and area centroids (um)."""
    nc = cell_n.shape[0]
    A = np.zeros(nc)
    P = np.zeros(nc)
    cx = np.zeros(nc)
    cy = np.zeros(nc)
    for i in range(nc):
        n = cell_n[i]
        a2 = 0.0
        per = 0.0
        sx = 0.0
        sy = 0.0
        for k in range(n):
            u = cells[i, k]
            v = cells[i, k + 1 if k + 1 < n else 0]
            cr = x[u] * y[v] - x[v] * y[u]
            a2 += cr
            sx += (x[u] + x[v]) * cr
            sy += (y[u] + y[v]) * cr
            dx = x[v] - x[u]
            dy = y[v] - y[u]
            per += math.sqrt(dx * dx + dy * dy)
        A[i] = 0.5 * a2
        P[i] = per
        if a2 != 0.0:
            cx[i] = sx / (3.0 * a2)
            cy[i] = sy / (3.0 * a2)
    return A, P, cx, cy


@njit(cache=True)
def polygon_signed_area(px, py):
    """Signed shoelace area (um^2), positive for CCW."""
    n = px.shape[0]
    a2 = 0.0
    for k in range(n):
        j = (k + 1) % n
        a2 += px[k] * py[j] - px[j] * py[k]
    return 0.5 * a2


def polygon_area(px, py) -> float:
    return abs(polygon_signed_area(np.asarray(px, float), np.asarray(py, float)))


@njit(cache=True)
def polygon_centroid(px, py):
    """Area centroid (um) of a simple polygon of either orientation."""
    n = px.shape[0]
    a2 = 0.0
    sx = 0.0
    sy = 0.0
    for k in range(n):
        j = (k + 1) % n
        cr = px[k] * py[j] - px[j] * py[k]
        a2 += cr
        sx += (px[k] + px[j]) * cr
        sy += (py[k] + py[j]) * cr
    if a2 == 0.0:
        return px.mean(), py.mean()
    return sx / (3.0 * a2), sy / (3.0 * a2)


@njit(cache=True)
def three_point_curvature(ax, ay, mx, my, bx, by):
    """Signed inverse radius (1/um) of the circle through a, m, b.

    Positive when the turn a -> m -> b is clockwise, which is how a wound edge is traversed in its
    cells' CCW order; so a circular wound has kappa = +1/R (Methods sign convention, A17).
    """
    ux = mx - ax
    uy = my - ay
    vx = bx - mx
    vy = by - my
    cr = ux * vy - uy * vx
    la = math.sqrt(ux * ux + uy * uy)
    lb = math.sqrt(vx * vx + vy * vy)
    wx = bx - ax
    wy = by - ay
    lc = math.sqrt(wx * wx + wy * wy)
    den = la * lb * lc
    if den == 0.0:
        return 0.0
    return -2.0 * cr / den


@njit(cache=True)
def _segments_cross(ax, ay, bx, by, cx, cy, dx, dy):
    d1 = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx)
    d2 = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx)
    d3 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    d4 = (bx - ax) * (dy - ay) - (by - ay) * (dx - ax)
    return (d1 * d2 < 0.0) and (d3 * d4 < 0.0)


@njit(cache=True)
def polygon_is_simple(px, py):
    """True if no two non-adjacent edges of the closed polygon cross (O(n^2); n is small)."""
    n = px.shape[0]
    if n < 3:
        return False
    for e in range(n):
        a = e
        b = (e + 1) % n
        for f in range(e + 2, n):
            c = f
            d = (f + 1) % n
            if d == a:
                continue
            if _segments_cross(px[a], py[a], px[b], py[b], px[c], py[c], px[d], py[d]):
                return False
    return True


@njit(cache=True)
def cell_is_simple(cells, cell_n, x, y, i):
    n = cell_n[i]
    px = np.empty(n)
    py = np.empty(n)
    for k in range(n):
        px[k] = x[cells[i, k]]
        py[k] = y[cells[i, k]]
    return polygon_is_simple(px, py) and polygon_signed_area(px, py) > 0.0
