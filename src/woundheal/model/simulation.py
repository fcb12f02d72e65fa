"""The simulation loop: one wound from t = 0 to closure (or the time cap), in the Methods order
(Section 3.13):

1. adhesion update (unbinding, binding to the nearest node)
2. edge refinement (subdivide, merge)
3. T1 transitions, then removal of cells below ``extrude_area`` A0: edge extrusion of
   outer-boundary cells, absorption into a neighbour of the others
4. mode update (crawl -> purse-string at rate k_p, or the curvature rule)
5. move vertices (Eq. 2, Eq. 3) and substrate nodes
6. diffuse bulk polarities
7. record a frame every ``frame_interval`` steps; stop at closure (A04).

``simulate(params, seed)`` returns the trajectory as an ``xarray.Dataset`` (see
``docs/trajectory-format.md``). Working units um, hr, nN; the trajectory reports minutes.
"""
from __future__ import annotations

import math
import time as _time

import numpy as np
from numba import njit

from . import topology
from .adhesion import bind_all, step_probability, update_adhesions
from .energy import cell_forces_centroids, purse_string_forces
from .geometry import cell_is_simple
from .integrate import (NodeWorkspace, QuasiStaticSubstrate, stability_limits, euler_move,
                        explicit_bond_forces, rigid_bond_move_given_nodes, rigid_bond_step_ws)
from .motility import (active_forces, purse_string_edges, segment_curvatures,
                       update_modes_curvature, update_modes_stochastic, wound_segments)
from .params import Params
from .rng import (STREAM_BIND, STREAM_POLARITY, STREAM_SWITCH, STREAM_UNBIND, adhesion_uniforms,
                  normals, uniforms)
from .state import SimState
from .substrate import (RowWorkspace, boundary_nodes, crop_lattice,
                        lattice_spring_forces_rows, lattice_springs, make_lattice, spring_forces)
from .tissue import make_wounded_tissue
from .tissue_cache import cached_wounded_tissue

__all__ = ["simulate", "SimulationError", "Simulation"]


@njit(cache=True)
def _wound_loops_area(loop_v, loop_id, loop_kind, x, y):
    """Total area (um^2) of the wound loops (kind 1 of the boundary structure): minus half the
    shoelace sum over their entries, in loop order, without gathering them first."""
    a2 = 0.0
    n = loop_v.shape[0]
    for q in range(n):
        if loop_kind[loop_id[q]] != 1:
            continue
        u = loop_v[q]
        nxt = q + 1
        if nxt == n or loop_id[nxt] != loop_id[q]:
            nxt = q
            while nxt > 0 and loop_id[nxt - 1] == loop_id[q]:
                nxt -= 1
        v = loop_v[nxt]
        a2 += x[u] * y[v] - x[v] * y[u]
    return -(0.5 * a2)


@njit(cache=True)
def _count_flag(v_flag, n, value):
    c = 0
    for v in range(n):
        if v_flag[v] == value:
            c += 1
    return c


@njit(cache=True)
def _first_folded_cell(cells, cell_n, x, y):
    for i in range(cell_n.shape[0]):
        if cell_n[i] > 0 and not cell_is_simple(cells, cell_n, x, y, i):
            return i
    return -1


@njit(cache=True)
def _count_folded(cells, cell_n, x, y):
    c = 0
    for i in range(cell_n.shape[0]):
        if cell_n[i] > 0 and not cell_is_simple(cells, cell_n, x, y, i):
            c += 1
    return c


MARGIN_A07 = 30.0  # um: the substrate margin of A07, whose lattice smaller margins crop


class SimulationError(RuntimeError):
    """A run that went wrong: NaN, an inverted cell, a runaway displacement. The message names
    the step, the quantity and the parameters, and gives advice."""


@njit(cache=True)
def _open_areas(areas, cell_n):
    """The cell areas of :func:`cell_forces` (um^2) with those of extruded cells (no loop) set
    to inf, in place, so that no removal screen or inversion test sees them; returns the
    smallest area (NaN if any is NaN, as ``np.min``) and its first index, for the inversion
    test (one pass instead of np.where, min and argmin)."""
    amin = np.inf
    imin = 0
    has_nan = False
    for i in range(areas.shape[0]):
        if cell_n[i] <= 0:
            areas[i] = np.inf
        a = areas[i]
        if a != a:
            has_nan = True
        elif a < amin:
            amin = a
            imin = i
    return (np.nan if has_nan else amin), imin


