"""Section 2.4 of the spec: wound size and shape (C46-C63)."""
from __future__ import annotations

import numpy as np
from scipy import stats

from ._core import NotRun, Outcome, Part, check, fmt
from ._data import (ALPHA, TC, all_censored, argmin_parts, censor_note, censored_part, constant,
                    dim_values, m_fastest, mode_sel, mw_less, mw_part, need_levels, reps, rng, sel, spearman, tc,
                    tc_mw_part, tc_trend_part, obs_trend_part, var)
from ..observables.summary import VN_KAPPA_STATS


def _cell_means(g, over, name=TC):
    """mean over replicates, dims (over, k_p)."""
    return var(g, name).mean("replicate").transpose(over, "k_p")


@check("C46", "each k_p in KP: Spearman rho(t_c, R) > 0, p < 0.05 over RAD x replicates")
def c46(s):
    g = s.sweep("fig2", "AB")
    need_levels(dim_values(g, "R"), 2, "R")
    parts = [tc_trend_part(f"k_p = {fmt(k)}", sel(g, k_p=k), "R", +1) for k in dim_values(g, "k_p")]
    return Outcome(parts, note=censor_note(g))


@check("C47", "k_p*(R) = argmin mean t_c: Spearman rho(R, k_p*) < 0, p < 0.05; or non-increasing with <= 1 "
              "violation and k_p*(R_max) < k_p*(R_min)")
def c47(s):
    g = s.sweep("fig2", "AB")
    rs = dim_values(g, "R")
    need_levels(rs, 2, "R")
    m = _cell_means(g, "R")
    kps = np.array([float(k) for k in dim_values(g, "k_p")])
    kstar = kps[np.nanargmin(m.values, axis=1)]
    # k_p*(R) of an R at which no run closed is a tie at t_max (the first k_p by default): undefined
    dead = [r for r in rs if all_censored(sel(g, R=r))]
    if dead:
        return Outcome([Part("k_p* falls with R", None, f"k_p*(R) = {', '.join(f'{fmt(r)}: {fmt(k)}' for r, k in zip(rs, kstar))}",
                             why=f"(every run censored at R = {', '.join(fmt(r) for r in dead)}: k_p* undefined there)")],
                       note=censor_note(g))
    rho, p = spearman(rs, kstar)
    viol = int(np.sum(np.diff(kstar) > 0))
    alt = viol <= 1 and kstar[-1] < kstar[0]
    ok = bool((np.isfinite(rho) and rho < 0 and p < ALPHA) or alt)
    return Outcome([Part("k_p* falls with R", ok, f"k_p*(R) = {', '.join(f'{fmt(r)}: {fmt(k)}' for r, k in zip(rs, kstar))}; "
                         f"rho = {fmt(rho)}, p = {fmt(p)}; {viol} increase(s)")], note=censor_note(g))


@check("C48", "Sens(R) = (max - min)/min over k_p of mean t_c: Spearman rho(R, Sens) > 0 and Sens(R_max) > Sens(R_min)")
def c48(s):
    g = s.sweep("fig2", "AB")
    rs = dim_values(g, "R")
    need_levels(rs, 2, "R")
    m = _cell_means(g, "R").values
    sens = (np.nanmax(m, 1) - np.nanmin(m, 1)) / np.nanmin(m, 1)
    # Sens(R) of an R at which no run closed is 0 by the tie at t_max: undefined, never scored
    dead = np.array([all_censored(sel(g, R=r)) for r in rs])
    sens = np.where(dead, np.nan, sens)
    txt = f"Sens = {', '.join(f'{fmt(r)}: {fmt(x)}' for r, x in zip(rs, sens))}"
    why = f"(every run censored at R = {', '.join(fmt(r) for r, d in zip(rs, dead) if d)}: Sens undefined there)"
    ends = Part("Sens(R_max) > Sens(R_min)", None if np.isnan(sens[[0, -1]]).any() else bool(sens[-1] > sens[0]), txt,
                why=why)
    # rho needs every level; with 2 R values Spearman's rho is the sign of the difference (no p is
    # asked for), so it is computed directly rather than left undefined
    if dead.any():
        rp = Part("rho(R, Sens) > 0", None, why=why)
    elif constant(sens):
        rp = Part("rho(R, Sens) > 0", False, "Sens constant over R (no rise)")
    else:
        rho = float(stats.spearmanr(rs, sens).statistic)
        rp = Part("rho(R, Sens) > 0", bool(rho > 0), f"rho = {fmt(rho)}")
    return Outcome([ends, rp], note=censor_note(g))


