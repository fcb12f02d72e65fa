"""Calibration of the protrusion force (claim C03, A39): one isolated cell on the default
substrate with a fixed polarity p, protruding with f_p (1 - sigma) p at the vertices with
p . (x - c) > 0; every other force as in the full model with v0 = 0.

``single_cell_speed`` returns the centroid speed (um/hr) averaged after a transient, and
``calibrate_f_p`` searches f_p for a target speed (the paper calibrated to about 15 um/hr), and
``calibrated_f_p`` is that search's result for given parameters, cached on disk by its inputs.
"""
from __future__ import annotations

import functools
import math

import numpy as np

from .energy import cell_forces
from .geometry import cell_geometry
from .motility import single_cell_protrusion
from .params import CALIBRATION_VERSION, READINGS, Params
from .simulation import Simulation
from .state import SimState
from . import topology

__all__ = ["single_cell_speed", "calibrate_f_p", "single_cell_state", "calibrated_f_p", "f_p_key",
           "CALIBRATION_VERSION", "FP_TARGET", "FP_SEEDS"]

#: the paper's single-cell speed (um/hr) and the seeds of the C03 search
FP_TARGET = 15.0
FP_SEEDS = (0, 1, 2)
#: the inputs of the C03 calibration: the reading's open choices, the friction and the adhesion
#: model. Every other parameter takes its Table 1 value in the calibration cell, as in the paper,
#: which calibrated f_p once and then varied E_s, k_off, p0, ... at that f_p (recalibrating per
#: E_s would erase the stiffness dependence of crawling that Fig 3 is about)
CALIBRATION_INPUTS = ("mobility", "L_max", "L_min", "calibration_protrusion", "mu", "mu_s",
                      "adhesion", "catch_k0", "catch_k1", "catch_f0", "catch_f1")


def single_cell_state(A0: float, P0: float, L_max: float) -> SimState:
    """A regular polygon of area A0 (um^2) with edges near L_max / 1.5 (um)."""
    R = math.sqrt(A0 / math.pi)
    n = max(6, int(round(2 * math.pi * R / (0.75 * L_max))))
    # area of a regular n-gon with circumradius Rc: n Rc^2 sin(2 pi / n) / 2
    Rc = math.sqrt(2 * A0 / (n * math.sin(2 * math.pi / n)))
    ph = 2 * np.pi * np.arange(n) / n
    return SimState.from_polygons(Rc * np.cos(ph), Rc * np.sin(ph), [list(range(n))])


class _SingleCell(Simulation):
    def __init__(self, params, seed, direction):
        self.direction = np.asarray(direction, float) / np.linalg.norm(direction)
        st = single_cell_state(params.A0, params.P0, params.L_max)
        super().__init__(params, seed, state=st, require_wound=False)

    def forces(self, bs, seg, active=True):
        st, ip = self.st, self.ip
        fx = np.zeros(st.capacity)
        fy = np.zeros(st.capacity)
        cell_forces(st.cells, st.cell_n, st.x, st.y, ip["K"], ip["A0"], ip["Gamma"], ip["gamma"], fx, fy)
        _, _, cx, cy = cell_geometry(st.cells, st.cell_n, st.x, st.y)
        if active:
            single_cell_protrusion(st.cells, st.cell_n, st.bound, cx, cy, st.x, st.y,
                                   self.direction[0], self.direction[1], ip["f_p"], fx, fy,
                                   self.p.calibration_protrusion == "all")
        fnx = np.zeros(st.rx.shape[0])
        fny = np.zeros(st.rx.shape[0])
        if self.substrate_moves:
            from .substrate import spring_forces

            spring_forces(st.rx, st.ry, st.spring_a, st.spring_b, ip["k_s"], ip["a"], fnx, fny)
        return fx, fy, fnx, fny


def single_cell_speed(params: Params | None = None, seed: int = 0, duration_min: float = 120.0,
                      transient_min: float = 10.0, direction=(1.0, 0.0)) -> dict:
    """Centroid speed (um/hr) of an isolated crawling cell with fixed polarity (C03).

    Returns speed, its component along the polarity, and the centroid track (um, min)."""
    p = (params or Params()).replace(v0=0.0, t1=False, substrate_margin=40.0).resolved()
    sim = _SingleCell(p, seed, direction)
    dt_min = sim.ip["dt"] * 60.0
    n_tr = int(round(transient_min / dt_min))
    n_run = int(round(duration_min / dt_min))
    track = []
    for s in range(n_tr + n_run + 1):
        if s >= n_tr and (s - n_tr) % 10 == 0:
            _, _, cx, cy = cell_geometry(sim.st.cells, sim.st.cell_n, sim.st.x, sim.st.y)
            track.append((sim.st.t * 60.0, cx[0], cy[0]))
        sim.step()
    tr = np.array(track)
    d = tr[-1, 1:] - tr[0, 1:]
    T = (tr[-1, 0] - tr[0, 0]) / 60.0
    return dict(speed=float(np.hypot(*d) / T), speed_along=float(d @ sim.direction / T),
                track=tr, f_p=p.f_p)


