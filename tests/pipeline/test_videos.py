"""Videos S1-S6: frame data, MP4 (ffmpeg) and GIF (fallback) encoding from a tiny simulated
trajectory, the `videos:` config checks, panel resolution to the figures' runs, and the
Snakemake targets (dry runs)."""
import copy
import json
import shutil
import subprocess

import numpy as np
import pytest

from woundheal.figures import video
from woundheal.pipeline.configuration import load_config
from woundheal.pipeline.batches import config_simulation_batches
from woundheal.pipeline.grid import ConfigError, expand_grid, run_table
from woundheal.pipeline.runs import failed_run
from woundheal.pipeline.videos import (VIDEO_RUNS_DIR, VIDEO_SETTINGS, check_videos, render_video_job,
                                       video_runs)

from .conftest import snakemake, workdir_with_config
from .test_dryrun import job_stats

# 1.5 simulated min: 25 steps, 4 frames with geometry and substrate displacements
TINY = dict(N=30, t_max=1.5, relax_time=0.5, output_geometry=True, output_substrate=True,
            substrate_every=1, k_p=4.0)


@pytest.fixture(scope="module")
def trajectories(tmp_path_factory):
    """Two tiny runs with geometry (mixed with substrate; purse-string without)."""
    from woundheal import Params, simulate
    from woundheal.model.trajectory import write

    d = tmp_path_factory.mktemp("video_runs")
    mixed = write(simulate(Params(**TINY), seed=1), d / "mixed.nc")
    purse = write(simulate(Params(**dict(TINY, k_p=1000.0, output_substrate=False)), seed=2), d / "ps.nc")
    return mixed, purse


# ------------------------------------------------------------------ frame data
def test_panel_frame_and_tractions(trajectories):
    from woundheal.observables import frames

    f = frames(trajectories[0])
    for t in range(f.n_frames):
        d = video.panel_frame(f, t)
        assert len(d["cells"]) == f.n_cells == d["mode"].size
        assert all(c.shape[1] == 2 and (c.shape[0] == 0 or c.shape[0] >= 3) for c in d["cells"])
        assert d["wound"] and all(w.shape[0] >= 3 for w in d["wound"])
        assert d["cable"].ndim == 3 and d["cable"].shape[1:] == (2, 2)
        assert np.isclose(d["time"], f.time[t])
    arrows = video.traction_arrows(f, f.n_frames - 1, spacing=4.0, window=(-30, 30, -30, 30))
    assert arrows is not None and arrows["x"].size > 0
    assert np.all(np.abs(arrows["x"]) <= 30) and np.all(np.isfinite(arrows["tx"]))
    assert video.traction_arrows(frames(trajectories[1]), 0) is None  # no substrate stored


def test_cable_is_drawn_on_purse_string_edges(trajectories):
    from woundheal.observables import frames

    f = frames(trajectories[1])  # k_p = 1000: the leading edge switches within a few steps
    t = f.n_frames - 1
    d = video.panel_frame(f, t)
    assert (f.mode[t] == video.PS).any()
    assert d["cable"].shape[0] > 0
    ends = d["cable"].reshape(-1, 2)
    lx, ly, _ = f.loop_xy(t)
    # every cable end is a wound-loop vertex
    dist = np.min(np.hypot(ends[:, None, 0] - lx[None], ends[:, None, 1] - ly[None]), axis=1)
    assert np.allclose(dist, 0.0)


def test_video_times_subsample():
    t = video.video_times([30.0, 12.0], [301, 121], max_frames=150)
    assert t.size == 150 and t[0] == 0.0 and t[-1] == pytest.approx(30.0)
    assert video.video_times([3.0], [4], max_frames=150).size == 4
    assert video.video_times([0.0], [1]).size == 1


# ------------------------------------------------------------------ encoding
def _ffprobe_frames(path):
    exe = shutil.which("ffprobe")
    if exe is None:
        return None
    r = subprocess.run([exe, "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=codec_name,nb_read_frames,width,height", "-of", "json", str(path)],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout)["streams"][0]


@pytest.mark.skipif(video.find_ffmpeg() is None, reason="no ffmpeg binary (videos fall back to GIF)")
def test_render_mp4(trajectories, tmp_path, caplog):
    panels = [video.PanelSpec(trajectories[0], "mixed"), video.PanelSpec(trajectories[1], "PS")]
    with caplog.at_level("INFO", logger="woundheal.video"):
        out = video.render_video(panels, tmp_path / "v.mp4", title="test", fps=10, dpi=50,
                                 panel_size=3.0, log_every=1)
    assert out == tmp_path / "v.mp4" and out.stat().st_size > 1000
    assert not list(tmp_path.glob("*.tmp-*"))
    from woundheal.observables import frames

    n = max(frames(t).n_frames for t in trajectories)  # the longest panel's frames (< max_frames)
    assert n >= 3 and f"frame {n}/{n}" in caplog.text
    info = _ffprobe_frames(out)
    if info is not None:
        assert info["codec_name"] == "h264"
        assert int(info["nb_read_frames"]) == n
        assert int(info["width"]) % 2 == 0 and int(info["height"]) % 2 == 0
    else:  # ffmpeg without ffprobe: at least an MP4 container
        assert out.read_bytes()[4:8] == b"ftyp"


