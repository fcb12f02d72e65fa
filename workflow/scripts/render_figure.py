"""Snakemake script: render one figure module to PNG and PDF."""
import logging

from woundheal.pipeline import render_figure

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
render_figure(snakemake.params.figure, snakemake.input[0], snakemake.output.png,  # noqa: F821
              snakemake.output.pdf)  # noqa: F821
