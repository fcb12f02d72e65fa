"""Exponential closure fit A(t) = A(0) exp(-t / tau) (S12 Fig).

Units follow the input: t in min (or frames), A in um^2 (or px^2); tau in the unit of t.

The primary fit is the spec's: ordinary least squares of ln A on t over the frames with
A in [0.05, 1] x A(0) (A(0) = the first frame's measured area), with the usual standard
errors of slope and intercept; tau = -1 / slope, A0 = exp(intercept), errors propagated to
first order. A nonlinear least-squares fit of A itself over the same frames is reported too
(it weighs the large early areas more, the log fit weighs all frames equally).
"""
from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass

import numpy as np

__all__ = ["ExpFit", "fit_exponential", "fit_window"]


@dataclass
class ExpFit:
    tau: float
    tau_se: float
    A0: float
    A0_se: float
    n_points: int
    method: str
    t_first: float = float("nan")  # window of frames used (time units)
    t_last: float = float("nan")
    r2: float = float("nan")
    note: str = ""

    def to_dict(self) -> dict:
        return asdict(self)


def fit_window(area, lo: float = 0.05, hi: float = 1.0) -> np.ndarray:
    """Frames with lo <= A / A(0) <= hi (A(0) = first frame), finite and > 0."""
    a = np.asarray(area, float)
    if len(a) == 0 or not np.isfinite(a[0]) or a[0] <= 0:
        return np.zeros(len(a), bool)
    rel = a / a[0]
    return np.isfinite(a) & (a > 0) & (rel >= lo) & (rel <= hi + 1e-12)


def _nan_fit(method, n, note) -> ExpFit:
    nan = float("nan")
    return ExpFit(nan, nan, nan, nan, int(n), method, note=note)


def fit_exponential(t, area, lo: float = 0.05, hi: float = 1.0) -> dict[str, ExpFit]:
    """{"loglinear": ExpFit, "nls": ExpFit} for A(t) = A0 exp(-t / tau).

    Fewer than 2 frames in the window give NaN; exactly 2 give estimates with NaN errors. A
    non-negative slope (area not falling) gives tau = inf and a note.
    """
    t = np.asarray(t, float)
    a = np.asarray(area, float)
    sel = fit_window(a, lo, hi)
    n = int(sel.sum())
    out: dict[str, ExpFit] = {}
    if n < 2:
        note = f"only {n} frame(s) with A in [{lo}, {hi}] A(0)"
        return {"loglinear": _nan_fit("loglinear", n, note), "nls": _nan_fit("nls", n, note)}
    x, y = t[sel], np.log(a[sel])
    xm = x.mean()
    sxx = float(((x - xm) ** 2).sum())
    if sxx <= 0:
        note = "all fitted frames at the same time"
        return {"loglinear": _nan_fit("loglinear", n, note), "nls": _nan_fit("nls", n, note)}
    slope = float(((x - xm) * (y - y.mean())).sum() / sxx)
    icpt = float(y.mean() - slope * xm)
    resid = y - (icpt + slope * x)
    ss_res = float((resid**2).sum())
    ss_tot = float(((y - y.mean()) ** 2).sum())
    r2 = 1 - ss_res / ss_tot if ss_tot > 0 else float("nan")
    if n > 2:
        s2 = ss_res / (n - 2)
        se_slope = math.sqrt(s2 / sxx)
        se_icpt = math.sqrt(s2 * (1.0 / n + xm**2 / sxx))
    else:
        se_slope = se_icpt = float("nan")
    note = ""
    if slope < 0:
        tau = -1.0 / slope
        tau_se = se_slope / slope**2
    else:
        tau, tau_se = float("inf"), float("nan")
        note = "area does not fall over the fitted frames"
    A0 = math.exp(icpt)
    out["loglinear"] = ExpFit(tau, tau_se, A0, A0 * se_icpt, n, "loglinear",
                              float(x[0]), float(x[-1]), r2, note)
    out["nls"] = _nls(x, a[sel], A0, tau, n)
    return out


def _nls(x, a, A0_guess, tau_guess, n) -> ExpFit:
    from scipy.optimize import curve_fit

    if n < 3 or not np.isfinite(tau_guess):
        return _nan_fit("nls", n, "needs >= 3 frames and a falling area")
    x0 = float(x[0])

    def model(tt, A0, k):
        return A0 * np.exp(-k * (tt - x0))

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            p, cov = curve_fit(model, x, a, p0=[A0_guess * math.exp(-x0 / tau_guess), 1.0 / tau_guess],
                               maxfev=10000)
    except (RuntimeError, ValueError) as e:
        return _nan_fit("nls", n, f"did not converge ({e})")
    A0s, k = float(p[0]), float(p[1])
    if not np.all(np.isfinite(cov)) or k <= 0:
        return _nan_fit("nls", n, "degenerate fit")
    se_A0s, se_k = math.sqrt(cov[0, 0]), math.sqrt(cov[1, 1])
    tau = 1.0 / k
    # back to A(t=0) = A0s exp(k x0)
    A0 = A0s * math.exp(k * x0)
    # first-order propagation through A0 = A0s exp(k x0), with the A0s-k covariance
    var = ((math.exp(k * x0) * se_A0s) ** 2 + (A0 * x0 * se_k) ** 2
           + 2 * math.exp(k * x0) * A0 * x0 * float(cov[0, 1]))
    dA0 = math.sqrt(max(var, 0.0))
    res = a - model(x, A0s, k)
    ss_tot = float(((a - a.mean()) ** 2).sum())
    r2 = 1 - float((res**2).sum()) / ss_tot if ss_tot > 0 else float("nan")
    return ExpFit(tau, se_k / k**2, A0, dA0, n, "nls", float(x[0]), float(x[-1]), r2)
