"""Section 2.5 of the spec: tissue fluidity, guidance and T1s (C64-C80)."""
from __future__ import annotations

import numpy as np
from scipy import stats

from ._core import NotRun, Outcome, Part, check, fmt
from ._data import (ALPHA, TC, all_censored, argmin_parts, censor_note, censored_part, constant, dim_values,
                    guarded, k_of_n, mode_sel, mw_less, mw_part, need_levels, reps, rng, sel, spearman, tc,
                    tc_mw_part, tc_trend_part, obs_trend_part, var, failed_levels, join_notes, paired_part,
                    mw_power_why)

#: centres of the 24 theta bins of ``theta_density`` (deg), in storage order
THETA_CENTRES = np.sort(np.where(np.arange(24) * 15.0 > 180.0, np.arange(24) * 15.0 - 360.0, np.arange(24) * 15.0))


def _theta_density(cell):
    """Pooled P(theta) (1/rad) over replicates from the per-run bin counts ``theta_count_00..23``."""
    c = np.stack([np.asarray(var(cell, f"theta_count_{i:02d}").values, float).ravel() for i in range(24)], axis=1)
    c = c[np.all(np.isfinite(c), axis=1)]
    n = float(c.sum())
    if n <= 0:
        raise NotRun("no theta samples")
    return c.sum(0) / (n * np.deg2rad(15.0)), int(n)


@check("C64", "k_p = 1000, P(theta) in 24 bins: mode bin contains 0; no other local maximum > 0.5 x peak after "
              "3-bin smoothing; fraction |theta| > 3 pi/4 < 0.1")
def c64(s):
    g = mode_sel(s.sweep("fig4", "AB"), "PS")
    dens, n = _theta_density(g)
    i0 = int(np.argmin(np.abs(THETA_CENTRES)))
    sm = (np.roll(dens, 1) + dens + np.roll(dens, -1)) / 3.0
    peak = sm.max()
    locmax = [i for i in range(24) if sm[i] >= sm[i - 1] and sm[i] >= sm[(i + 1) % 24] and sm[i] > 0]
    others = [i for i in locmax if i != int(np.argmax(sm)) and sm[i] > 0.5 * peak]
    back = float(np.mean(reps(var(g, "theta_backward_fraction"))))
    parts = [Part("mode bin at 0", bool(int(np.argmax(dens)) == i0), f"mode bin centre {THETA_CENTRES[int(np.argmax(dens))]:g} deg"),
             Part("unimodal", bool(not others), f"{len(others)} other local maxima > 0.5 peak"
                  + (f" at {', '.join(f'{THETA_CENTRES[i]:g}' for i in others)} deg" if others else "")),
             Part("|theta| > 3pi/4 < 0.1", bool(back < 0.1), f"{fmt(back)} (replicate mean)")]
    return Outcome(parts, n=f"{n} samples")


def _circvar_boot(c_cv, p_cv, key):
    r = rng(*key)
    diffs = []
    for _ in range(1000):
        diffs.append(c_cv[r.integers(0, len(c_cv), len(c_cv))].mean() - p_cv[r.integers(0, len(p_cv), len(p_cv))].mean())
    diffs = np.array(diffs)
    return float((np.sum(diffs <= 0) + 1) / (len(diffs) + 1))


@check("C65", "k_p = 0: circular variance of theta > at k_p = 1000 (bootstrap over replicates p < 0.05); "
              "mean density in |theta| in [7pi/8, pi] > in [5pi/8, 3pi/4]")
def c65(s):
    g = s.sweep("fig4", "AB")
    cc, cp = (reps(var(mode_sel(g, m), "theta_circular_variance")) for m in ("C", "PS"))
    if len(cc) < 2 or len(cp) < 2:
        raise NotRun("fewer than 2 replicates")
    p = _circvar_boot(cc, cp, ("C65",))
    dens, n = _theta_density(mode_sel(g, "C"))
    a = np.abs(THETA_CENTRES)
    hi = dens[(a >= 157.5 - 1e-9)].mean()
    mid = dens[(a >= 112.5 - 1e-9) & (a <= 135 + 1e-9)].mean()
    parts = [Part("circvar C > PS", bool(cc.mean() > cp.mean() and p < ALPHA), f"{fmt(cc.mean())} vs {fmt(cp.mean())}, p_boot = {fmt(p)}", p=p),
             Part("secondary peak at pi", bool(hi > mid), f"density {fmt(hi)} (|theta| >= 157.5 deg) vs {fmt(mid)} (112.5-135 deg) /rad")]
    return Outcome(parts, n=f"{len(cc)}/{len(cp)} replicates", note="bins by centre: [7pi/8, pi] = centres 165, 180 deg; "
                   "[5pi/8, 3pi/4] = centres 120, 135 deg")


