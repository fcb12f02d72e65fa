"""Focal adhesions: binding to the nearest substrate node, unbinding at k_off (constant or catch
bond), and the bond bookkeeping (Section 3.6, 3.10; A15, A21-A24).

A bond joins vertex alpha to node j with rest length l0 = |x - r_j| at binding. Its energy is
(k_f/2)(|x - r_j| - l0)^2. With the default ``rigid_bonds`` integrator k_f -> infinity and the
bond is a rod of length l0 pivoting freely at the node (A03a); the bond tension is then the
constraint force, recorded by the integrator in ``bond_fx, bond_fy`` (force on the node).
Rates in 1/hr, forces in nN.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .substrate import nearest_node_lattice

__all__ = ["catch_bond_koff", "update_adhesions", "bond_energy", "step_probability"]


def step_probability(rate: float, dt: float, form: str) -> float:
    """Per-step event probability for a rate (1/hr) and step dt (hr): 1 - exp(-k dt) or k dt."""
    if form == "linear":
        return min(1.0, rate * dt)
    return 1.0 - math.exp(-rate * dt)


@njit(cache=True)
def catch_bond_koff(f, k0, k1, f0, f1, printed):
    """Unbinding rate (1/hr) at bond tension f (nN): k0 exp(-f/f0) + k1 exp(+f/f1) (slip-signed,
    A21), or with both exponents negative as printed in the Methods when ``printed``."""
    if printed:
        return k0 * math.exp(-f / f0) + k1 * math.exp(-f / f1)
    e = f / f1
    if e > 700.0:
        e = 700.0
    return k0 * math.exp(-f / f0) + k1 * math.exp(e)


@njit(cache=True)
def update_adhesions(alive, n_vert, x, y, rx, ry, bound, node, l0, bond_fx, bond_fy, u_off, u_on,
                     p_off, p_on, catch, printed, k0, k1, f0, f1, dt, linear, snap, v_flag,
                     lx0, ly0, la, lnx, lny):
    """One adhesion update (step 1 of Section 3.13).

    Bound vertices unbind with probability ``p_off`` (or the catch-bond rate at their current
    tension); unbound vertices bind with probability ``p_on`` to the node nearest to them now,
    storing l0 = current distance (A22). With ``snap``, binding wound vertices move onto the node
    (l0 = 0; A22 variant). Uses one pre-drawn uniform per vertex for each event.
    Returns (n_unbound_events, n_bound_events).
    """
    n_off = 0
    n_on = 0
    for v in range(n_vert):
        if not alive[v]:
            continue
        if bound[v] == 1:
            p = p_off
            if catch:
                f = math.hypot(bond_fx[v], bond_fy[v])
                k = catch_bond_koff(f, k0, k1, f0, f1, printed)
                p = min(1.0, k * dt) if linear else 1.0 - math.exp(-k * dt)
            if u_off[v] < p:
                bound[v] = 0
                node[v] = -1
                bond_fx[v] = 0.0
                bond_fy[v] = 0.0
                n_off += 1
        else:
            if u_on[v] < p_on:
                j = nearest_node_lattice(x[v], y[v], rx, ry, lx0, ly0, la, lnx, lny)
                bound[v] = 1
                node[v] = j
                if snap and v_flag[v] == 1:
                    x[v] = rx[j]
                    y[v] = ry[j]
                    l0[v] = 0.0
                else:
                    l0[v] = math.hypot(x[v] - rx[j], y[v] - ry[j])
                n_on += 1
    return n_off, n_on


@njit(cache=True)
def bind_all(alive, n_vert, x, y, rx, ry, bound, node, l0, lx0, ly0, la, lnx, lny):
    """Bind every live vertex to its nearest node at rest (A24)."""
    for v in range(n_vert):
        if not alive[v]:
            continue
        j = nearest_node_lattice(x[v], y[v], rx, ry, lx0, ly0, la, lnx, lny)
        bound[v] = 1
        node[v] = j
        l0[v] = math.hypot(x[v] - rx[j], y[v] - ry[j])


@njit(cache=True)
def bond_energy(alive, n_vert, x, y, rx, ry, bound, node, l0, k_f):
    """sum over bonds (k_f/2)(|x - r| - l0)^2 (nN um); zero for rigid bonds by construction."""
    e = 0.0
    for v in range(n_vert):
        if alive[v] and bound[v] == 1:
            d = math.hypot(x[v] - rx[node[v]], y[v] - ry[node[v]]) - l0[v]
            e += 0.5 * k_f * d * d
    return e
