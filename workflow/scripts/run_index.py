"""Snakemake script: the table of every distinct run (id, replicates, parameters, users)."""
import pandas as pd

pd.DataFrame(snakemake.params.table).to_csv(snakemake.output[0], sep="\t", index=False)  # noqa: F821
