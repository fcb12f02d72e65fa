"""The mechanical time step and its treatment of the stiff adhesion springs (Section 3.16 item 5,
A03).

With the paper's k_f = 4e5 nN/um, mu = 20 nN hr/um and dt = 3.6 s, dt k_f / mu = 20 (40 with
node friction): explicit Euler diverges. The default scheme, ``rigid_bonds``, takes the
k_f -> infinity limit of the paper's bond energy (k_f/2)(|x - r| - l0)^2 exactly: a bond is a rod
of length l0 pivoting at its node. With n the unit bond vector and P = n n^T (P = I for l0 = 0),
the over-damped balance of a node j and the vertices bound to it is

    mu v_a = F_a + lambda_a n_a,       mu_s V_j = F_j - sum_a lambda_a n_a,
    (v_a - V_j) . n_a = 0

which gives the 2 x 2 solve per node

    (mu_s I + mu sum_a P_a) V_j = F_j + sum_a P_a F_a,
    v_a = P_a V_j + (I - P_a) F_a / mu,

and the force the bond exerts on the node (the traction source) P_a (F_a - mu V_j). Positions
then advance by Euler and each bound vertex is projected back to distance l0 from its node.
Every remaining term is far inside its explicit stability limit at dt = 3.6 s (spec 3.16 item 5).

``explicit`` integrates the finite-k_f springs with plain Euler sub-steps (the reference used to
validate ``rigid_bonds``; dt_sub = dt/40 = 0.09 s is stable).

Units: um, hr, nN; friction in nN hr/um.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .substrate import linear_stiffness

__all__ = ["stability_limits", "rigid_bond_step", "explicit_bond_forces", "euler_move", "L0_PIN", "QuasiStaticSubstrate",
           "rigid_bond_move_given_nodes", "rigid_bond_step_ws", "NodeWorkspace"]

L0_PIN = 1e-9  # um: a bond shorter than this pins the vertex to the node (no pivot direction)


@njit(cache=True)
def rigid_bond_step(n_vert, alive, bound, node, l0, x, y, rx, ry, fx, fy, fnx, fny, node_fixed,
                    mu, mu_s, substrate_moves, dt, bond_fx, bond_fy):
    """Advance vertices and substrate nodes by one step with rigid bonds.

    ``fx, fy``: all non-bond forces on vertices; ``fnx, fny``: spring forces on nodes (nN).
    ``substrate_moves`` False gives the rigid substrate (nodes fixed). Updates positions in
    place, writes the bond forces on the nodes, and returns the largest vertex displacement (um).
    """
    nn = rx.shape[0]
    m11 = np.full(nn, mu_s)
    m12 = np.zeros(nn)
    m22 = np.full(nn, mu_s)
    b1 = fnx.copy()
    b2 = fny.copy()
    ux, uy = _bond_directions(n_vert, alive, bound, node, l0, x, y, rx, ry)
    _blocks(n_vert, alive, bound, node, l0, ux, uy, fx, fy, mu, m11, m12, m22, b1, b2)
    Vx = np.zeros(nn)
    Vy = np.zeros(nn)
    if substrate_moves:
        _solve_blocks(m11, m12, m22, b1, b2, node_fixed, Vx, Vy)
    return rigid_bond_move_given_nodes(n_vert, alive, bound, node, l0, x, y, rx, ry, fx, fy, Vx,
                                       Vy, mu, dt, bond_fx, bond_fy)


class NodeWorkspace:
    """Node-sized scratch of :func:`rigid_bond_step_ws`, allocated once per lattice (a step then
    allocates nothing node-sized): ``slot`` (-1 between steps) maps a node that carries a bond
    to its row in the step's compact block arrays, ``mark`` (False between steps) flags the same
    nodes for the free-node sweep; the kernel restores both. ``fnx, fny``: the spring forces on
    the nodes (nN), reused by every step."""

    def __init__(self, n_nodes: int):
        self.slot = np.full(n_nodes, -1, np.int32)
        self.mark = np.zeros(n_nodes, np.bool_)
        self.fnx = np.zeros(n_nodes)
        self.fny = np.zeros(n_nodes)


@njit(cache=True)
def rigid_bond_step_ws(n_vert, alive, bound, node, l0, x, y, rx, ry, fx, fy, fnx, fny, node_fixed,
                       mu, mu_s, substrate_moves, dt, bond_fx, bond_fy, slot, mark):
    """:func:`rigid_bond_step` without node-sized temporaries, bit for bit the same arithmetic:
    the 2 x 2 blocks live in arrays with one row per node that carries a bond (numbered in
    the order the vertices first reach them, ``slot``), every other node takes the same
    expression with the blocks' initial values (mu_s I, b = F_j), and a fixed substrate skips
    the node update. The compact rows keep the per-vertex loops off the node-sized arrays: on a
    large lattice (10,000 cells, 828,000 nodes) each of their scattered reads would miss the
    cache. ``slot`` (int32, all -1) and ``mark`` (all False) are restored on return."""
    # a row per node that carries a bond, with the blocks' initial values; vs[v] is the row of
    # bound vertex v's node (the accumulation below is rigid_bond_step's, in vertex order)
    touched = np.empty(n_vert, np.int64)
    vs = np.empty(n_vert, np.int64)
    nt = 0
    for v in range(n_vert):
        if not alive[v] or bound[v] == 0:
            continue
        j = node[v]
        s = slot[j]
        if s < 0:
            s = nt
            slot[j] = s
            mark[j] = True
            touched[nt] = j
            nt += 1
        vs[v] = s
    m11 = np.full(nt, mu_s)
    m12 = np.zeros(nt)
    m22 = np.full(nt, mu_s)
    b1 = np.empty(nt)
    b2 = np.empty(nt)
    for t in range(nt):
        b1[t] = fnx[touched[t]]
        b2[t] = fny[touched[t]]
    ux, uy = _bond_directions(n_vert, alive, bound, node, l0, x, y, rx, ry)
    _blocks(n_vert, alive, bound, vs, l0, ux, uy, fx, fy, mu, m11, m12, m22, b1, b2)
    Vx = np.zeros(nt)
    Vy = np.zeros(nt)
    if substrate_moves:
        _solve_blocks(m11, m12, m22, b1, b2, node_fixed[touched[:nt]], Vx, Vy)
    # vertices (rows through vs)
    dmax = _move_vertices(n_vert, alive, bound, vs, l0, x, y, ux, uy, fx, fy, Vx, Vy, mu, dt,
                          bond_fx, bond_fy)
    # nodes: an unbonded free node solves (mu_s I) V = F_j, written as the 2 x 2 solve above
    if substrate_moves:
        z = 0.0
        det0 = mu_s * mu_s - z * z
        if not det0 <= 0.0:
            _sweep_free_nodes(rx, ry, fnx, fny, node_fixed, mark, mu_s, z, det0, dt)
        for t in range(nt):
            j = touched[t]
            rx[j] += Vx[t] * dt
            ry[j] += Vy[t] * dt
    for t in range(nt):
        j = touched[t]
        mark[j] = False
        slot[j] = -1
    _project_onto_rods(n_vert, alive, bound, node, l0, x, y, rx, ry)
    return dmax


@njit(cache=True)
def _solve_blocks(m11, m12, m22, b1, b2, fixed, Vx, Vy):
    """Node velocities V (um/hr) from the 2 x 2 blocks (mu_s I + mu sum_a P_a) V = b, one per
    row; rows that are ``fixed`` or whose determinant is not positive keep the zero in Vx, Vy.
    One solve for the reference and the compact kernel, so both take the same bits."""
    for r in range(m11.shape[0]):
        if fixed[r]:
            continue
        det = m11[r] * m22[r] - m12[r] * m12[r]
        if not det <= 0.0:
            Vx[r] = (m22[r] * b1[r] - m12[r] * b2[r]) / det
            Vy[r] = (m11[r] * b2[r] - m12[r] * b1[r]) / det


@njit(cache=True)
def _sweep_free_nodes(rx, ry, fnx, fny, node_fixed, mark, mu_s, z, det0, dt):
    """Move every node that is neither fixed nor carries a bond (``mark``) by its velocity
    (mu_s I) V = F_j over ``dt`` (hr; positions um, forces nN), written as the 2 x 2 solve of
    a bonded node with off-diagonal ``z`` = 0 and ``det0`` = mu_s^2: the same operations as
    that solve, so the same bits (0 * F is not dropped: it turns an infinite F into NaN and
    -0.0 into +0.0 as the solve does). Every node computes the update and keeps the old
    position where it must not move: a select rather than a branch, so the loop vectorises
    (its divisions are most of the substrate's node update)."""
    for j in range(rx.shape[0]):
        vxj = (mu_s * fnx[j] - z * fny[j]) / det0
        vyj = (mu_s * fny[j] - z * fnx[j]) / det0
        new_x = rx[j] + vxj * dt
        new_y = ry[j] + vyj * dt
        keep = node_fixed[j] | mark[j]
        rx[j] = rx[j] if keep else new_x
        ry[j] = ry[j] if keep else new_y


@njit(cache=True)
def _bond_directions(n_vert, alive, bound, node, l0, x, y, rx, ry):
    """Unit vectors node -> vertex (the rods' directions before the move) of the live, bound
    vertices with ``l0 > L0_PIN``. Entries of other vertices are left unset (``np.empty``): the
    callers read only those the same conditions select."""
    ux = np.empty(n_vert)
    uy = np.empty(n_vert)
    for v in range(n_vert):
        if not alive[v] or bound[v] == 0 or not l0[v] > L0_PIN:
            continue
        j = node[v]
        dx = x[v] - rx[j]
        dy = y[v] - ry[j]
        d = math.sqrt(dx * dx + dy * dy)
        ux[v] = dx / d
        uy[v] = dy / d
    return ux, uy


@njit(cache=True)
def _blocks(n_vert, alive, bound, node, l0, ux, uy, fx, fy, mu, m11, m12, m22, b1, b2):
    for v in range(n_vert):
        if not alive[v] or bound[v] == 0:
            continue
        j = node[v]
        if l0[v] > L0_PIN:
            nx_ = ux[v]
            ny_ = uy[v]
            fn = fx[v] * nx_ + fy[v] * ny_
            m11[j] += mu * nx_ * nx_
            m12[j] += mu * nx_ * ny_
            m22[j] += mu * ny_ * ny_
            b1[j] += fn * nx_
            b2[j] += fn * ny_
        else:
            m11[j] += mu
            m22[j] += mu
            b1[j] += fx[v]
            b2[j] += fy[v]


@njit(cache=True)
def _block_matvec(m11, m12, m22, v):
    n = m11.shape[0]
    out = np.empty(2 * n)
    for j in range(n):
        out[2 * j] = m11[j] * v[2 * j] + m12[j] * v[2 * j + 1]
        out[2 * j + 1] = m12[j] * v[2 * j] + m22[j] * v[2 * j + 1]
    return out


class QuasiStaticSubstrate:
    """Quasi-static substrate (A02 variant): nodes carry no friction, so each step solves

        (M + dt K) V = -K u + b,

    for the node velocities V, where K is the linear stiffness of the spring lattice (small
    strain, assembled once), u the node displacements, M = mu sum_a P_a the friction of the
    vertices bound to each node and b = sum_a P_a F_a their loads. Nodes without bonds are then in
    equilibrium to first order in dt. Solved by conjugate gradients, warm-started from the
    previous step's V. Units: nN, um, hr."""

    def __init__(self, r0x, r0y, sa, sb, k_s, fixed):
        n = r0x.size
        K = linear_stiffness(r0x, r0y, sa, sb, k_s)
        free = np.repeat(~np.asarray(fixed, bool), 2)
        self.free = free
        self.K = K
        self.Kff = K[free][:, free].tocsr()
        self.V = np.zeros(int(free.sum()))
        self.n = n
        self.kdiag = self.Kff.diagonal()

    def spring_forces(self, rx, ry, r0x, r0y):
        u = np.empty(2 * self.n)
        u[0::2] = rx - r0x
        u[1::2] = ry - r0y
        f = -(self.K @ u)
        return f[0::2].copy(), f[1::2].copy()

    def velocities(self, n_vert, alive, bound, node, l0, x, y, rx, ry, fx, fy, mu, dt, r0x, r0y,
                   rtol=1e-8):
        from scipy.sparse.linalg import LinearOperator, cg

        n = self.n
        m11 = np.zeros(n)
        m12 = np.zeros(n)
        m22 = np.zeros(n)
        b1 = np.zeros(n)
        b2 = np.zeros(n)
        ux, uy = _bond_directions(n_vert, alive, bound, node, l0, x, y, rx, ry)
        _blocks(n_vert, alive, bound, node, l0, ux, uy, fx, fy, mu, m11, m12, m22, b1, b2)
        fsx, fsy = self.spring_forces(rx, ry, r0x, r0y)
        rhs = np.empty(2 * n)
        rhs[0::2] = fsx + b1
        rhs[1::2] = fsy + b2
        free = self.free
        Kff = self.Kff
        mdiag = np.empty(2 * n)
        mdiag[0::2] = m11
        mdiag[1::2] = m22

        def mv(v):
            full = np.zeros(2 * n)
            full[free] = v
            return _block_matvec(m11, m12, m22, full)[free] + dt * (Kff @ v)

        A = LinearOperator((free.sum(), free.sum()), matvec=mv, dtype=float)
        pre = 1.0 / (mdiag[free] + dt * self.kdiag)
        P = LinearOperator(A.shape, matvec=lambda v: pre * v, dtype=float)
        V, info = cg(A, rhs[free], x0=self.V, rtol=rtol, maxiter=2000, M=P)
        if info != 0:
            raise RuntimeError(f"quasi-static substrate solve did not converge (info={info})")
        self.V = V
        full = np.zeros(2 * n)
        full[free] = V
        return full[0::2].copy(), full[1::2].copy()


@njit(cache=True)
def _move_vertices(n_vert, alive, bound, node, l0, x, y, ux, uy, fx, fy, Vx, Vy, mu, dt, bond_fx,
                   bond_fy):
    """Move the vertices for given node velocities V: a bound vertex takes P V + (I - P) F / mu
    (P the projection on its rod; a pinned rod, P = I), an unbound one F / mu; the bond force on
    the node P (F - mu V) is recorded. Returns the largest vertex displacement (um), inf on NaN."""
    dmax = 0.0
    for v in range(n_vert):
        if not alive[v]:
            continue
        if bound[v] == 0:
            vx = fx[v] / mu
            vy = fy[v] / mu
        else:
            j = node[v]
            if l0[v] > L0_PIN:
                nx_ = ux[v]
                ny_ = uy[v]
                vn = Vx[j] * nx_ + Vy[j] * ny_
                fn = fx[v] * nx_ + fy[v] * ny_
                vx = vn * nx_ + (fx[v] - fn * nx_) / mu
                vy = vn * ny_ + (fy[v] - fn * ny_) / mu
                bn = fn - mu * vn
                bond_fx[v] = bn * nx_
                bond_fy[v] = bn * ny_
            else:
                vx = Vx[j]
                vy = Vy[j]
                bond_fx[v] = fx[v] - mu * Vx[j]
                bond_fy[v] = fy[v] - mu * Vy[j]
        x[v] += vx * dt
        y[v] += vy * dt
        dd = math.sqrt(vx * vx + vy * vy) * dt
        if dd > dmax or dd != dd:
            dmax = dd if dd == dd else np.inf
    return dmax


@njit(cache=True)
def _project_onto_rods(n_vert, alive, bound, node, l0, x, y, rx, ry):
    """Put every bound vertex back at its rod length l0 from its (moved) node."""
    for v in range(n_vert):
        if not alive[v] or bound[v] == 0:
            continue
        j = node[v]
        if l0[v] > L0_PIN:
            dx = x[v] - rx[j]
            dy = y[v] - ry[j]
            d = math.sqrt(dx * dx + dy * dy)
            if d > 0.0:
                x[v] = rx[j] + l0[v] * dx / d
                y[v] = ry[j] + l0[v] * dy / d
        else:
            x[v] = rx[j]
            y[v] = ry[j]


@njit(cache=True)
def rigid_bond_move_given_nodes(n_vert, alive, bound, node, l0, x, y, rx, ry, fx, fy, Vx, Vy, mu,
                                dt, bond_fx, bond_fy):
    """Vertex update of the rigid-bond scheme for given node velocities (shared by the elastic
    and quasi-static substrates): bound vertices take P V + (I - P) F / mu, unbound F / mu; the
    bond force on the node P (F - mu V) is recorded; nodes and vertices move and bound vertices
    are projected back onto their rods. Returns the largest vertex displacement (um)."""
    ux, uy = _bond_directions(n_vert, alive, bound, node, l0, x, y, rx, ry)
    dmax = _move_vertices(n_vert, alive, bound, node, l0, x, y, ux, uy, fx, fy, Vx, Vy, mu, dt,
                          bond_fx, bond_fy)
    for j in range(rx.shape[0]):
        rx[j] += Vx[j] * dt
        ry[j] += Vy[j] * dt
    _project_onto_rods(n_vert, alive, bound, node, l0, x, y, rx, ry)
    return dmax


@njit(cache=True)
def explicit_bond_forces(n_vert, alive, bound, node, l0, x, y, rx, ry, k_f, fx, fy, fnx, fny,
                         bond_fx, bond_fy):
    """Add the finite-stiffness bond forces: -k_f (l - l0) d/l on the vertex, the opposite on the
    node (recorded in ``bond_fx, bond_fy``)."""
    for v in range(n_vert):
        if not alive[v] or bound[v] == 0:
            continue
        j = node[v]
        dx = x[v] - rx[j]
        dy = y[v] - ry[j]
        l = math.sqrt(dx * dx + dy * dy)
        if l > 0.0:
            c = k_f * (l - l0[v]) / l
            gx = c * dx
            gy = c * dy
        else:
            gx = 0.0
            gy = 0.0
        fx[v] -= gx
        fy[v] -= gy
        fnx[j] += gx
        fny[j] += gy
        bond_fx[v] = gx
        bond_fy[v] = gy


@njit(cache=True)
def euler_move(n_vert, alive, x, y, fx, fy, mu, dt, rx, ry, fnx, fny, node_fixed, mu_s,
               substrate_moves):
    """Plain explicit Euler for vertices and nodes; returns the largest vertex displacement."""
    dmax = 0.0
    for v in range(n_vert):
        if not alive[v]:
            continue
        dx = fx[v] / mu * dt
        dy = fy[v] / mu * dt
        x[v] += dx
        y[v] += dy
        dd = math.sqrt(dx * dx + dy * dy)
        if dd > dmax or dd != dd:
            dmax = dd if dd == dd else np.inf
    if substrate_moves:
        for j in range(rx.shape[0]):
            if not node_fixed[j]:
                rx[j] += fnx[j] / mu_s * dt
                ry[j] += fny[j] / mu_s * dt
    return dmax


def stability_limits(ip: dict, integrator: str, substrate: str, substeps: int = 1) -> dict:
    """Largest stable explicit step (hr) of each stiff linear term, from its relaxation rate
    (explicit Euler on x' = -r x is stable for dt r < 2). Terms:

    - ``bond``: the adhesion spring of the explicit integrator, rate k_f (1/mu + 1/mu_s) (1/mu
      on a fixed substrate), per sub-step; absent under ``rigid_bonds`` (solved exactly);
    - ``substrate``: an unbound node of the elastic lattice, rate <= 6 k_s / mu_s (Gershgorin
      bound of the triangular lattice's stiffness, so the limit is conservative);
    - ``cortex``: the stiffest cell term, rate ~ 2 (Gamma + 2 K A0) / mu (edge tension and area
      stiffness on a vertex; a generous bound).

    Returns ``{term: (dt_max_hr, description)}``; the caller compares dt (per sub-step for the
    bonds) with each."""
    mu, mu_s = ip["mu"], ip["mu_s"]
    out = {}
    if integrator == "explicit":
        r = ip["k_f"] * (1.0 / mu + (1.0 / mu_s if substrate == "elastic" else 0.0))
        out["bond"] = (2.0 / r * max(substeps, 1),
                       f"adhesion springs k_f = {ip['k_f']:.3g} nN/um with mu = {mu * 3600:.3g} and "
                       f"mu_s = {mu_s * 3600:.3g} nN s/um (explicit sub-steps)")
    if substrate == "elastic":
        out["substrate"] = (2.0 * mu_s / (6.0 * ip["k_s"]),
                            f"substrate springs k_s = {ip['k_s']:.3g} nN/um against node friction "
                            f"mu_s = {mu_s * 3600:.3g} nN s/um")
    out["cortex"] = (2.0 * mu / (2.0 * (ip["Gamma"] + 2.0 * ip["K"] * ip["A0"])),
                     f"cell mechanics Gamma = {ip['Gamma']:.3g} nN/um, K = {ip['K']:.3g} nN/um^3 "
                     f"against mu = {mu * 3600:.3g} nN s/um")
    return out
