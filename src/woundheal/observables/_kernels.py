"""Numba kernels shared by the observable families: polygon properties over padded frame
arrays, cell rasterisation onto the traction grid, distances to the wound boundary, arc-length
curvature. Lengths um; indices are frame-local vertex slots unless stated otherwise.

These are an independent implementation of the geometry (not the simulator's), so that the
observables can also serve as a check of the simulator's own bookkeeping.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def cell_props(cv, vx, vy):
    """Area (um^2, positive for CCW), perimeter (um) and area centroid (um) of every cell of
    every frame. ``cv``: (T, C, S) vertex slots, -1 padding; ``vx, vy``: (T, V).
    Empty cells get NaN."""
    T, C, S = cv.shape
    A = np.full((T, C), np.nan)
    P = np.full((T, C), np.nan)
    cx = np.full((T, C), np.nan)
    cy = np.full((T, C), np.nan)
    for t in range(T):
        for i in range(C):
            n = 0
            while n < S and cv[t, i, n] >= 0:
                n += 1
            if n < 3:
                continue
            a2 = 0.0
            per = 0.0
            sx = 0.0
            sy = 0.0
            # shift by the first vertex: centroids of small cells far from the origin stay exact
            x0 = vx[t, cv[t, i, 0]]
            y0 = vy[t, cv[t, i, 0]]
            for k in range(n):
                u = cv[t, i, k]
                v = cv[t, i, (k + 1) % n]
                xu = vx[t, u] - x0
                yu = vy[t, u] - y0
                xv = vx[t, v] - x0
                yv = vy[t, v] - y0
                cr = xu * yv - xv * yu
                a2 += cr
                sx += (xu + xv) * cr
                sy += (yu + yv) * cr
                per += math.sqrt((xv - xu) ** 2 + (yv - yu) ** 2)
            A[t, i] = 0.5 * a2
            P[t, i] = per
            if a2 != 0.0:
                cx[t, i] = x0 + sx / (3.0 * a2)
                cy[t, i] = y0 + sy / (3.0 * a2)
    return A, P, cx, cy


@njit(cache=True)
def rasterise(cv, vx, vy, gx0, gy0, h, nxg, nyg, label):
    """Write into ``label`` (nyg*nxg, int32, pre-filled with -1) the index of the cell whose
    polygon contains each grid point (x = gx0 + ix h, y = gy0 + iy h); even-odd scanline fill.
    ``cv``: (C, S) one frame's cell loops; ``vx, vy``: (V,) positions."""
    C, S = cv.shape
    xs = np.empty(S)
    for i in range(C):
        n = 0
        while n < S and cv[i, n] >= 0:
            n += 1
        if n < 3:
            continue
        ymin = 1e300
        ymax = -1e300
        for k in range(n):
            yv = vy[cv[i, k]]
            ymin = min(ymin, yv)
            ymax = max(ymax, yv)
        iy0 = max(int(math.ceil((ymin - gy0) / h)), 0)
        iy1 = min(int(math.floor((ymax - gy0) / h)), nyg - 1)
        for iy in range(iy0, iy1 + 1):
            yl = gy0 + iy * h
            m = 0
            for k in range(n):
                u = cv[i, k]
                v = cv[i, (k + 1) % n]
                ya = vy[u]
                yb = vy[v]
                # half-open rule: each crossing counted once, horizontal edges never
                if (ya <= yl < yb) or (yb <= yl < ya):
                    xs[m] = vx[u] + (yl - ya) / (yb - ya) * (vx[v] - vx[u])
                    m += 1
            if m < 2:
                continue
            xs[:m].sort()
            for q in range(0, m - 1, 2):
                ix0 = max(int(math.ceil((xs[q] - gx0) / h)), 0)
                ix1 = min(int(math.floor((xs[q + 1] - gx0) / h)), nxg - 1)
                for ix in range(ix0, ix1 + 1):
                    label[iy * nxg + ix] = i


