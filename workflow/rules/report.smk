# The comparison report: every claim of paper-spec.md section 2 checked on the figure summaries
# (woundheal.claims, docs/claims.md). `snakemake report` reads the figure summaries that exist when
# the DAG is built, plus those of figures named as targets of the same invocation
# (`snakemake fig1 fig3 report`); the default target (`all`) waits for every figure.
# `--config report_figures=fig1,fig3` fixes the list. Claims whose figure is absent are NOT RUN.
# S12 (measured against simulated closure, tracker.smk) is shown when results/s12 exists.
import os


def report_figures():
    chosen = config.get("report_figures")
    if chosen:
        chosen = chosen.split(",") if isinstance(chosen, str) else list(chosen)
        return [f for f in FIGURES if f in chosen]
    targets = set()
    settings = getattr(workflow, "dag_settings", None)
    if settings is not None:
        targets = {str(t) for t in (getattr(settings, "targets", None) or ())}
    if not targets or "all" in targets:
        return list(FIGURES)
    named = {f for f in FIGURES if f in targets or any(t.startswith(f"results/{f}/") for t in targets)}
    return [f for f in FIGURES if f in named or os.path.exists(f"results/{f}/summary.nc")]


rule calibration:
    # C03: an isolated crawling cell with fixed polarity, one run per seed (about 10 s each), as
    # the pseudo-figure "methods" that the claim checks read (woundheal.studies.calibration)
    output:
        "results/methods/summary.nc",
    params:
        seeds=[grid.seed_for(None, k, SEEDS["base"], SEEDS.get("common", True)) for k in range(3)],
        overrides=config.get("defaults", {}),
    log:
        "results/logs/methods/calibration.log",
    benchmark:
        "results/benchmarks/methods/calibration.tsv"
    script:
        "../scripts/calibration.py"


rule claims_report:
    input:
        # the S12 figure and its table (tracker.smk) when there are tracked datasets and S12 is
        # built or asked for; without data the report builds without them
        lambda w: [f"results/{f}/summary.nc" for f in report_figures()] + s12_for_report(),
        rules.calibration.output,
    output:
        html=report("results/report/index.html", caption="../report/claims.rst", category="Claims"),
        csv=report("results/report/claims.csv", caption="../report/claims.rst", category="Claims"),
    log:
        "results/logs/report/claims.log",
    benchmark:
        "results/benchmarks/report/claims.tsv"
    script:
        "../scripts/report.py"


rule report:
    input:
        rules.claims_report.output.html,
    localrule: True
