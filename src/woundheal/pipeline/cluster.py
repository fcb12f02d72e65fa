"""Resource requests of the workflow's jobs on a cluster (runtime in minutes, memory in MB), from
the Snakemake ``benchmark:`` files measured on this project's machine (docs/cluster.md).

SLURM kills a job that outlives its time limit or (with memory enforcement) its memory, so these
are upper bounds, not means: the measured maximum of each cost, scaled by the tissue size N and
the number of steps, times a safety factor for a slower or busier node; ``attempt`` (Snakemake's
retry counter, ``retries:`` in the slurm profile) doubles them on a retry after a TIMEOUT or
OUT_OF_MEMORY. They only matter for the cluster executors: the local executor ignores runtime and
uses mem_mb only against a ``--resources mem_mb=`` limit.

What a simulation job costs (one process, ``n`` replicates, docs/pipeline.md):

- start-up (imports, numba cache): 2.8 s on a quiet node, up to 8 s under load;
- per replicate: building the tissue (3.8 s at N = 150, grows like N) and ``t_max / dt`` steps
  at most (6,000 at the paper's t_max = 360 min; runs that close stop earlier) of 3 ms at
  N = 150 (grows like N);
- memory: the interpreter with numpy/scipy/numba/xarray (~250 MB), plus the recorded trajectory,
  largest with geometry and substrate displacements every frame.
"""
from __future__ import annotations

import json
import math
from functools import lru_cache
from typing import Mapping

# ---------------------------------------------------------------- measured (docs/cluster.md)
# CPU seconds and max_rss of paper-scale jobs (results/benchmarks, 5 replicates each, censored
# runs of 6,000 steps): N = 150 with no recorded geometry 90 s / 259 MB; with geometry every 10
# steps 139 s / 625 MB; with geometry and substrate displacements every 10 steps 155 s /
# 1,022 MB; N = 250 with displacements every 100 steps 182 s / 333 MB. Point summaries: 5
# replicates with geometry 5 s / 761 MB; 10 with geometry and displacements 50 s / 2,736 MB.
STARTUP_S = 8.0           # per job: imports + numba cache (2.8 s quiet, up to 8 s loaded)
TISSUE_S_PER_CELL = 0.04  # building a wounded tissue (3.8 s at N = 150 quiet, 6 s loaded)
STEP_S_PER_CELL = 3.5e-5  # CPU s per step and cell: 5 ms at N = 150, 6 ms at N = 250
BASE_MEM_MB = 260         # the interpreter with the scientific stack (max_rss 240-260 MB)
GEOMETRY_MB_PER_FRAME = 0.6   # per recorded geometry frame at N = 150 (scales with N)
SUBSTRATE_MB_PER_FRAME = 0.7  # per stored substrate frame at N = 150 (the lattice grows with N)
SUMMARY_BASE_MB = 400     # woundheal.observables imported
SUMMARY_SUBSTRATE_FACTOR = 4.7  # tractions from every stored frame: 4.7x the frames' size
SUMMARY_S_PER_REP = 10.0  # CPU s per replicate of a point summary at N = 150 (5 s measured)
SAFETY = 2.0              # runtime: a slower CPU, a busy file system
MEM_SAFETY = 1.5          # memory: measured maxima are per job, the scene sets the size
FIGURE_MEM_MB = 1000      # summarize_figure / render: small netCDFs, matplotlib
FIGURE_RUNTIME_MIN = 10
FIELDS_MEM_MB = 3000      # figure_fields: whole trajectories of a few points, traction grids
FIELDS_RUNTIME_MIN = 30


@lru_cache(maxsize=None)
def _params(params_json: str, scene_json: str):
    from ..model.params import Params

    d = dict(json.loads(params_json))
    d.update(json.loads(scene_json))
    return Params.from_dict(d)


def _p(run: Mapping):
    """The Params of a run-table row (``woundheal.pipeline.grid.run_table``: params, scene as JSON)."""
    params, scene = run["params"], run["scene"]
    if not isinstance(params, str):
        params = json.dumps(params, sort_keys=True)
    if not isinstance(scene, str):
        scene = json.dumps(scene, sort_keys=True)
    return _params(params, scene)


def max_steps(run: Mapping) -> int:
    p = _p(run)
    return int(math.ceil(p.t_max * 60.0 / p.dt))


