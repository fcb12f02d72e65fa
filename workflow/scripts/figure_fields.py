"""Snakemake script: the trajectory-derived panel data of one figure (woundheal.figures.fields)."""
from woundheal.pipeline.render import figure_fields

figure_fields(snakemake.wildcards.figure, snakemake.params.table, list(snakemake.input),  # noqa: F821
              snakemake.output[0], log_path=snakemake.log[0])  # noqa: F821
