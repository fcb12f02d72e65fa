"""run_point and run_batch (batched replicates, seeds, logs), per-run and per-figure summaries, and the
fallback summary when woundheal.observables fails."""
import json

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from woundheal.io.netcdf import read_summary
from woundheal.pipeline.grid import run_id, seed_for
from woundheal.pipeline.runs import run_batch, run_point
from woundheal.pipeline.summaries import summarize_batch, summarize_figure, summarize_point, summarize_run

TINY = dict(N=30, t_max=1.0, relax_time=0.5, strain_energy_every=1)  # 17 steps, 2 frames


@pytest.fixture(scope="module")
def point_runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("point") / "runs" / run_id(TINY)
    outs = run_point(TINY, [1, 0], [d / "rep1.nc", d / "rep0.nc"], log_path=d / "log.txt")
    return d, outs


def test_run_point_writes_each_replicate_with_its_seed(point_runs):
    d, outs = point_runs
    for k, f in zip([1, 0], outs):
        with xr.open_dataset(f) as ds:
            assert int(ds.attrs["seed"]) == seed_for(TINY, k)
            assert ds.attrs["run_id"] == d.name and int(ds.attrs["replicate"]) == k
    log = (d / "log.txt").read_text()
    assert "rep 0 done" in log and "rep 1 done" in log
    assert not list(d.glob("*.tmp-*"))


def test_run_batch_writes_the_same_runs_as_run_point(point_runs, tmp_path):
    """A batch of two points in one process, one log: the runs are those of run_point (same
    seeds, bit-identical trajectories), whatever else the process ran before them."""
    d, _ = point_runs
    other = dict(TINY, N=36)
    rid, rid2 = d.name, run_id(other)
    outs = [tmp_path / rid / "rep0.nc", tmp_path / rid2 / "rep0.nc", tmp_path / rid2 / "rep1.nc",
            tmp_path / rid / "rep1.nc"]
    written = run_batch([dict(params=TINY, replicates=[0], out=outs[:1]),
                         dict(params=other, replicates=[0, 1], out=outs[1:3]),
                         dict(params=TINY, replicates=[1], out=outs[3:])], log_path=tmp_path / "b.log")
    assert written == outs
    for k in (0, 1):
        with xr.open_dataset(d / f"rep{k}.nc") as a, xr.open_dataset(tmp_path / rid / f"rep{k}.nc") as b:
            xr.testing.assert_identical(a.drop_attrs(), b.drop_attrs())  # attrs: wall times differ
            assert a.attrs["seed"] == b.attrs["seed"] and a.attrs["params"] == b.attrs["params"]
    for k in (0, 1):
        with xr.open_dataset(tmp_path / rid2 / f"rep{k}.nc") as ds:
            assert int(ds.attrs["seed"]) == seed_for(other, k) and ds.attrs["run_id"] == rid2
    log = (tmp_path / "b.log").read_text()
    assert "batch of 3 point(s), 4 run(s)" in log and "4 run(s) of 3 point(s) simulated" in log
    assert log.count(" done: ") == 4


def test_run_batch_checks_every_point_before_running(tmp_path):
    with pytest.raises(ValueError, match="2 replicates but 1 output paths"):
        run_batch([dict(params=TINY, replicates=[0], out=[tmp_path / "a.nc"]),
                   dict(params=TINY, replicates=[1, 2], out=[tmp_path / "b.nc"])])
    with pytest.raises(ValueError, match="on_error"):
        run_batch([dict(params=TINY, replicates=[0], out=[tmp_path / "a.nc"])], on_error="skip")
    assert not list(tmp_path.iterdir())


def test_run_point_refuses_an_unknown_compression_before_running(tmp_path):
    with pytest.raises(ValueError, match="compression must be one of"):
        run_point(TINY, [0], [tmp_path / "rep0.nc"], compression="zip")
    assert not list(tmp_path.iterdir())


