"""C03: an isolated crawling cell with fixed polarity. The calibrated reading's f_p (computed by
the paper's procedure, cached by its inputs) gives about 15 um/hr; the literal reading's 2 uN
gives about 3 um/hr in this implementation (outside 10-20 um/hr)."""
import numpy as np
import pytest

from woundheal import Params
from woundheal.model.calibration import single_cell_speed


@pytest.mark.slow
def test_calibrated_f_p_crawls_at_about_15_um_per_hr():
    p = Params().resolved()
    r = single_cell_speed(p, seed=0)
    assert 13.5 <= r["speed_along"] <= 16.5, (p.f_p, r["speed_along"])
    # motion is along the polarity
    assert r["speed_along"] > 0.95 * r["speed"]


@pytest.mark.slow
def test_paper_f_p_is_below_the_calibration_window():
    """Recorded, not hidden: the literal reading's 2 uN is why f_p is calibrated (docs/model.md)."""
    r = single_cell_speed(Params(reading="literal"), seed=0, duration_min=60.0)
    assert 2.0 < r["speed_along"] < 10.0, r["speed_along"]


def test_calibration_summary_is_the_methods_pseudo_figure_c03_reads(tmp_path):
    from woundheal import claims
    from woundheal.studies.calibration import calibration_summary
    from woundheal.io.netcdf import read_summary

    out = tmp_path / "methods" / "summary.nc"
    calibration_summary([11, 12], duration_min=20.0, out=out)
    back = read_summary(out)
    assert set(back) == {"single_cell", "single_cell__literal"}
    ds = back["single_cell"]
    assert ds["single_cell_speed"].attrs["units"] == "um hr-1"
    assert ds.sizes["replicate"] == 2 and list(ds["seed"].values) == [11, 12]
    assert np.all((ds["single_cell_speed"].values > 10) & (ds["single_cell_speed"].values < 20))
    lit = back["single_cell__literal"]["single_cell_speed"].values
    assert np.all((lit > 0.5) & (lit < 10)), lit
    rows = {r.variant: r for r in claims.evaluate({"methods": back}, ids=["C03"])}
    assert rows[""].verdict == claims.PASS and "um/hr" in rows[""].statistic and rows[""].n == "2"
    # the literal 2 uN gives about 3 um/hr (docs/model.md): outside [10, 20]
    assert rows["literal"].verdict == claims.FAIL
