"""Snakemake script for the scene rules (woundheal.studies.scenes): one function per rule."""
import logging

from woundheal.studies import scenes

sm = snakemake  # noqa: F821
logging.basicConfig(filename=sm.log[0], level=logging.INFO)
log = logging.getLogger("woundheal.studies.scenes").info
tissues = "results/tissues"
if sm.rule == "scene_outputs":
    scenes.outputs_step(sm.config, sm.output[0], tissue_cache=tissues, log=log)
elif sm.rule == "scene_reduction":
    scenes.reduction_step(sm.config, sm.params.sweep, sm.output[0], tissue_cache=tissues, log=log)
else:
    scenes.report_step(sm.input.outputs, list(sm.input.reductions), sm.output.csv, sm.output.png,
                       sm.output.pdf)
