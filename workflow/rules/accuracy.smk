# Speed against accuracy (issue 7, docs/accuracy.md): `snakemake -j2 accuracy`. One job per
# knob value simulates that value's seeds (config/accuracy.yaml); one job draws the error
# against wall time per knob and writes the table. Not part of `all`.
from pathlib import Path as _Path

from woundheal import accuracy as _acc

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
    localrule: True
