"""Topology changes: edge subdivision and merging (A08) and T1 transitions (Section 3.11, A25).

All operations act in place on the flat arrays of :class:`woundheal.model.state.SimState` and keep the
vertex -> cell table ``vc, vcn`` current. Callers reserve capacity first
(:meth:`SimState.ensure_capacity`).

T1 convention: the short edge u -> v belongs to cell i (CCW, so i lies to the left of
e = (v - u)/|v - u|); j holds v -> u (absent for a boundary edge); k is u's third cell and l is
v's. The flip removes v from i and u from j, inserts v before u in k and u before v in l, and
places u, v at m +- (L/2) rot90(e) (same length, perpendicular, centred on the old midpoint).
With j absent this is the wound-boundary *removal* (i leaves the edge); with k or l absent it is
the *insertion* of l (or k) into the boundary (A25).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .geometry import cell_geometry, cell_is_simple, polygon_is_simple, polygon_signed_area
from .mesh import MAXVC, boundary_structure, find_pos

__all__ = ["subdivide_edges", "merge_vertices", "t1_transitions", "T1_INTERNAL", "T1_WOUND_REMOVAL",
           "T1_WOUND_INSERTION", "T1_OUTER", "extrude_edge_cells", "absorb_small_cells"]

T1_INTERNAL, T1_WOUND_REMOVAL, T1_WOUND_INSERTION, T1_OUTER = 0, 1, 2, 3

#: relative margin of the squared-length screens: far wider than the few ulps by which
#: sqrt(dx^2 + dy^2) and hypot can differ, so a screen never decides a case hypot would not
_SCREEN = 1e-9


@njit(cache=True)
def _len_cmp(dx, dy, L):
    """Sign of hypot(dx, dy) - L (um): 1 longer, -1 shorter, 0 equal, 2 unordered (a NaN),
    exactly as comparing hypot with L decides it. The squared length decides where that is
    unambiguous; hypot, a library call, is left for lengths within 1e-9 of L, thresholds
    L <= 0 and non-finite or out-of-range squares."""
    d2 = dx * dx + dy * dy
    L2 = float(L) * L  # a float product even for an integer threshold (no integer overflow)
    # squares far from under- and overflow only (a subnormal square has lost its precision),
    # and a threshold of the sign the squares assume
    if L > 0.0 and 1e-280 < L2 < 1e280 and 1e-280 < d2 < 1e280:
        if d2 > L2 * (1.0 + _SCREEN):
            return 1
        if d2 < L2 * (1.0 - _SCREEN):
            return -1
    l = math.hypot(dx, dy)
    if l > L:
        return 1
    if l < L:
        return -1
    return 0 if l == L else 2


@njit(cache=True)
def _vc_remove(vc, vcn, v, c):
    n = vcn[v]
    for t in range(n):
        if vc[v, t] == c:
            vc[v, t] = vc[v, n - 1]
            vc[v, n - 1] = -1
            vcn[v] = n - 1
            return


@njit(cache=True)
def _vc_add(vc, vcn, v, c):
    if vcn[v] < MAXVC:
        vc[v, vcn[v]] = c
    vcn[v] += 1


@njit(cache=True)
def _insert_at(cells, cell_n, i, k, w):
    """Insert vertex w at slot k of cell i (shifting the rest)."""
    n = cell_n[i]
    for q in range(n, k, -1):
        cells[i, q] = cells[i, q - 1]
    cells[i, k] = w
    cell_n[i] = n + 1


@njit(cache=True)
def _remove_at(cells, cell_n, i, k):
    n = cell_n[i]
    for q in range(k, n - 1):
        cells[i, q] = cells[i, q + 1]
    cells[i, n - 1] = -1
    cell_n[i] = n - 1


@njit(cache=True)
def _other_cell_with_edge(cells, cell_n, vc, vcn, i, u, v):
    """The cell other than i that holds the directed edge v -> u, or -1."""
    for t in range(vcn[u]):
        c = vc[u, t]
        if c == i:
            continue
        n = cell_n[c]
        k = find_pos(cells, cell_n, c, v)
        if k >= 0 and cells[c, (k + 1) % n] == u:
            return c
    return -1


@njit(cache=True)
def _new_vertex(x, y, alive, vid, bound, node, l0, bond_fx, bond_fy, n_vert, next_vid, px, py):
    w = n_vert
    x[w] = px
    y[w] = py
    alive[w] = True
    vid[w] = next_vid
    bound[w] = 0
    node[w] = -1
    l0[w] = 0.0
    bond_fx[w] = 0.0
    bond_fy[w] = 0.0
    return w


@njit(cache=True)
def subdivide_edges(cells, cell_n, vc, vcn, x, y, alive, vid, bound, node, l0, bond_fx, bond_fy,
                    n_vert, next_vid, L_max, L_seg, edge_flag, max_new, new_flag):
    """Split every edge longer than ``L_max`` at its midpoint (new vertex unbound, A23), and
    every wound edge that forms a whole wound segment on its own and is longer than ``L_seg``
    (A08: keep an interior vertex on each wound segment). ``new_flag[q]`` receives the
    boundary flag (0 interior, 1 wound, 2 outer) of the edge that the q-th new vertex split,
    which is that vertex's own flag. Returns (n_vert, next_vid, n_split)."""
    n_vert0 = n_vert
    nc = cell_n.shape[0]
    # collect first (u, v) pairs: the loops shift as we insert
    cu = np.empty(max_new, np.int64)
    cv = np.empty(max_new, np.int64)
    ci = np.empty(max_new, np.int64)
    cf = np.empty(max_new, np.int8)
    m = 0
    for i in range(nc):
        n = cell_n[i]
        for k in range(n):
            if m >= max_new:
                break
            u = cells[i, k]
            k1 = k + 1 if k + 1 < n else 0
            v = cells[i, k1]
            fl = edge_flag[i, k]
            if fl == 0 and u > v:
                continue  # internal edge: take it once, from the cell where u < v
            dx = x[v] - x[u]
            dy = y[v] - y[u]
            split = _len_cmp(dx, dy, L_max) == 1
            if not split and fl == 1 and _len_cmp(dx, dy, L_seg) == 1:
                # a wound edge whose two neighbours along the wound are off this cell's segment
                if edge_flag[i, k - 1 if k > 0 else n - 1] != 1 and edge_flag[i, k1] != 1:
                    split = True
            if split:
                cu[m] = u
                cv[m] = v
                ci[m] = i
                cf[m] = fl
                m += 1
    for s in range(m):
        u = cu[s]
        v = cv[s]
        i = ci[s]
        ki = find_pos(cells, cell_n, i, u)
        if ki < 0 or cells[i, (ki + 1) % cell_n[i]] != v:
            continue
        if cell_n[i] + 1 > cells.shape[1]:
            continue
        j = _other_cell_with_edge(cells, cell_n, vc, vcn, i, u, v)
        if j >= 0 and cell_n[j] + 1 > cells.shape[1]:
            continue
        w = _new_vertex(x, y, alive, vid, bound, node, l0, bond_fx, bond_fy, n_vert, next_vid,
                        0.5 * (x[u] + x[v]), 0.5 * (y[u] + y[v]))
        new_flag[n_vert - n_vert0] = cf[s]
        n_vert += 1
        next_vid += 1
        _insert_at(cells, cell_n, i, ki + 1, w)
        _vc_add(vc, vcn, w, i)
        if j >= 0:
            kj = find_pos(cells, cell_n, j, v)
            _insert_at(cells, cell_n, j, kj + 1, w)
            _vc_add(vc, vcn, w, j)
    return n_vert, next_vid, m


