"""The parameter set: the paper's Table 1 defaults, their units, validation, YAML in and out.

Every field is given in the unit the paper's table uses (the ``unit`` of its metadata), so a
config file reads like Table 1. :meth:`Params.internal` converts to the simulator's working units,
which are micrometres (um), hours (hr) and nanonewtons (nN); energies are nN um (= fJ).

The values the paper leaves open carry the spec's proposal (``../shared/spec/paper-spec.md``
section 3.15 and section 4); the ``spec`` entry of a field names the item it resolves.
"""
from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field, fields
from typing import Any

__all__ = ["Params", "ParamError", "FIELD_INFO", "load_params", "F_P_CALIBRATE", "NAMED_VALUES",
           "READINGS", "READING_FIELDS", "CALIBRATION_VERSION"]

#: f_p value meaning "the force at which the isolated calibration cell crawls at 15 um/hr (C03),
#: for the parameters in force" (resolved by :func:`woundheal.model.calibration.calibrated_f_p`, cached
#: on disk by its inputs)
F_P_CALIBRATE = -1.0
#: bump when the single-cell set-up or the f_p search changes what it finds: every cached f_p
#: (and every pipeline run id) then stops matching and is recomputed
CALIBRATION_VERSION = 1

#: names accepted in place of a number (``--set f_p=calibrated``)
NAMED_VALUES = {"f_p": {"paper": 2.0, "calibrated": F_P_CALIBRATE}}

#: The readings of the model: values of the choices the paper leaves open (``docs/model.md``,
#: "Readings"). A field left at None takes its reading's value; a field set explicitly wins.
#: ``literal``: Table 1 as printed, the spec's proposals (L_max = 1.5 um, mobility 1, every
#: boundary T1, front-half calibration cell) and the paper's f_p = 2 uN.
#: ``calibrated``: chosen by the calibration study (``woundheal.studies.calibration``) on the anchor
#: claims C01, C02, C03, C05, C24 and C25 only, with f_p always re-calibrated by C03.
READINGS = {
    "literal": dict(mobility=1.0, L_max=1.5, wound_t1="all", calibration_protrusion="front_half",
                    cable_ends="free", f_p=2.0),
    "calibrated": dict(mobility=7.5, L_max=6.0, wound_t1="no_gap_junction",
                       calibration_protrusion="all", cable_ends="free", f_p=F_P_CALIBRATE),
}
READING_FIELDS = tuple(READINGS["literal"])


class ParamError(ValueError):
    """A parameter key or value outside the schema; the message names the key and the range."""


def _f(default, unit, lo=None, hi=None, doc="", spec="Table 1", choices=None, kind=None):
    meta = dict(unit=unit, lo=lo, hi=hi, doc=doc, spec=spec, choices=choices, kind=kind)
    return field(default=default, metadata=meta)


