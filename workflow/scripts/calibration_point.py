"""Snakemake script: one point of the calibration study (woundheal.studies.calibration.run_study_point)."""
import logging
import os
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from woundheal.studies.calibration import run_study_point  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
out = Path(snakemake.output[0])  # noqa: F821
run_study_point(snakemake.params.point, snakemake.params.study, out,  # noqa: F821
                log=logging.getLogger("calibration"), tissue_cache=out.parents[2] / "tissues")
