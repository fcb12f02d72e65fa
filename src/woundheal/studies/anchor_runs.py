"""Light-weight runs for the calibration study: one wound simulated without the trajectory
recorder, keeping only what the calibration (anchor) claims C01, C02, C05, C24 and C25 read.

A frame every ``frame_interval`` steps records the time (min), the wound area (um^2) and the
purse-string coverage (PS wound length / wound length); :func:`anchor_run` reduces them to the
per-run statistics. Nothing here is a claim verdict: the verdicts over replicates are made by
:mod:`woundheal.studies.calibration` with the spec's tests.
"""
from __future__ import annotations

import math
import time as _time

import numpy as np

from ..model.motility import PS
from ..model.params import Params

__all__ = ["anchor_run", "AnchorRecorder", "edge_speed_fit", "shrink_speedup_rho"]


class AnchorRecorder:
    """Records (time min, wound area um^2, PS coverage, PS cell fraction) each frame."""

    def __init__(self, sim):
        self.t, self.A, self.cov, self.cells = [], [], [], []

    def record(self, sim) -> None:
        st = sim.st
        wlen = sim.seg[3] if sim.seg is not None else None
        A = sim.wound_area(sim.bs)
        if wlen is None:
            cov = cf = 0.0
        else:
            on = wlen > 0
            ps = st.mode == PS
            tot = float(wlen.sum())
            cov = float(wlen[ps].sum()) / tot if tot > 0 else 0.0
            cf = float((ps & on).sum()) / max(1, int(on.sum()))
        self.t.append(st.t * 60.0)
        self.A.append(A)
        self.cov.append(cov)
        self.cells.append(cf)


def edge_speed_fit(t, A, A0):
    """C24: linear fit R_eff(t) = R0 - v t over A in [0.05, 1] A0 after the first 3 min.
    Returns (v um/hr, R^2)."""
    t = np.asarray(t, float)
    A = np.asarray(A, float)
    m = (t >= 3.0) & (A >= 0.05 * A0) & (A <= A0)
    if m.sum() < 5:
        return math.nan, math.nan
    R = np.sqrt(np.maximum(A[m], 0.0) / math.pi)
    th = t[m] / 60.0
    c = np.polyfit(th, R, 1)
    res = R - np.polyval(c, th)
    ss = float(((R - R.mean()) ** 2).sum())
    return float(-c[0]), (1.0 - float((res ** 2).sum()) / ss) if ss > 0 else math.nan


def shrink_speedup_rho(t, A, A0):
    """C25: Spearman rho(R_eff, -dR_eff/dt), dR/dt smoothed over 5 frames, frames with A in
    [0.05, 1] A0. Returns (rho, p)."""
    from scipy.stats import spearmanr

    t = np.asarray(t, float)
    A = np.asarray(A, float)
    R = np.sqrt(np.maximum(A, 0.0) / math.pi)
    if R.size < 7:
        return math.nan, math.nan
    v = -np.gradient(R, t / 60.0)
    vs = np.convolve(v, np.ones(5) / 5.0, mode="same")
    m = (A >= 0.05 * A0) & (A <= A0)
    m[:2] = False
    m[-2:] = False
    if m.sum() < 5:
        return math.nan, math.nan
    r = spearmanr(R[m], vs[m])
    return float(r.statistic), float(r.pvalue)


def _at(t, y, tq):
    t = np.asarray(t, float)
    if not np.isfinite(tq) or tq > t[-1]:
        return math.nan
    return float(np.interp(tq, t, np.asarray(y, float)))


def anchor_run(params: Params, seed: int, tissue_cache=None) -> dict:
    """Simulate one wound (``params``, ``seed``) and return the anchor statistics:
    closure time ``t_c`` (min, NaN if censored), ``A42`` (A(42 min)/A(0)), coverage at 15 min and
    at 0.5 and 0.8 t_c, the C24 edge-speed fit, the C25 rho, wall time (s) and the error text of a
    run the model stopped (then the statistics are NaN)."""
    from ..model.simulation import Simulation, SimulationError

    t0 = _time.perf_counter()
    out = dict(seed=int(seed), t_c=math.nan, A42=math.nan, cov15=math.nan, cov_half=math.nan,
               cov_08=math.nan, cells15=math.nan, v_edge=math.nan, v_r2=math.nan,
               rho_ps=math.nan, p_ps=math.nan, n_t1=0, error="", wall=math.nan)
    try:
        sim = Simulation(params, seed, tissue_cache=tissue_cache)
        rec = AnchorRecorder(sim)
        sim.run(rec)
    except SimulationError as e:
        out["error"] = str(e)[:300]
        out["wall"] = _time.perf_counter() - t0
        return out
    t, A = np.array(rec.t), np.array(rec.A)
    A0 = A[0]
    tc = sim.closure_time
    out.update(t_c=float(tc), A42=_at(t, A / A0, 42.0) if t[-1] >= 42.0 else 0.0,
               cov15=_at(t, rec.cov, 15.0), cells15=_at(t, rec.cells, 15.0),
               cov_half=_at(t, rec.cov, 0.5 * tc), cov_08=_at(t, rec.cov, 0.8 * tc),
               n_t1=int(sim.st.t1_total))
    out["v_edge"], out["v_r2"] = edge_speed_fit(t, A, A0)
    out["rho_ps"], out["p_ps"] = shrink_speedup_rho(t, A, A0)
    out["wall"] = _time.perf_counter() - t0
    return out
