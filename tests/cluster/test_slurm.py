"""The pipeline on a real single-node SLURM (tests/cluster/start_slurm.sh) through
`--profile config/profiles/slurm`, against the same small grid run locally with `-j2`:

1. the figure and the summaries are identical (netCDF values exactly, PNG pixels);
2. a SLURM job cancelled mid-run (scancel) is completed by rerunning the same command, without
   touching the trajectories that had already finished and without a corrupt trajectory.

Skipped, saying why, if SLURM cannot be brought up here (conftest.py)."""
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from woundheal.io.netcdf import read_summary
from woundheal.pipeline.batches import batch_of, config_batches, config_simulation_batches
from woundheal.pipeline.configuration import load_config
from woundheal.pipeline.grid import run_table

from .conftest import (GRID_TARGET, PROFILE, TEST_FLAGS, kill_group, make_workdir, snakemake,
                       snakemake_cmd, snakemake_env, squeue, tail)

pytestmark = pytest.mark.slow

# the cancel test simulates 4 runs (2 points) per job (3 jobs, two at a time on the 2-CPU node),
# so that the rerun redoes one short job rather than half the grid
CANCEL_BATCH_RUNS = 4


def slurm_args(targets=(GRID_TARGET,)):
    """The profile (simulation and summary batches each a SLURM job, a figure's summary and
    render one group job), the test cluster's status interval and job limit."""
    return ["--profile", str(PROFILE), *TEST_FLAGS, "--", *targets]


def assert_same_summary(a: Path, b: Path):
    """Every group of two figure summaries: same variables, coordinates and values (bitwise,
    NaN == NaN)."""
    sa, sb = read_summary(a), read_summary(b)
    assert set(sa) == set(sb)
    for g in sa:
        da, db = sa[g], sb[g]
        assert set(da.variables) == set(db.variables), g
        for v in da.variables:
            x, y = da[v].values, db[v].values
            assert x.shape == y.shape and x.dtype == y.dtype, (g, v)
            if x.dtype.kind == "f":
                assert np.array_equal(x, y, equal_nan=True), (g, v)
            else:
                assert np.array_equal(x, y), (g, v)


def png_pixels(path):
    import matplotlib.image as mpimg

    return mpimg.imread(path)


def trajectories(wd: Path) -> dict[Path, tuple[int, int]]:
    """The trajectories rep<k>.nc under results/runs: {path: (inode, mtime_ns)}. Not the
    temporary files (rep<k>.tmp-<host>-<pid>.nc) a job killed while writing leaves, which
    nothing reads."""
    out = {}
    for f in sorted((wd / "results" / "runs").glob("*/rep*.nc")):
        if not re.fullmatch(r"rep\d+\.nc", f.name):
            continue
        st = f.stat()
        out[f] = (st.st_ino, st.st_mtime_ns)
    return out


def expected_runs(wd: Path) -> list[Path]:
    cfg = load_config(wd / "config" / "config.yaml")
    rt = run_table(cfg, [GRID_TARGET])
    return [wd / "results" / "runs" / r.run_id / f"rep{k}.nc"
            for r in rt.itertuples() for k in range(r.n_replicates)]


def summary_targets(wd: Path) -> list[str]:
    """The summary batches (results/summaries/<batch>.nc) of the grid's points."""
    cfg = load_config(wd / "config" / "config.yaml")
    of = batch_of(config_batches(cfg))
    return sorted({f"results/summaries/{of[r]}.nc" for r in run_table(cfg, [GRID_TARGET]).run_id})


def assert_readable(paths):
    for f in paths:
        with xr.open_dataset(f) as ds:
            assert ds.attrs["run_id"] == f.parent.name, f
            assert "closure_time" in ds, f
            ds.load()


def test_small_grid_on_slurm_matches_local(slurm, local_grid, tmp_path):
    wd_local, wall_local = local_grid
    wd = make_workdir(tmp_path / "grid_slurm")
    r, wall = snakemake(wd, *slurm_args())
    out = r.stdout
    # the jobs really went through SLURM (12 runs in 2 simulation batches, their summaries, and
    # the figure's two rules in one group job), and nothing is left in the queue
    n_sbatch = out.count("has been submitted with SLURM jobid")
    assert 3 <= n_sbatch <= 6, out[-4000:]
    print(f"\nsmall grid ({len(expected_runs(wd))} runs): local -j2 {wall_local:.1f} s, "
          f"SLURM {wall:.1f} s in {n_sbatch} SLURM jobs")
    assert not [j for j in squeue("i", "T") if j["T"] in ("PENDING", "RUNNING")]

    res, res_local = wd / "results", wd_local / "results"
    assert_same_summary(res / GRID_TARGET / "summary.nc", res_local / GRID_TARGET / "summary.nc")
    batches = sorted(res_local.glob("summaries/*.nc"))
    assert batches
    for f in batches:
        assert_same_summary(res / f.relative_to(res_local), f)
    png, png_local = res / GRID_TARGET / f"{GRID_TARGET}.png", res_local / GRID_TARGET / f"{GRID_TARGET}.png"
    if png.read_bytes() != png_local.read_bytes():  # metadata may differ; the pixels may not
        assert np.array_equal(png_pixels(png), png_pixels(png_local))


def started_simulation_jobs(wd: Path) -> dict[str, str]:
    """{SLURM jobid: simulation batch} of the simulation jobs submitted so far: the executor plugin
    names a job's log .snakemake/slurm_logs/rule_simulate_<batch>/<jobid>.log."""
    return {f.stem: f.parent.name.removeprefix("rule_simulate_")
            for f in (wd / ".snakemake" / "slurm_logs").glob("rule_simulate_*/*.log")}


