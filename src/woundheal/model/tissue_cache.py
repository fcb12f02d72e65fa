"""A disk cache of initial wounded tissues.

Building the relaxed, wounded Voronoi tissue (``tissue.make_wounded_tissue``) costs 3-4 s, a third
to a half of a default run. With common random numbers (A46) replicate k of every grid cell that
shares the tissue's own parameters starts from the same tissue, so a sweep over k_p, E_s, k_off,
gamma_ps, f_p, ... builds each tissue once and reads it back afterwards.

The key is the seed plus every parameter the builder reads (``TISSUE_FIELDS``; a test tracks the
builder's reads and fails if it starts reading one that is not listed). A cached tissue is the
builder's exact output (every array of the state, bit for bit), so a run from the cache is
bit-identical to a run without it. The cache is only an optimisation: a miss, an unreadable entry
or a cache on another host's disk just rebuilds. Entries are written to a temporary name and
renamed, so concurrent jobs building the same tissue cannot leave a half-written one.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import zipfile
from pathlib import Path

import numpy as np

from ..io.atomic import atomic_write
from .state import SimState

# bump when make_wounded_tissue changes what it builds: old entries then simply stop matching
# 4: FIRE power and norms summed in index order (tissue._dot2), not by BLAS; 5: the wound cut's
# polar angles by the C library's atan2 (tissue.polar_angle): entries written on an AVX-512 CPU
# before it hold the other realization of every seed
TISSUE_VERSION = 5

TISSUE_FIELDS = ("N", "A0", "P0", "Gamma", "K", "n_lloyd", "shape", "R", "AR", "flower_eps",
                 "L_max", "L_min", "L_star", "v0", "D_r", "mu", "mobility", "relax_time")

_ARRAYS = ("x", "y", "alive", "vid", "bound", "node", "l0", "bond_fx", "bond_fy", "cells",
           "cell_n", "mode", "theta", "vc", "vcn")
_SCALARS = ("n_vert", "next_vid", "t", "step", "t1_total")


def tissue_key(params, seed: int) -> str:
    """Hex key of the initial tissue of ``params`` and replicate ``seed``."""
    d = {f: getattr(params, f) for f in TISSUE_FIELDS}
    blob = json.dumps({"v": TISSUE_VERSION, "seed": int(seed), "p": d}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def save_tissue(path: Path, st: SimState, diag: dict) -> None:
    """Write the state (before a substrate is attached) and its diagnostics atomically."""
    arrays = {k: getattr(st, k) for k in _ARRAYS}
    arrays.update({f"s_{k}": np.asarray(getattr(st, k)) for k in _SCALARS})
    arrays["diag"] = np.asarray(json.dumps(diag))
    atomic_write(path, lambda tmp: np.savez(tmp, **arrays))


def load_tissue(path: Path) -> tuple[SimState, dict]:
    with np.load(path, allow_pickle=False) as z:
        kw = {k: z[k].copy() for k in _ARRAYS}
        sc = {k: z[f"s_{k}"].item() for k in _SCALARS}
        diag = json.loads(str(z["diag"]))
    names = {f.name for f in dataclasses.fields(SimState)}
    st = SimState(**{k: v for k, v in kw.items() if k in names and k not in ("vc", "vcn")},
                  **{k: v for k, v in sc.items() if k in names})
    st.vc, st.vcn = kw["vc"], kw["vcn"]
    return st, diag


def cached_wounded_tissue(params, seed: int, build, cache_dir=None) -> tuple[SimState, dict, bool]:
    """``build()`` -> (state, diag), through the cache in ``cache_dir`` (None: no cache).

    Returns (state, diag, hit)."""
    if cache_dir is None:
        st, diag = build()
        return st, diag, False
    path = Path(cache_dir) / f"t{tissue_key(params, seed)}.npz"
    if path.exists():
        try:
            st, diag = load_tissue(path)
            return st, diag, True
        except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):  # truncated by a crash or another version: rebuild
            pass
    st, diag = build()
    try:
        save_tissue(path, st, diag)
    except OSError:  # a read-only or full cache costs speed only
        pass
    return st, diag, False
