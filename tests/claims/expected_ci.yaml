# Expected tier-1 verdicts on the CI grid (config/config.yaml scales/ci: k_p in {0, 4, 1000}, 2
# values per other swept key, 5 replicates, t_max = 120 min), asserted one test per claim by
# tests/claims/test_ci_verdicts.py: the verdict, why (`reason`, hand-written), the required
# sub-tests that decide it (`decided_by`) and their numbers with tolerances (`stats`; see
# tests/claims/ci_pins.py).
#
# REGENERATE, do not hand-edit the pins: after a change of the model (e.g. the calibrated reading),
# run the CI grid once and rewrite this file from it:
#     WOUNDHEAL_CLAIMS_CI_DIR=/tmp/claims_ci nice -n 15 pytest tests/claims/test_ci_verdicts.py
#     python tests/claims/regen_expected.py /tmp/claims_ci
# The script rewrites verdicts, decided_by and stats from /tmp/claims_ci/results/report/claims.csv
# (its `scores` column), keeps each reason whose verdict did not change, and marks the others
# "TODO re-explain (was X, now Y): ..."; the tests fail until a human replaces those with why.
#
# Decided from the CI run of commit 73308dc's simulator (literal paper parameters) with the claims
# code of issue 16: no wound closes within 120 min in any mode (the default crawling wound closes
# at ~223 min, k_p = 4 and 1000 not within 6 hr). Under the verdict rule of docs/claims.md ("How
# a check works"), a comparison of runs that were all censored is undefined and NOT RUN; it used to
# be a FAIL by the tie at t_max. Each reason ends with the verdict of the session-4 paper-scale run
# (docs/claims.md, "Paper-scale verdicts"), which predates that rule.

C01:
  verdict: NOT RUN
  reason: 'every M, C and PS run censored at 120 min (no run closed within 120 min): ''M faster'' is undefined, so NOT RUN (it was FAIL by the tie at t_max,
    p = 1) [paper scale, session 4: FAIL (same); t_c(M) < t_c(C): median M = 360 vs C = 230, p = 1, n = 10/10 [FAIL]; t_c(M) < t_c(PS): median M = 360 vs
    PS = 360, p = 1, n = 10/10 [FAIL]]'
  decided_by: [t_c(M) < t_c(C), t_c(M) < t_c(PS)]
  stats: {}

C02:
  verdict: FAIL
  reason: 'model does not reproduce it: median t_c(k_p = 4) >= 120 min (5 of 5 censored), outside [45, 120] [paper scale, session 4: FAIL (same); median
    t_c: 360 min (10 of 10 censored at t_max = 360) [FAIL]; open at 42 min: 1 of replicates [ok]; median t_c >= 55 min (not scored): 360 [ok]]'
  decided_by: [median t_c]
  stats:
    'median t_c: t_max': {value: 120.0, rel: 0.05, abs: 0.001}
    'median t_c: #1': {value: 5.0, rel: 0.05, abs: 0.001}
    'median t_c: #2': {value: 5.0, rel: 0.05, abs: 0.001}
    'median t_c: #3': {value: 120.0, rel: 0.05, abs: 0.001}

