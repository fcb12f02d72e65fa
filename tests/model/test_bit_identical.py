"""The default runs, pinned bit for bit: the sha256 of every array of the trajectory (name,
dtype, shape and bytes) and of its deterministic attributes (all but the wall times and the
package version). A refactoring that moves code must leave these unchanged; a change that is
meant to change the numbers updates them, saying why, in the same commit.

The pins are of this machine's floating point (numba, x86-64); the arrays, not the netCDF bytes,
are hashed, since a written file's header carries its history.
"""
import hashlib

import numpy as np
import pytest

import woundheal
from conftest import stack_report  # tests/conftest.py
from woundheal import Params

# attributes that vary from run to run or from install to install
UNPINNED_ATTRS = {"wall_time_s", "tissue_time_s", "woundheal_version"}


def trajectory_sha256(ds) -> str:
    h = hashlib.sha256()
    for name in sorted(ds.variables):
        v = np.ascontiguousarray(ds[name].values)
        h.update(f"{name}|{v.dtype.str}|{v.shape}|".encode())
        h.update(v.tobytes())
    for k in sorted(set(ds.attrs) - UNPINNED_ATTRS):
        h.update(f"{k}={ds.attrs[k]!r};".encode())
    return h.hexdigest()


def _why() -> str:
    """The failure's first suspect: the numerical stack against the one the pins were made with."""
    return ("trajectory differs from its pin; " + stack_report()
            + ". A refactoring must not change it; a change meant to change the numbers updates the pin.")


# Params(t_max=3.0, output_substrate=True), seed 7: 3 simulated minutes, substrate recorded
SHORT = "46fc7e5684390ca34ad0a251e0833fa933dd940f3c0d5db80cbd9a723eecbdab"
# the same at A07's 30 um margin, the default until 2026-12-24 (its pin from before the
# default moved to 10 um: the 30 um code path is unchanged)
SHORT_M30 = "7a6340ef96ec88e318caebe168b34cd4cc93878c9742a3d95a95daf703d1beef"
# Params(), seed 0: the default wound to closure (1,896 steps, a few seconds)
DEFAULT = "55d81d0c130998cefee7a66500896bb0b4c71a827bafee7f7fb6f3e12d286c15"


def test_short_run_is_bit_identical():
    ds = woundheal.simulate(Params(t_max=3.0, output_substrate=True), seed=7)
    assert trajectory_sha256(ds) == SHORT, _why()


def test_short_run_at_30um_margin_is_bit_identical():
    ds = woundheal.simulate(Params(t_max=3.0, output_substrate=True, substrate_margin=30.0), seed=7)
    assert trajectory_sha256(ds) == SHORT_M30, _why()


@pytest.mark.slow
def test_default_run_to_closure_is_bit_identical():
    ds = woundheal.simulate(Params(), seed=0)
    assert ds.attrs["closed"] == 1 and ds.attrs["n_steps"] == 1896
    assert trajectory_sha256(ds) == DEFAULT, _why()
