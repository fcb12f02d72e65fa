"""The report names its scale and what it means, and carries each claim's spec test in the row."""
from pathlib import Path

import pytest

from woundheal.claims import spec_tests
from woundheal.claims.catalogue import CATALOGUE
from woundheal.claims.report import scale_note, to_html
from woundheal.claims._core import evaluate

SPEC = Path(__file__).resolve().parents[2].parent / "shared" / "spec" / "paper-spec.md"


def test_every_claim_has_its_spec_test_in_the_package():
    for cid, *_ in CATALOGUE:
        assert spec_tests.test_text(cid).lstrip().startswith("- "), cid


@pytest.mark.skipif(not SPEC.exists(), reason=f"{SPEC} not beside the clone")
def test_shipped_tests_match_the_spec():
    assert spec_tests.extract(SPEC.read_text(encoding="utf-8")) == spec_tests._tests()


def test_reduced_scale_says_it_is_not_the_replication():
    note = scale_note("quick", {"held": {"t_max": 10.0}, "max_replicates": 2, "thin": 3})
    assert "t_max = 10 min" in note and "at most 2 replicate" in note
    assert "not the replication" in note and "NOT RUN" in note


def test_paper_scale_note():
    assert "replication's verdicts" in scale_note("paper")
    assert scale_note(None) == ""


def test_report_headline_and_rows():
    rows = evaluate({}, ids=["C01", "C16"])
    page = to_html(rows, scale="tiny", scale_spec={"held": {"t_max": 3.0}})
    assert "Scale tiny: a reduced run (runs stop at t_max = 3 min)" in page
    assert "paper-spec.md" not in page
    assert page.count("<summary>spec's test</summary>") == 2
    assert "<b>Test:</b> Let T̄_r,edge(t)" in page