C03:
  verdict: FAIL
  reason: 'model does not reproduce it with the paper''s f_p = 2 uN: an isolated crawling cell moves at about 3.1 um/hr (seeds of rule calibration), outside
    [10, 20]; f_p = 7.75 uN would give 14.6 um/hr (docs/model.md, Calibration) [paper scale, session 4: FAIL (same); speed in [10, 20] um/hr: mean 3.08
    um/hr over 3 seeds (range 2.93-3.16) at f_p = 2 uN [FAIL]]'
  decided_by: ['speed in [10, 20] um/hr']
  stats:
    'speed in [10, 20] um/hr: f_p': {value: 2.0, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #0': {value: 3.08, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #1': {value: 3.0, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #2': {value: 2.93, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #3': {value: 3.16, rel: 0.05, abs: 0.001}

C04:
  verdict: PASS
  reason: 'coverage 0 at k_p = 0, 1 at k_p = 1000, Spearman rho(k_p, coverage) ~0.96 at 5-40 min, monotone at k_p = 4 (the CI grid has only k_p = 0, 4,
    1000; at paper scale, 8 k_p values x 5 replicates, it FAILs: the replicate-mean coverage dips by 0.06 between k_p = 0.5 and 1, above the 0.05 allowed;
    session 3) [paper scale, session 4: FAIL (DIFFERENT); k_p = 0: coverage = 0: max = 0 [ok]; k_p = 1000: coverage >= 0.95: min over t >= 0.6 min = 1 [ok];
    rho at 5 min: rho = 0.95, p = 9.69e-21, n = 40 [ok]; rho a...]'
  decided_by: ['k_p = 0: coverage = 0', 'k_p = 1000: coverage >= 0.95', rho at 5 min, rho at 10 min, rho at 20 min, rho at 30 min, rho at 40 min, non-decreasing]
  stats:
    'k_p = 0: coverage = 0: max': {value: 0.0, rel: 0.05, abs: 0.001}
    'k_p = 1000: coverage >= 0.95: t >= 0.6 min': {value: 1.0, rel: 0.05, abs: 0.001}
    'k_p = 1000: coverage >= 0.95: #0': {value: 0.6, rel: 0.05, abs: 0.001}
    'rho at 5 min: rho': {value: 0.967, rel: 0.05, abs: 0.001}
    'rho at 5 min: p': {value: 4.48e-09, rel: 0.5, abs: 0.01}
    'rho at 5 min: n': {value: 15.0, rel: 0.0, abs: 0.0}
    'rho at 10 min: rho': {value: 0.964, rel: 0.05, abs: 0.001}
    'rho at 10 min: p': {value: 7.39e-09, rel: 0.5, abs: 0.01}
    'rho at 10 min: n': {value: 15.0, rel: 0.0, abs: 0.0}

C16:
  verdict: FAIL
  reason: 'model does not reproduce it: edge T_r stays outward at k_p = 4 (early +50 Pa, late +233 Pa in [0.6, 0.95] t_end) [paper scale, session 4: FAIL
    (same); early T_r > 0: 10 of 10 (need 8); mean 136 Pa [ok]; late T_r < 0: 0 of 10 (need 8); mean 286 Pa [FAIL]; sign change at coverage 0.3-0.95 (not
    scored): (edge ...]'
  decided_by: [early T_r > 0 and late T_r < 0]
  stats:
    'early T_r > 0 and late T_r < 0: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'early T_r > 0 and late T_r < 0: #1': {value: 5.0, rel: 0.05, abs: 0.001}
    'early T_r > 0 and late T_r < 0: #2': {value: 4.0, rel: 0.05, abs: 0.001}
    'early T_r > 0 and late T_r < 0: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C17:
  verdict: PASS
  reason: 'crawling edge T_r > 0 in 99 % of frames; band 10-30 um mean -13 Pa (3 of 5 replicates < 0: fragile) [paper scale, session 4: PASS (same); edge
    T_r > 0 in >= 90 % of frames: mean fraction 0.995 (min 0.987) [ok]; band T_r < 0: mean -22.4 Pa (4 of 5 < 0) [ok]]'
  decided_by: [edge T_r > 0 in >= 90 % of frames, band T_r < 0]
  stats:
    'edge T_r > 0 in >= 90 % of frames: #0': {value: 0.991, rel: 0.05, abs: 0.001}
    'edge T_r > 0 in >= 90 % of frames: #1': {value: 0.975, rel: 0.05, abs: 0.001}
    'band T_r < 0: #0': {value: -13.3, rel: 0.05, abs: 0.001}
    'band T_r < 0: #1': {value: 3.0, rel: 0.05, abs: 0.001}
    'band T_r < 0: #2': {value: 5.0, rel: 0.05, abs: 0.001}
    'band T_r < 0: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C18:
  verdict: FAIL
  reason: 'model does not reproduce it: PS edge T_r points outward in 99 % of frames (its magnitude does grow as A falls: rho < 0 in 5 of 5) [paper scale,
    session 4: FAIL (same); edge T_r < 0 in >= 90 % of frames: mean fraction 0.00266 (min 0.00166) [FAIL]; rho(A, |T_r|) < 0: 4 of 5 replicates significant
    (need 4); rho = 0.379, -0.291...]'
  decided_by: [edge T_r < 0 in >= 90 % of frames]
  stats:
    'edge T_r < 0 in >= 90 % of frames: #0': {value: 0.00796, rel: 0.05, abs: 0.001}
    'edge T_r < 0 in >= 90 % of frames: #1': {value: 0.00498, rel: 0.05, abs: 0.001}