def _cde(s):
    g = s.sweep("fig4", "CDE")
    return g


def _rank(values):
    return stats.rankdata(values)


@check("C66", "each p0: Spearman rho(G, k_p) > 0, p < 0.05; default p0: G(0) < G(4) < G(1000), MW p < 0.05 per pair")
def c66(s):
    g = _cde(s)
    parts = [obs_trend_part(f"p0 = {fmt(p0)}", sel(g, p0=p0), "k_p", "guidance", +1) for p0 in dim_values(g, "p0")]
    def cmp(a, b):
        d = sel(g, p0=3.6)
        x, y = (reps(var(sel(d, k_p=k), "guidance")) for k in (a, b))
        return mw_part(f"G({fmt(a)}) < G({fmt(b)})", x, y, label=(fmt(a), fmt(b)))

    parts += [guarded("G(0) < G(4)", lambda: cmp(0.0, 4.0)), guarded("G(4) < G(1000)", lambda: cmp(4.0, 1000.0))]
    return Outcome(parts, note="Spearman on k_p values (rank-invariant, so the same as on a rank scale)")


@check("C67", "each k_p: Spearman rho(G, p0) < 0, p < 0.05")
def c67(s):
    g = _cde(s)
    need_levels(dim_values(g, "p0"), 2, "p0")
    return Outcome([obs_trend_part(f"k_p = {fmt(k)}", sel(g, k_p=k), "p0", "guidance", -1) for k in dim_values(g, "k_p")])


@check("C68", "each k_p: Spearman rho(T1 rate, p0) > 0, p < 0.05")
def c68(s):
    g = _cde(s)
    need_levels(dim_values(g, "p0"), 2, "p0")
    return Outcome([obs_trend_part(f"k_p = {fmt(k)}", sel(g, k_p=k), "p0", "t1_rate", +1) for k in dim_values(g, "k_p")],
                   note="t1_rate: accepted T1s per hr over [0, t_c] (all kinds)")


@check("C69", "each p0: argmax over KP of mean T1 rate strictly inside (0, 1000); T1(1000) lowest, or lower than at "
              "0 and at 4 (MW p < 0.05)")
def c69(s):
    g = _cde(s)
    kps = [float(k) for k in dim_values(g, "k_p")]
    def level(p0):
        c = sel(g, p0=p0)
        means = np.array([np.mean(reps(var(sel(c, k_p=k), "t1_rate"))) for k in kps])
        kmax = kps[int(np.argmax(means))]
        t1k = reps(var(sel(c, k_p=1000.0), "t1_rate"))
        lowest = bool(np.argmin(means) == kps.index(1000.0))
        p_a = mw_less(t1k, reps(var(sel(c, k_p=0.0), "t1_rate")))
        p_b = mw_less(t1k, reps(var(sel(c, k_p=4.0), "t1_rate")))
        t1a, t1b = reps(var(sel(c, k_p=0.0), "t1_rate")), reps(var(sel(c, k_p=4.0), "t1_rate"))
        thin = mw_power_why(len(t1k), len(t1a)) or mw_power_why(len(t1k), len(t1b))
        ok = bool(0 < kmax < 1000 and (lowest or (p_a < ALPHA and p_b < ALPHA)))
        if not ok and 0 < kmax < 1000 and thin:
            ok = None       # only the MW alternative could still pass, and these replicates cannot decide it
        return Part(f"p0 = {fmt(p0)}", ok, why=thin, text= f"argmax k_p = {fmt(kmax)}; means {', '.join(fmt(m) for m in means)} /hr; "
                    f"T1(1000) lowest: {lowest}; MW p vs 0/4 = {fmt(p_a)}/{fmt(p_b)}")

    # a p0 without T1 rates (or without k_p = 0, 4, 1000) is n/a; the others are scored
    return Outcome([guarded(f"p0 = {fmt(p0)}", lambda p0=p0: level(p0)) for p0 in dim_values(g, "p0")])


@check("C70", "each p0: argmax_kp T1 rate = argmin_kp t_c or an adjacent grid value, for >= 5 of 7 p0")
def c70(s):
    g = _cde(s)
    kps = [float(k) for k in dim_values(g, "k_p")]
    levels = dim_values(g, "p0")
    oks, txt = [], []
    for p0 in levels:
        c = sel(g, p0=p0)
        t1 = [np.mean(reps(var(sel(c, k_p=k), "t1_rate"))) for k in kps]
        t = [np.mean(tc(sel(c, k_p=k))[0]) for k in kps]
        i, j = int(np.argmax(t1)), int(np.argmin(t))
        # argmin t_c at a p0 where no run closed is a tie at t_max (the first k_p): undefined
        dead = all_censored(c)
        oks.append(None if dead else abs(i - j) <= 1)
        txt.append(f"p0={fmt(p0)}: argmax T1 k_p={fmt(kps[i])}, argmin t_c k_p={fmt(kps[j])}"
                   + (" (every run censored)" if dead else ""))
    ok, count = k_of_n(oks, 5, 7)
    return Outcome([Part("p0 values agreeing", ok, f"{count}; " + "; ".join(txt),
                         why="(p0 values with every run censored could decide)")],
                   note=("with 3 k_p values every pair is within one grid step except 0 vs 1000; " if len(kps) <= 3 else "")
                   + censor_note(g))


