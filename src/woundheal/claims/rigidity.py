"""Section 2.3 of the spec: substrate rigidity (C28-C45)."""
from __future__ import annotations

import numpy as np
from scipy import stats

from ._core import NotRun, Outcome, Part, check, fmt
from ._data import (ALPHA, TC, all_censored, argmin_parts, censor_note, censored_part, combine, constant,
                    dim_values, frac_needed, guarded, k_of_n, m_fastest, mode_sel, mw_less, mw_power_why, need_levels, pairs,
                    pearson, reps, sel, spearman, tc, tc_trend_part, trend_part, var)


def _pearson_es(g, mode):
    """Pearson r and p of t_c on E_s and on log E_s for ``mode``, the number of runs, and the reason
    r is undefined ("" when defined): every run censored (all t_c tied at t_max), or t_c constant."""
    cell = mode_sel(g, mode)
    x, y = pairs(cell, "E_s", TC)
    r, p = pearson(x, y)
    rl, pl = pearson(np.log(x), y)
    if all_censored(*(sel(cell, E_s=e) for e in dim_values(cell, "E_s"))):
        why = f"(every {mode} run censored at t_max: r undefined)"
    elif not np.isfinite(r):
        why = f"(r undefined for {mode}: fewer than 3 runs or t_c constant)"
    else:
        why = ""
    return r, p, rl, pl, len(x), why


def _fig3(s):
    g = s.sweep("fig3", "AB")
    need_levels(dim_values(g, "E_s"), 2, "E_s")
    return g


@check("C28", "k_p = 1000: Pearson r(t_c, E_s) > 0, p < 0.05 (n = 25 in the paper: 5 E_s x 5); also log E_s")
def c28(s):
    g = _fig3(s)
    r, p, rl, pl, n, why = _pearson_es(g, "PS")
    # t_c measured and constant over E_s is no trend (FAIL); all censored is undefined (NOT RUN)
    flat = constant(tc(mode_sel(g, "PS"))[0]) and "censored" not in why
    parts = [Part("r(t_c, E_s) > 0", bool(r > 0 and p < ALPHA) if not why else (False if flat else None),
                  f"r = {fmt(r)}, p = {fmt(p)}" + (" (t_c constant: no trend)" if flat else ""), p=p, why=why),
             Part("log E_s", bool(rl > 0 and pl < ALPHA) if np.isfinite(rl) else None,
                  f"r = {fmt(rl)}, p = {fmt(pl)}", required=False)]
    return Outcome(parts, n=str(n), note=censor_note(mode_sel(g, "PS")))


@check("C29", "k_p = 0: Pearson |r(t_c, E_s)| not significant (|r| < 0.396 at n = 25, i.e. p > 0.05); |r_C| < r_PS")
def c29(s):
    g = _fig3(s)
    r, p, _, _, n, why_c = _pearson_es(g, "C")
    rps, _, _, _, _, why_ps = _pearson_es(g, "PS")
    # "t_c does not depend on E_s" is not supported by runs that never closed: an undefined r_C is
    # NOT RUN, never "not significant" (nor r = 0)
    parts = [Part("r_C not significant", None if why_c else bool(not (p < ALPHA)), f"r_C = {fmt(r)}, p = {fmt(p)}",
                  p=p, why=why_c),
             Part("|r_C| < r_PS", None if (why_c or why_ps) else bool(abs(r) < rps),
                  f"|r_C| = {fmt(abs(r))}, r_PS = {fmt(rps)}", why=why_c or why_ps)]
    return Outcome(parts, n=str(n), note="threshold as p > 0.05 for this grid's n; " + censor_note(mode_sel(g, "C")))


