"""The claim checks on synthetic summaries (no simulation): a world with the paper's effects
planted gives PASS, the reversed world FAIL, missing figures or observables NOT RUN with the
reason; the report writer; determinism; sensitivity variants."""
import csv
import math

import numpy as np
import pytest

from woundheal import claims
from woundheal.claims import FAIL, NOT_RUN, PASS

from .synthetic import make_sweep, paper_world

#: claims whose effect the synthetic world plants (PASS) and reverses (FAIL)
PLANTED = ["C01", "C02", "C16", "C17", "C18", "C28", "C31", "C35", "C44", "C52", "C56", "C57", "C58",
           "C66", "C67", "C68", "C69", "C70", "C71", "C77", "C82",
           "C03", "C13", "C14", "C15", "C27"]
#: planted in both worlds (the reversal keeps them)
BOTH = ["C04", "C46", "C51", "C59", "C64", "C65", "C79"]


@pytest.fixture(scope="module")
def world():
    return {r.id: r for r in claims.evaluate(paper_world()) if not r.variant}


@pytest.fixture(scope="module")
def flipped_rows():
    return claims.evaluate(paper_world(flip=True))


@pytest.fixture(scope="module")
def flipped(flipped_rows):
    return {r.id: r for r in flipped_rows if not r.variant}


def test_every_claim_has_a_check():
    ids = list(claims.META)
    assert ids == [f"C{i:02d}" for i in range(1, 88)]
    assert set(claims.REGISTRY) == set(ids)


def test_no_check_raises(world, flipped):
    for rows in (world, flipped):
        bad = {cid: r.note for cid, r in rows.items() if "check raised" in r.note}
        assert not bad, bad


@pytest.mark.parametrize("cid", PLANTED + BOTH)
def test_planted_effect_passes(world, cid):
    r = world[cid]
    assert r.verdict == PASS, (r.statistic, r.note)
    assert r.statistic


@pytest.mark.parametrize("cid", PLANTED)
def test_reversed_effect_fails(flipped, cid):
    r = flipped[cid]
    assert r.verdict == FAIL, (r.statistic, r.note)
    assert "FAIL" in r.statistic  # the failing sub-test is named with its numbers


def test_nothing_built_is_not_run():
    rows = claims.evaluate({})
    assert len(rows) == 87
    runs = {r.id: r for r in rows}
    # only the formula / arithmetic checks need no simulation
    assert {c for c, r in runs.items() if r.verdict != NOT_RUN} <= {"C12", "C39"}
    assert "fig1 not built" in runs["C01"].note
    assert "s10 not built" in runs["C79"].note


def test_missing_observable_is_not_run_with_its_name():
    d = paper_world()
    d["fig1"]["G"] = d["fig1"]["G"].drop_vars("closure_time_capped")
    r = claims.evaluate_one("C01", d)
    assert r.verdict == NOT_RUN and "closure_time_capped" in r.note
    d["s2"]["AD"]["edge_traction_area_rho"] = d["s2"]["AD"]["edge_traction_area_rho"] * np.nan
    d["s2"]["AD"]["edge_traction_area_rho"].attrs["missing"] = "substrate displacements not recorded"
    r = claims.evaluate_one("C18", d)
    assert r.verdict == NOT_RUN and "substrate displacements not recorded" in r.note


def test_one_value_grid_is_not_run():
    d = paper_world()
    d["fig3"]["AB"] = d["fig3"]["AB"].isel(E_s=[0])
    r = claims.evaluate_one("C28", d)
    assert r.verdict == NOT_RUN and "E_s" in r.note


def test_scale_with_too_few_replicates_is_not_run_c01():
    """The spec's test needs >= 5 replicates per mode: a scale that runs 4 cannot decide it."""
    d = paper_world()
    d["fig1"]["G"] = d["fig1"]["G"].isel(replicate=slice(0, 4))
    r = claims.evaluate_one("C01", d)
    assert r.verdict == NOT_RUN and "< 5" in r.statistic and "this scale runs 4 replicates" in r.note


def test_failed_runs_leaving_too_few_replicates_fail_c01():
    """5 replicates run, one failed with a model error: fewer than 5 closure times is the model's FAIL."""
    d = paper_world()
    g = d["fig1"]["G"].isel(replicate=slice(0, 5)).copy(deep=True)
    g["failed"] = g["failed"].astype(float)
    g["failed"][{"replicate": 0}] = 1.0
    g["closure_time_capped"][{"replicate": 0}] = np.nan
    d["fig1"]["G"] = g
    r = claims.evaluate_one("C01", d)
    assert r.verdict == FAIL and "< 5" in r.statistic