@dataclass(frozen=True)
class Params:
    """All model and numerical parameters of one run (units in each field's metadata)."""

    # --- the reading of the open choices (READINGS) ---
    reading: str = _f("calibrated", "-", doc="values of the choices the paper leaves open: "
                      "calibrated (chosen on the anchor claims, docs/model.md) or literal (Table 1 "
                      "and the spec's proposals); fields set explicitly override it",
                      spec="paper-spec 5", choices=tuple(READINGS))
    # --- cell mechanics (Eq. 1) ---
    K: float = _f(0.2, "nN um^-3", 1e-4, 100.0, "area elastic modulus")
    A0: float = _f(100.0, "um^2", 10.0, 1000.0, "preferred cell area")
    P0: float = _f(36.0, "um", 0.0, 200.0, "preferred perimeter; gamma = -2 Gamma P0 (A37)")
    Gamma: float = _f(20.0, "nN um^-1", 1e-3, 1000.0, "contractility (Gamma P^2)")
    L_star: float = _f(1.0, "um", 0.01, 10.0, "T1 threshold junction length")
    # --- motility ---
    f_p: float | None = _f(None, "uN", 0.0, 100.0, "protrusion force per unattached wound vertex; "
                           "'calibrated' (-1): the C03 value for the parameters in force, "
                           "'paper' = 2", kind="reading")
    v0: float = _f(10.0, "um hr^-1", 0.0, 200.0, "bulk self-propulsion speed")
    D_r: float = _f(5.0, "hr^-1", 0.0, 1000.0, "rotational diffusion of bulk polarity")
    calibration_protrusion: str | None = _f(None, "-", doc="vertices of the isolated calibration "
                                     "cell that protrude (C03, A39): front_half (p . (x - c) > 0) or "
                                     "all (every vertex borders free space)", spec="A39",
                                     choices=("front_half", "all"), kind="reading")
    wound_self_propulsion: bool = _f(False, "-", doc="wound cells add mu v0 v_hat (A12 variant)",
                                     spec="A12", kind="bool")
    # --- substrate ---
    rho: float = _f(0.6, "um^-2", 0.05, 5.0, "substrate node density")
    E_s: float = _f(4.0, "kPa", 0.01, 1000.0, "substrate Young's modulus; k_s = sqrt(3) E_s h_s / 2")
    nu: float = _f(1.0 / 3.0, "-", 0.0, 0.49, "Poisson ratio (fixed by the lattice; stress law only)")
    mu: float = _f(7.2e4, "nN s um^-1", 1.0, 1e8, "vertex friction (A01: nN s/um, not nN/(um s))",
                   spec="A01")
    mu_s: float = _f(-1.0, "nN s um^-1", -1.0, 1e8, "substrate node friction; -1 means equal to mu",
                     spec="A02")
    mobility: float | None = _f(None, "-", 0.01, 1000.0,
                         "mobility of the conservative (energy-gradient) forces relative to the "
                         "active ones: cell mechanics, purse-string, substrate springs and bonds move "
                         "against friction mu / mobility, protrusion (f_p) and self-propulsion "
                         "(speed v0) against mu; 1 = Eq. 2-3 as printed",
                         spec="paper-spec 5 (S1 Fig step 4)", kind="reading")
    h_s: float = _f(5.0, "um", 0.1, 100.0, "substrate thickness")
    substrate: str = _f("elastic", "-", doc="elastic (node friction), quasistatic or rigid",
                        spec="A02", choices=("elastic", "quasistatic", "rigid"))
    substrate_margin: float = _f(10.0, "um", 5.0, 200.0, "substrate beyond the tissue box; outer ring "
                                 "fixed. Below A07's 30 um the 30 um lattice is cropped, so its nodes "
                                 "under the tissue stay put; 10 um (default): a third fewer nodes than "
                                 "30 um, t_c and <SE> within 0.2 % of it (docs/accuracy.md)",
                                 spec="A07, docs/accuracy.md")
    # --- focal adhesions ---
    k_f: float = _f(4e5, "nN um^-1", 1.0, 1e9, "adhesion spring stiffness (explicit integrator only)")
    k_off: float = _f(25.0, "hr^-1", 0.0, 1e4, "unbinding rate")
    k_on: float = _f(500.0, "hr^-1", 0.0, 1e5, "binding rate")
    adhesion: str = _f("constant", "-", doc="constant k_off, catch (slip-signed, A21) or catch_printed",
                       spec="A21", choices=("constant", "catch", "catch_printed"))
    catch_k0: float = _f(25.0, "hr^-1", 0.0, 1e4, "catch-bond k0", spec="3.10")
    catch_k1: float = _f(0.006, "hr^-1", 0.0, 1e4, "catch-bond k1", spec="3.10")
    catch_f0: float = _f(3.125, "uN", 1e-4, 1e3, "catch-bond f0", spec="3.10")
    catch_f1: float = _f(0.6944, "uN", 1e-4, 1e3, "catch-bond f1", spec="3.10")
    bind_snap: bool = _f(False, "-", doc="wound vertices snap onto the node (l0 = 0; A22 variant)",
                         spec="A22", kind="bool")
    probability: str = _f("exponential", "-", doc="per-step probability 1-exp(-k dt) or linear k dt",
                          spec="A15", choices=("exponential", "linear"))
    # --- wound ---
    R: float = _f(15.0, "um", 1.0, 60.0, "wound radius (equivalent radius for non-circles)")
    AR: float = _f(1.0, "-", 1.0, 10.0, "ellipse aspect ratio at fixed area pi R^2")
    shape: str = _f("circle", "-", doc="circle, ellipse (AR) or flower r = R0 (1 + eps cos 4 phi)",
                    spec="A19", choices=("circle", "ellipse", "flower"))
    flower_eps: float = _f(0.2, "-", 0.0, 0.5, "flower concavity epsilon", spec="A19")
    gamma_ps: float = _f(300.0, "nN", 0.0, 1e5, "purse-string line tension on PS wound edges")
    cable_ends: str | None = _f(None, "-", doc="free: a PS run's cable pulls the junction where it "
                                "ends at a crawler along the wound (A14); anchored: the end is held "
                                "by that junction and only the cable's interior vertices are pulled",
                                spec="A14", choices=("free", "anchored"), kind="reading")
    k_p: float = _f(4.0, "hr^-1", 0.0, 1e6, "crawl -> purse-string switching rate")
    switching: str = _f("stochastic", "-", doc="stochastic (rate k_p) or curvature (threshold kappa_star)",
                        spec="3.9", choices=("stochastic", "curvature"))
    kappa_star: float = _f(0.05, "um^-1", -10.0, 10.0, "curvature-sensing threshold", spec="A17")
    # --- tissue ---
    N: int = _f(150, "cells", 3, 10000, "cells remaining after wounding (A06)", spec="A06", kind="int")
    n_lloyd: int = _f(5, "-", 0, 100, "Lloyd iterations of the initial Voronoi tissue", spec="A06", kind="int")
    relax_time: float = _f(30.0, "min", 0.0, 600.0, "active pre-wound relaxation", spec="A06")
    pin_outer: bool = _f(False, "-", doc="pin the tissue's outer boundary (A05 alternative)",
                         spec="A05", kind="bool")
    # --- topology ---
    t1: bool = _f(True, "-", doc="T1 transitions on (S10 Fig switches them off)", kind="bool")
    wound_t1: str | None = _f(None, "-", doc="all: boundary T1s into and out of the wound edge (A25); "
                       "no_gap_junction: no T1 of a junction with exactly one vertex on the wound "
                       "(the authors' Evolver rule), so cells leave the edge only when their wound "
                       "segment shrinks away", spec="A25", choices=("all", "no_gap_junction"), kind="reading")
    L_max: float | None = _f(None, "um", 0.2, 100.0, "subdivide edges longer than this", spec="A08",
                             kind="reading")
    L_min: float = _f(0.5, "um", 0.05, 10.0, "merge edges shorter than this (2-valent vertices)", spec="A08")
    extrude_area: float = _f(0.02, "A0", 0.0, 0.5,
                             "a cell whose signed area falls below this fraction of A0 is removed "
                             "(logged): extruded from the free outer boundary, or absorbed by the "
                             "neighbour with the longest shared junction; 0 = never: the cell "
                             "inverts and stops the run",
                             spec="docs/model.md (no T2 in the paper)")
    # --- numerics ---
    dt: float = _f(3.6, "s", 1e-4, 360.0, "time step of kinetics, topology and mechanics")
    integrator: str = _f("rigid_bonds", "-", doc="rigid_bonds (k_f -> inf, A03a) or explicit (sub-stepped)",
                         spec="A03", choices=("rigid_bonds", "explicit"))
    explicit_substeps: int = _f(40, "-", 1, 100000, "explicit sub-steps per dt", spec="A03", kind="int")
    relax_substeps: int = _f(1, "-", 1, 1000, "gradient steps of the conservative forces per dt (the "
                             "first with the active forces): the sub-iteration alternative to "
                             "mobility, about mobility = n at n times the cost (rigid_bonds only)",
                             spec="paper-spec 5 (S1 Fig step 4)", kind="int")
    t_max: float = _f(360.0, "min", 0.1, 10000.0, "cap on simulated time (censoring)", spec="A04")
    closure_fraction: float = _f(0.01, "-", 1e-4, 0.5, "closure when A <= this * A(0)", spec="A04")
    max_step_displacement: float = _f(1.0, "um", 1e-3, 100.0,
                                      "a vertex moving further in one step stops the run")
    # --- output ---
    frame_interval: int = _f(10, "steps", 1, 100000, "steps between recorded frames", kind="int")
    output_geometry: bool = _f(True, "-", doc="record vertex positions, cell polygons, bonds", kind="bool")
    output_substrate: bool = _f(False, "-", doc="record substrate node displacements", kind="bool")
    substrate_every: int = _f(1, "frames", 1, 100000, "record displacements every this many frames",
                              kind="int")
    grid_spacing: float = _f(1.0, "um", 0.1, 10.0, "square traction grid spacing h_g", spec="A27")
    strain_energy_every: int = _f(1, "frames", 1, 100000,
                                  "compute the grid strain energy every this many frames", kind="int")

    # ------------------------------------------------------------------ validation
    def __post_init__(self):
        for f in fields(self):
            _check(f, getattr(self, f.name))
        L_max = self.resolved_field("L_max")
        if self.L_min * 2.0 > L_max:
            raise ParamError(f"L_min={self.L_min} must be at most L_max/2={L_max / 2} "
                             "(hysteresis between subdivision and merging, A08)")

    # ------------------------------------------------------------------ derived quantities
    @property
    def gamma(self) -> float:
        """Interfacial tension gamma = -2 Gamma P0 (nN)."""
        return -2.0 * self.Gamma * self.P0

    @property
    def p0(self) -> float:
        """Target shape index P0 / sqrt(A0)."""
        return self.P0 / math.sqrt(self.A0)

    @property
    def is_resolved(self) -> bool:
        """True when every reading field has a concrete value (see :meth:`resolved`)."""
        return all(getattr(self, k) is not None for k in READING_FIELDS) and self.f_p != F_P_CALIBRATE

    def resolved(self) -> "Params":
        """A copy with every reading field concrete: None takes the reading's value
        (``READINGS``) and f_p = calibrated (-1) the C03 force for these parameters, from the
        on-disk calibration cache (computed there once, in about 10-30 s, when missing)."""
        if self.is_resolved:
            return self
        ch = {k: v for k, v in READINGS[self.reading].items() if getattr(self, k) is None}
        p = dataclasses.replace(self, **ch)
        if p.f_p == F_P_CALIBRATE:
            from .calibration import calibrated_f_p

            p = dataclasses.replace(p, f_p=calibrated_f_p(p))
        return p

    def resolved_field(self, name: str):
        """One reading field's value: set explicitly, or the reading's."""
        v = getattr(self, name)
        return READINGS[self.reading][name] if v is None else v

    def internal(self) -> dict:
        """Parameters in working units (um, hr, nN), of the resolved parameters."""
        if not self.is_resolved:
            return self.resolved().internal()
        # the mobility m rescales the conservative forces against the active ones; the equivalent
        # system with friction mu / m and active forces / m is what the integrator solves (the
        # self-propulsion force mu v0 then keeps its free speed v0; bond tensions and tractions are
        # those of that system). m = 1 divides by 1.0: bit-identical to Eq. 2-3 as printed.
        m = self.mobility
        mu = self.mu / 3600.0 / m  # nN s/um -> nN hr/um
        mu_s = mu if self.mu_s < 0 else self.mu_s / 3600.0 / m
        a = math.sqrt(2.0 / (math.sqrt(3.0) * self.rho))
        E_s = self.E_s  # kPa == nN/um^2
        return dict(
            K=self.K, A0=self.A0, P0=self.P0, Gamma=self.Gamma, gamma=self.gamma,
            L_star=self.L_star, f_p=self.f_p * 1e3 / m, v0=self.v0, D_r=self.D_r,
            rho=self.rho, a=a, E_s=E_s, nu=self.nu, h_s=self.h_s,
            k_s=math.sqrt(3.0) * E_s * self.h_s / 2.0,
            mu=mu, mu_s=mu_s, k_f=self.k_f, k_off=self.k_off, k_on=self.k_on,
            catch_k0=self.catch_k0, catch_k1=self.catch_k1,
            catch_f0=self.catch_f0 * 1e3, catch_f1=self.catch_f1 * 1e3,
            R=self.R, AR=self.AR, gamma_ps=self.gamma_ps, k_p=self.k_p, kappa_star=self.kappa_star,
            dt=self.dt / 3600.0, t_max=self.t_max / 60.0, relax_time=self.relax_time / 60.0,
            L_max=self.L_max, L_min=self.L_min, max_step_displacement=self.max_step_displacement,
            A_extrude=self.extrude_area * self.A0,
        )

    # ------------------------------------------------------------------ I/O
    def replace(self, **changes) -> "Params":
        """A copy with ``changes`` applied (validated; unknown keys raise ParamError)."""
        unknown = set(changes) - set(FIELD_INFO)
        if unknown:
            raise ParamError(_unknown_msg(sorted(unknown)[0]))
        return dataclasses.replace(self, **{k: _coerce(k, v) for k, v in changes.items()})

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_dict(cls, d: dict | None) -> "Params":
        return cls().replace(**(d or {}))

    @classmethod
    def from_yaml(cls, path) -> "Params":
        """Overrides from a YAML file of ``key: value`` (empty = the defaults). A bad file, key or
        value raises ParamError naming the file and the key's line."""
        d, lines = read_yaml_mapping(path, "a parameter file")
        for k, v in d.items():
            _check_named(k, v, f"{path} line {lines[k]}" if k in lines else f"{path}")
        try:  # what only the whole set can violate (L_min against L_max)
            return cls.from_dict(d)
        except ParamError as e:
            raise ParamError(f"{path}: {e}") from None

    def to_yaml(self, path) -> None:
        import yaml

        with open(path, "w") as fh:
            yaml.safe_dump(self.to_dict(), fh, sort_keys=False)

    def differences(self) -> dict:
        """The fields that differ from the defaults (``Params()``): for a resolved run this
        includes every reading field and the f_p in force, i.e. what differs from Table 1 as
        printed plus the reading's choices."""
        base = Params()
        return {k: v for k, v in self.to_dict().items() if getattr(base, k) != v}


