# woundheal: the pipeline that simulates every sweep of the paper and renders its figures.
#   snakemake -n                      # dry run of the paper-scale DAG
#   snakemake                         # everything (profile config/profiles/default: 2 cores, greedy)
#   snakemake --profile config/profiles/quick     # reduced grids: the whole DAG in minutes
#   snakemake fig3 s8                 # some figures
#   snakemake --report results/report.html
# The logic lives in woundheal.pipeline (tested without Snakemake); see docs/pipeline.md.
from snakemake.utils import min_version

min_version("9.0")

configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"


rule all:
    input:
        "results/runs/index.tsv",
        [t for f in FIGURES for t in figure_targets(f)],
    default_target: True


include: "workflow/rules/simulate.smk"
include: "workflow/rules/summarize.smk"
include: "workflow/rules/figures.smk"
