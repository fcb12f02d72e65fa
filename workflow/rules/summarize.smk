# Per point: every replicate's scalar observables and time series (woundheal.observables), one
# file per point, so figures sharing a point share its summary. Per figure: one netCDF with a
# group per sweep (swept parameters and `replicate` as dimensions).


rule summarize_point:
    input:
        lambda w: run_files(w.run_id),
    output:
        "results/runs/{run_id}/summary.nc",
    params:
        series_dt=SERIES_DT,
    log:
        "results/logs/summarize/{run_id}.log",
    benchmark:
        "results/benchmarks/summarize/{run_id}.tsv"
    threads: 1
    resources:
        mem_mb=cluster.summarize_mem(RUN),
        runtime=cluster.summarize_runtime(RUN),
    group:
        "point"
    script:
        "../scripts/summarize_point.py"


# A figure whose sweeps copy other figures' sweeps (grid.reused_sweeps: S6, S11) reads those
# figures' summaries; its summary job is kept out of the SLURM group "figure", which would
# otherwise join all those figures' summaries and renders into one group job.
_OWN = [f for f in FIGURES if not REUSED[f]]
_COPYING = [f for f in FIGURES if REUSED[f]]

for _rule, _figs, _group in (("summarize_figure", _OWN, "figure"), ("summarize_copying_figure", _COPYING, None)):
    if not _figs:
        continue

    rule:
        name:
            _rule
        input:
            lambda w: figure_summary_inputs(w.figure),
        output:
            "results/{figure}/summary.nc",
        wildcard_constraints:
            figure="|".join(_figs),
        params:
            table=lambda w: figure_rows(w.figure),
            reuse=lambda w: figure_reuse(w.figure),
        log:
            "results/logs/{figure}/summarize_figure.log",
        benchmark:
            "results/benchmarks/{figure}/summarize_figure.tsv"
        threads: 1
        resources:
            mem_mb=cluster.FIGURE_MEM_MB,
            runtime=cluster.FIGURE_RUNTIME_MIN,
        group:
            _group
        script:
            "../scripts/summarize_figure.py"
