"""Synthetic trajectories in the layout of docs/trajectory-format.md, with known answers.

The tissue is a polar mesh: ``n_rings`` rings of ``n_sectors`` annular-sector cells around a
circular hole. Arcs are subdivided (``sub`` vertices per cell side), radial sides carry
``rsub`` interior vertices. The hole radius shrinks at constant speed, R(t) = R0 - v t, and the
tissue follows the area-preserving radial map r'^2 = r0^2 - (R0^2 - R(t)^2) (cell areas stay
fixed, velocities are purely radial and inward), optionally with a swirl phi' = phi + omega t
(R0/r0)^2 and a rigid drift of the whole picture. Wound cells (ring 0) crawl and switch to
purse-string at given times. Substrate displacements are any prescribed analytic field.
"""
from __future__ import annotations

import math

import numpy as np
import xarray as xr

import woundheal
from woundheal.model import traction
from woundheal.model.substrate import boundary_nodes, lattice_springs, make_lattice


def gaussian_radial(amp=0.5, width=12.0, tc_min=60.0):
    """u = amp (1 - t/tc) (x, y)/width exp(-r^2 / (2 width^2)) about the origin (um)."""
    def f(x, y, t):
        s = amp * max(0.0, 1.0 - t / tc_min) / width
        g = s * np.exp(-(x * x + y * y) / (2 * width * width))
        return g * x, g * y
    return f


def default_t1_events(dt_min):
    """(time min, kind, vertex_a, vertex_b, cells[4]) of a small log with one flip-back pair."""
    return [
        (1.0, 0, 100, 101, (5, 6, 7, 8)),
        (1.0 + 3 * dt_min, 0, 100, 101, (7, 8, 5, 6)),  # reversal of the previous, 3 steps later
        (10.0, 0, 200, 201, (9, 10, 11, 12)),
        (20.0, 1, 300, 301, (0, 1, 13, 14)),
        (30.0, 2, 302, 303, (13, 14, 0, 1)),
        (40.0, 3, 400, 401, (40, 41, 42, 43)),  # outer boundary: excluded from the rate
        (45.0, 0, 500, 501, (20, 21, 22, 23)),
        (45.0 + 30 * dt_min, 0, 500, 501, (22, 23, 20, 21)),  # a reversal, but too late (30 steps)
    ]