@check("C71", "\"argmin intermediate\" at each p0; each k_p: Spearman rho(t_c, p0) < 0, p < 0.05")
def c71(s):
    g = _cde(s)
    parts, _ = argmin_parts(g, "p0", "p0", "C71")
    if len(dim_values(g, "p0")) >= 2:
        parts += [tc_trend_part(f"rho(t_c, p0) k_p = {fmt(k)}", sel(g, k_p=k), "p0", -1) for k in dim_values(g, "k_p")]
    else:
        parts.append(Part("rho(t_c, p0)", None, why="(one p0 value)"))
    return Outcome(parts, note=censor_note(g))


@check("C72", "k_p = 4: t_c(p0 = 4.6) < t_c(p0 = 2.6), MW p < 0.05")
def c72(s):
    g = sel(_cde(s), k_p=4.0)
    p0s = [float(p) for p in dim_values(g, "p0")]
    if 4.6 not in p0s or 2.6 not in p0s:
        raise NotRun(f"needs p0 = 2.6 and 4.6 (grid {p0s})")
    return Outcome([tc_mw_part("t_c(4.6) < t_c(2.6)", sel(g, p0=4.6), sel(g, p0=2.6), label=("4.6", "2.6"))],
                   note=censor_note(g))


@check("C73", "mean shape index rises with p0; |q - p0| <= 0.15 for p0 >= 3.9; q in [3.54, 3.95] for p0 <= 3.6; "
              "bulk T1 rate per cell at p0 = 4.2 >= 5 x at 3.4")
def c73(s):
    g = s.sweep("s9", "A")
    p0s = [float(p) for p in dim_values(g, "p0")]
    need_levels(p0s, 2, "p0")
    q = np.array([np.mean(reps(var(sel(g, p0=p), "mean_shape_index"))) for p in p0s])
    # over two levels Spearman's rho is undefined; "rises" is then the sign of the one difference
    rho = spearman(p0s, q)[0] if len(p0s) >= 3 else float(np.sign(q[np.argmax(p0s)] - q[np.argmin(p0s)]))
    parts = [Part("q rises with p0", bool(rho > 0), f"rho = {fmt(rho)}; q = {', '.join(f'{p:g}: {fmt(x)}' for p, x in zip(p0s, q))}")]
    hi = [(p, x) for p, x in zip(p0s, q) if p >= 3.9]
    lo = [(p, x) for p, x in zip(p0s, q) if p <= 3.6]
    parts.append(Part("|q - p0| <= 0.15 (p0 >= 3.9)", bool(all(abs(x - p) <= 0.15 for p, x in hi)) if hi else None,
                      ", ".join(f"{p:g}: {fmt(x - p)}" for p, x in hi), why="(no p0 >= 3.9)"))
    parts.append(Part("q in [3.54, 3.95] (p0 <= 3.6)", bool(all(3.54 <= x <= 3.95 for _, x in lo)) if lo else None,
                      ", ".join(f"{p:g}: {fmt(x)}" for p, x in lo), why="(no p0 <= 3.6)"))
    if 4.2 in p0s and 3.4 in p0s:
        a, b = (np.mean(reps(var(sel(g, p0=p), "t1_rate_per_cell"))) for p in (4.2, 3.4))
        parts.append(Part("T1(4.2) >= 5 T1(3.4)", bool(a >= 5 * b), f"{fmt(a)} vs {fmt(b)} /hr/cell"))
    else:
        parts.append(Part("T1(4.2) >= 5 T1(3.4)", None, why="(needs p0 = 3.4 and 4.2)"))
    return Outcome(parts, note="q and T1 rates over all cells during closure, not the pre-wound tissue or cells > 30 um "
                   "from the wound (not summarised)")


