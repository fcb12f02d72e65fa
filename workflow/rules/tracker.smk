# The wound-area tracker on real time-lapses (issue 6, docs/tracker.md "Pipeline"): one job per
# dataset (sub-folder of tracker/data, listed here at parse time) writes results/tracker/<dataset>/
# (area.csv, wound.nc, fit.json, plot, overlays, masks); render_s12 draws every dataset's A(t)/A(0)
# against t/tau beside the default simulated wounds of Fig 1G (k_p = 0, 4, 1000), tau fitted the
# same way (woundheal.tracker.fit), and writes the numbers to results/s12/s12.csv for the report.
# The default data folder is the example shipped with the package (src/woundheal/data/
# example_wound: one 11-frame series, about 5 s); ../shared/data/wound_images is the larger set
# (--config tracker='{data: ../shared/data/wound_images}'). A data folder that does not exist
# stops the workflow at parse time naming tracker/data; tracker/enabled: false switches S12 off;
# a folder without datasets gives no tracker jobs and no S12 figure in `all` (logged).
# The tracker runs at every scale: it has no simulation knob, its results do not depend on the
# scale (built once, reused), and the three shared datasets take about a minute.
import os
import re

from snakemake.logging import logger as _tlogger

from woundheal.pipeline import cluster as _tcluster
from woundheal.tracker import datasets as _tds

_TRACK_INFO = []
try:
    TRACK, _TRACK_MSGS = _tds.discover(config.get("tracker"), workflow.basedir, info=_TRACK_INFO)
except ValueError as e:  # TrackerConfigError (tracker/data), unknown keys: the message names the key
    raise WorkflowError(str(e))
for _m in _TRACK_MSGS:
    _tlogger.warning(_m)
for _m in _TRACK_INFO:
    _tlogger.info(_m)
#: the simulated side of S12: Fig 1G's default wound, k_p = 0, 4, 1000 (sweep G)
S12_SIMULATED = "results/fig1/summary.nc" if "fig1" in FIGURES else None
S12_OUTPUTS = ["results/s12/s12.png", "results/s12/s12.pdf", "results/s12/s12.csv"]


def s12_targets():
    """What `all` asks for: the S12 figure, when there is at least one dataset."""
    return S12_OUTPUTS[:2] if TRACK else []


def s12_for_report():
    """S12 files the claims report waits for: when datasets exist and the invocation builds
    everything (`all`), names s12 or a tracker output, or S12 was built before."""
    if not TRACK:
        return []
    targets = set()
    settings = getattr(workflow, "dag_settings", None)
    if settings is not None:
        targets = {str(t) for t in (getattr(settings, "targets", None) or ())}
    chosen = config.get("report_figures")
    if chosen:
        chosen = chosen.split(",") if isinstance(chosen, str) else list(chosen)
        return [S12_OUTPUTS[0], S12_OUTPUTS[2]] if "s12" in chosen else []
    wanted = (not targets or "all" in targets or "s12" in targets or "render_s12" in targets
              or any(t.startswith(("results/s12/", "results/tracker/")) for t in targets)
              or os.path.exists(S12_OUTPUTS[2]))
    return [S12_OUTPUTS[0], S12_OUTPUTS[2]] if wanted else []


wildcard_constraints:
    dataset="|".join(re.escape(d) for d in TRACK) if TRACK else r"(?!x)x",


rule track_wound:
    input:
        lambda w: TRACK[w.dataset].files,
    output:
        directory("results/tracker/{dataset}"),
    params:
        dataset=lambda w: TRACK[w.dataset].params(),
    log:
        "results/logs/tracker/{dataset}.log",
    benchmark:
        "results/benchmarks/tracker/{dataset}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=20,
    script:
        "../scripts/track_wound.py"


rule render_s12:
    input:
        tracks=expand("results/tracker/{dataset}", dataset=sorted(TRACK)),
        simulated=[S12_SIMULATED] if S12_SIMULATED else [],
    output:
        png=report("results/s12/s12.png", caption="../report/s12.rst", category="Figures",
                   subcategory="s12"),
        pdf="results/s12/s12.pdf",
        csv="results/s12/s12.csv",
    params:
        names=sorted(TRACK),
        labels={d: TRACK[d].label for d in TRACK},
    log:
        "results/logs/s12/render.log",
    benchmark:
        "results/benchmarks/s12/render.tsv"
    threads: 1
    resources:
        mem_mb=_tcluster.FIGURE_MEM_MB,
        runtime=_tcluster.FIGURE_RUNTIME_MIN,
    script:
        "../scripts/render_s12.py"


rule s12:
    input:
        rules.render_s12.output.png,
        rules.render_s12.output.pdf,
    localrule: True
