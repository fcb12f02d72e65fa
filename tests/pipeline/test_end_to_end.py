"""A tiny DAG (fig1 at scale=tiny: 5 runs of 3 simulated minutes, 2 of them the literal-reading variant) with `snakemake -j2` in a
temporary directory: runs, summaries, figure, report, and a second invocation with nothing to do."""
import pytest
import xarray as xr

from woundheal.io.netcdf import read_summary
from woundheal.pipeline.batches import config_simulation_batches
from woundheal.pipeline.configuration import load_config
from woundheal.pipeline.grid import run_table, seed_for

from .conftest import snakemake

pytestmark = pytest.mark.slow


def test_tiny_fig1(tiny_run):
    wd, _ = tiny_run
    res = wd / "results"
    runs = sorted(res.glob("runs/*/rep*.nc"))
    assert len(runs) == 5
    for f in ("fig1/fig1.png", "fig1/fig1.pdf", "fig1/summary.nc"):
        assert (res / f).stat().st_size > 0, f
    # one simulation job per batch of runs of points used by the same figures: 4 for fig1's 5 runs
    cfg = load_config(wd / "config" / "config.yaml", {"scale": "tiny"})
    fig1 = set(run_table(cfg, ["fig1"]).run_id)
    want = {b for b, m in config_simulation_batches(cfg).items() if {r for r, _ in m} & fig1}
    assert {f.stem for f in res.glob("benchmarks/simulate/*.tsv")} == want and len(want) == 4
    assert {f.stem for f in res.glob("logs/simulate/*.log")} == want
    logged = "".join(f.read_text() for f in res.glob("logs/simulate/*.log"))
    assert all(f"-> results/runs/{f.parent.name}/{f.name}" in logged for f in runs)
    with xr.open_dataset(runs[0]) as ds:
        assert ds.attrs["run_id"] == runs[0].parent.name
        assert int(ds.attrs["seed"]) == seed_for({}, 0)
    import netCDF4

    with netCDF4.Dataset(runs[0]) as nc:  # trajectory_compression: integers (config/config.yaml)
        floats = [v for v in nc.variables.values() if v.ndim >= 2 and v.dtype.kind == "f"]
        assert floats and not any(v.filters()["zlib"] for v in floats)
    s = read_summary(res / "fig1" / "summary.nc")
    assert set(s) == {"G", "G_inset", "CF", "G__literal"}
    g = s["G"]
    assert list(g["k_p"].values) == [0.0, 1000.0] and g.sizes["replicate"] == 1
    assert "ts_area_fraction" in g and float(g["ts_area_fraction"].isel(t=0).min()) == pytest.approx(1.0)
    assert bool(g["closure_time_capped"].notnull().all())
    print("\nsummary source:", g.attrs.get("summary_source"))


def test_second_invocation_has_nothing_to_do(tiny_run):
    wd, _ = tiny_run
    r = snakemake(wd, "-n", "--config", "scale=tiny", "--", "fig1")
    assert "Nothing to be done" in r.stdout + r.stderr
    # how trajectories are stored is not what they hold: changing it reruns nothing
    r = snakemake(wd, "-n", "--config", "scale=tiny", "trajectory_compression=all", "--", "fig1")
    assert "Nothing to be done" in r.stdout + r.stderr


def test_report(tiny_run):
    wd, _ = tiny_run
    snakemake(wd, "--config", "scale=tiny", "--report", "results/report.html", "--", "fig1")
    html = (wd / "results" / "report.html").read_text(errors="ignore")
    assert "fig1.png" in html
