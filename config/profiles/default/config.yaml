# snakemake --profile config/profiles/default (keys are the long command-line flags)
cores: 2
scheduler: greedy
keep-going: false
printshellcmds: true
rerun-incomplete: true
