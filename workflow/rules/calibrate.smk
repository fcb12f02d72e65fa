# The calibration study (config/calibration.yaml; woundheal.studies.calibration; docs/model.md,
# "Readings"): `snakemake -j2 calibrate`. One job per point calibrates f_p (C03) and runs the
# anchor runs; one job tabulates, draws the landscape and names the chosen point. Not part of `all`.
from pathlib import Path as _CPath

from woundheal.studies import calibration as _cal

_CAL_STUDY = next(str(p) for p in (_CPath("config/calibration.yaml"),
                                   _CPath(workflow.basedir) / "config" / "calibration.yaml") if p.exists())
CALIBRATION = _cal.load_study(_CAL_STUDY, config.get("scale", "paper"))


rule calibration_point:
    output:
        "results/calibration/points/{point}.json",
    wildcard_constraints:
        point="|".join(CALIBRATION["points"]),
    params:
        point=lambda w: CALIBRATION["points"][w.point],
        study=CALIBRATION,
    log:
        "results/logs/calibration/{point}.log",
    benchmark:
        "results/benchmarks/calibration/{point}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=60,
    script:
        "../scripts/calibration_point.py"


rule calibration_landscape:
    input:
        expand("results/calibration/points/{point}.json", point=list(CALIBRATION["points"])),
    output:
        csv="results/calibration/points.csv",
        png=report("results/calibration/landscape.png", caption="../report/calibration.rst",
                   category="Calibration"),
        chosen="results/calibration/chosen.json",
    log:
        "results/logs/calibration/landscape.log",
    script:
        "../scripts/calibration_landscape.py"


rule calibrate:
    input:
        rules.calibration_landscape.output,
    localrule: True