@check("C30", "r_M < r_PS; preferred: r_M not significant")
def c30(s):
    g = _fig3(s)
    rm, pm, _, _, n, why_m = _pearson_es(g, "M")
    rps, _, _, _, _, why_ps = _pearson_es(g, "PS")
    parts = [Part("r_M < r_PS", None if (why_m or why_ps) else bool(rm < rps), f"r_M = {fmt(rm)}, r_PS = {fmt(rps)}",
                  why=why_m or why_ps),
             Part("r_M not significant", None if why_m else bool(not (pm < ALPHA)), f"p = {fmt(pm)}", required=False,
                  why=why_m)]
    return Outcome(parts, n=str(n))


@check("C31", "\"argmin intermediate\" (section 0) at every E_s")
def c31(s):
    g = s.sweep("fig3", "AB")
    parts, _ = argmin_parts(g, "E_s", "E_s", "C31")
    return Outcome(parts, n=f"{g.sizes.get('replicate', 0)} per cell", note=censor_note(g))


@check("C32", "for k_p in {8, 16, 1000}: Spearman rho(t_c, E_s) > 0, p < 0.05")
def c32(s):
    g = _fig3(s)
    parts = []
    for k in (8.0, 16.0, 1000.0):
        if k in [float(x) for x in dim_values(g, "k_p")]:
            parts.append(tc_trend_part(f"k_p = {k:g}", sel(g, k_p=k), "E_s", +1))
    if not parts:
        raise NotRun("none of k_p = 8, 16, 1000 in the grid")
    return Outcome(parts, note=censor_note(g))


@check("C33", "each k_p, E_s in {0.5, 1, 4, 16}: replicate-mean <SE> strictly decreasing and Spearman "
              "rho(<SE>, E_s) < 0, p < 0.05; diagnostic: <SE>(0.1) not larger than <SE>(0.5)")
def c33(s):
    g = s.sweep("fig3", "AB")
    es = [e for e in dim_values(g, "E_s") if float(e) >= 0.5]
    need_levels(es, 2, "E_s >= 0.5")
    def column(k):
        cell = sel(g, k_p=k)
        means = [float(np.mean(reps(var(sel(cell, E_s=e), "mean_strain_energy")))) for e in es]
        dec = bool(np.all(np.diff(means) < 0))
        xs, ys = [], []
        for e in es:
            v = reps(var(sel(cell, E_s=e), "mean_strain_energy"))
            xs += [e] * len(v)
            ys += list(v)
        tp = trend_part(f"k_p = {fmt(k)}", xs, ys, -1)
        # not decreasing is a FAIL whatever rho; an undefined rho leaves a decreasing column n/a
        return Part(tp.name, combine([dec, tp.ok]), f"means {', '.join(fmt(m) for m in means)}; {tp.text}", p=tp.p,
                    why=tp.why)

    # one k_p column without <SE> is n/a, the others are scored
    return Outcome([guarded(f"k_p = {fmt(k)}", lambda k=k: column(k)) for k in dim_values(g, "k_p")])


@check("C34", "over all (E_s, k_p) cells: Spearman rho(mean t_c, mean <SE>) < 0, p < 0.01; within each E_s rho < 0; "
              "argmax <SE> = argmin t_c or adjacent")
