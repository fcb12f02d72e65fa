"""Helpers of the workflow tests: Snakemake on the repository's Snakefile in a temporary working
directory (the session fixtures built on them, ``config``, ``quick`` and ``tiny_run``, are in
tests/conftest.py, shared with the figure tests)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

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