C28:
  verdict: NOT RUN
  reason: 'every PS run censored at 120 min at both E_s: r(t_c, E_s) undefined, NOT RUN (was FAIL ''no trend'' from the tie) [paper scale, session 4: FAIL
    (same); r(t_c, E_s) > 0: r = nan, p = nan (t_c constant: no trend) [FAIL]; log E_s (not scored): r = nan, p = nan [n/a]]'
  decided_by: ['r(t_c, E_s) > 0']
  stats:
    'r(t_c, E_s) > 0: r': {value: .nan, rel: 0.05, abs: 0.001}
    'r(t_c, E_s) > 0: p': {value: .nan, rel: 0.5, abs: 0.01}

C29:
  verdict: NOT RUN
  reason: 'every crawling run censored at 120 min (the default crawling wound closes at ~223 min): r_C undefined, so ''insensitive to E_s'' is NOT RUN (it
    was FAIL only because r_PS was undefined too; r_C undefined used to count as ''not significant'') [paper scale, session 4: FAIL (same); r_C not significant:
    r_C = 0.0757, p = 0.719 [ok]; |r_C| < r_PS: |r_C| = 0.0757, r_PS = nan [FAIL]]'
  decided_by: [r_C not significant, '|r_C| < r_PS']
  stats:
    'r_C not significant: r_C': {value: .nan, rel: 0.05, abs: 0.001}
    'r_C not significant: p': {value: .nan, rel: 0.5, abs: 0.01}
    '|r_C| < r_PS: |r_C|': {value: .nan, rel: 0.05, abs: 0.001}
    '|r_C| < r_PS: r_PS': {value: .nan, rel: 0.05, abs: 0.001}

C31:
  verdict: NOT RUN
  reason: 'every run of both E_s columns censored at 120 min: the argmin over k_p is a tie, NOT RUN (was FAIL: argmin at k_p = 0 by the tie) [paper scale,
    session 4: FAIL (same); E_s = 0.1: k_p* = 0 (mean t_c 243 min; t(0) = 243, t(1000) = 360), MW p = nan/nan, P_boot(intermediate) = 0 [FAIL]; E_s = 0.5:
    k_p* = 0 (mean t_c 239 min; t(...]'
  decided_by: [E_s = 4.0, E_s = 16.0]
  stats: {}

C34:
  verdict: NOT RUN
  reason: 'every run censored at 120 min: rho(t_c, <SE>) and the argmin of t_c undefined, NOT RUN (was FAIL from the constant t_c) [paper scale, session
    4: FAIL (same); all cells: rho = 0.117, p = 0.473, n = 40 [FAIL]; E_s = 0.1: rho = 0.577 [FAIL]; E_s = 0.5: rho = 0.577 [FAIL]; E_s = 1.0: rho = 0.577
    [FAIL]; E_s = 4.0: rho...]'
  decided_by: [all cells, E_s = 4.0, E_s = 16.0, argmax <SE> ~ argmin t_c]
  stats:
    'argmax <SE> ~ argmin t_c: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'argmax <SE> ~ argmin t_c: #1': {value: 0.0, rel: 0.05, abs: 0.001}
    'argmax <SE> ~ argmin t_c: #2': {value: 1.0, rel: 0.05, abs: 0.001}
    'argmax <SE> ~ argmin t_c: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C35:
  verdict: NOT RUN
  reason: 'mu_eff undefined for PS: the PS edge never moves faster than 1 um/hr (mu_eff_n_frames = 0) [paper scale, session 4: NOT RUN (same); mu_eff undefined
    for PS: no frame with |v_r| > 1 um/hr in any replicate (the wound edge barely moves)]'
  decided_by: [E_s = 4.0, E_s = 16.0]
  stats:
    'E_s = 4.0: #0': {value: .nan, rel: 0.05, abs: 0.001}
    'E_s = 4.0: #1': {value: -98.0, rel: 0.05, abs: 0.001}
    'E_s = 4.0: #2': {value: -121.0, rel: 0.05, abs: 0.001}
    'E_s = 4.0: #3': {value: 0.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #0': {value: .nan, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #1': {value: -232.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #2': {value: -210.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C36:
  verdict: FAIL
  reason: 'mu_eff(PS) undefined at both E_s (the PS edge never moves faster than 1 um/hr), but the defined sub-test |mu(M)| < |mu(C)| fails at both levels
    (E_s = 4: 98 vs 121, MW p = 0.155; E_s = 16: 232 vs 210): a measured FAIL that one undefined mode no longer hides (it was NOT RUN) [paper scale, session
    4: NOT RUN (same); mu_eff undefined for PS: no frame with |v_r| > 1 um/hr in any replicate (the wound edge barely moves)]'
  decided_by: [levels passing]
  stats:
    'levels passing: E_s': {value: 4.0, rel: 0.05, abs: 0.001}
    'levels passing: E_s #2': {value: 16.0, rel: 0.05, abs: 0.001}
    'levels passing: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'levels passing: #1': {value: 2.0, rel: 0.05, abs: 0.001}
    'levels passing: #2': {value: 2.0, rel: 0.05, abs: 0.001}
    'levels passing: #4': {value: 98.0, rel: 0.05, abs: 0.001}

C44:
  verdict: NOT RUN
  reason: 'every run at E_s = 4 kPa censored at 120 min under both adhesion models: ''M fastest'' undefined at the one level, NOT RUN (was FAIL by the tie)
    [paper scale, session 4: FAIL (same); catch: 0 of 6 levels (need 5); E_s=0.5: M 360, C 239, PS 360 min, p 0.999/1; E_s=1.0: M 360, C 241, PS 360 min,
    p 0.999/1; E_s=2.0: M 360, C 239, PS 360 min,...]'
  decided_by: [catch, constant]
  stats:
    'catch: E_s': {value: 4.0, rel: 0.05, abs: 0.001}
    'catch: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'catch: #1': {value: 1.0, rel: 0.05, abs: 0.001}
    'catch: #2': {value: 1.0, rel: 0.05, abs: 0.001}
    'catch: #3': {value: 1.0, rel: 0.05, abs: 0.001}
    'constant: E_s': {value: 4.0, rel: 0.05, abs: 0.001}
    'constant: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'constant: #1': {value: 1.0, rel: 0.05, abs: 0.001}
    'constant: #2': {value: 1.0, rel: 0.05, abs: 0.001}
    'constant: #3': {value: 1.0, rel: 0.05, abs: 0.001}

C46:
  verdict: NOT RUN
  reason: 'R = 10 and 15 um both censored at 120 min in every mode: rho(t_c, R) undefined, NOT RUN (was FAIL ''no trend'' from the tie) [paper scale, session
    4: PASS (DIFFERENT); k_p = 0: rho = 0.955, p = 2.26e-16, n = 30 [ok]; k_p = 0.5: rho = 0.848, p = 6.35e-09, n = 29 [ok]; k_p = 1: rho = 0.8, p = 1.16e-07,
    n = 30 [ok]; k_p = 2: r...]'
  decided_by: [k_p = 0, k_p = 4, k_p = 1e+03]
  stats: {}