def test_gif_fallback_without_ffmpeg(trajectories, tmp_path, monkeypatch):
    from PIL import Image

    monkeypatch.setattr(video, "find_ffmpeg", lambda: None)
    assert video.video_format("auto") == "gif"
    assert video.video_format("mp4") == "mp4"
    with pytest.raises(RuntimeError, match="ffmpeg"):
        video.video_writer(None, tmp_path / "x.mp4")
    out = video.render_video([video.PanelSpec(trajectories[0], "mixed")], tmp_path / "v.mp4",
                             dpi=40, panel_size=3.0, max_frames=2)
    assert out == tmp_path / "v.gif" and out.stat().st_size > 0
    with Image.open(out) as im:
        assert im.format == "GIF" and im.n_frames == 2
    assert not list(tmp_path.glob("*.tmp-*"))


def test_failed_run_panel_and_job(trajectories, tmp_path, monkeypatch):
    """A failed run's record becomes a captioned empty panel; render_video_job logs per panel."""
    from woundheal import Params
    from woundheal.model.tissue import TissueError
    from woundheal.model.trajectory import write

    monkeypatch.setattr(video, "find_ffmpeg", lambda: None)
    failed = write(failed_run(Params(), 1, "rdeadbeef00", 0, TissueError("no annulus")),
                   tmp_path / "failed.nc")
    spec = dict(VIDEO_SETTINGS, title="t", tractions=True, columns=None, dpi=40,
                panel_size=2.0, panels=[dict(label="ok", source="tiny", run_id="r0"),
                                        dict(label="bad", source="failed", run_id="r1")])
    out = render_video_job(spec, [trajectories[0], failed], tmp_path / "s9.gif",
                           log_path=tmp_path / "log.txt")
    assert out.exists()
    log = (tmp_path / "log.txt").read_text()
    assert "panel 'bad': failed" in log and "wrote" in log
    with pytest.raises(ValueError, match="every run failed"):
        video.render_video([video.PanelSpec(failed, "bad")], tmp_path / "x.gif")


# ------------------------------------------------------------------ configuration
def test_videos_use_the_figures_runs(config):
    """At the paper scale every panel is replicate 0 of a figure's run with geometry."""
    panels = check_videos(config)
    assert list(panels) == ["s1", "s2", "s3", "s4", "s5", "s6"]
    assert video_runs(config, panels=panels) == {}
    grid = {f: expand_grid(config, f) for f in ("fig1", "s2", "fig4", "s5", "fig2")}

    def rid(fig, sweep, **sel):
        g = grid[fig][grid[fig].sweep == sweep]
        for k, v in sel.items():
            g = g[g[k] == v]
        assert g.run_id.nunique() == 1
        return g.run_id.iloc[0]

    assert panels["s1"][0]["run_id"] == rid("fig1", "CF") == rid("s2", "AD", mode="M")
    assert panels["s2"][0]["run_id"] == rid("s2", "AD", mode="PS")
    assert panels["s3"][0]["run_id"] == rid("s2", "AD", mode="C")
    assert [p["run_id"] for p in panels["s4"]] == (
        [rid("fig4", "AB", mode=m) for m in "C PS M".split()]
        + [rid("s5", "AC", mode=m) for m in "C PS M".split()])
    assert [p["run_id"] for p in panels["s5"]] == [rid("fig2", "FG", mode=m) for m in "C PS M CS".split()]
    table = run_table(config).set_index("run_id")
    for ps in panels.values():
        for p in ps:
            assert p["in_table"] and p["path"] == f"results/runs/{p['run_id']}/rep0.nc"
            assert json.loads(table.loc[p["run_id"], "scene"])["output_geometry"]
    assert [p["run_id"] for p in panels["s6"]] == [rid("fig4", "CDE", p0=p0, k_p=4.0) for p0 in (2.6, 4.6)]


def test_reduced_scale_simulates_dropped_points_for_the_videos():
    cfg = load_config(None, {"scale": "tiny"})
    panels = check_videos(cfg)
    runs = video_runs(cfg, panels=panels)
    assert runs  # the tiny grids keep 2 modes and 2 k_p values
    table = run_table(cfg)
    for ps in panels.values():
        for p in ps:
            if not p["in_table"]:
                assert p["path"].startswith(VIDEO_RUNS_DIR) and p["run_id"] in runs
                assert json.loads(runs[p["run_id"]]["scene"])["output_geometry"]
    # a video-only run id may equal a figure's run without geometry: its own folder, no clash
    assert all(f"{VIDEO_RUNS_DIR}/{r}" != f"results/runs/{r}" for r in runs)
    # the selected physics is kept: S2 is purse-string at every scale
    s2 = json.loads(panels["s2"][0]["run"]["params"] if "run" in panels["s2"][0]
                    else table.set_index("run_id").loc[panels["s2"][0]["run_id"], "params"])
    assert s2["k_p"] == 1000.0 and s2["N"] == 40


