"""Snakemake script: one figure's summary (a netCDF group per sweep)."""
import logging

from woundheal.pipeline.summaries import summarize_figure

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
summarize_figure(snakemake.input, snakemake.params.table, snakemake.output[0],  # noqa: F821
                 reuse={k: tuple(v) for k, v in snakemake.params.reuse.items()})  # noqa: F821