C47:
  verdict: NOT RUN
  reason: 'every run at both radii censored at 120 min: k_p*(R) is a tie (k_p = 0 by default), NOT RUN (was FAIL) [paper scale, session 4: PASS (DIFFERENT);
    k_p* falls with R: k_p*(R) = 5: 0.5, 10: 0, 15: 0, 20: 0, 25: 0, 30: 0; rho = -0.655, p = 0.158; 0 increase(s) [ok]]'
  decided_by: [k_p* falls with R]
  stats:
    'k_p* falls with R: k_p*(R)': {value: 10.0, rel: 0.05, abs: 0.001}
    'k_p* falls with R: #1': {value: 0.0, rel: 0.05, abs: 0.001}
    'k_p* falls with R: #2': {value: 15.0, rel: 0.05, abs: 0.001}
    'k_p* falls with R: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C51:
  verdict: NOT RUN
  reason: 'AR = 1 and 2 both censored at 120 min in every mode: rho(t_c, AR) undefined, NOT RUN (was FAIL ''no trend'' from the tie) [paper scale, session
    4: FAIL (same); k_p = 0: rho = -0.934, p = 9.96e-12, n = 25 [ok]; k_p = 0.5: rho = -0.788, p = 2.89e-06, n = 25 [ok]; k_p = 1: rho = -0.308, p = 0.134,
    n = 25 [FAIL]; k_p = ...]'
  decided_by: [k_p = 0, k_p = 4, k_p = 1e+03]
  stats: {}

