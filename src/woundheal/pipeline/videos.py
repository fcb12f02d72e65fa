"""The videos of the config (``config["videos"]``, S1-S6; docs/pipeline.md, "Videos"): each
panel resolved to the run it shows, the runs only the videos need, and the render job of one
video (the drawing itself: :mod:`woundheal.figures.video`)."""
from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Mapping, Sequence

from .grid import (DEFAULT_SEED_BASE, ConfigError, canonical_json, merge_scenes, point_params,
                   run_id, run_table, same_value, scene_of, seed_for, sweeps_of)
from .joblog import job_log

__all__ = ["VIDEO_SETTINGS", "VIDEO_RUNS_DIR", "video_names", "video_settings", "video_panels",
           "video_runs", "check_videos", "render_video_job"]

#: rendering settings of ``config["videos"]`` and their defaults (every other key is a video)
VIDEO_SETTINGS = dict(format="auto", fps=12, max_frames=150, dpi=100, panel_size=4.0,
                      view_radii=2.5, arrow_spacing=3.0)


#: where runs that only the videos need are written (reduced scales only; see video_panels)
VIDEO_RUNS_DIR = "results/videos/runs"


def video_names(config) -> list[str]:
    """The videos declared under ``config["videos"]`` (``s1`` ... ``s6``), in config order."""
    return [k for k in (config.get("videos") or {}) if k not in VIDEO_SETTINGS]


def video_settings(config) -> dict:
    """Rendering settings of the videos (:data:`VIDEO_SETTINGS` updated from the config)."""
    v = config.get("videos") or {}
    return {k: v.get(k, d) for k, d in VIDEO_SETTINGS.items()}


def _video_where(video, i, panel) -> str:
    label = panel.get("label") if isinstance(panel, Mapping) else None
    return f"videos/{video}/panels[{i}]" + (f" ({label!r})" if label else "")


def _select_point(config, video, i, panel, paper_sw, ref) -> dict:
    """The grid cell of ``paper_sw`` (the sweep at paper scale) that ``panel["select"]`` picks:
    every swept key must be given (unless its grid has one value) and match a grid value."""
    where = _video_where(video, i, panel)
    sel = dict(panel.get("select") or {})
    grid = paper_sw["grid"]
    unknown = [k for k in sel if k not in grid]
    if unknown:
        raise ConfigError(f"{where}/select: {', '.join(map(repr, unknown))} not swept by {ref} "
                          f"(its swept keys: {', '.join(grid) or 'none'})")
    point = {}
    for k, values in grid.items():
        if k in sel:
            hit = [v for v in values if same_value(v, sel[k])]
            if not hit:
                raise ConfigError(f"{where}/select: {k} = {sel[k]!r} matches no run of {ref} "
                                  f"(its {k} values: {', '.join(map(str, values))})")
            point[k] = hit[0]
        elif len(values) == 1:
            point[k] = values[0]
        else:
            raise ConfigError(f"{where}/select: {ref} sweeps {k} over {', '.join(map(str, values))}; "
                              f"select one value of {k}")
    return point