def c34(s):
    g = s.sweep("fig3", "AB")
    t = var(g, TC).mean("replicate")
    e = var(g, "mean_strain_energy").mean("replicate")
    t, e = t.transpose("E_s", "k_p").values, e.transpose("E_s", "k_p").values
    rho, p = spearman(t.ravel(), e.ravel())
    esv = dim_values(g, "E_s")
    parts = [censored_part("all cells", g, what="rho") or
             Part("all cells", bool(rho < 0 and p < 0.01) if np.isfinite(rho) else (False if constant(t) else None),
                  f"rho = {fmt(rho)}, p = {fmt(p)}, n = {t.size}" + (" (t_c constant: no relation)" if constant(t) else ""),
                  p=p, why="(rho undefined)")]
    for i, es in enumerate(esv):
        r, _ = spearman(t[i], e[i])
        parts.append(censored_part(f"E_s = {es}", sel(g, E_s=es), what="rho") or
                     Part(f"E_s = {es}", bool(r < 0) if np.isfinite(r) else (False if constant(t[i]) else None),
                          f"rho = {fmt(r)}" + (" (t_c constant)" if constant(t[i]) else ""), why="(rho undefined)"))
    it = np.unravel_index(np.nanargmin(t), t.shape)
    ie = np.unravel_index(np.nanargmax(e), e.shape)
    adj = max(abs(it[0] - ie[0]), abs(it[1] - ie[1])) <= 1
    txt = f"argmin t_c at {tuple(map(int, it))}, argmax <SE> at {tuple(map(int, ie))} (E_s, k_p indices)"
    parts.append(censored_part("argmax <SE> ~ argmin t_c", g, what="the argmin", text=txt)
                 or Part("argmax <SE> ~ argmin t_c", bool(adj), txt))
    return Outcome(parts, note=censor_note(g))


def _mu(s):
    g = s.sweep("fig3", "F")
    var(g, "mu_eff")
    return g


def mu_vals(cell, mode) -> tuple[np.ndarray, str]:
    """(finite mu_eff of the mode's replicates, why): ``why`` is "" when at least 2 replicates have a
    value, else the reason the cell is undefined (e.g. the wound edge never moved faster than the
    observable's 1 um/hr cut: mu_eff_n_frames = 0). It does not raise, so an undefined cell leaves
    its own sub-test n/a and every other cell is still scored (a FAIL elsewhere stays a FAIL)."""
    c = mode_sel(cell, mode)
    v = np.asarray(c["mu_eff"].values, float).ravel()
    v = v[np.isfinite(v)]
    if len(v) >= 2:
        return v, ""
    nf = np.asarray(c["mu_eff_n_frames"].values, float).ravel() if "mu_eff_n_frames" in c else np.array([np.nan])
    if not len(v) and np.all(nf == 0):
        return v, (f"(mu_eff undefined for {mode}: no frame with |v_r| > 1 um/hr in any replicate; the wound "
                   "edge barely moves)")
    return v, f"(mu_eff defined in {len(v)} {mode} replicate(s); the tests need 2)"


def _t1(v, alternative) -> float:
    """One-sample t-test p of mean v against 0 (NaN with fewer than 2 values)."""
    return float(stats.ttest_1samp(v, 0.0, alternative=alternative).pvalue) if len(v) > 1 else float("nan")


def _sub(p, why) -> bool | None:
    """p < alpha, or None when the sub-test is undefined (a reason, or a NaN p)."""
    return None if why or not np.isfinite(p) else bool(p < ALPHA)


@check("C35", "at every E_s: mean mu_eff(PS) > 0 and mean mu_eff(C) < 0 (one-sample t-test p < 0.05, n = 5); "
              "mu_eff(PS) > mu_eff(M) and > mu_eff(C) (MW p < 0.05)")
def c35(s):
    g = _mu(s)
    parts = []
    for es in dim_values(g, "E_s"):
        c = sel(g, E_s=es)
        (ps, wps), (m, wm), (cr, wc) = (mu_vals(c, k) for k in ("PS", "M", "C"))
        p_ps, p_c = _t1(ps, "greater"), _t1(cr, "less")
        p1, p2 = mw_less(m, ps), mw_less(cr, ps)
        # each of the four sub-tests is scored where its modes are defined
        w1, w2 = wm or wps or mw_power_why(len(m), len(ps)), wc or wps or mw_power_why(len(cr), len(ps))
        ok = combine([_sub(p_ps, wps), _sub(p_c, wc), _sub(p1, w1), _sub(p2, w2)])
        why = "; ".join(dict.fromkeys(w for w in (wps, wm, wc, w1, w2) if w))
        parts.append(Part(f"E_s = {es}", ok, f"mean mu_eff PS {fmt(np.mean(ps) if len(ps) else np.nan)}, "
                          f"M {fmt(np.mean(m) if len(m) else np.nan)}, C {fmt(np.mean(cr) if len(cr) else np.nan)} "
                          f"nN hr/um; t-test p PS>0 {fmt(p_ps)}, C<0 {fmt(p_c)}; MW PS>M {fmt(p1)}, PS>C {fmt(p2)}",
                          p=float(np.nanmax([p_ps, p_c, p1, p2])) if ok is not None else np.nan, why=why))
    return Outcome(parts, n=f"{g.sizes.get('replicate', 0)} per cell")


