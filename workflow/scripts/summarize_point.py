"""Snakemake script: scalar observables and time series of one point's replicates."""
from woundheal.pipeline.summaries import summarize_point

summarize_point(snakemake.input, snakemake.output[0], series_dt=snakemake.params.series_dt,  # noqa: F821
                log_path=snakemake.log[0])  # noqa: F821