def test_summarize_point_and_figure_from_trajectories(point_runs, tmp_path):
    d, outs = point_runs
    summarize_point(outs, d / "summary.nc")
    with xr.open_dataset(d / "summary.nc") as s:
        assert list(s.replicate.values) == [0, 1]
        assert "closure_time_capped" in s and "ts_area_fraction" in s
        assert s["ts_area_fraction"].dims == ("replicate", "t")
        assert float(s["ts_area_fraction"].isel(t=0, replicate=0)) == pytest.approx(1.0)
    rid = d.name
    table = pd.DataFrame([dict(figure="x", sweep="S", dims="k_p", k_p=4.0, replicate=k, run_id=rid)
                          for k in (0, 1)])
    for inputs in ([d / "summary.nc"], outs):  # point summaries, or trajectories summarised on the fly
        summ = summarize_figure(inputs, table, tmp_path / "fig.nc")
        back = read_summary(tmp_path / "fig.nc")
        assert set(back) == {"S"}
        ds = back["S"]
        assert ds["closure_time_capped"].dims == ("k_p", "replicate")
        assert ds.sizes == {"k_p": 1, "replicate": 2, "t": summ["S"].sizes["t"]}
        assert str(ds["run_id"].values[0]) == rid


def test_fallback_summary_when_observables_fail(point_runs, monkeypatch):
    import woundheal.observables as obs

    def broken(*a, **k):
        raise RuntimeError("observables under construction")

    monkeypatch.setattr(obs, "summarize", broken)
    s = summarize_run(point_runs[1][0])
    assert s.attrs["summary_source"].startswith("fallback (RuntimeError")
    assert int(s["censored"]) == 1 and float(s["closure_time_capped"]) == TINY["t_max"]
    assert np.isfinite(float(s["mean_strain_energy"]))
    assert "ts_area_fraction" in s
    assert json.loads(s.attrs["params"])["N"] == 30


def test_model_failure_is_recorded_not_dropped(tmp_path, monkeypatch):
    import woundheal.model.simulation as sim
    from woundheal.model.tissue import TissueError

    def uncuttable(*a, **k):
        raise TissueError("the wound did not leave one simply connected annulus of cells")

    monkeypatch.setattr(sim, "simulate", uncuttable)
    out = tmp_path / "rep0.nc"
    run_point(TINY, [0], [out])
    with xr.open_dataset(out) as ds:
        assert int(ds.attrs["failed"]) == 1 and ds.attrs["error_type"] == "TissueError"
        assert int(ds.attrs["seed"]) == seed_for(TINY, 0)
    s = summarize_run(out)
    assert int(s["failed"]) == 1 and np.isnan(float(s["closure_time_capped"]))
    assert int(s["censored"]) == 0 and s.attrs["summary_source"] == "failed run"
    assert "ts_area_fraction" in s and s["ts_area_fraction"].isnull().all()
    # a point with one failed replicate still stacks
    ok = tmp_path / "ok" / "rep1.nc"
    monkeypatch.undo()
    run_point(TINY, [1], [ok])
    summarize_point([out, ok], tmp_path / "summary.nc")
    with xr.open_dataset(tmp_path / "summary.nc") as p:
        assert p["failed"].values.tolist() == [1, 0]


def test_model_failure_can_stop_the_workflow(tmp_path, monkeypatch):
    import woundheal.model.simulation as sim

    def folded(*a, **k):
        raise sim.SimulationError("cell 7 folded")

    monkeypatch.setattr(sim, "simulate", folded)
    with pytest.raises(sim.SimulationError):
        run_point(TINY, [0], [tmp_path / "stop.nc"], on_error="stop")
    assert not (tmp_path / "stop.nc").exists()
    run_point(TINY, [0], [tmp_path / "rec.nc"])
    with xr.open_dataset(tmp_path / "rec.nc") as ds:
        assert int(ds.attrs["failed"]) == 1 and "folded" in ds.attrs["error"]


def _point_summary(path, reps, n_t, offset):
    """A synthetic point summary: a scalar and an int per replicate, a series on ``n_t`` times."""
    reps = np.asarray(reps)
    ds = xr.Dataset(
        dict(closure_time=("replicate", offset + reps.astype(float)),
             n_t1=("replicate", (10 * offset + reps).astype(np.int64)),
             ts_area=(("replicate", "t"), offset + reps[:, None] + np.arange(n_t)[None, :] / 10)),
        coords=dict(replicate=reps, t=0.6 * np.arange(n_t)))
    path.parent.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(path)
    return path