def make_trajectory(R0=15.0, v=14.0, n_sectors=12, n_rings=5, sub=8, rsub=2, ring_width=9.0,
                    frame_min=0.6, t_max_min=360.0, omega=0.0, drift=(0.0, 0.0), centre=(0.0, 0.0),
                    switch_times=None, displacement="gaussian", substrate_every=1,
                    permute_slots=True, t1_events="default", seed=3, pad_vertices=5,
                    with_geometry=True, with_substrate=True, params=None, clamp=True):
    """The synthetic trajectory (module docstring). ``displacement(x, y, t_min) -> (ux, uy)``
    (um) of the node reference positions about ``centre``; ``clamp``: hold the outer lattice
    ring at u = 0 as the simulator does (A07); False keeps the prescribed field there too, so a
    linear field stays exactly linear up to the grid edges."""
    rng = np.random.default_rng(seed)
    M = n_sectors * sub
    dt_min = 3.6 / 60.0
    # a synthetic trajectory records concrete parameters, as a real run does (the literal reading:
    # no f_p calibration is needed for a trajectory nobody simulated)
    p = woundheal.Params(**dict(dict(reading="literal"), **(params or {})), R=R0, N=n_sectors * n_rings,
                         output_substrate=with_substrate, output_geometry=with_geometry,
                         substrate_every=substrate_every, t_max=t_max_min).resolved()
    # ---------------------------------------------------------------- reference mesh
    rad = R0 + ring_width * np.arange(n_rings + 1)
    phi = 2 * np.pi * np.arange(M) / M
    r0 = [np.repeat(rad, M)]
    ph0 = [np.tile(phi, n_rings + 1)]
    base = (n_rings + 1) * M
    for k in range(n_rings):
        for s in range(n_sectors):
            for q in range(1, rsub + 1):
                r0.append(np.array([rad[k] + q / (rsub + 1) * ring_width]))
                ph0.append(np.array([phi[s * sub]]))
    r0 = np.concatenate(r0)
    ph0 = np.concatenate(ph0)
    nv = r0.size

    def circ(k, l):
        return k * M + (l % M)

    def radial(k, s, q):
        return base + (k * n_sectors + (s % n_sectors)) * rsub + (q - 1)

    loops = []
    ring_of = []
    for k in range(n_rings):
        for s in range(n_sectors):
            lp = [circ(k, l) for l in range((s + 1) * sub, s * sub - 1, -1)]
            lp += [radial(k, s, q) for q in range(1, rsub + 1)]
            lp += [circ(k + 1, l) for l in range(s * sub, (s + 1) * sub + 1)]
            lp += [radial(k, s + 1, q) for q in range(rsub, 0, -1)]
            loops.append(lp)
            ring_of.append(k)
    ring_of = np.array(ring_of)
    C = len(loops)
    S = max(len(lp) for lp in loops) + 2
    wound_loop = [circ(0, l) for l in range(M - 1, -1, -1)]  # clockwise, cells' CCW direction

    # ---------------------------------------------------------------- time axis
    frames = []
    t = 0.0
    while True:
        R = R0 - v * t / 60.0
        frames.append(t)
        if R * R <= 0.01 * R0 * R0 or t >= t_max_min - 1e-9:
            break
        t = round(t + frame_min, 10)
    time = np.array(frames)
    T = time.size
    if switch_times is None:
        switch_times = 5.0 * np.arange(n_sectors)  # cell s of ring 0 switches at 5 s min
    switch_times = np.asarray(switch_times, dtype=float)

    V = nv + pad_vertices
    vx = np.full((T, V), np.nan)
    vy = np.full((T, V), np.nan)
    vid = np.full((T, V), -1, np.int64)
    cv = np.full((T, C, S), -1, np.int64)
    wlv = np.full((T, M + 3), -1, np.int64)
    wli = np.full((T, M + 3), -1, np.int64)
    mode = np.zeros((T, C), np.int64)
    slots_of = np.zeros((T, nv), np.int64)
    for f, tm in enumerate(time):
        R = R0 - v * tm / 60.0
        r = np.sqrt(np.maximum(r0 ** 2 - (R0 ** 2 - R ** 2), 0.0))
        ph = ph0 + omega * (tm / 60.0) * (R0 / r0) ** 2
        x = centre[0] + drift[0] * tm / 60.0 + r * np.cos(ph)
        y = centre[1] + drift[1] * tm / 60.0 + r * np.sin(ph)
        perm = rng.permutation(nv) if permute_slots else np.arange(nv)  # slot of vertex id
        slots_of[f] = perm
        vx[f, perm] = x
        vy[f, perm] = y
        vid[f, perm] = np.arange(nv)
        for i, lp in enumerate(loops):
            cv[f, i, :len(lp)] = perm[lp]
        wlv[f, :M] = perm[wound_loop]
        wli[f, :M] = 0
        for s in range(n_sectors):
            mode[f, s] = 2 if tm >= switch_times[s] - 1e-9 else 1
    n_vertices = np.full(T, nv, np.int64)

    # ---------------------------------------------------------------- per-frame series
    area = np.zeros(T)
    perim = np.zeros(T)
    cwx = np.zeros(T)
    cwy = np.zeros(T)
    ps_frac = np.zeros(T)
    for f in range(T):
        px = vx[f, wlv[f, :M]]
        py = vy[f, wlv[f, :M]]
        jx = np.roll(px, -1)
        jy = np.roll(py, -1)
        cr = px * jy - jx * py
        a2 = cr.sum()
        area[f] = -0.5 * a2
        cwx[f] = ((px + jx) * cr).sum() / (3 * a2)
        cwy[f] = ((py + jy) * cr).sum() / (3 * a2)
        el = np.hypot(jx - px, jy - py)
        perim[f] = el.sum()
        # each wound edge belongs to sector (M - 1 - l) // sub ... compute from owner loops
        ps_len = 0.0
        for s in range(n_sectors):
            if mode[f, s] == 2:
                ids = [circ(0, l) for l in range((s + 1) * sub, s * sub - 1, -1)]
                qx = vx[f, slots_of[f][ids]]
                qy = vy[f, slots_of[f][ids]]
                ps_len += np.hypot(np.diff(qx), np.diff(qy)).sum()
        ps_frac[f] = ps_len / perim[f]
    # cell shape and tissue energy (A40)
    Kc, A0c, P0c, G = p.K, p.A0, p.P0, p.Gamma
    A_c = np.zeros((T, C))
    P_c = np.zeros((T, C))
    for f in range(T):
        for i, lp in enumerate(loops):
            sl = slots_of[f][lp]
            px, py = vx[f, sl], vy[f, sl]
            jx, jy = np.roll(px, -1), np.roll(py, -1)
            A_c[f, i] = 0.5 * (px * jy - jx * py).sum()
            P_c[f, i] = np.hypot(jx - px, jy - py).sum()
    q = P_c / np.sqrt(A_c)
    tissue_energy = (Kc * (A_c - A0c) ** 2 + G * (P_c - P0c) ** 2).sum(axis=1)

    ds = xr.Dataset()
    ds.coords["time"] = ("time", time, dict(units="min", long_name="simulated time"))

    def put(name, dims, val, units, ln=""):
        ds[name] = (dims, val, dict(units=units, long_name=ln or name))

    put("step", "time", np.round(time / dt_min).astype(np.int64), "1")
    put("wound_area", "time", area, "um^2")
    put("wound_perimeter", "time", perim, "um")
    put("wound_centroid_x", "time", cwx, "um")
    put("wound_centroid_y", "time", cwy, "um")
    put("n_wound_loops", "time", np.ones(T, np.int64), "1")
    put("purse_string_fraction", "time", ps_frac, "1")
    put("n_wound_cells", "time", np.full(T, n_sectors), "1")
    put("n_purse_string_cells", "time", (mode == 2).sum(axis=1), "1")
    put("tissue_energy", "time", tissue_energy, "nN um")
    put("purse_string_energy", "time", p.gamma_ps * ps_frac * perim, "nN um")
    put("adhesion_energy", "time", np.zeros(T), "nN um")
    put("bound_fraction", "time", np.ones(T), "1")
    put("mean_shape_index", "time", q.mean(axis=1), "1")
    put("sd_shape_index", "time", q.std(axis=1), "1")

    # ---------------------------------------------------------------- bonds
    if with_geometry:
        put("n_vertices", "time", n_vertices, "1")
        put("vertex_id", ("time", "vertex"), vid, "index")
        put("vertex_x", ("time", "vertex"), vx, "um")
        put("vertex_y", ("time", "vertex"), vy, "um")
        put("cell_vertices", ("time", "cell", "cell_slot"), cv, "index")
        put("cell_mode", ("time", "cell"), mode, "1")
        put("cell_polarity", ("time", "cell"), np.zeros((T, C)), "rad")
        put("wound_loop_vertex", ("time", "wound_slot"), wlv, "index")
        put("wound_loop_id", ("time", "wound_slot"), wli, "index")
        bfx = np.zeros((T, V))
        bfy = np.zeros((T, V))
        bound = np.zeros((T, V), np.int64)
        vnode = np.full((T, V), -1, np.int64)
        for f in range(T):
            kinds = {}
            for i in range(C):
                if mode[f, i] > 0:
                    for vv in loops[i]:
                        kinds.setdefault(vv, set()).add(int(mode[f, i]))
            for vv in range(nv):
                sl = slots_of[f][vv]
                ux = vx[f, sl] - cwx[f]
                uy = vy[f, sl] - cwy[f]
                rr = math.hypot(ux, uy)
                ks = kinds.get(vv, set())
                if ks == {1}:  # crawling: cells pull the substrate outward, 5 deg off radial
                    ang = math.atan2(uy, ux) + math.radians(5.0)
                elif ks == {2}:  # purse-string: tangential, 80 deg off radial
                    ang = math.atan2(uy, ux) + math.radians(80.0)
                else:
                    ang = rng.uniform(-np.pi, np.pi)
                bfx[f, sl] = 10.0 * math.cos(ang)
                bfy[f, sl] = 10.0 * math.sin(ang)
                bound[f, sl] = 1
        put("vertex_bound", ("time", "vertex"), bound, "1")
        put("vertex_node", ("time", "vertex"), vnode, "index")
        put("vertex_bond_fx", ("time", "vertex"), bfx, "nN")
        put("vertex_bond_fy", ("time", "vertex"), bfy, "nN")

    # ---------------------------------------------------------------- substrate
    ext = rad[-1] + 2
    lat = make_lattice(-ext + centre[0], ext + centre[0], -ext + centre[1], ext + centre[1],
                       math.sqrt(2.0 / (math.sqrt(3.0) * p.rho)))
    x0, y0 = lat.reference_positions()
    fixed = boundary_nodes(lat)
    sa, sb = lattice_springs(lat)
    put("node_x0", "node", x0, "um")
    put("node_y0", "node", y0, "um")
    put("node_fixed", "node", fixed.astype(np.int64), "1")
    jj, ii = np.divmod(np.arange(lat.n_nodes), lat.nx)
    put("node_lattice_i", "node", ii, "index")
    put("node_lattice_j", "node", jj, "index")
    put("spring_a", "spring", sa, "index")
    if with_geometry:  # each vertex bound to its nearest node (reference positions)
        from scipy.spatial import cKDTree

        tree = cKDTree(np.c_[x0, y0])
        ok = np.isfinite(vx)
        vn = np.full(vx.shape, -1, np.int64)
        vn[ok] = tree.query(np.c_[vx[ok], vy[ok]])[1]
        ds["vertex_node"].values[:] = vn
    put("spring_b", "spring", sb, "index")
    if displacement == "gaussian":
        displacement = gaussian_radial(tc_min=float(time[-1]) or 60.0)
    se = np.full(T, np.nan)
    if displacement is not None:
        sidx = np.arange(0, T, substrate_every)
        ux = np.zeros((sidx.size, lat.n_nodes))
        uy = np.zeros((sidx.size, lat.n_nodes))
        for n, f in enumerate(sidx):
            a, b = displacement(x0 - centre[0], y0 - centre[1], time[f])
            if clamp:
                a = np.where(fixed, 0.0, a)
                b = np.where(fixed, 0.0, b)
            ux[n], uy[n] = a, b
        for f in range(T):
            a, b = displacement(x0 - centre[0], y0 - centre[1], time[f])
            if clamp:
                a, b = np.where(fixed, 0, a), np.where(fixed, 0, b)
            se[f] = traction.strain_energy(a, b, lat, p.E_s, p.nu, p.h_s, p.grid_spacing)
        if with_substrate:
            ds.coords["substrate_time"] = ("substrate_time", time[sidx], dict(units="min"))
            put("node_ux", ("substrate_time", "node"), ux.astype(np.float32), "um")
            put("node_uy", ("substrate_time", "node"), uy.astype(np.float32), "um")
    put("substrate_strain_energy", "time", se, "nN um")
    put("substrate_spring_energy", "time", np.zeros(T), "nN um")

    # ---------------------------------------------------------------- T1 log
    ev = default_t1_events(dt_min) if t1_events == "default" else (t1_events or [])
    ev = [e for e in ev if e[0] <= time[-1]]
    put("t1_time", "t1_event", np.array([e[0] for e in ev], float), "min")
    put("t1_kind", "t1_event", np.array([e[1] for e in ev], np.int64), "1")
    put("t1_vertex_a", "t1_event", np.array([e[2] for e in ev], np.int64), "index")
    put("t1_vertex_b", "t1_event", np.array([e[3] for e in ev], np.int64), "index")
    put("t1_cells", ("t1_event", "four"), np.array([e[4] for e in ev], np.int64).reshape(-1, 4), "index")
    put("t1_count", "time", np.searchsorted(np.array([e[0] for e in ev]), time, side="right"), "1")

    closed = bool(area[-1] <= 0.01 * area[0])
    tc = float(time[-1]) if closed else np.nan
    hit5 = np.nonzero(area <= 0.05 * area[0])[0]
    ds["closure_time"] = ((), tc, dict(units="min"))
    ds["closure_time_5pct"] = ((), float(time[hit5[0]]) if hit5.size else np.nan, dict(units="min"))
    ds["initial_wound_area"] = ((), area[0], dict(units="um^2"))
    attrs = dict(params=p.to_json(), seed=seed, woundheal_version="synthetic", closed=int(closed),
                 censored=int(not closed), stop_reason="closed" if closed else "t_max",
                 n_steps=int(round(time[-1] / dt_min)), wall_time_s=0.0,
                 lattice_spacing=lat.a, lattice_nx=lat.nx, lattice_ny=lat.ny,
                 lattice_x_min=lat.x_min, lattice_y_min=lat.y_min)
    for k, val in p.to_dict().items():
        attrs[f"param_{k}"] = int(val) if isinstance(val, bool) else val
    ds.attrs.update(attrs)
    return ds


