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

#: substrate_margin = 30 um everywhere: the pins predate the default of 10 um, an approximation
#: with its measured error in docs/accuracy.md ("Substrate margin")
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
}

PINS = {  # recorded on main at 38c1d4d
    "default_to_closure": "cc73dbc4700a0f8f534e1b31924ef7459f7dfe9f0545db8d5b0814dd524f39fa",  # 1688 steps, 21 T1s, 0 removals
    "explicit": "a373ecf650293bd14e4522237d58051da925cf0aad60ba180e03f76e50e87c33",  # 5 steps, 0 T1s, 0 removals
    "purse_string_kp1000": "e2a6540ae47c41b5bb00b28f00660911715594971a0a40c3da9f1996c40101f5",  # 100 steps, 0 T1s, 0 removals
    "quasistatic": "1dc39a35a287598ac269a01b02e2f58b5f660424b9b220b1b6b0a45af0778610",  # 20 steps, 0 T1s, 0 removals
    "rigid": "799bc6f1c693a70775163ea3920bf11cef352bebf9b0c194f0570d15f287a234",  # 100 steps, 0 T1s, 0 removals
    "t1_small_tissue": "8a2a7b07c8948abb206f85ed35a593b4c8cc7304905e224fb8ce702c1c3077b2",  # 334 steps, 5 T1s, 0 removals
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


if __name__ == "__main__":  # print the hashes (to pin them on a reference commit)
    for c in sorted(CASES):
        ds = simulate(Params(**CASES[c]), seed=1)
        print(f'    "{c}": "{trajectory_hash(ds)}",  # {int(ds.attrs["n_steps"])} steps, '
              f'{int(ds.t1_count[-1])} T1s, {int(ds.attrs["n_extruded"])} removals')
