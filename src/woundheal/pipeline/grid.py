"""The grids of the pipeline and the identity of its runs: what a config asks to simulate.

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

Reading and checking the config file itself: :mod:`woundheal.pipeline.configuration`.
"""
from __future__ import annotations

import functools
import hashlib
import json
import math
from typing import Iterable, Mapping

from ..model.params import CALIBRATION_VERSION

__all__ = [
    "ConfigError", "figure_names", "scale_of", "sweeps_of", "sweep_points", "point_params",
    "same_value", "scene_of", "merge_scenes", "canonical_params", "canonical_json", "run_id",
    "seed_for", "expand_grid", "run_table", "run_params", "SCENE_KEYS",
    "DERIVED_KEYS", "DEFAULT_SEED_BASE", "SCALES",
]

#: parameters that only choose what a run records: excluded from the run id, merged per run
SCENE_KEYS = ("output_geometry", "output_substrate", "substrate_every", "strain_energy_every",
              "frame_interval")
#: sweep keys that are not Params fields
DERIVED_KEYS = ("mode", "p0")
#: the seeds' base when the config's ``seeds`` does not give one
DEFAULT_SEED_BASE = 20240607
# the f_p calibration version is part of every run's identity (a calibrated f_p is a marker)
_ID_SALT = f"woundheal-run-v1-fp{CALIBRATION_VERSION}"
_SEED_SALT = "woundheal-seed-v1"
#: the scales every config knows (others may be defined under ``scales``)
SCALES = ("paper", "quick", "tiny", "ci")


class ConfigError(ValueError):
    """A pipeline configuration that cannot be expanded; the message names the offending key."""


def figure_names(config) -> list[str]:
    """The figures of the config, in config order."""
    return list(config["figures"])


def scale_of(config) -> dict:
    """The ``scales`` entry of the config's ``scale`` (``{}`` at the paper scale)."""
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
    scale = scale_of(config)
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
    scale_held = scale_of(config).get("held", {})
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
                if same_value(lk, value):
                    p.update(lv)
    for key, value in point.items():
        if key == "mode":
            p.update(config["modes"][value])
        elif key != "p0":
            p[key] = value
    if "p0" in point:
        from ..model.params import FIELD_INFO

        A0 = float(p.get("A0", FIELD_INFO["A0"]["default"]))
        p["P0"] = float(point["p0"]) * math.sqrt(A0)
    return p


def same_value(a, b) -> bool:
    """Two grid values are the same: numbers to 1e-12, anything else as text."""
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
    from ..model.params import READINGS, Params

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


def reused_sweeps(config, figure, grids: Mapping | None = None) -> dict[str, tuple[str, str]]:
    """``{sweep: (figure, sweep)}``: the sweeps of ``figure`` whose summary is a copy of another
    figure's sweep. A ``same_as`` sweep qualifies when its rows (run ids, replicates, swept values,
    in order) are those of the sweep it names, so its stacked summary would be the same Dataset
    (point summaries are per point, whichever figure asks); the figure summary then reads that
    sweep from the other figure's summary instead of stacking every point again (S11 pools ten
    sweeps of 282 points: 60-75 s from point summaries). Only figures without ``same_as`` sweeps
    are read from, so no two figure summaries wait on each other. ``grids``: ``{figure:
    expand_grid(config, figure)}`` already built (optional)."""
    grids = dict(grids or {})

    def rows(fig, sweep):
        if fig not in grids:
            grids[fig] = expand_grid(config, fig)
        g = grids[fig]
        g = g[g["sweep"] == sweep]
        dims = [d for d in str(g["dims"].iloc[0]).split(",") if d] if len(g) else []
        cols = ["dims", *dims, "replicate", "run_id"]
        return [tuple(map(str, r)) for r in g[cols].itertuples(index=False)]

    figs = config["figures"]
    built = set(figure_names(config))

    def has_same_as(fig):
        return any("same_as" in sw for sw in figs[fig]["sweeps"].values())

    out = {}
    for name, sw in figs[figure]["sweeps"].items():
        ref = sw.get("same_as")
        if not ref:
            continue
        rfig, rsw = ref.split("/")
        if rfig == figure or rfig not in built or has_same_as(rfig):
            continue
        if rows(figure, name) == rows(rfig, rsw):
            out[name] = (rfig, rsw)
    return out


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


def run_params(row: Mapping) -> dict:
    """Full ``Params`` overrides (dynamics + scene) of a :func:`run_table` row."""
    p = json.loads(row["params"])
    p.update(json.loads(row["scene"]))
    return p