FIELD_INFO: dict[str, dict] = {f.name: dict(f.metadata, default=f.default, type=f.type)
                               for f in fields(Params)}
_FIELDS = {f.name: f for f in fields(Params)}


def read_yaml_mapping(path, what: str = "a YAML file") -> tuple[dict, dict]:
    """``(mapping, line of each top-level key)`` of a YAML file of ``key: value`` (an empty file
    is ``{}``). Every problem raises ParamError as one line naming the file, and the line for a
    syntax error or a duplicated key: no such file, a folder, not UTF-8 text, YAML syntax, not a
    mapping, a top-level key given twice (YAML itself would keep the last silently)."""
    import yaml

    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except FileNotFoundError:
        raise ParamError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise ParamError(f"{path}: is a folder, not {what}") from None
    except UnicodeDecodeError as e:
        raise ParamError(f"{path}: not a text file (byte {e.start} is not UTF-8)") from None
    except OSError as e:
        raise ParamError(f"{path}: cannot read ({e.strerror or e})") from None
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
        data = yaml.safe_load(text)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        where = f"{path} line {mark.line + 1}" if mark else str(path)
        ctx = ""
        if e.context:
            ctx = f" ({e.context}"
            if e.context_mark and (not mark or e.context_mark.line != mark.line):
                ctx += f" from line {e.context_mark.line + 1}"
            ctx += ")"
        raise ParamError(f"{where}: YAML syntax: {e.problem or e}{ctx}") from None
    except yaml.YAMLError as e:
        raise ParamError(f"{path}: YAML: {' '.join(str(e).split())}") from None
    if data is None:
        return {}, {}
    if not isinstance(data, dict) or not isinstance(node, yaml.MappingNode):
        raise ParamError(f"{path}: {what} must be a mapping of key: value, "
                         f"not a {type(data).__name__}")
    keys = [(k.value if isinstance(k, yaml.ScalarNode) else None, k.start_mark.line + 1)
            for k, _ in node.value]
    first = {}
    for name, line in keys:
        if name is not None and name in first:
            raise ParamError(f"{path} line {line}: key '{name}' given twice (first on line {first[name]})")
        first.setdefault(name, line)
    # a parsed key's line is that of its text (none for a key from a YAML merge `<<`, or a
    # non-string one such as `yes`, parsed as True)
    lines = {k: first[str(k)] for k in data if type(k) in (str, int) and str(k) in first}
    return data, lines


