"""Snakemake script: track the wound in one real time-lapse (woundheal.tracker.datasets.track_configured)."""
import logging

from woundheal.tracker.datasets import track_configured

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
track_configured(snakemake.params.dataset, snakemake.output[0])  # noqa: F821