@njit(cache=True)
def _edge_exists(cells, cell_n, vc, vcn, u, v):
    for t in range(vcn[u]):
        c = vc[u, t]
        n = cell_n[c]
        k = find_pos(cells, cell_n, c, u)
        if cells[c, (k + 1) % n] == v or cells[c, (k - 1 + n) % n] == v:
            return True
    return False


@njit(cache=True)
def merge_vertices(cells, cell_n, vc, vcn, x, y, alive, bound, node, n_vert, L_min, L_star,
                   L_seg, v_flag):
    """Delete 2-valent vertices next to an edge shorter than ``L_min``, or that sit inside a
    junction shorter than ``L_star`` (so that a short junction is a single edge for the T1 test).
    The sole interior vertex of a wound segment longer than ``L_seg`` is kept (A08). A deleted
    vertex loses its bond (A23). Returns the number merged."""
    merged = 0
    # only vertices at the end of a short edge can qualify (l1 + l2 < L_star implies
    # min(l1, l2) < L_star / 2), so find those edges first instead of visiting every vertex
    thresh = max(L_min, 0.5 * L_star)
    cand = np.empty(2 * int(cell_n.sum()), np.int64)
    nc_ = 0
    for i in range(cell_n.shape[0]):
        n = cell_n[i]
        for k in range(n):
            u = cells[i, k]
            v = cells[i, k + 1 if k + 1 < n else 0]
            if _len_cmp(x[v] - x[u], y[v] - y[u], thresh) < 0:
                cand[nc_] = u
                cand[nc_ + 1] = v
                nc_ += 2
    for q in range(nc_):
        w = cand[q]
        if not alive[w] or vcn[w] == 0 or vcn[w] > 2:
            continue
        if vcn[w] + (v_flag[w] > 0) != 2:
            continue
        i = vc[w, 0]
        n = cell_n[i]
        k = find_pos(cells, cell_n, i, w)
        u = cells[i, (k - 1 + n) % n]
        v = cells[i, (k + 1) % n]
        l1 = math.hypot(x[w] - x[u], y[w] - y[u])
        l2 = math.hypot(x[v] - x[w], y[v] - y[w])
        du = vcn[u] + (v_flag[u] > 0)
        dv = vcn[v] + (v_flag[v] > 0)
        ends_are_junctions = du >= 3 and dv >= 3
        short_junction = ends_are_junctions and (l1 + l2) < L_star
        if not (min(l1, l2) < L_min or short_junction):
            continue
        if v_flag[w] == 1 and ends_are_junctions and (l1 + l2) > L_seg:
            continue
        ok = True
        for t in range(vcn[w]):
            if cell_n[vc[w, t]] <= 3:
                ok = False
        if not ok or _edge_exists(cells, cell_n, vc, vcn, u, v):
            continue
        for t in range(vcn[w]):
            c = vc[w, t]
            kc = find_pos(cells, cell_n, c, w)
            _remove_at(cells, cell_n, c, kc)
        vcn[w] = 0
        for t in range(MAXVC):
            vc[w, t] = -1
        alive[w] = False
        bound[w] = 0
        node[w] = -1
        merged += 1
    return merged