def test_figure_summary_places_every_row(tmp_path):
    """Rows of several points, interleaved and with replicate subsets, land in their own cells,
    series of different lengths padded with NaN (the figure stacks whole points per block)."""
    a = _point_summary(tmp_path / "ra" / "summary.nc", [0, 1, 2], 4, 100)
    b = _point_summary(tmp_path / "rb" / "summary.nc", [0, 1], 6, 200)
    rows = [("ra", 1.0, 0), ("rb", 2.0, 1), ("ra", 1.0, 2), ("rb", 2.0, 0), ("ra", 1.0, 1)]
    table = pd.DataFrame([dict(figure="x", sweep="S", dims="k_p", k_p=k, replicate=r, run_id=rid)
                          for rid, k, r in rows])
    ds = summarize_figure([a, b], table)["S"]
    assert ds["closure_time"].dims == ("k_p", "replicate") and ds.sizes["t"] == 6
    for rid, k, r in rows:
        cell = ds.sel(k_p=k, replicate=r)
        off = 100 if rid == "ra" else 200
        assert float(cell["closure_time"]) == off + r
        assert float(cell["n_t1"]) == 10 * off + r
        series = cell["ts_area"].values
        n_t = 4 if rid == "ra" else 6
        np.testing.assert_array_equal(series[:n_t], off + r + np.arange(n_t) / 10)
        assert np.isnan(series[n_t:]).all()
        assert str(ds["run_id"].sel(k_p=k).values) == rid
    # the cell no row fills (k_p = 2, replicate 2) is missing, not borrowed from another point
    assert np.isnan(float(ds["closure_time"].sel(k_p=2.0, replicate=2)))


def test_a_reused_sweep_is_the_sweep_it_copies(tmp_path):
    """A sweep read from another figure's summary (``reuse``, grid.reused_sweeps) is the Dataset
    that stacking its points gives, bit for bit, under this figure's name."""
    a = _point_summary(tmp_path / "ra" / "summary.nc", [0, 1], 4, 100)
    b = _point_summary(tmp_path / "rb" / "summary.nc", [0, 1], 6, 200)
    rows = [("ra", 1.0, 0), ("ra", 1.0, 1), ("rb", 2.0, 0), ("rb", 2.0, 1)]

    def table(fig, sweep):
        return pd.DataFrame([dict(figure=fig, sweep=sweep, dims="k_p", k_p=k, replicate=r, run_id=rid)
                             for rid, k, r in rows])

    summarize_figure([a, b], table("src", "AB"), tmp_path / "src.nc")
    stacked = summarize_figure([a, b], table("dst", "copy"))["copy"]
    reused = summarize_figure([tmp_path / "src.nc"], table("dst", "copy"), tmp_path / "dst.nc",
                              reuse={"copy": (tmp_path / "src.nc", "AB")})["copy"]
    back = read_summary(tmp_path / "dst.nc")["copy"]
    for ds in (reused, back):
        xr.testing.assert_identical(ds, stacked)
        assert ds.attrs["figure"] == "dst" and ds.attrs["sweep"] == "copy"


def test_a_batch_holds_each_point_summary(point_runs, tmp_path):
    """summarize_batch: a group per point, each the Dataset summarize_point writes; a figure
    summary from the batch file is the one from the point files."""
    import shutil

    d, outs = point_runs
    rid, other = d.name, "r" + "0" * 10
    (tmp_path / other).mkdir()
    copies = [shutil.copy(f, tmp_path / other / f.name) for f in outs]
    summarize_point(outs, tmp_path / rid / "summary.nc")
    summarize_point(copies, tmp_path / other / "summary.nc")
    out = tmp_path / "summaries" / "b0123456789.nc"
    summarize_batch({rid: outs, other: copies}, out, log_path=tmp_path / "batch.log")
    back = read_summary(out)
    assert list(back) == [rid, other]
    for r in (rid, other):
        with xr.open_dataset(tmp_path / r / "summary.nc") as p:
            xr.testing.assert_identical(back[r], p.load())
    assert "2 points summarized" in (tmp_path / "batch.log").read_text()
    table = pd.DataFrame([dict(figure="x", sweep="S", dims="k_p", k_p=k, replicate=rep, run_id=r)
                          for r, k in ((rid, 1.0), (other, 2.0)) for rep in (0, 1)])
    from_batch = summarize_figure([out], table)["S"]
    from_points = summarize_figure([tmp_path / rid / "summary.nc", tmp_path / other / "summary.nc"], table)["S"]
    xr.testing.assert_identical(from_batch, from_points)


