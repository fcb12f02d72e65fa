# snakemake --profile config/profiles/slurm [--config scale=...] [targets]
# The workflow on a SLURM cluster through snakemake-executor-plugin-slurm (pip install
# "woundheal[cluster]"); docs/cluster.md explains every value and gives the measurements.
# Run it from a login node, in a working directory on a file system the compute nodes share
# (results/, .snakemake/ and the SLURM logs are written there); keep it alive (tmux/screen):
# it submits the jobs and polls their state. Keys are the long command-line flags; any of them
# can be overridden on the command line.
executor: slurm
# SLURM jobs submitted at once (pending ones wait in SLURM's queue, not in Snakemake)
jobs: 100
# the CPUs of one group job. Inside a SLURM job the plugin's job-step executor runs a group's
# members one after another (one srun at a time), so a group job of single-threaded rules can
# use only 1 CPU: with cores: 1 it asks for --cpus-per-task=1 and a runtime that is the sum of
# its members'; SLURM then runs as many group jobs side by side as a node has CPUs. (More cores
# would be reserved and left idle; more than a node has and the job stays pending forever.)
cores: 1
scheduler: greedy
keep-going: true
rerun-incomplete: true
printshellcmds: true
# outputs written on a compute node may appear late on the login node's view of the file system
latency-wait: 60
# no accounting database on the test cluster (tests/cluster); on a cluster that bills accounts,
# remove this and add slurm_account=<account> to default-resources
slurm-no-account: true
# job states from squeue: sacct fails without an accounting database ("accounting storage is
# disabled") and plugin 2.8 then loses track of the jobs and waits forever. squeue is reliable
# while SLURM keeps finished jobs (MinJobAge, default 300 s, >= 3 x the first status interval);
# the plugin falls back to sacct by itself where MinJobAge is shorter.
slurm-status-command: squeue
# what every rule without its own declaration asks for (the rules declare theirs, from the
# benchmark files: docs/cluster.md); SLURM's default partition unless slurm_partition= is given
default-resources:
  - runtime=10
  - mem_mb=1000
# Job groups: a figure's summary and render form a "figure" component (rule-level
# `group: "figure"` in workflow/rules), one per SLURM job. Simulations need no group: one job
# simulates a batch of at most batch_size runs (config.yaml, 20) of points used by the same
# figures, a few minutes of CPU at paper scale (docs/cluster.md). Point summaries run in
# batches of up to summary_batch_size points, one SLURM job per batch.
group-components:
  - figure=1