def test_censored_median_does_not_pass_c02():
    """Every run censored: the median is only known to exceed t_max. With t_max = 130 min it lies
    outside [45, 120] (a defined FAIL); with t_max = 100 min it could lie inside or outside, so the
    part is NOT RUN, never a PASS."""
    for t_max, want in ((130.0, FAIL), (119.99999999999343, FAIL), (100.0, NOT_RUN)):
        d = {"fig1": {"G": make_sweep("fig1", "G", {"k_p": [0.0, 4.0, 1000.0]}, seed=1)}}
        g = d["fig1"]["G"]
        g["closure_time_capped"][:] = t_max
        g["censored"][:] = 1
        r = claims.evaluate_one("C02", d)
        assert r.verdict == want, (t_max, r.statistic)
        assert f"t_max = {t_max:.3g}" in r.statistic
    assert "only known to exceed t_max" in r.note


def test_deterministic(world):
    """The resampling checks (bootstraps) give the same numbers twice."""
    ids = ["C31", "C58", "C59", "C60", "C65", "C82"]
    again = {r.id: r for r in claims.evaluate(paper_world(), ids=ids)}
    assert [(c, again[c].statistic) for c in ids] == [(c, world[c].statistic) for c in ids]


def test_argmin_intermediate_bootstrap_rejects_noise():
    """Equal closure times at every k_p: no reliable intermediate optimum."""
    rng = np.random.default_rng(0)
    g = make_sweep("fig3", "AB", {"E_s": [4.0], "k_p": [0.0, 4.0, 1000.0]}, seed=3)
    g["closure_time_capped"][:] = 100 + rng.standard_normal(g["closure_time_capped"].shape)
    r = claims.evaluate_one("C31", {"fig3": {"AB": g}})
    assert r.verdict == FAIL


def test_variant_rows():
    d = paper_world()
    d["fig1"]["G__fp_cal"] = make_sweep("fig1", "G", {"k_p": [0.0, 4.0, 1000.0]}, flip=True, n_rep=10, seed=1)
    rows = claims.evaluate(d, ids=["C01", "C02", "C28"])
    c01 = [r for r in rows if r.id == "C01"]
    assert [r.variant for r in c01] == ["", "fp_cal"]
    assert c01[0].verdict == PASS and c01[1].verdict == FAIL
    assert "fig1/G__fp_cal" in c01[1].sweeps
    # claims that do not read fig1/G get no variant row
    assert not [r for r in rows if r.id == "C28" and r.variant]
    assert claims.counts(rows)[1][PASS] + claims.counts(rows)[1][FAIL] == 3   # variants not counted


def test_report_files(tmp_path, flipped_rows):
    rows = flipped_rows
    (tmp_path / "results" / "fig1").mkdir(parents=True)
    (tmp_path / "results" / "fig1" / "fig1.png").write_bytes(b"")
    paths = claims.write_report(rows, tmp_path / "results" / "report", figures_dir=tmp_path / "results")
    with open(paths["csv"]) as fh:
        table = list(csv.DictReader(fh))
    assert [t["id"] for t in table if not t["variant"]] == [f"C{i:02d}" for i in range(1, 88)]
    assert set(table[0]) >= {"id", "panel", "tier", "statement", "statistic", "threshold", "n", "p", "verdict", "note"}
    c01 = next(t for t in table if t["id"] == "C01")
    assert c01["verdict"] == FAIL and "median M = 140" in c01["statistic"] and math.isclose(float(c01["p"]), 1.0)
    page = paths["html"].read_text()
    assert "../fig1/fig1.png" in page and "<h2 id='fig1'>" in page
    assert "fig2: no figure drawn" in page          # no png for fig2 in this tree
    assert "median M = 140" in page                   # a FAIL shows its numbers
    cnt = claims.counts(rows)[1]
    assert f"<tr><td>tier 1</td><td>{cnt[PASS]}</td><td>{cnt[FAIL]}</td><td>{cnt[NOT_RUN]}</td>" in page
    assert not list((tmp_path / "results" / "report").glob("*.tmp-*"))


def test_build_report_reads_what_exists(tmp_path):
    from woundheal.io.netcdf import write_summary

    res = tmp_path / "results"
    write_summary({"G": make_sweep("fig1", "G", {"k_p": [0.0, 4.0, 1000.0]}, n_rep=10, seed=1)},
                  res / "fig1" / "summary.nc")
    rows = claims.build_report(res)
    by = {r.id: r for r in rows}
    assert by["C01"].verdict == PASS
    assert by["C28"].verdict == NOT_RUN and "fig3 not built" in by["C28"].note
    assert (res / "report" / "claims.csv").exists() and (res / "report" / "index.html").exists()