@njit(cache=True)
def points_in_cells(px, py, cv, vx, vy):
    """Cell index containing each point (even-odd rule), -1 if none. Brute force over cell
    bounding boxes; used for substrate nodes (irregular points)."""
    C, S = cv.shape
    out = np.full(px.shape[0], -1, np.int64)
    for i in range(C):
        n = 0
        while n < S and cv[i, n] >= 0:
            n += 1
        if n < 3:
            continue
        xmin = 1e300
        xmax = -1e300
        ymin = 1e300
        ymax = -1e300
        for k in range(n):
            xmin = min(xmin, vx[cv[i, k]])
            xmax = max(xmax, vx[cv[i, k]])
            ymin = min(ymin, vy[cv[i, k]])
            ymax = max(ymax, vy[cv[i, k]])
        for p in range(px.shape[0]):
            x = px[p]
            y = py[p]
            if x < xmin or x > xmax or y < ymin or y > ymax:
                continue
            inside = False
            for k in range(n):
                u = cv[i, k]
                v = cv[i, (k + 1) % n]
                ya = vy[u]
                yb = vy[v]
                if (ya <= y < yb) or (yb <= y < ya):
                    xc = vx[u] + (y - ya) / (yb - ya) * (vx[v] - vx[u])
                    if xc > x:
                        inside = not inside
            if inside:
                out[p] = i
    return out


@njit(cache=True)
def distance_to_loops(px, py, lx, ly, start, signed=True):
    """Signed distance (um) from each point to the union of closed polygons (loop q is
    ``lx[start[q]:start[q+1]]``): positive outside every loop (in the tissue), negative inside
    a loop (in the wound). Loops with fewer than 2 points are ignored.

    Segments are grouped in chunks of 8 with bounding boxes; a chunk is skipped when its box is
    farther than the best distance so far (for the distance) or cannot be crossed by the ray
    (for the even-odd inside test), which makes the cost per point roughly independent of the
    wound's vertex count. ``signed=False`` skips the inside test (all distances >= 0), for
    points known to lie in the tissue."""
    CH = 8
    nl = start.shape[0] - 1
    nseg = 0
    for q in range(nl):
        if start[q + 1] - start[q] >= 2:
            nseg += start[q + 1] - start[q]
    ax = np.empty(nseg)
    ay = np.empty(nseg)
    bx = np.empty(nseg)
    by = np.empty(nseg)
    k = 0
    for q in range(nl):
        s0 = start[q]
        n = start[q + 1] - s0
        if n < 2:
            continue
        for i in range(n):
            ax[k] = lx[s0 + i]
            ay[k] = ly[s0 + i]
            bx[k] = lx[s0 + (i + 1) % n]
            by[k] = ly[s0 + (i + 1) % n]
            k += 1
    nch = (nseg + CH - 1) // CH
    x0 = np.empty(nch)
    x1 = np.empty(nch)
    y0 = np.empty(nch)
    y1 = np.empty(nch)
    for c in range(nch):
        x0[c] = 1e300
        x1[c] = -1e300
        y0[c] = 1e300
        y1[c] = -1e300
        for i in range(c * CH, min(nseg, (c + 1) * CH)):
            x0[c] = min(x0[c], ax[i], bx[i])
            x1[c] = max(x1[c], ax[i], bx[i])
            y0[c] = min(y0[c], ay[i], by[i])
            y1[c] = max(y1[c], ay[i], by[i])
    out = np.empty(px.shape[0])
    lb = np.empty(nch)
    for p in range(px.shape[0]):
        x = px[p]
        y = py[p]
        if nseg == 0:
            out[p] = np.nan
            continue
        cbest = 0
        for c in range(nch):
            dx = max(x0[c] - x, 0.0, x - x1[c])
            dy = max(y0[c] - y, 0.0, y - y1[c])
            lb[c] = dx * dx + dy * dy
            if lb[c] < lb[cbest]:
                cbest = c
        best = 1e300
        inside = False
        for cc in range(nch + 1):
            c = cbest if cc == 0 else cc - 1
            if cc > 0 and c == cbest:
                continue
            near = lb[c] < best
            ray = signed and (y0[c] <= y <= y1[c]) and (x1[c] > x)
            if not near and not ray:
                continue
            for i in range(c * CH, min(nseg, (c + 1) * CH)):
                if near:
                    ex = bx[i] - ax[i]
                    ey = by[i] - ay[i]
                    l2 = ex * ex + ey * ey
                    f = 0.0
                    if l2 > 0:
                        f = ((x - ax[i]) * ex + (y - ay[i]) * ey) / l2
                        f = min(max(f, 0.0), 1.0)
                    dx = ax[i] + f * ex - x
                    dy = ay[i] + f * ey - y
                    d2 = dx * dx + dy * dy
                    if d2 < best:
                        best = d2
                if ray:
                    ya = ay[i]
                    yb = by[i]
                    if (ya <= y < yb) or (yb <= y < ya):
                        if ax[i] + (y - ya) / (yb - ya) * (bx[i] - ax[i]) > x:
                            inside = not inside
        d = math.sqrt(best)
        out[p] = -d if inside else d
    return out


