"""Snakemake script: the claims report (woundheal.claims.build_report) from the figure summaries."""
import logging
from pathlib import Path

from woundheal.claims import build_report

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
build_report(Path(snakemake.output.html).parents[1], Path(snakemake.output.html).parent,  # noqa: F821
             figures=[Path(p).parent.name for p in snakemake.input],  # noqa: F821
             scale=(scale := snakemake.config.get("scale", "paper")),  # noqa: F821
             scale_spec=(snakemake.config.get("scales") or {}).get(scale))  # noqa: F821
