"""Batches: the parameter points whose runs one simulation job simulates, and whose summaries
one summary job computes.

A fresh job process costs about 1.1-1.3 s before it starts work (Python, xarray, numba's
registry and cache): a paper-scale point summary is about a second of work and a paper-scale
run about 1.3 s, so one job per point (or per five replicates) spent a large share of its time
starting (docs/pipeline.md, "Costs"). A batch holds points used by exactly the same figures, so
building one figure (``snakemake fig3``) never waits for a batch that holds a point of another
figure only; within such a set the points (summaries) or runs (simulations) are split into
near-equal batches of at most ``summary_batch_size`` points or ``batch_size`` runs. The
partition depends only on the grid (never on the targets asked for), so a batch's name is stable
from one invocation to the next; a grid that gains or loses points of a figure set regroups that
set's batches.
"""
from __future__ import annotations

import hashlib
import math
from typing import Iterable, Mapping, Sequence

__all__ = ["BATCH_PATTERN", "DEFAULT_BATCH_POINTS", "DEFAULT_BATCH_RUNS", "summary_batches",
           "simulation_batches", "batch_of", "own_points", "config_batches",
           "config_simulation_batches"]

#: points per summary job unless the config's ``summary_batch_size`` says otherwise
DEFAULT_BATCH_POINTS = 16
#: runs (replicates of one or more points) per simulation job unless ``batch_size`` says otherwise
DEFAULT_BATCH_RUNS = 20

#: a batch name: ``b`` and ten hex digits of a hash of its members (run ids are ``r`` + ten)
BATCH_PATTERN = r"b[0-9a-f]{10}"


def _name(members: Sequence[str]) -> str:
    return "b" + hashlib.sha1(",".join(members).encode()).hexdigest()[:10]


def _figure_sets(points_by_figure: Mapping[str, Sequence[str]],
                 extra_points: Iterable[str] = ()) -> list[list[str]]:
    """The points grouped by the set of figures that use them: a list (ordered by the figure
    set) of sorted run-id lists."""
    used: dict[str, set[str]] = {}
    for fig, pts in points_by_figure.items():
        for rid in pts:
            used.setdefault(rid, set()).add(fig)
    for rid in extra_points:
        used.setdefault(rid, set())
    by_signature: dict[tuple[str, ...], list[str]] = {}
    for rid, figs in used.items():
        by_signature.setdefault(tuple(sorted(figs)), []).append(rid)
    return [sorted(by_signature[sig]) for sig in sorted(by_signature)]


def _near_equal(items: Sequence, max_size: int) -> list[Sequence]:
    """``items`` cut into ceil(n / max_size) consecutive parts whose sizes differ by at most one."""
    k = math.ceil(len(items) / max_size)
    q, r = divmod(len(items), k)
    parts, start = [], 0
    for i in range(k):
        parts.append(items[start:start + q + (i < r)])
        start += len(parts[-1])
    return parts


def _check_size(key: str, n) -> None:
    if int(n) != n or n < 1:
        raise ValueError(f"{key} must be an integer >= 1, got {n!r}")


def summary_batches(points_by_figure: Mapping[str, Sequence[str]], max_points: int,
                    extra_points: Iterable[str] = ()) -> dict[str, list[str]]:
    """``{batch name: [run ids]}``: every point of ``points_by_figure`` (and of
    ``extra_points``, points of no figure) in exactly one batch. Points used by the same set of
    figures share batches, sorted by run id and split into ceil(n / max_points) batches whose
    sizes differ by at most one. Raises ValueError for ``max_points`` < 1."""
    _check_size("summary_batch_size", max_points)
    batches: dict[str, list[str]] = {}
    for rids in _figure_sets(points_by_figure, extra_points):
        for members in _near_equal(rids, max_points):
            batches[_name(members)] = list(members)
    return batches


