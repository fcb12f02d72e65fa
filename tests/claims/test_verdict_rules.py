"""The verdict rules of docs/claims.md ("How a check works") on synthetic summaries:

- a sub-test whose statistic is undefined because every run it compares was censored is NOT RUN
  with that reason: it never PASSes by default (insensitivity and non-inferiority claims) and never
  FAILs by default (a tie at t_max is no evidence of "no trend");
- one undefined cell (e.g. mu_eff at one stiffness) leaves its own sub-test n/a, and a defined FAIL
  elsewhere still makes the claim FAIL;
- "k of n" rules count an undefined item as neither a pass nor a removal from n.
"""
import re

import numpy as np
import pytest

from woundheal import claims
from woundheal.claims import FAIL, NOT_RUN, PASS

from .synthetic import T_MAX, make_sweep, paper_world


def censor(ds, where=None):
    """Every run of ``ds`` (or of the cells where ``where`` is True) censored at T_MAX."""
    ds = ds.copy(deep=True)
    m = True if where is None else where
    ds["closure_time_capped"] = ds["closure_time_capped"].where(~m if where is not None else False, T_MAX)
    ds["closure_time"] = ds["closure_time"].where(~m if where is not None else False)
    ds["censored"] = ds["censored"].where(~m if where is not None else False, 1)
    return ds


def censor_world(d):
    return {f: {n: (censor(g) if "closure_time_capped" in g else g) for n, g in sw.items()} for f, sw in d.items()}


@pytest.fixture(scope="module")
def censored_rows():
    return {r.id: r for r in claims.evaluate(censor_world(paper_world()), variants=False)}


#: every claim whose scored statistic is a function of closure times only
TC_CLAIMS = ["C01", "C07", "C08", "C28", "C29", "C30", "C31", "C32", "C34", "C41", "C42", "C43", "C44", "C46",
             "C47", "C48", "C49", "C51", "C52", "C53", "C56", "C57", "C70", "C71", "C79", "C81", "C82"]


@pytest.mark.parametrize("cid", TC_CLAIMS)
def test_every_run_censored_is_not_run(censored_rows, cid):
    """No run closed: neither a PASS (C08, C29, C30, C48, C57 used to pass here) nor a FAIL."""
    r = censored_rows[cid]
    assert r.verdict == NOT_RUN, (r.statistic, r.note)
    assert "censored" in r.note, r.note


def test_every_run_censored_c02_is_a_defined_fail(censored_rows):
    """C02 is the exception: every run censored at t_max = 360 >= 120 min puts the median outside
    [45, 120] min, a measured FAIL."""
    assert censored_rows["C02"].verdict == FAIL


def test_partial_censoring_is_evaluated():
    """One side censored, the other closed: the comparison is defined (censored count as t_max)."""
    d = paper_world()
    g = d["s10"]["AF"]
    off = g["t1"] == False   # noqa: E712 - xarray element-wise
    assert int(g["censored"].sel(t1=False).sum()) == 5 and int(g["censored"].sel(t1=True).sum()) == 0
    r = claims.evaluate_one("C79", d)       # T1 off never closes, T1 on does: a measured PASS
    assert r.verdict == PASS and "5 of 10 runs censored" in r.note, (r.statistic, r.note)
    g = censor(g, ~off)                      # now T1 on never closes and T1 off closes at 100 min
    for name in ("closure_time_capped", "closure_time"):
        g[name] = g[name].where(~off, 100.0)
    g["censored"] = g["censored"].where(~off, 0)
    d["s10"]["AF"] = g
    r = claims.evaluate_one("C79", d)
    assert r.verdict == FAIL and "p = 0.999" in r.statistic, r.statistic


def test_c29_crawling_never_closing_is_not_insensitive():
    """PS closes (its r is defined) but every crawling run is censored: C29 used to PASS
    (r_C read as 0, "not significant"); now NOT RUN naming the crawling runs."""
    d = paper_world()
    g = d["fig3"]["AB"]
    d["fig3"]["AB"] = censor(g, g["k_p"] == 0.0)
    r = claims.evaluate_one("C29", d)
    assert r.verdict == NOT_RUN and "every C run censored" in r.note, (r.statistic, r.note)


def test_c08_spread_zero_from_censoring_is_not_run():
    d = paper_world()
    d["s14"]["B"] = censor(d["s14"]["B"])
    r = claims.evaluate_one("C08", d)
    assert r.verdict == NOT_RUN and "spread" in r.note and "did not close" in r.note