def calibrate_f_p(params: Params, target: float = 15.0, seeds=(0, 1, 2), tol: float = 0.3,
                  duration_min: float = 120.0, log=None):
    """f_p (uN) at which the isolated cell with fixed polarity crawls at ``target`` um/hr
    (seed mean of the speed along the polarity, C03), by a secant search kept inside the
    bracket found so far (bisection where the secant leaves it), starting from ``params.f_p``
    or, when that is not a number, from 1 uN per unit of mobility. A run that the model stops (too fast for the step) counts as too fast, so the search
    goes on below it. Returns (f_p, speed)."""
    from .simulation import SimulationError

    def speed(fp):
        try:
            return float(np.mean([single_cell_speed(params.replace(f_p=fp), s, duration_min)["speed_along"]
                                  for s in seeds]))
        except SimulationError:
            return math.inf

    if params.f_p is not None and params.f_p > 0:
        f0 = params.f_p
    else:  # about the paper's 2 uN per unit of mobility (speed ~ f_p / (mu / m))
        f0 = 1.0 * params.resolved_field("mobility")
    lo = hi = None  # brackets (f, s) with s < target and s > target
    f = f0
    for it in range(16):
        s = speed(f)
        if log:
            log(f"  f_p = {f:.4g} uN -> {s:.3f} um/hr")
        if abs(s - target) <= tol:
            return f, s
        if s < target:
            lo = (f, s) if lo is None or f > lo[0] else lo
        else:
            hi = (f, s) if hi is None or f < hi[0] else hi
        if lo and hi and math.isfinite(hi[1]):
            # secant inside the bracket (speed is close to linear in f_p)
            f_new = lo[0] + (target - lo[1]) * (hi[0] - lo[0]) / (hi[1] - lo[1])
            if not lo[0] < f_new < hi[0]:
                f_new = 0.5 * (lo[0] + hi[0])
        elif lo and hi:
            f_new = 0.5 * (lo[0] + hi[0])
        elif lo:
            f_new = lo[0] * min(4.0, target / max(lo[1], 1e-3))
        else:
            f_new = hi[0] * (max(0.25, target / hi[1]) if math.isfinite(hi[1]) else 0.5)
        f = f_new
    raise RuntimeError(f"f_p calibration did not converge (last {f:.4g} uN, {s:.3f} um/hr)")


def calibration_reference(params: Params) -> Params:
    """The parameters of the C03 calibration of ``params``: its :data:`CALIBRATION_INPUTS`
    (reading fields resolved), every other field at its default."""
    ref = {k: getattr(params, k) for k in CALIBRATION_INPUTS}
    ref.update({k: v for k, v in READINGS[params.reading].items()
                if k in CALIBRATION_INPUTS and ref[k] is None})
    return Params(reading=params.reading, **ref)


def f_p_key(params: Params) -> str:
    """Hex key of the C03 calibration of ``params``: the calibration version, target and seeds
    and the calibration inputs (resolved)."""
    import hashlib
    import json

    ref = calibration_reference(params)
    d = {k: getattr(ref, k) for k in CALIBRATION_INPUTS}
    blob = json.dumps({"v": CALIBRATION_VERSION, "target": FP_TARGET, "seeds": list(FP_SEEDS), "p": d},
                      sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


@functools.lru_cache(maxsize=1)
def _shipped_table() -> dict:
    import json
    from pathlib import Path

    f = Path(__file__).parents[1] / "data" / "f_p_calibrated.json"
    return json.loads(f.read_text()) if f.exists() else {}


def _cache_dir():
    import os
    from pathlib import Path

    return Path(os.environ.get("WOUNDHEAL_CACHE") or Path.home() / ".cache" / "woundheal") / "f_p"


def calibrated_f_p(params: Params, log=None) -> float:
    """f_p (uN) at which the isolated cell crawls at 15 um/hr (C03) for the calibration inputs of
    ``params`` (:func:`calibration_reference`). Looked up by :func:`f_p_key` in the table shipped with the package,
    then in the user cache (``$WOUNDHEAL_CACHE`` or ``~/.cache/woundheal``); computed there and
    stored (atomically) when missing, so a change of any input can never reuse a stale value."""
    import json

    from ..io.atomic import write_json

    key = f_p_key(params)
    hit = _shipped_table().get(key)
    if hit is None:
        f = _cache_dir() / f"{key}.json"
        if f.exists():
            try:
                hit = json.loads(f.read_text())
            except (OSError, ValueError):
                hit = None
    if hit is not None:
        return float(hit["f_p"])
    import logging

    (log or logging.getLogger("woundheal").info)(
        f"calibrating f_p for these parameters (C03, key {key}): about 10-30 s, cached afterwards")
    entry = compute_f_p_entry(params)
    write_json(entry, _cache_dir() / f"{key}.json")
    return float(entry["f_p"])


def compute_f_p_entry(params: Params) -> dict:
    """Run the C03 search for the calibration inputs of ``params``; returns the cache entry
    (f_p uN, speed um/hr, key, version, inputs)."""
    ref = calibration_reference(params)
    fp, speed = calibrate_f_p(ref.replace(f_p=2.0 * ref.resolved_field("mobility")),
                              target=FP_TARGET, seeds=FP_SEEDS)
    return dict(f_p=fp, speed=speed, key=f_p_key(params), version=CALIBRATION_VERSION,
                inputs={k: getattr(ref, k) for k in CALIBRATION_INPUTS})