def _check_named(key, value, where: str) -> None:
    """Check one ``key = value`` override (a known field, a value in its range), raising
    ParamError prefixed with ``where`` (the file and line, or the ``--set`` argument)."""
    if key not in _FIELDS:
        raise ParamError(f"{where}: {_unknown_msg(str(key))}")
    try:
        _check(_FIELDS[key], _coerce(key, value))
    except ParamError as e:
        raise ParamError(f"{where}: {e}") from None


def _unknown_msg(key: str) -> str:
    import difflib

    close = difflib.get_close_matches(key, FIELD_INFO, n=3)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    return f"unknown parameter '{key}'{hint} (see `woundheal params` for the list)"


def _coerce(key: str, value: Any):
    """Turn strings from the command line into the field's type."""
    info = FIELD_INFO[key]
    default = info["default"]
    if info.get("kind") == "reading":
        default = READINGS["literal"][key]
        if value is None or (isinstance(value, str) and value.strip() == "reading"):
            return None
    if isinstance(value, str) and value.strip() in NAMED_VALUES.get(key, {}):
        return NAMED_VALUES[key][value.strip()]
    if isinstance(value, str):
        s = value.strip()
        if isinstance(default, bool):
            if s.lower() in ("1", "true", "yes", "on"):
                return True
            if s.lower() in ("0", "false", "no", "off"):
                return False
            raise ParamError(f"parameter '{key}' must be true or false, got '{value}'")
        if isinstance(default, int) and not isinstance(default, bool):
            try:
                return int(float(s)) if float(s).is_integer() else float(s)
            except ValueError:
                raise ParamError(f"parameter '{key}' must be an integer, got '{value}'") from None
        if isinstance(default, float):
            try:
                return float(s)
            except ValueError:
                raise ParamError(f"parameter '{key}' must be a number ({info['unit']}), got '{value}'") from None
        return s
    if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    return value


