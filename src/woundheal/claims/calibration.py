"""Section 2.1 of the spec: calibration and global anchors (C01-C12)."""
from __future__ import annotations

import numpy as np

from ._core import NotRun, Outcome, Part, check, fmt
from ._data import (ALPHA, all_censored, censor_note, censored_part, combine, dim_values, k_of_n, mode_sel,
                    not_failed, reps, sel, spearman, tc, tc_mw_part, trend_part, var, t_max_of)


def _series(ds, name, allow_nan=False):
    """(t, values[replicate, t]) of a ``ts_*`` series of one grid cell. ``allow_nan``: a cell whose
    series is all NaN is returned as is (the caller names it) instead of raising NotRun, so one grid
    cell without data does not stop the other cells' sub-tests."""
    da = (ds[name] if allow_nan and name in ds else var(ds, name)).transpose("replicate", "t")
    return da["t"].values.astype(float), np.asarray(da.values, dtype=float)


@check("C01", "one-sided MW t_c(4) < t_c(0) and t_c(4) < t_c(1000), p < 0.05 each; >= 5 replicates per mode")
def c01(s):
    g = s.sweep("fig1", "G")
    cm, cc, cp = (mode_sel(g, k) for k in ("M", "C", "PS"))
    m, c, ps = (tc(x)[0] for x in (cm, cc, cp))
    parts = [tc_mw_part("t_c(M) < t_c(C)", cm, cc, label=("M", "C")),
             tc_mw_part("t_c(M) < t_c(PS)", cm, cp, label=("M", "PS"))]
    if min(len(m), len(c), len(ps)) < 5:
        # fewer than 5 because the scale runs fewer is the scale's choice (n/a); fewer because runs
        # failed with a model error is the model's (FAIL)
        scale = g.sizes.get("replicate", 0) < 5
        parts.append(Part("replicates", None if scale else False, f"n = {len(m)}/{len(c)}/{len(ps)} < 5",
                          why=f"(this scale runs {g.sizes.get('replicate', 0)} replicates; the test needs >= 5 per mode)"))
    return Outcome(parts, n=f"{len(m)}/{len(c)}/{len(ps)}", note=censor_note(g))


@check("C02", "median t_c(4) in [45, 120] min; A(42 min) > 0.01 A(0) in >= 80 % of replicates; "
              "soft: median t_c >= 55 min")
def c02(s):
    g = mode_sel(s.sweep("fig1", "G"), "M")
    v, cens, _ = tc(g)
    med = float(np.median(v)) if len(v) else float("nan")
    tmax = t_max_of(g)
    # with half or more of the runs censored the median is only known to be >= t_max: outside
    # [45, 120] when t_max >= 120 (a defined FAIL), undefined when the cap is lower
    # (no run censored: the figure summary does not say what the cap was, and nothing needs it)
    txt = (f"{fmt(med)} min ({cens} of {len(v)} censored at t_max = {fmt(tmax)})" if cens
           else f"{fmt(med)} min (none of {len(v)} censored)")
    if len(v) and 2 * cens >= len(v):
        # (the simulated end time carries the float sum of the steps: 119.99999999999343 is 120)
        ok = False if (tmax >= 120.0 or np.isclose(tmax, 120.0, rtol=1e-9, atol=0)) else None
    else:
        ok = bool(45 <= med <= 120)
    parts = [Part("median t_c", ok, txt, why="(half or more of the runs censored below 120 min: the median "
                  "is only known to exceed t_max)")]
    t, a = _series(g, "ts_area_fraction")
    j = int(np.abs(t - 42.0).argmin())
    if abs(t[j] - 42.0) > 1.0:
        parts.append(Part("open at 42 min", None, why="series does not reach 42 min"))
    else:
        # a run that closed before 42 min has NaN after closure: it is not open
        open_ = np.where(np.isfinite(a[:, j]), a[:, j] > 0.01, False)
        frac = float(np.mean(open_)) if len(open_) else float("nan")
        parts.append(Part("open at 42 min", bool(frac >= 0.8), f"{fmt(frac)} of replicates"))
    parts.append(Part("median t_c >= 55 min", bool(med >= 55) if ok is not None else None, fmt(med),
                      required=False, why="(median undefined)"))
    return Outcome(parts, n=str(len(v)), note=censor_note(g))