def analytic_closure_time(R0=15.0, v=14.0, frame_min=0.6, fraction=0.01):
    """First frame time with (R/R0)^2 <= fraction, R = R0 - v t (min)."""
    t_cont = (1 - math.sqrt(fraction)) * R0 / v * 60.0
    return math.ceil(t_cont / frame_min - 1e-9) * frame_min


def make_gas_trajectory(n_cells=400, n_frames=12, R=15.0, r_in=20.0, r_out=80.0, side=1.5,
                        step_um=0.3, frame_min=0.6, seed=11):
    """A "gas" of ``n_cells`` disjoint square cells (side ``side`` um) scattered uniformly over
    the annulus r_in < r < r_out around a static circular wound of radius R at the origin (a
    clockwise 48-gon owned by no cell), each cell doing an independent isotropic Gaussian random
    walk (``step_um`` per axis per frame). Cell velocities are then isotropic and mutually
    independent: G = 1/2 and C_vv(r > 0) = 0 in expectation. No substrate, no T1s; the wound
    never closes (censored, window = t_end)."""
    rng = np.random.default_rng(seed)
    p = woundheal.Params(reading="literal", R=R, N=n_cells, output_substrate=False,
                         t_max=(n_frames - 1) * frame_min).resolved()
    rr = np.sqrt(rng.uniform(r_in ** 2, r_out ** 2, n_cells))
    ph = rng.uniform(-np.pi, np.pi, n_cells)
    cx = np.empty((n_frames, n_cells))
    cy = np.empty((n_frames, n_cells))
    cx[0], cy[0] = rr * np.cos(ph), rr * np.sin(ph)
    steps = rng.normal(0.0, step_um, (2, n_frames - 1, n_cells))
    cx[1:] = cx[0] + np.cumsum(steps[0], axis=0)
    cy[1:] = cy[0] + np.cumsum(steps[1], axis=0)
    M = 48
    q = np.arange(M)
    wx = R * np.cos(-2 * np.pi * q / M)  # clockwise
    wy = R * np.sin(-2 * np.pi * q / M)
    h = side / 2
    corner = np.array([[-h, -h], [h, -h], [h, h], [-h, h]])  # CCW
    V = M + 4 * n_cells
    vx = np.empty((n_frames, V))
    vy = np.empty((n_frames, V))
    vx[:, :M], vy[:, :M] = wx, wy
    for k in range(4):
        vx[:, M + k::4] = cx + corner[k, 0]
        vy[:, M + k::4] = cy + corner[k, 1]
    cv = np.full((n_frames, n_cells, 5), -1, np.int64)
    cv[:, :, :4] = M + 4 * np.arange(n_cells)[:, None] + np.arange(4)[None, :]
    time = frame_min * np.arange(n_frames)
    area = np.full(n_frames, 0.5 * M * R * R * math.sin(2 * np.pi / M))
    ds = xr.Dataset(coords=dict(time=("time", time, dict(units="min"))))
    ds["wound_area"] = ("time", area, dict(units="um^2"))
    ds["wound_perimeter"] = ("time", np.full(n_frames, 2 * M * R * math.sin(np.pi / M)), dict(units="um"))
    ds["wound_centroid_x"] = ("time", np.zeros(n_frames), dict(units="um"))
    ds["wound_centroid_y"] = ("time", np.zeros(n_frames), dict(units="um"))
    ds["purse_string_fraction"] = ("time", np.zeros(n_frames), dict(units="1"))
    ds["vertex_id"] = (("time", "vertex"), np.broadcast_to(np.arange(V), (n_frames, V)).copy(), dict(units="index"))
    ds["vertex_x"] = (("time", "vertex"), vx, dict(units="um"))
    ds["vertex_y"] = (("time", "vertex"), vy, dict(units="um"))
    ds["cell_vertices"] = (("time", "cell", "cell_slot"), cv, dict(units="index"))
    ds["cell_mode"] = (("time", "cell"), np.zeros((n_frames, n_cells), np.int64), dict(units="1"))
    wlv = np.broadcast_to(np.arange(M), (n_frames, M)).copy()
    ds["wound_loop_vertex"] = (("time", "wound_slot"), wlv, dict(units="index"))
    ds["wound_loop_id"] = (("time", "wound_slot"), np.zeros_like(wlv), dict(units="index"))
    ds.attrs.update(params=p.to_json(), seed=seed, woundheal_version="synthetic-gas")
    return ds