C52:
  verdict: NOT RUN
  reason: 'every run at AR = 1 and 2 censored at 120 min: argmin and gain g(AR) undefined, NOT RUN (was FAIL) [paper scale, session 4: FAIL (same); AR =
    1.0: k_p* = 0 (mean t_c 234 min; t(0) = 234, t(1000) = 360), MW p = nan/nan, P_boot(intermediate) = 0 [FAIL]; AR = 1.5: k_p* = 0 (mean t_c 210 min;
    t(0)...]'
  decided_by: [AR = 1.0, AR = 2.0, g(AR_max) < g(1)]
  stats:
    'g(AR_max) < g(1): AR': {value: 1.0, rel: 0.05, abs: 0.001}
    'g(AR_max) < g(1): AR #2': {value: 2.0, rel: 0.05, abs: 0.001}
    'g(AR_max) < g(1): #1': {value: .nan, rel: 0.05, abs: 0.001}
    'g(AR_max) < g(1): #3': {value: .nan, rel: 0.05, abs: 0.001}

C56:
  verdict: NOT RUN
  reason: 'every run of the concave shape (eps = 0.2) censored at 120 min: ''M faster than C and PS'' undefined, NOT RUN (was FAIL by the tie) [paper scale,
    session 4: FAIL (same); eps = 0.1: M 360, C 224, PS 360 min; p 0.998/1 [FAIL]; eps = 0.15: M 360, C 213, PS 360 min; p 0.998/1 [FAIL]; eps = 0.2: M
    360, C 173, PS 360 min; p 0.998/1...]'
  decided_by: [eps = 0.2]
  stats:
    'eps = 0.2: #0': {value: 120.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #1': {value: 120.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #2': {value: 120.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #3': {value: 1.0, rel: 0.05, abs: 0.001}

C57:
  verdict: NOT RUN
  reason: 'every CS and M run censored: the non-inferiority comparison is vacuous [paper scale, session 4: PASS (DIFFERENT); eps = 0.1: CS 187 vs M 360
    + SEM 0 min [ok]; eps = 0.1 MW CS > M not significant (not scored): p = 0.998 [ok]; eps = 0.15: CS 175 vs M 360 + SEM 0 min [ok]; ...]'
  decided_by: [eps = 0.2]
  stats:
    'eps = 0.2: #0': {value: 120.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #1': {value: 120.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #2': {value: 0.0, rel: 0.05, abs: 0.001}

C58:
  verdict: PASS
  reason: 'PS edge speed rises with curvature: pooled slope a = 6.2 um^2/hr, bootstrap p = 0.001 (speeds < 1 um/hr) [paper scale, session 4: PASS (same);
    slope a > 0: a = 3.58 um^2/hr, b = -0.0941 um/hr, p_boot = 0.000999 [ok]; v_n(kappa<-0.05) < v_n(kappa>0.05): -0.672 vs 0.379 um/hr (n = 11863/120173)
    [ok]; ...]'
  decided_by: [slope a > 0, v_n(kappa<-0.05) < v_n(kappa>0.05)]
  stats:
    'slope a > 0: a': {value: 6.16, rel: 0.05, abs: 0.001}
    'slope a > 0: b': {value: -0.106, rel: 0.05, abs: 0.001}
    'slope a > 0: p_boot': {value: 0.000999, rel: 0.5, abs: 0.01}
    'slope a > 0: #1': {value: 2.0, rel: 0.05, abs: 0.001}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): n': {value: 8771.0, rel: 0.0, abs: 0.0}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): #0': {value: -0.767, rel: 0.05, abs: 0.001}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): #1': {value: 0.785, rel: 0.05, abs: 0.001}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): #3': {value: 40642.0, rel: 0.05, abs: 0.001}

C59:
  verdict: FAIL
  reason: 'crawling v_n depends on curvature: a = -1.5 um^2/hr, p = 0.002, |a| IQR(kappa) 0.71 > 0.2 mean v_n = 0.65 um/hr [paper scale, session 4: PASS
    (DIFFERENT); no curvature dependence: a = -1.07, p_boot(two-sided) = 0.002; |a| IQR = 0.544 vs 0.2 mean v_n = 0.569 um/hr [ok]]'
  decided_by: [no curvature dependence]
  stats:
    'no curvature dependence: a': {value: -1.49, rel: 0.05, abs: 0.001}
    'no curvature dependence: p_boot(two-sided)': {value: 0.002, rel: 0.5, abs: 0.01}
    'no curvature dependence: |a| IQR': {value: 0.705, rel: 0.05, abs: 0.001}
    'no curvature dependence: mean v_n': {value: 0.652, rel: 0.05, abs: 0.001}
    'no curvature dependence: #3': {value: 0.2, rel: 0.05, abs: 0.001}