@check("C03", "isolated crawling cell with fixed polarity: centroid speed over 2 hr in [10, 20] um/hr")
def c03(s):
    g = s.sweep("methods", "single_cell")
    v = reps(var(g, "single_cell_speed"))
    if not len(v):
        raise NotRun("no single-cell run")
    m = float(np.mean(v))
    return Outcome([Part("speed in [10, 20] um/hr", bool(10 <= m <= 20),
                         f"mean {fmt(m)} um/hr over {len(v)} seeds (range {fmt(v.min())}-{fmt(v.max())}) at "
                         f"f_p = {fmt(g.attrs.get('f_p_uN', float('nan')))} uN")],
                   n=str(len(v)), note="woundheal.model.calibration.single_cell_speed after a 10-min transient "
                   "(docs/model.md, Calibration)")


@check("C04", "coverage = 0 at k_p = 0; >= 0.95 for t >= first step at k_p = 1000; Spearman rho(k_p, "
              "coverage) > 0, p < 0.05 at 5, 10, 20, 30, 40 min; replicate-mean coverage non-decreasing "
              "(dips <= 0.05) up to 0.9 t_c for 0 < k_p < 1000")
def c04(s):
    g = s.sweep("fig1", "G_inset")
    var(g, "ts_purse_string_fraction")   # NotRun when the whole sweep lacks the series
    kps = [float(k) for k in dim_values(g, "k_p")]
    parts = []
    if 0.0 in kps:
        t, cov = _series(sel(g, k_p=0.0), "ts_purse_string_fraction")
        mx = float(np.nanmax(cov)) if np.isfinite(cov).any() else float("nan")
        parts.append(Part("k_p = 0: coverage = 0", bool(mx == 0.0), f"max = {fmt(mx)}"))
    else:
        parts.append(Part("k_p = 0: coverage = 0", None, why="k_p = 0 not in the grid"))
    if 1000.0 in kps:
        t, cov = _series(sel(g, k_p=1000.0), "ts_purse_string_fraction")
        c = cov[:, t >= 0.6 - 1e-9]   # the first resampled time after the first step (dt = 0.06 min)
        mn = float(np.nanmin(c)) if np.isfinite(c).any() else float("nan")
        parts.append(Part("k_p = 1000: coverage >= 0.95", bool(mn >= 0.95), f"min over t >= 0.6 min = {fmt(mn)}"))
    else:
        parts.append(Part("k_p = 1000: coverage >= 0.95", None, why="k_p = 1000 not in the grid"))
    for tt in (5.0, 10.0, 20.0, 30.0, 40.0):
        name = f"rho at {tt:g} min"
        if len(kps) < 2:
            # one k_p value: rho is undefined (a part, not silently left out)
            parts.append(Part(name, None, why=f"(k_p grid has {len(kps)} value: rho undefined)"))
            continue
        xs, ys = [], []
        for k in kps:
            t, cov = _series(sel(g, k_p=k), "ts_purse_string_fraction", allow_nan=True)
            j = int(np.abs(t - tt).argmin())
            if abs(t[j] - tt) <= 0.31:
                # NaN = the run had already closed (no wound edge, no coverage): not a sample
                y = cov[:, j]
                y = y[np.isfinite(y)]
                xs += [k] * len(y)
                ys += list(y)
        if not ys:
            parts.append(Part(name, None, why="(no run reaches this time)"))
        else:
            parts.append(trend_part(name, xs, ys, +1))
    # every intermediate k_p is scored; one without a usable series (every run failed, or fewer than
    # 2 frames before 0.9 t_c with every replicate's coverage defined) is named, not skipped: it
    # leaves the part undefined unless another k_p already dips too far
    mono, unusable = [], []
    for k in kps:
        if not 0 < k < 1000:
            continue
        cell = sel(g, k_p=k)
        v, _, _ = tc(cell)
        t, cov = _series(cell, "ts_purse_string_fraction", allow_nan=True)
        if not len(v):
            unusable.append(f"k_p={fmt(k)} (no run)")
            continue
        mean = np.nanmean(cov, axis=0)
        m = (t <= 0.9 * float(np.min(v))) & np.all(np.isfinite(cov), axis=0)
        if m.sum() < 2:
            unusable.append(f"k_p={fmt(k)} (< 2 frames)")
            continue
        dip = float(np.max(np.maximum.accumulate(mean[m]) - mean[m]))
        mono.append((k, dip))
    oks = [d <= 0.05 for _, d in mono] + [None] * len(unusable)
    txt = ("largest dip " + ", ".join(f"k_p={fmt(k)}: {fmt(d)}" for k, d in mono)) if mono else ""
    if unusable:
        txt = (txt + "; " if txt else "") + "no usable series at " + ", ".join(unusable)
    parts.append(Part("non-decreasing", combine(oks) if oks else None, txt,
                      why="(an intermediate k_p has no usable coverage series)" if oks
                      else "(no intermediate k_p in the grid)"))
    return Outcome(parts, n=f"{len(kps)} k_p x {g.sizes.get('replicate', 0)} replicates")