def test_c48_censored_radius_is_undefined():
    """Sens(R) of a radius at which nothing closed is a tie (0): not scored as "does not rise"."""
    d = paper_world()
    g = d["fig2"]["AB"]
    d["fig2"]["AB"] = censor(g, g["R"] == 10.0)
    r = claims.evaluate_one("C48", d)
    assert r.verdict == NOT_RUN and "R = 10" in r.note


def _blank_mu(g, es, mode="PS"):
    g = g.copy(deep=True)
    m = (g["E_s"] == es) & (g["mode"] == mode)
    g["mu_eff"] = g["mu_eff"].where(~m)
    g["mu_eff_n_frames"] = (g["mu_eff"] * 0 + 10).where(~m, 0)
    return g


def _wrong_mu(cid):
    """A world in which claim ``cid`` FAILs on defined values: the reversed world for C35 (signs),
    M with the largest |mu_eff| for C36, crawling |mu_eff| falling with E_s for C37."""
    if cid == "C35":
        return paper_world(flip=True)
    d = paper_world()
    g = d["fig3"]["F"].copy(deep=True)
    if cid == "C36":
        g["mu_eff"] = g["mu_eff"].where(g["mode"] != "M", 500.0 + g["replicate"])
    else:
        g["mu_eff"] = g["mu_eff"].where(g["mode"] != "C", -30.0 / g["E_s"] - g["replicate"] * 0.01)
    d["fig3"]["F"] = g
    return d


@pytest.mark.parametrize("cid", ["C35", "C36", "C37"])
def test_one_undefined_mu_does_not_hide_a_fail(cid):
    """Crawling or mixed mu_eff wrong: FAIL, and still FAIL once one PS value is blanked (it used to
    become NOT RUN for the whole claim); the blanked cell is shown as such."""
    d = _wrong_mu(cid)
    assert claims.evaluate_one(cid, d).verdict == FAIL
    d["fig3"]["F"] = _blank_mu(d["fig3"]["F"], 4.0)
    r = claims.evaluate_one(cid, d)
    assert r.verdict == FAIL, (r.statistic, r.note)
    assert {"C35": "PS nan", "C36": "mu_eff undefined for PS", "C37": "PS: (mu_eff undefined for PS"}[cid] in r.statistic


@pytest.mark.parametrize("cid", ["C35", "C37"])
def test_one_undefined_mu_is_not_run_where_the_rest_passes(cid):
    d = paper_world()
    d["fig3"]["F"] = _blank_mu(d["fig3"]["F"], 4.0)
    r = claims.evaluate_one(cid, d)
    assert r.verdict == NOT_RUN and "mu_eff undefined for PS" in r.note, (r.statistic, r.note)


def test_c36_one_undefined_level_of_four_is_not_run():
    """4 of 4 levels needed: with one undefined the other three cannot decide (NOT RUN)."""
    d = paper_world()
    d["fig3"]["F"] = _blank_mu(d["fig3"]["F"], 4.0)
    r = claims.evaluate_one("C36", d)
    assert r.verdict == NOT_RUN and "3 of 4 (need 4; 1 undefined)" in r.statistic, r.statistic


def _cf_with(early, late):
    g = make_sweep("fig1", "CF", {}, seed=3)
    g["edge_traction_r_early"] = ("replicate", np.array(early, float))
    g["edge_traction_r_late"] = ("replicate", np.array(late, float))
    return {"fig1": {"CF": g}}


@pytest.mark.parametrize("early, late, want", [
    ([50, 50, 50, 50, 50], [-50, -50, -50, -50, 50], PASS),         # both signs in 4 of 5
    ([50, 50, 50, 50, -50], [-50, -50, -50, 50, -50], FAIL),        # 4 of 5 each, but both in only 3
    ([50, 50, 50, 50, np.nan], [-50, -50, -50, -50, np.nan], PASS),  # 4 of 5 (n stays 5)
    ([50, 50, 50, np.nan, np.nan], [-50, -50, -50, np.nan, np.nan], NOT_RUN),  # 3 + 2 undefined
    ([50, 50, -50, np.nan, np.nan], [-50, -50, -50, np.nan, np.nan], NOT_RUN),  # 2 + 2 undefined
    ([50, -50, -50, np.nan, np.nan], [-50, -50, -50, np.nan, np.nan], FAIL),   # 1 + 2 < 4
])
def test_c16_both_signs_in_the_same_replicates(early, late, want):
    r = claims.evaluate_one("C16", _cf_with(early, late))
    assert r.verdict == want, r.statistic


