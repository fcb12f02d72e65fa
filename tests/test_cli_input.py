"""Bad input to the command line ends in ONE line on stderr, ``woundheal <command>: error: ...``
naming the file (and the line, for YAML) or the option, with exit status 2, before any compute
(issue 18, item 4). No case here runs a simulation: ``simulate`` and ``summarize`` fail the test
if they are reached."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import woundheal.model.simulation
from woundheal.io.atomic import output_problem
from woundheal.cli import main

_REAL_SIMULATE = woundheal.model.simulation.simulate  # before no_compute replaces it


@pytest.fixture(autouse=True)
def no_compute(monkeypatch):
    """Bad input must be refused before the simulation or the summary starts."""
    def refuse(*a, **k):
        raise AssertionError("computation started despite bad input")

    import woundheal.observables.summary as summary
    import woundheal.model.simulation as simulation

    monkeypatch.setattr(simulation, "simulate", refuse)
    monkeypatch.setattr(summary, "summarize", refuse)


@pytest.fixture
def unwritable_dir(tmp_path):
    """A folder no file can be created in: mode 0o500 for a normal user; as root (whom modes do
    not stop) the read-only /sys."""
    if os.geteuid() != 0:
        d = tmp_path / "ro"
        d.mkdir()
        d.chmod(0o500)
        yield d
        d.chmod(0o700)
        return
    if os.access("/sys", os.W_OK) and output_problem("/sys/woundheal-probe.nc") is None:
        pytest.skip("running as root and /sys is writable: no unwritable folder to test with")
    yield Path("/sys")


def one_line_error(argv, capsys, command):
    """Run ``woundheal argv``; return its only stderr line after checking exit 2, nothing on
    stdout, one line, the ``woundheal <command>: error: `` prefix and no traceback."""
    try:
        rc = main([str(a) for a in argv])
    except SystemExit as e:  # argparse
        rc = e.code
    cap = capsys.readouterr()
    lines = cap.err.strip().splitlines()
    assert rc == 2, (rc, cap.err)
    assert cap.out == "", cap.out
    assert len(lines) == 1, cap.err
    assert lines[0].startswith(f"woundheal {command}: error: "), lines[0]
    assert "Traceback" not in cap.err
    return lines[0]


# ------------------------------------------------------------------ woundheal run: --config
# (file name, content) -> needles of the one error line ({d} = the folder of the files)
CONFIGS = {
    "missing": (None, ["cfg.yaml", "no such file"]),
    "folder": ("DIR", ["cfg.yaml", "is a folder"]),
    "malformed": (b"k_p: 4\nE_s: [1, 2\nR: 10\n", ["cfg.yaml line 3", "YAML syntax", "from line 2"]),
    "tab-indent": (b"k_p: 4\n\tE_s: 2\n", ["cfg.yaml line 2", "YAML syntax"]),
    "unclosed-quote": (b"k_p: 4\nshape: 'circle\n", ["cfg.yaml line 3", "YAML syntax"]),
    "not-a-mapping": (b"- k_p\n- 4\n", ["cfg.yaml", "must be a mapping", "list"]),
    "scalar": (b"just words\n", ["cfg.yaml", "must be a mapping", "str"]),
    "unknown-key": (b"k_p: 4\nE_z: 3\n", ["cfg.yaml line 2", "unknown parameter 'E_z'", "did you mean E_s"]),
    "out-of-range": (b"R: 10\nk_p: -1\n", ["cfg.yaml line 2", "'k_p'", "[0.0, 1000000.0]", "hr^-1"]),
    "wrong-type": (b"k_p: fast\n", ["cfg.yaml line 1", "'k_p' must be a number", "fast"]),
    "wrong-type-list": (b"R: 10\nE_s: [1, 2]\n", ["cfg.yaml line 2", "'E_s'", "[1, 2]"]),
    "null-value": (b"k_p:\n", ["cfg.yaml line 1", "'k_p'", "None"]),
    "bad-choice": (b"shape: square\n", ["cfg.yaml line 1", "'shape' must be one of", "square"]),
    "float-for-int": (b"N: 12.5\n", ["cfg.yaml line 1", "'N' must be an integer", "[3, 10000]"]),
    "duplicate-key": (b"k_p: 4\nR: 10\nk_p: 5\n", ["cfg.yaml line 3", "'k_p' given twice", "line 1"]),
    "not-utf8": (b"\xff\xfe\x00k_p: 4", ["cfg.yaml", "not a text file"]),
    "cross-field": (b"L_min: 5\n", ["cfg.yaml", "L_min=5.0 must be at most L_max/2"]),
}


@pytest.mark.parametrize("case", list(CONFIGS))
def test_run_bad_config(case, tmp_path, capsys):
    content, needles = CONFIGS[case]
    cfg = tmp_path / "cfg.yaml"
    if content == "DIR":
        cfg.mkdir()
    elif content is not None:
        cfg.write_bytes(content)
    line = one_line_error(["run", "--config", cfg, "--out", tmp_path / "run.nc"], capsys, "run")
    for n in needles:
        assert n in line, (n, line)
    assert not (tmp_path / "run.nc").exists()


def test_empty_config_is_the_defaults(tmp_path):
    from woundheal import Params, load_params

    (tmp_path / "empty.yaml").write_text("# nothing overridden\n")
    assert load_params(str(tmp_path / "empty.yaml")) == Params()


# ------------------------------------------------------------------ woundheal run: --set, --seed
SETS = {
    "no-equals": (["--set", "k_p"], ["--set expects KEY=VALUE", "k_p"]),
    "unknown-key": (["--set", "k_pp=4"], ["--set k_pp=4", "unknown parameter 'k_pp'", "did you mean k_p"]),
    "out-of-range": (["--set", "k_p=-1"], ["--set k_p=-1", "[0.0, 1000000.0]", "hr^-1"]),
    "above-range": (["--set", "R=500"], ["--set R=500", "'R'", "[1.0, 60.0]", "um"]),
    "not-a-number": (["--set", "E_s=soft"], ["--set E_s=soft", "'E_s' must be a number", "kPa"]),
    "not-a-bool": (["--set", "t1=maybe"], ["--set t1=maybe", "'t1' must be true or false"]),
    "bad-choice": (["--set", "substrate=soft"], ["'substrate' must be one of elastic, quasistatic, rigid"]),
    "float-for-int": (["--set", "N=2.5"], ["--set N=2.5", "'N' must be an integer in [3, 10000]"]),
    "nan": (["--set", "k_p=nan"], ["--set k_p=nan", "must be finite"]),
    "inf": (["--set", "dt=inf"], ["--set dt=inf", "must be finite"]),
    "cross-field": (["--set", "L_min=5"], ["L_min=5.0 must be at most L_max/2"]),
    "seed-not-int": (["--seed", "x"], ["argument --seed", "'x'", "[0, 9223372036854775807]"]),
    "seed-negative": (["--seed", "-1"], ["argument --seed", "-1", "[0, 9223372036854775807]"]),
    "seed-too-big": (["--seed", str(2**64)], ["argument --seed", str(2**64)]),
    "unknown-option": (["--sett", "k_p=1"], ["unrecognized arguments: --sett"]),
}


@pytest.mark.parametrize("case", list(SETS))
def test_run_bad_parameter(case, tmp_path, capsys):
    args, needles = SETS[case]
    line = one_line_error(["run", *args, "--out", tmp_path / "run.nc"], capsys, "run")
    for n in needles:
        assert n in line, (n, line)


def test_run_without_out_is_one_line(capsys):
    line = one_line_error(["run"], capsys, "run")
    assert "--out" in line and "required" in line


# ------------------------------------------------------------------ --out, checked before compute
def _out_cases(tmp_path, unwritable_dir):
    (tmp_path / "adir").mkdir(exist_ok=True)
    (tmp_path / "afile").write_text("x")
    return {
        "folder": (tmp_path / "adir", ["adir", "is a folder"]),
        "under-a-file": (tmp_path / "afile" / "run.nc", ["afile", "is not a folder"]),
        "unwritable": (unwritable_dir / "run.nc", [str(unwritable_dir / "run.nc"), "cannot write there"]),
    }


@pytest.mark.parametrize("case", ["folder", "under-a-file", "unwritable"])
def test_run_out_checked_before_the_simulation(case, tmp_path, unwritable_dir, capsys):
    out, needles = _out_cases(tmp_path, unwritable_dir)[case]
    line = one_line_error(["run", "--set", "N=20", "--out", out], capsys, "run")
    assert line.startswith("woundheal run: error: --out ")
    for n in needles:
        assert n in line, (n, line)


@pytest.mark.parametrize("case", ["folder", "under-a-file", "unwritable"])
def test_observe_out_checked_before_reading(case, tmp_path, unwritable_dir, capsys):
    out, needles = _out_cases(tmp_path, unwritable_dir)[case]
    traj = tmp_path / "run.nc"
    traj.write_text("not even read: --out is checked first")
    line = one_line_error(["observe", traj, "--out", out], capsys, "observe")
    assert line.startswith("woundheal observe: error: --out ")
    for n in needles:
        assert n in line, (n, line)


def test_a_good_run_still_runs(tmp_path, monkeypatch, capsys):
    """The checks pass a good command: a tiny run into missing folders, one stdout line, the
    trajectory under its name and no temporary left (atomic write)."""
    monkeypatch.setattr(woundheal.model.simulation, "simulate", _REAL_SIMULATE)  # undo no_compute
    out = tmp_path / "new" / "run.nc"
    assert main(["run", "--set", "N=20", "--set", "R=6", "--set", "t_max=0.5", "--set", "relax_time=0",
                 "--quiet", "--out", str(out)]) == 0
    cap = capsys.readouterr()
    assert cap.err == "" and len(cap.out.strip().splitlines()) == 1 and str(out) in cap.out
    assert [p.name for p in out.parent.iterdir()] == ["run.nc"]


def test_run_reuses_the_tissue_cache(tmp_path, monkeypatch, capsys):
    """`woundheal run` builds the initial tissue once per (seed, tissue parameters) into its
    cache and reads it back afterwards, bit-identically; --no-tissue-cache builds."""
    import xarray as xr

    monkeypatch.setattr(woundheal.model.simulation, "simulate", _REAL_SIMULATE)  # undo no_compute
    monkeypatch.setenv("WOUNDHEAL_CACHE", str(tmp_path / "cache"))
    args = ["run", "--set", "N=20", "--set", "R=6", "--set", "t_max=0.5", "--set", "relax_time=0",
            "--quiet"]
    runs = {}
    for name, extra in (("cold", []), ("warm", []), ("none", ["--no-tissue-cache"]),
                        ("dir", ["--tissue-cache", str(tmp_path / "own")])):
        out = tmp_path / f"{name}.nc"
        assert main(args + extra + ["--out", str(out)]) == 0
        with xr.open_dataset(out) as ds:
            runs[name] = ds.load()
    capsys.readouterr()
    assert len(list((tmp_path / "cache" / "tissues").glob("*.npz"))) == 1
    assert len(list((tmp_path / "own").glob("*.npz"))) == 1
    assert [int(runs[k].attrs["tissue_from_cache"]) for k in ("cold", "warm", "none", "dir")] == [0, 1, 0, 0]
    for k in ("warm", "none", "dir"):
        for v in runs["cold"].data_vars:
            np.testing.assert_array_equal(runs["cold"][v].values, runs[k][v].values, err_msg=v)


def test_output_problem_accepts_new_folders_and_leaves_nothing(tmp_path):
    target = tmp_path / "new" / "sub" / "run.nc"
    assert output_problem(target) is None
    assert output_problem(tmp_path / "run.nc") is None
    assert list(tmp_path.iterdir()) == []  # neither the folders nor the probe file


# ------------------------------------------------------------------ woundheal observe: the file
def _netcdf_bytes(tmp_path):
    import xarray as xr

    p = tmp_path / "_x.nc"
    xr.Dataset({"wound_area": ("time", np.linspace(100.0, 1.0, 50)),
                "vertex_x": (("time", "v"), np.random.default_rng(0).random((50, 400)))},
               coords={"time": np.arange(50.0)}).to_netcdf(p, engine="netcdf4")
    b = p.read_bytes()
    p.unlink()
    return b


def _observe_file(case, tmp_path):
    p = tmp_path / "run.nc"
    if case == "missing":
        pass
    elif case == "folder":
        p.mkdir()
    elif case == "empty":
        p.write_bytes(b"")
    elif case == "text":
        p.write_text("time,area\n0,100\n")
    elif case == "yaml":
        p.write_text("k_p: 4\n")
    elif case == "truncated-head":
        p.write_bytes(_netcdf_bytes(tmp_path)[:2000])
    elif case == "truncated-half":
        b = _netcdf_bytes(tmp_path)
        p.write_bytes(b[: len(b) // 2])
    elif case == "other-netcdf":
        import xarray as xr

        xr.Dataset({"a": ("x", [1, 2])}).to_netcdf(p)
    elif case == "summary":
        import xarray as xr

        xr.Dataset({"closure_time": ((), 12.0)}, attrs={"description": "scalar observables"}).to_netcdf(p)
    return p


OBSERVE = {
    "missing": ["run.nc", "no such file"],
    "folder": ["run.nc", "is a folder"],
    "empty": ["run.nc", "empty file"],
    "text": ["run.nc", "not a netCDF file"],
    "yaml": ["run.nc", "not a netCDF file"],
    "truncated-head": ["run.nc", "cannot read this netCDF file", "truncated or corrupt"],
    "truncated-half": ["run.nc", "cannot read this netCDF file", "truncated or corrupt"],
    "other-netcdf": ["run.nc", "not a woundheal trajectory", "'time'"],
    "summary": ["run.nc", "not a woundheal trajectory", "a summary written by `woundheal observe --out`"],
}


@pytest.mark.parametrize("case", list(OBSERVE))
def test_observe_bad_file(case, tmp_path, capsys):
    p = _observe_file(case, tmp_path)
    line = one_line_error(["observe", p], capsys, "observe")
    for n in OBSERVE[case]:
        assert n in line, (n, line)


@pytest.mark.parametrize("args, needles", [
    (["--traction-stride", "0"], ["--traction-stride", "positive integer", "0"]),
    (["--traction-stride", "two"], ["--traction-stride", "'two'"]),
    (["--grid-spacing", "-1"], ["--grid-spacing", "[0.1, 10.0] um"]),
    (["--grid-spacing", "fine"], ["--grid-spacing", "'fine'"]),
    (["--law", "hooke"], ["--law", "'hooke'", "paper", "network"]),
], ids=["stride-0", "stride-word", "spacing-negative", "spacing-word", "law"])
def test_observe_bad_option(args, needles, tmp_path, capsys):
    p = tmp_path / "run.nc"
    p.write_text("never read")
    line = one_line_error(["observe", p, *args], capsys, "observe")
    for n in needles:
        assert n in line, (n, line)


# ------------------------------------------------------------------ woundheal track
def _frames(folder, n=3):
    from woundheal.tracker.io import write_frame_folder

    rng = np.random.default_rng(1)
    return write_frame_folder([rng.random((48, 48)).astype(np.float32) for _ in range(n)], folder)


@pytest.mark.parametrize("case", ["missing", "not-an-image", "bad-frame-in-folder", "no-images",
                                  "out-is-a-file", "out-unwritable", "pixel-size-negative", "bin-zero"])
def test_track_bad_input(case, tmp_path, unwritable_dir, capsys):
    out = tmp_path / "out"
    extra = []
    if case == "missing":
        inp, needles = tmp_path / "nope.tif", ["nope.tif", "no such file"]
    elif case == "not-an-image":
        inp = tmp_path / "frame.tif"
        inp.write_text("this is not a TIFF")
        needles = ["frame.tif", "cannot read"]
    elif case == "bad-frame-in-folder":
        inp = _frames(tmp_path / "in")
        (inp / "frame_0001.tif").write_bytes(b"broken")
        needles = ["frame_0001.tif", "cannot read"]
    elif case == "no-images":
        inp = tmp_path / "in"
        inp.mkdir()
        (inp / "notes.txt").write_text("nothing")
        needles = ["in", "no images"]
    elif case == "out-is-a-file":
        inp = _frames(tmp_path / "in")
        out.write_text("x")
        needles = [str(out), "not a folder"]
    elif case == "out-unwritable":
        inp = _frames(tmp_path / "in")
        out = unwritable_dir / "trk"
        needles = [str(unwritable_dir)]
    elif case == "pixel-size-negative":
        inp = _frames(tmp_path / "in")
        extra, needles = ["--pixel-size", "-1"], ["pixel_size", "positive"]
    else:
        inp = _frames(tmp_path / "in")
        extra, needles = ["--bin", "0"], ["bin"]
    line = one_line_error(["track", inp, "--out", out, "--quiet", *extra], capsys, "track")
    for n in needles:
        assert n in line, (n, line)
    if case != "out-is-a-file":
        assert not out.exists()


# ------------------------------------------------------------------ the real entry point
@pytest.mark.parametrize("argv, needle", [
    (["run", "--config", "{d}/bad.yaml", "--out", "{d}/run.nc"], "bad.yaml line 3: YAML syntax"),
    (["observe", "{d}/bad.yaml"], "bad.yaml: not a netCDF file"),
], ids=["run-yaml", "observe-not-netcdf"])
def test_a_real_process_prints_one_line(argv, needle, tmp_path):
    """The same through ``python -m woundheal.cli`` (no traceback from the interpreter)."""
    (tmp_path / "bad.yaml").write_text("k_p: 4\nE_s: [1\n R: 2: 3\n")
    cmd = [sys.executable, "-m", "woundheal.cli", *(a.format(d=tmp_path) for a in argv)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and needle in r.stderr, r.stderr