@check("C05", "k_p = 4: mean coverage at 15 min in [0.4, 0.8]; at 0.5 t_c >= 0.8; at 0.8 t_c >= 0.9")
def c05(s):
    g = mode_sel(s.sweep("fig1", "G"), "M")
    a, b, c = (float(np.mean(reps(var(g, k)))) for k in ("coverage_15min", "coverage_half_tc", "coverage_08_tc"))
    parts = [Part("coverage(15 min)", bool(0.4 <= a <= 0.8), fmt(a)),
             Part("coverage(0.5 t_c)", bool(b >= 0.8), fmt(b)),
             Part("coverage(0.8 t_c)", bool(c >= 0.9), fmt(c))]
    return Outcome(parts, n=str(len(reps(var(g, "coverage_15min")))), note=censor_note(g) +
                   ("; t_c of censored runs is t_end" if tc(g)[1] else ""))


def _two_segment(t, y):
    """Best two-segment continuous piecewise-linear fit of y(t) (breakpoint by least squares):
    (early slope, late slope, breakpoint, delta BIC vs one segment)."""
    n = len(t)
    X1 = np.c_[np.ones(n), t]
    r1 = y - X1 @ np.linalg.lstsq(X1, y, rcond=None)[0]
    rss1 = float(r1 @ r1)
    best = None
    for j in range(2, n - 2):
        tb = t[j]
        X = np.c_[np.ones(n), t, np.maximum(t - tb, 0.0)]
        coef = np.linalg.lstsq(X, y, rcond=None)[0]
        r = y - X @ coef
        rss = float(r @ r)
        if best is None or rss < best[0]:
            best = (rss, coef[1], coef[1] + coef[2], tb)
    if best is None:
        return None
    rss2 = max(best[0], 1e-300)
    bic1 = n * np.log(max(rss1, 1e-300) / n) + 2 * np.log(n)
    bic2 = n * np.log(rss2 / n) + 4 * np.log(n)
    return best[1], best[2], best[3], bic2 - bic1


@check("C06", "k_p = 4, ln A on A in [0.02, 1] A0: |late slope| >= 1.5 |early slope| in >= 4 of 5 replicates; "
              "dBIC < -10; breakpoint where mean coverage >= 0.5")