@check("C49", "\"argmin intermediate\" at R in {20, 25, 30}")
def c49(s):
    g = s.sweep("fig2", "AB")
    big = [r for r in dim_values(g, "R") if float(r) >= 20]
    if not big:
        raise NotRun("no R >= 20 um in the grid")
    parts, _ = argmin_parts(g.sel(R=big), "R", "R", "C49")
    return Outcome(parts, note=censor_note(g))


@check("C50", "each k_p: Spearman rho(<SE>, R) > 0, p < 0.05; log-log slope of <SE> vs R largest at k_p = 0 "
              "(at least larger than at 4 and 1000)")
def c50(s):
    g = s.sweep("fig2", "AB")
    rs = np.array([float(r) for r in dim_values(g, "R")])
    need_levels(rs, 2, "R")
    parts = [obs_trend_part(f"k_p = {fmt(k)}", sel(g, k_p=k), "R", "mean_strain_energy", +1) for k in dim_values(g, "k_p")]
    slopes = {}
    for k in (0.0, 4.0, 1000.0):
        try:
            m = var(sel(g, k_p=k), "mean_strain_energy").mean("replicate").values
        except NotRun:
            continue
        ok = np.isfinite(m) & (m > 0)
        if ok.sum() >= 2:
            slopes[k] = float(np.polyfit(np.log(rs[ok]), np.log(m[ok]), 1)[0])
    if {0.0, 4.0, 1000.0} <= set(slopes):
        parts.append(Part("slope(0) largest", bool(slopes[0.0] > slopes[4.0] and slopes[0.0] > slopes[1000.0]),
                          ", ".join(f"k_p={fmt(k)}: {fmt(v)}" for k, v in slopes.items())))
    else:
        parts.append(Part("slope(0) largest", None, why="(k_p 0, 4 or 1000 missing)"))
    return Outcome(parts)


@check("C51", "each k_p in KP: Spearman rho(t_c, AR) < 0, p < 0.05")
def c51(s):
    g = s.sweep("fig2", "CD")
    need_levels(dim_values(g, "AR"), 2, "AR")
    parts = [tc_trend_part(f"k_p = {fmt(k)}", sel(g, k_p=k), "AR", -1) for k in dim_values(g, "k_p")]
    return Outcome(parts, note=censor_note(g))


@check("C52", "\"argmin intermediate\" at each AR; relative gain g(AR) = [t(0) - min_kp t]/t(0) smaller at the "
              "largest AR than at AR = 1")
def c52(s):
    g = s.sweep("fig2", "CD")
    parts, _ = argmin_parts(g, "AR", "AR", "C52")
    ars = dim_values(g, "AR")
    m = _cell_means(g, "AR").values
    k0 = [float(k) for k in dim_values(g, "k_p")].index(0.0)
    gain = (m[:, k0] - np.nanmin(m, 1)) / m[:, k0]
    # g = 0 at an AR where no run closed is a tie at t_max: undefined
    gain = np.where([all_censored(sel(g, AR=a)) for a in ars], np.nan, gain)
    if len(ars) >= 2 and float(ars[0]) == 1.0:
        parts.append(Part("g(AR_max) < g(1)", None if np.isnan(gain[[0, -1]]).any() else bool(gain[-1] < gain[0]),
                          ", ".join(f"AR={a}: {fmt(x)}" for a, x in zip(ars, gain)),
                          why="(every run censored at AR = 1 or AR_max: g undefined)"))
    else:
        parts.append(Part("g(AR_max) < g(1)", None, why="(needs AR = 1 and a larger AR)"))
    return Outcome(parts, note=censor_note(g))


