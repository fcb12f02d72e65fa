# One job per parameter point and chunk of at most `batch_size` replicates: the replicates run
# in one process (imports and the numba cache are paid once), each to its own netCDF.
# Rules are generated per distinct replicate chunk (rep0-4, rep5-9, ...) because a rule's
# outputs are fixed; the run_id constraint routes each point to its chunks.

localrules:
    run_index,

# resource estimates per job from the measured benchmark files (docs/cluster.md); `group:`
# packs a point's simulations and its summary into one SLURM job (config/profiles/slurm)
from woundheal.pipeline import cluster


for (_start, _stop), _ids in CHUNKS.items():
    _tag = f"r{_start}-{_stop - 1}"

    rule:
        name:
            f"simulate_rep{_start}_{_stop - 1}"
        output:
            [f"results/runs/{{run_id}}/rep{k}.nc" for k in range(_start, _stop)],
        wildcard_constraints:
            run_id="|".join(_ids),
        params:
            p=lambda w: grid.run_params(RUN[w.run_id]),
            replicates=list(range(_start, _stop)),
            seed_base=int(SEEDS["base"]),
            common=bool(SEEDS.get("common", True)),
            on_error=config.get("on_simulation_error", "record"),
        log:
            f"results/logs/simulate/{{run_id}}.{_tag}.log",
        benchmark:
            f"results/benchmarks/simulate/{{run_id}}.{_tag}.tsv"
        threads: 1
        resources:
            mem_mb=cluster.simulate_mem(RUN),
            runtime=cluster.simulate_runtime(RUN, _stop - _start),
        group:
            "point"
        script:
            "../scripts/simulate_point.py"


rule run_index:
    output:
        "results/runs/index.tsv",
    params:
        table=RUNS.to_dict(orient="records"),
    log:
        "results/logs/run_index.log",
    script:
        "../scripts/run_index.py"
