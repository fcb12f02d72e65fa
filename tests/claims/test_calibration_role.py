"""The report marks the claims the calibrated reading was chosen on (they are not evidence) and
says so in its headline; the calibration study scores exactly those."""
import csv
import io

from woundheal import claims
from woundheal.claims.catalogue import CALIBRATION_CLAIMS
from woundheal.claims.report import to_csv, to_html


def test_calibration_claims_are_marked_in_csv_and_html():
    rows = claims.evaluate({})
    table = list(csv.DictReader(io.StringIO(to_csv(rows))))
    roles = {r["id"]: r["role"] for r in table if not r["variant"]}
    assert sorted(c for c, v in roles.items() if v == "calibration") == sorted(CALIBRATION_CLAIMS)
    assert sum(v == "validation" for v in roles.values()) == 87 - len(CALIBRATION_CLAIMS)
    page = to_html(rows)
    assert "Calibration claims are not evidence" in page
    assert page.count("<br><i>used for calibration</i>") == len(CALIBRATION_CLAIMS)
    assert f"The other {87 - len(CALIBRATION_CLAIMS)} claims are validation" in page


def test_the_study_scores_only_the_calibration_claims():
    from woundheal.studies import calibration as calibration_study

    assert calibration_study.ANCHORS == CALIBRATION_CLAIMS == ("C01", "C02", "C03", "C05", "C24", "C25")