C64:
  verdict: FAIL
  reason: 'PS theta density peaks at 180 deg with other maxima at 0 and 90 deg; 29 % of samples with |theta| > 3 pi/4 [paper scale, session 4: FAIL (same);
    mode bin at 0: mode bin centre 180 deg [FAIL]; unimodal: 1 other local maxima > 0.5 peak at 0 deg [FAIL]; |theta| > 3pi/4 < 0.1: 0.279 (replicate mean)
    [FAIL]]'
  decided_by: [mode bin at 0, unimodal, '|theta| > 3pi/4 < 0.1']
  stats:
    'mode bin at 0: #0': {value: 180.0, rel: 0.05, abs: 0.001}
    'unimodal: #0': {value: 2.0, rel: 0.05, abs: 0.001}
    'unimodal: #1': {value: 0.5, rel: 0.05, abs: 0.001}
    'unimodal: #2': {value: 0.0, rel: 0.05, abs: 0.001}
    'unimodal: #3': {value: 90.0, rel: 0.05, abs: 0.001}
    '|theta| > 3pi/4 < 0.1: #0': {value: 0.285, rel: 0.05, abs: 0.001}

C65:
  verdict: FAIL
  reason: 'circular variance of theta lower for crawling (0.76) than PS (0.94) [paper scale, session 4: FAIL (same); circvar C > PS: 0.805 vs 0.969, p_boot
    = 1 [FAIL]; secondary peak at pi: density 0.137 (|theta| >= 157.5 deg) vs 0.117 (112.5-135 deg) /rad [ok]]'
  decided_by: [circvar C > PS]
  stats:
    'circvar C > PS: p_boot': {value: 1.0, rel: 0.5, abs: 0.01}
    'circvar C > PS: #0': {value: 0.764, rel: 0.05, abs: 0.001}
    'circvar C > PS: #1': {value: 0.943, rel: 0.05, abs: 0.001}

C66:
  verdict: FAIL
  reason: 'guidance falls with k_p (rho -0.89 and -0.95 at p0 = 3.6, 4.2) [paper scale, session 4: FAIL (same); p0 = 2.6: rho = -0.717, p = 1.9e-07, n =
    40 [FAIL]; p0 = 3: rho = -0.746, p = 3.35e-08, n = 40 [FAIL]; p0 = 3.4: rho = -0.787, p = 1.67e-09, n = 40 [FAIL]; p...]'
  decided_by: [p0 = 3.6, p0 = 4.2, G(0) < G(4), G(4) < G(1e+03)]
  stats:
    'p0 = 3.6: rho': {value: -0.888, rel: 0.05, abs: 0.001}
    'p0 = 3.6: p': {value: 9.76e-06, rel: 0.5, abs: 0.01}
    'p0 = 3.6: n': {value: 15.0, rel: 0.0, abs: 0.0}
    'p0 = 4.2: rho': {value: -0.945, rel: 0.05, abs: 0.001}
    'p0 = 4.2: p': {value: 1.13e-07, rel: 0.5, abs: 0.01}
    'p0 = 4.2: n': {value: 15.0, rel: 0.0, abs: 0.0}
    'G(0) < G(4): median 0': {value: 0.621, rel: 0.05, abs: 0.001}
    'G(0) < G(4): 4': {value: 0.509, rel: 0.05, abs: 0.001}
    'G(0) < G(4): p': {value: 1.0, rel: 0.5, abs: 0.01}
    'G(0) < G(4): n': {value: 5.0, rel: 0.0, abs: 0.0}
    'G(0) < G(4): #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'G(0) < G(4): #2': {value: 4.0, rel: 0.05, abs: 0.001}
    'G(0) < G(4): #6': {value: 5.0, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): median 4': {value: 0.509, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): 1e+03': {value: 0.491, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): p': {value: 0.984, rel: 0.5, abs: 0.01}
    'G(4) < G(1e+03): n': {value: 5.0, rel: 0.0, abs: 0.0}
    'G(4) < G(1e+03): #0': {value: 4.0, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): #2': {value: 1000.0, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): #6': {value: 5.0, rel: 0.05, abs: 0.001}

