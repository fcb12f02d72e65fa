# woundheal: the pipeline that simulates every sweep of the paper and renders its figures.
#   snakemake -n                      # dry run of the paper-scale DAG
#   snakemake                         # everything (profile config/profiles/default: 2 cores, greedy)
#   snakemake --profile config/profiles/quick     # reduced grids: the whole DAG in minutes
#   snakemake fig3 s8                 # some figures
#   snakemake --report results/report.html
#   snakemake -j2 accuracy            # speed against accuracy per resolution knob (docs/accuracy.md)
#   snakemake -j2 calibrate           # the calibration study of the open choices (docs/model.md, "Readings")
#   snakemake report                  # the claims report (results/report/index.html) from the figures built
#   snakemake -j2 videos              # S1-S6 Video (results/videos/s1.mp4 ...; video_s1 ... for one)
#   snakemake s12                     # real time-lapses tracked (results/tracker/) beside the simulated A(t)
# The logic lives in woundheal.pipeline (tested without Snakemake); see docs/pipeline.md.
import os

from snakemake.utils import min_version

min_version("9.0")

# Snakemake 9 wakes its scheduler once a second per finished job, each pass stat-ing every input
# of every waiting job: at most one pending wake-up instead (woundheal.pipeline.scheduler)
from snakemake.logging import logger as _slogger

from woundheal.pipeline.scheduler import single_reevaluation_timer

if not single_reevaluation_timer():
    _slogger.warning("woundheal: Snakemake's scheduler is not the one woundheal.pipeline.scheduler "
                     "patches; its re-evaluation timers are left as they are")

# a YAML error in config/config.yaml as one line naming the file and line (Snakemake names neither)
from woundheal.pipeline.configuration import ConfigError, read_config_file

if os.path.exists("config/config.yaml"):
    try:
        read_config_file("config/config.yaml")
    except ConfigError as e:
        raise WorkflowError(f"config: {e}")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/tracker.smk"


rule all:
    input:
        "results/runs/index.tsv",
        [t for f in FIGURES for t in figure_targets(f)],
        s12_targets(),
        "results/report/index.html",
        lambda wildcards: video_files(),  # S1-S6 Video (workflow/rules/videos.smk)
    default_target: True


include: "workflow/rules/simulate.smk"
include: "workflow/rules/summarize.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/accuracy.smk"
include: "workflow/rules/videos.smk"
include: "workflow/rules/calibrate.smk"