@check("C36", "at each E_s: mean |mu_eff(M)| < |mu_eff(C)| and < |mu_eff(PS)|, one-sided MW p < 0.05, at >= 4 of 5 E_s")
def c36(s):
    g = _mu(s)
    levels = dim_values(g, "E_s")
    oks, txt = [], []
    for es in levels:
        c = sel(g, E_s=es)
        (m, wm), (cr, wc), (ps, wps) = (mu_vals(c, k) for k in ("M", "C", "PS"))
        m, cr, ps = np.abs(m), np.abs(cr), np.abs(ps)
        p1, p2 = mw_less(m, cr), mw_less(m, ps)
        # a level is undefined (not failed) only when a mode it needs has no mu_eff
        w1, w2 = wm or wc or mw_power_why(len(m), len(cr)), wm or wps or mw_power_why(len(m), len(ps))
        oks.append(combine([_sub(p1, w1), _sub(p2, w2)]))
        mean = (lambda v: fmt(np.mean(v)) if len(v) else "nan")
        txt.append(f"E_s={es}: |M| {mean(m)}, |C| {mean(cr)}, |PS| {mean(ps)}, p {fmt(p1)}/{fmt(p2)}"
                   + "".join(f" {w}" for w in dict.fromkeys((wm, wc, wps, w1, w2)) if w))
    ok, count = k_of_n(oks, 4, 5)
    return Outcome([Part("levels passing", ok, f"{count}; " + "; ".join(txt), why="(undefined levels could decide)")],
                   n=f"{g.sizes.get('replicate', 0)} per cell")


@check("C37", "each mode: Spearman rho(|mu_eff|, E_s) > 0, p < 0.05; replicate means non-decreasing (one violation "
              "within 1 SD allowed)")
def c37(s):
    g = _mu(s)
    need_levels(dim_values(g, "E_s"), 2, "E_s")
    parts = []
    for k in ("C", "PS", "M"):
        # the spec's test is over every E_s level (n = 25): a mode with an undefined level is n/a,
        # and the other modes are still scored
        why = "; ".join(dict.fromkeys(w for w in (mu_vals(sel(g, E_s=e), k)[1] for e in dim_values(g, "E_s")) if w))
        if why:
            parts.append(Part(k, None, why=why))
            continue
        cell = mode_sel(g, k)
        x, y = pairs(cell, "E_s", "mu_eff", np.abs)
        tp = trend_part(f"{k}", x, y, +1)
        means = [np.mean(np.abs(reps(var(sel(cell, E_s=e), "mu_eff")))) for e in dim_values(cell, "E_s")]
        sds = [np.std(np.abs(reps(var(sel(cell, E_s=e), "mu_eff"))), ddof=1) for e in dim_values(cell, "E_s")]
        viol = [i for i in range(1, len(means)) if means[i] < means[i - 1]]
        mono = len(viol) == 0 or (len(viol) == 1 and means[viol[0] - 1] - means[viol[0]] <= sds[viol[0]])
        # a trend the replicate count cannot decide leaves a monotone mode n/a (combine)
        parts.append(Part(k, combine([tp.ok, mono]), f"{tp.text}; means {', '.join(fmt(m) for m in means)}", p=tp.p,
                          why=tp.why))
    return Outcome(parts)