@check("C53", "each AR, across k_p: Spearman rho(<SE>, t_c) < 0; (tier 3) CV of <SE> t_c across k_p <= 0.3")
def c53(s):
    g = s.sweep("fig2", "CD")
    t = _cell_means(g, "AR").values
    e = _cell_means(g, "AR", "mean_strain_energy").values
    parts = []
    for i, a in enumerate(dim_values(g, "AR")):
        r, _ = spearman(e[i], t[i])
        prod = e[i] * t[i]
        cv = float(np.std(prod) / np.mean(prod))
        parts.append(censored_part(f"AR = {a}", sel(g, AR=a), what="rho") or
                     Part(f"AR = {a}", bool(r < 0) if np.isfinite(r) else (False if constant(t[i]) else None),
                          f"rho = {fmt(r)}" + (" (t_c constant)" if constant(t[i]) else ""), why="(rho undefined)"))
        parts.append(Part(f"AR = {a} CV(<SE> t_c) <= 0.3", bool(cv <= 0.3), fmt(cv), required=False))
    return Outcome(parts, note=censor_note(g))


@check("C54", "k_p = 0: t_c(AR = 4)/t_c(AR = 1) in [0.3, 0.75]; wound aspect ratio grows over time")
def c54(s):
    g = mode_sel(s.sweep("fig2", "CD"), "C")
    ars = [float(a) for a in dim_values(g, "AR")]
    if 4.0 not in ars or 1.0 not in ars:
        raise NotRun(f"needs AR = 1 and 4 (grid {ars})")
    r = float(np.mean(tc(sel(g, AR=4.0))[0]) / np.mean(tc(sel(g, AR=1.0))[0]))
    return Outcome([censored_part("t_c ratio", sel(g, AR=4.0), sel(g, AR=1.0), what="the ratio", text=fmt(r))
                    or Part("t_c ratio", bool(0.3 <= r <= 0.75), fmt(r)),
                    Part("AR_w(t) grows", None, why="(wound aspect-ratio series not in the summaries)")],
                   note=censor_note(g))


@check("C55", "k_p = 1000, AR = 4: tip v_n >= 1.5 x minor-axis v_n over [0, 0.3] t_c; AR_w(t) decreases; "
              "t_c(AR = 4) < t_c(AR = 1) (MW)")
def c55(s):
    g = mode_sel(s.sweep("fig2", "CD"), "PS")
    ars = [float(a) for a in dim_values(g, "AR")]
    if 4.0 not in ars or 1.0 not in ars:
        raise NotRun(f"needs AR = 1 and 4 (grid {ars})")
    return Outcome([Part("tip speeds", None, why="(per-vertex v_n by polar angle not in the summaries)"),
                    Part("AR_w(t) decreases", None, why="(wound aspect-ratio series not in the summaries)"),
                    tc_mw_part("t_c(AR 4) < t_c(AR 1)", sel(g, AR=4.0), sel(g, AR=1.0), label=("AR4", "AR1"))],
                   note=censor_note(g))


def _modes_shape(s):
    g = s.sweep("fig2", "E")
    return g, dim_values(g, "flower_eps")


