"""`snakemake calibrate` at the tiny scale: one point of the calibration study end to end (f_p
calibrated by C03, the anchor runs, the table, the landscape and the chosen point)."""
import json

import pandas as pd
import pytest

from woundheal.studies.calibration import ANCHORS

from .conftest import snakemake, workdir_with_config

pytestmark = pytest.mark.slow


def test_tiny_calibration_study(tmp_path):
    wd = workdir_with_config(tmp_path)
    snakemake(wd, "-j1", "--config", "scale=tiny", "--", "calibrate")
    res = wd / "results" / "calibration"
    table = pd.read_csv(res / "points.csv")
    assert len(table) == 1 and set(ANCHORS) <= set(table.columns)
    chosen = json.loads((res / "chosen.json").read_text())
    assert chosen["point"] == {"mobility": 7.5, "L_max": 6.0, "wound_t1": "no_gap_junction",
                               "calibration_protrusion": "all", "cable_ends": "free"}
    # C03 holds by construction at every point: f_p is calibrated to 15 um/hr
    assert chosen["score"]["C03"] and 13.5 <= chosen["score"]["single_cell_speed"] <= 16.5
    assert (res / "landscape.png").stat().st_size > 10_000
