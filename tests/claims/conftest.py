"""The CI trend run: the workflow at ``scale=ci`` (config/config.yaml, scales/ci) for the figures
the tier-1 claims read, plus the claims report, once per pytest session in a temporary working
directory. Set ``WOUNDHEAL_CLAIMS_CI_DIR`` to reuse (and bring up to date) a working directory
of an earlier run instead, e.g. while editing the checks."""
import csv
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
#: the figures whose sweeps the tier-1 claims read (C82 also reads s8, absent here by design: its
#: grids reduce to the default point at this scale)
CI_TARGETS = ("fig1", "fig2", "fig3", "fig4", "s2", "s4", "s10", "s11")


def run_snakemake(workdir: Path, *args, timeout=3600):
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir), *args]
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout, env=env)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stdout[-4000:]}\n{r.stderr[-6000:]}")
    return r


@pytest.fixture(scope="session")
def ci_run(tmp_path_factory):
    """``snakemake -j2 --config scale=ci -- <tier-1 figures> report``; returns (workdir, rows by id,
    wall seconds)."""
    given = os.environ.get("WOUNDHEAL_CLAIMS_CI_DIR")
    wd = Path(given) if given else tmp_path_factory.mktemp("claims_ci")
    (wd / "config").mkdir(parents=True, exist_ok=True)
    for f in (ROOT / "config").glob("*.yaml"):   # config.yaml and any study files rules read from config/
        shutil.copy(f, wd / "config" / f.name)
    t0 = time.perf_counter()
    # the report job is always re-run: it is seconds, and package code changes do not trigger it.
    # Its figures are named: left to itself the report also reads any figure summary already on
    # disk (S8, which S11 copies from, in a reused directory), and the pinned verdicts are those
    # of the CI targets alone (C82 counts 7 of 9 cells, not 8 of 10)
    run_snakemake(wd, "-j2", "--scheduler", "greedy", "--rerun-incomplete", "--forcerun", "claims_report",
                  "--config", "scale=ci", f"report_figures={','.join(CI_TARGETS)}", "--", *CI_TARGETS, "report")
    wall = time.perf_counter() - t0
    with open(wd / "results" / "report" / "claims.csv") as fh:
        rows = {r["id"]: r for r in csv.DictReader(fh) if not r["variant"]}
    print(f"\nCI trend run (scale=ci, {', '.join(CI_TARGETS)}, report): {wall / 60:.1f} min wall")
    return wd, rows, wall