@check("C38", "k_p = 0, E_s = 0.1 kPa: >= 4 of 5 replicates close; mean t_c within +-25 % of E_s = 4")
def c38(s):
    g = mode_sel(s.sweep("fig3", "AB"), "C")
    soft, ref = sel(g, E_s=0.1), sel(g, E_s=4.0)
    v, cens, _ = tc(soft)
    closed = len(v) - cens
    need = frac_needed(len(v), 4, 5)
    r = float(np.mean(v) / np.mean(tc(ref)[0]))
    # a ratio of 1 between two cells that never closed is no agreement: undefined
    return Outcome([Part("closed", bool(closed >= need), f"{closed} of {len(v)} (need {need})"),
                    censored_part("t_c(0.1)/t_c(4)", soft, ref, what="the ratio", text=fmt(r))
                    or Part("t_c(0.1)/t_c(4)", bool(0.75 <= r <= 1.25), fmt(r))], n=str(len(v)), note=censor_note(soft, ref))


@check("C39", "catch-bond k_off(0) = 25.006 +- 0.001 /hr; slip-corrected lifetime maximum at f* = 3.881 uN "
              "(k_off = 8.826 /hr); rises then falls")
def c39(s):
    from ..model.adhesion import catch_bond_koff
    from ..model.params import Params

    p = Params()
    k0, k1 = float(p.catch_k0), float(p.catch_k1)
    f0, f1 = float(p.catch_f0) * 1e3, float(p.catch_f1) * 1e3   # uN -> nN, as the simulator passes them
    k00 = catch_bond_koff(0.0, k0, k1, f0, f1, False)
    f = np.linspace(0, 8000.0, 1601)   # nN, 5 nN steps
    k = np.array([catch_bond_koff(x, k0, k1, f0, f1, False) for x in f])
    i = int(np.argmin(k))
    parts = [Part("k_off(0)", bool(abs(k00 - 25.006) <= 0.001), f"{k00:.4f} /hr"),
             Part("lifetime maximum", bool(abs(f[i] / 1000 - 3.881) <= 0.01 and abs(k[i] - 8.826) <= 0.01),
                  f"f* = {f[i] / 1000:.3f} uN, k_off = {k[i]:.3f} /hr"),
             Part("rises then falls", bool(0 < i < len(f) - 1), f"argmin k_off at index {i} of {len(f)}")]
    return Outcome(parts, n="-", note="formula check on woundheal.model.adhesion.catch_bond_koff (no simulation)")


@check("C40", "catch bonds, k_p = 4: time- and bond-averaged realised k_off differs by >= 20 % between 1 and 16 kPa")
def c40(s):
    s.sweep("s4", "BC")
    raise NotRun("realised k_off and bond tensions are not in the summaries")


def _sens(g, adhesion, mode):
    """S = (max - min)/mean over E_s of the mean t_c, the means, the cell; S is NaN when every run of
    the mode is censored (an S of 0 from runs tied at t_max is no measured insensitivity)."""
    c = mode_sel(sel(g, adhesion=adhesion), mode)
    means = np.array([np.mean(tc(sel(c, E_s=e))[0]) for e in dim_values(c, "E_s")])
    if all_censored(c):
        return float("nan"), means, c
    return float((means.max() - means.min()) / means.mean()), means, c


def _gt(a, b) -> bool | None:
    """a > b, or None when either is NaN (undefined)."""
    return bool(a > b) if np.isfinite(a) and np.isfinite(b) else None


_S_WHY = "(every run of a compared mode censored at t_max: S undefined)"


def _s4(s):
    g = s.sweep("s4", "BC")
    need_levels(dim_values(g, "E_s"), 2, "E_s")
    return g


@check("C41", "catch bonds, k_p = 0: mean t_c peaks at an interior E_s, exceeding both ends by > 1 pooled SD; "
              "S = (max - min)/mean larger with catch bonds than constant")