def c06(s):
    g = mode_sel(s.sweep("fig1", "G"), "M")
    t, a = _series(g, "ts_area_fraction")
    _, cov = _series(g, "ts_purse_string_fraction")
    ratios, bics, covs, short = [], [], [], 0
    mean_cov = np.nanmean(cov, axis=0)
    live = not_failed(g)
    for row in a[live]:
        m = np.isfinite(row) & (row >= 0.02) & (row > 0)
        fit = _two_segment(t[m], np.log(row[m])) if m.sum() >= 8 else None
        if fit is None:
            short += 1     # too few frames above 0.02 A0 to fit: undefined, still counted in n
            continue
        e, l, tb, dbic = fit
        ratios.append(abs(l) / abs(e) if e != 0 else np.inf)
        bics.append(dbic)
        covs.append(float(mean_cov[int(np.abs(t - tb).argmin())]))
    if not ratios:
        raise NotRun("no replicate with enough frames above 0.02 A0")
    ratios, bics, covs = map(np.array, (ratios, bics, covs))
    # 4 of 5 over every run that did not fail: a replicate without a fit neither passes nor
    # shrinks n and the number needed (k_of_n)
    ok, count = k_of_n([bool(r >= 1.5) for r in ratios] + [None] * short, 4, 5)
    parts = [Part("late/early slope >= 1.5", ok, f"{count}; ratios " + ", ".join(fmt(r) for r in ratios),
                  why="(replicates without enough frames above 0.02 A0 could decide)"),
             Part("dBIC < -10", bool(np.median(bics) < -10), f"median dBIC = {fmt(np.median(bics))}"),
             Part("coverage at breakpoint >= 0.5", bool(np.median(covs) >= 0.5), f"median {fmt(np.median(covs))}")]
    return Outcome(parts, n=str(len(ratios)), note="dBIC and breakpoint coverage scored on the replicate median; "
                   + censor_note(g))


@check("C07", "MW t_c(50) < t_c(100), p < 0.05; |t_c(N) - t_c(150)|/t_c(150) <= 0.10 for N in {100, 125, 200, 250}")
def c07(s):
    g = s.sweep("s14", "A")
    ns = [float(n) for n in dim_values(g, "N")]
    for n in (50.0, 100.0, 150.0):
        if n not in ns:
            raise NotRun(f"N = {n:g} not in the grid ({ns})")
    parts = [tc_mw_part("t_c(50) < t_c(100)", sel(g, N=50), sel(g, N=100), label=("50", "100"))]
    ref = float(np.mean(tc(sel(g, N=150))[0]))
    devs, oks = {}, []
    for n in (100.0, 125.0, 200.0, 250.0):
        if n not in ns:
            continue
        devs[n] = abs(float(np.mean(tc(sel(g, N=n))[0])) - ref) / ref
        # a deviation of 0 between two cells that never closed is no plateau: undefined
        oks.append(None if all_censored(sel(g, N=n), sel(g, N=150)) else bool(devs[n] <= 0.10))
    parts.append(Part("plateau", combine(oks) if oks else None,
                      ", ".join(f"N={n:g}: {fmt(d)}" for n, d in devs.items()),
                      why="(no N >= 100 besides 150)" if not oks else
                      "(every run at some N and at N = 150 censored: their deviation is undefined)"))
    return Outcome(parts, note=censor_note(g))


@check("C08", "(max - min)/mean of replicate-mean t_c over RHO <= 0.20; Spearman rho(t_c, density) "
              "not significant (p > 0.05) or |rho| < 0.4")
def c08(s):
    g = s.sweep("s14", "B")
    rh = dim_values(g, "rho")
    if len(rh) < 2:
        raise NotRun("rho grid has one value")
    means = np.array([np.mean(tc(sel(g, rho=r))[0]) for r in rh])
    spread = float((means.max() - means.min()) / means.mean())
    xs, ys = [], []
    for r in rh:
        v = tc(sel(g, rho=r))[0]
        xs += [r] * len(v)
        ys += list(v)
    rho, p = spearman(xs, ys)
    cells = [sel(g, rho=r) for r in rh]
    # an insensitivity claim is not supported by runs that never closed: a spread of 0 and an
    # undefined rho from runs all tied at t_max are NOT RUN, never a PASS
    parts = [censored_part("spread", *cells, what="the spread", text=fmt(spread))
             or Part("spread", bool(spread <= 0.20), fmt(spread)),
             censored_part("rho", *cells, what="rho", text=f"rho = {fmt(rho)}, p = {fmt(p)}")
             or Part("rho", bool(not (p < ALPHA) or abs(rho) < 0.4) if np.isfinite(rho) else None,
                     f"rho = {fmt(rho)}, p = {fmt(p)}", p=p, why="(rho undefined: fewer than 3 runs or t_c constant)")]
    return Outcome(parts, n=str(len(xs)), note=censor_note(g))


