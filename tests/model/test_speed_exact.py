"""Exactness of the speed work (issue 17): trajectories at the same parameters are bit-identical
to those of the code before it. Each case's sha256 covers every data variable of the trajectory
(geometry, bonds, substrate displacements, events, series), not the wall-time attributes; the
pins were recorded on the unchanged code. A change meant to be exact must keep them; a change
that is an approximation is a named option in Params whose default keeps them (docs/accuracy.md).
"""
from __future__ import annotations

import hashlib

import numpy as np
import pytest

from woundheal import Params, simulate

#: substrate_margin = 30 um (A07) everywhere, explicitly: the pins then hold whatever the default
#: margin (smaller margins are an approximation with its measured error in docs/accuracy.md,
#: "Substrate margin")
M30 = dict(substrate_margin=30.0)
CASES = {
    # the calibrated default to closure (T1s, purse-string switching, substrate every 10th frame)
    "default_to_closure": dict(M30, output_substrate=True, substrate_every=10),
    "rigid": dict(M30, substrate="rigid", t_max=6.0),
    "purse_string_kp1000": dict(M30, k_p=1000.0, t_max=6.0, output_substrate=True),
    "t1_small_tissue": dict(M30, N=60, R=10.0, t_max=20.0, output_substrate=True),
    "explicit": dict(M30, reading="literal", integrator="explicit", explicit_substeps=40, t_max=0.3,
                     output_substrate=True),
    "quasistatic": dict(M30, substrate="quasistatic", t_max=1.2),
    # paths the cases above never take: cell removals (absorptions, literal reading, fast
    # self-propulsion), relaxation sub-steps, and pinned bonds (l0 = 0)
    "removals_literal_v0_30": dict(M30, reading="literal", v0=30.0, k_p=1000.0, t_max=95.0),
    "relax_substeps_2": dict(M30, relax_substeps=2, t_max=6.0),
    "bind_snap": dict(M30, bind_snap=True, t_max=20.0),
}

PINS = {  # recorded on main at 7e877fa (the tissue build's sums in index order)
    "default_to_closure": "50bb401e166332631b0a56b0dc68aa794642f2dfc3f9d97fe634051721328fbc",  # 1612 steps, 20 T1s, 0 removals
    "explicit": "e37239995ef758f03725573faceccd8f03c7618a01b7f171ffbc346672f3c26e",  # 5 steps, 0 T1s, 0 removals
    "purse_string_kp1000": "3745c5eec1fca3e992631bdf50df1a90f952f1e5b837c09c2db5017853cdc308",  # 100 steps, 0 T1s, 0 removals
    "quasistatic": "e67fcba704a9cc2062838bb7ece8c93cd66e948a4d576728db42655953694110",  # 20 steps, 0 T1s, 0 removals
    "rigid": "3682f3405b136c98a2255ed618eaac11387f70bd631da40453a0cf24919910b7",  # 100 steps, 0 T1s, 0 removals
    "t1_small_tissue": "7e36c5a20bb9c42b3fd10475e8d752ace2ddb50a09e166038458e06892aa2315",  # 334 steps, 5 T1s, 0 removals
    # recorded on main at 75ec8ea (before the step's second round of exact speed-ups)
    "removals_literal_v0_30": "810eb8cbc3035c64bfebdb3c4caa65573ac78aee23a23402081a121425ef3de5",  # 1584 steps, 126 T1s, 3 removals
    "relax_substeps_2": "c8728075490fccf865aa27b12a8355dc35820047f556ddce1cec6e4ed2bc926c",  # 100 steps, 3 T1s, 0 removals
    "bind_snap": "ea4baf400cb662209653dd4888530eb8a93b3fc3a60b6e1a6425ea74d73a5299",  # 334 steps, 4 T1s, 0 removals
}


def trajectory_hash(ds) -> str:
    """sha256 over every data variable and coordinate (name, dtype, shape, bytes), sorted by name."""
    h = hashlib.sha256()
    for name in sorted(list(ds.data_vars) + list(ds.coords)):
        a = np.ascontiguousarray(ds[name].values)
        h.update(name.encode())
        h.update(str(a.dtype).encode())
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


@pytest.mark.parametrize("case", sorted(CASES))
def test_trajectory_bit_identical(case):
    ds = simulate(Params(**CASES[case]), seed=1)
    assert trajectory_hash(ds) == PINS[case], (
        f"trajectory of case {case} ({CASES[case]}) changed: a change meant to be exact is not")


