"""The figure pipeline's logic: grids, run identity, seeds, batched runs, summaries, figures.

The Snakemake workflow (top-level ``Snakefile``, ``workflow/rules/*.smk``) is a thin layer over
this module, so everything here runs and is tested without Snakemake (``docs/pipeline.md``).

Vocabulary
----------
figure
    a key of ``config["figures"]`` (``fig1`` ... ``s15``); one output folder ``results/<figure>/``.
sweep
    one panel's grid inside a figure: ``grid`` (swept keys and their values), ``held``
    (parameters fixed for the sweep), ``replicates`` and ``scene`` (what the runs must record).
point
    one cell of a sweep's grid; its canonical parameter set defines the run id.
run
    one replicate of one point: ``results/runs/<run_id>/rep<k>.nc``.

Run identity and seeds
----------------------
:func:`canonical_params` validates a parameter set through :class:`woundheal.Params`, resets
parameters the model ignores for that set (e.g. ``AR`` for a circle, ``kappa_star`` under
stochastic switching), drops the scene switches (which do not change the dynamics) and keeps
only the non-default values. :func:`run_id` is a short sha256 of that canonical set, so equal
physics gives an equal id whichever figure asks for it. :func:`seed_for` uses common random
numbers by default (spec A46): replicate *k* has the same seed in every grid cell of every
figure, so paired comparisons (mode against mode, T1 on against off) start from the same
random initial tissue whenever the tissue's own parameters (N, p0, R, shape) agree.
"""
from __future__ import annotations

import functools
import hashlib
import json
import logging
import math
import time
from pathlib import Path
from typing import Any, Iterable, Mapping

from .params import CALIBRATION_VERSION

__all__ = [
    "load_config", "read_config_file", "validate_config", "check_config", "figure_names", "sweeps_of", "sweep_points", "point_params",
    "canonical_params", "run_id", "seed_for", "expand_grid", "run_table", "replicate_chunks",
    "run_point", "model_errors", "summarize_run", "summarize_point", "summarize_figure", "read_summary",
    "write_summary", "render_figure", "SCENE_KEYS", "SERIES",
    "VIDEO_SETTINGS", "video_names", "video_settings", "video_panels", "video_runs", "check_videos",
]

log = logging.getLogger("woundheal.pipeline")

#: parameters that only choose what a run records: excluded from the run id, merged per run
SCENE_KEYS = ("output_geometry", "output_substrate", "substrate_every", "strain_energy_every",
              "frame_interval")
#: sweep keys that are not Params fields
DERIVED_KEYS = ("mode", "p0")
#: time series kept in the per-run summaries (name in summary: trajectory variable)
#: (prefixed ``ts_`` so they never clash with the scalar observables of the same quantity)
SERIES = {
    "ts_area_fraction": "wound_area",           # divided by A(0)
    "ts_purse_string_fraction": "purse_string_fraction",
    "ts_strain_energy": "substrate_strain_energy",
    "ts_tissue_energy": "tissue_energy",
    "ts_adhesion_energy": "adhesion_energy",
    "ts_mean_shape_index": "mean_shape_index",
    "ts_sd_shape_index": "sd_shape_index",
}
DEFAULT_SEED_BASE = 20240607
# the f_p calibration version is part of every run's identity (a calibrated f_p is a marker)
_ID_SALT = f"woundheal-run-v1-fp{CALIBRATION_VERSION}"
_SEED_SALT = "woundheal-seed-v1"
SCALES = ("paper", "quick", "tiny", "ci")


class ConfigError(ValueError):
    """A pipeline configuration that cannot be expanded; the message names the offending key."""


# ============================================================================ configuration
def repo_root() -> Path:
    """The checkout holding ``config/config.yaml`` (the package is installed editable)."""
    return Path(__file__).resolve().parents[2]


def load_config(path=None, overrides: Mapping | None = None) -> dict:
    """The pipeline config (default ``config/config.yaml``), recursively updated with
    ``overrides`` the way Snakemake merges ``--configfile``/``--config``; checked against the
    schema (:func:`validate_config`) and :func:`check_config`."""
    path = Path(path) if path else repo_root() / "config" / "config.yaml"
    cfg = read_config_file(path)
    if overrides:
        _update(cfg, overrides)
    if (repo_root() / SCHEMA).is_file():  # a checkout (the schema is not package data)
        validate_config(cfg)
    check_config(cfg)
    return cfg


def read_config_file(path) -> dict:
    """A YAML config file as a dict; a missing or unreadable file, a YAML syntax error or a
    top-level key given twice raises :class:`ConfigError`, one line naming the file and line
    (the Snakefile calls this on ``config/config.yaml`` before Snakemake reads it, whose own
    message names neither)."""
    from .params import ParamError, read_yaml_mapping

    try:
        return read_yaml_mapping(path, "a config file")[0]
    except ParamError as e:
        raise ConfigError(str(e)) from None


SCHEMA = "workflow/schemas/config.schema.yaml"


def validate_config(config, schema=None) -> None:
    """``config`` against the workflow's JSON schema (default ``workflow/schemas/
    config.schema.yaml`` of this checkout; a path or the loaded schema). The first error raises
    :class:`ConfigError` as one line naming the key (its path), the value and what is allowed:
    the range, the choices or the known keys (with a close match), and the key's description.
    Snakemake's own ``validate`` (which also fills in the defaults) prints the whole schema for
    an unknown top-level key; the workflow calls this first."""
    import jsonschema
    import yaml

    if schema is None:
        schema = repo_root() / SCHEMA
    if not isinstance(schema, Mapping):
        with open(schema) as fh:
            schema = yaml.safe_load(fh)
    validator = jsonschema.validators.validator_for(schema)(schema)
    err = jsonschema.exceptions.best_match(validator.iter_errors(config))
    if err is not None:
        raise ConfigError(_schema_message(err))


