"""numpy's sum inside kernels (woundheal.model.reduce) and the recorder's one-pass frame scalars
(trajectory._frame_scalars): bit for bit the numpy expressions they replace."""
from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings, strategies as st

from woundheal import Params
from woundheal.model.motility import PS
from woundheal.model.reduce import PW_BLOCK, np_block_sum, np_sum
from woundheal.model.simulation import Simulation
from woundheal.model.geometry import cell_geometry
from woundheal.model.trajectory import _frame_scalars


@settings(max_examples=200, deadline=None)
@given(n=st.integers(0, 3000), lo=st.integers(0, 5), scale=st.floats(-6, 6), seed=st.integers(0, 2**32 - 1))
def test_np_sum_is_numpy_sum(n, lo, scale, seed):
    a = np.random.default_rng(seed).normal(size=n + lo) * 10.0 ** scale
    assert np_sum(a, lo, n) == np.sum(a[lo:lo + n])
    if n <= PW_BLOCK:
        assert np_block_sum(a, lo, n) == np.sum(a[lo:lo + n])


def test_np_sum_long_arrays():
    rng = np.random.default_rng(7)
    for n in (8191, 8192, 8193, 20000, 100003):
        a = rng.normal(size=n) * 10.0 ** rng.uniform(-4, 4, n)
        assert np_sum(a, 0, n) == np.sum(a)


def _numpy_scalars(loop_v, loop_id, loop_kind, x, y, wlen, mode, cell_n, bound, alive, n, A, P):
    # the recorder's expressions before its kernel
    area = per = cxw = cyw = a_sum = 0.0
    wl_v, wl_id = [], []
    wound_loops = np.flatnonzero(loop_kind == 1)
    for new_id, L in enumerate(wound_loops):
        vv = loop_v[loop_id == L]
        px, py = x[vv], y[vv]
        qx, qy = np.roll(px, -1), np.roll(py, -1)
        per += float(np.sum(np.hypot(qx - px, qy - py)))
        cr = px * qy - qx * py
        a2 = cr.sum()
        area -= 0.5 * float(a2)
        if a2 != 0:
            cxw += float(((px + qx) * cr).sum() / 3.0)
            cyw += float(((py + qy) * cr).sum() / 3.0)
            a_sum += a2
        wl_v.append(vv)
        wl_id.append(np.full(vv.size, new_id))
    if a_sum != 0:
        cxw /= a_sum
        cyw /= a_sum
    else:
        cxw = cyw = math.nan
    on_w = wlen > 0
    ps = mode == PS
    tot_w = float(wlen.sum())
    al = alive[:n]
    q = (P / np.sqrt(np.maximum(A, 1e-12)))[cell_n > 0]
    return (area, per, cxw, cyw, int(wound_loops.size),
            float(wlen[ps].sum()) / tot_w if tot_w > 0 else 0.0, int(on_w.sum()),
            int((ps & on_w).sum()), float(bound[:n][al].mean()) if al.any() else 0.0,
            float(q.mean()), float(q.std()),
            np.concatenate(wl_v) if wl_v else np.zeros(0, np.int64),
            np.concatenate(wl_id) if wl_id else np.zeros(0, np.int64))


def _same(a, b):
    return (a == b) or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


def test_frame_scalars_match_numpy_along_a_run():
    sim = Simulation(Params(k_p=4.0, t_max=30.0, N=80, R=12.0), 3)
    for k in range(400):
        if k % 20 == 0:
            st_ = sim.st
            bs = sim.bs
            A, P, _, _ = cell_geometry(st_.cells, st_.cell_n, st_.x, st_.y)
            wlen = sim.seg[3] if sim.seg is not None else np.zeros(st_.n_cells)
            args = (bs[2], bs[3], bs[4], st_.x, st_.y, wlen, st_.mode, st_.cell_n, st_.bound,
                    st_.alive, st_.n_vert, A, P)
            got, ref = _frame_scalars(*args), _numpy_scalars(*args)
            for g, r in zip(got[:11], ref[:11]):
                assert _same(g, r), (k, got[:11], ref[:11])
            np.testing.assert_array_equal(got[11], ref[11])
            np.testing.assert_array_equal(got[12], ref[12])
        sim.step()
    assert (sim.st.mode == PS).any()  # the purse-string share was exercised