def c41(s):
    g = _s4(s)
    need_levels(dim_values(g, "E_s"), 3, "E_s")
    sc, means, c = _sens(g, "catch", "C")
    sk, _, _ = _sens(g, "constant", "C")
    i = int(np.argmax(means))
    sd = float(np.sqrt(np.mean([np.var(tc(sel(c, E_s=e))[0], ddof=1) for e in dim_values(c, "E_s")])))
    interior = 0 < i < len(means) - 1
    txt = f"means {', '.join(fmt(m) for m in means)}, pooled SD {fmt(sd)}"
    parts = [censored_part("interior peak", c, what="the peak", text=txt)
             or Part("interior peak", bool(interior and means[i] - max(means[0], means[-1]) > sd), txt),
             Part("S_catch > S_const", _gt(sc, sk), f"{fmt(sc)} vs {fmt(sk)}", why=_S_WHY)]
    return Outcome(parts)


@check("C42", "k_p = 1000: S_catch > S_const")
def c42(s):
    g = _s4(s)
    sc, _, _ = _sens(g, "catch", "PS")
    sk, _, _ = _sens(g, "constant", "PS")
    return Outcome([Part("S_catch > S_const", _gt(sc, sk), f"{fmt(sc)} vs {fmt(sk)}", why=_S_WHY)])


@check("C43", "catch bonds: S_M < S_C and S_M < S_PS")
def c43(s):
    g = _s4(s)
    sm, sc, sp = (_sens(g, "catch", m)[0] for m in ("M", "C", "PS"))
    return Outcome([Part("S_M smallest", combine([_gt(sc, sm), _gt(sp, sm)]), f"S_M {fmt(sm)}, S_C {fmt(sc)}, S_PS {fmt(sp)}",
                         why=_S_WHY)])


@check("C44", "each E_s, both adhesion models: mean t_c(M) < t_c(C) and < t_c(PS); one-sided MW p < 0.05 at >= 5 of 6 levels")
def c44(s):
    g = s.sweep("s4", "BC")
    parts = []
    for ad in dim_values(g, "adhesion"):
        c = sel(g, adhesion=ad)
        levels = dim_values(c, "E_s")
        oks, txt = [], []
        for es in levels:
            cell = sel(c, E_s=es)
            oks.append(m_fastest(cell))
            m, cr, ps = (tc(mode_sel(cell, k))[0] for k in ("M", "C", "PS"))
            p1, p2 = mw_less(m, cr), mw_less(m, ps)
            txt.append(f"E_s={es}: M {fmt(np.mean(m))}, C {fmt(np.mean(cr))}, PS {fmt(np.mean(ps))} min, p {fmt(p1)}/{fmt(p2)}"
                       + (" (undefined: no run of M and a compared mode closed, no closure times, or too few "
                          "replicates for MW p < 0.05)"
                          if oks[-1] is None else ""))
        ok, count = k_of_n(oks, 5, 6)
        parts.append(Part(str(ad), ok, f"{count} levels; " + "; ".join(txt), why="(undefined levels could decide)"))
    return Outcome(parts, n=f"{g.sizes.get('replicate', 0)} per cell", note=censor_note(g))


@check("C45", "k_p = 0 over KOFF: Spearman rho(t_c, duty ratio) > 0, p < 0.05; (tier 3) same for M; PS reported")
def c45(s):
    g = s.sweep("s4", "D")
    ko = dim_values(g, "k_off")
    need_levels(ko, 2, "k_off")
    parts = []
    for m, req in (("C", True), ("M", False), ("PS", False)):
        parts.append(tc_trend_part(m, mode_sel(g, m), "k_off", +1, transform_x=lambda x: 500.0 / (500.0 + x),
                                   required=req))
    return Outcome(parts, note="duty ratio k_on/(k_on + k_off) with k_on = 500 /hr; " + censor_note(g))
