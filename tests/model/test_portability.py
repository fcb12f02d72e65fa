"""A trajectory does not depend on which BLAS kernels, or which NumPy SIMD loops, the machine's
CPU selects.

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
import hashlib, sys
import numpy as np
from woundheal import Params, simulate
ds = simulate(Params(N=60, t_max=6.0, relax_time=2.0, **eval(sys.argv[1])), seed=5)
h = hashlib.sha256()
for k in sorted(ds.data_vars):
    v = np.ascontiguousarray(ds[k].values)
    if v.dtype.kind in "fiub":
        h.update(k.encode()); h.update(v.tobytes())
print(h.hexdigest())
"""


def _digest_env(scene: str = "{}", **env) -> str:
    """The trajectory digest of CODE run in a fresh interpreter with ``env`` added; ``scene``:
    the Params overrides, as Python source."""
    r = subprocess.run([sys.executable, "-c", CODE, scene], env=dict(os.environ, **env),
                       capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        pytest.fail(f"simulation with {env} failed:\n{r.stderr[-2000:]}")
    return r.stdout.strip().splitlines()[-1]


def _digest(coretype: str) -> str:
    return _digest_env(OPENBLAS_CORETYPE=coretype, OPENBLAS_VERBOSE="0")


def test_trajectory_independent_of_blas_kernel():
    a, b = _digest("Prescott"), _digest("Haswell")
    assert a == b, "the trajectory depends on the BLAS kernel: a reduction goes through BLAS"


def _avx512_targets() -> list:
    """NumPy's AVX-512 dispatch targets on this machine (empty without AVX-512)."""
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:  # pragma: no cover - NumPy < 2
        return []
    if not __cpu_features__.get("AVX512F"):
        return []
    return [t for t in __cpu_dispatch__ if "AVX512" in t or t == "X86_V4"]


# the default scene's code paths, and the others a transcendental function could hide in: the
# concave and elliptic wound cuts (cos, sin of the polar angle), curvature switching, catch
# bonds (an exponential of the bond force) and the linear per-step probability
SCENES = {
    "default": "{}",
    "flower_curvature_catch": "dict(shape='flower', flower_eps=0.2, switching='curvature', "
                              "adhesion='catch')",
    "ellipse_catch_printed_linear": "dict(shape='ellipse', AR=2.0, adhesion='catch_printed', "
                                    "probability='linear', k_p=1000.0)",
}


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_trajectory_independent_of_numpy_avx512(scene):
    """NumPy's AVX-512 loops of arctan2, exp, log, power, tan, ... round some last bits unlike
    its other loops (which call the C library; its cos, sin, sqrt and hypot agree), so a machine
    with AVX-512 once cut another wound from the same tissue; the numerics call none of them
    outside numba kernels."""
    targets = _avx512_targets()
    if not targets:
        pytest.skip("this CPU has no AVX-512: NumPy's AVX-512 loops cannot run here")
    code = SCENES[scene]
    assert _digest_env(code) == _digest_env(code, NPY_DISABLE_CPU_FEATURES=" ".join(targets)), \
        f"the {scene} trajectory depends on NumPy's AVX-512 loops: a transcendental ufunc outside numba"


def test_polar_angle_is_the_c_library_s_atan2():
    import math

    import numpy as np

    from woundheal.model.tissue import polar_angle

    rng = np.random.default_rng(0)
    y, x = rng.normal(0, 30, 1000), rng.normal(0, 30, 1000)
    x[:4] = [0.0, -0.0, 1.0, -1.0]
    y[:4] = [0.0, 0.0, -0.0, -0.0]
    got = polar_angle(y, x)
    want = np.array([math.atan2(a, b) for a, b in zip(y, x)])
    assert got.tobytes() == want.tobytes()
