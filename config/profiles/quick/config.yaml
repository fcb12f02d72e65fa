# snakemake --profile config/profiles/quick: the whole DAG with reduced grids, replicates and
# t_max (scales/quick in config/config.yaml); results go to the same results/ tree, so use a
# separate checkout or --directory for side-by-side paper and quick results.
cores: 2
scheduler: greedy
keep-going: false
printshellcmds: true
rerun-incomplete: true
# Snakemake re-evaluates its rate limit (which 2 cores never reach) once per timespan, and each
# pass stats every input of every waiting job: once a minute, not once a second (the Snakefile
# keeps one such timer pending; docs/pipeline.md, "The scheduler's own cost")
max-jobs-per-timespan: 1000/1m
config:
  - scale=quick