@check("C56", "each concave shape: mean t_c(M) < t_c(C) and < t_c(PS), one-sided MW p < 0.05 (n = 5)")
def c56(s):
    g, eps = _modes_shape(s)
    parts = []
    for e in eps:
        c = sel(g, flower_eps=e)
        m, cr, ps = (tc(mode_sel(c, k))[0] for k in ("M", "C", "PS"))
        p1, p2 = mw_less(m, cr), mw_less(m, ps)
        parts.append(Part(f"eps = {e}", m_fastest(c),
                          f"M {fmt(np.mean(m))}, C {fmt(np.mean(cr))}, PS {fmt(np.mean(ps))} min; p {fmt(p1)}/{fmt(p2)}",
                          p=max(p1, p2), why="(no run of M and of a compared mode closed, no closure times, or too few replicates for MW p < 0.05: "
                              "the comparison is undefined)"))
    return Outcome(parts, n=f"{g.sizes.get('replicate', 0)} per cell", note=censor_note(g))


@check("C57", "each concave shape: mean t_c(CS) <= mean t_c(M) + SEM(M); preferred: MW t_c(CS) > t_c(M) not significant")
def c57(s):
    g, eps = _modes_shape(s)
    parts = []
    for e in eps:
        c = sel(g, flower_eps=e)
        ccs, cm = mode_sel(c, "CS"), mode_sel(c, "M")
        cs, m = tc(ccs)[0], tc(cm)[0]
        sem = float(np.std(m, ddof=1) / np.sqrt(len(m))) if len(m) > 1 else np.nan
        p = mw_less(m, cs)
        txt = f"CS {fmt(np.mean(cs))} vs M {fmt(np.mean(m))} + SEM {fmt(sem)} min"
        # nothing closed: "at least as fast" says nothing (the shared censoring rule)
        parts.append(censored_part(f"eps = {e}", ccs, cm, what="the comparison", text=txt)
                     or Part(f"eps = {e}", bool(np.mean(cs) <= np.mean(m) + sem), txt))
        parts.append(censored_part(f"eps = {e} MW CS > M not significant", ccs, cm, what="the MW test", required=False)
                     or Part(f"eps = {e} MW CS > M not significant", bool(not (p < ALPHA)) if np.isfinite(p) else None,
                             f"p = {fmt(p)}", required=False, why="(fewer than 2 runs)"))
    return Outcome(parts, note="CS at the configured kappa* (config modes.CS), not yet the S7 Fig B argmin; " + censor_note(g))


# ------------------------------------------------------------------ velocity-curvature (Fig 2F)
def _vn_stats(cell):
    """Per-replicate sufficient statistics, shape (replicate, stat)."""
    cols = [np.asarray(var(cell, f"vn_kappa_{k}").values, float).ravel() for k in VN_KAPPA_STATS]
    a = np.stack(cols, axis=1)
    return a[np.all(np.isfinite(a), axis=1) & (a[:, 0] > 2)]


def _ols(tot):
    d = dict(zip(VN_KAPPA_STATS, tot))
    n = d["n"]
    sxx = d["sum_kk"] - d["sum_k"] ** 2 / n
    sxy = d["sum_kv"] - d["sum_k"] * d["sum_v"] / n
    a = sxy / sxx if sxx > 0 else np.nan
    b = (d["sum_v"] - a * d["sum_k"]) / n
    return a, b, d


def _slope_boot(st, key, n_boot=1000):
    """Pooled OLS slope of v_n on kappa and its bootstrap over replicates: (a, b, d, p(a <= 0), p(a >= 0))."""
    a, b, d = _ols(st.sum(0))
    g = rng("vn_kappa", *key)
    boots = []
    for _ in range(n_boot):
        idx = g.integers(0, len(st), len(st))
        boots.append(_ols(st[idx].sum(0))[0])
    boots = np.array(boots)
    boots = boots[np.isfinite(boots)]
    p_le = float((np.sum(boots <= 0) + 1) / (len(boots) + 1)) if len(boots) else np.nan
    return a, b, d, p_le, boots


def _fg(s, mode):
    g = s.sweep("fig2", "FG")
    st = _vn_stats(mode_sel(g, mode))
    if len(st) < 2:
        raise NotRun(f"fewer than 2 replicates with velocity-curvature samples for mode {mode}")
    return g, st


