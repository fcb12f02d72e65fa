"""Active motility: bulk self-propulsion (Eq. 3), wound-edge crawling (Eq. 2), the switch to a
purse-string at rate k_p, and the curvature-sensing variant.

Cell modes: ``BULK = 0`` (no wound edge), ``CRAWL = 1`` and ``PS = 2`` (wound-edge cells).
Forces in nN; mu v0 is the self-propulsion force (mu in nN hr/um, v0 in um/hr).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .geometry import three_point_curvature

BULK, CRAWL, PS = 0, 1, 2

__all__ = ["BULK", "CRAWL", "PS", "wound_segments", "update_modes_stochastic",
           "update_modes_curvature", "segment_curvatures", "active_forces", "purse_string_edges",
           "single_cell_protrusion"]


@njit(cache=True)
def wound_segments(cells, cell_n, edge_flag, x, y):
    """Each cell's wound segments: maximal runs of consecutive wound edges in its loop.

    Returns ``seg_cell, seg_start, seg_len`` (slot of the first vertex and number of edges) and
    per-cell wound length (um). A cell whose whole loop is wound gets one segment starting at 0.
    """
    nc = cell_n.shape[0]
    cap = 0
    for i in range(nc):
        cap += cell_n[i]
    seg_cell = np.empty(cap, np.int64)
    seg_start = np.empty(cap, np.int64)
    seg_len = np.empty(cap, np.int64)
    wlen = np.zeros(nc)
    ns = 0
    for i in range(nc):
        n = cell_n[i]
        nw = 0
        for k in range(n):
            if edge_flag[i, k] == 1:
                nw += 1
                u = cells[i, k]
                v = cells[i, (k + 1) % n]
                wlen[i] += math.hypot(x[v] - x[u], y[v] - y[u])
        if nw == 0:
            continue
        if nw == n:
            seg_cell[ns] = i
            seg_start[ns] = 0
            seg_len[ns] = n
            ns += 1
            continue
        for k in range(n):
            if edge_flag[i, k] == 1 and edge_flag[i, (k - 1 + n) % n] != 1:
                m = 0
                while edge_flag[i, (k + m) % n] == 1:
                    m += 1
                seg_cell[ns] = i
                seg_start[ns] = k
                seg_len[ns] = m
                ns += 1
    return seg_cell[:ns], seg_start[:ns], seg_len[:ns], wlen


@njit(cache=True)
def segment_curvatures(cells, cell_n, seg_cell, seg_start, seg_len, x, y):
    """Signed curvature (1/um) of each wound segment: the circle through its two end points and
    the point at half its arc length (A17). Zero for single-edge segments. Positive where the
    wound is convex (a circle of radius R gives +1/R)."""
    ns = seg_cell.shape[0]
    kap = np.zeros(ns)
    for s in range(ns):
        i = seg_cell[s]
        n = cell_n[i]
        m = seg_len[s]
        if m < 2 or m == n:
            continue
        k0 = seg_start[s]
        total = 0.0
        for q in range(m):
            u = cells[i, (k0 + q) % n]
            v = cells[i, (k0 + q + 1) % n]
            total += math.hypot(x[v] - x[u], y[v] - y[u])
        half = 0.5 * total
        acc = 0.0
        mx = x[cells[i, k0]]
        my = y[cells[i, k0]]
        for q in range(m):
            u = cells[i, (k0 + q) % n]
            v = cells[i, (k0 + q + 1) % n]
            l = math.hypot(x[v] - x[u], y[v] - y[u])
            if acc + l >= half:
                f = (half - acc) / l if l > 0 else 0.0
                mx = x[u] + f * (x[v] - x[u])
                my = y[u] + f * (y[v] - y[u])
                break
            acc += l
        a = cells[i, k0]
        b = cells[i, (k0 + m) % n]
        kap[s] = three_point_curvature(x[a], y[a], mx, my, x[b], y[b])
    return kap


@njit(cache=True)
def update_modes_stochastic(mode, on_wound, p_switch, uniforms):
    """Wound membership and the irreversible crawl -> PS switch (Section 3.8, A16).

    Cells that joined the edge start crawling; cells that left it return to bulk; each crawling
    wound cell switches with probability ``p_switch`` using its pre-drawn uniform.
    Returns the number of switches.
    """
    ns = 0
    for i in range(mode.shape[0]):
        if not on_wound[i]:
            mode[i] = BULK
            continue
        if mode[i] == BULK:
            mode[i] = CRAWL
        if mode[i] == CRAWL and uniforms[i] < p_switch:
            mode[i] = PS
            ns += 1
    return ns


@njit(cache=True)
def update_modes_curvature(mode, on_wound, seg_cell, seg_kappa, seg_len, kappa_star):
    """Curvature sensing (Section 3.9): PS where the cell's wound curvature exceeds kappa*,
    crawling otherwise; re-evaluated every step (reversible, A17). A cell with several segments
    uses the length-weighted mean curvature."""
    nc = mode.shape[0]
    ksum = np.zeros(nc)
    wsum = np.zeros(nc)
    for s in range(seg_cell.shape[0]):
        ksum[seg_cell[s]] += seg_kappa[s] * seg_len[s]
        wsum[seg_cell[s]] += seg_len[s]
    for i in range(nc):
        if not on_wound[i]:
            mode[i] = BULK
        elif wsum[i] > 0 and ksum[i] / wsum[i] > kappa_star:
            mode[i] = PS
        else:
            mode[i] = CRAWL


@njit(cache=True)
def purse_string_edges(cells, cell_n, edge_flag, mode):
    """The wound edges (u, v) of PS cells, which carry the cable tension gamma_ps."""
    nc = cell_n.shape[0]
    cap = 0
    for i in range(nc):
        if mode[i] == PS:
            cap += cell_n[i]
    pu = np.empty(cap, np.int64)
    pv = np.empty(cap, np.int64)
    m = 0
    for i in range(nc):
        if mode[i] != PS:
            continue
        n = cell_n[i]
        for k in range(n):
            if edge_flag[i, k] == 1:
                pu[m] = cells[i, k]
                pv[m] = cells[i, (k + 1) % n]
                m += 1
    return pu, pv, m


@njit(cache=True)
def active_forces(cells, cell_n, vc, vcn, v_flag, mode, theta, bound, seg_cell, seg_start,
                  seg_len, cx, cy, x, y, mu_v0, f_p, wound_self_propulsion, fx, fy, n_vert):
    """Add the active forces (nN) to ``fx, fy``.

    * Vertices not on the wound (bulk and outer boundary): (1/n_a) sum over the bulk cells i that
      share the vertex of mu v0 p_i; wound cells contribute zero but count in n_a (Eq. 3, A12).
    * Wound vertices: f_p (1 - sigma) (1/n_w) sum over crawling wound cells i sharing the vertex
      of the bisector polarity v_i of that cell's segment (Eq. 2, A10, A11); PS cells count in n_w.
    """
    px = np.cos(theta)
    py = np.sin(theta)
    for v in range(n_vert):
        if vcn[v] == 0 or v_flag[v] == 1:
            continue
        sx = 0.0
        sy = 0.0
        for t in range(vcn[v]):
            i = vc[v, t]
            if mode[i] == BULK:
                sx += px[i]
                sy += py[i]
        fx[v] += mu_v0 * sx / vcn[v]
        fy[v] += mu_v0 * sy / vcn[v]
    # crawling: accumulate per-vertex bisector sums over the segments that contain the vertex
    acc_x = np.zeros(n_vert)
    acc_y = np.zeros(n_vert)
    n_w = np.zeros(n_vert, np.int64)
    for s in range(seg_cell.shape[0]):
        i = seg_cell[s]
        n = cell_n[i]
        m = seg_len[s]
        k0 = seg_start[s]
        a = cells[i, k0]
        b = cells[i, (k0 + m) % n]
        ax = x[a] - cx[i]
        ay = y[a] - cy[i]
        bx = x[b] - cx[i]
        by = y[b] - cy[i]
        la = math.hypot(ax, ay)
        lb = math.hypot(bx, by)
        dx = 0.0
        dy = 0.0
        if la > 0 and lb > 0 and m < n:
            dx = ax / la + bx / lb
            dy = ay / la + by / lb
            ld = math.hypot(dx, dy)
            if ld > 1e-12:
                dx /= ld
                dy /= ld
            else:
                dx = 0.0
                dy = 0.0
        last = m if m == n else m + 1  # vertices on the segment, end points included
        for q in range(last):
            w = cells[i, (k0 + q) % n]
            n_w[w] += 1
            if mode[i] == CRAWL:
                acc_x[w] += dx
                acc_y[w] += dy
        if wound_self_propulsion and mode[i] != BULK:
            # A12 variant: wound cells also self-propel along their bisector (rear vertices)
            for q in range(n):
                w = cells[i, q]
                if v_flag[w] != 1:
                    fx[w] += mu_v0 * dx / vcn[w] / max(1, _nseg(seg_cell, i))
                    fy[w] += mu_v0 * dy / vcn[w] / max(1, _nseg(seg_cell, i))
    for v in range(n_vert):
        if n_w[v] > 0 and bound[v] == 0:
            fx[v] += f_p * acc_x[v] / n_w[v]
            fy[v] += f_p * acc_y[v] / n_w[v]


@njit(cache=True)
def _nseg(seg_cell, i):
    c = 0
    for s in range(seg_cell.shape[0]):
        if seg_cell[s] == i:
            c += 1
    return c


@njit(cache=True)
def single_cell_protrusion(cells, cell_n, bound, cx, cy, x, y, p_x, p_y, f_p, fx, fy, all_vertices=False):
    """Calibration set-up (C03, A39): f_p (1 - sigma) p at the vertices of cell 0 with
    p . (x - c) > 0 (``all_vertices`` False, the spec's front half), or at every vertex: an
    isolated cell borders free space all round, so Eq. 2 puts f_p on each of its vertices, with
    the fixed polarity p in place of the bisector. Force in nN."""
    n = cell_n[0]
    for k in range(n):
        v = cells[0, k]
        if bound[v] == 0 and (all_vertices or p_x * (x[v] - cx[0]) + p_y * (y[v] - cy[0]) > 0):
            fx[v] += f_p * p_x
            fy[v] += f_p * p_y
