# Videos S1-S6 (config `videos:`, docs/pipeline.md "Videos"): one render job per video from
# replicate 0 of each panel's run (woundheal.pipeline.videos; drawn by woundheal.figures.video), a
# target per video (video_s1 ... video_s6) and `videos` for all. At the paper scale every panel is
# a run the figures simulate anyway; at a reduced scale a point that a thinned grid dropped (or
# kept only without geometry) is simulated for the videos alone under results/videos/runs/.
import json as _json

from woundheal.figures import video as _video
from woundheal.pipeline import videos as _videos

try:
    VIDEO_PANELS = _videos.check_videos(config, RUNS)
except grid.ConfigError as e:
    raise WorkflowError(f"config: {e}")
VIDEOS = list(VIDEO_PANELS)
VIDEO_SET = _videos.video_settings(config)
VIDEO_RUN = _videos.video_runs(config, RUNS, VIDEO_PANELS)
# the encoder is chosen when the DAG is built: mp4 if an ffmpeg binary is found, else gif
VIDEO_EXT = _video.video_format(VIDEO_SET["format"])


def video_file(name):
    return f"results/videos/{name}.{VIDEO_EXT}"


def video_files():
    return [video_file(v) for v in VIDEOS]


def video_spec(name):
    """The JSON-safe spec of one video for woundheal.pipeline.videos.render_video_job."""
    entry = config["videos"][name]
    return dict(VIDEO_SET, title=entry.get("title", name), tractions=bool(entry.get("tractions", True)),
                columns=entry.get("columns"),
                panels=[dict(label=p["label"], source=p["source"], run_id=p["run_id"])
                        for p in VIDEO_PANELS[name]])


if VIDEO_RUN:

    rule simulate_video_run:
        output:
            f"{_videos.VIDEO_RUNS_DIR}/{{run_id}}/rep0.nc",
        wildcard_constraints:
            run_id="|".join(VIDEO_RUN),
        params:
            p=lambda w: grid.run_params(VIDEO_RUN[w.run_id]),
            replicates=[0],
            seed_base=int(SEEDS["base"]),
            common=bool(SEEDS.get("common", True)),
            on_error=config.get("on_simulation_error", "record"),
        log:
            "results/logs/videos/simulate/{run_id}.log",
        benchmark:
            "results/benchmarks/videos/simulate/{run_id}.tsv"
        threads: 1
        resources:
            mem_mb=cluster.simulate_mem(VIDEO_RUN),
            runtime=cluster.simulate_runtime(VIDEO_RUN, 1),
        script:
            "../scripts/simulate_point.py"


for _v in VIDEOS:

    rule:
        name:
            f"render_video_{_v}"
        input:
            [p["path"] for p in VIDEO_PANELS[_v]],
        output:
            report(video_file(_v), caption=f"../report/video_{_v}.rst", category="Videos"),
        params:
            spec=video_spec(_v),
        log:
            f"results/logs/videos/{_v}.log",
        benchmark:
            f"results/benchmarks/videos/{_v}.tsv"
        threads: 1
        resources:
            mem_mb=3000,
            runtime=60,
        script:
            "../scripts/render_video.py"

    rule:
        name:
            f"video_{_v}"
        input:
            video_file(_v),
        localrule: True


rule videos:
    input:
        video_files(),
    localrule: True