@njit(cache=True)
def signed_area(px, py):
    """Shoelace signed area (um^2), positive for CCW."""
    n = px.shape[0]
    a2 = 0.0
    for k in range(n):
        j = (k + 1) % n
        a2 += px[k] * py[j] - px[j] * py[k]
    return 0.5 * a2


@njit(cache=True)
def _point_at(px, py, cum, total, s):
    """Point at arc length s (wrapped into [0, total)) along the closed polygon."""
    n = px.shape[0]
    s = s % total
    if s < 0:
        s += total
    lo = 0
    hi = n  # cum[k] = arc length at vertex k, cum[n] = total
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if cum[mid] <= s:
            lo = mid
        else:
            hi = mid
    k = lo
    l = cum[k + 1] - cum[k]
    f = (s - cum[k]) / l if l > 0 else 0.0
    j = (k + 1) % n
    return px[k] + f * (px[j] - px[k]), py[k] + f * (py[j] - py[k])


@njit(cache=True)
def menger_curvature(px, py, s):
    """Signed Menger curvature (1/um) at every vertex of a closed wound loop, from the points at
    arc length -s, 0, +s (Fig 2F, spec 3.14). Positive where the wound is locally convex (the
    middle point lies on the tissue side of the chord), for either loop orientation; a circle
    of radius R gives +1/R. ``s`` is capped at perimeter/6 so that the stencil never wraps.
    Also returns each vertex's share of the perimeter (half its two edges, um)."""
    n = px.shape[0]
    kap = np.full(n, np.nan)
    wlen = np.zeros(n)
    if n < 3:
        return kap, wlen
    cum = np.zeros(n + 1)
    for k in range(n):
        j = (k + 1) % n
        cum[k + 1] = cum[k] + math.hypot(px[j] - px[k], py[j] - py[k])
    total = cum[n]
    if total <= 0:
        return kap, wlen
    sgn = 1.0 if signed_area(px, py) > 0 else -1.0
    se = min(s, total / 6.0)
    for k in range(n):
        ax, ay = _point_at(px, py, cum, total, cum[k] - se)
        bx, by = _point_at(px, py, cum, total, cum[k] + se)
        mx = px[k]
        my = py[k]
        ux = mx - ax
        uy = my - ay
        vx = bx - mx
        vy = by - my
        cr = ux * vy - uy * vx
        den = math.hypot(ux, uy) * math.hypot(vx, vy) * math.hypot(bx - ax, by - ay)
        # a left turn along a CCW loop (right turn along a CW one) is a convex wound
        kap[k] = sgn * 2.0 * cr / den if den > 0 else 0.0
        wlen[k] = 0.5 * ((cum[k + 1] - cum[k]) + (cum[k] - cum[k - 1] if k > 0 else total - cum[n - 1]))
    return kap, wlen


@njit(cache=True)
def circle_curvature(ax, ay, mx, my, bx, by, sgn):
    """Signed inverse radius (1/um) of the circle through a, m, b; ``sgn`` = +1 if the wound loop
    is CCW, -1 if CW, so that a convex wound is positive."""
    ux = mx - ax
    uy = my - ay
    vx = bx - mx
    vy = by - my
    cr = ux * vy - uy * vx
    den = math.hypot(ux, uy) * math.hypot(vx, vy) * math.hypot(bx - ax, by - ay)
    if den == 0.0 or abs(cr) <= 1e-12 * den:
        return 0.0
    return sgn * 2.0 * cr / den


@njit(cache=True)
def pair_correlation(x, y, vx, vy, bw, nb, num, cnt):
    """Accumulate sum of v_i . v_j and pair counts over all pairs i < j into distance bins of
    width ``bw`` (um)."""
    n = x.shape[0]
    for i in range(n):
        for j in range(i + 1, n):
            d = math.hypot(x[j] - x[i], y[j] - y[i])
            b = int(d / bw)
            if b < nb:
                num[b] += vx[i] * vx[j] + vy[i] * vy[j]
                cnt[b] += 1


