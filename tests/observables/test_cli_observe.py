"""What `woundheal observe` prints (issue 18, item 6): a short table of the headline observables
with units by default, every other observable with --all (the per-bin accumulators counted, not
listed), and for each reason observables are NaN a note with the option that records what is
missing; the summary file is written atomically."""
from __future__ import annotations

import re

import pytest
import xarray as xr

import woundheal.observables as O
from woundheal.cli import main
from woundheal.observables.cli import ACCUMULATORS, HEADLINE
from woundheal.model.params import FIELD_INFO


@pytest.fixture(scope="module")
def files(tmp_path_factory, traj, traj_nosub, traj_censored):
    d = tmp_path_factory.mktemp("observe")
    out = {}
    for name, ds in (("sub", traj), ("nosub", traj_nosub), ("censored", traj_censored)):
        out[name] = d / f"{name}.nc"
        ds.to_netcdf(out[name])
    return out


def observe(capsys, *argv):
    assert main(["observe", *map(str, argv)]) == 0
    cap = capsys.readouterr()
    assert cap.err == ""
    return cap.out.strip().splitlines()


def test_default_is_a_short_headline_table_with_units(files, capsys):
    lines = observe(capsys, files["nosub"])
    assert len(lines) <= 20, "\n".join(lines)
    s = O.summarize(files["nosub"])
    rows = {ln.split()[0]: ln for ln in lines[1:] if ln.split() and ln.split()[0] in dict(HEADLINE)}
    assert set(rows) == {k for k, _ in HEADLINE}
    for k, row in rows.items():  # name, value, then the variable's units
        assert row.split()[2] == s[k].attrs["units"].split()[0], row
    for must in ("min", "um hr-1", "nN um", "hr-1", "Pa"):
        assert any(f" {must} " in r for r in rows.values()), must
    assert lines[0].startswith(f"{files['nosub']}: seed ")
    assert any(ln.startswith("signs: ") for ln in lines)
    assert lines[-1].startswith("--all prints ")
    assert not any(ln.split()[0] in ACCUMULATORS for ln in lines if ln.split())


def test_all_lists_the_rest_but_not_the_accumulators(files, capsys):
    short = observe(capsys, files["sub"])
    full = observe(capsys, files["sub"], "--all")
    assert len(full) > len(short) + 40
    s = O.summarize(files["sub"])
    names = {ln.split()[0] for ln in full if ln.split()}
    public = [k for k in s.data_vars if k not in ACCUMULATORS]
    assert set(public) <= names
    assert not names & ACCUMULATORS
    n_acc = sum(k in ACCUMULATORS for k in s.data_vars)
    assert n_acc > 50 and any(ln.startswith(f"not printed: {n_acc} per-bin accumulators") for ln in full)
    # the accumulators are summary variables (the set follows woundheal.observables.summary)
    assert ACCUMULATORS <= set(s.data_vars)


def test_nan_traction_says_which_option_records_the_substrate(files, capsys):
    assert "output_substrate" in FIELD_INFO and "substrate_every" in FIELD_INFO
    for argv in ((files["nosub"],), (files["nosub"], "--all")):
        lines = observe(capsys, *argv)
        row = next(ln for ln in lines if ln.startswith("mean_traction_magnitude "))
        k = re.search(r"\[(\d+)\]$", row.rstrip()).group(1)
        note = next(ln for ln in lines if ln.startswith(f"[{k}] "))
        assert "substrate displacements not recorded" in note
        assert "`woundheal run --set output_substrate=true`" in note
        assert re.match(rf"\[{k}\] \d+ observables NaN: ", note)
        # one note per reason, not one per NaN line
        assert sum("output_substrate=true" in ln for ln in lines) == 1
    # a run that recorded the substrate has its tractions and no such hint
    lines = observe(capsys, files["sub"], "--all")
    assert not any("output_substrate=true" in ln for ln in lines)
    row = next(ln for ln in lines if ln.startswith("mean_traction_magnitude "))
    assert "nan" not in row and " Pa " in row


def test_no_traction_option_hint(files, capsys):
    lines = observe(capsys, files["sub"], "--no-traction")
    assert any("without --no-traction" in ln for ln in lines)


def test_censored_run_says_censored(files, capsys):
    lines = observe(capsys, files["censored"])
    row = next(ln for ln in lines if ln.startswith("closure_time "))
    assert "censored" in row and "not closed by t_end = 30 min" in row


def test_quiet_prints_nothing(files, capsys, tmp_path):
    assert main(["observe", str(files["sub"]), "--quiet", "--out", str(tmp_path / "o.nc")]) == 0
    assert capsys.readouterr().out == ""


def test_summary_written_atomically(files, tmp_path, monkeypatch, capsys):
    """A writer that fails half-way leaves neither the file nor its temporary."""
    out = tmp_path / "sub" / "obs.nc"

    def half_write(self, path, *a, **k):
        open(path, "wb").write(b"CDF\x01 half")
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(xr.Dataset, "to_netcdf", half_write)
    assert main(["observe", str(files["sub"]), "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("woundheal observe: error: ") and "No space left" in err[0]
    assert not out.exists() and list(out.parent.iterdir()) == []
    monkeypatch.undo()
    assert main(["observe", str(files["sub"]), "--out", str(out), "--quiet"]) == 0
    assert [p.name for p in out.parent.iterdir()] == ["obs.nc"]
    with xr.open_dataset(out) as s:
        assert ACCUMULATORS <= set(s.data_vars)  # the file keeps every observable