def test_c25_missing_initial_area_does_not_shift_replicates():
    """A NaN initial area in replicate 0 skips that replicate (named) instead of pairing replicate
    1's area with replicate 0's series; the radius stays in um."""
    d = paper_world()
    g = d["fig1"]["G"].copy(deep=True)
    ps = g["k_p"] == 1000.0
    g["initial_wound_area"] = g["initial_wound_area"].where(~(ps & (g["replicate"] == 0)))
    d["fig1"]["G"] = g
    r = claims.evaluate_one("C25", d)
    assert r.verdict == PASS and "1 replicate(s) without initial_wound_area skipped" in r.note
    g["initial_wound_area"] = g["initial_wound_area"].where(~ps)
    r = claims.evaluate_one("C25", d)
    assert r.verdict == NOT_RUN and "initial_wound_area" in r.note


def test_c04_intermediate_kp_without_data_is_named():
    """An intermediate k_p whose coverage series is all NaN is named, and leaves the monotonicity
    part undefined (NOT RUN) unless another k_p dips by more than 0.05 (FAIL)."""
    d = paper_world()
    g = d["fig1"]["G_inset"].copy(deep=True)
    g["ts_purse_string_fraction"] = g["ts_purse_string_fraction"].where(g["k_p"] != 2.0)
    d["fig1"]["G_inset"] = g
    r = claims.evaluate_one("C04", d)
    assert r.verdict == NOT_RUN and "k_p=2 (< 2 frames)" in r.statistic, (r.statistic, r.note)
    # a dip of 0.2 at k_p = 8 after 10 min: a defined FAIL that the undefined k_p = 2 cannot hide
    cov = g["ts_purse_string_fraction"]
    g["ts_purse_string_fraction"] = cov.where(~((g["k_p"] == 8.0) & (g["t"] > 10) & (g["t"] < 15)), cov - 0.2)
    r = claims.evaluate_one("C04", d)
    assert r.verdict == FAIL and "no usable series at k_p=2" in r.statistic, r.statistic
    dip = float(re.search(r"k_p=8: ([0-9.]+)", r.statistic).group(1))
    assert dip > 0.05, r.statistic


def test_c04_one_kp_value_is_not_run_not_silent():
    d = paper_world()
    d["fig1"]["G_inset"] = d["fig1"]["G_inset"].sel(k_p=[4.0])
    r = claims.evaluate_one("C04", d)
    assert r.verdict == NOT_RUN and "rho at 5 min" in r.note and "rho undefined" in r.note


def test_a_column_without_data_does_not_hide_a_fail():
    """argmin intermediate: one E_s column with fewer than 2 replicates in a k_p cell is n/a and the
    other, failing, columns still FAIL the claim (it used to raise NOT RUN for the claim)."""
    d = paper_world(flip=True)
    g = d["fig3"]["AB"].copy(deep=True)
    m = (g["E_s"] == 4.0) & (g["k_p"] == 4.0) & (g["replicate"] > 0)
    g["closure_time_capped"] = g["closure_time_capped"].where(~m)
    d["fig3"]["AB"] = g
    r = claims.evaluate_one("C31", d)
    assert r.verdict == FAIL and "fewer than 2 replicates" in r.statistic, r.statistic


def test_c82_censored_cells_stay_in_n():
    """The meta-check's 90 % is of every cell of the built grids: the 4 Fig 3 columns with every
    run censored are undefined, so 17 passing of 21 (19 needed) is NOT RUN, not 17 of 17 = PASS."""
    d = paper_world()
    d["fig3"]["AB"] = censor(d["fig3"]["AB"])
    r = claims.evaluate_one("C82", d)
    assert r.verdict == NOT_RUN and "17 of 21 (need 19; 4 undefined)" in r.statistic, r.statistic


@pytest.mark.parametrize("cid, fig, sweep, name, where", [
    ("C33", "fig3", "AB", "mean_strain_energy", lambda g: g["k_p"] == 4.0),
    ("C69", "fig4", "CDE", "t1_rate", lambda g: g["p0"] == 3.6),
    ("C67", "fig4", "CDE", "guidance", lambda g: g["k_p"] == 4.0),
])
def test_one_level_without_the_observable_does_not_hide_a_fail(cid, fig, sweep, name, where):
    """Reversed world, with one level's observable all NaN: the other levels still FAIL the claim
    (a NotRun raised inside the loop used to make it NOT RUN); the level is shown as n/a."""
    d = paper_world(flip=True)
    if cid == "C33":   # <SE> rising with E_s: the reversed world does not reverse C33
        g = d[fig][sweep].copy(deep=True)
        g[name] = (g[name] * g["E_s"] ** 2).transpose(*g[name].dims)
        d[fig][sweep] = g
    assert claims.evaluate_one(cid, d).verdict == FAIL
    g = d[fig][sweep].copy(deep=True)
    g[name] = g[name].where(~where(g))
    d[fig][sweep] = g
    r = claims.evaluate_one(cid, d)
    assert r.verdict == FAIL and "[n/a]" in r.statistic and name in r.statistic, r.statistic