@njit(cache=True)
def edge_tables(cv, V, wslots, wstart):
    """Edge bookkeeping of one frame. ``cv``: (C, S) CCW cell loops (vertex slots, -1 padding),
    ``V``: number of vertex slots, ``wslots``/``wstart``: wound loops (CSR).

    Returns ``owner`` (per wound-loop entry, the cell owning the directed edge to the next entry
    of its loop, -1 if none), ``wound`` and ``outer`` (C,) bool masks (cells with a wound edge;
    cells with a boundary edge that is not a wound edge), and the numbers of wound edges found
    only in the reverse direction and not at all (contract checks; reversed ones are still
    assigned their owner)."""
    C, S = cv.shape
    deg = np.zeros(V + 1, np.int64)
    for i in range(C):
        for k in range(S):
            u = cv[i, k]
            if u < 0:
                break
            deg[u + 1] += 1
    for u in range(V):
        deg[u + 1] += deg[u]
    fill = deg[:-1].copy()
    tgt = np.empty(deg[V], np.int64)
    own = np.empty(deg[V], np.int64)
    for i in range(C):
        n = 0
        while n < S and cv[i, n] >= 0:
            n += 1
        for k in range(n):
            u = cv[i, k]
            v = cv[i, (k + 1) % n]
            tgt[fill[u]] = v
            own[fill[u]] = i
            fill[u] += 1
    nw = wslots.shape[0]
    owner = np.full(nw, -1, np.int64)
    wound = np.zeros(C, np.bool_)
    outer = np.zeros(C, np.bool_)
    is_wound_edge = np.zeros(deg[V], np.bool_)
    n_rev = 0
    n_none = 0
    for q in range(wstart.shape[0] - 1):
        a0 = wstart[q]
        n = wstart[q + 1] - a0
        for k in range(n):
            u = wslots[a0 + k]
            v = wslots[a0 + (k + 1) % n]
            found = False
            for e in range(deg[u], deg[u + 1]):
                if tgt[e] == v:
                    owner[a0 + k] = own[e]
                    is_wound_edge[e] = True
                    found = True
                    break
            if not found:
                for e in range(deg[v], deg[v + 1]):
                    if tgt[e] == u:
                        owner[a0 + k] = own[e]
                        is_wound_edge[e] = True
                        found = True
                        break
                if found:
                    n_rev += 1
                else:
                    n_none += 1
            if owner[a0 + k] >= 0:
                wound[owner[a0 + k]] = True
    for u in range(V):
        for e in range(deg[u], deg[u + 1]):
            v = tgt[e]
            rev = False
            for e2 in range(deg[v], deg[v + 1]):
                if tgt[e2] == u:
                    rev = True
                    break
            if not rev and not is_wound_edge[e]:
                outer[own[e]] = True
    return owner, wound, outer, n_rev, n_none


@njit(cache=True)
def hull_perimeter(x, y):
    """Perimeter (um) of the convex hull of the points (Andrew's monotone chain)."""
    n = x.shape[0]
    if n < 2:
        return 0.0
    order = np.argsort(x + 1e-12 * y)  # ties in x broken by y
    px = x[order]
    py = y[order]
    hx = np.empty(2 * n + 1)
    hy = np.empty(2 * n + 1)
    k = 0
    for i in range(n):
        while k >= 2 and (hx[k - 1] - hx[k - 2]) * (py[i] - hy[k - 2]) - (hy[k - 1] - hy[k - 2]) * (px[i] - hx[k - 2]) <= 0:
            k -= 1
        hx[k] = px[i]
        hy[k] = py[i]
        k += 1
    lo = k + 1
    for i in range(n - 2, -1, -1):
        while k >= lo and (hx[k - 1] - hx[k - 2]) * (py[i] - hy[k - 2]) - (hy[k - 1] - hy[k - 2]) * (px[i] - hx[k - 2]) <= 0:
            k -= 1
        hx[k] = px[i]
        hy[k] = py[i]
        k += 1
    per = 0.0
    for i in range(k - 1):
        per += math.hypot(hx[i + 1] - hx[i], hy[i + 1] - hy[i])
    return per
