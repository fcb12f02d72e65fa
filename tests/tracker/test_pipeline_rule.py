"""The tracker in the Snakemake pipeline (issue 6): dataset discovery from the `tracker:` config,
the rule's package function on a shared dataset, the S12 figure on synthetic inputs, the S12
section of the claims report, the schema, and a dry run listing one track job per dataset."""
from __future__ import annotations

import copy
import json
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from woundheal.tracker import datasets as tds

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = str(ROOT / "workflow" / "schemas" / "config.schema.yaml")
sys.path.insert(0, str(ROOT / "tests"))
from pipeline.conftest import snakemake, workdir_with_config  # noqa: E402  (the pipeline tests' helpers)


def _tracker_config():
    with open(ROOT / "config" / "config.yaml") as fh:
        return yaml.safe_load(fh)["tracker"]


# --------------------------------------------------------------------------- discovery
def test_discover_lists_subfolders_with_options(tmp_path):
    (tmp_path / "b_series").mkdir()
    (tmp_path / "b_series" / "f1.png").write_bytes(b"")
    (tmp_path / "a_stack").mkdir()
    (tmp_path / "a_stack" / "s.tif").write_bytes(b"")
    (tmp_path / "a_stack" / "README.md").write_text("x")
    (tmp_path / "no_images").mkdir()
    (tmp_path / ".hidden").mkdir()
    (tmp_path / "dropped").mkdir()
    (tmp_path / "dropped" / "f.png").write_bytes(b"")
    cfg = {"data": str(tmp_path), "options": {"bin": 2}, "exclude": ["dropped"],
           "datasets": {"b_series": {"interval": 60, "label": "B"},
                        "a_stack": {"input": "s.tif", "modality": "phase"},
                        "gone": {"interval": 5}}}
    info = []
    found, msgs = tds.discover(cfg, ROOT, info=info)
    assert list(found) == ["a_stack", "b_series"]
    b = found["b_series"]
    assert b.input == str(tmp_path / "b_series") and b.files == [str(tmp_path / "b_series" / "f1.png")]
    assert b.options == {"bin": 2, "interval": 60} and b.label == "B"
    assert found["a_stack"].input == str(tmp_path / "a_stack" / "s.tif")
    assert found["a_stack"].options == {"bin": 2, "modality": "phase"}
    json.dumps(b.params())  # goes into Snakemake params
    text = "\n".join(msgs)
    assert "no_images" in text and "dropped" in text and "gone" not in text and ".hidden" not in text
    # not problems: what is tracked, and the entries for folders this data folder lacks
    assert "2 dataset(s)" in info[0] and "a_stack, b_series" in info[0] and "gone" in info[1]


def test_discover_missing_folder_is_an_error_naming_the_key(tmp_path):
    for data, what in ((tmp_path / "absent", "does not exist"), (tmp_path / "f.txt", "is not a folder")):
        if what == "is not a folder":
            data.write_text("x")
        with pytest.raises(tds.TrackerConfigError, match="tracker/data") as e:
            tds.discover({"data": str(data)}, ROOT)
        assert str(data) in str(e.value) and what in str(e.value) and "enabled: false" in str(e.value)
    # a relative path is reported resolved and as configured
    with pytest.raises(ValueError, match=r"tracker/data.*'\.\./no/such/folder'"):
        tds.discover({"data": "../no/such/folder"}, ROOT)
    # switched off: no tracker, whatever the folder
    assert tds.discover({"enabled": False, "data": str(tmp_path / "absent")}, ROOT)[0] == {}
    # an existing folder without datasets is not an error: no jobs, said so
    (tmp_path / "empty").mkdir()
    found, msgs = tds.discover({"data": str(tmp_path / "empty")}, ROOT)
    assert found == {} and "no datasets" in msgs[-1]
    # relative folders are taken from the repository root, wherever the workflow runs; the
    # default is the example shipped with the package
    assert tds.data_folder({"data": "../x/y"}, ROOT) == ROOT.parent / "x" / "y"
    assert tds.data_folder({}, ROOT) == ROOT / "src" / "woundheal" / "data" / "example_wound"


