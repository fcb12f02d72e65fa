"""The pipeline on a real single-node SLURM (tests/cluster/start_slurm.sh) through
`--profile config/profiles/slurm`, against the same small grid run locally with `-j2`:

1. the figure and the summaries are identical (netCDF values exactly, PNG pixels);
2. a SLURM job cancelled mid-run (scancel) is completed by rerunning the same command, without
   touching the trajectories that had already finished and without a corrupt trajectory.

Skipped, saying why, if SLURM cannot be brought up here (conftest.py)."""
import re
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


def job_runs(wd: Path, jobid: str, batches) -> list[Path]:
    """The trajectories a simulation job writes: its batch, from its SLURM log (the job's
    command line names the rule simulate_<batch>), looked up in ``batches``
    (config_simulation_batches of the working directory's config)."""
    logs = list((wd / ".snakemake" / "slurm_logs").rglob(f"{jobid}.log"))
    if not logs:
        return []
    head = logs[0].read_text(errors="replace")[:20000]
    cmd = next((ln for ln in head.splitlines() if "--target-jobs" in ln), "")
    m = re.search(r"simulate_(b[0-9a-f]{10})", cmd)
    if not m:
        return []
    return [wd / "results" / "runs" / r / f"rep{k}.nc" for r, ks in batches[m.group(1)] for k in ks]


def wait_for(cond, timeout, what, proc, log):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        v = cond()
        if v:
            return v
        if proc.poll() is not None:
            raise AssertionError(f"snakemake ended (rc {proc.returncode}) before {what}:\n{tail(log)}")
        time.sleep(0.3)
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
    old = {j["i"] for j in squeue("i")}  # finished jobs of the other test stay listed 10 min

    def jobs():
        return [j for j in squeue("i", "T") if j["i"] not in old]

    with open(log, "w") as fh:
        proc = subprocess.Popen(snakemake_cmd(wd, *slurm_args(targets)), cwd=wd,
                                stdout=fh, stderr=subprocess.STDOUT, env=snakemake_env(),
                                start_new_session=True)
    try:
        # a SLURM simulation job mid-run: running, with at least one of its runs finished
        # (trajectory written) and at least one not
        def running_with_progress():
            for j in sorted((j for j in jobs() if j["T"] == "RUNNING"), key=lambda j: int(j["i"])):
                runs = job_runs(wd, j["i"], sim_batches)
                done = [f for f in runs if f.exists()]
                if 1 <= len(done) < len(runs):
                    return j["i"], done
            return None

        victim, victim_done = wait_for(running_with_progress, 600, "SLURM job mid-run", proc, log)
        subprocess.run(["scancel", victim], check=True, timeout=30)
        at_cancel = trajectories(wd)
        rc = proc.wait(timeout=900)
    except BaseException:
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
