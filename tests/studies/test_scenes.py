"""Scenes (woundheal.studies.scenes): recording choices never change the dynamics, their cost is
measured, and a model reduction is used only inside its claim's tolerance and where it saves."""
import json

import pytest

from woundheal.pipeline.configuration import load_config, repo_root
from woundheal.pipeline.grid import run_table
from woundheal.studies import scenes

TINY = {"N": 40, "t_max": 3.0, "relax_time": 2.0, "k_p": 4.0}


@pytest.fixture(scope="module")
def config():
    return load_config(repo_root() / "config" / "config.yaml")


def test_labels():
    assert scenes.scene_label(scenes.FULL_SCENE) == "geom+sub/1"
    assert scenes.scene_label({"output_geometry": False, "output_substrate": False}) == "scalars"
    assert scenes.scene_label({"output_substrate": True, "substrate_every": 10,
                               "frame_interval": 5}) == "sub/10 fi5"


def test_distinct_scenes_cover_every_run(config):
    ds = scenes.distinct_scenes(config)
    rt = run_table(config)
    assert sum(d["n_runs"] for d in ds) == int(rt["n_replicates"].sum())
    assert sum(d["n_points"] for d in ds) == len(rt)
    assert len({json.dumps(d["scene"], sort_keys=True) for d in ds}) == len(ds)


def test_recording_does_not_change_the_dynamics(config, tmp_path):
    rows = scenes.measure_outputs(config, params=TINY, t_max=3.0, workdir=tmp_path,
                                  tissue_cache=tmp_path / "tissues", log=lambda *_: None)
    assert rows[0]["label"] == "full"
    for r in rows:
        assert r["d_area"] == 0.0, r["label"]
        assert r["d_se"] == 0.0, r["label"]
    # a 3-minute run is dominated by the constant lattice part (1.3 MB); still, recording less
    # writes less, and the full scene writes the most
    scal = next(r for r in rows if r["label"] == "scalars")
    assert scal["bytes_ratio"] < 0.8
    assert max(r["bytes"] for r in rows) == rows[0]["bytes"]


def _m(**kw):
    base = dict(sweep="s14/A", claim="C07", d_tc_rel=0.02, tc_full=100.0, tc_reduced=102.0,
                tc_sem=5.0, n_censored_full=0, n_censored_reduced=0, d_area=0.01,
                cost_ratio=0.6)
    base.update(kw)
    return base


def test_decide_inside_and_saving(config):
    d = scenes.decide(config, _m())
    assert d["decision"] == "use", d["why"]
    assert d["decision"] == "not used" or d["net_saving"] > 0.05


def test_decide_outside_tolerance(config):
    assert scenes.decide(config, _m(d_tc_rel=0.2, tc_reduced=120.0))["decision"] == "not used"


def test_decide_censored_judges_the_area_curve(config):
    d = scenes.decide(config, _m(d_tc_rel=0.0, tc_reduced=100.0, n_censored_full=3,
                                 n_censored_reduced=3, d_area=0.3))
    assert d["decision"] == "not used" and "censored" in d["why"]


def test_decide_counts_lost_sharing(config):
    """A reduction that saves little per run loses once shared points need a second run."""
    d = scenes.decide(config, _m(cost_ratio=0.97))
    assert d["decision"] == "not used"