@njit(cache=True)
def _adhesion_step(dyn_seed, step, alive, vid, n, x, y, rx, ry, bound, node, l0, bond_fx, bond_fy,
                   p_off, p_on, catch, catch_printed, k0, k1, f0, f1, dt, linear, bind_snap, v_flag,
                   x_min, y_min, a, nx, ny):
    """Step 1: this step's unbinding and binding draws (keyed on the persistent vertex ids) and
    :func:`woundheal.model.adhesion.update_adhesions` with them, in one call."""
    u_off, u_on = adhesion_uniforms(dyn_seed, STREAM_UNBIND, STREAM_BIND, step, alive, vid, n)
    update_adhesions(alive, n, x, y, rx, ry, bound, node, l0, bond_fx, bond_fy, u_off, u_on,
                     p_off, p_on, catch, catch_printed, k0, k1, f0, f1, dt, linear, bind_snap,
                     v_flag, x_min, y_min, a, nx, ny)


@njit(cache=True)
def _step_forces(cells, cell_n, vc, vcn, x, y, K, A0, Gamma, gamma, edge_flag, v_flag, mode,
                 gamma_ps, anchored, active, theta, bound, seg_cell, seg_start, seg_len, mu_v0,
                 f_p, wound_self_propulsion, n_vert, springs, rx, ry, nx, ny, k_s, a, fnx, fny,
                 gE, gL, gR, fx, fy):
    """The force evaluation of :meth:`Simulation.forces` in one call (each term in its own
    module; this only chains them, so a step pays one dispatch instead of six): zeroes and fills
    ``fx, fy`` (nN on vertices) with cell mechanics (Eq. 1), purse-string and, with ``active``,
    the active forces (Eq. 2, 3); with ``springs`` writes the lattice spring forces on the nodes
    to ``fnx, fny``. Returns (areas um^2, smallest open area, its cell): :func:`_open_areas`."""
    fx[:] = 0.0
    fy[:] = 0.0
    areas, cx, cy = cell_forces_centroids(cells, cell_n, x, y, K, A0, Gamma, gamma, fx, fy)
    a_min, i_min = _open_areas(areas, cell_n)
    if a_min <= 0.0:  # the caller raises; the remaining terms would be meaningless
        return areas, a_min, i_min
    pu, pv, nps = purse_string_edges(cells, cell_n, edge_flag, mode)
    if nps:
        purse_string_forces(pu, pv, nps, x, y, gamma_ps, fx, fy, anchored)
    if active:
        active_forces(cells, cell_n, vc, vcn, v_flag, mode, theta, bound, seg_cell, seg_start,
                      seg_len, cx, cy, x, y, mu_v0, f_p, wound_self_propulsion, fx, fy, n_vert)
    if springs:
        lattice_spring_forces_rows(rx, ry, nx, ny, k_s, a, fnx, fny, gE, gL, gR)
    return areas, a_min, i_min


