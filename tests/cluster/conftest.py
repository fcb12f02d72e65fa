"""Fixtures of the cluster tests: a real single-node SLURM brought up by start_slurm.sh (stopped by
stop_slurm.sh when the session ends), a small grid of the real pipeline in temporary working
directories, and a runner for Snakemake.

If SLURM cannot be brought up (not root, packages missing and not installable, an existing
/etc/slurm/slurm.conf, daemons that do not start), every test here is skipped with the reason
that start_slurm.sh printed; WOUNDHEAL_REQUIRE_SLURM=1 turns that skip into a failure."""
import atexit
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
SNAKEFILE = ROOT / "Snakefile"
HERE = Path(__file__).resolve().parent
PROFILE = ROOT / "config" / "profiles" / "slurm"

# The small grid: Fig 3 at the tiny scale (6 points, one sweep with tractions) with 2 replicates
# and 1.5 simulated minutes: 12 simulations in 2 simulation jobs (batches of at most the config's
# batch_size = 20 runs of points used by the same figures: 8 and 4 runs), their summaries, one
# figure. Per-job start-up, not simulation, sets its time (about 2 s a job), so it is kept small.
GRID_TARGET = "fig3"
GRID_SCALE = {"max_replicates": 2, "held": {"t_max": 1.5, "relax_time": 1.0, "N": 40}}
# the executor plugin's first status check comes 40 s after a submission by default (sensible on
# a real cluster, where jobs last minutes); a test cluster answers in milliseconds
TEST_FLAGS = ["--slurm-init-seconds-before-status-checks", "2", "--jobs", "2"]


def _require():
    return os.environ.get("WOUNDHEAL_REQUIRE_SLURM", "") not in ("", "0")


def _skip(reason):
    if _require():
        pytest.fail(f"WOUNDHEAL_REQUIRE_SLURM is set but: {reason}")
    pytest.skip(reason)


def grid_config(**overrides) -> dict:
    """The repository's config with the small grid's scale (`tiny`, changed as GRID_SCALE) and
    the top-level ``overrides``."""
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    cfg["scale"] = "tiny"
    cfg["scales"]["tiny"].update(GRID_SCALE)
    cfg.update(overrides)
    return cfg


def make_workdir(path: Path, **overrides) -> Path:
    """A working directory with the repository's config files (rules read some of them, e.g.
    config/accuracy.yaml, relative to the working directory) and the small grid's config.yaml
    (with the top-level ``overrides``)."""
    (path / "config").mkdir(parents=True, exist_ok=True)
    for f in (ROOT / "config").glob("*.yaml"):
        shutil.copy(f, path / "config" / f.name)
    (path / "config" / "config.yaml").write_text(yaml.safe_dump(grid_config(**overrides), sort_keys=False))
    return path


def snakemake_cmd(workdir, *args):
    return [sys.executable, "-m", "snakemake", "-s", str(SNAKEFILE), "-d", str(workdir), *args]


def snakemake_env():
    return dict(os.environ, MPLBACKEND="Agg")


def snakemake(workdir, *args, timeout=900, check=True):
    """Run snakemake in ``workdir``; returns (CompletedProcess, wall seconds). A run that outlives
    ``timeout`` is killed with its whole process group (a workflow waiting on a pending SLURM
    job ignores SIGINT/SIGTERM: workflow-notes.md)."""
    cmd = snakemake_cmd(workdir, *args)
    log = Path(workdir) / f"snakemake.{time.strftime('%H%M%S')}.{os.getpid()}.out"
    t0 = time.perf_counter()
    with open(log, "w") as fh:
        p = subprocess.Popen(cmd, cwd=workdir, stdout=fh, stderr=subprocess.STDOUT,
                             env=snakemake_env(), start_new_session=True)
        try:
            rc = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            kill_group(p)
            raise AssertionError(f"{' '.join(cmd)} did not finish in {timeout} s:\n{tail(log)}")
    wall = time.perf_counter() - t0
    r = subprocess.CompletedProcess(cmd, rc, log.read_text(), "")
    if check and rc != 0:
        raise AssertionError(f"{' '.join(cmd)} failed ({rc}):\n{tail(log)}")
    return r, wall


def kill_group(p: subprocess.Popen):
    """Stop a snakemake started with start_new_session=True: its process group, by its PID."""
    for sig in (15, 9):
        try:
            os.killpg(p.pid, sig)
        except ProcessLookupError:
            return
        try:
            p.wait(timeout=15)
            return
        except subprocess.TimeoutExpired:
            continue


def tail(path, n=6000):
    return Path(path).read_text(errors="replace")[-n:]


# ---------------------------------------------------------------------------------- SLURM
@pytest.fixture(scope="session")
def slurm():
    """A running single-node SLURM: yields its partition name; stopped after the session."""
    if shutil.which("bash") is None:
        _skip("no bash to run tests/cluster/start_slurm.sh")
    try:
        import snakemake_executor_plugin_slurm  # noqa: F401
    except ImportError as e:
        _skip(f"snakemake-executor-plugin-slurm is not installed (pip install -e '.[cluster]'): {e}")
    if os.geteuid() != 0:
        _skip(f"start_slurm.sh needs root (daemons, /etc/slurm/slurm.conf); running as uid {os.geteuid()}")
    state = tempfile.mkdtemp(prefix="woundheal-slurm-", dir="/var/tmp")

    def stop():
        subprocess.run(["bash", str(HERE / "stop_slurm.sh"), state], capture_output=True, timeout=120)

    atexit.register(stop)  # also when pytest is interrupted before the fixture's finalizer
    r = subprocess.run(["bash", str(HERE / "start_slurm.sh"), state], capture_output=True,
                       text=True, timeout=900)
    if r.returncode != 0:
        stop()
        lines = [ln for ln in r.stderr.splitlines() if "cannot start" in ln] or r.stderr.splitlines()[-3:]
        _skip("SLURM could not be brought up: " + " | ".join(lines))
    partition = r.stdout.strip().splitlines()[-1]
    try:
        yield partition
    finally:
        stop()
        shutil.rmtree(state, ignore_errors=True)


def squeue(*fields):
    """Jobs of the test cluster, finished ones included (MinJobAge = 600 s): list of dicts."""
    fmt = "|".join(f"%{f}" for f in fields)
    out = subprocess.run(["squeue", "-h", "-t", "all", "-o", fmt], capture_output=True, text=True,
                         timeout=30).stdout
    return [dict(zip(fields, ln.split("|"))) for ln in out.splitlines() if ln.strip()]


@pytest.fixture(scope="session")
def local_grid(tmp_path_factory):
    """The small grid with the local executor, `snakemake -j2`: (workdir, wall seconds)."""
    wd = make_workdir(tmp_path_factory.mktemp("grid_local"))
    _, wall = snakemake(wd, "-j2", "--scheduler", "greedy", "--", GRID_TARGET)
    print(f"\nsmall grid, local -j2: {wall:.1f} s wall")
    return wd, wall
