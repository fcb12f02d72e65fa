"""Snakemake script for the corner rules (woundheal.studies.extremes): one function per rule."""
import logging

from woundheal.studies import extremes

sm = snakemake  # noqa: F821
logging.basicConfig(filename=sm.log[0], level=logging.INFO)
log = logging.getLogger("woundheal.studies.extremes").info
tissues = "results/tissues"
if sm.rule == "corner_run":
    extremes.corner_step(sm.config, sm.wildcards.corner, sm.output[0], tissue_cache=tissues, log=log)
elif sm.rule == "corner_passive":
    extremes.passive_step(sm.config, sm.output[0], tissue_cache=tissues)
else:
    extremes.report_step(list(sm.input.runs), sm.input.passive, sm.output.csv, sm.output.png,
                         sm.output.pdf)
