"""The initial tissue: a relaxed Voronoi monolayer (A06), the wound shapes (circle, ellipse,
flower; A19, A20) and wound creation (Section 3.12, A36).

Construction, for a target of N cells after wounding:
1. Seed points uniformly in a disk holding N + N_w cells of area A0, where N_w covers the wound
   and its ragged edge; Lloyd-relax the Voronoi tessellation ``n_lloyd`` times, with the points
   mirrored across the disk's rim so the patch has a free, roughly circular outer boundary (A05).
2. Refine edges to L_max, minimise the energy, then run ``relax_time`` of bulk activity (v0, D_r,
   T1s) with no substrate and no wound.
3. Remove every cell with a vertex inside the wound curve, then keep the N cells whose centroids
   are nearest the centre; project the hole's vertices radially onto the curve and minimise the
   energy with them constrained to slide along it (A36).
Lengths in um; the wound is centred at the origin.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .energy import cell_energy, cell_forces
from .geometry import cell_geometry
from .mesh import MeshError, check_mesh  # noqa: F401  (re-exported for callers)
from .motility import BULK
from .reduce import PW_BLOCK, np_block_sum as _np_sum
from .state import SimState
from . import topology

__all__ = ["wound_radius_at", "wound_curve", "voronoi_tissue", "make_wounded_tissue", "TissueError"]


P0_BUILD_MAX_SHAPE = 3.7  # largest p0 at which the initial tissue is relaxed (see make_wounded_tissue)


class TissueError(RuntimeError):
    """The initial tissue could not be built with the requested parameters."""


# ----------------------------------------------------------------------------- wound shapes
def wound_radius_at(phi, shape: str, R: float, AR: float = 1.0, eps: float = 0.0):
    """Polar radius r(phi) (um) of the target wound curve, area pi R^2 for every shape.

    circle: R; ellipse: semi-axes a = R sqrt(AR) (along x), b = R / sqrt(AR);
    flower: R0 (1 + eps cos 4 phi), R0 = R / sqrt(1 + eps^2 / 2) (SHAPES, A19).
    """
    phi = np.asarray(phi, float)
    if shape == "circle":
        return np.full_like(phi, R)
    if shape == "ellipse":
        a = R * math.sqrt(AR)
        b = R / math.sqrt(AR)
        return a * b / np.sqrt((b * np.cos(phi)) ** 2 + (a * np.sin(phi)) ** 2)
    if shape == "flower":
        R0 = R / math.sqrt(1.0 + eps * eps / 2.0)
        return R0 * (1.0 + eps * np.cos(4.0 * phi))
    raise ValueError(f"unknown wound shape {shape!r}")


def wound_curve(shape: str, R: float, AR: float = 1.0, eps: float = 0.0, n: int = 720):
    """Closed polygon (x, y) sampling the target curve CCW."""
    phi = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = wound_radius_at(phi, shape, R, AR, eps)
    return r * np.cos(phi), r * np.sin(phi)


@njit(cache=True)
def polar_angle(y, x):
    """atan2(y, x) elementwise (rad), by the C library's scalar atan2: what ``np.arctan2``
    returns on a CPU without AVX-512. NumPy's AVX-512 arctan2 (and exp, log, power, ...) rounds
    some last bits differently, and the angle places the wound's vertices, so a machine with
    AVX-512 would otherwise cut another wound and grow another realization of every seed."""
    out = np.empty(x.shape[0])
    for k in range(x.shape[0]):
        out[k] = math.atan2(y[k], x[k])
    return out


def _inside_curve(x, y, shape, R, AR, eps):
    r = np.hypot(x, y)
    return r < wound_radius_at(polar_angle(np.asarray(y, float), np.asarray(x, float)), shape, R, AR, eps)


# ----------------------------------------------------------------------------- Voronoi patch
def _mirror(points, R_d):
    r = np.hypot(points[:, 0], points[:, 1])
    r = np.maximum(r, 1e-9)
    return points * ((2 * R_d - r) / r)[:, None]


def voronoi_tissue(n_cells: int, A0: float, n_lloyd: int, rng: np.random.Generator):
    """A Voronoi patch of ``n_cells`` cells in a disk of area n_cells A0 (um), Lloyd-relaxed.

    Returns vertex coordinates and CCW loops (lists of vertex indices)."""
    from scipy.spatial import Voronoi  # 0.3 s of import: only a build needs it, not a cached run

    R_d = math.sqrt(n_cells * A0 / math.pi)
    r = R_d * np.sqrt(rng.random(n_cells))
    ph = 2 * np.pi * rng.random(n_cells)
    pts = np.column_stack([r * np.cos(ph), r * np.sin(ph)])
    for it in range(n_lloyd + 1):
        vor = Voronoi(np.vstack([pts, _mirror(pts, R_d)]))
        if it == n_lloyd:
            break
        flat, starts = _regions(vor, n_cells)
        new = np.empty_like(pts)
        small = _poly_centroids(vor.vertices, flat, starts, new)
        for i in np.flatnonzero(small):  # degenerate (the vertices' mean) or > PW_BLOCK vertices
            new[i] = _poly_centroid(vor.vertices[vor.regions[vor.point_region[i]]])
        rr = np.hypot(new[:, 0], new[:, 1])
        scale = np.minimum(1.0, 0.999 * R_d / np.maximum(rr, 1e-12))
        pts = new * scale[:, None]
    used = {}
    loops = []
    for i in range(n_cells):
        reg = vor.regions[vor.point_region[i]]
        if -1 in reg or len(reg) < 3:
            raise TissueError("unbounded Voronoi cell in the initial tissue")
        loop = [used.setdefault(v, len(used)) for v in reg]
        loops.append(loop)
    inv = np.empty(len(used), np.int64)
    for k, v in used.items():
        inv[v] = k
    xy = vor.vertices[inv]
    x, y = xy[:, 0].copy(), xy[:, 1].copy()
    lflat = np.fromiter((v for loop in loops for v in loop), np.int64)
    lstarts = np.cumsum([0] + [len(loop) for loop in loops]).astype(np.int64)
    a2 = _loop_cross_sums(x, y, lflat, lstarts)
    for loop, s in zip(loops, a2):
        if s != s:  # a loop too long for _np_sum
            px, py = x[loop], y[loop]
            s = np.sum(px * np.roll(py, -1) - np.roll(px, -1) * py)
        if s < 0:
            loop.reverse()
    return x, y, loops


def _regions(vor, n_cells):
    """The Voronoi regions of the first ``n_cells`` points, flattened: (vertex indices, offsets)."""
    regs = [vor.regions[k] for k in vor.point_region[:n_cells]]
    starts = np.cumsum([0] + [len(r) for r in regs]).astype(np.int64)
    flat = np.fromiter((v for r in regs for v in r), np.int64, count=int(starts[-1]))
    return flat, starts


@njit(cache=True)
def _cross_terms(px, py, idx, s, n, cr):
    # cr = x * roll(y, -1) - roll(x, -1) * y of the loop idx[s:s + n], elementwise as numpy
    for k in range(n):
        u = idx[s + k]
        w = idx[s + (k + 1) % n]
        cr[k] = px[u] * py[w] - px[w] * py[u]


@njit(cache=True)
def _poly_centroids(verts, flat, starts, out):
    """``_poly_centroid`` of every region (vertex rows ``flat[starts[i]:starts[i + 1]]`` of
    ``verts``) into ``out``, bit for bit; returns the mask of the regions left for the caller:
    |area| < 1e-12 (the vertices' mean) or more than PW_BLOCK vertices."""
    nc = starts.shape[0] - 1
    small = np.zeros(nc, np.bool_)
    px = verts[:, 0].copy()
    py = verts[:, 1].copy()
    cr = np.empty(PW_BLOCK)
    tx = np.empty(PW_BLOCK)
    for i in range(nc):
        s = starts[i]
        n = starts[i + 1] - s
        if n > PW_BLOCK:
            small[i] = True
            continue
        _cross_terms(px, py, flat, s, n, cr)
        a = _np_sum(cr, 0, n) / 2
        if abs(a) < 1e-12:
            small[i] = True
            continue
        for k in range(n):
            u = flat[s + k]
            w = flat[s + (k + 1) % n]
            tx[k] = (px[u] + px[w]) * cr[k]
        out[i, 0] = _np_sum(tx, 0, n) / (6 * a)
        for k in range(n):
            u = flat[s + k]
            w = flat[s + (k + 1) % n]
            tx[k] = (py[u] + py[w]) * cr[k]
        out[i, 1] = _np_sum(tx, 0, n) / (6 * a)
    return small


@njit(cache=True)
def _loop_cross_sums(x, y, flat, starts):
    """np.sum(px * roll(py, -1) - roll(px, -1) * py) of every loop, bit for bit (NaN for a
    loop of more than PW_BLOCK vertices: the caller sums it with numpy)."""
    nc = starts.shape[0] - 1
    out = np.empty(nc)
    cr = np.empty(PW_BLOCK)
    for i in range(nc):
        s = starts[i]
        n = starts[i + 1] - s
        if n > PW_BLOCK:
            out[i] = np.nan
            continue
        _cross_terms(x, y, flat, s, n, cr)
        out[i] = _np_sum(cr, 0, n)
    return out


def _poly_centroid(poly):
    x, y = poly[:, 0], poly[:, 1]
    cr = x * np.roll(y, -1) - np.roll(x, -1) * y
    a = cr.sum() / 2
    if abs(a) < 1e-12:
        return poly.mean(axis=0)
    return np.array([((x + np.roll(x, -1)) * cr).sum() / (6 * a),
                     ((y + np.roll(y, -1)) * cr).sum() / (6 * a)])


# ----------------------------------------------------------------------------- relaxation
def _forces_free(st, ip, mu_v0, polar, bs=None):
    fx = np.zeros(st.capacity)
    fy = np.zeros(st.capacity)
    cell_forces(st.cells, st.cell_n, st.x, st.y, ip["K"], ip["A0"], ip["Gamma"], ip["gamma"], fx, fy)
    if mu_v0 != 0.0 and polar:
        from .motility import active_forces

        if bs is None:
            bs = topology.boundary(st)
        _, _, cx, cy = cell_geometry(st.cells, st.cell_n, st.x, st.y)
        empty = np.zeros(0, np.int64)
        active_forces(st.cells, st.cell_n, st.vc, st.vcn, bs[1], st.mode, st.theta, st.bound,
                      empty, empty, empty, cx, cy, st.x, st.y, mu_v0, 0.0, False, fx, fy, st.n_vert)
    return fx, fy


def relax(st, ip, n_steps, dt, mu_v0=0.0, D_r=0.0, rng=None, t1=True, constrain=None,
          refine_every=1):
    """Over-damped relaxation without substrate: mu dx/dt = F (+ self-propulsion when mu_v0 > 0).

    ``constrain(st)`` is applied after each move (used to keep wound vertices on the target
    curve). Returns the final maximum force magnitude (nN) on unconstrained vertices.
    """
    fmax = np.inf
    mu = ip["mu"]
    bs = None
    for s in range(n_steps):
        if s % refine_every == 0 or bs is None:
            # the boundary structure of the refined mesh serves the T1s and the forces (it
            # changes only with the topology; traced again after a T1)
            # (the previous step's structure describes this topology: refine reads only its
            # flags, which the moves since cannot change)
            _, _, bs = topology.refine(st, ip["L_max"], ip["L_min"], ip["L_star"], bs=bs,
                                       return_boundary=True)
            if t1:
                eu = topology.t1_step(st, ip["L_star"], st.mode, ip["K"], ip["A0"], ip["Gamma"],
                                      ip["gamma"], 0.0, bs=bs, L_new_min=ip["L_min"])[0]
                if eu.size:
                    bs = topology.boundary(st)
        fx, fy = _forces_free(st, ip, mu_v0, True, bs)
        n = st.n_vert
        alive = st.alive[:n]
        # cap the per-step move: the Voronoi start has very short edges with large forces
        step = dt / mu
        dx = fx[:n] * step
        dy = fy[:n] * step
        d = np.hypot(dx, dy)
        cap = 0.2
        scale = np.where(d > cap, cap / np.maximum(d, 1e-300), 1.0)
        st.x[:n] += np.where(alive, dx * scale, 0.0)
        st.y[:n] += np.where(alive, dy * scale, 0.0)
        if constrain is not None:
            free = constrain(st, fx, fy)
        else:
            free = alive
        fmax = float(np.max(np.hypot(fx[:n], fy[:n])[free])) if np.any(free) else 0.0
        if D_r > 0 and rng is not None:
            st.theta += math.sqrt(2 * D_r * dt) * rng.standard_normal(st.n_cells)
    return fmax


@njit(cache=True)
def _dot2(ax, ay, bx, by, n):
    """sum_i ax_i bx_i + ay_i by_i over the first n entries, in index order. Not np.dot: BLAS
    picks its summation order by CPU model (OpenBLAS kernels), which made the relaxed tissue, and
    so every trajectory, differ in the last bits between machines."""
    s = 0.0
    for i in range(n):
        s += ax[i] * bx[i] + ay[i] * by[i]
    return s


@njit(cache=True)
def _fire_fmax(fx, fy, n):
    """sqrt(max_i fx_i^2 + fy_i^2) over the first n entries (NaN if any is NaN, as np.max)."""
    m = -np.inf
    for i in range(n):
        q = fx[i] * fx[i] + fy[i] * fy[i]
        if q != q:
            return q
        if q > m:
            m = q
    return math.sqrt(m)


@njit(cache=True)
def _fire_move(vx, vy, fx, fy, x, y, n, mix, reset, one_minus_alpha, alpha_vn, fn, dt, max_move):
    """One FIRE velocity update and capped move of the first n vertices, element by element the
    numpy expressions it replaced (the same operations in the same order, so the same bits):
    v = (1 - alpha) v + (alpha |v|) F / |F| when ``mix``, v = 0 when ``reset``; then v += F dt
    and x += v dt, shortened to ``max_move`` (um) where longer. The length of a move is
    computed with ``hypot`` (as np.hypot) only where it can exceed ``max_move``: below 0.99
    max_move in dx^2 + dy^2 (whose rounding is far inside 1 %), hypot gives a length below
    max_move as well, so skipping it changes no bit."""
    q_safe = (0.99 * max_move) ** 2
    for i in range(n):
        if mix:
            vx[i] = one_minus_alpha * vx[i] + alpha_vn * fx[i] / fn
            vy[i] = one_minus_alpha * vy[i] + alpha_vn * fy[i] / fn
        elif reset:
            vx[i] = 0.0
            vy[i] = 0.0
        vx[i] += fx[i] * dt
        vy[i] += fy[i] * dt
        dx = vx[i] * dt
        dy = vy[i] * dt
        sc = 1.0
        # not "> q_safe": a NaN goes to hypot, which is inf when the other component is inf
        if not dx * dx + dy * dy <= q_safe:
            d = math.hypot(dx, dy)
            if d > max_move:
                sc = max_move / d
        x[i] += dx * sc
        y[i] += dy * sc


def fire_minimize(st: SimState, ip: dict, wound=None, max_iter: int = 3000, f_tol: float = 0.5,
                  refine_every: int = 25, t1: bool = True, max_move: float = 0.05) -> tuple[float, int]:
    """Minimise the Eq. 1 energy with FIRE (Bitzek et al. 2006), no substrate and no activity.

    Inertial descent with per-step moves capped at ``max_move`` (um), so no cell folds; edge
    refinement (and T1s unless a wound is held) every ``refine_every`` iterations. With
    ``wound = (shape, R, AR, eps)`` the hole's vertices are projected onto the target curve after
    every move and only their tangential force counts (A36). Stops when the largest force on a
    free vertex is below ``f_tol`` (nN). Returns (that force, iterations).
    """
    Fs = ip["K"] * ip["A0"] ** 1.5  # force scale (nN), 200 nN by default
    dt, dt_max = 0.05, 0.5
    alpha0, alpha = 0.1, 0.1
    n_pos = 0
    vx = np.zeros(st.capacity)
    vy = np.zeros(st.capacity)
    fmax = np.inf
    wv = np.zeros(0, np.int64)
    bs = None  # the boundary structure of the current topology (flags only; positions move)
    it = 0
    for it in range(max_iter):
        if it % refine_every == 0:
            n_old = st.n_vert
            # refine's boundary structure serves the T1s and the wound (traced again after a T1)
            _, _, bs = topology.refine(st, ip["L_max"], ip["L_min"], ip["L_star"], bs=bs,
                                       return_boundary=True)
            if t1:
                eu = topology.t1_step(st, ip["L_star"], st.mode, ip["K"], ip["A0"], ip["Gamma"],
                                      ip["gamma"], 0.0, bs=bs, L_new_min=ip["L_min"])[0]
                if eu.size:
                    bs = None
            if st.capacity != vx.shape[0] or st.n_vert != n_old:
                # vertex slots changed (new, merged or compacted): restart the inertia
                vx = np.zeros(st.capacity)
                vy = np.zeros(st.capacity)
            if wound is not None:
                # the wound's vertices change only with the topology: traced here, once
                if bs is None:
                    bs = topology.boundary(st)
                wv = np.flatnonzero(bs[1][:st.n_vert] == 1)
                _project(st, wound, wv)
        fx = np.zeros(st.capacity)
        fy = np.zeros(st.capacity)
        cell_forces(st.cells, st.cell_n, st.x, st.y, ip["K"], ip["A0"], ip["Gamma"], ip["gamma"], fx, fy)
        n = st.n_vert
        fx[:n] /= Fs
        fy[:n] /= Fs
        if wv.size:
            # keep only the component along the curve (radial projection keeps them on it)
            r = np.hypot(st.x[wv], st.y[wv])
            ux, uy = st.x[wv] / r, st.y[wv] / r
            fr = fx[wv] * ux + fy[wv] * uy
            fx[wv] -= fr * ux
            fy[wv] -= fr * uy
            vr = vx[wv] * ux + vy[wv] * uy
            vx[wv] -= vr * ux
            vy[wv] -= vr * uy
        fmax = _fire_fmax(fx, fy, n) * Fs
        if fmax < f_tol:
            break
        P = _dot2(fx, fy, vx, vy, n)
        mix = False
        one_minus_alpha = alpha_vn = fn = 0.0
        if P > 0:
            vn = math.sqrt(_dot2(vx, vy, vx, vy, n))
            fn = math.sqrt(_dot2(fx, fy, fx, fy, n))
            # the mix uses alpha before this iteration's update of it
            mix = fn > 0
            one_minus_alpha, alpha_vn = 1 - alpha, alpha * vn
            n_pos += 1
            if n_pos > 5:
                dt = min(dt * 1.1, dt_max)
                alpha *= 0.99
        else:
            dt *= 0.5
            alpha = alpha0
            n_pos = 0
        _fire_move(vx, vy, fx, fy, st.x, st.y, n, mix, not P > 0, one_minus_alpha, alpha_vn, fn,
                   dt, max_move)
        if wv.size:
            _project(st, wound, wv)
    return fmax, it


def _mesh_cell_simple(st, i) -> bool:
    from .geometry import cell_is_simple

    return bool(cell_is_simple(st.cells, st.cell_n, st.x, st.y, i))


def _project(st, wound, wv=None):
    """Move the wound's vertices (``wv``, traced when None) radially onto the target curve."""
    shape, R, AR, eps = wound
    if wv is None:
        bs = topology.boundary(st)
        wv = np.flatnonzero(bs[1][:st.n_vert] == 1)
    phi = polar_angle(st.y[wv], st.x[wv])
    r = wound_radius_at(phi, shape, R, AR, eps)
    st.x[wv] = r * np.cos(phi)
    st.y[wv] = r * np.sin(phi)


def _remove_cells(st: SimState, keep: np.ndarray) -> SimState:
    """A new state with only the cells in ``keep`` (bool mask), vertices renumbered."""
    polys = [list(st.cells[i, :st.cell_n[i]]) for i in np.flatnonzero(keep)]
    used = np.unique(np.concatenate([np.asarray(p) for p in polys]))
    remap = -np.ones(st.capacity, np.int64)
    remap[used] = np.arange(used.size)
    new = SimState.from_polygons(st.x[used], st.y[used], [list(remap[p]) for p in polys],
                                 cmax=st.cells.shape[1])
    new.theta = st.theta[keep].copy()
    return new


RELAX_DT = 0.001  # hr (3.6 s, Table 1): step of the pre-wound active relaxation


TISSUE_ATTEMPTS = 5  # fresh Voronoi draws before a wound that cannot be cut is an error


def make_wounded_tissue(params, rng: np.random.Generator, ip=None) -> tuple[SimState, dict]:
    """Build the relaxed, wounded tissue of Section 3.12 (no substrate yet).

    A draw whose wound does not leave one annulus of sound cells (in small tissues the hole
    can break through the rim: N = 50, R = 15 um, 1 seed in 40) is replaced by the next draw
    of the same ``rng``, up to ``TISSUE_ATTEMPTS``; the draw used is deterministic and recorded
    as ``tissue_attempts``. Returns the state and a dict of diagnostics (cells removed,
    relaxation residual)."""
    errors = []
    for attempt in range(1, TISSUE_ATTEMPTS + 1):
        try:
            st, diag = _wounded_tissue_once(params, rng, ip)
        except TissueError as e:
            errors.append(str(e))
            continue
        diag["attempts"] = attempt
        return st, diag
    raise TissueError(f"no wounded tissue in {TISSUE_ATTEMPTS} Voronoi draws; the last: "
                      f"{errors[-1]} (a wound too large for N = {params.N} cells? raise N)")


def _wounded_tissue_once(params, rng: np.random.Generator, ip=None) -> tuple[SimState, dict]:
    p = params
    ip = dict(ip or p.internal())
    # Above p0 ~ 3.7 the perimeter term pulls every edge longer (negative line tension): the
    # refined edges then buckle and, with nothing to stop them, fold their cells during the
    # relaxation. Such tissues are built at p0 = 3.7 and take their own P0 from t = 0 on.
    P0_build = min(p.P0, P0_BUILD_MAX_SHAPE * math.sqrt(p.A0))
    ip["P0"] = P0_build
    ip["gamma"] = -2.0 * p.Gamma * P0_build
    shape = p.shape if not (p.shape == "ellipse" and p.AR == 1.0) else "circle"
    R, AR, eps = p.R, p.AR, p.flower_eps
    cx_, cy_ = wound_curve(shape, R, AR, eps)
    per = float(np.sum(np.hypot(np.diff(np.r_[cx_, cx_[0]]), np.diff(np.r_[cy_, cy_[0]]))))
    area_w = math.pi * R * R
    # cells lost to the wound: its area plus the partly-inside cells along its rim (fitted to the
    # removals seen at R = 15: 13-16 cells)
    n_w = int(round(area_w / p.A0 + 0.7 * per / math.sqrt(p.A0)))
    n_total = p.N + n_w
    x, y, loops = voronoi_tissue(n_total, p.A0, p.n_lloyd, rng)
    st = SimState.from_polygons(x, y, loops)
    st.theta = 2 * np.pi * rng.random(st.n_cells)
    st.mode[:] = BULK
    # 2. refine, minimise, active relaxation (dt of the run; T1s on), minimise again
    relax(st, ip, 20, 0.01, t1=True)  # capped steps first: the raw Voronoi has very short edges
    fire_minimize(st, ip)
    # the active relaxation always steps at the paper's dt (3.6 s), whatever the run's dt: a
    # time-step study then starts every dt from the same tissue (its differences are the
    # dynamics', not the initial condition's)
    n_active = int(round(ip["relax_time"] / RELAX_DT))
    if n_active > 0:
        relax(st, ip, n_active, RELAX_DT, mu_v0=ip["mu"] * ip["v0"], D_r=ip["D_r"], rng=rng, t1=True)
    pre_resid, _ = fire_minimize(st, ip)
    # 3. wound: remove cells with a vertex inside the curve, keep the N nearest the centre
    A, _, ccx, ccy = cell_geometry(st.cells, st.cell_n, st.x, st.y)
    inside_v = np.zeros(st.capacity, bool)
    n = st.n_vert
    inside_v[:n] = _inside_curve(st.x[:n], st.y[:n], shape, R, AR, eps) & st.alive[:n]
    in_wound = np.array([inside_v[st.cells[i, :st.cell_n[i]]].any() for i in range(st.n_cells)])
    in_wound |= _inside_curve(ccx, ccy, shape, R, AR, eps)
    n_removed_wound = int(in_wound.sum())
    # keep every cell outside the wound: the mirrored Voronoi rim is smooth, whereas trimming to
    # an exact count leaves cells hanging on by one edge, whose neck then collapses (A06: N counts
    # the cells after wounding, and the run records the count it got in `n_cells`)
    keep = ~in_wound
    trial = _remove_cells(st, keep)
    bs = topology.boundary(trial)
    if bs[6] != 0 or int(np.sum(bs[4] == 1)) != 1 or int(np.sum(bs[4] == 2)) != 1:
        raise TissueError("the wound did not leave one simply connected annulus of cells "
                          f"({int(np.sum(bs[4] == 1))} holes, {int(np.sum(bs[4] == 2))} outer loops)")
    st = trial
    # project the hole's vertices onto the curve, then minimise with them sliding along it (A36)
    wound = (shape, R, AR, eps)
    _project(st, wound)
    resid, n_it = fire_minimize(st, ip, wound=wound, t1=True)
    st.compact()
    # topology must be sound and every cell positive; a cell folded locally by the relaxation (a
    # spike at a junction) is counted, as in the run (docs/model.md)
    from .mesh import check_topology

    if check_topology(st.cells, st.cell_n, st.alive[:st.capacity]) >= 0:
        raise TissueError("mesh topology broken after wounding")
    A, _, _, _ = cell_geometry(st.cells, st.cell_n, st.x, st.y)
    if A.min() <= 0:
        raise TissueError(f"cell {int(np.argmin(A))} inverted after wounding")
    n_folded = sum(not _mesh_cell_simple(st, i) for i in range(st.n_cells))
    diag = dict(n_initial_cells=n_total, n_removed_wound=n_removed_wound, build_P0=P0_build,
                n_folded_cells=n_folded,
                prewound_residual_force=pre_resid, relax_residual_force=resid, relax_iterations=n_it)
    return st, diag


def hexagonal_patch(nx: int, ny: int, A0: float = 100.0, jitter: float = 0.0, rng=None,
                    hole: tuple | None = None) -> SimState:
    """A patch of nx x ny regular hexagons of area A0 (pointy-top, offset rows), optionally
    jittered (um) and with the cells whose centres fall in ``hole = (cx, cy, r)`` removed.
    Used by tests and the Surface Evolver oracle."""
    s = math.sqrt(2 * A0 / (3 * math.sqrt(3)))
    w = math.sqrt(3) * s
    key = {}
    xs, ys, loops = [], [], []

    def vert(px, py):
        k = (round(px, 6), round(py, 6))
        if k not in key:
            key[k] = len(xs)
            xs.append(px)
            ys.append(py)
        return key[k]

    for j in range(ny):
        for i in range(nx):
            cx = i * w + (w / 2 if j % 2 else 0.0)
            cy = j * 1.5 * s
            if hole is not None and math.hypot(cx - hole[0], cy - hole[1]) < hole[2]:
                continue
            loops.append([vert(cx + s * math.cos(math.pi / 6 + k * math.pi / 3),
                               cy + s * math.sin(math.pi / 6 + k * math.pi / 3)) for k in range(6)])
    x = np.array(xs)
    y = np.array(ys)
    if jitter > 0:
        rng = rng or np.random.default_rng(0)
        x = x + rng.uniform(-jitter, jitter, x.size)
        y = y + rng.uniform(-jitter, jitter, y.size)
    used = sorted({v for lp in loops for v in lp})
    remap = {v: q for q, v in enumerate(used)}
    return SimState.from_polygons(x[used], y[used], [[remap[v] for v in lp] for lp in loops])
