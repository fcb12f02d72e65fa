"""Snakemake script: the calibration study's table, landscape and chosen point
(woundheal.studies.calibration.aggregate_study)."""
import logging

from woundheal.studies.calibration import aggregate_study

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
chosen = aggregate_study(snakemake.input, snakemake.output.csv, snakemake.output.png,  # noqa: F821
                         snakemake.output.chosen)  # noqa: F821
logging.getLogger("calibration").info("chosen: %s", chosen["point"])
