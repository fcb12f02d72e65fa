# Expected tier-1 verdicts on the CI grid (config/config.yaml scales/ci: k_p in {0, 4, 1000}, 2
# values per other swept key, 5 replicates, t_max = 240 min), asserted one test per claim by
# tests/claims/test_ci_verdicts.py: the verdict, why (`reason`, hand-written), the required
# sub-tests that decide it (`decided_by`) and their numbers with tolerances (`stats`; see
# tests/claims/ci_pins.py).
#
# REGENERATE, do not hand-edit the pins: after any change of the model or of a check, run the CI
# grid once and rewrite this file from it:
#     WOUNDHEAL_CLAIMS_CI_DIR=/tmp/claims_ci nice -n 15 pytest tests/claims/test_ci_verdicts.py
#     python tests/claims/regen_expected.py /tmp/claims_ci
# The script rewrites verdicts, decided_by and stats from /tmp/claims_ci/results/report/claims.csv
# (its `scores` column), keeps each reason whose verdict did not change, and marks the others
# "TODO re-explain (was X, now Y): ..."; a claim's test fails while its reason contains "TODO
# re-explain", so a human writes why.
#
# Decided from the CI run of 2026-12-23 (the calibrated reading: mobility 7.5, L_max 6 um, the
# Evolver T1 rule, f_p = 5.05 uN by C03; docs/model.md "Readings"; the tissue build's sums in index
# order, not by BLAS, so the runs are the same on every x86-64 machine) on a 2-core, 24 GiB AMD
# EPYC machine. C01, C02 and C03 are
# calibration claims (chosen on other seeds, not evidence; docs/claims.md).

C01:
  verdict: PASS
  reason: 'calibrated reading, CI grid: calibration claim: mixed closes first (median 116 min against crawling 142 and purse-string 165, MW p = 0.008 and
    0.004)'
  decided_by: [t_c(M) < t_c(C), t_c(M) < t_c(PS)]
  stats:
    't_c(M) < t_c(C): median M': {value: 116.0, rel: 0.05, abs: 0.001}
    't_c(M) < t_c(C): C': {value: 142.0, rel: 0.05, abs: 0.001}
    't_c(M) < t_c(C): p': {value: 0.00794, rel: 0.5, abs: 0.01}
    't_c(M) < t_c(C): n': {value: 5.0, rel: 0.0, abs: 0.0}
    't_c(M) < t_c(C): #4': {value: 5.0, rel: 0.05, abs: 0.001}
    't_c(M) < t_c(PS): median M': {value: 116.0, rel: 0.05, abs: 0.001}
    't_c(M) < t_c(PS): PS': {value: 165.0, rel: 0.05, abs: 0.001}
    't_c(M) < t_c(PS): p': {value: 0.00397, rel: 0.5, abs: 0.01}
    't_c(M) < t_c(PS): n': {value: 5.0, rel: 0.0, abs: 0.0}
    't_c(M) < t_c(PS): #4': {value: 5.0, rel: 0.05, abs: 0.001}

C02:
  verdict: PASS
  reason: 'calibrated reading, CI grid: calibration claim: median mixed t_c 116 min, inside [45, 120] (above the captions'' 60-80 min); every wound open
    at 42 min'
  decided_by: [median t_c, open at 42 min]
  stats:
    'median t_c: #0': {value: 116.0, rel: 0.05, abs: 0.001}
    'median t_c: #1': {value: 5.0, rel: 0.05, abs: 0.001}
    'open at 42 min: #0': {value: 1.0, rel: 0.05, abs: 0.001}

