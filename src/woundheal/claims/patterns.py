"""Section 2.2 of the spec: spatio-temporal patterns (C13-C27)."""
from __future__ import annotations

import numpy as np
from scipy import stats

from ..observables.summary import N_OPPOSITE_BINS, N_PROFILE_BINS
from ._core import NotRun, Outcome, Part, check, fmt
from ._data import (ALPHA, censor_note, censored_windows_note, join_notes, k_of_n, mode_sel, mw_part, not_failed,
                    paired_part, reps, reps_all, spearman, var, wilcoxon_power_why)


def _profile(g, q):
    """Replicate-pooled bin means of the early speed profile (weighted by samples per bin) and the
    pooled sample counts, over the 5-um distance bins."""
    n = np.array([np.nansum(np.asarray(var(g, f"speed_profile_n_{i:02d}").values, float)) for i in range(N_PROFILE_BINS)])
    m = []
    for i in range(N_PROFILE_BINS):
        v = np.asarray(var(g, f"speed_profile_{q}_{i:02d}").values, float).ravel() if n[i] > 0 else np.zeros(0)
        w = np.asarray(g[f"speed_profile_n_{i:02d}"].values, float).ravel() if n[i] > 0 else np.zeros(0)
        ok = np.isfinite(v) & np.isfinite(w) & (w > 0)
        m.append(float(np.sum(v[ok] * w[ok]) / np.sum(w[ok])) if ok.any() else np.nan)
    return np.array(m), n


@check("C13", "t <= 0.15 t_c, k_p = 4, 5-um bins of distance d from the wound boundary in [0, 50] um: Spearman "
              "rho(d, bin-mean |v_r|) < 0 and rho(d, bin-mean |v_theta|) < 0, p < 0.05; the first occupied bin "
              "holds the maximum")
def c13(s):
    g = s.sweep("fig1", "CF")
    parts = []
    for q, label in (("vr", "|v_r|"), ("vt", "|v_theta|")):
        m, n = _profile(g, q)
        occ = np.nonzero(np.isfinite(m) & (n >= 0.05 * np.max(n)))[0]
        if occ.size < 3:
            parts.append(Part(f"{label} falls with d", None, why="(fewer than 3 occupied distance bins)"))
            continue
        d = (occ + 0.5) * 5.0
        rho, p = spearman(d, m[occ])
        parts.append(Part(f"rho(d, {label}) < 0", bool(rho < 0 and p < ALPHA), f"rho = {fmt(rho)}, p = {fmt(p)}, "
                          f"{occ.size} bins; profile {', '.join(fmt(x, 2) for x in m[occ])} um/hr", p=p))
        k = int(occ[np.nanargmax(m[occ])])
        parts.append(Part(f"max of {label} in the first occupied bin", bool(k == occ[0]),
                          f"max in [{5 * k}, {5 * k + 5}) um, first occupied [{5 * occ[0]}, {5 * occ[0] + 5}) um"))
    return Outcome(parts, n=str(g.sizes.get("replicate", 0)),
                   note=join_notes("first occupied bin (>= 5 % of the fullest bin's samples) instead of [0, 5) um: "
                                   "wound-edge centroids lie about half a cell from the boundary, so [0, 5) um is "
                                   "usually empty (docs/claims.md)", censored_windows_note(g)))


@check("C14", "band width w(t) of high |v_r|: mean over [0.6, 0.9] t_c < over [0.05, 0.3] t_c, paired (one-sided "
              "Wilcoxon p < 0.05 with 10 replicates, or 5 of 5)")
def c14(s):
    g = s.sweep("fig1", "CF")
    part = paired_part("w late < early", reps_all(var(g, "band_width_late")), reps_all(var(g, "band_width_early")),
                       labels=("late", "early"))
    return Outcome([part], n=str(g.sizes.get("replicate", 0)),
                   note=join_notes("w(t) = first 5-um bin whose |v_r| drops below half the first occupied bin's "
                                   "(d_max = 50 um when none does); mean w in um", censored_windows_note(g)))