@njit(cache=True)
def _cells_energy(cells, cell_n, vc, vcn, x, y, ids, n_ids, mode, K, A0, Gamma, gamma, gamma_ps):
    """Eq. 1 energy of the listed cells plus gamma_ps times their boundary length if PS."""
    e = 0.0
    for q in range(n_ids):
        i = ids[q]
        if i < 0:
            continue
        n = cell_n[i]
        a2 = 0.0
        per = 0.0
        bl = 0.0
        for k in range(n):
            u = cells[i, k]
            v = cells[i, (k + 1) % n]
            a2 += x[u] * y[v] - x[v] * y[u]
            l = math.hypot(x[v] - x[u], y[v] - y[u])
            per += l
            if mode[i] == 2 and _other_cell_with_edge(cells, cell_n, vc, vcn, i, u, v) < 0:
                bl += l
        e += K * (0.5 * a2 - A0) ** 2 + Gamma * per * per + gamma * per + gamma_ps * bl
    return e


@njit(cache=True)
def t1_transitions(cells, cell_n, vc, vcn, x, y, alive, bound, node, n_vert, L_star, v_flag,
                   edge_flag, mode, K, A0, Gamma, gamma, gamma_ps, ev_u, ev_v, ev_kind, ev_cells,
                   force_accept=False, L_new_min=0.0, L_force=0.0, no_gap_junction=False):
    """Test every junction (edge between vertices of valence >= 3) shorter than ``L_star``; flip
    it and keep the flip only if the energy of the cells involved (Eq. 1 plus purse-string) falls
    (A25). A cell takes part in at most one flip per call. The two vertices of an accepted flip
    lose their bonds (A23). Events are written to ``ev_*`` (capacity = len(ev_u)).
    ``force_accept`` keeps every geometrically valid flip (for tests). A junction shorter than
    ``L_force`` is flipped whatever the energy: left alone it would shrink through zero length
    and fold its cells. ``no_gap_junction`` skips every junction with exactly one vertex on the
    wound (the rule of the first author's Surface Evolver code, BanerjeeLab/HNP ``should_t1``:
    "No T1 back into gap!"): a wound-edge cell then leaves the edge only when its own wound
    segment shrinks to a short edge, and no cell is pushed into the edge by an intercalation.
    Returns the number of accepted flips."""
    nc = cell_n.shape[0]
    touched = np.zeros(nc, np.bool_)
    n_ev = 0
    cmax = cells.shape[1]
    ids = np.empty(4, np.int64)
    # candidates first (loops change as we flip)
    cap = 0
    for i in range(nc):
        cap += cell_n[i]
    cand_u = np.empty(cap, np.int64)
    cand_v = np.empty(cap, np.int64)
    cand_i = np.empty(cap, np.int64)
    nc_ = 0
    for i in range(nc):
        n = cell_n[i]
        for k in range(n):
            u = cells[i, k]
            v = cells[i, k + 1 if k + 1 < n else 0]
            if edge_flag[i, k] == 0 and u > v:
                continue
            if vcn[u] + (v_flag[u] > 0) != 3 or vcn[v] + (v_flag[v] > 0) != 3:
                continue
            c = _len_cmp(x[v] - x[u], y[v] - y[u], L_star)
            if c == 0 or c == 1:  # hypot >= L_star
                continue
            if no_gap_junction and (v_flag[u] == 1) != (v_flag[v] == 1):
                continue
            cand_u[nc_] = u
            cand_v[nc_] = v
            cand_i[nc_] = i
            nc_ += 1
    bx = np.empty(2)
    by = np.empty(2)
    for s in range(nc_):
        if n_ev >= ev_u.shape[0]:
            break
        u = cand_u[s]
        v = cand_v[s]
        i = cand_i[s]
        ki = find_pos(cells, cell_n, i, u)
        if ki < 0 or cells[i, (ki + 1) % cell_n[i]] != v:
            continue
        # valence from the boundary flags of this step; vertices of cells flipped earlier in
        # this call are excluded through `touched`
        if vcn[u] + (v_flag[u] > 0) != 3 or vcn[v] + (v_flag[v] > 0) != 3:
            continue
        j = _other_cell_with_edge(cells, cell_n, vc, vcn, i, u, v)
        k = -1
        for t in range(vcn[u]):
            c = vc[u, t]
            if c != i and c != j:
                k = c
        l = -1
        for t in range(vcn[v]):
            c = vc[v, t]
            if c != i and c != j:
                l = c
        n_missing = (j < 0) + (k < 0) + (l < 0)
        if n_missing > 1 or (k >= 0 and k == l):
            continue
        if touched[i] or (j >= 0 and touched[j]) or (k >= 0 and touched[k]) or (l >= 0 and touched[l]):
            continue
        if cell_n[i] <= 3 or (j >= 0 and cell_n[j] <= 3):
            continue
        if (k >= 0 and cell_n[k] + 1 > cmax) or (l >= 0 and cell_n[l] + 1 > cmax):
            continue
        ids[0] = i
        ids[1] = j
        ids[2] = k
        ids[3] = l
        e_before = _cells_energy(cells, cell_n, vc, vcn, x, y, ids, 4, mode, K, A0, Gamma, gamma, gamma_ps)
        # back up the rows we touch
        rows = np.full((4, cmax), -1, np.int64)
        rown = np.zeros(4, np.int64)
        for q in range(4):
            c = ids[q]
            if c >= 0:
                rows[q, :] = cells[c, :]
                rown[q] = cell_n[c]
        bx[0] = x[u]
        by[0] = y[u]
        bx[1] = x[v]
        by[1] = y[v]
        # flip
        ex = x[v] - x[u]
        ey = y[v] - y[u]
        L0 = math.hypot(ex, ey)
        if L0 == 0.0:
            continue
        ex /= L0
        ey /= L0
        # the new junction has the old length (Methods) but no less than L_new_min: a flip of a
        # near-zero edge would otherwise leave two almost coincident vertices
        L = max(L0, L_new_min)
        mx = 0.5 * (x[u] + x[v])
        my = 0.5 * (y[u] + y[v])
        _remove_at(cells, cell_n, i, find_pos(cells, cell_n, i, v))
        if j >= 0:
            _remove_at(cells, cell_n, j, find_pos(cells, cell_n, j, u))
        if k >= 0:
            _insert_at(cells, cell_n, k, find_pos(cells, cell_n, k, u), v)
        if l >= 0:
            _insert_at(cells, cell_n, l, find_pos(cells, cell_n, l, v), u)
        x[u] = mx - 0.5 * L * ey
        y[u] = my + 0.5 * L * ex
        x[v] = mx + 0.5 * L * ey
        y[v] = my - 0.5 * L * ex
        if j >= 0:
            _vc_remove(vc, vcn, u, j)
        if l >= 0:
            _vc_add(vc, vcn, u, l)
        _vc_remove(vc, vcn, v, i)
        if k >= 0:
            _vc_add(vc, vcn, v, k)
        ok = True
        for q in range(4):
            c = ids[q]
            if c >= 0 and not cell_is_simple(cells, cell_n, x, y, c):
                ok = False
        e_after = 1e300
        if ok:
            e_after = _cells_energy(cells, cell_n, vc, vcn, x, y, ids, 4, mode, K, A0, Gamma, gamma, gamma_ps)
        if ok and (e_after < e_before or force_accept or L0 < L_force):
            bound[u] = 0
            node[u] = -1
            bound[v] = 0
            node[v] = -1
            for q in range(4):
                if ids[q] >= 0:
                    touched[ids[q]] = True
            if j < 0:
                kind = T1_WOUND_REMOVAL if v_flag[u] == 1 or v_flag[v] == 1 else T1_OUTER
            elif k < 0 or l < 0:
                kind = T1_WOUND_INSERTION if v_flag[u] == 1 or v_flag[v] == 1 else T1_OUTER
            else:
                kind = T1_INTERNAL
            ev_u[n_ev] = u
            ev_v[n_ev] = v
            ev_kind[n_ev] = kind
            for q in range(4):
                ev_cells[n_ev, q] = ids[q]
            n_ev += 1
        else:
            # revert
            for q in range(4):
                c = ids[q]
                if c >= 0:
                    cells[c, :] = rows[q, :]
                    cell_n[c] = rown[q]
            x[u] = bx[0]
            y[u] = by[0]
            x[v] = bx[1]
            y[v] = by[1]
            if l >= 0:
                _vc_remove(vc, vcn, u, l)
            if j >= 0:
                _vc_add(vc, vcn, u, j)
            if k >= 0:
                _vc_remove(vc, vcn, v, k)
            _vc_add(vc, vcn, v, i)
    return n_ev