@njit(cache=True)
def _modes_and_move(cells, cell_n, vc, vcn, edge_flag, v_flag, x, y, mode, theta, dyn_seed, step,
                    cell_ids, stochastic, p_switch, kappa_star, K, A0, Gamma, gamma, gamma_ps,
                    anchored, bound, mu_v0, f_p, wound_self_propulsion, n_vert, alive, node, l0,
                    springs, rx, ry, nx, ny, k_s, a, fnx, fny, gE, gL, gR, fx, fy, node_fixed, mu,
                    mu_s, substrate_moves, dt, bond_fx, bond_fy, slot, mark, polarity_coef,
                    max_disp):
    """Steps 4-6 of the Methods order in one call, for the usual scheme (rigid bonds, one
    relaxation pass, nothing pinned): mode update, forces (:func:`_step_forces`), the rigid-bond
    move, and with ``polarity_coef`` = sqrt(2 D_r dt) > 0 the bulk polarities' diffusion, each
    by its own module's kernel in the order :meth:`Simulation.step` takes them, so the same
    bits. Stops before the move when a cell inverted (``a_min <= 0``) and before the polarities
    when the move failed the caller's checks (``dmax`` not finite or above ``max_disp`` um), so
    the caller raises on the same state as the step-by-step path. Returns (the wound segments
    and per-cell wound length, the cell areas um^2, the smallest open area and its cell, the
    largest vertex displacement um)."""
    seg_cell, seg_start, seg_len, wlen = wound_segments(cells, cell_n, edge_flag, x, y)
    on_wound = wlen > 0
    u_mode = uniforms(dyn_seed, STREAM_SWITCH, step, cell_ids)
    if stochastic:
        update_modes_stochastic(mode, on_wound, p_switch, u_mode)
    else:
        kap = segment_curvatures(cells, cell_n, seg_cell, seg_start, seg_len, x, y)
        update_modes_curvature(mode, on_wound, seg_cell, kap, seg_len.astype(np.float64), kappa_star)
    areas, a_min, i_min = _step_forces(
        cells, cell_n, vc, vcn, x, y, K, A0, Gamma, gamma, edge_flag, v_flag, mode, gamma_ps,
        anchored, True, theta, bound, seg_cell, seg_start, seg_len, mu_v0, f_p,
        wound_self_propulsion, n_vert, springs, rx, ry, nx, ny, k_s, a, fnx, fny, gE, gL, gR, fx, fy)
    if a_min <= 0.0:
        return seg_cell, seg_start, seg_len, wlen, areas, a_min, i_min, 0.0
    if not springs:
        fnx[:] = 0.0
        fny[:] = 0.0
    dmax = max(0.0, rigid_bond_step_ws(n_vert, alive, bound, node, l0, x, y, rx, ry, fx, fy, fnx,
                                       fny, node_fixed, mu, mu_s, substrate_moves, dt, bond_fx,
                                       bond_fy, slot, mark))
    if polarity_coef > 0 and math.isfinite(dmax) and not dmax > max_disp:
        nrm = normals(dyn_seed, STREAM_POLARITY, step, theta.shape[0])
        for k in range(theta.shape[0]):
            theta[k] += polarity_coef * nrm[k]
    return seg_cell, seg_start, seg_len, wlen, areas, a_min, i_min, dmax


def setup_substrate(st: SimState, p: Params, ip: dict) -> None:
    """The spring lattice under the tissue: bounding box plus ``substrate_margin`` (A07). A
    margin below ``MARGIN_A07`` crops the A07 lattice (the same nodes, so the lattice's
    registration on the tissue does not change with the margin; docs/accuracy.md)."""
    n = st.n_vert
    x, y = st.x[:n][st.alive[:n]], st.y[:n][st.alive[:n]]
    m = p.substrate_margin
    box = (x.min(), x.max(), y.min(), y.max())
    if m >= MARGIN_A07:
        lat = make_lattice(box[0] - m, box[1] + m, box[2] - m, box[3] + m, ip["a"])
    else:
        M = MARGIN_A07
        lat = crop_lattice(make_lattice(box[0] - M, box[1] + M, box[2] - M, box[3] + M, ip["a"]),
                           box[0] - m, box[1] + m, box[2] - m, box[3] + m)
    st.lattice = lat
    st.r0x, st.r0y = lat.reference_positions()
    st.rx, st.ry = st.r0x.copy(), st.r0y.copy()
    st.node_fixed = boundary_nodes(lat)
    st.spring_a, st.spring_b = lattice_springs(lat)


