"""A wrong key or value in the config stops the workflow at parse time, naming it."""
import copy

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from woundheal.pipeline.configuration import check_config, load_config, validate_config
from woundheal.pipeline.grid import ConfigError

from .conftest import ROOT, snakemake, workdir_with_config

SCHEMA = str(ROOT / "workflow" / "schemas" / "config.schema.yaml")


def _raw():
    with open(ROOT / "config" / "config.yaml") as fh:
        return yaml.safe_load(fh)


def test_repository_config_is_valid():
    validate(_raw(), SCHEMA)
    check_config(_raw())


@pytest.mark.parametrize("mutate, needle", [
    (lambda c: c.update(scael="quick"), "scael"),
    (lambda c: c.update(scale="huge"), "huge"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"].update(replicate=3), "replicate"),
    (lambda c: c["figures"].update(fig9={"sweeps": {"A": {"grid": {}}}}), "fig9"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["F"]["scene"].update(output_geometry="yes"), "yes"),
    (lambda c: c["seeds"].update(base=-1), "-1"),
    # the videos section (woundheal.figures.video, docs/pipeline.md "Videos")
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
    with pytest.raises(ConfigError) as e:  # ... but the parameters are not
        check_config(cfg)
    assert needle in str(e.value)


def test_snakemake_stops_naming_the_key(tmp_path):
    wd = workdir_with_config(tmp_path, extra="figures:\n  fig3:\n    sweeps:\n      AB:\n        held: {E_z: 3.0}\n")
    r = snakemake(wd, "-n", "--configfile", "extra.yaml", check=False, timeout=300)
    assert r.returncode != 0
    out = r.stdout + r.stderr
    assert "E_z" in out and "fig3/sweeps/AB" in out, out[-2000:]
    r = snakemake(wd, "-n", "--config", "scale=huge", check=False, timeout=300)
    assert r.returncode != 0 and "huge" in r.stdout + r.stderr


# one line naming the key, the value and what is allowed (issue 18, item 4): Snakemake's own
# validate names the key only inside a dump of the schema (the whole schema for an unknown key)
@pytest.mark.parametrize("mutate, message", [
    (lambda c: c.update(scael="quick"), "scael: unknown key; did you mean scale, scales? (allowed here: "),
    (lambda c: c.update(batch_size=0), "batch_size = 0: out of range, allowed >= 1 (runs per simulation job"),
    (lambda c: c.update(series_dt=-1), "series_dt = -1: out of range, allowed > 0"),
    (lambda c: c.update(scale="huge"), "scale = 'huge': must be one of paper, quick, tiny, ci"),
    (lambda c: c.update(trajectory_compression="zstd"),
     "trajectory_compression = 'zstd': must be one of integers, all, none"),
    (lambda c: c["seeds"].update(base="x"), "seeds/base = 'x': must be integer, >= 0"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"].update(replicates=5000),
     "figures/fig3/sweeps/AB/replicates = 5000: out of range, allowed [1, 1000]"),
    (lambda c: c["figures"]["fig3"]["sweeps"]["AB"].update(replicate=3),
     "figures/fig3/sweeps/AB/replicate: unknown key; did you mean replicates?"),
    (lambda c: c["figures"].update(fig9={"sweeps": {"A": {"grid": {}}}}), "figures/fig9: unknown key"),
    (lambda c: c["videos"].update(fps=100), "videos/fps = 100: out of range, allowed (0, 60]"),
    (lambda c: c["videos"].update(fsp=12), "videos/fsp: unknown key; did you mean fps?"),
    (lambda c: c["videos"]["s1"].update(tractons=True), "videos/s1/tractons: unknown key; did you mean tractions?"),
    (lambda c: c.update(tracker={"options": {"dark_fraction": 2}}),
     "tracker/options/dark_fraction = 2: out of range, allowed [0, 1]"),
    (lambda c: c.pop("seeds"), "config: required key 'seeds' is missing"),
], ids=["unknown-top", "batch_size", "series_dt", "scale", "compression", "seed-type", "replicates", "unknown-nested",
        "unknown-figure", "fps", "unknown-video-key", "unknown-video-option", "tracker-range", "required"])
def test_schema_message_names_key_and_range(mutate, message):
    cfg = _raw()
    mutate(cfg)
    with pytest.raises(ConfigError) as e:
        validate_config(cfg, SCHEMA)
    msg = str(e.value)
    assert message in msg and "\n" not in msg and len(msg) < 400, msg


@pytest.mark.parametrize("text, message", [
    ("scale: paper\nseeds: {base: 1\nfigures: {}\n", "line 3: YAML syntax"),
    ("scale: paper\nscale: quick\n", "line 2: key 'scale' given twice (first on line 1)"),
    ("- scale\n", "a config file must be a mapping"),
], ids=["syntax", "duplicate", "list"])
def test_config_file_yaml_errors_name_file_and_line(tmp_path, text, message):
    p = tmp_path / "c.yaml"
    p.write_text(text)
    with pytest.raises(ConfigError) as e:
        load_config(p)
    assert str(e.value).startswith(str(p)) and message in str(e.value), str(e.value)


def test_snakemake_schema_error_is_one_line(tmp_path):
    """Through Snakemake: the message line names the key and the range, no schema dump; a YAML
    error in config/config.yaml names the file and the line."""
    wd = workdir_with_config(tmp_path)
    for arg, message in (("batch_size=0", "config: batch_size = 0: out of range, allowed >= 1"),
                         ("scael=quick", "config: scael: unknown key; did you mean scale")):
        r = snakemake(wd, "-n", "--config", arg, check=False, timeout=300)
        out = r.stdout + r.stderr
        assert r.returncode != 0 and message in out, out[-2000:]
        assert len(out.splitlines()) <= 8 and "Failed validating" not in out, out[-2000:]
    (wd / "config" / "config.yaml").write_text("scale: paper\nseeds: {base: 1\nfigures: {}\n")
    r = snakemake(wd, "-n", check=False, timeout=300)
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "config: config/config.yaml line 3: YAML syntax" in out, out[-2000:]