def boundary(st, min_loop_area=1.0):
    """Boundary structure of the current mesh (see :func:`woundheal.model.mesh.boundary_structure`)."""
    from .mesh import boundary_structure

    return boundary_structure(st.cells, st.cell_n, st.vc, st.vcn, st.x, st.y, st.n_vert,
                              min_loop_area)


@njit(cache=True)
def _total(a):
    """a.sum() of an integer array, without numpy's per-call overhead (refine runs every step)."""
    t = 0
    for k in range(a.shape[0]):
        t += a[k]
    return t


@njit(cache=True)
def _n_true(a, n):
    """Number of True among a[:n] (a[:n].sum() without numpy's per-call overhead)."""
    t = 0
    for k in range(min(n, a.shape[0])):
        t += a[k]
    return t


@njit(cache=True)
def _refine_core(cells, cell_n, vc, vcn, x, y, alive, vid, bound, node, l0, bond_fx, bond_fy,
                 n_vert, next_vid, L_max, L_min, L_star, L_seg, edge_flag, v_flag, n_edges,
                 min_loop_area):
    """:func:`refine`'s subdivision and merge in one call (the capacity made beforehand):
    returns (n_vert, next_vid, n_split, n_merged, live vertices)."""
    n0 = n_vert
    new_flag = np.zeros(n_edges, np.int8)
    n_vert, next_vid, n_split = subdivide_edges(
        cells, cell_n, vc, vcn, x, y, alive, vid, bound, node, l0, bond_fx, bond_fy, n_vert,
        next_vid, L_max, L_seg, edge_flag, n_edges, new_flag)
    if n_split:
        if v_flag.shape[0] == n0:
            # a split changes no loop's membership, only adds vertices to it: extend the vertex
            # flags instead of tracing the boundary again
            v_flag = np.concatenate((v_flag, new_flag[:n_vert - n0]))
        else:
            v_flag = boundary_structure(cells, cell_n, vc, vcn, x, y, n_vert, min_loop_area)[1]
    n_merged = merge_vertices(cells, cell_n, vc, vcn, x, y, alive, bound, node, n_vert, L_min,
                              L_star, L_seg, v_flag)
    return n_vert, next_vid, n_split, n_merged, _n_true(alive, n_vert)


