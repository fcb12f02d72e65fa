# snakemake --profile config/profiles/quick: the whole DAG with reduced grids, replicates and
# t_max (scales/quick in config/config.yaml); results go to the same results/ tree, so use a
# separate checkout or --directory for side-by-side paper and quick results.
cores: 2
scheduler: greedy
keep-going: false
printshellcmds: true
rerun-incomplete: true
config:
  - scale=quick