def _allowed_range(s: Mapping) -> str:
    lo = ("[", s["minimum"]) if "minimum" in s else ("(", s["exclusiveMinimum"]) if "exclusiveMinimum" in s else None
    hi = (s["maximum"], "]") if "maximum" in s else (s["exclusiveMaximum"], ")") if "exclusiveMaximum" in s else None
    if lo and hi:
        return f"{lo[0]}{lo[1]}, {hi[0]}{hi[1]}"
    if lo:
        return f"{'>=' if lo[0] == '[' else '>'} {lo[1]}"
    if hi:
        return f"{'<=' if hi[1] == ']' else '<'} {hi[0]}"
    return ""


def _schema_message(e) -> str:
    """One line for a jsonschema ValidationError (see :func:`validate_config`)."""
    import difflib
    import re

    path = "/".join(str(p) for p in e.absolute_path)
    s = e.schema if isinstance(e.schema, Mapping) else {}
    inst = e.instance
    shown = repr(inst) if len(repr(inst)) <= 60 else repr(inst)[:57] + "..."
    desc = " ".join(str(s.get("description", "")).split())
    about = f" ({desc})" if desc else ""

    def unknown(key, allowed, patterns=()):
        close = difflib.get_close_matches(str(key), list(allowed), n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        known = ", ".join(map(str, allowed)) or "none"
        if patterns:
            known += "; or a key matching " + ", ".join(patterns)
        return f"{path + '/' if path else ''}{key}: unknown key{hint} (allowed here: {known})"

    if "propertyNames" in e.relative_schema_path:  # a key, checked as a value
        if e.validator == "enum":
            return unknown(inst, s["enum"])
        return f"{path + '/' if path else ''}{inst}: key not allowed here ({e.message})"
    where = path or "config"
    if e.validator == "additionalProperties" and s.get("additionalProperties") is False:
        props, pats = list(s.get("properties", {})), list(s.get("patternProperties", {}))
        extra = [k for k in inst if k not in props and not any(re.search(p, str(k)) for p in pats)]
        return unknown(extra[0] if extra else "?", props, pats)
    if e.validator in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        return f"{where} = {shown}: out of range, allowed {_allowed_range(s)}{about}"
    if e.validator == "type":
        types = s["type"] if isinstance(s["type"], list) else [s["type"]]
        rng = _allowed_range(s)
        return (f"{where} = {shown}: must be {' or '.join(types)}"
                f"{', ' + rng if rng else ''}{about}")
    if e.validator == "enum":
        return f"{where} = {shown}: must be one of {', '.join(map(str, s['enum']))}"
    if e.validator == "required":
        missing = [k for k in s["required"] if isinstance(inst, Mapping) and k not in inst]
        return f"{where}: required key '{missing[0] if missing else '?'}' is missing"
    if e.validator == "pattern":
        return f"{where} = {shown}: must match {s['pattern']}{about}"
    msg = " ".join(e.message.split())
    return f"{where}: {msg if len(msg) <= 200 else msg[:197] + '...'}"


def _update(d: dict, o: Mapping) -> dict:
    for k, v in o.items():
        if isinstance(v, Mapping) and isinstance(d.get(k), dict):
            _update(d[k], v)
        else:
            d[k] = v
    return d


def figure_names(config) -> list[str]:
    return list(config["figures"])


def _scale(config) -> dict:
    name = config.get("scale", "paper")
    if name == "paper":
        return {}
    try:
        return config.get("scales", {})[name]
    except KeyError:
        raise ConfigError(f"scale '{name}' has no entry under 'scales' "
                          f"(known: paper, {', '.join(config.get('scales', {}))})") from None


def _resolve_values(config, fig, sweep, key, values) -> list:
    if isinstance(values, str):
        try:
            values = config["grids"][values]
        except KeyError:
            raise ConfigError(f"figures/{fig}/sweeps/{sweep}/grid/{key}: unknown named grid "
                              f"'{values}' (known: {', '.join(config.get('grids', {}))})") from None
    if not isinstance(values, list) or not values:
        raise ConfigError(f"figures/{fig}/sweeps/{sweep}/grid/{key}: expected a non-empty list "
                          f"or a named grid, got {values!r}")
    if key == "mode":
        for v in values:
            if v not in config.get("modes", {}):
                raise ConfigError(f"figures/{fig}/sweeps/{sweep}/grid/mode: unknown mode '{v}' "
                                  f"(known: {', '.join(config.get('modes', {}))})")
    return list(values)


def _thin(values: list, n: int) -> list:
    if n <= 0 or len(values) <= n:
        return list(values)
    if n == 1:
        return [values[len(values) // 2]]
    idx = sorted({int(round(i * (len(values) - 1) / (n - 1))) for i in range(n)})
    return [values[i] for i in idx]


def sweeps_of(config, figure) -> dict[str, dict]:
    """The resolved sweeps of one figure: ``{name: dict(grid, held, replicates, scene)}`` with
    named grids looked up, ``same_as`` followed and the scale applied."""
    try:
        fig = config["figures"][figure]
    except KeyError:
        raise ConfigError(f"unknown figure '{figure}' (known: {', '.join(config['figures'])})") from None
    scale = _scale(config)
    out = {}
    for name, sw in fig["sweeps"].items():
        sw = dict(sw)
        if "same_as" in sw:
            ref = sw.pop("same_as")
            try:
                rfig, rsw = ref.split("/")
                base = dict(config["figures"][rfig]["sweeps"][rsw])
            except (ValueError, KeyError):
                raise ConfigError(f"figures/{figure}/sweeps/{name}/same_as: '{ref}' is not "
                                  "'<figure>/<sweep>' of an existing sweep") from None
            if "same_as" in base:
                raise ConfigError(f"figures/{figure}/sweeps/{name}/same_as: '{ref}' is itself a same_as")
            base["held"] = {**(config["figures"][rfig].get("held") or {}), **(base.get("held") or {})}
            base_scene = dict(base.get("scene", {}))
            base.update({k: v for k, v in sw.items() if k != "scene"})
            base_scene.update(sw.get("scene", {}))
            base["scene"] = base_scene
            sw = base
        grid = {}
        for key, values in (sw.get("grid") or {}).items():
            if isinstance(values, str) and values in (scale.get("grids") or {}):
                grid[key] = _resolve_values(config, figure, name, key, scale["grids"][values])
                continue
            vals = _resolve_values(config, figure, name, key, values)
            if scale and key not in scale.get("keep_dims", []):
                vals = _thin(vals, int(scale.get("thin", 0)))
            grid[key] = vals
        reps = int(sw.get("replicates", config.get("replicates_default", 5)))
        if scale.get("max_replicates"):
            reps = min(reps, int(scale["max_replicates"]))
        held = dict(fig.get("held", {}))
        held.update(sw.get("held", {}))
        for k in held:
            if k in SCENE_KEYS:
                raise ConfigError(f"figures/{figure}/sweeps/{name}/held/{k}: '{k}' is a scene "
                                  "switch; put it under 'scene'")
        for k in grid:
            if k in SCENE_KEYS:
                raise ConfigError(f"figures/{figure}/sweeps/{name}/grid/{k}: '{k}' is a scene "
                                  "switch, not a swept parameter")
        out[name] = dict(grid=grid, held=held, replicates=reps, scene=dict(sw.get("scene", {})),
                         dims=list(grid))
    return out


def sweep_points(sweep: dict) -> list[dict]:
    """The grid cells of a resolved sweep, in config order (last key fastest)."""
    import itertools

    keys = list(sweep["grid"])
    return [dict(zip(keys, combo)) for combo in itertools.product(*(sweep["grid"][k] for k in keys))]


def point_params(config, sweep: dict, point: Mapping) -> dict:
    """Full parameter overrides of one grid cell (Params field names; scene keys excluded).

    Order: config ``defaults`` < figure/sweep ``held`` < the scale's ``held`` (except the sweep's
    own swept keys) < ``linked`` values of the swept keys < the point itself (``mode`` expanded,
    ``p0`` turned into ``P0 = p0 sqrt(A0)``)."""
    p = dict(config.get("defaults") or {})
    p.update(sweep["held"])
    scale_held = _scale(config).get("held", {})
    swept = set(point)
    if "p0" in swept:
        swept.add("P0")
    if "mode" in swept:
        swept.update(config["modes"][point["mode"]])
    p.update({k: v for k, v in scale_held.items() if k not in swept})
    for key, value in point.items():
        links = (config.get("linked") or {}).get(key)
        if links:
            for lk, lv in links.items():
                if _same(lk, value):
                    p.update(lv)
    for key, value in point.items():
        if key == "mode":
            p.update(config["modes"][value])
        elif key != "p0":
            p[key] = value
    if "p0" in point:
        from .params import FIELD_INFO

        A0 = float(p.get("A0", FIELD_INFO["A0"]["default"]))
        p["P0"] = float(point["p0"]) * math.sqrt(A0)
    return p


def _same(a, b) -> bool:
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-12)
    except (TypeError, ValueError):
        return str(a) == str(b)


def scene_of(config, sweep: dict) -> dict:
    s = dict(config.get("scene_defaults") or {})
    s.update(sweep.get("scene") or {})
    return s


def merge_scenes(scenes: Iterable[Mapping]) -> dict:
    """Union of what several sweeps need from one run: booleans OR, intervals minimum."""
    out: dict = {}
    for s in scenes:
        for k, v in s.items():
            if k not in out:
                out[k] = v
            elif isinstance(v, bool):
                out[k] = bool(out[k] or v)
            else:
                out[k] = min(out[k], v)
    # displacements every n frames only matter when they are stored
    return out


# ============================================================================ run identity
def _round(v):
    if isinstance(v, float):
        if v == 0.0:
            return 0.0
        return float(f"{v:.12g}")
    return v


def canonical_params(params: Mapping) -> dict:
    """The non-default, dynamics-relevant parameters of a run, validated and normalised.

    Raises :class:`woundheal.ParamError` (naming the key) for an unknown key or a bad value.
    Scene switches (:data:`SCENE_KEYS`) are dropped; parameters the model ignores for this set
    are reset to their defaults so that equal physics gives an equal key:
    ``shape: ellipse`` with ``AR = 1`` and ``shape: flower`` with ``flower_eps = 0`` are the
    circle; ``AR`` only matters for ellipses and ``flower_eps`` for flowers; ``kappa_star`` only
    under curvature switching and ``k_p`` only under stochastic switching; the catch-bond
    constants only for catch adhesions; ``explicit_substeps`` only for the explicit integrator.
    """
    frozen = tuple(sorted((k, v) for k, v in params.items() if k not in SCENE_KEYS))
    try:
        return dict(_canonical_cached(frozen))
    except TypeError:  # an unhashable value: let Params report it
        return dict(_canonical_cached.__wrapped__(frozen))


@functools.lru_cache(maxsize=None)
def _canonical_cached(frozen: tuple) -> tuple:
    from .params import READINGS, Params

    p = Params.from_dict(dict(frozen))
    base = Params()
    ch = {}
    shape = p.shape
    if shape == "ellipse" and p.AR == 1.0 or shape == "flower" and p.flower_eps == 0.0:
        shape = "circle"
    ch["shape"] = shape
    if shape != "ellipse":
        ch["AR"] = base.AR
    if shape != "flower":
        ch["flower_eps"] = base.flower_eps
    if p.switching == "stochastic":
        ch["kappa_star"] = base.kappa_star
    else:
        ch["k_p"] = base.k_p
    if p.adhesion == "constant":
        for k in ("catch_k0", "catch_k1", "catch_f0", "catch_f1"):
            ch[k] = getattr(base, k)
    if p.integrator != "explicit":
        ch["explicit_substeps"] = base.explicit_substeps
    # the reading's open choices enter concretely, so a change of READINGS changes the id; a
    # calibrated f_p stays the marker -1 (its value is a function of the other fields and of
    # calibration.CALIBRATION_VERSION, which is in the salt)
    ch.update({k: v for k, v in READINGS[p.reading].items() if getattr(p, k) is None})
    p = p.replace(**ch)
    return tuple((k, _round(v)) for k, v in sorted(p.differences().items()) if k not in SCENE_KEYS)


def canonical_json(params: Mapping) -> str:
    return json.dumps(canonical_params(params), sort_keys=True, separators=(",", ":"))


def run_id(params_dict: Mapping) -> str:
    """Short stable id of a parameter set: ``r`` + 10 hex digits of the sha256 of its canonical
    JSON (non-default, dynamics-relevant parameters only; see :func:`canonical_params`)."""
    h = hashlib.sha256(f"{_ID_SALT}:{canonical_json(params_dict)}".encode()).hexdigest()
    return "r" + h[:10]


def seed_for(params_dict: Mapping | None, replicate: int, base: int = DEFAULT_SEED_BASE,
             common: bool = True) -> int:
    """Seed (31-bit) of replicate ``replicate`` of a parameter set.

    ``common=True`` (default; spec A46): the seed depends only on ``base`` and ``replicate``,
    so every grid cell of every figure uses the same seed set (common random numbers).
    ``common=False``: the canonical parameter set enters the hash too (independent streams
    per cell). Either way it is a sha256, never Python's salted ``hash()``, so it does not
    depend on the process, the job order or the machine."""
    key = "" if common else canonical_json(params_dict or {})
    msg = f"{_SEED_SALT}:{int(base)}:{key}:{int(replicate)}"
    return int.from_bytes(hashlib.sha256(msg.encode()).digest()[:4], "little") & 0x7FFFFFFF


# ============================================================================ grids and tables
def expand_grid(config, figure) -> "pandas.DataFrame":
    """All runs of one figure: one row per (sweep, grid cell, replicate).

    Columns: ``figure``, ``sweep``, ``dims`` (comma-joined swept keys of the sweep), one column
    per swept key (its grid value; empty for other sweeps' keys), ``replicate``, ``seed``,
    ``run_id``, ``params`` (canonical JSON) and ``scene`` (JSON of what this sweep needs).
    Rows of different sweeps may share a ``run_id``: that is the deduplication."""
    import pandas as pd

    seeds = config.get("seeds") or {}
    base, common = int(seeds.get("base", DEFAULT_SEED_BASE)), bool(seeds.get("common", True))
    rows = []
    for sname, sw in sweeps_of(config, figure).items():
        scene = scene_of(config, sw)
        for point in sweep_points(sw):
            try:
                full = point_params(config, sw, point)
                canon = canonical_json(full)
            except Exception as e:  # ParamError names the key; add where it came from
                raise ConfigError(f"figures/{figure}/sweeps/{sname} at {point}: {e}") from None
            rid = run_id(full)
            for k in range(sw["replicates"]):
                rows.append(dict(figure=figure, sweep=sname, dims=",".join(sw["dims"]), **point,
                                 replicate=k, seed=seed_for(full, k, base, common), run_id=rid,
                                 params=canon, scene=json.dumps(scene, sort_keys=True)))
    cols = ["figure", "sweep", "dims"]
    df = pd.DataFrame(rows)
    rest = [c for c in df.columns if c not in cols + ["replicate", "seed", "run_id", "params", "scene"]]
    return df[cols + rest + ["replicate", "seed", "run_id", "params", "scene"]]


def run_table(config, figures: Iterable[str] | None = None) -> "pandas.DataFrame":
    """One row per distinct parameter point over the given figures (default all):
    ``run_id``, ``n_replicates`` (largest count any sweep asks for), ``params`` (canonical
    JSON), ``scene`` (merged JSON), ``users`` (figure/sweep list), ``seeds`` (JSON list)."""
    import pandas as pd

    figures = list(figures) if figures is not None else figure_names(config)
    acc: dict[str, dict] = {}
    for f in figures:
        for r in expand_grid(config, f).itertuples(index=False):
            a = acc.setdefault(r.run_id, dict(params=r.params, seeds={}, scenes=set(), users=set()))
            if a["params"] != r.params:  # pragma: no cover - 40-bit hash collision
                raise ConfigError(f"run id collision for {r.run_id}: {a['params']} vs {r.params}")
            a["seeds"][int(r.replicate)] = int(r.seed)
            a["scenes"].add(r.scene)
            a["users"].add(f"{r.figure}/{r.sweep}")
    out = []
    for rid, a in acc.items():
        n = max(a["seeds"]) + 1
        scene = merge_scenes(json.loads(s) for s in sorted(a["scenes"]))
        out.append(dict(run_id=rid, n_replicates=n, params=a["params"],
                        scene=json.dumps(scene, sort_keys=True), users=" ".join(sorted(a["users"])),
                        seeds=json.dumps([a["seeds"][k] for k in range(n)])))
    return pd.DataFrame(out)


def replicate_chunks(n: int, batch: int) -> list[tuple[int, int]]:
    """Replicates 0..n-1 cut into jobs of at most ``batch`` (``[(start, stop), ...]``)."""
    batch = max(1, int(batch))
    return [(a, min(a + batch, n)) for a in range(0, n, batch)]


def run_params(row: Mapping) -> dict:
    """Full ``Params`` overrides (dynamics + scene) of a :func:`run_table` row."""
    p = json.loads(row["params"])
    p.update(json.loads(row["scene"]))
    return p


def check_config(config) -> None:
    """Checks the schema cannot express: named grids, modes, same_as, scale and every grid
    cell's parameters against :class:`woundheal.Params`. Raises :class:`ConfigError`."""
    if config.get("scale", "paper") not in SCALES and config.get("scale") not in config.get("scales", {}):
        raise ConfigError(f"scale: '{config.get('scale')}' is not one of {', '.join(SCALES)}")
    _scale(config)
    from .params import FIELD_INFO, ParamError, Params, _unknown_msg

    def check_key(where, k):
        if k not in FIELD_INFO and k not in DERIVED_KEYS:
            raise ConfigError(f"{where}: {_unknown_msg(k)}")

    def check(where, d):
        try:
            Params.from_dict({k: v for k, v in d.items()})
        except ParamError as e:
            raise ConfigError(f"{where}: {e}") from None

    check("defaults", config.get("defaults") or {})
    check("scene_defaults", config.get("scene_defaults") or {})
    for m, d in (config.get("modes") or {}).items():
        check(f"modes/{m}", d)
    for key, links in (config.get("linked") or {}).items():
        check_key("linked", key)
        for v, d in links.items():
            check(f"linked/{key}/{v}", d)
    for fig in figure_names(config):
        for sname, sw in sweeps_of(config, fig).items():
            for part in ("grid", "held"):
                for k in sw[part]:
                    check_key(f"figures/{fig}/sweeps/{sname}/{part}", k)
            check(f"figures/{fig}/sweeps/{sname}/scene", sw["scene"])
            for point in sweep_points(sw):
                try:
                    canonical_params(point_params(config, sw, point))
                except ParamError as e:
                    raise ConfigError(f"figures/{fig}/sweeps/{sname} at {point}: {e}") from None


# ============================================================================ running
def _setup_log(log_path):
    """Progress to ``log_path`` when given (the job's Snakemake log), else to stderr."""
    if log_path:
        Path(log_path).parent.mkdir(parents=True, exist_ok=True)
        handlers = [logging.FileHandler(log_path, mode="w")]
    else:
        handlers = [logging.StreamHandler()]
    for h in handlers:
        h.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s", "%H:%M:%S"))
        log.addHandler(h)
    log.setLevel(logging.INFO)
    return handlers


def failed_run(params, seed: int, rid: str, replicate: int, error: BaseException) -> "xarray.Dataset":
    """The record of a run the model could not complete (a ``SimulationError`` such as a folded
    cell, or a ``TissueError`` at wounding): no frames, NaN closure, attributes ``failed = 1``
    and the error. Kept so that failures are counted in summaries, never silently dropped."""
    import numpy as np
    import xarray as xr

    from . import __version__

    nan = xr.Variable((), np.nan, dict(units="min"))
    return xr.Dataset(
        dict(closure_time=nan, closure_time_5pct=nan,
             initial_wound_area=xr.Variable((), np.nan, dict(units="um^2"))),
        attrs=dict(params=params.to_json(), seed=int(seed), run_id=rid, replicate=int(replicate),
                   failed=1, closed=0, censored=0, error_type=type(error).__name__,
                   error=str(error)[:2000], stop_reason=f"error: {type(error).__name__}",
                   woundheal_version=__version__, n_steps=0))


def model_errors() -> tuple:
    """The exceptions that mean the model could not complete a run (a folded cell, a wound that
    cannot be cut, a broken mesh): recorded as a failed run, never a crash of the pipeline. Every
    runner (pipeline, accuracy, scenes, corners) catches exactly these. Imported lazily so the
    pipeline module stays cheap to import at DAG build."""
    from .mesh import MeshError
    from .simulation import SimulationError
    from .tissue import TissueError

    return (SimulationError, TissueError, MeshError)


def run_point(params_dict: Mapping, replicates: Iterable[int], out_paths: Iterable, seeds=None,
              log_path=None, seed_base: int = DEFAULT_SEED_BASE, common: bool = True,
              on_error: str = "record", tissue_cache=None) -> list[Path]:
    """Simulate several replicates of one parameter point in this process, one netCDF each.

    ``params_dict``: Params overrides (scene switches included); ``replicates``: replicate
    indices; ``out_paths``: one trajectory path per replicate (written atomically by
    :func:`woundheal.trajectory.write`); ``seeds``: explicit seeds, default
    :func:`seed_for` of each replicate. Start-up (imports, numba cache) is paid once per call,
    which is why the workflow batches replicates per job. Progress goes to ``log_path``.

    ``on_error``: what a model failure of one replicate (``SimulationError``, ``TissueError``,
    ``MeshError``: a folded cell, a wound that cannot be cut) does: ``"record"`` writes
    :func:`failed_run` in its place and goes on; ``"stop"`` raises. Any other exception (a bug)
    always raises. ``tissue_cache``: folder of cached initial tissues (``woundheal.tissue_cache``:
    replicate k of every point that shares the tissue parameters starts from the same tissue, so
    it is built once); None builds every tissue."""
    if on_error not in ("record", "stop"):
        raise ValueError(f"on_error must be 'record' or 'stop', got {on_error!r}")
    replicates, out_paths = list(replicates), [Path(p) for p in out_paths]
    if len(replicates) != len(out_paths):
        raise ValueError(f"{len(replicates)} replicates but {len(out_paths)} output paths")
    seeds = list(seeds) if seeds is not None else [seed_for(params_dict, r, seed_base, common)
                                                  for r in replicates]
    handlers = _setup_log(log_path)
    try:
        t_import = time.perf_counter()
        from .params import Params
        from .simulation import simulate
        from .trajectory import write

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
                write(failed_run(params, seed, rid, rep, e), out)
                log.info("rep %d recorded as failed -> %s", rep, out)
                continue
            except Exception as e:
                log.error("run %s rep %d (seed %d) failed: %s", rid, rep, seed, e)
                raise
            ds.attrs["run_id"] = rid
            ds.attrs["replicate"] = int(rep)
            write(ds, out)
            tc = float(ds["closure_time"])
            log.info("rep %d done: %s, %d steps, %.1f s wall", rep,
                     f"t_c = {tc:.1f} min" if math.isfinite(tc) else "censored (not closed by t_max)",
                     int(ds.attrs.get("n_steps", -1)), time.perf_counter() - t0)
    finally:
        for h in handlers:
            log.removeHandler(h)
            h.close()
    return out_paths


# ============================================================================ summaries
def _fallback_summary(ds) -> "xarray.Dataset":
    """Minimal scalars when woundheal.observables is unavailable: t_c, t_c5, censoring, <SE>."""
    import numpy as np
    import xarray as xr

    t = ds["time"].values
    tc = float(ds["closure_time"]) if "closure_time" in ds else np.nan
    t_max = json.loads(ds.attrs.get("params", "{}")).get("t_max", float(t[-1]) if t.size else np.nan)
    censored = not math.isfinite(tc)
    end = tc if not censored else float(t[-1])
    out = dict(
        closure_time=((), tc, dict(units="min", long_name="closure time t_c (NaN if censored)")),
        closure_time_5pct=((), float(ds.get("closure_time_5pct", np.nan)), dict(units="min", long_name="time to 5 % area")),
        censored=((), int(censored), dict(units="1", long_name="1 if not closed by t_max")),
        closure_time_capped=((), tc if not censored else float(t_max),
                             dict(units="min", long_name="t_c with censored runs counted as t_max")),
    )
    se = ds["substrate_strain_energy"].values if "substrate_strain_energy" in ds else np.array([])
    m = np.isfinite(se) & (t <= end) if se.size else np.array([], bool)
    trapz = getattr(np, "trapezoid", None) or np.trapz  # numpy < 2 has only trapz
    if m.sum() > 1:
        mse = float(trapz(se[m], t[m]) / (t[m][-1] - t[m][0]))
    else:
        mse = float(se[m][0]) if m.any() else np.nan
    out["mean_strain_energy"] = ((), mse, dict(units="nN um", long_name="<SE> over [0, t_c]"))
    if "t1_time" in ds and end > 0:
        n = int(np.sum(ds["t1_time"].values <= end))
        out["t1_rate"] = ((), n / (end / 60.0), dict(units="hr-1", long_name="accepted T1s per hr (all kinds)"))
    return xr.Dataset({k: xr.Variable(d, v, a) for k, (d, v, a) in out.items()})


def _series(ds, dt: float, t_end: float) -> "xarray.Dataset":
    import numpy as np
    import xarray as xr

    grid = np.round(np.arange(0.0, t_end + 0.5 * dt, dt), 6)
    t = ds["time"].values.astype(float)
    out = {}
    for name, var in SERIES.items():
        y = np.full(grid.size, np.nan)
        if var in ds:
            v = ds[var].values.astype(float)
            if name == "ts_area_fraction":
                v = v / v[0] if v.size and v[0] > 0 else v * np.nan
            ok = np.isfinite(v)
            if ok.any():
                inside = (grid >= t[ok][0] - 1e-9) & (grid <= t[ok][-1] + 1e-9)
                y[inside] = np.interp(grid[inside], t[ok], v[ok])
            attrs = dict(ds[var].attrs)
            if name == "ts_area_fraction":
                attrs = dict(units="1", long_name="wound area A(t)/A(0)")
        else:
            attrs = dict(missing=f"{var} not in the trajectory")
        out[name] = xr.Variable(("t",), y, attrs)
    return xr.Dataset(out, coords=dict(t=("t", grid, dict(units="min", long_name="time since wounding"))))


def _failed_summary(ds) -> "xarray.Dataset":
    import numpy as np
    import xarray as xr

    v = dict(units="min")
    return xr.Dataset(dict(
        closure_time=xr.Variable((), np.nan, v), closure_time_5pct=xr.Variable((), np.nan, v),
        closure_time_capped=xr.Variable((), np.nan, dict(v, long_name="NaN: the run failed")),
        censored=xr.Variable((), 0, dict(units="1")),
        failed=xr.Variable((), 1, dict(units="1", long_name="1 if the model could not complete the run",
                                       error=str(ds.attrs.get("error", ""))[:500]))))


def summarize_run(path, series_dt: float = 0.6, t_end: float | None = None) -> "xarray.Dataset":
    """Scalar observables of one trajectory plus resampled time series (dimension ``t``).

    Uses :func:`woundheal.observables.summarize`; if that is missing or fails, falls back to a
    minimal summary (closure times, censoring, <SE>, T1 rate) and says so in the attribute
    ``summary_source``."""
    import numpy as np
    import xarray as xr

    from .trajectory import read

    ds = read(path)
    if int(ds.attrs.get("failed", 0)):
        s = _failed_summary(ds)
        params = json.loads(ds.attrs.get("params", "{}"))
        t_end = float(params.get("t_max", 0.0)) if t_end is None else t_end
        s = s.merge(_series(ds.assign_coords(time=("time", np.zeros(0))), series_dt, t_end))
        s["seed"] = xr.Variable((), int(ds.attrs.get("seed", -1)))
        s.attrs = dict(summary_source="failed run", run_id=str(ds.attrs.get("run_id", "")),
                       params=json.dumps(params, sort_keys=True), stop_reason=str(ds.attrs.get("stop_reason", "")),
                       error=str(ds.attrs.get("error", "")))
        return s
    try:
        from .observables import summarize

        s = summarize(ds)
        s = s.drop_vars(list(s.coords), errors="ignore")
        source = "woundheal.observables.summarize"
    except Exception as e:  # noqa: BLE001 - any failure of the observables falls back
        log.warning("observables.summarize failed on %s (%s: %s); using the minimal fallback summary",
                    path, type(e).__name__, e)
        s = _fallback_summary(ds)
        source = f"fallback ({type(e).__name__}: {e})"
    params = json.loads(ds.attrs.get("params", "{}"))
    if t_end is None:
        t_end = float(params.get("t_max", float(ds["time"].values[-1])))
    s = s.merge(_series(ds, series_dt, t_end))
    s["failed"] = xr.Variable((), 0, dict(units="1", long_name="1 if the model could not complete the run"))
    s["seed"] = xr.Variable((), int(ds.attrs.get("seed", -1)))
    s.attrs = dict(summary_source=source, run_id=str(ds.attrs.get("run_id", run_id(params))),
                   params=json.dumps(params, sort_keys=True), stop_reason=str(ds.attrs.get("stop_reason", "")))
    return s


def _rep_of(path) -> int:
    stem = Path(path).name.split(".")[0]
    if not stem.startswith("rep"):
        raise ValueError(f"{path}: trajectory files are named rep<k>.nc")
    return int(stem[3:])


def _atomic_netcdf(obj, out, **kw):
    from .atomic import atomic_write

    return atomic_write(out, lambda tmp: obj.to_netcdf(tmp, **kw))


def _sanitize_attrs(ds):
    """netCDF-safe attributes, and no inherited on-disk encodings (an int encoding of a variable
    that gained NaNs by alignment would corrupt it)."""
    for v in ds.variables.values():
        v.encoding = {}
    for v in list(ds.variables.values()) + [ds]:
        for k, a in list(v.attrs.items()):
            if isinstance(a, bool):
                v.attrs[k] = int(a)
            elif isinstance(a, (dict, list, tuple)) and not all(isinstance(x, (int, float)) for x in a):
                v.attrs[k] = json.dumps(a)
            elif a is None:
                v.attrs[k] = ""
    return ds


def summarize_point(run_files, out, series_dt: float = 0.6, log_path=None):
    """Summaries of all replicates of one point, stacked along ``replicate``; written to ``out``."""
    import xarray as xr

    handlers = _setup_log(log_path)
    try:
        parts = []
        for f in sorted(run_files, key=_rep_of):
            t0 = time.perf_counter()
            s = summarize_run(f, series_dt)
            parts.append(s.expand_dims(replicate=[_rep_of(f)]))
            log.info("summarized %s in %.1f s (%s)", f, time.perf_counter() - t0, s.attrs["summary_source"])
        # series of runs with different t_max are aligned on the longest time axis
        ds = xr.concat(parts, dim="replicate", join="outer", combine_attrs="drop_conflicts")
        ds.attrs["summary_source"] = ";".join(sorted({p.attrs["summary_source"] for p in parts}))
        return _atomic_netcdf(_sanitize_attrs(ds), out)
    finally:
        for h in handlers:
            log.removeHandler(h)
            h.close()


def _table_frame(table):
    import pandas as pd

    if isinstance(table, pd.DataFrame):
        return table
    if isinstance(table, (str, Path)):
        return pd.read_csv(table, sep="\t")
    return pd.DataFrame(list(table))


def _coerce_dim(values):
    """Grid values as a numpy array of one dtype (numbers float, bools bool, labels str)."""
    import numpy as np

    vals = list(values)
    if all(isinstance(v, (bool, np.bool_)) for v in vals):
        return np.array(vals, dtype=bool)
    try:
        return np.array([float(v) for v in vals])
    except (TypeError, ValueError):
        return np.array([str(v) for v in vals])


def summarize_figure(inputs, table, out=None, series_dt: float = 0.6):
    """One figure's summary: per sweep a Dataset with the swept keys and ``replicate`` as
    dimensions (plus ``t`` for time series), written to ``out`` as netCDF groups (one per
    sweep). ``inputs``: point summaries (``results/runs/<id>/summary.nc``) or trajectory files
    (``rep<k>.nc``, summarised on the fly); ``table``: the figure's rows of
    :func:`expand_grid` (DataFrame, records or TSV path). Returns ``{sweep: Dataset}``."""
    import numpy as np
    import xarray as xr

    df = _table_frame(table)
    cache: dict[str, xr.Dataset] = {}
    runs_by_id: dict[str, dict[int, Path]] = {}
    for f in inputs:
        f = Path(f)
        if f.name.startswith("rep"):
            runs_by_id.setdefault(f.parent.name, {})[_rep_of(f)] = f
        else:
            with xr.open_dataset(f) as d:
                cache[f.parent.name] = d.load()

    def point(rid, rep):
        if rid not in cache:
            files = runs_by_id.get(rid)
            if not files:
                raise FileNotFoundError(f"no summary or trajectory given for run {rid}")
            parts = [summarize_run(p, series_dt).expand_dims(replicate=[k]) for k, p in sorted(files.items())]
            cache[rid] = xr.concat(parts, dim="replicate", join="outer", combine_attrs="drop_conflicts")
        return cache[rid].sel(replicate=rep)

    result = {}
    for sname, g in df.groupby("sweep", sort=False):
        spec = g["dims"].iloc[0] if "dims" in g else ""
        dims = [d for d in spec.split(",") if d] if isinstance(spec, str) else []
        pieces = []
        for _, row in g.iterrows():
            s = point(row["run_id"], int(row["replicate"]))
            s = s.drop_vars([c for c in s.coords if c not in ("t",)], errors="ignore")
            s = s.assign(run_id=xr.Variable((), str(row["run_id"])))
            pieces.append(s)
        stacked = xr.concat(pieces, dim="row", join="outer", combine_attrs="drop_conflicts")
        coords = {"replicate": ("row", g["replicate"].astype(int).to_numpy())}
        for d in dims:
            coords[d] = ("row", _coerce_dim(g[d].tolist()))
        stacked = stacked.assign_coords(coords)
        if dims:
            stacked = stacked.set_index(row=dims + ["replicate"]).unstack("row")
        else:
            stacked = stacked.swap_dims(row="replicate")
        for d in dims:  # config order, not sorted order
            order = list(dict.fromkeys(_coerce_dim(g[d].tolist()).tolist()))
            stacked = stacked.reindex({d: order})
        stacked = stacked.transpose(*dims, "replicate", ...)
        used = {cache[r].attrs.get("summary_source", "") for r in g["run_id"].unique() if r in cache}
        stacked.attrs = dict(figure=str(g["figure"].iloc[0]), sweep=sname, dims=",".join(dims),
                             summary_source=";".join(sorted(str(u) for u in used)))
        # run_id depends on the grid cell only; keep one per cell
        if "run_id" in stacked:
            rid = stacked["run_id"].astype(str)
            stacked["run_id"] = rid.isel(replicate=0) if "replicate" in rid.dims else rid
        result[sname] = _sanitize_attrs(stacked)
    if out is not None:
        write_summary(result, out)
    return result


def write_summary(summary: Mapping[str, Any], out) -> Path:
    """Write ``{sweep: Dataset}`` as one netCDF file with a group per sweep (atomically)."""
    import xarray as xr

    tree = xr.DataTree.from_dict({f"/{k}": v for k, v in summary.items()})
    tree.attrs["sweeps"] = ",".join(summary)
    return _atomic_netcdf(tree, out)


def read_summary(path) -> dict:
    """``{sweep: Dataset}`` from a figure summary written by :func:`summarize_figure`."""
    import xarray as xr

    with xr.open_datatree(path) as tree:
        return {name: node.to_dataset().load() for name, node in tree.children.items()}


# ============================================================================ figures
def figure_fields(figure: str, table, inputs, out, log_path=None):
    """Trajectory-derived panel data of ``figure`` (:mod:`woundheal.figures.fields`) from the
    trajectories ``inputs`` of its field sweeps, written to ``out`` (netCDF groups)."""
    from .figures import fields

    handlers = _setup_log(log_path)
    try:
        t0 = time.perf_counter()
        fl = fields.figure_fields(figure, table, inputs)
        log.info("%s fields (%s) in %.1f s", figure, ", ".join(fl), time.perf_counter() - t0)
        return fields.write_fields(fl, out)
    finally:
        for h in handlers:
            log.removeHandler(h)
            h.close()


def render_figure(figure: str, summary, out_png, out_pdf=None, fields=None, dpi: int = 150):
    """Render one figure module (``woundheal.figures.<figure>``) from its summary (path or
    ``{sweep: Dataset}``) and its trajectory fields (path, dict or None) to PNG (and PDF)."""
    import matplotlib

    matplotlib.use("Agg")
    from . import figures
    from .atomic import atomic_write
    from .figures.fields import read_fields

    summ = read_summary(summary) if isinstance(summary, (str, Path)) else summary
    fl = read_fields(fields) if isinstance(fields, (str, Path)) else (fields or {})
    fig = figures.plot(figure, summ, fields=fl)
    for out in [p for p in (out_png, out_pdf) if p]:
        atomic_write(out, lambda tmp: fig.savefig(tmp, dpi=dpi))
    import matplotlib.pyplot as plt

    plt.close(fig)
    return fig


# ============================================================================ videos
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
            hit = [v for v in values if _same(v, sel[k])]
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


# ============================================================================ command line
def _main(argv=None) -> int:
    """``python -m woundheal.pipeline count|table [--scale S] [--config FILE]``."""
    import argparse

    ap = argparse.ArgumentParser(prog="python -m woundheal.pipeline", description=_main.__doc__)
    ap.add_argument("what", choices=["count", "table"])
    ap.add_argument("--config", default=None)
    ap.add_argument("--scale", default=None)
    a = ap.parse_args(argv)
    try:
        cfg = load_config(a.config, {"scale": a.scale} if a.scale else None)
    except ConfigError as e:
        ap.exit(2, f"{ap.prog}: error: {e}\n")
    tab = run_table(cfg)
    if a.what == "table":
        print(tab.to_csv(sep="\t", index=False), end="")
        return 0
    print(f"scale {cfg.get('scale', 'paper')}: {len(tab)} parameter points, "
          f"{int(tab['n_replicates'].sum())} runs")
    for fig in figure_names(cfg):
        t = expand_grid(cfg, fig)
        print(f"  {fig:5s} {t['run_id'].nunique():4d} points {len(t.drop_duplicates(['run_id', 'replicate'])):5d} runs")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(_main())
