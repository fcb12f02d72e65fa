"""Snakemake script: the single-cell calibration run of C03 (woundheal.calibration.calibration_summary)."""
import logging

from woundheal.calibration import calibration_summary
from woundheal.params import Params

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
calibration_summary(snakemake.params.seeds, Params().replace(**snakemake.params.overrides),  # noqa: F821
                    out=snakemake.output[0], log=logging.getLogger("woundheal.calibration"))  # noqa: F821
