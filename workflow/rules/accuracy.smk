# Speed against accuracy (issue 7, docs/accuracy.md): `snakemake -j2 accuracy`. One job per
# knob value simulates that value's seeds (config/accuracy.yaml); one job draws the error
# against wall time per knob and writes the table. Not part of `all`.
import re
from pathlib import Path as _Path

from woundheal.studies import accuracy as _acc

# the working directory's study if it has one (snakemake -d DIR), else the repository's
_ACC_STUDY = next(str(p) for p in (_Path("config/accuracy.yaml"),
                                   _Path(workflow.basedir) / "config" / "accuracy.yaml") if p.exists())
ACCURACY = _acc.load_study(_ACC_STUDY, config.get("scale", "paper"))
_ACC_FILES = {(k, t): f"results/accuracy/{k}/{t}.nc"
              for k, kn in ACCURACY["knobs"].items() for t in kn["tokens"]}


rule accuracy_point:
    output:
        "results/accuracy/{knob}/{value}.nc",
    wildcard_constraints:
        knob="|".join(ACCURACY["knobs"]),
    params:
        p=lambda w: ACCURACY["knobs"][w.knob]["params"][w.value],
        seeds=lambda w: ACCURACY["knobs"][w.knob]["seeds"],
    log:
        "results/logs/accuracy/{knob}/{value}.log",
    benchmark:
        "results/benchmarks/accuracy/{knob}/{value}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=240,
    script:
        "../scripts/accuracy_point.py"


rule accuracy_figure:
    input:
        list(_ACC_FILES.values()),
    output:
        png=report("results/accuracy/accuracy.png", caption="../report/accuracy.rst",
                   category="Accuracy"),
        pdf="results/accuracy/accuracy.pdf",
        csv="results/accuracy/accuracy.csv",
    params:
        study=_ACC_STUDY,
    log:
        "results/logs/accuracy/figure.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/accuracy_figure.py"


rule accuracy:
    input:
        rules.accuracy_figure.output,
        "results/accuracy/scenes.csv",
        "results/accuracy/corners.csv",
    localrule: True


# Scenes (issue 7, woundheal.studies.scenes): what each merged scene of the config costs against
# recording everything, and whether the candidate model reductions stay inside their claims'
# tolerance. Part of the `accuracy` target.
from woundheal.studies import scenes as _scenes

_SCENE_RED = {k.replace("/", "_"): k for k in _scenes.MODEL_CANDIDATES}


rule scene_outputs:
    output:
        "results/accuracy/scenes/outputs.json",
    log:
        "results/logs/accuracy/scene_outputs.log",
    threads: 1
    resources:
        mem_mb=1500,
        runtime=30,
    script:
        "../scripts/scene_step.py"


rule scene_reduction:
    output:
        "results/accuracy/scenes/{candidate}.json",
    wildcard_constraints:
        candidate="|".join(_SCENE_RED),
    params:
        sweep=lambda w: _SCENE_RED[w.candidate],
    log:
        "results/logs/accuracy/scene_{candidate}.log",
    threads: 1
    resources:
        mem_mb=1500,
        runtime=60,
    script:
        "../scripts/scene_step.py"


rule scene_report:
    input:
        outputs="results/accuracy/scenes/outputs.json",
        reductions=[f"results/accuracy/scenes/{c}.json" for c in _SCENE_RED],
    output:
        csv="results/accuracy/scenes.csv",
        png=report("results/accuracy/scenes.png", caption="../report/scenes.rst",
                   category="Accuracy"),
        pdf="results/accuracy/scenes.pdf",
    log:
        "results/logs/accuracy/scene_report.log",
    threads: 1
    script:
        "../scripts/scene_step.py"


# Stability at the extremes (issue 7, woundheal.studies.extremes): every grid corner x k_p = 0 and 1000
# run in full at dt and dt/2, and the passive-energy check. Part of the `accuracy` target.
from woundheal.studies import extremes as _ext

_CORNERS = _ext.jobs()


rule corner_run:
    output:
        "results/accuracy/corners/{corner}.json",
    wildcard_constraints:
        corner="|".join(re.escape(c) for c in _CORNERS),
    log:
        "results/logs/accuracy/corner_{corner}.log",
    threads: 1
    resources:
        mem_mb=1500,
        runtime=60,
    script:
        "../scripts/corner_step.py"


rule corner_passive:
    output:
        "results/accuracy/corners_passive.json",
    log:
        "results/logs/accuracy/corner_passive.log",
    threads: 1
    script:
        "../scripts/corner_step.py"


rule corner_report:
    input:
        runs=[f"results/accuracy/corners/{c}.json" for c in _CORNERS],
        passive="results/accuracy/corners_passive.json",
    output:
        csv="results/accuracy/corners.csv",
        png=report("results/accuracy/corners.png", caption="../report/corners.rst",
                   category="Accuracy"),
        pdf="results/accuracy/corners.pdf",
    log:
        "results/logs/accuracy/corner_report.log",
    threads: 1
    script:
        "../scripts/corner_step.py"