@check("C15", "mean |v_theta| (d < 10 um) and |v_theta|/|v_r| lower in [0.6, 0.9] t_c than in [0.05, 0.3] t_c, "
              "paired as C14")
def c15(s):
    g = s.sweep("fig1", "CF")
    parts = [paired_part("|v_theta| late < early", reps_all(var(g, "near_vtheta_late")),
                         reps_all(var(g, "near_vtheta_early")), labels=("late", "early")),
             paired_part("|v_theta|/|v_r| late < early", reps_all(var(g, "near_ratio_late")),
                         reps_all(var(g, "near_ratio_early")), labels=("late", "early"))]
    return Outcome(parts, n=str(g.sizes.get("replicate", 0)), note=censored_windows_note(g))


@check("C16", "k_p = 4: mean edge T_r > 0 over [0, 0.15] t_c and < 0 over [0.6, 0.95] t_c, both in >= 4 of 5 "
              "replicates; (soft) sign change while coverage in [0.3, 0.95]")
def c16(s):
    g = s.sweep("fig1", "CF")
    # the spec: *both* signs in the same replicate, in >= 4 of 5 replicates. Replicates stay aligned
    # (NaN kept); a replicate with either window undefined counts as undefined, so it neither
    # shrinks n nor the number needed (k_of_n)
    live = not_failed(g)
    e, l = reps_all(var(g, "edge_traction_r_early"))[live], reps_all(var(g, "edge_traction_r_late"))[live]
    both = [None if not (np.isfinite(a) and np.isfinite(b)) else bool(a > 0 and b < 0) for a, b in zip(e, l)]
    ok, txt = k_of_n(both, 4, 5)
    parts = [Part("early T_r > 0 and late T_r < 0", ok,
                  f"{txt} replicates; early > 0 in {int(np.sum(e > 0))}, late < 0 in {int(np.sum(l < 0))}; "
                  f"mean early {fmt(np.nanmean(e))}, late {fmt(np.nanmean(l))} Pa",
                  why="(undefined windows could decide)"),
             Part("sign change at coverage 0.3-0.95", None, required=False,
                  why="(edge T_r(t) series not in the summaries)")]
    return Outcome(parts, n=str(len(e)), note=censored_windows_note(g))


@check("C17", "k_p = 0: edge T_r > 0 in >= 90 % of frames; mean T_r 10-30 um from the edge < 0 over time")
def c17(s):
    g = mode_sel(s.sweep("s2", "AD"), "C")
    pf = reps(var(g, "edge_traction_r_positive_fraction"))
    band = reps(var(g, "band_traction_r_mean"))
    parts = [Part("edge T_r > 0 in >= 90 % of frames", bool(np.mean(pf) >= 0.9),
                  f"mean fraction {fmt(np.mean(pf))} (min {fmt(np.min(pf))})"),
             Part("band T_r < 0", bool(np.mean(band) < 0), f"mean {fmt(np.mean(band))} Pa ({int(np.sum(band < 0))} of {len(band)} < 0)")]
    return Outcome(parts, n=str(len(pf)), note="band = 10-30 um from the wound boundary (the spec's alternative "
                   "to the 2nd/3rd cell rows); fractions pooled as the replicate mean")


@check("C18", "k_p = 1000: edge T_r < 0 in >= 90 % of frames; Spearman rho(A(t), |edge T_r(t)|) < 0, p < 0.05 "
              "(frames with A >= 0.05 A0)")