# ---------------------------------------------------------------- replicate counts that cannot decide
# A test whose smallest attainable p is not below alpha at the scale's replicate count cannot pass
# whatever the model does: it is decided by the scale, so it is NOT RUN with that reason (issue 18).

@pytest.mark.parametrize("na,nb", [(2, 2), (2, 5), (3, 3), (4, 4), (5, 5), (3, 7), (6, 6)])
def test_mw_floor_is_the_exact_p_of_separated_samples(na, nb):
    from scipy import stats
    from woundheal.claims._data import mw_floor
    a, b = np.arange(na, dtype=float), 100.0 + np.arange(nb)
    p = stats.mannwhitneyu(a, b, alternative="less", method="exact").pvalue
    assert mw_floor(na, nb) == pytest.approx(p, rel=1e-12)


@pytest.mark.parametrize("n", [2, 3, 4, 5, 8])
def test_wilcoxon_floor_is_the_exact_p_of_all_positive_pairs(n):
    from scipy import stats
    from woundheal.claims._data import wilcoxon_floor
    d = 1.0 + np.arange(n, dtype=float)
    assert wilcoxon_floor(n) == pytest.approx(stats.wilcoxon(d, alternative="greater").pvalue, rel=1e-12)


@pytest.mark.parametrize("design", [[0, 0, 1, 1], [0, 0, 0, 1, 1, 1], [0, 0, 1, 1, 2, 2], [0, 1, 2, 3], [0, 0, 1, 2]])
def test_spearman_floor_is_the_exact_permutation_floor(design):
    """Enumerate every ordering of untied responses: the floor is the share of orderings whose
    |rho| reaches the largest |rho| possible over the design."""
    import itertools
    from scipy import stats
    from woundheal.claims._data import spearman_floor
    x = np.asarray(design, float)
    rhos = np.array([stats.spearmanr(x, perm).statistic for perm in itertools.permutations(range(len(x)))])
    best = np.abs(rhos).max()
    assert spearman_floor(x) == pytest.approx(np.mean(np.abs(rhos) >= best - 1e-12), rel=1e-9)


def test_tied_responses_do_not_beat_the_floor():
    """2 levels x 2 replicates with tied responses: scipy prints rho = -1, p = 0; no exact test
    can go below 1/3, so the trend is n/a, not a FAIL."""
    from woundheal.claims._data import trend_part
    part = trend_part("x", [3.0, 3.0, 4.2, 4.2], [5.0, 5.0, 1.0, 1.0], +1)
    assert part.ok is None and "cannot decide" in part.why


def _reps(ds, n):
    return ds.isel(replicate=slice(0, n))


@pytest.mark.parametrize("n,want", [(2, NOT_RUN), (3, NOT_RUN), (4, PASS)])
def test_mw_claim_at_small_replicate_counts(n, want):
    """C79 (one-sided MW t_c(on) < t_c(off)): 2 or 3 replicates a side cannot reach p < 0.05; 4 can."""
    d = paper_world()
    d["s10"]["AF"] = _reps(d["s10"]["AF"], n)
    r = claims.evaluate_one("C79", d)
    assert r.verdict == want, r.statistic
    if want == NOT_RUN:
        assert "cannot decide" in r.note and "Mann-Whitney" in r.note


def test_mw_claim_going_the_wrong_way_at_two_replicates_is_not_a_fail():
    """At 2/2 replicates even a reversed difference is no evidence: the test could not have passed."""
    from woundheal.claims._data import mw_part
    part = mw_part("x", np.array([5.0, 6.0]), np.array([1.0, 2.0]))
    assert part.ok is None and "0.167" in part.why


@pytest.mark.parametrize("n,want", [(2, None), (4, None), (5, True)])
def test_paired_rule_at_small_pair_counts(n, want):
    from woundheal.claims._data import paired_part
    lo = np.arange(n, dtype=float)
    part = paired_part("x", lo, lo + 1.0)
    assert part.ok is want
    if want is None:
        assert "cannot decide" in part.why
