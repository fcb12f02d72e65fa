"""The pipeline's config file: read it, check it against the workflow's schema, and check what
the schema cannot express (named grids, modes, same_as, scales, every grid cell's parameters).

:func:`load_config` does all of it and is what a caller outside Snakemake uses; the Snakefile
calls :func:`read_config_file`, :func:`validate_config` and :func:`check_config` itself, around
Snakemake's own reading and ``validate``. Errors are :class:`~woundheal.pipeline.grid.ConfigError`,
one line naming the key.
"""
from __future__ import annotations

from pathlib import Path
from typing import Mapping

from .grid import (DERIVED_KEYS, SCALES, ConfigError, canonical_params, figure_names, point_params,
                   scale_of, sweep_points, sweeps_of)

__all__ = ["ConfigError", "SCHEMA", "repo_root", "load_config", "read_config_file",
           "validate_config", "check_config", "merge_config"]


def repo_root() -> Path:
    """The checkout holding ``config/config.yaml`` (the package is installed editable)."""
    return Path(__file__).resolve().parents[3]


def load_config(path=None, overrides: Mapping | None = None) -> dict:
    """The pipeline config (default ``config/config.yaml``), recursively updated with
    ``overrides`` the way Snakemake merges ``--configfile``/``--config``; checked against the
    schema (:func:`validate_config`) and :func:`check_config`."""
    path = Path(path) if path else repo_root() / "config" / "config.yaml"
    cfg = read_config_file(path)
    if overrides:
        merge_config(cfg, overrides)
    if (repo_root() / SCHEMA).is_file():  # a checkout (the schema is not package data)
        validate_config(cfg)
    check_config(cfg)
    return cfg


def read_config_file(path) -> dict:
    """A YAML config file as a dict; a missing or unreadable file, a YAML syntax error or a
    top-level key given twice raises :class:`ConfigError`, one line naming the file and line
    (the Snakefile calls this on ``config/config.yaml`` before Snakemake reads it, whose own
    message names neither)."""
    from ..model.params import ParamError, read_yaml_mapping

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


def merge_config(d: dict, o: Mapping) -> dict:
    """``d`` recursively updated with ``o``, the way Snakemake merges ``--configfile`` and
    ``--config`` (in place; returned)."""
    for k, v in o.items():
        if isinstance(v, Mapping) and isinstance(d.get(k), dict):
            merge_config(d[k], v)
        else:
            d[k] = v
    return d


def check_config(config) -> None:
    """Checks the schema cannot express: named grids, modes, same_as, scale and every grid
    cell's parameters against :class:`woundheal.Params`. Raises :class:`ConfigError`."""
    if config.get("scale", "paper") not in SCALES and config.get("scale") not in config.get("scales", {}):
        raise ConfigError(f"scale: '{config.get('scale')}' is not one of {', '.join(SCALES)}")
    scale_of(config)
    from ..model.params import FIELD_INFO, ParamError, Params

    def check_key(where, k):
        if k not in FIELD_INFO and k not in DERIVED_KEYS:
            try:  # Params' own message for an unknown key, with its close matches
                Params.from_dict({str(k): None})
            except ParamError as e:
                raise ConfigError(f"{where}: {e}") from None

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