C03:
  verdict: PASS
  reason: 'calibrated reading, CI grid: calibration claim: f_p is calibrated by this test''s own procedure (C03 search), 15.1 um/hr at f_p = 5.05 uN'
  decided_by: ['speed in [10, 20] um/hr']
  stats:
    'speed in [10, 20] um/hr: f_p': {value: 5.05, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #0': {value: 15.1, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #1': {value: 3.0, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #2': {value: 14.8, rel: 0.05, abs: 0.001}
    'speed in [10, 20] um/hr: #3': {value: 15.3, rel: 0.05, abs: 0.001}

C04:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: coverage is 0 at k_p = 0, 1 at k_p = 1000 and rises with k_p at every time, but the mixed wound''s coverage is not
    monotone in time: PS cells reel in their own wound segments and leave the edge (docs/model.md, C05)'
  decided_by: [non-decreasing]
  stats:
    'non-decreasing: dip k_p': {value: 4.0, rel: 0.05, abs: 0.001}
    'non-decreasing: #1': {value: 0.0637, rel: 0.05, abs: 0.001}

C16:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: the edge traction of the mixed wound is not outward early and inward late in 4 of 5 replicates (1 of 5): with mobility
    7.5 the cable''s pull reaches the substrate under the whole edge early, so the early crawling phase''s outward traction is weak (mean -2.3 Pa)'
  decided_by: [early T_r > 0 and late T_r < 0]
  stats:
    'early T_r > 0 and late T_r < 0: #0': {value: 1.0, rel: 0.05, abs: 0.001}
    'early T_r > 0 and late T_r < 0: #1': {value: 5.0, rel: 0.05, abs: 0.001}
    'early T_r > 0 and late T_r < 0: #2': {value: 4.0, rel: 0.05, abs: 0.001}
    'early T_r > 0 and late T_r < 0: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C17:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: crawling edge traction points outward in only 54 % of frames (needs 90 %): the slow crawling edge (about 5 um/hr)
    pulls the substrate weakly against the tissue''s contraction behind it; the band behind the edge is inward as the claim says'
  decided_by: [edge T_r > 0 in >= 90 % of frames]
  stats:
    'edge T_r > 0 in >= 90 % of frames: #0': {value: 0.542, rel: 0.05, abs: 0.001}
    'edge T_r > 0 in >= 90 % of frames: #1': {value: 0.413, rel: 0.05, abs: 0.001}

C18:
  verdict: PASS
  reason: 'calibrated reading, CI grid: purse-string edge traction points inward in every frame and grows as the wound shrinks (rho(A, |T_r|) < 0 in 5 of
    5)'
  decided_by: [edge T_r < 0 in >= 90 % of frames, 'rho(A, |T_r|) < 0']
  stats:
    'edge T_r < 0 in >= 90 % of frames: #0': {value: 1.0, rel: 0.05, abs: 0.001}
    'edge T_r < 0 in >= 90 % of frames: #1': {value: 1.0, rel: 0.05, abs: 0.001}
    'rho(A, |T_r|) < 0: rho': {value: -0.855, rel: 0.05, abs: 0.001}
    'rho(A, |T_r|) < 0: #0': {value: 5.0, rel: 0.05, abs: 0.001}
    'rho(A, |T_r|) < 0: #1': {value: 5.0, rel: 0.05, abs: 0.001}
    'rho(A, |T_r|) < 0: #2': {value: 4.0, rel: 0.05, abs: 0.001}
    'rho(A, |T_r|) < 0: #4': {value: -0.582, rel: 0.05, abs: 0.001}

C28:
  verdict: PASS
  reason: 'calibrated reading, CI grid: purse-string closure slows with substrate stiffness: r(t_c, E_s) = 0.82, p = 0.003'
  decided_by: ['r(t_c, E_s) > 0']
  stats:
    'r(t_c, E_s) > 0: r': {value: 0.822, rel: 0.05, abs: 0.001}
    'r(t_c, E_s) > 0: p': {value: 0.00349, rel: 0.5, abs: 0.01}

C29:
  verdict: PASS
  reason: 'calibrated reading, CI grid: crawling closure is not significantly stiffness-dependent on these seeds (r_C = -0.52, p = 0.12; faster on the stiffer
    substrate) and |r_C| < r_PS = 0.82. Near the line: with the tissues of the BLAS-summed build (before 2026-12-23) r_C was -0.64 (p = 0.046), a FAIL'
  decided_by: [r_C not significant, '|r_C| < r_PS']
  stats:
    'r_C not significant: r_C': {value: -0.522, rel: 0.05, abs: 0.001}
    'r_C not significant: p': {value: 0.122, rel: 0.5, abs: 0.01}
    '|r_C| < r_PS: |r_C|': {value: 0.522, rel: 0.05, abs: 0.001}
    '|r_C| < r_PS: r_PS': {value: 0.822, rel: 0.05, abs: 0.001}