def c18(s):
    g = mode_sel(s.sweep("s2", "AD"), "PS")
    pf = reps(var(g, "edge_traction_r_positive_fraction"))
    neg = 1.0 - pf
    parts = [Part("edge T_r < 0 in >= 90 % of frames", bool(np.mean(neg) >= 0.9),
                  f"mean fraction {fmt(np.mean(neg))} (min {fmt(np.min(neg))})")]
    live = not_failed(g)
    rho = reps_all(var(g, "edge_traction_area_rho"))[live]
    p = reps_all(g["edge_traction_area_p"])[live]
    ok = np.isfinite(rho) & np.isfinite(p)
    # a replicate whose rho is undefined (too few frames) is undefined, not dropped from n
    sig = [bool(r < 0 and q < ALPHA) if f else None for r, q, f in zip(rho, p, ok)]
    k_ok, txt = k_of_n(sig, 4, 5)
    parts.append(Part("rho(A, |T_r|) < 0", k_ok, f"{txt} replicates significant; "
                      f"rho = {', '.join(fmt(r) for r in rho)}", p=float(np.max(p[ok])) if ok.any() else np.nan,
                      why="(undefined replicates could decide)"))
    return Outcome(parts, n=str(len(pf)), note="fraction of frames with T_r <= 0 (1 - positive fraction); the "
                   "Spearman test is per replicate, required in >= 4 of 5 (the spec does not say how to pool)")


@check("C19", "k_p = 4, d < 15 um, over time: RMS(T_theta)/RMS(T_r) in [0.3, 3]")
def c19(s):
    g = s.sweep("fig1", "CF")
    r = reps(var(g, "edge_traction_rms_ratio"))
    m = float(np.mean(r))
    return Outcome([Part("RMS ratio", bool(0.3 <= m <= 3), f"mean {fmt(m)} (range {fmt(r.min())}-{fmt(r.max())})")],
                   n=str(len(r)))


def _binom_gt_half(frac, n):
    k = int(round(frac * n))
    return float(stats.binomtest(k, n, 0.5, alternative="greater").pvalue) if n > 0 else float("nan")


@check("C20", "crawling leading-edge bonds (k_p = 0 and 4): histogram mode of psi in [0, 30] deg; fraction "
              "psi < 45 deg > 0.5, one-sided binomial p < 0.05")
def c20(s):
    g = s.sweep("s3", "AE")
    fr = np.concatenate([reps(var(mode_sel(g, m), "psi_below45_crawling")) for m in ("C", "M")])
    m = float(np.mean(fr))
    # the bond counts are not kept per replicate in the summaries: the binomial test runs over the
    # replicates (each a trial: fraction > 0.5), which is the conservative reading
    k = int(np.sum(fr > 0.5))
    p = float(stats.binomtest(k, len(fr), 0.5, alternative="greater").pvalue) if len(fr) else float("nan")
    floor = 0.5 ** len(fr)   # the smallest one-sided binomial p attainable over len(fr) trials
    parts = [Part("fraction psi < 45 > 0.5", bool(m > 0.5 and p < ALPHA) if floor < ALPHA else None,
                  f"mean {fmt(m)}, {k} of {len(fr)} replicates > 0.5, binomial p = {fmt(p)}", p=p,
                  why=f"(n = {len(fr)} replicates: the smallest one-sided binomial p attainable is {fmt(floor)}, "
                      f"not < {ALPHA}, so this scale's replicate count cannot decide the test)"),
             Part("histogram mode in [0, 30] deg", None, required=False, why="(psi histogram not in the summaries)")]
    return Outcome(parts, n=str(len(fr)), note="binomial test over replicates, not bonds (bond counts not summarised)")


@check("C21", "k_p = 4: fraction psi > 45 deg larger for PS-cell bonds than crawling-cell bonds (z-test "
              "p < 0.05) and in >= 4 of 5 replicates")
