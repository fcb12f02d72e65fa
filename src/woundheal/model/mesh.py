"""Tissue topology in flat integer arrays: vertex-cell adjacency, boundary loops (wound and outer),
wound segments, and the invariant checks run after every topology change.

Representation: ``cells[i, :cell_n[i]]`` is cell i's CCW vertex loop (indices into the vertex
arrays); ``vc[v, :vcn[v]]`` lists the cells that contain vertex v. An edge u -> v of cell i is a
*boundary edge* when no other cell holds v -> u. Following boundary edges gives closed loops: the
tissue's outer boundary runs CCW (positive signed area) and every hole runs CW (negative signed
area) because each edge is traversed in its own cell's CCW order. Holes are the wound (A13).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["build_adjacency", "find_pos", "vertex_degree", "boundary_structure", "MeshError",
           "check_mesh", "check_topology", "WoundInfo"]

MAXVC = 6  # cells per vertex we can store (3 in a healthy mesh; 4 transiently is an error)


class MeshError(RuntimeError):
    """A broken mesh invariant (non-simple or inverted cell, inconsistent edges)."""


@njit(cache=True)
def build_adjacency(cells, cell_n, n_vert):
    """Vertex -> cells table ``vc (n_vert, MAXVC)`` and counts ``vcn``; vcn > MAXVC flags corruption."""
    vc, _, vcn = _slot_table(cells, cell_n, n_vert)
    return vc, vcn


@njit(cache=True)
def find_pos(cells, cell_n, i, v):
    """Slot of vertex v in cell i's loop, or -1."""
    for k in range(cell_n[i]):
        if cells[i, k] == v:
            return k
    return -1


@njit(cache=True)
def vertex_degree(cells, cell_n, vc, vcn, v):
    """Number of distinct neighbour vertices of v (its graph valence)."""
    nb = np.empty(2 * MAXVC, np.int64)
    m = 0
    for t in range(min(vcn[v], MAXVC)):
        i = vc[v, t]
        n = cell_n[i]
        k = find_pos(cells, cell_n, i, v)
        for w in (cells[i, (k - 1 + n) % n], cells[i, (k + 1) % n]):
            dup = False
            for q in range(m):
                if nb[q] == w:
                    dup = True
                    break
            if not dup:
                nb[m] = w
                m += 1
    return m


@njit(cache=True)
def _slot_table(cells, cell_n, n_vert):
    """(n_vert, MAXVC) tables of the cells containing each vertex and the vertex's slot in each."""
    vc = np.full((n_vert, MAXVC), -1, np.int64)
    vp = np.full((n_vert, MAXVC), -1, np.int64)
    vcn = np.zeros(n_vert, np.int64)
    for i in range(cell_n.shape[0]):
        for k in range(cell_n[i]):
            v = cells[i, k]
            c = vcn[v]
            if c < MAXVC:
                vc[v, c] = i
                vp[v, c] = k
            vcn[v] = c + 1
    return vc, vp, vcn