@check("C09", "S15 at 30/36/42 min (k_p = 4): rel. RMS ||T_B - T_C||/||T_C|| <= 0.30 and Pearson r of each "
              "component >= 0.9; with both laws, report which passes")
def c09(s):
    g = s.sweep("s15", "AD")
    out = {}
    for law in ("paper", "network"):
        e = float(np.nanmean(reps(var(g, f"traction_rel_rms_{law}"))))
        r = float(np.nanmin(reps(var(g, f"traction_r_min_{law}"))))
        out[law] = (e, r, e <= 0.30 and r >= 0.9)
    parts = [Part(f"{law} law", bool(ok) if law == "paper" else bool(ok), f"rel. RMS = {fmt(e)}, min r = {fmt(r)}",
                  required=(law == "paper"))
             for law, (e, r, ok) in out.items()]
    return Outcome(parts, note="scored on the paper's law (the figures' law); the network law is reported")


@check("C10", "k_p = 4 at 0.3 and 0.6 t_c: mean |T| (d < 15 um) >= 2 x mean |T| (30-45 um); 24-sector CV of "
              "|T| in the edge band >= 0.3")
def c10(s):
    g = s.sweep("fig1", "CF")
    parts = []
    for sfx, tt in (("03", "0.3"), ("06", "0.6")):
        loc = float(np.mean(reps(var(g, f"traction_localisation_{sfx}"))))
        cv = float(np.mean(reps(var(g, f"traction_azimuthal_cv_{sfx}"))))
        parts += [Part(f"localisation at {tt} t_c", bool(loc >= 2), fmt(loc)),
                  Part(f"azimuthal CV at {tt} t_c", bool(cv >= 0.3), fmt(cv))]
    return Outcome(parts, n=str(len(reps(var(g, "traction_localisation_03")))),
                   note="replicate means; " + censor_note(g))


def _roughness_lnA(t, a):
    """RMS of ln A(t) minus its 5-min centred moving average (A in [0.05, 1] A0)."""
    m = np.isfinite(a) & (a >= 0.05)
    if m.sum() < 12:
        return float("nan")
    y = np.log(a[m])
    dt = float(np.median(np.diff(t)))
    w = max(3, int(round(5.0 / dt)) | 1)
    k = np.ones(w) / w
    sm = np.convolve(np.pad(y, w // 2, mode="edge"), k, mode="valid")
    return float(np.sqrt(np.mean((y - sm) ** 2)))


@check("C11", "over KOFF at k_p = 4: Spearman rho(1/k_off, mean |T|) > 0; rho(1/k_off, azimuthal CV) < 0; "
              "rho(1/k_off, roughness of ln A) > 0; each p < 0.05")
def c11(s):
    g = mode_sel(s.sweep("s4", "D"), "M")
    ko = dim_values(g, "k_off")
    if len(ko) < 2:
        raise NotRun(f"k_off grid has {len(ko)} value(s)")
    x, mt, cv, rough = [], [], [], []
    for k in ko:
        c = sel(g, k_off=k)
        t, a = _series(c, "ts_area_fraction")
        for i in range(c.sizes["replicate"]):
            x.append(1.0 / float(k))
            mt.append(float(var(c, "mean_traction_magnitude").values.ravel()[i]))
            cv.append(float(var(c, "traction_azimuthal_cv").values.ravel()[i]))
            rough.append(_roughness_lnA(t, a[i]))
    parts = [trend_part("mean |T|", x, mt, +1), trend_part("azimuthal CV", x, cv, -1),
             trend_part("roughness", x, rough, +1)]
    return Outcome(parts, n=str(len(x)))


@check("C12", "3 pN x 1e5 motors = 300 nN = default gamma_ps")
def c12(s):
    from ..model.params import Params

    prod = 3e-3 * 1e5  # nN
    g = float(Params().gamma_ps)
    return Outcome([Part("arithmetic", bool(abs(prod - 300.0) < 1e-9), f"3 pN x 1e5 = {fmt(prod)} nN"),
                    Part("default gamma_ps", bool(abs(g - prod) < 1e-9), f"Params().gamma_ps = {fmt(g)} nN")],
                   n="-")