def c21(s):
    g = mode_sel(s.sweep("s3", "AE"), "M")
    live = not_failed(g)
    c = reps_all(var(g, "psi_below45_crawling"))[live]
    ps = reps_all(var(g, "psi_below45_purse_string"))[live]
    ok = np.isfinite(c) & np.isfinite(ps)
    d = (1 - ps[ok]) - (1 - c[ok])   # tangential fraction, PS minus crawling
    n = len(d)
    # replicates without both fractions are undefined in the 4-of-5 count (n and need are over all)
    k_ok, txt = k_of_n([bool(x) if f else None for x, f in zip((1 - ps) - (1 - c) > 0, ok)], 4, 5)
    if n >= 2 and np.any(d != 0):
        p = float(stats.wilcoxon(d, alternative="greater").pvalue)
    else:
        p = float("nan")
    parts = [Part("direction in replicates", k_ok, f"{txt}; mean difference {fmt(np.mean(d) if n else np.nan)}",
                  why="(undefined replicates could decide)"),
             Part("paired test", bool(p < ALPHA) if np.isfinite(p) and not wilcoxon_power_why(n) else None,
                  f"Wilcoxon p = {fmt(p)}", p=p, why=wilcoxon_power_why(n) or "(too few replicates)")]
    return Outcome(parts, n=str(n), note="paired one-sided Wilcoxon over replicates in place of the pooled "
                   "two-proportion z-test (bond counts not summarised)")


@check("C22", "k_p = 1000: fraction of leading-edge bonds with psi < 45 deg > 0.5")
def c22(s):
    g = mode_sel(s.sweep("s3", "AE"), "PS")
    fr = reps(var(g, "psi_below45_purse_string"))
    return Outcome([Part("fraction psi < 45", bool(np.mean(fr) > 0.5), f"mean {fmt(np.mean(fr))}")], n=str(len(fr)))


@check("C23", "k_p = 1000: circularity >= 0.9 for all frames with A >= 0.1 A0; circularity(C) < (PS) and "
              "roughness(C) > (PS), one-sided MW p < 0.05")
def c23(s):
    g = s.sweep("s3", "AE")
    cmin = reps(var(mode_sel(g, "PS"), "circularity_min"))
    cc, cp = reps(var(mode_sel(g, "C"), "circularity")), reps(var(mode_sel(g, "PS"), "circularity"))
    rc, rp = reps(var(mode_sel(g, "C"), "roughness")), reps(var(mode_sel(g, "PS"), "roughness"))
    parts = [Part("PS circularity >= 0.9", bool(np.min(cmin) >= 0.9), f"min {fmt(np.min(cmin))}"),
             mw_part("circularity C < PS", cc, cp, label=("C", "PS")),
             mw_part("roughness PS < C", rp, rc, label=("PS", "C"))]
    return Outcome(parts, n=str(len(cc)))


@check("C24", "k_p = 0, R = 15: R_eff(t) linear fit over A in [0.05, 1] A0 has R^2 >= 0.9 and v in [5, 30] um/hr")
def c24(s):
    g = mode_sel(s.sweep("fig1", "G"), "C")
    v, r2 = reps(var(g, "edge_speed")), reps(var(g, "edge_speed_r2"))
    parts = [Part("R^2 >= 0.9", bool(np.median(r2) >= 0.9), f"median {fmt(np.median(r2))}"),
             Part("v in [5, 30]", bool(5 <= np.median(v) <= 30), f"median {fmt(np.median(v))} um/hr")]
    return Outcome(parts, n=str(len(v)), note="fit from t = 0 (the observables' edge_speed), not after the first "
                   "3 min; replicate medians; " + censor_note(g))


