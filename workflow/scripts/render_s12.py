"""Snakemake script: the S12-style figure, measured closure beside simulated closure in units of tau
(woundheal.figures.s12.render)."""
import logging

from woundheal.figures.s12 import render

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
render(dict(zip(snakemake.params.names, snakemake.input.tracks)),  # noqa: F821
       snakemake.input.simulated[0] if snakemake.input.simulated else None,  # noqa: F821
       snakemake.output.png, snakemake.output.pdf, snakemake.output.csv,  # noqa: F821
       labels=snakemake.params.labels)  # noqa: F821