class Simulation:
    """One run's loop; ``simulate`` is the usual entry point. Holds the state, the RNG and the
    parameters; ``step()`` advances by dt."""

    def __init__(self, params: Params | None = None, seed: int = 0, state: SimState | None = None,
                 require_wound: bool = True, tissue_cache=None):
        # every reading field concrete (READINGS, f_p calibrated by C03): the trajectory records
        # the values that ran
        self.p = p = (params or Params()).resolved()
        self.ip = ip = p.internal()
        self.seed = int(seed)
        self.st = None
        self._check_stability()  # before the tissue build: a step that cannot work fails at once
        # separate streams: the tissue depends only on (seed, tissue parameters), so grid cells
        # that share a seed share their initial tissue (common random numbers, A46)
        self.rng_tissue = np.random.default_rng([self.seed, 0])
        self.rng = np.random.default_rng([self.seed, 1])
        self.dyn_seed = int(self.rng.integers(0, 2**63 - 1))  # key of the counter-based draws
        t0 = _time.perf_counter()
        self.tissue_cached = False
        if state is None:
            state, self.tissue_diag, self.tissue_cached = cached_wounded_tissue(
                p, self.seed, lambda: make_wounded_tissue(p, self.rng_tissue, ip), tissue_cache)
        else:
            self.tissue_diag = {}
        self.tissue_time = _time.perf_counter() - t0
        self.st = st = state
        if st.lattice is None:
            setup_substrate(st, p, ip)
        self.substrate_moves = p.substrate == "elastic"
        self.ws = NodeWorkspace(st.rx.shape[0])  # node-sized scratch of the step, allocated once
        self.rows = RowWorkspace(st.lattice.nx)
        self._vf = (np.zeros(0), np.zeros(0))  # vertex forces of forces(), reused while the capacity holds
        # the springs of the lattice's own layout: forces by rows (lattice_spring_forces_rows)
        la, lb = lattice_springs(st.lattice)
        self.lattice_layout = bool(np.array_equal(la, st.spring_a) and np.array_equal(lb, st.spring_b))
        # steps 4-6 in one kernel call for the usual scheme; the other schemes, and a subclass
        # with its own forces() (the C03 calibration cell), step by step
        self._fused_move = (p.integrator == "rigid_bonds" and p.relax_substeps == 1
                            and p.substrate != "quasistatic" and not p.pin_outer
                            and (self.lattice_layout or not self.substrate_moves)
                            and type(self).forces is Simulation.forces)
        self._polarity_coef = math.sqrt(2.0 * ip["D_r"] * ip["dt"]) if ip["D_r"] > 0 else 0.0
        self.quasistatic = None
        if p.substrate == "quasistatic":
            if p.integrator != "rigid_bonds":
                raise ValueError("substrate='quasistatic' needs integrator='rigid_bonds'")
            self.quasistatic = QuasiStaticSubstrate(st.r0x, st.r0y, st.spring_a, st.spring_b,
                                                    ip["k_s"], st.node_fixed)
        lat = st.lattice
        bind_all(st.alive, st.n_vert, st.x, st.y, st.rx, st.ry, st.bound, st.node, st.l0,
                 lat.x_min, lat.y_min, lat.a, lat.nx, lat.ny)
        self.p_off = step_probability(p.k_off, ip["dt"], p.probability)
        self.p_on = step_probability(p.k_on, ip["dt"], p.probability)
        # switching is min(1, k_p dt) per step as S1 Fig writes it, so k_p = 1000 switches every
        # wound cell at the first update (A15)
        self.p_switch = min(1.0, p.k_p * ip["dt"])
        self.t1_events: list[tuple] = []
        # (time min, cell, area um^2, vertices deleted, absorbing cell or -1 for an edge
        # extrusion): see topology.extrude_edge_cells and topology.absorb_small_cells
        self.extrusion_events: list[tuple] = []
        self._last_areas = None
        self._cell_ids = np.arange(st.n_cells)  # cells keep their rows (extruded ones too)
        self.bs = topology.boundary(st)
        self.initial_wound_area = self.wound_area(self.bs)
        if require_wound and not self.initial_wound_area > 0:
            raise SimulationError("the initial tissue has no wound")
        self.closed = False
        self.stop_reason = ""
        # t = 0: every wound-edge cell crawls (Section 3.12 step 5)
        self.seg = wound_segments(st.cells, st.cell_n, self.bs[0], st.x, st.y)
        update_modes_stochastic(st.mode, self.seg[3] > 0, 0.0, np.ones(st.n_cells))
        self.max_disp = 0.0
        self.closure_time = math.nan
        self.closure_time_5pct = math.nan

    # ------------------------------------------------------------------ helpers
    def wound_area(self, bs) -> float:
        """Total wound area (um^2) of this step's wound loops at the current positions."""
        return float(_wound_loops_area(bs[2], bs[3], bs[4], self.st.x, self.st.y))

    def _check_stability(self) -> None:
        """Refuse a step that an explicit term cannot take (spec 3.16 item 5), naming the term
        and the largest stable dt, instead of letting the run blow up later."""
        p, ip = self.p, self.ip
        lim = stability_limits(ip, p.integrator, p.substrate, p.explicit_substeps)
        for term, (dt_max, what) in lim.items():
            if ip["dt"] < dt_max:
                continue
            s_max = dt_max * 3600.0
            if term == "bond":
                n_min = math.ceil(p.explicit_substeps * ip["dt"] / dt_max * 1.0001)
                advice = (f"With integrator = explicit the largest stable dt is {s_max:.3g} s at "
                          f"explicit_substeps = {p.explicit_substeps}; use explicit_substeps >= "
                          f"{n_min} or integrator = rigid_bonds (the k_f -> infinity limit).")
            else:
                advice = (f"The largest stable dt is {s_max:.3g} s"
                          + ("; raise mu_s or use substrate = rigid or quasistatic" if term == "substrate" else "")
                          + (f" (mobility = {p.mobility:g} divides the friction of this term: a lower "
                             f"mobility also allows a larger dt)" if p.mobility != 1.0 else "") + ".")
            raise self._error(f"dt = {p.dt} s is too large for the {what}", advice)

    def _error(self, what: str, advice: str = "") -> SimulationError:
        st, p = self.st, self.p
        diff = p.differences()
        where = f"step {st.step} (t = {st.t * 60:.2f} min" if st is not None else "set-up (step 0"
        return SimulationError(
            f"{where}, seed {self.seed}): {what}. "
            f"Parameters differing from the paper defaults: {diff or 'none'}."
            + (f" {advice}" if advice else ""))

    # ------------------------------------------------------------------ one step
    def step(self) -> None:
        st, p, ip, rng = self.st, self.p, self.ip, self.rng
        n = st.n_vert
        # 1. adhesions (draws keyed on persistent vertex ids: see woundheal.model.rng)
        lat = st.lattice
        _adhesion_step(self.dyn_seed, st.step, st.alive, st.vid, n, st.x, st.y, st.rx, st.ry,
                       st.bound, st.node, st.l0, st.bond_fx, st.bond_fy, self.p_off, self.p_on,
                       p.adhesion != "constant", p.adhesion == "catch_printed", ip["catch_k0"],
                       ip["catch_k1"], ip["catch_f0"], ip["catch_f1"], ip["dt"],
                       p.probability == "linear", p.bind_snap, self.bs[1], lat.x_min, lat.y_min,
                       lat.a, lat.nx, lat.ny)
        # 2. refinement
        # the boundary structure changes only with the topology (its loop areas are recomputed
        # from positions wherever they are used)
        n_split, n_merged, bs = topology.refine(st, ip["L_max"], ip["L_min"], ip["L_star"], self.bs,
                                                return_boundary=True)
        # 3. T1 transitions
        if p.t1:
            eu, ev, ek, ec = topology.t1_step(st, ip["L_star"], st.mode, ip["K"], ip["A0"],
                                              ip["Gamma"], ip["gamma"], ip["gamma_ps"], bs,
                                              L_new_min=ip["L_min"],
                                              no_gap_junction=p.wound_t1 == "no_gap_junction")
            if eu.size:
                tmin = st.t * 60.0
                for q in range(eu.size):
                    self.t1_events.append((tmin, int(ek[q]), int(st.vid[eu[q]]), int(st.vid[ev[q]]),
                                           tuple(int(c) for c in ec[q])))
                st.t1_total += int(eu.size)
                bs = topology.boundary(st)
        if ip["A_extrude"] > 0 and topology.may_remove(st, ip["A_extrude"], self._last_areas):
            ext = topology.extrude_edge_cells(st, bs, ip["A_extrude"], self._last_areas)
            if ext:
                for (c, a, nv, nb) in ext:
                    self.extrusion_events.append((st.t * 60.0, c, a, nv, -1))
                bs = topology.boundary(st)
            # what extrusion cannot remove (interior and wound cells, pinches) is absorbed
            absd = topology.absorb_small_cells(st, ip["A_extrude"], self._last_areas, bs=bs)
            if absd:
                for (c, a, nv, j) in absd:
                    self.extrusion_events.append((st.t * 60.0, c, a, nv, j))
                bs = topology.boundary(st)
        self.bs = bs
        edge_flag, v_flag = bs[0], bs[1]
        if self._fused_move:
            self._modes_and_move(bs)
            st.t += ip["dt"]
            st.step += 1
            return
        # 4. modes
        seg_cell, seg_start, seg_len, wlen = wound_segments(st.cells, st.cell_n, edge_flag, st.x, st.y)
        on_wound = wlen > 0
        u_mode = uniforms(self.dyn_seed, STREAM_SWITCH, st.step, self._cell_ids)
        if p.switching == "stochastic":
            update_modes_stochastic(st.mode, on_wound, self.p_switch, u_mode)
        else:
            kap = segment_curvatures(st.cells, st.cell_n, seg_cell, seg_start, seg_len, st.x, st.y)
            update_modes_curvature(st.mode, on_wound, seg_cell, kap, seg_len.astype(np.float64),
                                   ip["kappa_star"])
        self.seg = (seg_cell, seg_start, seg_len, wlen)
        # 5. move
        if p.pin_outer:
            outer = np.flatnonzero(v_flag[:st.n_vert] == 2)
            st.bound[outer] = 0
            st.node[outer] = -1
            keep_x, keep_y = st.x[outer].copy(), st.y[outer].copy()
        if self.quasistatic is not None:
            fx, fy, _, _ = self.forces(bs, self.seg)
            Vx, Vy = self.quasistatic.velocities(st.n_vert, st.alive, st.bound, st.node, st.l0,
                                                 st.x, st.y, st.rx, st.ry, fx, fy, ip["mu"],
                                                 ip["dt"], st.r0x, st.r0y)
            dmax = rigid_bond_move_given_nodes(st.n_vert, st.alive, st.bound, st.node, st.l0,
                                               st.x, st.y, st.rx, st.ry, fx, fy, Vx, Vy, ip["mu"],
                                               ip["dt"], st.bond_fx, st.bond_fy)
        elif p.integrator == "rigid_bonds":
            # relax_substeps > 1 is the alternative to the mobility factor: further gradient steps
            # of the conservative forces alone within the step (S1 Fig step 4, "minimize
            # mechanical energy"), topology and modes held; the active forces advance once
            dmax = 0.0
            for k in range(p.relax_substeps):
                fx, fy, fnx, fny = self.forces(bs, self.seg, active=k == 0)
                w = self.ws
                dmax = max(dmax, rigid_bond_step_ws(
                    st.n_vert, st.alive, st.bound, st.node, st.l0, st.x, st.y, st.rx, st.ry, fx, fy,
                    fnx, fny, st.node_fixed, ip["mu"], ip["mu_s"], self.substrate_moves, ip["dt"],
                    st.bond_fx, st.bond_fy, w.slot, w.mark))
        else:
            dmax = self._explicit_substeps(bs)
        if p.pin_outer:
            st.x[outer] = keep_x
            st.y[outer] = keep_y
        self._check_move(dmax)
        # 6. polarity diffusion
        if ip["D_r"] > 0:
            st.theta += self._polarity_coef * normals(self.dyn_seed, STREAM_POLARITY, st.step,
                                                      st.n_cells)
        st.t += ip["dt"]
        st.step += 1

    def _check_move(self, dmax) -> None:
        """Stop the run, naming the step and the cure, when the move went non-finite or too far."""
        p, ip = self.p, self.ip
        self.max_disp = dmax
        if not math.isfinite(dmax):
            raise self._error("a vertex position became NaN or infinite",
                              "Reduce dt or check the parameters for extreme values.")
        if dmax > ip["max_step_displacement"]:
            raise self._error(
                f"a vertex moved {dmax:.3g} um in one step (limit max_step_displacement = "
                f"{ip['max_step_displacement']} um)",
                f"dt = {p.dt} s is too large for these forces; try dt <= "
                f"{0.5 * p.dt * ip['max_step_displacement'] / dmax:.3g} s (half the step at which "
                f"this displacement would just reach the limit: forces grow as the mesh deforms).")

    def _modes_and_move(self, bs) -> None:
        """Steps 4-6 by :func:`_modes_and_move` (one kernel call): the same state as the
        step-by-step path, and the same errors."""
        st, p, ip = self.st, self.p, self.ip
        fx, fy = self._vertex_forces()
        w, rw, lat = self.ws, self.rows, st.lattice
        seg_cell, seg_start, seg_len, wlen, areas, a_min, i, dmax = _modes_and_move(
            st.cells, st.cell_n, st.vc, st.vcn, bs[0], bs[1], st.x, st.y, st.mode, st.theta,
            self.dyn_seed, st.step, self._cell_ids, p.switching == "stochastic", self.p_switch,
            ip["kappa_star"], ip["K"], ip["A0"], ip["Gamma"], ip["gamma"], ip["gamma_ps"],
            p.cable_ends == "anchored", st.bound, ip["mu"] * ip["v0"], ip["f_p"],
            p.wound_self_propulsion, st.n_vert, st.alive, st.node, st.l0, self.substrate_moves,
            st.rx, st.ry, lat.nx, lat.ny, ip["k_s"], ip["a"], w.fnx, w.fny, rw.gE, rw.gL, rw.gR,
            fx, fy, st.node_fixed, ip["mu"], ip["mu_s"], self.substrate_moves, ip["dt"],
            st.bond_fx, st.bond_fy, w.slot, w.mark, self._polarity_coef,
            ip["max_step_displacement"])
        self.seg = (seg_cell, seg_start, seg_len, wlen)
        self._last_areas = areas
        if a_min <= 0.0:
            self._inverted(areas, i)
        self._check_move(dmax)

    def n_folded_cells(self) -> int:
        """Cells whose polygon crosses itself (positive area). The dynamics can fold a cell
        locally (a junction pulled into a spike across its own 2-valent neighbour); the paper's
        model has no rule against it, so it is counted per frame rather than stopped. Topology
        changes never create one (T1s that would are rejected; tested)."""
        st = self.st
        return int(_count_folded(st.cells, st.cell_n, st.x, st.y))

    def _vertex_forces(self):
        """The vertex-force workspace (nN), reallocated only when the vertex arrays grew."""
        cap = self.st.capacity
        if self._vf[0].shape[0] != cap:
            self._vf = (np.zeros(cap), np.zeros(cap))
        return self._vf

    def forces(self, bs, seg, active=True):
        """Non-bond forces on vertices (cells, purse-string, and with ``active`` protrusion and
        self-propulsion) and spring forces on nodes (nN). The returned arrays are the step's
        workspace, overwritten by the next call."""
        st, p, ip = self.st, self.p, self.ip
        fx, fy = self._vertex_forces()
        fnx, fny = self.ws.fnx, self.ws.fny
        edge_flag, v_flag = bs[0], bs[1]
        seg_cell, seg_start, seg_len, _ = seg
        lat = st.lattice
        rw = self.rows
        rows = self.substrate_moves and self.lattice_layout
        areas, a_min, i = _step_forces(
            st.cells, st.cell_n, st.vc, st.vcn, st.x, st.y, ip["K"], ip["A0"], ip["Gamma"],
            ip["gamma"], edge_flag, v_flag, st.mode, ip["gamma_ps"], p.cable_ends == "anchored",
            active, st.theta, st.bound, seg_cell, seg_start, seg_len, ip["mu"] * ip["v0"],
            ip["f_p"], p.wound_self_propulsion, st.n_vert, rows, st.rx, st.ry, lat.nx, lat.ny,
            ip["k_s"], ip["a"], fnx, fny, rw.gE, rw.gL, rw.gR, fx, fy)
        self._last_areas = areas  # extruded cells have no loop: area inf
        if a_min <= 0.0:
            self._inverted(areas, i)
        if not rows:
            fnx.fill(0.0)
            fny.fill(0.0)
            if self.substrate_moves:
                spring_forces(st.rx, st.ry, st.spring_a, st.spring_b, ip["k_s"], ip["a"], fnx, fny)
        return fx, fy, fnx, fny

    def _inverted(self, areas, i):
        raise self._error(f"cell {i} inverted (area {areas[i]:.3g} um^2)",
                          "Cells collapse when forces outrun the time step: reduce dt, or "
                          "check gamma_ps, f_p and K. (Cells below extrude_area A0 are extruded "
                          "or absorbed by a neighbour; this one went from above the threshold "
                          "to zero in one step, no neighbour could absorb it, or "
                          "extrude_area = 0.)")

    def _explicit_substeps(self, bs) -> float:
        st, ip = self.st, self.ip
        n_sub = self.p.explicit_substeps
        h = ip["dt"] / n_sub
        x0 = st.x.copy()
        y0 = st.y.copy()
        for _ in range(n_sub):
            fx, fy, fnx, fny = self.forces(bs, self.seg)
            explicit_bond_forces(st.n_vert, st.alive, st.bound, st.node, st.l0, st.x, st.y, st.rx,
                                 st.ry, ip["k_f"], fx, fy, fnx, fny, st.bond_fx, st.bond_fy)
            d = euler_move(st.n_vert, st.alive, st.x, st.y, fx, fy, ip["mu"], h, st.rx, st.ry,
                           fnx, fny, st.node_fixed, ip["mu_s"], self.substrate_moves)
            if not np.isfinite(d):
                return np.inf
        n = st.n_vert
        live = st.alive[:n]
        disp = np.hypot(st.x[:n] - x0[:n], st.y[:n] - y0[:n])[live]
        return float(disp.max()) if disp.size else 0.0

    # ------------------------------------------------------------------ run
    def run(self, recorder=None, progress=None):
        """Step until closure or t_max; ``recorder.record(sim)`` is called every frame."""
        p, ip = self.p, self.ip
        n_max = int(math.ceil(ip["t_max"] / ip["dt"] - 1e-9))
        A0w = self.initial_wound_area
        t5 = math.nan
        tc = math.nan
        if recorder is not None:
            recorder.record(self)
        for s in range(n_max):
            self.step()
            A = self.wound_area(self.bs)
            n_wound_v = int(_count_flag(self.bs[1], self.st.n_vert, 1))
            if math.isnan(t5) and A <= 0.05 * A0w:
                t5 = self.st.t * 60.0
            done = A <= p.closure_fraction * A0w or n_wound_v <= 3
            if recorder is not None and (self.st.step % p.frame_interval == 0 or done):
                recorder.record(self)
            if progress is not None:
                progress(self.st.step, n_max, A / A0w)
            if done:
                tc = self.st.t * 60.0
                if math.isnan(t5):
                    t5 = tc
                self.closed = True
                self.stop_reason = ("area below closure_fraction" if A <= p.closure_fraction * A0w
                                    else "wound polygon down to 3 vertices")
                break
        else:
            self.stop_reason = "t_max reached (censored)"
            if recorder is not None and self.st.step % p.frame_interval != 0:
                recorder.record(self)  # the last frame is at t_max, as the format promises
        self.closure_time = tc
        self.closure_time_5pct = t5
        return self


def simulate(params: Params | None = None, seed: int = 0, progress=None, tissue_cache=None):
    """Simulate one wound to closure; returns the trajectory ``xarray.Dataset``.

    ``progress(step, n_max, area_fraction)`` is called after every step when given.
    ``tissue_cache``: a folder of initial tissues (``woundheal.model.tissue_cache``; bit-identical
    results, 3-4 s saved per run that shares its tissue with an earlier one); None: build.
    """
    from .trajectory import Recorder

    t0 = _time.perf_counter()
    sim = Simulation(params, seed, tissue_cache=tissue_cache)
    rec = Recorder(sim)
    sim.run(rec, progress)
    return rec.to_dataset(sim, wall_time=_time.perf_counter() - t0)
