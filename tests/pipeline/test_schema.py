"""A wrong key or value in the config stops the workflow at parse time, naming it."""
import copy

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from woundheal import pipeline

from .conftest import ROOT, snakemake, workdir_with_config

SCHEMA = str(ROOT / "workflow" / "schemas" / "config.schema.yaml")


def _raw():
    with open(ROOT / "config" / "config.yaml") as fh:
        return yaml.safe_load(fh)


def test_repository_config_is_valid():
    validate(_raw(), SCHEMA)
    pipeline.check_config(_raw())


@pytest.mark.parametrize("mutate, needle", [
    (lambda c: c.update(scael="quick"), "scael"),
    (lambda c: c.update(scale="huge"), "huge"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"].update(replicate=3), "replicate"),
    (lambda c: c["figures"].update(fig9={"sweeps": {"A": {"grid": {}}}}), "fig9"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["F"]["scene"].update(output_geometry="yes"), "yes"),
    (lambda c: c["seeds"].update(base=-1), "-1"),
    # the videos section (woundheal.video, docs/pipeline.md "Videos")
    (lambda c: c["videos"].update(fsp=12), "fsp"),
    (lambda c: c["videos"]["s1"].update(tractons=True), "tractons"),
    (lambda c: c["videos"]["s2"]["panels"][0].update(selekt={"mode": "PS"}), "selekt"),
    (lambda c: c["videos"].update(format="avi"), "avi"),
    (lambda c: c["videos"]["s1"].update(panels=[]), "panels"),
])
def test_schema_rejects(mutate, needle):
    cfg = _raw()
    mutate(cfg)
    with pytest.raises(WorkflowError) as e:
        validate(cfg, SCHEMA)
    assert needle in str(e.value)


@pytest.mark.parametrize("mutate, needle", [
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"]["held"].update(E_z=3.0) if "held" in c["figures"]["fig3"]["sweeps"]["AB"]
     else c["figures"]["fig3"]["sweeps"]["AB"].update(held={"E_z": 3.0}), "E_z"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"]["grid"].update(E_s=[4.0, -2.0]), "E_s"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"]["grid"].update(k_p="KPP"), "KPP"),
    (lambda c: c["figures"]["fig2"]["sweeps"]["E"]["grid"].update(mode=["C", "XX"]), "XX"),
    (lambda c: c["modes"]["CS"].update(switching="psychic"), "switching"),
    (lambda c: c["figures"]["s6"]["sweeps"]["A"].update(same_as="fig3/ZZ"), "fig3/ZZ"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"].update(held={"output_geometry": True}), "scene"),
])
def test_parameter_check_rejects(mutate, needle):
    cfg = _raw()
    mutate(cfg)
    validate(copy.deepcopy(cfg), SCHEMA)  # structurally fine ...
    with pytest.raises(pipeline.ConfigError) as e:  # ... but the parameters are not
        pipeline.check_config(cfg)
    assert needle in str(e.value)


def test_snakemake_stops_naming_the_key(tmp_path):
    wd = workdir_with_config(tmp_path, extra="figures:\n  fig3:\n    sweeps:\n      AB:\n        held: {E_z: 3.0}\n")
    r = snakemake(wd, "-n", "--configfile", "extra.yaml", check=False, timeout=300)
    assert r.returncode != 0
    out = r.stdout + r.stderr
    assert "E_z" in out and "fig3/sweeps/AB" in out, out[-2000:]
    r = snakemake(wd, "-n", "--config", "scale=huge", check=False, timeout=300)
    assert r.returncode != 0 and "huge" in r.stdout + r.stderr