def video_panels(config, video: str, table=None, paper_table=None) -> list[dict]:
    """The panels of one video, each resolved to a run: ``label``, ``source`` (the sweep and
    selection, or ``params``), ``run_id``, ``path`` of its replicate 0 (the videos show
    replicate 0), ``in_table`` (the run is a point of :func:`run_table` that records geometry,
    i.e. simulated for a figure anyway: ``path`` is ``results/runs/<run_id>/rep0.nc``) and, for
    runs that are not (at a reduced scale a thinned grid may drop the point, or keep it only in
    sweeps without geometry), ``run`` = the run-table-style row (``params``, ``scene`` with
    geometry, ``seeds``) that the workflow simulates for the videos alone, to
    ``results/videos/runs/<run_id>/rep0.nc`` (so it never clashes with a figure's run). At the
    paper scale every panel is a figure's run.

    A panel names either ``sweep: <figure>/<sweep>`` with ``select`` (one value per swept key,
    matched against the sweep's *paper-scale* grid, so a selection means the same run at every
    scale; the run itself gets the current scale's held values), or explicit ``params`` (a
    parameter point, treated like a grid cell), which must be a run of the paper-scale pipeline.
    Either way the run must record per-frame geometry. Raises :class:`ConfigError` naming the
    video and panel."""
    videos = config.get("videos") or {}
    if video not in video_names(config):
        raise ConfigError(f"videos: unknown video '{video}' (known: {', '.join(video_names(config))})")
    spec = videos[video] or {}
    panels = spec.get("panels") or []
    if not panels:
        raise ConfigError(f"videos/{video}/panels: a video needs at least one panel")
    if table is None:
        table = run_table(config)
    scenes = dict(zip(table["run_id"], table["scene"]))
    paper = dict(config, scale="paper")
    seeds = config.get("seeds") or {}
    base, common = int(seeds.get("base", DEFAULT_SEED_BASE)), bool(seeds.get("common", True))
    out = []
    for i, panel in enumerate(panels):
        where = _video_where(video, i, panel)
        if not isinstance(panel, Mapping):
            raise ConfigError(f"{where}: a panel is a mapping with 'sweep' (+ 'select') or 'params'")
        if ("sweep" in panel) == ("params" in panel):
            raise ConfigError(f"{where}: give either 'sweep' (with 'select') or 'params', not "
                              f"{'both' if 'sweep' in panel else 'neither'}")
        if "sweep" in panel:
            ref = str(panel["sweep"])
            fig, _, sname = ref.partition("/")
            if fig not in config.get("figures", {}) or sname not in config["figures"][fig].get("sweeps", {}):
                known = ", ".join(f"{fig}/{s}" for s in config.get("figures", {}).get(fig, {}).get("sweeps", {}))
                raise ConfigError(f"{where}/sweep: unknown sweep '{ref}'"
                                  + (f" (sweeps of {fig}: {known})" if known else
                                     f" (figures: {', '.join(config.get('figures', {}))})"))
            point = _select_point(config, video, i, panel, sweeps_of(paper, fig)[sname], ref)
            sw = sweeps_of(config, fig)[sname]
            scene = scene_of(config, sw)
            if not scene.get("output_geometry"):
                raise ConfigError(f"{where}/sweep: the runs of {ref} do not record per-frame geometry "
                                  "(its scene has output_geometry: false); a video needs a sweep "
                                  "with output_geometry: true")
            source = ref + "".join(f" {k}={v}" for k, v in point.items())
        else:
            point = dict(panel["params"] or {})
            sw = dict(grid={}, held={}, replicates=1, scene={}, dims=[])
            scene = dict(scene_of(config, sw), output_geometry=True)
            source = "params " + ", ".join(f"{k}={v}" for k, v in point.items())
        try:
            full = point_params(config, sw, point)
            canon = canonical_json(full)
        except Exception as e:  # ParamError names the key
            raise ConfigError(f"{where}: {e}") from None
        rid = run_id(full)
        row = dict(label=str(panel.get("label") or source), source=source, run_id=rid,
                   path=f"results/runs/{rid}/rep0.nc",
                   in_table=rid in scenes and bool(json.loads(scenes[rid]).get("output_geometry")))
        if "params" in panel:
            if paper_table is None:
                paper_table = table if config.get("scale", "paper") == "paper" else run_table(paper)
            prid = run_id(point_params(paper, sw, point))
            pscenes = dict(zip(paper_table["run_id"], paper_table["scene"]))
            if prid not in pscenes:
                raise ConfigError(f"{where}/params: {source[7:]} matches no run of the pipeline "
                                  "(no figure sweep simulates it); name a sweep, or add one")
            if not json.loads(pscenes[prid]).get("output_geometry"):
                raise ConfigError(f"{where}/params: run {prid} ({source[7:]}) does not record "
                                  "per-frame geometry (output_geometry is false for every sweep using it)")
        if not row["in_table"]:
            row["path"] = f"{VIDEO_RUNS_DIR}/{rid}/rep0.nc"
            row["run"] = dict(run_id=rid, n_replicates=1, params=canon,
                              scene=json.dumps(scene, sort_keys=True),
                              users=f"videos/{video}", seeds=json.dumps([seed_for(full, 0, base, common)]))
        out.append(row)
    return out


def video_runs(config, table=None, panels: Mapping | None = None) -> dict[str, dict]:
    """Runs that only the videos need (their point is not in :func:`run_table`: at a reduced
    scale a sweep's thinned grid may drop it; at the paper scale there are none): ``{run_id:
    row}`` with the row of :func:`run_table`'s form, scenes merged across videos."""
    if panels is None:
        table = run_table(config) if table is None else table
        panels = {v: video_panels(config, v, table) for v in video_names(config)}
    out: dict[str, dict] = {}
    for v, rows in panels.items():
        for r in rows:
            if r["in_table"]:
                continue
            row = dict(r["run"])
            if row["run_id"] in out:
                prev = out[row["run_id"]]
                row["scene"] = json.dumps(merge_scenes([json.loads(prev["scene"]), json.loads(row["scene"])]),
                                          sort_keys=True)
                row["users"] = " ".join(sorted(set(prev["users"].split()) | {f"videos/{v}"}))
            out[row["run_id"]] = row
    return out


def check_videos(config, table=None) -> dict[str, list[dict]]:
    """Resolve every video's panels (:func:`video_panels`); ``{video: panels}``. Raises
    :class:`ConfigError` naming the video and panel."""
    table = run_table(config) if table is None else table
    return {v: video_panels(config, v, table) for v in video_names(config)}


def render_video_job(spec: dict, trajectories: Sequence, out, log_path=None) -> Path:
    """One video of the workflow (``workflow/rules/videos.smk``): ``spec`` = the video's config
    entry resolved by :func:`video_panels` (``title``, ``tractions``, ``columns``, ``panels``
    with ``label`` and ``source``, and the settings of :data:`VIDEO_SETTINGS`),
    ``trajectories`` = replicate 0 of each panel's run, in panel order; drawn by
    :func:`woundheal.figures.video.render_video`. Progress goes to ``log_path``."""
    from ..figures.video import PanelSpec, render_video

    panels = spec["panels"]
    if len(panels) != len(trajectories):
        raise ValueError(f"{len(panels)} panels but {len(trajectories)} trajectories")
    with job_log(log_path, also=("woundheal.video",)):
        vlog = logging.getLogger("woundheal.video")
        for p, path in zip(panels, trajectories):
            vlog.info("panel %r: %s -> %s", p["label"], p["source"], path)
        s = {k: spec.get(k, d) for k, d in VIDEO_SETTINGS.items()}
        return render_video([PanelSpec(t, p["label"], p["source"]) for p, t in zip(panels, trajectories)],
                            out, title=spec.get("title", ""), columns=spec.get("columns"),
                            fps=s["fps"], max_frames=s["max_frames"], dpi=s["dpi"],
                            panel_size=s["panel_size"], tractions=bool(spec.get("tractions", True)),
                            view_radii=s["view_radii"], arrow_spacing=s["arrow_spacing"])