C67:
  verdict: FAIL
  reason: 'guidance does not fall with p0 between 3.6 and 4.2 (rho >= 0 at every k_p) [paper scale, session 4: FAIL (same); k_p = 0: rho = 0.598, p = 0.000147,
    n = 35 [FAIL]; k_p = 0.5: rho = 0.512, p = 0.00166, n = 35 [FAIL]; k_p = 1: rho = 0.516, p = 0.0015, n = 35 [FAIL]; k_p =...]'
  decided_by: [k_p = 0, k_p = 4, k_p = 1e+03]
  stats:
    'k_p = 0: rho': {value: 0.0348, rel: 0.05, abs: 0.001}
    'k_p = 0: p': {value: 0.924, rel: 0.5, abs: 0.01}
    'k_p = 0: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 4: rho': {value: 0.731, rel: 0.05, abs: 0.001}
    'k_p = 4: p': {value: 0.0163, rel: 0.5, abs: 0.01}
    'k_p = 4: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 1e+03: rho': {value: 0.244, rel: 0.05, abs: 0.001}
    'k_p = 1e+03: p': {value: 0.497, rel: 0.5, abs: 0.01}
    'k_p = 1e+03: n': {value: 10.0, rel: 0.0, abs: 0.0}

C68:
  verdict: FAIL
  reason: 'T1 rate not increasing with p0 between 3.6 and 4.2 (|rho| < 0.3, p > 0.4) [paper scale, session 4: FAIL (same); k_p = 0: rho = -0.703, p = 2.49e-06,
    n = 35 [FAIL]; k_p = 0.5: rho = -0.262, p = 0.129, n = 35 [FAIL]; k_p = 1: rho = 0.0311, p = 0.859, n = 35 [FAIL]; k_p =...]'
  decided_by: [k_p = 0, k_p = 4, k_p = 1e+03]
  stats:
    'k_p = 0: rho': {value: -0.107, rel: 0.05, abs: 0.001}
    'k_p = 0: p': {value: 0.768, rel: 0.5, abs: 0.01}
    'k_p = 0: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 4: rho': {value: 0.0707, rel: 0.05, abs: 0.001}
    'k_p = 4: p': {value: 0.846, rel: 0.5, abs: 0.01}
    'k_p = 4: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 1e+03: rho': {value: -0.28, rel: 0.05, abs: 0.001}
    'k_p = 1e+03: p': {value: 0.433, rel: 0.5, abs: 0.01}
    'k_p = 1e+03: n': {value: 10.0, rel: 0.0, abs: 0.0}