C31:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: the mixed mode is fastest at E_s = 4 kPa but not significantly at 16 kPa, where crawling (130 min) is as fast (128 min, MW p = 0.5): the stiff substrate speeds crawling (C29) and slows the cable (C28)'
  decided_by: [E_s = 16.0]
  stats:
    'E_s = 16.0: k_p*': {value: 4.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: t(0)': {value: 130.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: t(1000)': {value: 215.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: MW p': {value: 0.5, rel: 0.5, abs: 0.01}
    'E_s = 16.0: #1': {value: 128.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #2': {value: 0.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #4': {value: 1000.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #7': {value: 0.00397, rel: 0.05, abs: 0.001}

C34:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: the pooled rho(t_c, <SE>) over the 6 CI cells is -0.49 and not significant (p = 0.33, n = 6): the CI grid is too
    small for this pooled test'
  decided_by: [all cells]
  stats:
    'all cells: rho': {value: -0.486, rel: 0.05, abs: 0.001}
    'all cells: p': {value: 0.329, rel: 0.5, abs: 0.01}
    'all cells: n': {value: 6.0, rel: 0.0, abs: 0.0}

C35:
  verdict: PASS
  reason: 'calibrated reading, CI grid: mu_eff is resistive (> 0) for the purse-string and assistive (< 0) for crawling at both stiffnesses, with the orders
    the claim states'
  decided_by: [E_s = 4.0, E_s = 16.0]
  stats:
    'E_s = 4.0: #0': {value: 25.4, rel: 0.05, abs: 0.001}
    'E_s = 4.0: #1': {value: -2.0, rel: 0.05, abs: 0.001}
    'E_s = 4.0: #2': {value: -17.6, rel: 0.05, abs: 0.001}
    'E_s = 4.0: #3': {value: 0.0, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #0': {value: 99.1, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #1': {value: 24.7, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #2': {value: -53.7, rel: 0.05, abs: 0.001}
    'E_s = 16.0: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C36:
  verdict: PASS
  reason: 'calibrated reading, CI grid: |mu_eff(M)| is below |mu_eff(C)| and |mu_eff(PS)| at both stiffnesses (MW p = 0.008 and 0.028 against crawling).
    Near the line at 16 kPa: with the tissues of the BLAS-summed build (before 2026-12-23) p was 0.155 there, a FAIL'
  decided_by: [levels passing]
  stats:
    'levels passing: E_s': {value: 4.0, rel: 0.05, abs: 0.001}
    'levels passing: E_s #2': {value: 16.0, rel: 0.05, abs: 0.001}
    'levels passing: #0': {value: 2.0, rel: 0.05, abs: 0.001}
    'levels passing: #1': {value: 2.0, rel: 0.05, abs: 0.001}
    'levels passing: #2': {value: 2.0, rel: 0.05, abs: 0.001}
    'levels passing: #4': {value: 3.07, rel: 0.05, abs: 0.001}

C44:
  verdict: PASS
  reason: 'calibrated reading, CI grid: mixed is fastest under both adhesion models at E_s = 4 kPa (catch: 103 against 158 and 171 min)'
  decided_by: [catch, constant]
  stats:
    'catch: E_s': {value: 4.0, rel: 0.05, abs: 0.001}
    'catch: #0': {value: 1.0, rel: 0.05, abs: 0.001}
    'catch: #1': {value: 1.0, rel: 0.05, abs: 0.001}
    'catch: #2': {value: 1.0, rel: 0.05, abs: 0.001}
    'catch: #4': {value: 103.0, rel: 0.05, abs: 0.001}
    'constant: E_s': {value: 4.0, rel: 0.05, abs: 0.001}
    'constant: #0': {value: 1.0, rel: 0.05, abs: 0.001}
    'constant: #1': {value: 1.0, rel: 0.05, abs: 0.001}
    'constant: #2': {value: 1.0, rel: 0.05, abs: 0.001}
    'constant: #4': {value: 105.0, rel: 0.05, abs: 0.001}

C46:
  verdict: PASS
  reason: 'calibrated reading, CI grid: closure time rises with wound radius in every mode (rho = 0.87, p = 0.001)'
  decided_by: [k_p = 0, k_p = 4, k_p = 1e+03]
  stats:
    'k_p = 0: rho': {value: 0.87, rel: 0.05, abs: 0.001}
    'k_p = 0: p': {value: 0.00105, rel: 0.5, abs: 0.01}
    'k_p = 0: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 4: rho': {value: 0.87, rel: 0.05, abs: 0.001}
    'k_p = 4: p': {value: 0.00105, rel: 0.5, abs: 0.01}
    'k_p = 4: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 1e+03: rho': {value: 0.87, rel: 0.05, abs: 0.001}
    'k_p = 1e+03: p': {value: 0.00105, rel: 0.5, abs: 0.01}
    'k_p = 1e+03: n': {value: 10.0, rel: 0.0, abs: 0.0}

C47:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: k_p* is 4/hr at both radii of the CI grid (10 and 15 um): no fall with R on two radii'
  decided_by: [k_p* falls with R]
  stats:
    'k_p* falls with R: k_p*(R)': {value: 10.0, rel: 0.05, abs: 0.001}
    'k_p* falls with R: rho': {value: .nan, rel: 0.05, abs: 0.001}
    'k_p* falls with R: p': {value: .nan, rel: 0.5, abs: 0.01}
    'k_p* falls with R: #1': {value: 4.0, rel: 0.05, abs: 0.001}
    'k_p* falls with R: #2': {value: 15.0, rel: 0.05, abs: 0.001}
    'k_p* falls with R: #3': {value: 4.0, rel: 0.05, abs: 0.001}
    'k_p* falls with R: #6': {value: 0.0, rel: 0.05, abs: 0.001}

C51:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: crawling closure falls with aspect ratio (rho = -0.66) but mixed and purse-string do not (rho = -0.03) between AR
    = 1 and 2'
  decided_by: [k_p = 4, k_p = 1e+03]
  stats:
    'k_p = 4: rho': {value: -0.0348, rel: 0.05, abs: 0.001}
    'k_p = 4: p': {value: 0.924, rel: 0.5, abs: 0.01}
    'k_p = 4: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 1e+03: rho': {value: -0.0348, rel: 0.05, abs: 0.001}
    'k_p = 1e+03: p': {value: 0.924, rel: 0.5, abs: 0.01}
    'k_p = 1e+03: n': {value: 10.0, rel: 0.0, abs: 0.0}

C52:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: mixed is optimal at AR = 1 but its gain over crawling is not significant at AR = 2 (MW p = 0.27)'
  decided_by: [AR = 2.0]
  stats:
    'AR = 2.0: k_p*': {value: 4.0, rel: 0.05, abs: 0.001}
    'AR = 2.0: t(0)': {value: 123.0, rel: 0.05, abs: 0.001}
    'AR = 2.0: t(1000)': {value: 171.0, rel: 0.05, abs: 0.001}
    'AR = 2.0: MW p': {value: 0.274, rel: 0.5, abs: 0.01}
    'AR = 2.0: #1': {value: 109.0, rel: 0.05, abs: 0.001}
    'AR = 2.0: #2': {value: 0.0, rel: 0.05, abs: 0.001}
    'AR = 2.0: #4': {value: 1000.0, rel: 0.05, abs: 0.001}
    'AR = 2.0: #7': {value: 0.00397, rel: 0.05, abs: 0.001}

C56:
  verdict: PASS
  reason: 'calibrated reading, CI grid: for the concave wound mixed closes first (113 min against crawling 153 and purse-string 188)'
  decided_by: [eps = 0.2]
  stats:
    'eps = 0.2: #0': {value: 113.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #1': {value: 153.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #2': {value: 188.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #3': {value: 0.0159, rel: 0.05, abs: 0.001}

C57:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: curvature sensing (127 min) is not within one SEM of the mixed mode (113 + 10.2 min) for the concave wound'
  decided_by: [eps = 0.2]
  stats:
    'eps = 0.2: #0': {value: 127.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #1': {value: 113.0, rel: 0.05, abs: 0.001}
    'eps = 0.2: #2': {value: 10.2, rel: 0.05, abs: 0.001}

C58:
  verdict: PASS
  reason: 'calibrated reading, CI grid: purse-string edge speed rises with local curvature (slope a = 10.3 um^2/hr, bootstrap p = 0.001)'
  decided_by: [slope a > 0, v_n(kappa<-0.05) < v_n(kappa>0.05)]
  stats:
    'slope a > 0: a': {value: 10.3, rel: 0.05, abs: 0.001}
    'slope a > 0: b': {value: 1.86, rel: 0.05, abs: 0.001}
    'slope a > 0: p_boot': {value: 0.000999, rel: 0.5, abs: 0.01}
    'slope a > 0: #1': {value: 2.0, rel: 0.05, abs: 0.001}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): n': {value: 94.0, rel: 0.0, abs: 0.0}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): #0': {value: -14.1, rel: 0.05, abs: 0.001}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): #1': {value: 3.49, rel: 0.05, abs: 0.001}
    'v_n(kappa<-0.05) < v_n(kappa>0.05): #3': {value: 31890.0, rel: 0.05, abs: 0.001}

C59:
  verdict: PASS
  reason: 'calibrated reading, CI grid: crawling normal speed barely depends on curvature: |a| IQR(kappa) = 0.54 below 0.2 mean v_n (0.78 um/hr)'
  decided_by: [no curvature dependence]
  stats:
    'no curvature dependence: a': {value: -0.803, rel: 0.05, abs: 0.001}
    'no curvature dependence: p_boot(two-sided)': {value: 0.00999, rel: 0.5, abs: 0.01}
    'no curvature dependence: |a| IQR': {value: 0.538, rel: 0.05, abs: 0.001}
    'no curvature dependence: mean v_n': {value: 0.776, rel: 0.05, abs: 0.001}
    'no curvature dependence: #3': {value: 0.2, rel: 0.05, abs: 0.001}

C64:
  verdict: PASS
  reason: 'calibrated reading, CI grid: the purse-string theta density peaks at 0, unimodal, 9 % of samples beyond 3 pi/4'
  decided_by: [mode bin at 0, unimodal, '|theta| > 3pi/4 < 0.1']
  stats:
    'mode bin at 0: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'unimodal: #0': {value: 0.0, rel: 0.05, abs: 0.001}
    'unimodal: #1': {value: 0.5, rel: 0.05, abs: 0.001}
    '|theta| > 3pi/4 < 0.1: #0': {value: 0.0902, rel: 0.05, abs: 0.001}

C65:
  verdict: PASS
  reason: 'calibrated reading, CI grid: crawling''s theta spread exceeds the purse-string''s (circular variance 0.61 against 0.49) with the secondary peak
    at pi'
  decided_by: [circvar C > PS, secondary peak at pi]
  stats:
    'circvar C > PS: p_boot': {value: 0.000999, rel: 0.5, abs: 0.01}
    'circvar C > PS: #0': {value: 0.605, rel: 0.05, abs: 0.001}
    'circvar C > PS: #1': {value: 0.488, rel: 0.05, abs: 0.001}
    'secondary peak at pi: #0': {value: 0.111, rel: 0.05, abs: 0.001}
    'secondary peak at pi: #1': {value: 157.5, rel: 0.05, abs: 0.001}
    'secondary peak at pi: #2': {value: 0.0712, rel: 0.05, abs: 0.001}
    'secondary peak at pi: #3': {value: 112.5, rel: 0.05, abs: 0.001}

C66:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: guidance rises with k_p at both p0 and from crawling to mixed, but not from mixed to purse-string (median 0.802
    against 0.791, p = 0.66)'
  decided_by: [G(4) < G(1e+03)]
  stats:
    'G(4) < G(1e+03): median 4': {value: 0.803, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): 1e+03': {value: 0.788, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): p': {value: 0.655, rel: 0.5, abs: 0.01}
    'G(4) < G(1e+03): n': {value: 5.0, rel: 0.0, abs: 0.0}
    'G(4) < G(1e+03): #0': {value: 4.0, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): #2': {value: 1000.0, rel: 0.05, abs: 0.001}
    'G(4) < G(1e+03): #6': {value: 5.0, rel: 0.05, abs: 0.001}

C67:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: guidance does not fall with p0 between 3.6 and 4.2 at k_p = 0 or 1000 (rho = 0.52 at both > 0); it does at k_p
    = 4 (rho = -0.66, p = 0.037)'
  decided_by: [k_p = 0, k_p = 1e+03]
  stats:
    'k_p = 0: rho': {value: 0.522, rel: 0.05, abs: 0.001}
    'k_p = 0: p': {value: 0.122, rel: 0.5, abs: 0.01}
    'k_p = 0: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 1e+03: rho': {value: 0.522, rel: 0.05, abs: 0.001}
    'k_p = 1e+03: p': {value: 0.122, rel: 0.5, abs: 0.01}
    'k_p = 1e+03: n': {value: 10.0, rel: 0.0, abs: 0.0}

C68:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: the T1 rate does not rise significantly with p0 between 3.6 and 4.2 in any mode (p 0.07-0.77, 5 replicates)'
  decided_by: [k_p = 0, k_p = 4, k_p = 1e+03]
  stats:
    'k_p = 0: rho': {value: 0.104, rel: 0.05, abs: 0.001}
    'k_p = 0: p': {value: 0.774, rel: 0.5, abs: 0.01}
    'k_p = 0: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 4: rho': {value: 0.592, rel: 0.05, abs: 0.001}
    'k_p = 4: p': {value: 0.0715, rel: 0.5, abs: 0.01}
    'k_p = 4: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'k_p = 1e+03: rho': {value: 0.104, rel: 0.05, abs: 0.001}
    'k_p = 1e+03: p': {value: 0.774, rel: 0.5, abs: 0.01}
    'k_p = 1e+03: n': {value: 10.0, rel: 0.0, abs: 0.0}

C69:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: the T1 rate peaks at k_p = 4, not at crawling, at both p0; at p0 = 4.2 purse-string is not the lowest and not significantly
    below crawling (MW p = 0.58)'
  decided_by: [p0 = 4.2]
  stats:
    'p0 = 4.2: argmax k_p': {value: 4.0, rel: 0.05, abs: 0.001}
    'p0 = 4.2: 0/4': {value: 0.579, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #1': {value: 7.34, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #2': {value: 16.3, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #3': {value: 7.34, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #4': {value: 1000.0, rel: 0.05, abs: 0.001}

C70:
  verdict: PASS
  reason: 'calibrated reading, CI grid: the argmax of the T1 rate and the argmin of t_c over k_p agree (k_p = 4) at both p0'
  decided_by: [p0 values agreeing]
  stats:
    'p0 values agreeing: p0': {value: 3.6, rel: 0.05, abs: 0.001}
    'p0 values agreeing: T1 k_p': {value: 4.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: t_c k_p': {value: 4.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: p0 #2': {value: 4.2, rel: 0.05, abs: 0.001}
    'p0 values agreeing: #0': {value: 2.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: #1': {value: 2.0, rel: 0.05, abs: 0.001}
    'p0 values agreeing: #2': {value: 2.0, rel: 0.05, abs: 0.001}

C71:
  verdict: PASS
  reason: 'calibrated reading, CI grid: mixed (k_p = 4) is the optimum at p0 = 3.6 and 4.2 (MW p = 0.004 against both pure modes)'
  decided_by: [p0 = 3.6, p0 = 4.2, 'rho(t_c, p0) k_p = 0', 'rho(t_c, p0) k_p = 4', 'rho(t_c, p0) k_p = 1e+03']
  stats:
    'p0 = 3.6: k_p*': {value: 4.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: t(0)': {value: 151.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: t(1000)': {value: 172.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: MW p': {value: 0.00794, rel: 0.5, abs: 0.01}
    'p0 = 3.6: #1': {value: 105.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: #2': {value: 0.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: #4': {value: 1000.0, rel: 0.05, abs: 0.001}
    'p0 = 3.6: #7': {value: 0.00397, rel: 0.05, abs: 0.001}
    'p0 = 4.2: k_p*': {value: 4.0, rel: 0.05, abs: 0.001}
    'p0 = 4.2: t(0)': {value: 96.9, rel: 0.05, abs: 0.001}
    'p0 = 4.2: t(1000)': {value: 96.2, rel: 0.05, abs: 0.001}
    'p0 = 4.2: MW p': {value: 0.00397, rel: 0.5, abs: 0.01}
    'p0 = 4.2: #1': {value: 58.2, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #2': {value: 0.0, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #4': {value: 1000.0, rel: 0.05, abs: 0.001}
    'p0 = 4.2: #7': {value: 0.00397, rel: 0.05, abs: 0.001}
    'rho(t_c, p0) k_p = 0: rho': {value: -0.87, rel: 0.05, abs: 0.001}
    'rho(t_c, p0) k_p = 0: p': {value: 0.00105, rel: 0.5, abs: 0.01}
    'rho(t_c, p0) k_p = 0: n': {value: 10.0, rel: 0.0, abs: 0.0}
    'rho(t_c, p0) k_p = 4: rho': {value: -0.87, rel: 0.05, abs: 0.001}
    'rho(t_c, p0) k_p = 4: p': {value: 0.00105, rel: 0.5, abs: 0.01}
    'rho(t_c, p0) k_p = 4: n': {value: 10.0, rel: 0.0, abs: 0.0}

C77:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: switching T1s off raises the mean tissue energy (by 283) but in only 3 of 5 pairs (Wilcoxon p = 0.22 > 0.05 with
    5 pairs)'
  decided_by: [E_tissue off > on]
  stats:
    'E_tissue off > on: Wilcoxon p': {value: 0.219, rel: 0.5, abs: 0.01}
    'E_tissue off > on: #0': {value: 283.0, rel: 0.05, abs: 0.001}
    'E_tissue off > on: #1': {value: 3.0, rel: 0.05, abs: 0.001}
    'E_tissue off > on: #2': {value: 5.0, rel: 0.05, abs: 0.001}
    'E_tissue off > on: #3': {value: 0.0, rel: 0.05, abs: 0.001}

C79:
  verdict: PASS
  reason: 'calibrated reading, CI grid: T1s on close faster than T1s off (116 against 240 min, censored, p = 0.004)'
  decided_by: [t_c(on) < t_c(off)]
  stats:
    't_c(on) < t_c(off): median on': {value: 116.0, rel: 0.05, abs: 0.001}
    't_c(on) < t_c(off): off': {value: 240.0, rel: 0.05, abs: 0.001}
    't_c(on) < t_c(off): p': {value: 0.00375, rel: 0.5, abs: 0.01}
    't_c(on) < t_c(off): n': {value: 5.0, rel: 0.0, abs: 0.0}
    't_c(on) < t_c(off): #4': {value: 5.0, rel: 0.05, abs: 0.001}

C81:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: pooled over the CI sweeps rho(<SE>, t_c) = -0.05 (p = 0.63): the sweeps'' signs differ (the radius sweep positive,
    the others negative)'
  decided_by: ['pooled rho < 0, p < 0.001']
  stats:
    'pooled rho < 0, p < 0.001: rho': {value: -0.0502, rel: 0.05, abs: 0.001}
    'pooled rho < 0, p < 0.001: p': {value: 0.629, rel: 0.5, abs: 0.01}

C82:
  verdict: FAIL
  reason: 'calibrated reading, CI grid: the mixed mode is the optimum in 7 of 9 CI cells; it fails at E_s = 16 kPa (C31) and AR = 2 (C52)'
  decided_by: [pass fraction >= 0.9]
  stats:
    'pass fraction >= 0.9: C31 E_s': {value: 16.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: C52 AR': {value: 2.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #0': {value: 7.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #1': {value: 9.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #2': {value: 9.0, rel: 0.05, abs: 0.001}
    'pass fraction >= 0.9: #3': {value: 0.778, rel: 0.05, abs: 0.001}