@check("C58", "k_p = 1000, right-most shape, t <= 0.7 t_c: v_n = a kappa + b with a > 0 (bootstrap over replicates "
              "p < 0.05); mean v_n(kappa < -0.05) < mean v_n(kappa > 0.05); (tier 3) |b| < 0.3 mean |v_n|")
def c58(s):
    g, st = _fg(s, "PS")
    a, b, d, p, _ = _slope_boot(st, ("C58",))
    vneg = d["sum_v_neg"] / d["n_neg"] if d["n_neg"] else np.nan
    vpos = d["sum_v_pos"] / d["n_pos"] if d["n_pos"] else np.nan
    mean_v = d["sum_v"] / d["n"]
    return Outcome([Part("slope a > 0", bool(a > 0 and p < ALPHA), f"a = {fmt(a)} um^2/hr, b = {fmt(b)} um/hr, p_boot = {fmt(p)}", p=p),
                    Part("v_n(kappa<-0.05) < v_n(kappa>0.05)", bool(vneg < vpos) if np.isfinite(vneg) and np.isfinite(vpos) else None,
                         f"{fmt(vneg)} vs {fmt(vpos)} um/hr (n = {int(d['n_neg'])}/{int(d['n_pos'])})", why="(no samples in a class)"),
                    Part("|b| < 0.3 mean v_n", bool(abs(b) < 0.3 * abs(mean_v)), f"|b| = {fmt(abs(b))}, mean v_n = {fmt(mean_v)}",
                         required=False)],
                   n=f"{len(st)} replicates, {int(d['n'])} samples",
                   note="tier-3 part uses |mean v_n| in place of mean |v_n| (only sums are summarised)")


@check("C59", "k_p = 0: v_n = a kappa + b with a not significant (p > 0.05) or |a| IQR(kappa) < 0.2 mean v_n")
def c59(s):
    g, st = _fg(s, "C")
    a, b, d, p_le, boots = _slope_boot(st, ("C59",))
    p_ge = float((np.sum(boots >= 0) + 1) / (len(boots) + 1)) if len(boots) else np.nan
    p_two = float(min(1.0, 2 * min(p_le, p_ge)))
    q25 = np.nanmedian(reps(var(mode_sel(g, "C"), "kappa_q25")))
    q75 = np.nanmedian(reps(var(mode_sel(g, "C"), "kappa_q75")))
    iqr = q75 - q25
    mean_v = d["sum_v"] / d["n"]
    eff = abs(a) * iqr
    # "a not significant" needs a defined bootstrap p: an undefined one (degenerate resamples)
    # leaves only the effect-size branch, and with neither defined the part is n/a, never a PASS
    if np.isfinite(p_two):
        ok = bool(not (p_two < ALPHA) or eff < 0.2 * mean_v)
    else:
        ok = True if (np.isfinite(eff) and eff < 0.2 * mean_v) else None
    return Outcome([Part("no curvature dependence", ok, f"a = {fmt(a)}, p_boot(two-sided) = {fmt(p_two)}; |a| IQR = {fmt(eff)} "
                         f"vs 0.2 mean v_n = {fmt(0.2 * mean_v)} um/hr", p=p_two,
                         why="(slope and its bootstrap undefined: no curvature spread)")],
                   n=f"{len(st)} replicates, {int(d['n'])} samples", note="IQR(kappa) = median over replicates of the per-run IQR")


@check("C60", "pooled mean v_n(M) > v_n(C) and > v_n(PS), bootstrap 95 % CI of the differences excluding 0; "
              "(tier 3) a_M < 0 and a_M < a_PS")
