# One job per simulation batch (woundheal.pipeline.batches): at most `batch_size` runs of points
# used by the same figures, in one process (imports and the numba cache are paid once), each run
# to its own netCDF. A rule per batch, because a rule's outputs are fixed by its wildcards and a
# batch's outputs lie in several points' folders.

localrules:
    run_index,

# resource estimates per job from the measured benchmark files (docs/cluster.md); no `group:`:
# on SLURM a batch is a job of its own, already minutes long at paper scale
from woundheal.pipeline import cluster


for _batch, _members in SIM_BATCHES.items():
    _points = [dict(params=grid.run_params(RUN[r]), replicates=list(reps),
                    out=[f"results/runs/{r}/rep{k}.nc" for k in reps]) for r, reps in _members]
    _cost = [(RUN[r], len(reps)) for r, reps in _members]

    rule:
        name:
            f"simulate_{_batch}"
        output:
            [o for p in _points for o in p["out"]],
        params:
            points=_points,
            seed_base=int(SEEDS["base"]),
            common=bool(SEEDS.get("common", True)),
            on_error=config.get("on_simulation_error", "record"),
        log:
            f"results/logs/simulate/{_batch}.log",
        benchmark:
            f"results/benchmarks/simulate/{_batch}.tsv"
        threads: 1
        # simulations first: the summaries, figures and report that wait behind them then fill
        # both cores at the end, instead of the last simulation's chain running on one
        priority: 1
        resources:
            mem_mb=cluster.simulate_batch_mem(_cost),
            runtime=cluster.simulate_batch_runtime(_cost),
        script:
            "../scripts/simulate_batch.py"


rule run_index:
    output:
        "results/runs/index.tsv",
    params:
        table=RUNS.to_dict(orient="records"),
    log:
        "results/logs/run_index.log",
    script:
        "../scripts/run_index.py"