@pytest.mark.parametrize("kw", [
    dict(t_max=30.0, output_geometry=True, output_substrate=True),
    dict(switching="curvature", t_max=30.0),
    dict(substrate="rigid", k_p=1000.0, t_max=15.0),
    dict(N=60, R=10.0, D_r=0.0, t_max=30.0),
], ids=["default", "curvature", "rigid_kp1000", "small_no_diffusion"])
def test_fused_modes_and_move_equal_the_step_by_step_path(kw):
    """Steps 4-6 in one kernel call (Simulation._modes_and_move) against the same steps call by
    call (the path of the other schemes), state compared after every step."""
    from woundheal.model.simulation import Simulation

    a = Simulation(Params(**kw), 2)
    b = Simulation(Params(**kw), 2)
    assert a._fused_move
    b._fused_move = False
    for k in range(int(round(kw["t_max"] * 60 / 3.6))):
        a.step()
        b.step()
        n = a.st.n_vert
        assert n == b.st.n_vert
        for name in ("x", "y", "bond_fx", "bond_fy", "bound", "node"):
            assert np.array_equal(getattr(a.st, name)[:n], getattr(b.st, name)[:n]), (k, name)
        for name in ("rx", "ry", "mode", "theta"):
            assert np.array_equal(getattr(a.st, name), getattr(b.st, name)), (k, name)
        assert a.max_disp == b.max_disp


def _fire_move_numpy(vx, vy, fx, fy, x, y, n, mix, reset, one_minus_alpha, alpha_vn, fn, dt,
                     max_move):
    # the expressions tissue.fire_minimize used before its kernel
    if mix:
        vx[:n] = one_minus_alpha * vx[:n] + alpha_vn * fx[:n] / fn
        vy[:n] = one_minus_alpha * vy[:n] + alpha_vn * fy[:n] / fn
    elif reset:
        vx[:n] = 0.0
        vy[:n] = 0.0
    vx[:n] += fx[:n] * dt
    vy[:n] += fy[:n] * dt
    dx = vx[:n] * dt
    dy = vy[:n] * dt
    d = np.hypot(dx, dy)
    sc = np.where(d > max_move, max_move / np.maximum(d, 1e-300), 1.0)
    x[:n] += dx * sc
    y[:n] += dy * sc


@pytest.mark.parametrize("scale", [1e-3, 0.0495, 0.05, 0.0505, 1.0, 1e200])
@pytest.mark.parametrize("mix, reset", [(True, False), (False, True), (False, False)])
def test_fire_move_kernel_is_the_numpy_update_bit_for_bit(scale, mix, reset):
    """The FIRE kernel skips hypot where a move is surely shorter than max_move: moves at, just
    below and just above the cap, huge, NaN, signed zeros and the untouched tail n..end."""
    from woundheal.model.tissue import _fire_fmax, _fire_move

    rng = np.random.default_rng(int(scale * 1e4) % 2**32 + 7 * mix + 3 * reset)
    m = 4000
    arrays = [rng.standard_normal(m) * scale for _ in range(6)]
    arrays[0][::97] = np.nan
    arrays[2][::89] = -0.0
    arrays[3][::83] = np.inf
    # moves of exactly 0.99 max_move and max_move (dt = 1: the move is v + F)
    arrays[0][5], arrays[1][5], arrays[2][5], arrays[3][5] = 0.0, 0.0, 0.99 * 0.05, 0.0
    arrays[0][6], arrays[1][6], arrays[2][6], arrays[3][6] = 0.0, 0.0, 0.05, 0.0
    # the largest force (NaN as soon as one is NaN, as np.max), with and without the NaNs
    for fx, fy in ((arrays[2], arrays[3]), (arrays[0], arrays[1]), (arrays[1], arrays[2])):
        with np.errstate(all="ignore"):
            want = np.sqrt(np.max(fx[:m - 100] ** 2 + fy[:m - 100] ** 2))
        assert np.array_equal(_fire_fmax(fx, fy, m - 100), want, equal_nan=True)
    a = [v.copy() for v in arrays]
    b = [v.copy() for v in arrays]
    args = (m - 100, mix, reset, 0.9, 0.37, 1.3, 1.0, 0.05)
    with np.errstate(all="ignore"):
        _fire_move_numpy(*a, *args)
    _fire_move(*b, *args)
    for u, v in zip(a, b):
        assert u.tobytes() == v.tobytes()


if __name__ == "__main__":  # print the hashes (to pin them on a reference commit)
    for c in sorted(CASES):
        ds = simulate(Params(**CASES[c]), seed=1)
        print(f'    "{c}": "{trajectory_hash(ds)}",  # {int(ds.attrs["n_steps"])} steps, '
              f'{int(ds.t1_count[-1])} T1s, {int(ds.attrs["n_extruded"])} removals')
