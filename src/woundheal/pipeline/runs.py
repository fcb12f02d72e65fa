"""Running the points of the pipeline: the replicates of one or more parameter points simulated in
one process, one trajectory file each (``results/runs/<run_id>/rep<k>.nc``); a run the model cannot
complete is recorded as a failed run, never a crash of the workflow."""
from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Iterable, Mapping

from ..model import model_errors
from .grid import DEFAULT_SEED_BASE, canonical_json, run_id, seed_for
from .joblog import job_log, log

__all__ = ["failed_run", "run_point", "run_batch"]


def failed_run(params, seed: int, rid: str, replicate: int, error: BaseException) -> "xarray.Dataset":
    """The record of a run the model could not complete (a ``SimulationError`` such as a folded
    cell, or a ``TissueError`` at wounding): no frames, NaN closure, attributes ``failed = 1``
    and the error. Kept so that failures are counted in summaries, never silently dropped."""
    import numpy as np
    import xarray as xr

    from .. import __version__

    nan = xr.Variable((), np.nan, dict(units="min"))
    return xr.Dataset(
        dict(closure_time=nan, closure_time_5pct=nan,
             initial_wound_area=xr.Variable((), np.nan, dict(units="um^2"))),
        attrs=dict(params=params.to_json(), seed=int(seed), run_id=rid, replicate=int(replicate),
                   failed=1, closed=0, censored=0, error_type=type(error).__name__,
                   error=str(error)[:2000], stop_reason=f"error: {type(error).__name__}",
                   woundheal_version=__version__, n_steps=0))


def run_point(params_dict: Mapping, replicates: Iterable[int], out_paths: Iterable, seeds=None,
              log_path=None, seed_base: int = DEFAULT_SEED_BASE, common: bool = True,
              on_error: str = "record", tissue_cache=None, compression: str = "integers") -> list[Path]:
    """Simulate several replicates of one parameter point in this process, one netCDF each.

    ``params_dict``: Params overrides (scene switches included); ``replicates``: replicate
    indices; ``out_paths``: one trajectory path per replicate (written atomically by
    :func:`woundheal.model.trajectory.write`); ``seeds``: explicit seeds, default
    :func:`seed_for` of each replicate. Start-up (imports, numba cache) is paid once per call,
    which is why the workflow batches replicates per job. Progress goes to ``log_path``.

    ``on_error``: what a model failure of one replicate (``SimulationError``, ``TissueError``,
    ``MeshError``: a folded cell, a wound that cannot be cut) does: ``"record"`` writes
    :func:`failed_run` in its place and goes on; ``"stop"`` raises. Any other exception (a bug)
    always raises. ``tissue_cache``: folder of cached initial tissues (``woundheal.model.tissue_cache``:
    replicate k of every point that shares the tissue parameters starts from the same tissue, so
    it is built once); None builds every tissue. ``compression``: what the trajectory files
    compress (:data:`woundheal.model.trajectory.COMPRESSION`)."""
    _check_on_error(on_error)
    replicates, out_paths, seeds = _plan(params_dict, replicates, out_paths, seeds, seed_base, common)
    with job_log(log_path):
        _run_point(params_dict, replicates, out_paths, seeds, on_error, tissue_cache, compression)
    return out_paths


def run_batch(points: Iterable[Mapping], log_path=None, seed_base: int = DEFAULT_SEED_BASE,
              common: bool = True, on_error: str = "record", tissue_cache=None,
              compression: str = "integers") -> list[Path]:
    """Simulate the runs of several parameter points in this process (one job of the workflow:
    start-up is paid once for all of them), one after another, into one log.

    ``points``: mappings with ``params`` (Params overrides), ``replicates`` (indices) and
    ``out`` (one trajectory path per replicate), as for :func:`run_point`, whose other arguments
    apply to every point. Returns every path written, in order."""
    _check_on_error(on_error)
    # every point checked before any runs, so a bad entry costs no simulation
    jobs = [(p["params"], *_plan(p["params"], p["replicates"], p["out"], None, seed_base, common))
            for p in points]
    written: list[Path] = []
    with job_log(log_path):
        log.info("batch of %d point(s), %d run(s)", len(jobs), sum(len(j[1]) for j in jobs))
        t0 = time.perf_counter()
        for params_dict, reps, outs, seeds in jobs:
            _run_point(params_dict, reps, outs, seeds, on_error, tissue_cache, compression)
            written += outs
        log.info("%d run(s) of %d point(s) simulated in %.1f s", len(written), len(jobs),
                 time.perf_counter() - t0)
    return written


def _check_on_error(on_error: str) -> None:
    if on_error not in ("record", "stop"):
        raise ValueError(f"on_error must be 'record' or 'stop', got {on_error!r}")


def _plan(params_dict, replicates, out_paths, seeds, seed_base, common):
    """(replicates, output paths, seeds) of one point, checked: one path per replicate; seeds
    default to :func:`seed_for` of each replicate."""
    replicates, out_paths = list(replicates), [Path(p) for p in out_paths]
    if len(replicates) != len(out_paths):
        raise ValueError(f"{len(replicates)} replicates but {len(out_paths)} output paths")
    seeds = list(seeds) if seeds is not None else [seed_for(params_dict, r, seed_base, common)
                                                  for r in replicates]
    return replicates, out_paths, seeds


def _run_point(params_dict, replicates, out_paths, seeds, on_error, tissue_cache, compression):
    t_import = time.perf_counter()
    from ..model.params import Params
    from ..model.simulation import simulate
    from ..model.trajectory import check_compression, write

    check_compression(compression)  # before any replicate runs
    params = Params.from_dict(dict(params_dict))
    rid = run_id(params_dict)
    log.info("run %s: %d replicate(s) %s, imports %.2f s; params %s", rid, len(replicates),
             replicates, time.perf_counter() - t_import, canonical_json(params_dict))
    for rep, seed, out in zip(replicates, seeds, out_paths):
        t0 = time.perf_counter()
        last = [t0]

        def progress(step, n_max, frac, _rep=rep):
            now = time.perf_counter()
            if now - last[0] > 30.0:
                last[0] = now
                log.info("  rep %d: step %d/%d A/A0 = %.3f (%.0f s)", _rep, step, n_max, frac, now - t0)

        log.info("rep %d (seed %d) -> %s", rep, seed, out)
        try:
            ds = simulate(params, seed=seed, progress=progress, tissue_cache=tissue_cache)
        except model_errors() as e:
            log.error("run %s rep %d (seed %d) failed: %s: %s", rid, rep, seed, type(e).__name__, e)
            if on_error == "stop":
                raise
            write(failed_run(params, seed, rid, rep, e), out, compression)
            log.info("rep %d recorded as failed -> %s", rep, out)
            continue
        except Exception as e:
            log.error("run %s rep %d (seed %d) failed: %s", rid, rep, seed, e)
            raise
        ds.attrs["run_id"] = rid
        ds.attrs["replicate"] = int(rep)
        write(ds, out, compression)
        tc = float(ds["closure_time"])
        log.info("rep %d done: %s, %d steps, %.1f s wall", rep,
                 f"t_c = {tc:.1f} min" if math.isfinite(tc) else "censored (not closed by t_max)",
                 int(ds.attrs.get("n_steps", -1)), time.perf_counter() - t0)