def test_discover_rejects_unknown_key_naming_it(tmp_path):
    with pytest.raises(ValueError, match="tracker/datasets/d1.*intervall"):
        tds.discover({"data": str(tmp_path), "datasets": {"d1": {"intervall": 60}}}, ROOT)


def test_schema_rejects_bad_tracker_keys():
    from snakemake.exceptions import WorkflowError
    from snakemake.utils import validate

    with open(ROOT / "config" / "config.yaml") as fh:
        raw = yaml.safe_load(fh)
    validate(copy.deepcopy(raw), SCHEMA)
    cases = [
        (lambda t: t["datasets"]["nu_scratchanalyseg_brightfield"].update(intervall=60), "intervall"),
        (lambda t: t["datasets"]["cellprofiler_example_wound_phase"].update(modality="confocal"), "confocal"),
        (lambda t: t.update(folder="x"), "folder"),
        (lambda t: t["options"].update(bin=0), "bin"),
        (lambda t: t["options"].update(frames=["a.tif"]), "frames"),  # per dataset only
    ]
    for mutate, needle in cases:
        cfg = copy.deepcopy(raw)
        mutate(cfg["tracker"])
        with pytest.raises(WorkflowError) as e:
            validate(cfg, SCHEMA)
        assert needle in str(e.value), needle


# --------------------------------------------------------------------------- the rule's function
def test_track_configured_on_shared_embl_series(wound_images, tmp_path):
    """The EMBL screen's three time points (two 2-frame stacks sharing frame 0000), as the
    repository's config picks them, through the rule's function (binned 2 x 2 for speed)."""
    cfg = dict(_tracker_config(), data=str(wound_images))
    found, _ = tds.discover(cfg, ROOT)
    assert {"embl_htm_screen_brightfield", "nu_scratchanalyseg_brightfield",
            "cellprofiler_example_wound_phase"} <= set(found)
    p = found["embl_htm_screen_brightfield"].params()
    assert len(p["input"]) == 2 and p["input"][1].endswith("A3ROI2_Slow_t0000_t0002.tif[1]")
    p["options"] = dict(p["options"], bin=2)
    out = tmp_path / "results" / "tracker" / "embl_htm_screen_brightfield"
    ds = tds.track_configured(p, out)
    assert {"area.csv", "wound.nc", "fit.json", "area_vs_time.png", "overlay_montage.png",
            "masks.tif", "overlays"} <= {q.name for q in out.iterdir()}
    assert ds.sizes["frame"] == 3 and ds.attrs["time_units"] == "frame"
    a = ds["area"].values
    assert a[2] < a[1] < a[0]  # 0000 -> 0001 -> 0002: the lesion closes (the EMBL tool agrees)
    fit = json.loads((out / "fit.json").read_text())
    assert fit["n_frames"] == 3 and fit["fit_n_frames"] == 3 and fit["tau_units"] == "frame"
    assert fit["tau"] > 0 and fit["tau_se"] > 0 and 0 < fit["r2"] <= 1
    assert "A3ROI2_Slow_t0000_t0002.tif" in ds["file"].values[2]
    # rerun (Snakemake replaces the directory): no leftovers
    tds.track_configured(p, out)
    assert not [q for q in out.parent.iterdir() if q.name.startswith(".")]


# --------------------------------------------------------------------------- the S12 figure
def _measured(tau, n, dt, unit="min", noise=0.0, seed=0):
    rng = np.random.default_rng(seed)
    t = dt * np.arange(n, dtype=float)
    area = 5e4 * np.exp(-t / tau) * (1 + noise * rng.standard_normal(n))
    from woundheal.tracker.fit import fit_exponential

    f = fit_exponential(t, area)["loglinear"]
    return xr.Dataset(
        {"time": ("frame", t), "area": ("frame", area), "relative_area": ("frame", area / area[0]),
         "fitted": ("frame", np.ones(n, int)), "tau": ((), f.tau), "tau_se": ((), f.tau_se),
         "A0": ((), f.A0), "A0_se": ((), f.A0_se), "fit_n_frames": ((), n), "tau_r2": ((), f.r2)},
        coords={"frame": np.arange(n)}, attrs={"time_units": unit, "area_units": "px^2"})