def _params_panel(video_entry, params):
    video_entry["panels"][0] = {"params": params, "label": "explicit"}


@pytest.mark.parametrize("mutate, needle", [
    (lambda v: v["s4"]["panels"][1].update(sweep="fig4/ZZ"), ["videos/s4/panels[1]", "fig4/ZZ", "fig4/AB"]),
    (lambda v: v["s2"]["panels"][0].update(sweep="fig9/AD"), ["videos/s2/panels[0]", "fig9/AD"]),
    (lambda v: v["s2"]["panels"][0].update(select={"mode": "XX"}), ["videos/s2/panels[0]", "XX", "matches no run"]),
    (lambda v: v["s6"]["panels"][1].update(select={"p0": 9.9, "k_p": 4.0}), ["videos/s6/panels[1]", "9.9", "fig4/CDE"]),
    (lambda v: v["s6"]["panels"][0].update(select={"p0": 2.6}), ["videos/s6/panels[0]", "k_p"]),
    (lambda v: v["s3"]["panels"][0].update(select={"mode": "C", "E_s": 4.0}), ["videos/s3/panels[0]", "E_s", "not swept"]),
    (lambda v: v["s3"]["panels"][0].update(sweep="fig2/AB", select={"R": 15.0, "k_p": 0.0}),
     ["videos/s3/panels[0]", "fig2/AB", "geometry"]),
    (lambda v: _params_panel(v["s1"], {"k_p": 7.0}), ["videos/s1/panels[0]", "k_p=7.0", "matches no run"]),
    # fig2/AB (R = 10, k_p = 1000) records no geometry
    (lambda v: _params_panel(v["s1"], {"R": 10.0, "k_p": 1000.0}), ["videos/s1/panels[0]", "geometry"]),
    (lambda v: v["s1"]["panels"][0].update(params={"k_p": 4.0}), ["videos/s1/panels[0]", "not both"]),
])
def test_video_panels_errors_name_video_and_panel(mutate, needle, config):
    cfg = copy.deepcopy(config)
    mutate(cfg["videos"])
    with pytest.raises(ConfigError) as e:
        check_videos(cfg)
    for n in needle:
        assert n in str(e.value), str(e.value)


def test_explicit_params_panel(config):
    cfg = copy.deepcopy(config)
    cfg["videos"]["s2"]["panels"][0] = {"params": {"k_p": 1000.0}, "label": "PS"}
    p = check_videos(cfg)["s2"][0]
    assert p["run_id"] == check_videos(config)["s2"][0]["run_id"] and p["in_table"]


# ------------------------------------------------------------------ Snakemake
def test_dry_run_lists_the_render_jobs(tmp_path, config):
    wd = workdir_with_config(tmp_path)
    r = snakemake(wd, "-n", "videos", timeout=600)
    stats = job_stats(r.stdout)
    for v in ("s1", "s2", "s3", "s4", "s5", "s6"):
        assert stats.get(f"render_video_{v}") == 1, stats
    assert "simulate_video_run" not in stats  # paper scale: only the figures' runs
    ext = video.video_format("auto")
    assert f"results/videos/s4.{ext}" in r.stdout
    # one video: its render job and the runs of its panels only
    r = snakemake(wd, "-n", "video_s6", timeout=600)
    stats = job_stats(r.stdout)
    assert stats.get("render_video_s6") == 1 and "render_video_s1" not in stats
    # only the simulation batches that hold its panels' runs (replicate 0 of 2 points)
    panels = {p["run_id"] for p in check_videos(config)["s6"]}
    want = {b for b, m in config_simulation_batches(config).items() if any(r in panels and 0 in ks for r, ks in m)}
    assert {k[len("simulate_"):] for k in stats if k.startswith("simulate_")} == want and len(panels) == 2
    # `all` includes the videos; tiny scale simulates the dropped points for the videos alone
    r = snakemake(wd, "-n", "--config", "scale=tiny", timeout=600)
    stats = job_stats(r.stdout)
    assert all(stats.get(f"render_video_{v}") == 1 for v in ("s1", "s2", "s3", "s4", "s5", "s6"))
    assert stats.get("simulate_video_run", 0) >= 1


def test_snakemake_stops_naming_the_video_panel(tmp_path):
    wd = workdir_with_config(tmp_path, extra="videos:\n  s3:\n    panels:\n      - {sweep: s2/AD, select: {mode: Q}}\n")
    r = snakemake(wd, "-n", "--configfile", "extra.yaml", check=False, timeout=300)
    assert r.returncode != 0
    out = r.stdout + r.stderr
    assert "videos/s3/panels[0]" in out and "Q" in out, out[-2000:]
