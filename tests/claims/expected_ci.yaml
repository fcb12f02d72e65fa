# Expected verdicts of the tier-1 claims on the CI grid (config/config.yaml scales/ci: k_p in
# {0, 4, 1000}, 2 values per other swept key, 5 replicates, t_max = 120 min), asserted one test per
# claim by tests/claims/test_ci_verdicts.py. The ONE place to update when the model changes on
# purpose (e.g. the purse-string calibration): re-run `pytest tests/claims`, read
# results/report/claims.csv of the run, and write the new verdict with its reason.
#
# Decided from the CI-scale run of the model at the time of writing (simulator of the working tree
# after commit bec5fd7, literal paper parameters): no wound closes within 120 min in any mode
# (the default crawling wound closes at ~223 min, k_p = 4 and 1000 not within 6 hr), so every
# closure-time claim compares runs censored at t_max and FAILs; a paper-scale run was not
# available to decide them. Numbers below are the measured ones.

C01: {verdict: FAIL, reason: "model does not reproduce it: all 15 runs censored at 120 min (mixed not faster; MW p = 1)"}
C02: {verdict: FAIL, reason: "model does not reproduce it: median t_c(k_p = 4) >= 120 min (5 of 5 censored), outside [45, 120]"}
C03: {verdict: FAIL, reason: "model does not reproduce it with the paper's f_p = 2 uN: an isolated crawling cell moves at about 3.1 um/hr (seeds of rule calibration), outside [10, 20]; f_p = 7.75 uN would give 14.6 um/hr (docs/model.md, Calibration)"}
C04: {verdict: PASS, reason: "coverage 0 at k_p = 0, 1 at k_p = 1000, Spearman rho(k_p, coverage) ~0.96 at 5-40 min, monotone at k_p = 4 (the CI grid has only k_p = 0, 4, 1000; at paper scale, 8 k_p values x 5 replicates, it FAILs: the replicate-mean coverage dips by 0.06 between k_p = 0.5 and 1, above the 0.05 allowed; session 3)"}
C16: {verdict: FAIL, reason: "model does not reproduce it: edge T_r stays outward at k_p = 4 (early +50 Pa, late +233 Pa in [0.6, 0.95] t_end)"}
C17: {verdict: PASS, reason: "crawling edge T_r > 0 in 99 % of frames; band 10-30 um mean -13 Pa (3 of 5 replicates < 0: fragile)"}
C18: {verdict: FAIL, reason: "model does not reproduce it: PS edge T_r points outward in 99 % of frames (its magnitude does grow as A falls: rho < 0 in 5 of 5)"}
C28: {verdict: FAIL, reason: "PS never closes within 120 min at E_s = 4 or 16: t_c constant, no stiffness trend"}
C29: {verdict: FAIL, reason: "r_C undefined (all censored, counted as 0) and r_PS undefined, so |r_C| < r_PS fails"}
C31: {verdict: FAIL, reason: "all censored: equal means, argmin at k_p = 0, no intermediate optimum"}
C34: {verdict: FAIL, reason: "t_c constant (all censored): no t_c-<SE> relation"}
C35: {verdict: NOT RUN, reason: "mu_eff undefined for PS: the PS edge never moves faster than 1 um/hr (mu_eff_n_frames = 0)"}
C36: {verdict: NOT RUN, reason: "as C35: mu_eff(PS) undefined"}
C44: {verdict: FAIL, reason: "all censored at 120 min under both adhesion models at E_s = 4 kPa: M not faster"}
C46: {verdict: FAIL, reason: "R = 10 and 15 um both censored at 120 min: t_c constant, no radius trend"}
C47: {verdict: FAIL, reason: "all censored: k_p* = 0 at both radii"}
C51: {verdict: FAIL, reason: "AR = 1 and 2 both censored at 120 min: no aspect-ratio trend"}
C52: {verdict: FAIL, reason: "all censored: no intermediate optimum at AR = 1 or 2"}
C56: {verdict: FAIL, reason: "concave shape eps = 0.2: all modes censored at 120 min, M not faster"}
C57: {verdict: NOT RUN, reason: "every CS and M run censored: the non-inferiority comparison is vacuous"}
C58: {verdict: PASS, reason: "PS edge speed rises with curvature: pooled slope a = 6.2 um^2/hr, bootstrap p = 0.001 (speeds < 1 um/hr)"}
C59: {verdict: FAIL, reason: "crawling v_n depends on curvature: a = -1.5 um^2/hr, p = 0.002, |a| IQR(kappa) 0.71 > 0.2 mean v_n = 0.65 um/hr"}
C64: {verdict: FAIL, reason: "PS theta density peaks at 180 deg with other maxima at 0 and 90 deg; 29 % of samples with |theta| > 3 pi/4"}
C65: {verdict: FAIL, reason: "circular variance of theta lower for crawling (0.76) than PS (0.94)"}
C66: {verdict: FAIL, reason: "guidance falls with k_p (rho -0.89 and -0.95 at p0 = 3.6, 4.2)"}
C67: {verdict: FAIL, reason: "guidance does not fall with p0 between 3.6 and 4.2 (rho >= 0 at every k_p)"}
C68: {verdict: FAIL, reason: "T1 rate not increasing with p0 between 3.6 and 4.2 (|rho| < 0.3, p > 0.4)"}
C69: {verdict: FAIL, reason: "T1 rate highest at k_p = 1000 (88 and 30 /hr against 5-7 /hr)"}
C70: {verdict: FAIL, reason: "argmax T1 at k_p = 1000, argmin t_c at k_p = 0 (all censored)"}
C71: {verdict: FAIL, reason: "all censored: no intermediate optimum at p0 = 3.6 or 4.2, no p0 trend"}
C77: {verdict: PASS, reason: "tissue energy higher with T1 off in 5 of 5 paired seeds (Wilcoxon p = 0.031)"}
C79: {verdict: FAIL, reason: "T1 on and off both censored at 120 min: no slow-down shown"}
C81: {verdict: FAIL, reason: "t_c constant over every pooled run (all censored): no <SE>-t_c relation"}
C82: {verdict: FAIL, reason: "0 of 9 meta-check cells pass (all censored)"}
