"""Snakemake script: simulate the replicates of one parameter point (woundheal.pipeline.runs.run_point)."""
import os
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

from woundheal.pipeline.runs import run_point  # noqa: E402

# initial tissues are cached beside the runs (results/tissues), inside the working directory:
# on a cluster without a shared file system a miss just rebuilds the tissue
cache = Path(snakemake.output[0]).parents[2] / "tissues"  # noqa: F821
run_point(snakemake.params.p, snakemake.params.replicates, snakemake.output,  # noqa: F821
          log_path=snakemake.log[0], seed_base=snakemake.params.seed_base,  # noqa: F821
          common=snakemake.params.common, on_error=snakemake.params.on_error,  # noqa: F821
          tissue_cache=cache,
          # read from the config, not a rule parameter: it changes how the files are stored, not
          # what they hold, so changing it must not make Snakemake rerun the simulations
          compression=snakemake.config.get("trajectory_compression", "integers"))  # noqa: F821

# the job ends here: skip the collector's passes over the whole heap at exit (about 0.3 s)
from woundheal.cli import end_of_process  # noqa: E402

end_of_process()
