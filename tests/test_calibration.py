"""C03: an isolated crawling cell with fixed polarity. The paper's f_p = 2 uN gives about
3 um/hr in this implementation (outside 10-20 um/hr); the calibrated value gives about 15."""
import numpy as np
import pytest

from woundheal import Params
from woundheal.calibration import single_cell_speed
from woundheal.params import F_P_CALIBRATED


@pytest.mark.slow
def test_calibrated_f_p_crawls_at_about_15_um_per_hr():
    r = single_cell_speed(Params(f_p=F_P_CALIBRATED), seed=0)
    assert 10.0 <= r["speed_along"] <= 20.0, r["speed_along"]
    # motion is along the polarity
    assert r["speed_along"] > 0.95 * r["speed"]


@pytest.mark.slow
def test_paper_f_p_is_below_the_calibration_window():
    """Recorded, not hidden: the literal 2 uN is why F_P_CALIBRATED exists (docs/model.md)."""
    r = single_cell_speed(Params(), seed=0, duration_min=60.0)
    assert 2.0 < r["speed_along"] < 10.0, r["speed_along"]


def test_calibration_summary_is_the_methods_pseudo_figure_c03_reads(tmp_path):
    from woundheal import claims
    from woundheal.calibration import calibration_summary
    from woundheal.pipeline import read_summary

    out = tmp_path / "methods" / "summary.nc"
    calibration_summary([11, 12], duration_min=20.0, out=out)
    back = read_summary(out)
    ds = back["single_cell"]
    assert ds["single_cell_speed"].attrs["units"] == "um hr-1"
    assert ds.sizes["replicate"] == 2 and list(ds["seed"].values) == [11, 12]
    assert np.all((ds["single_cell_speed"].values > 0.5) & (ds["single_cell_speed"].values < 10))
    row = claims.evaluate_one("C03", {"methods": back})
    # 2 uN gives about 3 um/hr (docs/model.md): outside [10, 20]
    assert row.verdict == claims.FAIL and "um/hr" in row.statistic and row.n == "2"
