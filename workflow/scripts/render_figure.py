"""Snakemake script: render one figure module to PNG and PDF."""
import logging

from woundheal.pipeline.render import render_figure

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
inp = snakemake.input  # noqa: F821
fields = list(getattr(inp, "fields", None) or [])
render_figure(snakemake.params.figure, getattr(inp, "summary", None) or inp[0],  # noqa: F821
              snakemake.output.png, snakemake.output.pdf,  # noqa: F821
              fields=fields[0] if fields else None)
