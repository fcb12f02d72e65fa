"""A trajectory does not depend on which BLAS kernels the machine's CPU selects.

OpenBLAS picks its dot-product kernel (and so its summation order) by CPU model; a reduction
through BLAS in the numerics made the relaxed initial tissue, and with it every trajectory, differ
in the last bits between machines, which the chaotic dynamics then amplify into different
closure times. Forcing two different OpenBLAS kernels on this machine must give identical arrays.
"""
import os
import subprocess
import sys

import pytest

CODE = r"""
import hashlib
import numpy as np
from woundheal import Params, simulate
ds = simulate(Params(N=60, t_max=6.0, relax_time=2.0), seed=5)
h = hashlib.sha256()
for k in sorted(ds.data_vars):
    v = np.ascontiguousarray(ds[k].values)
    if v.dtype.kind in "fiub":
        h.update(k.encode()); h.update(v.tobytes())
print(h.hexdigest())
"""


def _digest(coretype: str) -> str:
    env = dict(os.environ, OPENBLAS_CORETYPE=coretype, OPENBLAS_VERBOSE="0")
    r = subprocess.run([sys.executable, "-c", CODE], env=env, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        pytest.fail(f"simulation with OPENBLAS_CORETYPE={coretype} failed:\n{r.stderr[-2000:]}")
    return r.stdout.strip().splitlines()[-1]


def test_trajectory_independent_of_blas_kernel():
    a, b = _digest("Prescott"), _digest("Haswell")
    assert a == b, "the trajectory depends on the BLAS kernel: a reduction goes through BLAS"
