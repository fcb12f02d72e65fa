"""Planar polygon helpers used by the renderer and the accuracy checks (units: whatever the
vertices are in, usually um; areas in those units squared).

Kept local to the tracker so that it does not depend on the simulator's mesh code, which is
written in parallel and may change.
"""
from __future__ import annotations

import numpy as np

__all__ = ["signed_area", "clip_to_rect", "clipped_area", "polygon_centroid"]


def signed_area(poly) -> float:
    """Shoelace signed area of a closed polygon given as an (n, 2) array of (x, y); > 0 if CCW."""
    p = np.asarray(poly, dtype=float)
    if len(p) < 3:
        return 0.0
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def polygon_centroid(poly) -> np.ndarray:
    """Area centroid (x, y) of a simple polygon; the vertex mean if the area is ~0."""
    p = np.asarray(poly, dtype=float)
    x, y = p[:, 0], p[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    a = cross.sum() / 2.0
    if abs(a) < 1e-12:
        return p.mean(axis=0)
    return np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (6.0 * a)


def _clip_halfplane(p: np.ndarray, axis: int, bound: float, keep_greater: bool) -> np.ndarray:
    if len(p) == 0:
        return p
    v = p[:, axis]
    inside = v >= bound if keep_greater else v <= bound
    out = []
    n = len(p)
    for i in range(n):
        a, b = p[i], p[(i + 1) % n]
        ia, ib = inside[i], inside[(i + 1) % n]
        if ia:
            out.append(a)
        if ia != ib:
            t = (bound - a[axis]) / (b[axis] - a[axis])
            out.append(a + t * (b - a))
    return np.array(out).reshape(-1, 2)


def clip_to_rect(poly, x_min: float, x_max: float, y_min: float, y_max: float) -> np.ndarray:
    """Sutherland-Hodgman clip of a polygon (any orientation, convex or not) to a rectangle.

    For a non-convex polygon the result may contain zero-width spurs along the rectangle edge;
    they carry no area, and clipping by a half-plane preserves the integral of the winding number,
    so ``signed_area`` of the result is the exact signed area inside the rectangle.
    """
    p = np.asarray(poly, dtype=float).reshape(-1, 2)
    p = _clip_halfplane(p, 0, x_min, True)
    p = _clip_halfplane(p, 0, x_max, False)
    p = _clip_halfplane(p, 1, y_min, True)
    p = _clip_halfplane(p, 1, y_max, False)
    return p


def clipped_area(polys, rect) -> float:
    """|sum of signed areas| of consistently oriented loops, clipped to ``rect`` = (x0, x1, y0, y1).

    Loops must be oriented consistently (e.g. all wound loops clockwise, as the simulator writes
    them, or outer loops CCW and holes CW); then the sum is the area of the region they bound.
    """
    return abs(sum(signed_area(clip_to_rect(p, *rect)) for p in polys))