@check("C74", "each k_p (S8 A) and each p0 at k_p = 4 (S8 C): Spearman rho(t_c, v0) < 0, p < 0.05")
def c74(s):
    parts = []
    a = s.sweep("s8", "AB")
    need_levels(dim_values(a, "v0"), 2, "v0")
    parts += [tc_trend_part(f"A k_p = {fmt(k)}", sel(a, k_p=k), "v0", -1) for k in dim_values(a, "k_p")]
    c = s.sweep("s8", "CD")
    parts += [tc_trend_part(f"C p0 = {fmt(p)}", sel(c, p0=p), "v0", -1) for p in dim_values(c, "p0")]
    dropped = sorted({fmt(v) for k in dim_values(a, "k_p") for v in failed_levels(sel(a, k_p=k), "v0")}
                     | {fmt(v) for p in dim_values(c, "p0") for v in failed_levels(sel(c, p0=p), "v0")})
    return Outcome(parts, note=join_notes(censor_note(a), f"v0 = {', '.join(dropped)} dropped where every run "
                                          "failed (interior cells squeezed to zero area, docs/accuracy.md)"
                                          if dropped else ""))


@check("C75", "\"argmin intermediate\" at each v0")
def c75(s):
    g = s.sweep("s8", "AB")
    parts, _ = argmin_parts(g, "v0", "v0", "C75")
    return Outcome(parts, note=censor_note(g))


@check("C76", "Spearman rho(<SE>, t_c) < 0 across the cells of each S8 grid")
def c76(s):
    parts = []
    for name, dims in (("AB", ("v0", "k_p")), ("CD", ("p0", "v0"))):
        g = s.sweep("s8", name)
        t = var(g, TC).mean("replicate").values.ravel()
        e = var(g, "mean_strain_energy").mean("replicate").values.ravel()
        r, p = spearman(e, t)
        if len(t) < 3:
            raise NotRun(f"s8/{name} has {len(t)} grid cell(s)")
        parts.append(censored_part(f"S8 {name}", g, what="rho") or
                     Part(f"S8 {name}", bool(r < 0) if np.isfinite(r) else (False if constant(t) else None),
                          f"rho = {fmt(r)}, p = {fmt(p)}, n = {len(t)}", why="(rho undefined)"))
    return Outcome(parts)


def _t1_pairs(s, name):
    """Paired (on, off) window means of a time series over [0.2, 1] t_c(on) per replicate."""
    g = s.sweep("s10", "AF")
    on, off = sel(g, t1=True), sel(g, t1=False)
    tc_on = np.asarray(var(on, TC).values, float).ravel()
    ts_on = var(on, name).transpose("replicate", "t")
    ts_off = var(off, name).transpose("replicate", "t")
    t = ts_on["t"].values.astype(float)
    a, b = [], []
    for i in range(ts_on.sizes["replicate"]):
        if not np.isfinite(tc_on[i]):
            continue
        m = (t >= 0.2 * tc_on[i]) & (t <= tc_on[i])
        x, y = ts_on.values[i][m], ts_off.values[i][m]
        ok = np.isfinite(x) & np.isfinite(y)
        if ok.sum() >= 2:
            a.append(x[ok].mean())
            b.append(y[ok].mean())
    return np.array(a), np.array(b), g


@check("C77", "k_p = 4, paired seeds: time-mean tissue energy over [0.2, 1] t_c(on) higher with T1 off; Wilcoxon "
              "p < 0.05 with 10 pairs, or 5 of 5 pairs")
def c77(s):
    on, off, g = _t1_pairs(s, "ts_tissue_energy")
    return Outcome([paired_part("E_tissue off > on", on, off)], n=f"{len(on)} pairs",
                   note="series resampled every 0.6 min; censored T1-on runs use t_max as t_c(on); " + censor_note(g))


@check("C78", "same window as C77, T1 off: mean shape index higher; across-cell SD of q higher")
def c78(s):
    a_on, a_off, g = _t1_pairs(s, "ts_mean_shape_index")
    b_on, b_off, _ = _t1_pairs(s, "ts_sd_shape_index")
    return Outcome([paired_part("q off > on", a_on, a_off), paired_part("SD(q) off > on", b_on, b_off)],
                   n=f"{len(a_on)} pairs", note="paired test as in C77")


@check("C79", "t_c with T1 off > with T1 on, one-sided MW p < 0.05; censored runs count as T_max")
def c79(s):
    g = s.sweep("s10", "AF")
    return Outcome([tc_mw_part("t_c(on) < t_c(off)", sel(g, t1=True), sel(g, t1=False), label=("on", "off"))],
                   note=censor_note(g))


@check("C80", "descriptive: substrate strain energy and focal-adhesion energy over time, T1 on vs off")
def c80(s):
    g = s.sweep("s10", "AF")
    txt = []
    for v in ("mean_strain_energy", "mean_adhesion_energy"):
        a, b = (np.mean(reps(var(sel(g, t1=x), v))) for x in (True, False))
        txt.append(f"{v}: on {fmt(a)}, off {fmt(b)} nN um")
    return Outcome([Part("reported", None, "; ".join(txt), required=False)],
                   note="no direction stated in the paper: reported, not scored")
