"""Snakemake script: simulate one knob value of the accuracy study
(woundheal.studies.accuracy.run_knob_value)."""
import logging
import os
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from woundheal.studies.accuracy import run_knob_value  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
log = logging.getLogger("accuracy")
out = Path(snakemake.output[0])  # noqa: F821
run_knob_value(snakemake.params.p, snakemake.params.seeds, out,  # noqa: F821
               tissue_cache=out.parents[2] / "tissues",
               progress=lambda s, r: log.info("seed %s: t_c %.1f min, <SE> %.4g, %.1f s, %s",
                                              s, r["tc"], r["mean_se"], r["wall"], r["error"] or "ok"))