def simulation_batches(points_by_figure: Mapping[str, Sequence[str]], n_replicates: Mapping[str, int],
                       max_runs: int, extra_points: Iterable[str] = ()) -> dict[str, list[tuple[str, list[int]]]]:
    """``{batch name: [(run id, [replicates])]}``: every run (point, replicate) of
    ``points_by_figure`` and ``extra_points`` (``n_replicates[run id]`` replicates each, 0 to
    n - 1) in exactly one batch. The runs of points used by the same set of figures, ordered by
    run id then replicate, are split into ceil(n / max_runs) consecutive batches whose sizes
    differ by at most one (a point's replicates may fall into two batches). Raises ValueError for
    ``max_runs`` < 1."""
    _check_size("batch_size", max_runs)
    batches: dict[str, list[tuple[str, list[int]]]] = {}
    for rids in _figure_sets(points_by_figure, extra_points):
        runs = [(rid, k) for rid in rids for k in range(int(n_replicates[rid]))]
        if not runs:
            continue
        for part in _near_equal(runs, max_runs):
            members: dict[str, list[int]] = {}
            for rid, k in part:
                members.setdefault(rid, []).append(k)
            batches[_name([f"{rid}/{k}" for rid, k in part])] = list(members.items())
    return batches


def batch_of(batches: Mapping[str, Sequence[str]]) -> dict[str, str]:
    """``{run id: batch name}``, the inverse of :func:`summary_batches`."""
    return {rid: b for b, rids in batches.items() for rid in rids}


def own_points(grids: Mapping, reused: Mapping[str, Mapping]) -> dict[str, list[str]]:
    """``{figure: [run ids]}``: the points each figure stacks itself, in grid order.
    ``grids``: ``{figure: expand_grid(config, figure)}``; ``reused``: ``{figure:
    reused_sweeps(config, figure, grids)}`` (sweeps copied from another figure's summary do
    not count)."""
    own = {}
    for fig, g in grids.items():
        copied = list(reused.get(fig, {}))
        own[fig] = list(dict.fromkeys(g[~g["sweep"].isin(copied)]["run_id"]))
    return own


def _grids_and_own(config, grids, reused, own):
    from .grid import expand_grid, figure_names, reused_sweeps

    grids = dict(grids or {})
    for fig in figure_names(config):
        if fig not in grids:
            grids[fig] = expand_grid(config, fig)
    if own is None:
        if reused is None:
            reused = {fig: reused_sweeps(config, fig, grids) for fig in grids}
        own = own_points(grids, reused)
    every = sorted({rid for g in grids.values() for rid in g["run_id"]})
    return own, every


def config_batches(config, grids: Mapping | None = None, reused: Mapping | None = None,
                   own: Mapping | None = None) -> dict[str, list[str]]:
    """The summary batches of a pipeline config: :func:`summary_batches` of the points each
    figure stacks itself (:func:`own_points`), at most ``summary_batch_size`` points each.
    Already built (optional): ``grids`` (``{figure: expand_grid(config, figure)}``), ``reused``
    (``{figure: reused_sweeps(...)}``) or ``own`` (:func:`own_points` of them)."""
    own, every = _grids_and_own(config, grids, reused, own)
    return summary_batches(own, config.get("summary_batch_size", DEFAULT_BATCH_POINTS), extra_points=every)


def config_simulation_batches(config, grids: Mapping | None = None, reused: Mapping | None = None,
                              own: Mapping | None = None, n_replicates: Mapping[str, int] | None = None
                              ) -> dict[str, list[tuple[str, list[int]]]]:
    """The simulation batches of a pipeline config: :func:`simulation_batches` over the same
    figure sets as :func:`config_batches` (same optional arguments), at most ``batch_size`` runs
    each. ``n_replicates``: ``{run id: replicates}`` of the run table (default: built from the
    config)."""
    own, every = _grids_and_own(config, grids, reused, own)
    if n_replicates is None:
        from .grid import run_table

        n_replicates = dict(zip(*[run_table(config)[c] for c in ("run_id", "n_replicates")]))
    return simulation_batches(own, n_replicates, config.get("batch_size", DEFAULT_BATCH_RUNS), extra_points=every)
