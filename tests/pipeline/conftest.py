"""Fixtures of the pipeline tests: the repository's config, a tiny Snakemake run in a temporary
directory (shared by the end-to-end, report and notebook tests)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SNAKEFILE = ROOT / "Snakefile"


def snakemake(workdir, *args, timeout=600, check=True):
    """Run snakemake on the repository's Snakefile in ``workdir`` (which holds config/)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(SNAKEFILE), "-d", str(workdir), *args]
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout, env=env)
    if check and r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stdout[-4000:]}\n{r.stderr[-6000:]}")
    return r


def workdir_with_config(path, extra: str | None = None) -> Path:
    (path / "config").mkdir(parents=True, exist_ok=True)
    shutil.copy(ROOT / "config" / "config.yaml", path / "config" / "config.yaml")
    if extra:
        (path / "extra.yaml").write_text(extra)
    return path


@pytest.fixture(scope="session")
def config():
    from woundheal import pipeline

    return pipeline.load_config(ROOT / "config" / "config.yaml")


@pytest.fixture(scope="session")
def quick(config):
    """The repository config at the quick scale (the figure tests' grids)."""
    return dict(config, scale="quick")


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """`snakemake -j2 --config scale=tiny fig1` in a fresh directory (3 runs of 3 simulated min)."""
    wd = workdir_with_config(tmp_path_factory.mktemp("tiny"))
    r = snakemake(wd, "-j2", "--scheduler", "greedy", "--config", "scale=tiny", "--", "fig1")
    return wd, r