@check("C25", "k_p = 1000: Spearman rho(R_eff, -dR_eff/dt) < 0, p < 0.05 (5-frame smoothing, A in [0.05, 1] A0)")
def c25(s):
    g = mode_sel(s.sweep("fig1", "G"), "PS")
    da = var(g, "ts_area_fraction").transpose("replicate", "t")
    t = da["t"].values.astype(float)
    # aligned with the rows of the series (NaN kept): replicate i's A(t)/A0 times its own A0 (um^2)
    a0 = reps_all(var(g, "initial_wound_area"))
    xs, ys, no_a0 = [], [], 0
    for i, row in enumerate(np.asarray(da.values, float)):
        m = np.isfinite(row) & (row >= 0.05)
        if m.sum() < 7:
            continue
        if i >= len(a0) or not (np.isfinite(a0[i]) and a0[i] > 0):
            # without A0 the radius would be in units of sqrt(A0) and pooled with um: skipped, counted
            no_a0 += 1
            continue
        r = np.sqrt(row[m] * a0[i] / np.pi)
        dr = np.gradient(r, t[m]) * 60.0
        dr = np.convolve(np.pad(dr, 2, mode="edge"), np.ones(5) / 5, mode="valid")
        xs += list(r)
        ys += list(-dr)
    if not xs:
        raise NotRun("no PS replicate with a usable A(t)" + (f" and an initial wound area ({no_a0} without)"
                                                              if no_a0 else ""))
    rho, p = spearman(xs, ys)
    return Outcome([Part("rho(R_eff, speed) < 0", bool(rho < 0 and p < ALPHA) if np.isfinite(rho) else None,
                         f"rho = {fmt(rho)}, p = {fmt(p)}", p=p, why="(rho undefined)")],
                   n=f"{len(xs)} samples", note=join_notes(
                       "A(t) resampled every 0.6 min (summary series), frames pooled over replicates",
                       f"{no_a0} replicate(s) without initial_wound_area skipped" if no_a0 else "", censor_note(g)))


@check("C26", "per mode: correlation length xi (first zero of C_vv from its peak) in [34, 90] um")
def c26(s):
    g = s.sweep("s13", "AC")
    parts = []
    for m in ("C", "PS", "M"):
        xi = reps(var(mode_sel(g, m), "correlation_length"))
        x1 = reps(var(mode_sel(g, m), "correlation_length_1e"))
        parts.append(Part(f"xi({m})", bool(34 <= np.mean(xi) <= 90) if len(xi) else None,
                          f"mean {fmt(np.mean(xi) if len(xi) else np.nan)} um (xi_1/e {fmt(np.mean(x1) if len(x1) else np.nan)})",
                          why="(no finite crossing)"))
    return Outcome(parts, note="crossing searched from the first C_vv maximum (docs/observables.md), replicate mean")


@check("C27", "per mode: min over r in [2R, 2R + 40 um] of the replicate-mean C_vv(r) at 0.3 t_c < -0.05; PS: "
              "per-replicate minimum < -0.05 in >= 4 of 5 replicates")
def c27(s):
    g = s.sweep("s13", "AC")
    parts = []
    for m in ("C", "PS", "M"):
        cell = mode_sel(g, m)
        names = [f"cvv_opposite_{j:02d}" for j in range(N_OPPOSITE_BINS)]
        if any(nm not in cell for nm in names):
            parts.append(Part(f"{m}: min C_vv < -0.05", None, why="(C_vv bins not in this summary: summarised "
                              "before the reduction existed)"))
            continue
        c = np.stack([reps_all(cell[nm]) for nm in names], axis=1)
        rows = np.isfinite(c).any(axis=1)
        if not rows.any():
            parts.append(Part(f"{m}: min C_vv < -0.05", None, why="(no finite C_vv in the range)"))
            continue
        mean = np.nanmean(c[rows], axis=0)
        mn = float(np.nanmin(mean))
        parts.append(Part(f"{m}: min C_vv < -0.05", bool(mn < -0.05), f"{fmt(mn)} (replicate mean over {int(rows.sum())})"))
        if m == "PS":
            # over every run that did not fail: one without any finite C_vv bin is undefined, not dropped
            live = not_failed(cell)
            per = np.array([np.nanmin(row) if np.isfinite(row).any() else np.nan for row in c[live]])
            k_ok, txt = k_of_n([bool(x < -0.05) if np.isfinite(x) else None for x in per], 4, 5)
            parts.append(Part("PS: per replicate", k_ok, f"{txt}; minima " + ", ".join(fmt(x, 2) for x in per),
                              why="(undefined replicates could decide)"))
    return Outcome(parts, n=str(g.sizes.get("replicate", 0)),
                   note=join_notes("C_vv bins with fewer than 20 pairs are dropped; R = the run's wound radius",
                                   censor_note(g)))
