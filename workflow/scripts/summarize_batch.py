"""Snakemake script: scalar observables and time series of a batch of points' replicates."""
from woundheal.pipeline.summaries import summarize_batch

summarize_batch(snakemake.params.points, snakemake.output[0], series_dt=snakemake.params.series_dt,  # noqa: F821
                log_path=snakemake.log[0])  # noqa: F821

# the job ends here: skip the collector's passes over the whole heap at exit (about 0.3 s)
from woundheal.cli import end_of_process  # noqa: E402

end_of_process()