def _simulated(taus=(20.0, 35.0, 60.0), reps=3, t_max=90.0, seed=1):
    """A Fig 1G-like sweep: A/A0 = exp(-t/tau) per k_p, replicates +-10 % in tau, NaN after
    closure (A < 0.01 A0) as in the pipeline's summaries."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, t_max + 1e-9, 0.6)
    a = np.empty((len(taus), reps, len(t)))
    for i, tau in enumerate(taus):
        for r in range(reps):
            x = np.exp(-t / (tau * (1 + 0.1 * rng.standard_normal())))
            x[x < 0.01] = np.nan
            a[i, r] = x
    return xr.Dataset({"ts_area_fraction": (("k_p", "replicate", "t"), a)},
                      coords={"k_p": [0.0, 4.0, 1000.0], "replicate": np.arange(reps), "t": t})


def test_s12_figure_and_table_on_synthetic_inputs(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from woundheal.figures import s12

    measured = {"series": _measured(600.0, 11, 60.0, noise=0.02), "pair": _measured(900.0, 2, 1440.0),
                "frames": _measured(6.0, 3, 1.0, unit="frame")}
    measured["series"].attrs["label"] = "a series"
    sim = _simulated()
    tab = s12.table(measured, sim)
    assert list(tab["kind"]) == ["measured"] * 3 + ["simulated"] * 3
    m = tab.set_index("name")
    assert m.loc["series", "tau"] == pytest.approx(600.0, rel=0.15) and m.loc["series", "tau_se"] > 0
    assert m.loc["series", "tau_h"] == pytest.approx(m.loc["series", "tau"] / 60)
    assert m.loc["series", "label"] == "a series"
    assert np.isnan(m.loc["frames", "tau_h"]) or m.loc["frames", "tau_h"] is None  # no interval
    # simulated tau fitted the tracker's way recovers the curves' time scales
    for name, tau in (("k_p=0", 20.0), ("k_p=4", 35.0), ("k_p=1000", 60.0)):
        assert m.loc[name, "tau"] == pytest.approx(tau, rel=0.15), name
        assert m.loc[name, "n_fit"] == 3 and m.loc[name, "r2"] > 0.99
    fig = s12.plot(measured, sim)
    ax = fig.axes[0]
    labels = [h.get_label() for h in ax.get_legend().legend_handles]
    assert any("a series" in x for x in labels) and any("PS" in x for x in labels)
    assert ax.get_yscale() == "log" and "t/\\tau" in ax.get_xlabel()
    # measured points collapse onto exp(-t/tau) in units of tau
    line = next(ln for ln in ax.lines if ln.get_label().startswith("a series"))
    x, y = line.get_data()
    assert np.allclose(y, np.exp(-x), rtol=0.1)
    import matplotlib.pyplot as plt

    plt.close(fig)
    # degenerate inputs: no datasets, no simulations, a series whose area does not fall
    flat = _measured(1e12, 3, 1.0)
    flat["tau"] = np.inf
    for meas, s in (({}, sim), (measured, None), ({}, None), ({"flat": flat}, sim)):
        plt.close(s12.plot(meas, s))


def test_s12_render_writes_files(tmp_path):
    from woundheal.figures import s12

    dirs = {}
    for name, ds in (("one", _measured(600.0, 5, 60.0)), ("two", _measured(300.0, 4, 60.0))):
        d = tmp_path / "tracker" / name
        d.mkdir(parents=True)
        ds.to_netcdf(d / "wound.nc")
        dirs[name] = d
    out = tmp_path / "s12"
    tab = s12.render(dirs, None, out / "s12.png", out / "s12.pdf", out / "s12.csv", labels={"one": "First"})
    assert (out / "s12.png").stat().st_size > 0 and (out / "s12.pdf").stat().st_size > 0
    import pandas as pd

    back = pd.read_csv(out / "s12.csv")
    assert list(back["name"]) == ["one", "two"] and list(back["label"]) == ["First", "two"]
    assert len(tab) == 2 and not [p for p in out.iterdir() if ".tmp-" in p.name]


# --------------------------------------------------------------------------- the report
def test_report_shows_s12_section_only_when_built(tmp_path):
    from woundheal.claims.report import to_html
    from woundheal.figures import s12

    assert "id='s12'" not in to_html([], figures_dir=tmp_path)
    (tmp_path / "s12").mkdir()
    s12.table({"one": _measured(600.0, 5, 60.0)}, _simulated()).to_csv(tmp_path / "s12" / "s12.csv", index=False)
    (tmp_path / "s12" / "s12.png").write_bytes(b"png")
    (tmp_path / "tracker" / "one").mkdir(parents=True)
    (tmp_path / "tracker" / "one" / "overlay_montage.png").write_bytes(b"png")
    page = to_html([], figures_dir=tmp_path)
    assert "id='s12'" in page and "../s12/s12.png" in page
    assert "../tracker/one/overlay_montage.png" in page and "area_vs_time.png" not in page
    assert "600" in page or "6e+02" in page  # tau of the dataset
    assert "C86" in page


# --------------------------------------------------------------------------- Snakemake
def _job_counts(text):
    block = text[text.index("Job stats:"):]
    out = {}
    for line in block.splitlines()[3:]:
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit():
            break
        out[parts[0]] = int(parts[1])
    return out


def test_dry_run_lists_one_track_job_per_dataset(wound_images, tmp_path):
    n_sets = sum(1 for p in wound_images.iterdir() if p.is_dir() and not p.name.startswith("."))
    wd = workdir_with_config(tmp_path / "with", extra=f"tracker:\n  data: {wound_images}\n")
    r = snakemake(wd, "-n", "--configfile", "extra.yaml", "--config", "scale=tiny", "--", "s12", timeout=300)
    jobs = _job_counts(r.stdout)
    assert jobs["track_wound"] == n_sets and jobs["render_s12"] == 1, jobs
    for name in ("nu_scratchanalyseg_brightfield", "embl_htm_screen_brightfield"):
        assert f"results/tracker/{name}" in r.stdout
    # the default target asks for S12 and the report waits for it
    r = snakemake(wd, "-n", "--configfile", "extra.yaml", "--config", "scale=tiny", timeout=300)
    jobs = _job_counts(r.stdout)
    assert jobs["track_wound"] == n_sets and jobs["render_s12"] == 1 and jobs["claims_report"] == 1


def test_dry_run_default_tracks_the_shipped_example(tmp_path):
    """A fresh clone without ../shared: the repository's config tracks the shipped example."""
    from woundheal.tracker.example import EXAMPLE_DATASET

    wd = workdir_with_config(tmp_path)
    r = snakemake(wd, "-n", "--config", "scale=tiny", "--", "s12", timeout=300)
    jobs = _job_counts(r.stdout)
    assert jobs["track_wound"] == 1 and jobs["render_s12"] == 1, jobs
    assert f"results/tracker/{EXAMPLE_DATASET}" in r.stdout
    assert "src/woundheal/data/example_wound" in r.stdout + r.stderr  # the info line says from where


def test_dry_run_with_missing_data_folder_stops_naming_the_key(tmp_path):
    wd = workdir_with_config(tmp_path, extra=f"tracker:\n  data: {tmp_path / 'no_such_folder'}\n")
    r = snakemake(wd, "-n", "--configfile", "extra.yaml", "--config", "scale=tiny", timeout=300,
                  check=False)
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "tracker/data" in out and str(tmp_path / "no_such_folder") in out
    assert "Job stats" not in out
    # switched off instead: no tracker jobs, the rest of the DAG unchanged
    (tmp_path / "off.yaml").write_text(f"tracker:\n  enabled: false\n  data: {tmp_path / 'no_such_folder'}\n")
    r = snakemake(wd, "-n", "--configfile", "off.yaml", "--config", "scale=tiny", timeout=300)
    jobs = _job_counts(r.stdout)
    assert "track_wound" not in jobs and "render_s12" not in jobs and jobs["claims_report"] == 1
