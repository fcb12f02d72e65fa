"""Counter-based random numbers for the dynamics: a draw is a pure function of
(seed, stream, step, id), hashed with splitmix64.

Why not one sequential generator: the number of vertices changes with every subdivision and
merge, so with a sequential stream a single extra vertex would shift every later draw onto a
different vertex and two nearly identical runs (a parameter nudged, a different integrator)
would decorrelate completely within minutes. Keyed on the persistent vertex id (or cell index),
each vertex keeps its own random sequence whatever happens elsewhere, which makes paired
comparisons (common random numbers, A46) and convergence studies meaningful.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, uint64

__all__ = ["STREAM_UNBIND", "STREAM_BIND", "STREAM_SWITCH", "STREAM_POLARITY", "uniforms",
           "adhesion_uniforms", "normals"]

STREAM_UNBIND, STREAM_BIND, STREAM_SWITCH, STREAM_POLARITY = 1, 2, 3, 4

_M = uint64(0xFFFFFFFFFFFFFFFF)


@njit(cache=True)
def _splitmix64(z):
    z = (z + uint64(0x9E3779B97F4A7C15)) & _M
    z = ((z ^ (z >> uint64(30))) * uint64(0xBF58476D1CE4E5B9)) & _M
    z = ((z ^ (z >> uint64(27))) * uint64(0x94D049BB133111EB)) & _M
    return z ^ (z >> uint64(31))


@njit(cache=True)
def _key(seed, stream, step, ident):
    h = _splitmix64(uint64(seed))
    h = _splitmix64(h ^ uint64(stream))
    h = _splitmix64(h ^ uint64(step))
    return _splitmix64(h ^ uint64(ident))


@njit(cache=True)
def uniforms(seed, stream, step, ids):
    """One uniform in [0, 1) per id (ids < 0 get 1.0, i.e. never an event)."""
    out = np.empty(ids.shape[0])
    for k in range(ids.shape[0]):
        if ids[k] < 0:
            out[k] = 1.0
        else:
            out[k] = (_key(seed, stream, step, ids[k]) >> uint64(11)) * (1.0 / 9007199254740992.0)
    return out


@njit(cache=True)
def adhesion_uniforms(seed, stream_off, stream_on, step, alive, vid, n):
    """The unbinding and binding draws of one step, keyed on persistent vertex ids:
    :func:`uniforms` of the streams ``stream_off`` and ``stream_on`` for the ids ``vid[:n]`` of
    live vertex slots, -1 (no event) for dead ones (one call where the step made three)."""
    ids = np.empty(n, np.int64)
    for k in range(n):
        ids[k] = vid[k] if alive[k] else -1
    return uniforms(seed, stream_off, step, ids), uniforms(seed, stream_on, step, ids)


@njit(cache=True)
def normals(seed, stream, step, n):
    """n standard normal draws for ids 0..n-1 (Box-Muller on two keyed uniforms)."""
    out = np.empty(n)
    for k in range(n):
        u1 = ((_key(seed, stream, step, 2 * k) >> uint64(11)) + 1) * (1.0 / 9007199254740993.0)
        u2 = (_key(seed, stream, step, 2 * k + 1) >> uint64(11)) * (1.0 / 9007199254740992.0)
        out[k] = math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)
    return out
