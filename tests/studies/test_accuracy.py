"""The speed-against-accuracy study: configuration checks, paired errors, observed orders, and
one tiny end-to-end knob run."""
import math

import numpy as np
import pytest
import xarray as xr

from woundheal.studies import accuracy
from woundheal.studies.accuracy import StudyError, load_study, observed_order, paired_errors

STUDY = "config/accuracy.yaml"


def test_every_scale_of_the_shipped_study_loads():
    for scale in ("paper", "quick", "tiny", "ci"):
        st = load_study(STUDY, scale)
        for k, kn in st["knobs"].items():
            assert accuracy._fmt(kn["reference"]) in kn["tokens"], (scale, k)
            assert set(kn["params"]) == set(kn["tokens"])
    paper = load_study(STUDY)
    assert paper["knobs"]["dt"]["reference"] == 0.45
    # the default wound under the default (calibrated) reading; L_max varies alone (L_min held)
    assert paper["scenario"] == {"k_p": 4.0, "output_geometry": False}
    assert paper["knobs"]["L_max"]["params"]["3"] == dict(paper["scenario"], L_max=3.0)


def _write(tmp_path, text):
    p = tmp_path / "study.yaml"
    p.write_text(text)
    return p


def test_bad_studies_name_the_key(tmp_path):
    with pytest.raises(StudyError, match="knobs/dtt: unknown knob"):
        load_study(_write(tmp_path, "knobs: {dtt: {values: [1.0], reference: 1.0}}"))
    with pytest.raises(StudyError, match="knobs/dt = -1.0:.*dt"):
        load_study(_write(tmp_path, "knobs: {dt: {values: [-1.0, 3.6], reference: 3.6}}"))
    with pytest.raises(StudyError, match="reference 0.1 is not one of its values"):
        load_study(_write(tmp_path, "knobs: {dt: {values: [1.8, 3.6], reference: 0.1}}"))
    with pytest.raises(StudyError, match="unknown key 'knob'"):
        load_study(_write(tmp_path, "knob: {}\nknobs: {}"))


def _rec(tc, se, area):
    area = np.asarray(area, float)[None, :]
    return xr.Dataset({"closure_time": ("seed", [tc]), "mean_strain_energy": ("seed", [se]),
                       "area_fraction": (("seed", "t"), area)}, coords={"seed": [1]})


def test_paired_errors():
    ref = _rec(100.0, 2.0, [1.0, 0.5, 0.0])
    e = paired_errors(_rec(110.0, 1.5, [1.0, 0.6, 0.1]), ref)
    assert e["err_tc"] == pytest.approx(0.1)
    assert e["err_se"] == pytest.approx(0.25)
    assert e["err_area"] == pytest.approx(0.1)
    censored = paired_errors(_rec(math.nan, 1.5, [1.0, 0.9]), ref)
    assert math.isnan(censored["err_tc"]) and censored["err_area"] == pytest.approx(0.4)


@pytest.mark.parametrize("order", [1.0, 2.0])
def test_observed_order_recovers_a_power_law(order):
    h = np.array([0.9, 1.8, 3.6, 7.2])
    assert observed_order(h, 0.01 * h ** order) == pytest.approx(order)
    assert math.isnan(observed_order(h[:1], h[:1]))


def test_tiny_knob_runs_and_table(tmp_path):
    st = load_study(STUDY, "tiny")
    kn = st["knobs"]["dt"]
    files = {}
    for tok in kn["tokens"]:
        files[("dt", tok)] = accuracy.run_knob_value(kn["params"][tok], kn["seeds"], tmp_path / f"dt{tok}.nc")
    one = {"scenario": st["scenario"], "knobs": {"dt": kn}}
    table, orders = accuracy.accuracy_table(one, files)
    assert list(table.value) == kn["tokens"]
    ref = table[table.reference].iloc[0]
    assert ref.value == "1.8" and ref.err_area == 0.0
    other = table[~table.reference].iloc[0]
    assert other.steps == pytest.approx(ref.steps / 2, abs=1)
    assert 0 < other.err_area < 0.2  # two steps of the same short window differ, slightly
    accuracy.write_accuracy(one, files, tmp_path / "a.png", tmp_path / "a.csv")
    assert (tmp_path / "a.png").stat().st_size > 1000
    assert (tmp_path / "a.csv").read_text().startswith("# observed order dt")
