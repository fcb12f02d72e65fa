"""numpy's float64 sum, bit for bit, inside numba kernels.

numpy sums a contiguous float64 array by pairwise summation (blocks of at most 128 terms summed
with 8 accumulators, split in two above that; numpy/_core/src/umath/loops_utils.h.src), numba's
``np.sum`` and a plain loop sum in index order. A kernel that replaces numpy code whose results
are recorded (trajectory series, the tissue build) must add in numpy's order, or every value
moves in its last bits. Tested against ``np.sum`` for lengths 0 to 20,000.
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["PW_BLOCK", "np_block_sum", "np_sum"]

PW_BLOCK = 128  # numpy's pairwise-sum block


@njit(cache=True)
def np_block_sum(a, lo, n):
    """numpy's sum of a[lo:lo + n] for n <= PW_BLOCK: 0 + the 8-accumulator block sum."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[lo + i]
        return res
    r0, r1, r2, r3 = a[lo], a[lo + 1], a[lo + 2], a[lo + 3]
    r4, r5, r6, r7 = a[lo + 4], a[lo + 5], a[lo + 6], a[lo + 7]
    i = 8
    while i < n - (n % 8):
        r0 += a[lo + i]
        r1 += a[lo + i + 1]
        r2 += a[lo + i + 2]
        r3 += a[lo + i + 3]
        r4 += a[lo + i + 4]
        r5 += a[lo + i + 5]
        r6 += a[lo + i + 6]
        r7 += a[lo + i + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@njit(cache=True)
def np_sum(a, lo, n):
    """numpy's sum of the contiguous float64 a[lo:lo + n], any n: numpy's recursive split
    (left half n2 = n // 2 rounded down to a multiple of 8, then the rest; left + right),
    evaluated with explicit stacks (a cached recursive numba function crashes when loaded)."""
    if n <= PW_BLOCK:
        return np_block_sum(a, lo, n)
    # tasks (lo, n, kind): kind 0 sums a range, kind 1 adds the two values on top of the stack
    t_lo = np.empty(128, np.int64)
    t_n = np.empty(128, np.int64)
    t_k = np.empty(128, np.int8)
    vals = np.empty(128)
    nt = 1
    nv = 0
    t_lo[0], t_n[0], t_k[0] = lo, n, 0
    while nt:
        nt -= 1
        l, m, k = t_lo[nt], t_n[nt], t_k[nt]
        if k == 1:
            nv -= 1
            vals[nv - 1] = vals[nv - 1] + vals[nv]
        elif m <= PW_BLOCK:
            vals[nv] = np_block_sum(a, l, m)
            nv += 1
        else:
            m2 = m // 2
            m2 -= m2 % 8
            # LIFO: the left half runs first, then the right, then their sum
            t_lo[nt], t_n[nt], t_k[nt] = 0, 0, 1
            t_lo[nt + 1], t_n[nt + 1], t_k[nt + 1] = l + m2, m - m2, 0
            t_lo[nt + 2], t_n[nt + 2], t_k[nt + 2] = l, m2, 0
            nt += 3
    return vals[0]
