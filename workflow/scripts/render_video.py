"""Snakemake script: render one video (S1-S6 Video) from its panels' trajectories
(woundheal.pipeline.videos.render_video_job)."""
import os

os.environ.setdefault("MPLBACKEND", "Agg")

from woundheal.pipeline.videos import render_video_job  # noqa: E402

render_video_job(snakemake.params.spec, list(snakemake.input), snakemake.output[0],  # noqa: F821
                 log_path=snakemake.log[0])  # noqa: F821