def test_levels_whose_runs_all_failed_are_dropped_and_named():
    """A v0 level where the model failed in every run (failed = 1, NaN closure time) leaves the
    trend to the other levels and is named in the note, instead of stopping the claim."""
    d = paper_world()
    a = make_sweep("s8", "AB", {"v0": [0.0, 5.0, 10.0, 30.0], "k_p": [0.0, 4.0, 1000.0]}, seed=20)
    c = make_sweep("s8", "CD", {"p0": [3.0, 3.6], "v0": [0.0, 5.0, 10.0, 30.0]}, seed=21)
    for g in (a, c):
        dead = g["v0"] == 30.0
        g["failed"] = g["failed"].where(~dead, 1)
        for name in ("closure_time", "closure_time_capped"):
            g[name] = g[name].where(~dead)
    d["s8"] = {"AB": a, "CD": c}
    r = claims.evaluate_one("C74", d)
    # the planted effect (t_c falls with v0) still decides on the remaining levels
    assert r.verdict == PASS and "v0 = 30 dropped" in r.note, (r.statistic, r.note)
    assert "n = 15" in r.statistic      # 3 levels x 5 replicates: the failed level is not pooled
    r75 = claims.evaluate_one("C75", d)
    assert r75.verdict != NOT_RUN and "v0 = 30.0 (not scored)" in r75.statistic


def test_scores_column_is_machine_readable(tmp_path, flipped_rows):
    """claims.csv's last column ``scores`` is JSON of the scored sub-tests with their numbers, so
    the CI table can pin statistics (tests/claims/expected_ci.yaml) without parsing the text."""
    import json

    paths = claims.write_report(flipped_rows, tmp_path / "report")
    with open(paths["csv"]) as fh:
        table = {t["id"]: t for t in csv.DictReader(fh) if not t["variant"]}
    c01 = json.loads(table["C01"]["scores"])
    assert [q["name"] for q in c01["parts"]] == ["t_c(M) < t_c(C)", "t_c(M) < t_c(PS)"]
    assert [q["ok"] for q in c01["parts"]] == [False, False]
    v = c01["parts"][0]["values"]
    assert v["median M"] == pytest.approx(140, rel=0.05) and v["p"] == pytest.approx(1.0) and v["n"] == 10
    assert c01["p"] == pytest.approx(float(table["C01"]["p"]), rel=1e-3)   # the CSV p has 3 digits
    c40 = json.loads(table["C40"]["scores"])          # raised NotRun: no parts, the reason
    assert c40["parts"] == [] and "not in the summaries" in c40["reason"]
    c28 = json.loads(table["C28"]["scores"])
    assert all(isinstance(x, float) or x == "nan" for q in c28["parts"] for x in q["numbers"])


def test_selection_cache_changes_no_verdict(world, monkeypatch):
    """The report's selection cache (claims._core.selection_cache) only saves time: every row of
    the synthetic world is the same without it."""
    import contextlib

    import woundheal.claims._core as core

    monkeypatch.setattr(core, "selection_cache", contextlib.nullcontext)
    plain = {r.id: r for r in claims.evaluate(paper_world()) if not r.variant}
    assert plain.keys() == world.keys()
    for cid, r in world.items():
        assert (r.verdict, r.statistic, r.note, r.n) == (plain[cid].verdict, plain[cid].statistic,
                                                         plain[cid].note, plain[cid].n), cid


def test_selection_cache_is_keyed_on_the_object():
    """Inside the block the same selection of the same object is one object; a different object
    (even one that reuses a freed object's id) gets its own selection; outside, nothing is kept."""
    import xarray as xr

    from woundheal.claims._core import selection_cache
    from woundheal.claims._data import sel

    a = xr.Dataset(dict(v=("k_p", [1.0, 2.0])), coords=dict(k_p=[0.0, 4.0]))
    b = xr.Dataset(dict(v=("k_p", [3.0, 5.0])), coords=dict(k_p=[0.0, 4.0]))
    with selection_cache():
        assert sel(a, k_p=4) is sel(a, k_p=4.0)
        assert float(sel(b, k_p=4)["v"]) == 5.0
        for _ in range(3):  # temporaries whose ids CPython is likely to reuse
            assert float(sel(a.copy(deep=True) * 0 + 7, k_p=4)["v"]) == 7.0
    assert sel(a, k_p=4) is not sel(a, k_p=4)
