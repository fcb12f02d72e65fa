"""Snakemake script: the speed-against-accuracy figure and table
(woundheal.studies.accuracy.write_accuracy)."""
import logging

from woundheal.studies.accuracy import load_study, write_accuracy

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
study = load_study(snakemake.params.study,  # noqa: F821
                   snakemake.config.get("scale", "paper"))  # noqa: F821
files = {(k, t): f"results/accuracy/{k}/{t}.nc" for k, kn in study["knobs"].items() for t in kn["tokens"]}
write_accuracy(study, files, snakemake.output.png, snakemake.output.csv, snakemake.output.pdf)  # noqa: F821
