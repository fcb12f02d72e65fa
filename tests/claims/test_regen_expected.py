"""tests/claims/regen_expected.py and the pins test_ci_verdicts.py checks (tests/claims/ci_pins.py),
on a report of synthetic summaries (fast; the CI run itself is test_ci_verdicts.py)."""
import copy
import csv

import pytest
import yaml

from woundheal import claims

from . import ci_pins
from .regen_expected import TODO, regenerate
from .synthetic import paper_world


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """A run directory whose results/report/claims.csv is the reversed synthetic world's report."""
    wd = tmp_path_factory.mktemp("run")
    claims.write_report(claims.evaluate(paper_world(flip=True), variants=False), wd / "results" / "report")
    with open(wd / "results" / "report" / "claims.csv") as fh:
        rows = {r["id"]: r for r in csv.DictReader(fh) if not r["variant"]}
    return wd, rows


def check(e, row):
    """What test_ci_verdicts.test_tier1_verdict asserts, as a list of failures."""
    bad = []
    sc = ci_pins.scores(row)
    if row["verdict"] != e["verdict"]:
        bad.append("verdict")
    if ci_pins.decided_by(sc, row["verdict"]) != e["decided_by"]:
        bad.append("decided_by")
    for key, pin in e["stats"].items():
        now = ci_pins.value_of(sc, key)
        if now is None or not ci_pins.close(now, pin):
            bad.append(key)
    if "note" in e and not row["note"].startswith(e["note"]):
        bad.append("note")
    return bad


def test_regenerated_table_pins_its_own_run(run, tmp_path):
    wd, rows = run
    old = tmp_path / "expected.yaml"
    old.write_text("# header kept\n# second line\n\nC01: {verdict: FAIL, reason: hand-written C01}\n"
                   "C02: {verdict: PASS, reason: hand-written C02}\n")
    text, changes = regenerate(wd, old)
    assert text.startswith("# header kept\n# second line\n")
    table = yaml.safe_load(text)
    tier1 = sorted(c for c, m in claims.META.items() if m["tier"] == 1)
    assert sorted(table) == tier1
    assert table["C01"]["reason"] == "hand-written C01"               # same verdict: reason kept
    assert table["C02"]["reason"].startswith(f"{TODO} (was PASS, now FAIL)")   # changed: marked
    assert "C02: PASS -> FAIL" in changes
    assert table["C01"]["decided_by"] == ["t_c(M) < t_c(C)", "t_c(M) < t_c(PS)"]
    assert table["C01"]["stats"]["t_c(M) < t_c(C): p"]["value"] == pytest.approx(1.0)
    assert table["C01"]["stats"]["t_c(M) < t_c(C): n"] == {"value": 10.0, "rel": 0.0, "abs": 0.0}
    for cid in tier1:
        assert check(table[cid], rows[cid]) == [], cid
    # a number moved beyond its tolerance, or another deciding sub-test, is caught
    e = copy.deepcopy(table["C01"])
    e["stats"]["t_c(M) < t_c(C): median M"]["value"] *= 1.2
    assert check(e, rows["C01"]) == ["t_c(M) < t_c(C): median M"]
    e = copy.deepcopy(table["C01"])
    e["decided_by"] = ["t_c(M) < t_c(C)"]
    assert check(e, rows["C01"]) == ["decided_by"]


def test_not_run_rows_pin_their_reason(tmp_path):
    """Nothing built: every tier-1 claim (bar none) is NOT RUN by a raised NotRun, so the start of
    its reason is pinned; a different reason fails."""
    claims.write_report(claims.evaluate({}, variants=False), tmp_path / "results" / "report")
    with open(tmp_path / "results" / "report" / "claims.csv") as fh:
        rows = {r["id"]: r for r in csv.DictReader(fh) if not r["variant"]}
    p = tmp_path / "e.yaml"
    p.write_text("")
    table = yaml.safe_load(regenerate(tmp_path, p)[0])
    assert all(e["verdict"] == claims.NOT_RUN and e["decided_by"] == [] for e in table.values())
    assert table["C01"]["note"].startswith("fig1 not built")
    assert all(check(table[c], rows[c]) == [] for c in table)
    assert check(dict(table["C01"], note="fig2 not built"), rows["C01"]) == ["note"]