def test_a_batch_refuses_files_of_another_point(point_runs, tmp_path):
    d, outs = point_runs
    with pytest.raises(ValueError, match="other points"):
        summarize_batch({"r" + "1" * 10: outs}, tmp_path / "b.nc")
    with pytest.raises(ValueError, match="no trajectory files"):
        summarize_batch({d.name: []}, tmp_path / "b.nc")
    assert not list(tmp_path.iterdir())


def _concat(parts, reps):
    return xr.concat([p.expand_dims(replicate=[k]) for p, k in zip(parts, reps)], dim="replicate",
                     join="outer", combine_attrs="drop_conflicts")


def test_replicates_stacked_as_xr_concat_stacks_them(point_runs):
    """point_summary's direct stacking is xr.concat's result (values, dtypes, attributes with
    conflicts dropped, variable order), on real summaries and on attributes that conflict,
    hold NaN, arrays or lists."""
    from woundheal.pipeline.summaries import _stack_replicates

    d, _ = point_runs
    files = sorted(d.glob("rep*.nc"))
    parts = [summarize_run(f) for f in files]
    reps = [int(f.stem[3:]) for f in files]
    a, b = _stack_replicates(parts, reps), _concat(parts, reps)
    xr.testing.assert_identical(a, b)
    assert list(a.variables) == list(b.variables)
    assert all(a[n].dtype == b[n].dtype for n in a.variables)
    # attributes: equal ones kept, conflicting ones dropped, NaN equal to NaN
    p = [s.copy(deep=True) for s in parts]
    for k, s in enumerate(p):
        s.attrs.update(same="x", nan=float("nan"), arr=np.array([1.0, np.nan]), lst=[1, 2],
                       differs=k, only_first=1 if k == 0 else None)
        if k:
            del s.attrs["only_first"]
        v = s[list(s.data_vars)[0]]
        v.attrs.update(seed_attr=k, shared=3.5)
    a, b = _stack_replicates(p, reps), _concat(p, reps)
    xr.testing.assert_identical(a, b)
    assert "differs" not in a.attrs and "only_first" in a.attrs and "nan" in a.attrs


def test_replicates_with_different_time_axes_take_xr_concat(point_runs):
    from woundheal.pipeline.summaries import _stack_replicates

    d, _ = point_runs
    files = sorted(d.glob("rep*.nc"))[:2]
    parts = [summarize_run(f) for f in files]
    parts[1] = parts[1].isel(t=slice(0, parts[1].sizes["t"] - 3))
    assert _stack_replicates(parts, [0, 1]) is None


def test_run_summary_is_the_merged_summary(point_runs):
    """summarize_run builds its Dataset in one construction; the result is that of the merge and
    item assignments it replaced: values, attributes, the index ``t`` and the variable order."""
    from woundheal.model.trajectory import read
    from woundheal.observables import summarize
    from woundheal.pipeline.summaries import _series

    d, _ = point_runs
    for f in sorted(d.glob("rep*.nc")):
        ds = read(f)
        ref = summarize(ds)
        ref = ref.drop_vars(list(ref.coords))
        params = json.loads(ds.attrs["params"])
        ref = ref.merge(_series(ds, 0.6, float(params["t_max"])))
        ref["failed"] = xr.Variable((), 0, dict(units="1", long_name="1 if the model could not complete the run"))
        ref["seed"] = xr.Variable((), int(ds.attrs["seed"]))
        got = summarize_run(f)
        ref.attrs = got.attrs
        xr.testing.assert_identical(got, ref)
        assert list(got.variables) == list(ref.variables) and list(got.xindexes) == ["t"]
        assert got.attrs["summary_source"] == "woundheal.observables.summarize"
