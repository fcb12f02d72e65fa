# Per point: every replicate's scalar observables and time series (woundheal.observables), in
# batches of points used by the same figures (one job and one netCDF per batch, a group per
# point), so figures sharing a point share its summary. Per figure: one netCDF with a group per
# sweep (swept parameters and `replicate` as dimensions).


rule summarize_batch:
    input:
        lambda w: [f for r in SUMMARY_BATCHES[w.batch] for f in run_files(r)],
    output:
        "results/summaries/{batch}.nc",
    params:
        points=lambda w: {r: run_files(r) for r in SUMMARY_BATCHES[w.batch]},
        series_dt=SERIES_DT,
    log:
        "results/logs/summarize/{batch}.log",
    benchmark:
        "results/benchmarks/summarize/{batch}.tsv"
    threads: 1
    resources:
        mem_mb=cluster.summarize_batch_mem(RUN, SUMMARY_BATCHES),
        runtime=cluster.summarize_batch_runtime(RUN, SUMMARY_BATCHES),
    # no `group:`: on SLURM a batch is a job of its own
    script:
        "../scripts/summarize_batch.py"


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
