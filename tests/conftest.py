"""Shared fixtures: small tissues built in code (three cells, a 20-cell patch, a patch with a
hole), the path to ../shared (data and anchors), the repository's pipeline config (as is and at
the quick scale) and a tiny Snakemake run of Fig 1."""
import os
from pathlib import Path

import numpy as np
import pytest

from woundheal.model.tissue import hexagonal_patch

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("WOUNDHEAL_SHARED", REPO.parent / "shared"))

#: the numerical stack the bit-for-bit pins (tests/model/test_bit_identical.py, the claims' CI
#: verdicts) were last verified with, on x86-64 with and without AVX-512 (2026-12-25)
PINS_VERIFIED_WITH = {"numpy": "2.4.6", "numba": "0.68.1", "llvmlite": "0.50.0", "scipy": "1.17.1"}


def numeric_stack() -> dict:
    """Installed versions of the packages whose code sets the trajectories' bits."""
    from importlib.metadata import version

    return {k: version(k) for k in PINS_VERIFIED_WITH}


def stack_report() -> str:
    """The installed stack against the pins' stack, one line (pytest's header, pin failures)."""
    have = numeric_stack()
    differ = {k: f"{have[k]} (pins: {v})" for k, v in PINS_VERIFIED_WITH.items() if have[k] != v}
    return ("numerical stack: " + ", ".join(f"{k} {v}" for k, v in have.items()) + "; "
            + ("bit-for-bit pins verified with this stack" if not differ else
               "bit-for-bit pins verified with another stack: "
               + ", ".join(f"{k} {v}" for k, v in differ.items())))


def pytest_report_header(config):
    # when a pinned hash fails on a new machine, the first question is whether the stack or the
    # CPU changed: print both at the top of every run
    import llvmlite.binding as ll

    avx512 = bool(ll.get_host_cpu_features().get("avx512f"))
    return [stack_report(), f"CPU {ll.get_host_cpu_name()}, AVX-512 {'yes' if avx512 else 'no'}"]


@pytest.fixture
def three_cells():
    """Three hexagons meeting at one vertex (a 3-valent junction)."""
    st = hexagonal_patch(2, 2, jitter=0.3, rng=np.random.default_rng(1))
    keep = [0, 1, 2]
    from woundheal.model.tissue import _remove_cells

    m = np.zeros(st.n_cells, bool)
    m[keep] = True
    return _remove_cells(st, m)


@pytest.fixture
def patch20():
    """A jittered 5 x 4 hexagonal patch."""
    return hexagonal_patch(5, 4, jitter=0.6, rng=np.random.default_rng(2))


@pytest.fixture
def holed_patch():
    """A jittered 8 x 8 patch with the central cells removed (one wound loop)."""
    return hexagonal_patch(8, 8, jitter=0.4, rng=np.random.default_rng(3), hole=(38.0, 33.0, 9.0))


@pytest.fixture(scope="session")
def config():
    """The repository's pipeline config (config/config.yaml), checked."""
    from woundheal.pipeline.configuration import load_config

    return load_config(REPO / "config" / "config.yaml")


@pytest.fixture(scope="session")
def quick(config):
    """The repository config at the quick scale (the figure tests' grids)."""
    return dict(config, scale="quick")


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """`snakemake -j2 --config scale=tiny fig1` in a fresh directory (3 runs of 3 simulated min),
    shared by the end-to-end (with its report), fields and notebook tests."""
    from pipeline.conftest import snakemake, workdir_with_config  # tests/pipeline/conftest.py

    wd = workdir_with_config(tmp_path_factory.mktemp("tiny"))
    r = snakemake(wd, "-j2", "--scheduler", "greedy", "--config", "scale=tiny", "--", "fig1")
    return wd, r
