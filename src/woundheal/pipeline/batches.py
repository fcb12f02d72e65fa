"""Summary batches: the parameter points whose summaries one job computes.

A point summary is about a second of work at paper scale against a process start-up of about
1.3 s (Python, xarray, numba's registry and cache), so one job per point spent more than half
of its time starting (docs/pipeline.md, "Costs"). A batch is a set of points used by exactly the
same figures, so building one figure (``snakemake fig3``) never waits for a batch that holds a
point of another figure only; within such a set the points are split into near-equal batches of
at most ``max_points``. The partition depends only on the grid (never on the targets asked
for), so a batch's name is stable from one invocation to the next.
"""
from __future__ import annotations

import hashlib
import math
from typing import Iterable, Mapping, Sequence

__all__ = ["BATCH_PATTERN", "DEFAULT_BATCH_POINTS", "summary_batches", "batch_of", "config_batches"]

#: points per summary job unless the config's ``summary_batch_size`` says otherwise
DEFAULT_BATCH_POINTS = 16

#: a batch name: ``b`` and ten hex digits of a hash of its members (run ids are ``r`` + ten)
BATCH_PATTERN = r"b[0-9a-f]{10}"


def _name(members: Sequence[str]) -> str:
    return "b" + hashlib.sha1(",".join(members).encode()).hexdigest()[:10]


def summary_batches(points_by_figure: Mapping[str, Sequence[str]], max_points: int,
                    extra_points: Iterable[str] = ()) -> dict[str, list[str]]:
    """``{batch name: [run ids]}``: every point of ``points_by_figure`` (and of
    ``extra_points``, points of no figure) in exactly one batch. Points used by the same set of
    figures share batches, sorted by run id and split into ceil(n / max_points) batches whose
    sizes differ by at most one. Raises ValueError for ``max_points`` < 1."""
    if int(max_points) != max_points or max_points < 1:
        raise ValueError(f"summary_batch_size must be an integer >= 1, got {max_points!r}")
    used: dict[str, set[str]] = {}
    for fig, pts in points_by_figure.items():
        for rid in pts:
            used.setdefault(rid, set()).add(fig)
    for rid in extra_points:
        used.setdefault(rid, set())
    by_signature: dict[tuple[str, ...], list[str]] = {}
    for rid, figs in used.items():
        by_signature.setdefault(tuple(sorted(figs)), []).append(rid)
    batches: dict[str, list[str]] = {}
    for sig in sorted(by_signature):
        rids = sorted(by_signature[sig])
        k = math.ceil(len(rids) / max_points)
        q, r = divmod(len(rids), k)
        start = 0
        for i in range(k):
            members = rids[start:start + q + (i < r)]
            start += len(members)
            batches[_name(members)] = members
    return batches


def batch_of(batches: Mapping[str, Sequence[str]]) -> dict[str, str]:
    """``{run id: batch name}``, the inverse of :func:`summary_batches`."""
    return {rid: b for b, rids in batches.items() for rid in rids}


def config_batches(config, grids: Mapping | None = None) -> dict[str, list[str]]:
    """The summary batches of a pipeline config: :func:`summary_batches` of the points each
    figure stacks itself (sweeps it copies from another figure's summary,
    :func:`woundheal.pipeline.grid.reused_sweeps`, do not count), at most
    ``summary_batch_size`` points each. ``grids``: ``{figure: expand_grid(config, figure)}``
    already built (optional)."""
    from .grid import expand_grid, figure_names, reused_sweeps

    grids = dict(grids or {})
    own = {}
    for fig in figure_names(config):
        if fig not in grids:
            grids[fig] = expand_grid(config, fig)
        g = grids[fig]
        copied = list(reused_sweeps(config, fig, grids))
        own[fig] = list(dict.fromkeys(g[~g["sweep"].isin(copied)]["run_id"]))
    every = {rid for g in grids.values() for rid in g["run_id"]}
    return summary_batches(own, config.get("summary_batch_size", DEFAULT_BATCH_POINTS), extra_points=sorted(every))