def refine(st, L_max, L_min, L_star, bs=None, return_boundary=False):
    """Edge refinement (step 2 of Section 3.13): subdivide, then merge. Returns (n_split,
    n_merged), and with ``return_boundary`` also the boundary structure of the refined mesh
    (``bs`` itself when nothing changed; rebuilt once otherwise, and after a compaction, which
    renumbers the vertices)."""
    if bs is None:
        bs = boundary(st)
    n_edges = _total(st.cell_n)
    # a split adds a vertex per edge at most; the widest loop may grow by one vertex per edge
    # split in it: make room generously
    st.ensure_capacity(n_edges, max_cell_growth=8)
    st.n_vert, st.next_vid, n_split, n_merged, n_live = _refine_core(
        st.cells, st.cell_n, st.vc, st.vcn, st.x, st.y, st.alive, st.vid, st.bound, st.node, st.l0,
        st.bond_fx, st.bond_fy, st.n_vert, st.next_vid, L_max, L_min, L_star, 2.0 * L_min, bs[0],
        bs[1], n_edges, 1.0)
    compacted = st.n_vert > 1.5 * max(1, n_live) + 64
    if compacted:
        st.compact()
    if not return_boundary:
        return n_split, n_merged
    if n_split or n_merged or compacted:
        bs = boundary(st)
    return n_split, n_merged, bs


