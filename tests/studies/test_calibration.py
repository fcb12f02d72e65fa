"""The calibration study: its configuration, its seeds kept apart from the figures', the anchor
scoring (censored runs never pass a closure claim) and the choice rule."""
import math

import pytest
import yaml

from woundheal.pipeline.grid import seed_for
from woundheal.studies import calibration as cs

STUDY = "config/calibration.yaml"


def test_every_scale_loads_and_scores_only_open_choices():
    for scale in ("paper", "quick", "tiny", "ci"):
        st = cs.load_study(STUDY, scale)
        assert st["points"], scale
        for pt in st["points"].values():
            assert set(pt) <= {"mobility", "L_max", "wound_t1", "calibration_protrusion", "cable_ends"}
    assert len(cs.load_study(STUDY)["points"]) == 50
    assert cs.ANCHORS == ("C01", "C02", "C03", "C05", "C24", "C25")


def test_bad_study_names_the_key(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text(yaml.safe_dump(dict(seeds=[1], t_max=60.0, grid={"E_s": [4.0]})))
    with pytest.raises(ValueError, match="'E_s' is not an open choice"):
        cs.load_study(f)
    f.write_text(yaml.safe_dump(dict(seeds=[1], t_max=60.0, grid={"mobility": [-1.0]})))
    with pytest.raises(ValueError, match="mobility"):
        cs.load_study(f)


def test_calibration_seeds_are_disjoint_from_every_figure_seed():
    cfg = yaml.safe_load(open("config/config.yaml"))
    base = cfg["seeds"]["base"]
    figure_seeds = {seed_for(None, k, base, True) for k in range(200)}
    for scale in ("paper", "quick", "tiny", "ci"):
        assert not set(cs.load_study(STUDY, scale)["seeds"]) & figure_seeds


def _rows(tc, a42=0.5, cov=(0.6, 0.9, 0.95), v=10.0, r2=0.99, rho=-0.5):
    rows = []
    for mode, times in tc.items():
        for i, t in enumerate(times):
            rows.append(dict(mode=mode, seed=i, t_c=t, A42=a42, cov15=cov[0], cov_half=cov[1],
                             cov_08=cov[2], cells15=cov[0], v_edge=v, v_r2=r2, rho_ps=rho, p_ps=0.001,
                             error=""))
    return rows


def test_score_passes_a_paper_like_point():
    sc = cs.score_point(_rows({"C": [100 + i for i in range(10)], "M": [65 + i for i in range(10)],
                               "PS": [120 + i for i in range(10)]}), 240.0, 15.0)
    assert all(sc[c] for c in cs.ANCHORS) and sc["n_pass"] == 6 and sc["gap"] == 0.0


def test_censored_runs_never_pass_a_closure_claim():
    nan = math.nan
    sc = cs.score_point(_rows({"C": [nan] * 10, "M": [nan] * 10, "PS": [nan] * 10}), 60.0, 15.0)
    assert not sc["C01"] and not sc["C02"] and math.isinf(sc["tc_M"])
    # mixed mostly censored: the median is not a closure time even if it would lie in [45, 120]
    sc = cs.score_point(_rows({"C": [200.0] * 10, "M": [50.0] * 4 + [nan] * 6, "PS": [nan] * 10}), 100.0, 15.0)
    assert not sc["C02"]


def test_score_fails_each_anchor_on_its_own_number():
    base = {"C": [100.0 + i for i in range(10)], "M": [65.0 + i for i in range(10)], "PS": [120.0 + i for i in range(10)]}
    assert not cs.score_point(_rows({**base, "M": [130.0 + i for i in range(10)]}), 240.0, 15.0)["C01"]
    assert not cs.score_point(_rows(base, a42=0.0), 240.0, 15.0)["C02"]       # closed before 42 min
    assert not cs.score_point(_rows(base), 240.0, 3.0)["C03"]
    assert not cs.score_point(_rows(base, cov=(0.2, 0.9, 0.95)), 240.0, 15.0)["C05"]
    assert not cs.score_point(_rows(base, v=4.0), 240.0, 15.0)["C24"]
    assert not cs.score_point(_rows(base, rho=0.3), 240.0, 15.0)["C25"]


def test_choice_prefers_more_anchors_then_the_window():
    def res(n, gap, tcm):
        return dict(point=dict(n=n, gap=gap), score=dict(n_pass=n, gap=gap, tc_M=tcm))
    pick = cs.choose([res(4, 0.0, 70.0), res(5, 12.0, 50.0), res(5, 0.0, 78.0), res(5, 0.0, 68.0)])
    assert pick["score"] == dict(n_pass=5, gap=0.0, tc_M=68.0)
