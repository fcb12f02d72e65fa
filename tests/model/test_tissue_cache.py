"""The initial tissue: a cache with bit-identical runs and a key that covers every parameter the
tissue builder reads; a wound that cannot be cut takes the next Voronoi draw."""
import dataclasses

import numpy as np
import pytest
import xarray as xr

from woundheal.model import tissue, topology
from woundheal.model.params import Params
from woundheal.model.simulation import simulate
from woundheal.model.tissue_cache import TISSUE_FIELDS, cached_wounded_tissue, tissue_key

SMALL = dict(N=30, R=5.0, t_max=1.0)


def _data_equal(a: xr.Dataset, b: xr.Dataset):
    assert set(a.data_vars) == set(b.data_vars)
    for k in a.data_vars:
        np.testing.assert_array_equal(a[k].values, b[k].values, err_msg=k)


def test_cached_run_is_bit_identical(tmp_path):
    p = Params(**SMALL)
    fresh = simulate(p, seed=3)
    cold = simulate(p, seed=3, tissue_cache=tmp_path)
    assert len(list(tmp_path.glob("*.npz"))) == 1
    warm = simulate(p, seed=3, tissue_cache=tmp_path)
    assert cold.attrs["tissue_from_cache"] == 0 and warm.attrs["tissue_from_cache"] == 1
    _data_equal(fresh, cold)
    _data_equal(fresh, warm)


def test_dynamics_parameters_share_a_tissue_and_tissue_parameters_do_not():
    p = Params(**SMALL)
    assert tissue_key(p, 1) == tissue_key(dataclasses.replace(p, k_p=1000.0, E_s=16.0, dt=1.8), 1)
    assert tissue_key(p, 1) != tissue_key(p, 2)
    assert tissue_key(p, 1) != tissue_key(dataclasses.replace(p, R=6.0), 1)


def test_corrupt_entry_is_rebuilt(tmp_path):
    p = Params(**SMALL)
    calls = []

    def build():
        calls.append(1)
        return tissue.make_wounded_tissue(p, np.random.default_rng([1, 0]))

    st, _, hit = cached_wounded_tissue(p, 1, build, tmp_path)
    (entry,) = tmp_path.glob("*.npz")
    entry.write_bytes(entry.read_bytes()[:100])
    st2, _, hit2 = cached_wounded_tissue(p, 1, build, tmp_path)
    assert (hit, hit2, len(calls)) == (False, False, 2)
    np.testing.assert_array_equal(st.x, st2.x)


def test_key_covers_every_parameter_the_builder_reads(monkeypatch):
    """Track the Params attributes and internal-unit entries make_wounded_tissue reads; every
    Params field that feeds one of them must be in TISSUE_FIELDS."""
    read_p, read_ip = set(), set()

    class TrackedDict(dict):
        def __getitem__(self, k):
            read_ip.add(k)
            return dict.__getitem__(self, k)

        def get(self, k, d=None):
            read_ip.add(k)
            return dict.get(self, k, d)

    class TrackedParams:
        def __init__(self, p):
            object.__setattr__(self, "_p", p)

        def __getattr__(self, k):
            read_p.add(k)
            return getattr(self._p, k)

    monkeypatch.setattr(tissue, "dict", TrackedDict, raising=False)
    p = Params(**SMALL)
    tissue.make_wounded_tissue(TrackedParams(p), np.random.default_rng([1, 0]), TrackedDict(p.internal()))
    assert read_ip, "tracking failed"
    fields = set(read_p)
    base = p.internal()
    for f in dataclasses.fields(Params):
        v = getattr(p, f.name)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            continue
        for nv in (v * 0.9 + 0.01, v * 1.1 + 0.01) if isinstance(v, float) else (v + 1,):
            try:
                q = dataclasses.replace(p, **{f.name: nv})
            except ValueError:
                continue
            iq = q.internal()
            if any(iq.get(k) != base.get(k) for k in read_ip):
                fields.add(f.name)
    missing = fields - set(TISSUE_FIELDS)
    assert not missing, f"tissue builder depends on {sorted(missing)}, not in TISSUE_FIELDS"


def test_a_wound_that_breaks_the_rim_takes_the_next_voronoi_draw():
    """N = 50, R = 15 um, seed 1: the first draw's wound breaks through the thin rim (no hole
    left); the builder takes the next draw of the same stream, deterministically."""
    from woundheal.model.tissue import make_wounded_tissue

    p = Params(N=50, reading="literal")   # the draw measured at the literal reading's L_max = 1.5 um
    st, diag = make_wounded_tissue(p, np.random.default_rng([1, 0]), p.internal())
    assert diag["attempts"] == 2
    st2, diag2 = make_wounded_tissue(p, np.random.default_rng([1, 0]), p.internal())
    np.testing.assert_array_equal(st.x, st2.x)
    bs = topology.boundary(st)
    assert int(np.sum(bs[4] == 1)) == 1 and int(np.sum(bs[4] == 2)) == 1


def test_lloyd_centroids_match_numpy_bit_for_bit():
    """The batched centroids of the Voronoi build equal the per-polygon numpy ones exactly
    (numpy's pairwise sums), including long and degenerate regions left to numpy."""
    rng = np.random.default_rng(2)
    sizes = list(range(3, 40)) + [127, 128, 129, 300]
    verts = rng.standard_normal((5000, 2)) * 30
    regs = [rng.integers(-1, 5000, n) for n in sizes for _ in range(20)]
    regs.append(np.array([3, 3, 3, 3]))  # zero area: the vertices' mean
    flat = np.concatenate(regs).astype(np.int64)
    starts = np.cumsum([0] + [r.size for r in regs]).astype(np.int64)
    out = np.full((len(regs), 2), np.nan)
    small = tissue._poly_centroids(verts, flat, starts, out)
    for i in np.flatnonzero(small):
        out[i] = tissue._poly_centroid(verts[regs[i]])
    ref = np.array([tissue._poly_centroid(verts[r]) for r in regs])
    assert np.array_equal(out.view(np.int64), ref.view(np.int64))
    assert small[-1] and small[[i for i, r in enumerate(regs) if r.size > 128]].all()