def t1_step(st, L_star, mode, K, A0, Gamma, gamma, gamma_ps, bs=None, max_events=64,
            force_accept=False, L_new_min=0.0, L_force=None, no_gap_junction=False):
    """T1 transitions (step 3 of Section 3.13). Returns (u, v, kind, cells) arrays of accepted
    events (vertex slots, converted to persistent ids by the caller)."""
    if bs is None:
        bs = boundary(st)
    st.ensure_capacity(0, max_cell_growth=2)
    ev_u = np.empty(max_events, np.int64)
    ev_v = np.empty(max_events, np.int64)
    ev_k = np.empty(max_events, np.int64)
    ev_c = np.empty((max_events, 4), np.int64)
    n = t1_transitions(st.cells, st.cell_n, st.vc, st.vcn, st.x, st.y, st.alive, st.bound,
                       st.node, st.n_vert, L_star, bs[1], bs[0], mode, K, A0, Gamma, gamma,
                       gamma_ps, ev_u, ev_v, ev_k, ev_c, force_accept, L_new_min,
                       0.1 * L_new_min if L_force is None else L_force, no_gap_junction)
    return ev_u[:n], ev_v[:n], ev_k[:n], ev_c[:n]


@njit(cache=True)
def _any_small(cell_n, areas, A_screen):
    for i in range(cell_n.shape[0]):
        if cell_n[i] > 0 and areas[i] < A_screen:
            return True
    return False


def may_remove(st, A_min, areas=None) -> bool:
    """False when the screen of :func:`_removal_candidates` (areas below 2 ``A_min``, um^2)
    already rules out every cell, so that neither :func:`extrude_edge_cells` nor
    :func:`absorb_small_cells` can remove one this step: the common case, where the step then
    skips both calls (each would repeat the screen and return nothing)."""
    if areas is None or areas.shape[0] != st.cell_n.shape[0]:
        return True
    return bool(_any_small(st.cell_n, areas, 2.0 * A_min))


def _removal_candidates(st, A_min, areas=None):
    """Cells with a loop and a signed area in (0, ``A_min``) um^2, and the areas of all cells
    (None when the screen finds nothing). ``areas``: the areas from the last force evaluation,
    a cheap screen (a cell changes area by a small fraction of ``A_min`` per step). An inverted
    cell (A <= 0: it went through zero within one step) is no candidate: the force evaluation
    reports it as an error rather than a removal hiding it."""
    if areas is not None and areas.shape[0] == st.cell_n.shape[0]:
        if not _any_small(st.cell_n, areas, 2.0 * A_min):
            return None, np.zeros(0, np.int64)
    A, _, _, _ = cell_geometry(st.cells, st.cell_n, st.x, st.y)
    return A, np.flatnonzero((st.cell_n > 0) & (A < A_min) & (A > 0.0))


