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


rule summarize_figure:
    input:
        lambda w: [f"results/runs/{r}/summary.nc" for r in figure_points(w.figure)],
    output:
        "results/{figure}/summary.nc",
    params:
        table=lambda w: figure_rows(w.figure),
    log:
        "results/logs/{figure}/summarize_figure.log",
    benchmark:
        "results/benchmarks/{figure}/summarize_figure.tsv"
    threads: 1
    resources:
        mem_mb=cluster.FIGURE_MEM_MB,
        runtime=cluster.FIGURE_RUNTIME_MIN,
    group:
        "figure"
    script:
        "../scripts/summarize_figure.py"
