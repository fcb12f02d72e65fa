"""Counter-based draws: uniform, normal, and a vertex's draw independent of the others."""
import numpy as np
from scipy import stats

from woundheal.model.rng import normals, uniforms


def test_uniform_and_normal_distributions():
    u = uniforms(11, 1, 7, np.arange(50_000))
    assert stats.kstest(u, "uniform").pvalue > 1e-3
    z = normals(11, 4, 7, 50_000)
    assert stats.kstest(z, "norm").pvalue > 1e-3


def test_draw_depends_only_on_its_key():
    a = uniforms(3, 2, 10, np.array([5, 9, 12]))
    b = uniforms(3, 2, 10, np.array([12, 1, 2, 3, 5]))
    assert a[0] == b[4] and a[2] == b[0]
    assert uniforms(3, 2, 11, np.array([5]))[0] != a[0]
    assert uniforms(3, 1, 10, np.array([5]))[0] != a[0]
    assert uniforms(4, 2, 10, np.array([5]))[0] != a[0]
    assert uniforms(3, 2, 10, np.array([-1]))[0] == 1.0  # dead slots never fire


def test_streams_are_uncorrelated():
    ids = np.arange(20_000)
    r = np.corrcoef(uniforms(1, 1, 0, ids), uniforms(1, 2, 0, ids))[0, 1]
    assert abs(r) < 0.03