def extrude_edge_cells(st, bs, A_min, areas=None):
    """Edge extrusion: remove every cell that lies on the free outer boundary, has no wound edge
    and whose signed area is below ``A_min`` (um^2). The paper's model has no T2 rule; without
    one such a cell, squeezed by self-propulsion (its free edge has n_alpha = 1 and takes the
    full mu v0 p_i, its junctions half of it), goes through zero area and stops the run.

    The cell's private vertices (in no other cell) die with their bonds; its junctions with
    the neighbours become outer boundary; neighbours keep their loops unchanged. The row of
    ``cells`` stays (cells keep their identity) with ``cell_n = 0`` and mode bulk. A removal
    that would pinch the boundary (a vertex with two outgoing boundary edges) or change the
    wound loops is not made (the cell then inverts and stops the run as
    before). ``areas``: the cells' areas from the last force evaluation (a cheap screen: a
    cell changes area by a small fraction of ``A_min`` per step); the candidates' areas are
    recomputed. Returns a list of ``(cell, area, n_vertices_deleted, neighbours)``."""
    A, cand = _removal_candidates(st, A_min, areas)
    if cand.size == 0:
        return []
    edge_flag = bs[0]
    out = []
    for i in cand:
        n = int(st.cell_n[i])
        ef = edge_flag[i, :n]
        if not np.any(ef == 2) or np.any(ef == 1):
            continue  # interior or wound-edge cell: not handled
        before = boundary(st)
        vs = st.cells[i, :n].copy()
        saved = (st.cells[i].copy(), int(st.cell_n[i]), int(st.mode[i]), st.vc[vs].copy(),
                 st.vcn[vs].copy(), st.alive[vs].copy(), st.bound[vs].copy(), st.node[vs].copy())
        private = vs[st.vcn[vs] == 1]
        nbrs = sorted({int(c) for v in vs for c in st.vc[v, :st.vcn[v]] if c != i})
        st.cells[i, :] = -1
        st.cell_n[i] = 0
        st.mode[i] = 0
        for v in vs:
            _vc_remove(st.vc, st.vcn, v, i)
        st.alive[private] = False
        st.bound[private] = 0
        st.node[private] = -1
        after = boundary(st)
        # no pinch, no new hole (the wound loops are unchanged); the tissue may lose a piece
        # that hung on the cell (a new outer loop: it stays as a free island)
        ok = (after[6] <= before[6]
              and np.array_equal(np.sort(after[5][after[4] != 2]), np.sort(before[5][before[4] != 2])))
        if not ok:
            st.cells[i], st.cell_n[i], st.mode[i] = saved[0], saved[1], saved[2]
            st.vc[vs], st.vcn[vs], st.alive[vs], st.bound[vs], st.node[vs] = saved[3:]
            continue
        out.append((int(i), float(A[i]), int(private.size), tuple(nbrs)))
    return out


def _shared_runs(st, c):
    """For each neighbour j of cell c: the runs of consecutive edges of c's loop that j also
    holds (reversed), as a dict j -> list of (start position, number of edges)."""
    n = int(st.cell_n[c])
    loop = st.cells[c, :n]
    other = np.array([_other_cell_with_edge(st.cells, st.cell_n, st.vc, st.vcn, c,
                                            int(loop[k]), int(loop[(k + 1) % n]))
                      for k in range(n)], np.int64)
    runs = {}
    if np.all(other == other[0]):
        if other[0] >= 0:
            runs[int(other[0])] = [(0, n)]
        return runs
    k0 = int(np.flatnonzero(other != np.roll(other, 1))[0])  # a position where a run starts
    k = 0
    while k < n:
        j = int(other[(k0 + k) % n])
        m = 1
        while k + m < n and other[(k0 + k + m) % n] == j:
            m += 1
        if j >= 0:
            runs.setdefault(j, []).append(((k0 + k) % n, m))
        k += m
    return runs


def _same_loops(a, b):
    """Same boundary loops (kinds and areas) in two boundary structures."""
    if not np.array_equal(np.sort(a[4]), np.sort(b[4])):
        return False
    for kind in (1, 2):
        if not np.allclose(np.sort(a[5][a[4] == kind]), np.sort(b[5][b[4] == kind]),
                           rtol=1e-9, atol=1e-9):
            return False
    return True