def c60(s):
    g = s.sweep("fig2", "FG")
    st = {}
    for m in ("M", "C", "PS"):
        x = _vn_stats(mode_sel(g, m))
        if len(x) < 2:
            raise NotRun(f"fewer than 2 replicates with velocity-curvature samples for mode {m}")
        st[m] = x
    r = rng("C60")
    means = {m: x[:, 2].sum() / x[:, 0].sum() for m, x in st.items()}
    parts = []
    for other in ("C", "PS"):
        diffs = []
        for _ in range(1000):
            a = st["M"][r.integers(0, len(st["M"]), len(st["M"]))]
            b = st[other][r.integers(0, len(st[other]), len(st[other]))]
            diffs.append(a[:, 2].sum() / a[:, 0].sum() - b[:, 2].sum() / b[:, 0].sum())
        lo, hi = np.percentile(diffs, [2.5, 97.5])
        parts.append(Part(f"v_n(M) > v_n({other})", bool(lo > 0), f"{fmt(means['M'])} vs {fmt(means[other])} um/hr, "
                          f"95 % CI of difference [{fmt(lo)}, {fmt(hi)}]"))
    aM, aP = _ols(st["M"].sum(0))[0], _ols(st["PS"].sum(0))[0]
    parts.append(Part("a_M < 0 and a_M < a_PS", bool(aM < 0 and aM < aP), f"a_M = {fmt(aM)}, a_PS = {fmt(aP)}", required=False))
    return Outcome(parts)


@check("C61", "argmin over KSTAR of mean t_c strictly inside the grid; t_c(kappa*_opt) <= t_c(M) + SEM(M); "
              "extremes approach PS / C (reported)")
def c61(s):
    g = s.sweep("s7", "B")
    ks = dim_values(g, "kappa_star")
    need_levels(ks, 3, "kappa_star")
    means = np.array([np.mean(tc(sel(g, kappa_star=k))[0]) for k in ks])
    i = int(np.argmin(means))
    txt = f"argmin kappa* = {ks[i]} (means {', '.join(fmt(m) for m in means)})"
    parts = [censored_part("interior minimum", g, what="the argmin", text=txt)
             or Part("interior minimum", bool(0 < i < len(ks) - 1), txt)]
    gm = s.sweep("s7", "B_modes")
    m = tc(mode_sel(gm, "M"))[0]
    sem = float(np.std(m, ddof=1) / np.sqrt(len(m))) if len(m) > 1 else np.nan
    txt = f"{fmt(means[i])} vs {fmt(np.mean(m))} + {fmt(sem)}"
    parts.append(censored_part("t_c(opt) <= t_c(M) + SEM", g, mode_sel(gm, "M"), what="the comparison", text=txt)
                 or Part("t_c(opt) <= t_c(M) + SEM", bool(means[i] <= np.mean(m) + sem), txt))
    parts.append(Part("extremes vs pure modes", True, f"t_c(kappa*_min) = {fmt(means[0])} vs PS {fmt(np.mean(tc(mode_sel(gm, 'PS'))[0]))}; "
                      f"t_c(kappa*_max) = {fmt(means[-1])} vs C {fmt(np.mean(tc(mode_sel(gm, 'C'))[0]))}", required=False))
    return Outcome(parts, note=censor_note(g))


@check("C62", "right-most shape: time-mean kappa of PS cells > kappa*, of crawling cells < kappa*; circular wound "
              "with kappa* = 0.1: coverage < 0.2 for t < 5 min and rising")
def c62(s):
    s.sweep("fig2", "FG")
    raise NotRun("per-cell CS-rule curvature by mode is not in the summaries, and no sweep runs curvature "
                 "sensing on a circular wound at kappa* = 0.1 /um")


@check("C63", "fraction of perimeter with kappa < 0 at 0.5 t_c lower under PS than C (MW p < 0.05); roughness C > PS")
def c63(s):
    g = s.sweep("fig2", "FG")
    fc, fp = (reps(var(mode_sel(g, m), "negative_curvature_fraction_half")) for m in ("C", "PS"))
    rc, rp = (reps(var(mode_sel(g, m), "roughness")) for m in ("C", "PS"))
    return Outcome([mw_part("kappa<0 fraction PS < C", fp, fc, label=("PS", "C")),
                    mw_part("roughness PS < C", rp, rc, label=("PS", "C"))])