def _check(f, value):
    m = f.metadata
    name = f.name
    default = f.default
    if m.get("kind") == "reading":
        if value is None:
            return  # the reading's value (Params.resolved)
        if name == "f_p" and value == F_P_CALIBRATE:
            return
        default = READINGS["literal"][name]
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ParamError(f"parameter '{name}' must be true or false, got {value!r}")
        return
    if m.get("choices"):
        if value not in m["choices"]:
            raise ParamError(f"parameter '{name}' must be one of {', '.join(m['choices'])}; got {value!r}")
        return
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ParamError(f"parameter '{name}' must be an integer in [{m['lo']}, {m['hi']}], got {value!r}")
    elif isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParamError(f"parameter '{name}' must be a number in [{m['lo']}, {m['hi']}] "
                             f"{m['unit']}, got {value!r}")
        if not math.isfinite(value):
            raise ParamError(f"parameter '{name}' must be finite, got {value!r}")
    lo, hi = m.get("lo"), m.get("hi")
    if lo is not None and value < lo or hi is not None and value > hi:
        raise ParamError(f"parameter '{name}' = {value} is outside the allowed range "
                         f"[{lo}, {hi}] {m['unit']}")


def load_params(config: str | None = None, sets: list[str] | None = None) -> Params:
    """Parameters from an optional YAML file and ``KEY=VALUE`` overrides (command-line form)."""
    p = Params.from_yaml(config) if config else Params()
    changes = {}
    for s in sets or []:
        if "=" not in s:
            raise ParamError(f"--set expects KEY=VALUE, got '{s}'")
        k, v = s.split("=", 1)
        k = k.strip()
        _check_named(k, v, f"--set {s}")
        changes[k] = v
    return p.replace(**changes)