def absorb_small_cells(st, A_min, areas=None, exclude=(), bs=None):
    """Cell absorption, the interior counterpart of :func:`extrude_edge_cells`: a cell whose
    signed area is below ``A_min`` (um^2) and that edge extrusion did not remove (interior,
    on the wound, or its extrusion would pinch the boundary) is merged into the neighbour with
    which it shares the longest junction. The paper's model has no T2 rule; self-propulsion
    v0 >= 15 um/hr squeezes interior cells into thin strips that go through zero area.

    The shared junction must be one run of edges whose inner vertices belong to the two cells
    only; those vertices die with their bonds, and the neighbour's loop takes the rest of the
    cell's loop in place of the junction, so the neighbour gains the (tiny) area and every
    boundary loop, the wound's included, is unchanged. The merged loop must have no repeated
    vertex, a positive area and, where both cells were simple polygons, be simple. The cell's
    row stays with ``cell_n = 0`` and mode bulk, as for extrusion. Where the mesh already has
    a pinch vertex the traced loops depend on which cell holds a boundary edge, so the boundary
    loops are compared before and after and an absorption that changes them is undone.
    ``areas``: the cells' areas from the last force evaluation (a cheap screen, as in
    :func:`extrude_edge_cells`); ``exclude``: cells not to remove this step (they may still
    absorb a neighbour); ``bs``: the current boundary structure, if the caller has it.
    Returns a list of ``(cell, area, n_vertices_deleted, absorber)``."""
    A, cand = _removal_candidates(st, A_min, areas)
    cand = [int(i) for i in cand if int(i) not in exclude]
    out = []
    before = bs
    taken = set()  # cells changed this step: an absorber is not absorbed in the same pass
    for c in sorted(cand, key=lambda i: (A[i], i)):
        if c in taken:
            continue
        n = int(st.cell_n[c])
        loop = st.cells[c, :n].copy()
        runs = _shared_runs(st, c)

        def run_length(j):
            s, m = runs[j][0]
            idx = (s + np.arange(m + 1)) % n
            return float(np.sum(np.hypot(np.diff(st.x[loop[idx]]), np.diff(st.y[loop[idx]]))))

        order = sorted((j for j in runs if len(runs[j]) == 1 and j not in taken),
                       key=lambda j: (-run_length(j), j))
        c_simple = bool(cell_is_simple(st.cells, st.cell_n, st.x, st.y, c))
        for j in order:
            s, m = runs[j][0]
            if m >= n:
                continue  # c lies inside j
            inner = loop[(s + np.arange(1, m)) % n]
            if inner.size and np.any(st.vcn[inner] != 2):
                continue
            b = int(loop[(s + m) % n])
            rest = loop[(s + m + np.arange(n - m + 1)) % n]  # b ... a along c, the far side
            nj = int(st.cell_n[j])
            lj = st.cells[j, :nj]
            kb = int(np.flatnonzero(lj == b)[0])
            # j runs b -> ... -> a over the junction: m edges, m + 1 vertices
            kept = lj[(kb + m + 1 + np.arange(nj - m - 1)) % nj]  # after a, up to before b
            new = np.concatenate([rest, kept])
            if np.unique(new).size != new.size or new.size < 3:
                continue
            px, py = st.x[new], st.y[new]
            if not polygon_signed_area(px, py) > 0.0:
                continue
            if (c_simple and cell_is_simple(st.cells, st.cell_n, st.x, st.y, j)
                    and not polygon_is_simple(px, py)):
                continue
            st.ensure_capacity(0, max_cell_growth=n)
            if before is None:
                before = boundary(st)
            touched = np.concatenate([loop, kept])
            saved = (st.cells[c].copy(), st.cells[j].copy(), int(st.cell_n[j]), int(st.mode[c]),
                     st.vc[touched].copy(), st.vcn[touched].copy(), st.alive[inner].copy(),
                     st.bound[inner].copy(), st.node[inner].copy())
            st.cells[j, :] = -1
            st.cells[j, :new.size] = new
            st.cell_n[j] = new.size
            st.cells[c, :] = -1
            st.cell_n[c] = 0
            st.mode[c] = 0
            for v in loop:
                _vc_remove(st.vc, st.vcn, v, c)
            for v in rest[1:-1]:  # a and b were in j already
                _vc_add(st.vc, st.vcn, v, j)
            st.alive[inner] = False
            st.bound[inner] = 0
            st.node[inner] = -1
            for v in inner:
                _vc_remove(st.vc, st.vcn, v, j)
            after = boundary(st)
            if not _same_loops(before, after):
                st.cells[c], st.cells[j], st.cell_n[c], st.cell_n[j] = saved[0], saved[1], n, saved[2]
                st.mode[c] = saved[3]
                st.vc[touched], st.vcn[touched] = saved[4], saved[5]
                st.alive[inner], st.bound[inner], st.node[inner] = saved[6], saved[7], saved[8]
                continue
            before = after
            taken.update((c, j))
            out.append((c, float(A[c]), int(inner.size), j))
            break
    return out
