"""The tier-1 verdicts on the CI grid (scale=ci), one test per claim, against
``expected_ci.yaml``: the expected verdict of each claim and why, the sub-tests that decide it and
their numbers with tolerances (tests/claims/ci_pins.py), so a check that FAILs for another reason
than the pinned one fails too. A regression names the claim that changed; when the model changes
on purpose (e.g. a calibration of the purse-string), regenerate the table from the run with
``python tests/claims/regen_expected.py <run dir>`` and re-explain the reasons it marks."""
from pathlib import Path

import pytest
import yaml

from woundheal import claims

from . import ci_pins
from .ci_pins import TODO

pytestmark = pytest.mark.slow

EXPECTED = yaml.safe_load((Path(__file__).parent / "expected_ci.yaml").read_text())
TIER1 = sorted(c for c, m in claims.META.items() if m["tier"] == 1)


def test_table_covers_every_tier1_claim():
    assert sorted(EXPECTED) == TIER1
    for cid, e in EXPECTED.items():
        assert e["verdict"] in claims.VERDICTS, cid
        assert e.get("reason"), f"{cid}: say why this verdict is expected"
        assert TODO not in e["reason"], f"{cid}: the verdict changed in a regeneration; re-explain it"
        assert isinstance(e.get("decided_by"), list) and isinstance(e.get("stats"), dict), cid
        for key, pin in e["stats"].items():
            assert {"value", "rel", "abs"} <= set(pin), (cid, key)


@pytest.mark.parametrize("cid", TIER1)
def test_tier1_verdict(ci_run, cid):
    _, rows, _ = ci_run
    row = rows[cid]
    want = EXPECTED[cid]["verdict"]
    assert row["verdict"] == want, (f"{cid}: expected {want} ({EXPECTED[cid]['reason']}), got {row['verdict']}: "
                                    f"{row['statistic']} | {row['note']}")
    assert "check raised" not in row["note"], row["note"]
    e, sc = EXPECTED[cid], ci_pins.scores(row)
    # decided by the same sub-tests (a FAIL for another reason is a regression too) ...
    assert ci_pins.decided_by(sc, row["verdict"]) == e["decided_by"], (cid, row["statistic"], row["note"])
    # ... with the same numbers, within each pin's tolerance
    for key, pin in e["stats"].items():
        now = ci_pins.value_of(sc, key)
        assert now is not None, f"{cid}: pinned statistic {key!r} not in {row['statistic']}"
        assert ci_pins.close(now, pin), f"{cid}: {key} = {now}, pinned {pin} ({e['reason']})"
    if "note" in e:
        assert row["note"].startswith(e["note"]), (cid, row["note"])


def test_report_written(ci_run):
    wd, rows, wall = ci_run
    assert len(rows) == 87
    page = (wd / "results" / "report" / "index.html").read_text()
    assert "<h2>Headline</h2>" in page and "fig1/fig1.png" in page
    print(f"\nCI trend run: {wall / 60:.1f} min; verdicts: "
          + ", ".join(f"{v} {sum(r['verdict'] == v for r in rows.values())}" for v in claims.VERDICTS))


def test_in_snakemake_report(ci_run):
    from .conftest import run_snakemake

    wd, _, _ = ci_run
    run_snakemake(wd, "--config", "scale=ci", "--report", "results/workflow_report.html", "--", "report", timeout=900)
    page = (wd / "results" / "workflow_report.html").read_text(errors="ignore")
    assert "claims.csv" in page and "index.html" in page
