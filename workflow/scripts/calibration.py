"""Snakemake script: the single-cell calibration run of C03
(woundheal.studies.calibration.calibration_summary)."""
import logging

from woundheal.model.params import Params
from woundheal.studies.calibration import calibration_summary

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
calibration_summary(snakemake.params.seeds, Params().replace(**snakemake.params.overrides),  # noqa: F821
                    out=snakemake.output[0], log=logging.getLogger("woundheal.studies.calibration"))  # noqa: F821