def job_processes(jobid: str) -> list[int]:
    """PIDs of the processes SLURM started for job ``jobid`` (SLURM_JOB_ID=<jobid> in their
    environment), SLURM's own daemons excluded. Reads /proc: the test cluster is this node."""
    key = f"SLURM_JOB_ID={jobid}".encode()
    pids = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            if (d / "comm").read_text().startswith("slurm"):
                continue
            if key in (d / "environ").read_bytes().split(b"\0"):
                pids.append(int(d.name))
        except OSError:  # ended meanwhile, or a kernel thread
            continue
    return pids


def signal_all(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


def wait_for(cond, timeout, what, proc, log, poll=0.3):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        v = cond()
        if v:
            return v
        if proc.poll() is not None:
            raise AssertionError(f"snakemake ended (rc {proc.returncode}) before {what}:\n{tail(log)}")
        time.sleep(poll)
    kill_group(proc)
    raise AssertionError(f"no {what} within {timeout} s:\n{tail(log)}")


def test_cancelled_job_is_completed_by_rerun(slurm, local_grid, tmp_path):
    wd_local, _ = local_grid
    wd = make_workdir(tmp_path / "grid_cancel", batch_size=CANCEL_BATCH_RUNS)
    want = expected_runs(wd)
    # the grid's point summaries (not the figure: one SLURM job less in each invocation)
    targets = summary_targets(wd)
    sim_batches = config_simulation_batches(load_config(wd / "config" / "config.yaml"))
    log = wd / "snakemake.cancel.out"

    with open(log, "w") as fh:
        proc = subprocess.Popen(snakemake_cmd(wd, *slurm_args(targets)), cwd=wd,
                                stdout=fh, stderr=subprocess.STDOUT, env=snakemake_env(),
                                start_new_session=True)
    frozen = []
    try:
        # A SLURM simulation job mid-run: at least one of its runs finished (trajectory written)
        # and at least one not. After a job's first run (imports, kernels loaded) the rest take
        # tens of ms each at this scale, so the file system is polled every 2 ms and the job is
        # frozen (SIGSTOP) on sight: it cannot finish another run before scancel reaches it.
        def mid_run():
            for jobid, batch in sorted(started_simulation_jobs(wd).items(), key=lambda kv: int(kv[0])):
                runs = [wd / "results" / "runs" / r / f"rep{k}.nc" for r, ks in sim_batches[batch] for k in ks]
                if not 1 <= sum(f.exists() for f in runs) < len(runs):
                    continue
                pids = job_processes(jobid)
                assert pids, f"no process of SLURM job {jobid} in /proc"
                signal_all(pids, signal.SIGSTOP)
                done = [f for f in runs if f.exists()]
                if len(done) < len(runs):
                    return jobid, done, pids
                signal_all(pids, signal.SIGCONT)  # finished its last run before the freeze
            return None

        victim, victim_done, frozen = wait_for(mid_run, 600, "SLURM job mid-run", proc, log, poll=0.002)
        at_cancel = trajectories(wd)
        # SLURM sends the job's processes SIGCONT and SIGTERM, then SIGKILL after KillWait
        subprocess.run(["scancel", victim], check=True, timeout=30)
        rc = proc.wait(timeout=900)
    except BaseException:
        signal_all(frozen, signal.SIGCONT)
        kill_group(proc)
        raise
    text = log.read_text(errors="replace")
    assert rc != 0, f"the workflow did not notice the cancelled job {victim}:\n{text[-4000:]}"
    # the plugin reports the simulation job as failed, naming its SLURM log (<jobid>.log)
    assert f"SLURM jobid {victim} " in text, text[-4000:]
    assert "Error in rule simulate_" in text, text[-4000:]
    assert f"/{victim}.log" in text.split("Error in rule simulate_")[-1], text[-4000:]

    # what survived the failed invocation: finished runs of the other jobs
    before = trajectories(wd)
    missing = [f for f in want if f not in before]
    assert missing, "every run finished although a job was cancelled mid-run"
    assert_readable(before)  # no corrupt trajectory left where Snakemake will not look again
    # the runs the cancelled job had finished are outputs of a failed job
    kept_done = [f for f in victim_done if f in before]
    print(f"\ncancelled SLURM job {victim} with {len(at_cancel)}/{len(want)} trajectories on disk, "
          f"{len(victim_done)} of its runs finished; after the failed invocation {len(before)} "
          f"kept, {len(missing)} to redo; of the cancelled job's finished runs {len(kept_done)} "
          f"kept, {len(victim_done) - len(kept_done)} removed by Snakemake")

    r, wall = snakemake(wd, *slurm_args(targets))
    after = trajectories(wd)
    assert sorted(after) == sorted(want)
    # finished runs were not redone: same file (inode) and same modification time
    assert {f: after[f] for f in before} == before
    assert_readable(after)
    leftovers = sorted(p.name for p in (wd / "results" / "runs").glob("*/*.tmp-*"))
    print(f"rerun: {wall:.1f} s; temporary files left by the killed job: {leftovers or 'none'}")
    # the completed grid is the local one: every point summary identical
    for t in targets:
        assert_same_summary(wd / t, wd_local / t)
    r2, _ = snakemake(wd, "-n", "--", *targets)
    assert "Nothing to be done" in r2.stdout