def frames(run: Mapping) -> tuple[int, int]:
    """(geometry frames, substrate frames) a run records at most."""
    p = _p(run)
    n = max_steps(run) // max(1, int(p.frame_interval)) + 1
    geo = n if p.output_geometry else 0
    sub = (n // max(1, int(p.substrate_every)) + 1) if p.output_substrate else 0
    return geo, sub


def _recorded_mb(run: Mapping) -> tuple[float, float]:
    """(geometry MB, substrate MB) a run holds in memory at most."""
    geo, sub = frames(run)
    scale = _p(run).N / 150.0
    return scale * geo * GEOMETRY_MB_PER_FRAME, scale * sub * SUBSTRATE_MB_PER_FRAME


def _round_mb(mb: float) -> int:
    return int(100 * math.ceil(mb / 100.0))


def simulate_mem_mb(run: Mapping, attempt: int = 1) -> int:
    """Memory of a simulation job (replicates run one after the other: the largest one counts)."""
    geo, sub = _recorded_mb(run)
    return _round_mb(MEM_SAFETY * (BASE_MEM_MB + geo + sub) * attempt)


def _run_s(run: Mapping) -> float:
    """Estimated CPU seconds of one run of a point (tissue build and every step to t_max)."""
    return _p(run).N * (TISSUE_S_PER_CELL + STEP_S_PER_CELL * max_steps(run))


def simulate_runtime_min(run: Mapping, n_replicates: int, attempt: int = 1) -> int:
    """Time limit of a simulation job of ``n_replicates`` runs, in minutes."""
    return simulate_batch_runtime_min([(run, n_replicates)], attempt)


def simulate_batch_mem_mb(points, attempt: int = 1) -> int:
    """Memory of a simulation batch, ``points`` = [(run-table row, replicates)]: runs go one
    after the other, so the largest one counts."""
    return max(simulate_mem_mb(run, attempt) for run, _ in points)


def simulate_batch_runtime_min(points, attempt: int = 1) -> int:
    """Time limit of a simulation batch, ``points`` = [(run-table row, replicates)], in minutes:
    one start-up, then every run."""
    s = STARTUP_S + sum(n * _run_s(run) for run, n in points)
    return max(2, int(math.ceil(SAFETY * s * attempt / 60.0)))


def summarize_mem_mb(run: Mapping, attempt: int = 1) -> int:
    """Memory of a point summary (trajectories are read one at a time)."""
    geo, sub = _recorded_mb(run)
    mb = SUMMARY_BASE_MB + BASE_MEM_MB + geo + SUMMARY_SUBSTRATE_FACTOR * sub
    return _round_mb(MEM_SAFETY * mb * attempt)


def summarize_runtime_min(run: Mapping, attempt: int = 1) -> int:
    """Time limit of one point's summary, in minutes."""
    return summarize_batch_runtime_min([run], attempt)


def summarize_batch_mem_mb(runs_of_batch, attempt: int = 1) -> int:
    """Memory of a batch of point summaries: points are summarized one after another."""
    return max(summarize_mem_mb(r, attempt) for r in runs_of_batch)


def summarize_batch_runtime_min(runs_of_batch, attempt: int = 1) -> int:
    """Time limit of a batch of point summaries: one start-up, then every point's replicates."""
    s = STARTUP_S + sum(int(r["n_replicates"]) * SUMMARY_S_PER_REP * _p(r).N / 150.0
                        for r in runs_of_batch)
    return max(2, int(math.ceil(SAFETY * s * attempt / 60.0)))


# Snakemake resource callables (the `resources:` of workflow/rules/*.smk). Each takes the
# workflow's run table ``{run_id: row}`` and returns a function of (wildcards, attempt).
def simulate_mem(runs: Mapping):
    return lambda wildcards, attempt: simulate_mem_mb(runs[wildcards.run_id], attempt)


def simulate_runtime(runs: Mapping, n_replicates: int):
    return lambda wildcards, attempt: simulate_runtime_min(runs[wildcards.run_id], n_replicates, attempt)


def simulate_batch_mem(points):
    """``points``: [(run-table row, replicates)] of one simulation batch (a rule per batch)."""
    return lambda wildcards, attempt: simulate_batch_mem_mb(points, attempt)


def simulate_batch_runtime(points):
    return lambda wildcards, attempt: simulate_batch_runtime_min(points, attempt)


def summarize_batch_mem(runs: Mapping, batches: Mapping):
    """``batches``: ``{batch: [run ids]}`` (woundheal.pipeline.batches)."""
    return lambda wildcards, attempt: summarize_batch_mem_mb([runs[r] for r in batches[wildcards.batch]], attempt)


def summarize_batch_runtime(runs: Mapping, batches: Mapping):
    return lambda wildcards, attempt: summarize_batch_runtime_min([runs[r] for r in batches[wildcards.batch]], attempt)