@njit(cache=True)
def boundary_structure(cells, cell_n, vc, vcn, x, y, n_vert, min_loop_area):
    """Boundary edges and loops, classified into wound (holes) and outer boundary.

    Returns
    -------
    edge_flag : (nc, cmax) int8   0 internal, 1 wound edge, 2 outer-boundary edge
                                  (edge from slot k to k+1 of the cell)
    v_flag    : (n_vert,) int8    0 interior, 1 wound vertex, 2 outer-boundary vertex
    loop_v    : (n_b,) int64      boundary vertices in loop order (loops concatenated)
    loop_id   : (n_b,) int64      loop number of each entry
    loop_kind : (n_loops,) int8   1 wound, 2 outer, 3 wound loop below ``min_loop_area`` (closed)
    loop_area : (n_loops,) float  signed area (um^2)
    n_bad     : int               vertices with more than one outgoing boundary edge (pinches)
    """
    nc = cell_n.shape[0]
    cmax = cells.shape[1]
    tvc, tvp, tvcn = _slot_table(cells, cell_n, n_vert)
    edge_flag = np.zeros((nc, cmax), np.int8)
    nxt = np.full(n_vert, -1, np.int64)
    own = np.full(n_vert, -1, np.int64)
    own_k = np.full(n_vert, -1, np.int64)
    n_bad = 0
    nb_total = 0
    for i in range(nc):
        n = cell_n[i]
        for k in range(n):
            u = cells[i, k]
            v = cells[i, k + 1 if k + 1 < n else 0]
            internal = False
            for t in range(min(tvcn[u], MAXVC)):
                c = tvc[u, t]
                if c != i:
                    kp = tvp[u, t]  # u's slot in c; v precedes it there if the edge is shared
                    if cells[c, kp - 1 if kp > 0 else cell_n[c] - 1] == v:
                        internal = True
            if not internal:
                edge_flag[i, k] = 3  # boundary, kind decided below
                if nxt[u] >= 0:
                    n_bad += 1
                nxt[u] = v
                own[u] = i
                own_k[u] = k
                nb_total += 1
    loop_v = np.empty(nb_total, np.int64)
    loop_id = np.empty(nb_total, np.int64)
    loop_kind = np.zeros(nb_total + 1, np.int8)
    loop_area = np.zeros(nb_total + 1)
    v_flag = np.zeros(n_vert, np.int8)
    seen = np.zeros(n_vert, np.bool_)
    pos = 0
    nl = 0
    for s in range(n_vert):
        if nxt[s] < 0 or seen[s]:
            continue
        start = pos
        u = s
        a2 = 0.0
        guard = 0
        while not seen[u] and nxt[u] >= 0 and guard <= nb_total:
            seen[u] = True
            loop_v[pos] = u
            loop_id[pos] = nl
            pos += 1
            w = nxt[u]
            a2 += x[u] * y[w] - x[w] * y[u]
            u = w
            guard += 1
        area = 0.5 * a2
        loop_area[nl] = area
        if area < 0.0:
            kind = 1 if -area >= min_loop_area else 3
        else:
            kind = 2
        loop_kind[nl] = kind
        for q in range(start, pos):
            u = loop_v[q]
            v_flag[u] = 1 if kind != 2 else 2
            edge_flag[own[u], own_k[u]] = 1 if kind != 2 else 2
        nl += 1
    return edge_flag, v_flag, loop_v[:pos], loop_id[:pos], loop_kind[:nl], loop_area[:nl], n_bad


class WoundInfo:
    """The wound's structure in one step (plain attributes; built by :func:`wound_info`)."""

    __slots__ = ("edge_flag", "v_flag", "loop_v", "loop_id", "loop_kind", "loop_area",
                 "cell_wound_len", "on_wound", "area", "perimeter", "n_bad")


def check_mesh(cells, cell_n, x, y, alive, where: str = "") -> None:
    """Raise :class:`MeshError` unless every cell is a simple CCW polygon with positive area,
    every edge is shared by at most two cells with opposite orientations, and every vertex used
    by a cell is alive."""
    from .geometry import cell_is_simple

    msg = check_topology(cells, cell_n, alive)
    if msg >= 0:
        kinds = {0: "a cell with fewer than 3 vertices", 1: "a dead vertex in a cell loop",
                 2: "an edge used twice in the same direction", 3: "an edge shared by 3+ cells",
                 4: "a vertex repeated within one cell loop"}
        code, cell = divmod(msg, 1 << 32)
        raise MeshError(f"mesh invariant broken{(' ' + where) if where else ''}: "
                        f"{kinds.get(code, code)} (cell {cell})")
    for i in range(cell_n.shape[0]):
        if cell_n[i] > 0 and not cell_is_simple(cells, cell_n, x, y, i):
            raise MeshError(f"mesh invariant broken{(' ' + where) if where else ''}: cell {i} is "
                            "not a simple polygon with positive area")


@njit(cache=True)
def check_topology(cells, cell_n, alive):
    """The topology part of :func:`check_mesh`: -1 when every loop is sound, else
    (code << 32) | cell, with the codes of :func:`check_mesh`."""
    nc = cell_n.shape[0]
    nv = alive.shape[0]
    # directed edge -> count, via a hash on (u, v)
    keys = {}
    for i in range(nc):
        n = cell_n[i]
        if n == 0:
            continue  # an extruded cell (empty loop)
        if n < 3:
            return 0 * (1 << 32) + i
        for k in range(n):
            u = cells[i, k]
            if u < 0 or u >= nv or not alive[u]:
                return 1 * (1 << 32) + i
            for q in range(k + 1, n):
                if cells[i, q] == u:
                    return 4 * (1 << 32) + i
            v = cells[i, (k + 1) % n]
            key = u * nv + v
            if key in keys:
                return 2 * (1 << 32) + i
            keys[key] = i
    return -1
