# snakemake --profile config/profiles/default (keys are the long command-line flags)
cores: 2
scheduler: greedy
keep-going: false
printshellcmds: true
rerun-incomplete: true
# Snakemake re-evaluates its rate limit (which 2 cores never reach) once per timespan, and each
# pass stats every input of every waiting job: once a minute, not once a second (the Snakefile
# keeps one such timer pending; docs/pipeline.md, "The scheduler's own cost")
max-jobs-per-timespan: 1000/1m