C69:
  verdict: FAIL
  reason: 'T1 rate highest at k_p = 1000 (88 and 30 /hr against 5-7 /hr) [paper scale, session 4: FAIL (same); p0 = 2.6: argmax k_p = 1e+03; means 13, 20.7,
    16.7, 11.8, 11.6, 11.1, 12.5, 139 /hr; T1(1000) lowest: False; MW p vs 0/4 = 0.952/0.953 [FAIL]; p0 = 3: argmax...]'
  decided_by: [p0 = 3.6, p0 = 4.2]
  stats:
    'p0 = 3.6: argmax k_p': {value: 1000.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: 0/4': {value: 0.415, rel: 0.05, abs: 0.001}
    'p0 = 3.6: #1': {value: 5.9, rel: 0.05, abs: 0.001}
    'p0 = 3.6: #2': {value: 5.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: #3': {value: 87.6, rel: 0.05, abs: 0.001}
    'p0 = 3.6: #4': {value: 1000.0, rel: 0.05, abs: 0.001}
    'p0 = 4.2: argmax k_p': {value: 1000.0, rel: 0.05, abs: 0.001}
    'p0 = 4.2: 0/4': {value: 0.172, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #1': {value: 5.7, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #2': {value: 6.7, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #3': {value: 30.4, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #4': {value: 1000.0, rel: 0.05, abs: 0.001}

C70:
  verdict: NOT RUN
  reason: 'every run at both p0 censored at 120 min: argmin over k_p of t_c undefined at each p0, NOT RUN (was FAIL: argmin at k_p = 0 by the tie; argmax T1 is at k_p = 1000 at both p0) [paper scale, session 4: FAIL (same); p0 values agreeing: 0 of 7 (need 5); p0=2.6: argmax T1 k_p=1e+03, argmin t_c k_p=0; p0=3: argmax T1 k_p=1e+03, argmin t_c k_p=0; p0=3.4: argmax T1 k_p=1e+03,...]'
  decided_by: [p0 values agreeing]
  stats:
    'p0 values agreeing: p0': {value: 3.6, rel: 0.05, abs: 0.001}
    'p0 values agreeing: T1 k_p': {value: 1000.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: t_c k_p': {value: 0.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: p0 #2': {value: 4.2, rel: 0.05, abs: 0.001}
    'p0 values agreeing: #1': {value: 2.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: #2': {value: 2.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: #3': {value: 2.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: #9': {value: 0.0, rel: 0.05, abs: 0.001}

C71:
  verdict: NOT RUN
  reason: 'every run at p0 = 3.6 and 4.2 censored at 120 min: argmin over k_p and rho(t_c, p0) undefined, NOT RUN (was FAIL) [paper scale, session 4: FAIL
    (same); p0 = 2.6: k_p* = 0 (mean t_c 229 min; t(0) = 229, t(1000) = 360), MW p = nan/nan, P_boot(intermediate) = 0 [FAIL]; p0 = 3.0: k_p* = 0 (mean
    t_c 205 min; t(0)...]'
  decided_by: [p0 = 3.6, p0 = 4.2, 'rho(t_c, p0) k_p = 0', 'rho(t_c, p0) k_p = 4', 'rho(t_c, p0) k_p = 1e+03']
  stats: {}

C77:
  verdict: PASS
  reason: 'tissue energy higher with T1 off in 5 of 5 paired seeds (Wilcoxon p = 0.031) [paper scale, session 4: PASS (same); E_tissue off > on: off - on:
    mean 8.03e+03, 5 of 5 pairs > 0, Wilcoxon p = 0.0312 [ok]]'
  decided_by: [E_tissue off > on]
  stats:
    'E_tissue off > on: Wilcoxon p': {value: 0.0312, rel: 0.5, abs: 0.01}
    'E_tissue off > on: #0': {value: 1700.0, rel: 0.05, abs: 0.001}
    'E_tissue off > on: #1': {value: 5.0, rel: 0.05, abs: 0.001}
    'E_tissue off > on: #2': {value: 5.0, rel: 0.05, abs: 0.001}
    'E_tissue off > on: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C79:
  verdict: NOT RUN
  reason: 'T1 on and off both censored at 120 min: ''t_c(off) > t_c(on)'' undefined, NOT RUN (was FAIL by the tie, p = 1) [paper scale, session 4: FAIL
    (same); t_c(on) < t_c(off): median on = 360 vs off = 360, p = 1, n = 5/5 [FAIL]]'
  decided_by: [t_c(on) < t_c(off)]
  stats: {}

C81:
  verdict: NOT RUN
  reason: 'every one of the 200 pooled runs censored at 120 min: rho(<SE>, t_c) undefined, NOT RUN (was FAIL from the constant t_c) [paper scale, session
    4: FAIL (same); pooled rho < 0, p < 0.001: rho = 0.244, p = 9.58e-19 [FAIL]; per sweep (not scored): fig2_AB: 0.724; fig2_CD: 0.594; fig3_AB: 0.11;
    fig4_CDE: 0.421; s8_AB: 0...]'
  decided_by: ['pooled rho < 0, p < 0.001']
  stats:
    'pooled rho < 0, p < 0.001: rho': {value: .nan, rel: 0.05, abs: 0.001}
    'pooled rho < 0, p < 0.001: p': {value: .nan, rel: 0.5, abs: 0.01}

C82:
  verdict: NOT RUN
  reason: 'all 9 meta-check cells have every run censored at 120 min: undefined cells stay in n, so 0 of 9 (need 9; 9 undefined) is NOT RUN (was FAIL, 0
    of 9) [paper scale, session 4: FAIL (same); pass fraction >= 0.9: 0 of 39 cells (0); failing: C31 E_s=0.1, C31 E_s=0.5, C31 E_s=1.0, C31 E_s=4.0, C31
    E_s=16.0, C52 AR=1.0, C52 AR=1.5, C52 AR=2.0, C52 A...]'
  decided_by: [pass fraction >= 0.9]
  stats:
    'pass fraction >= 0.9: C31 E_s': {value: 4.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: C31 E_s #2': {value: 16.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: C52 AR': {value: 1.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: C52 AR #2': {value: 2.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #1': {value: 9.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #2': {value: 9.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #3': {value: 9.0, rel: 0.05, abs: 0.001}
