"""Snakemake script: simulate a batch of runs, one or more replicates of one or more parameter
points (woundheal.pipeline.runs.run_batch)."""
import os
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

from woundheal.pipeline.runs import run_batch  # noqa: E402

# initial tissues are cached beside the runs (results/tissues), inside the working directory:
# on a cluster without a shared file system a miss just rebuilds the tissue
cache = Path(snakemake.output[0]).parents[2] / "tissues"  # noqa: F821
run_batch(snakemake.params.points, log_path=snakemake.log[0],  # noqa: F821
          seed_base=snakemake.params.seed_base, common=snakemake.params.common,  # noqa: F821
          on_error=snakemake.params.on_error, tissue_cache=cache,  # noqa: F821
          # read from the config, not a rule parameter: it changes how the files are stored, not
          # what they hold, so changing it must not make Snakemake rerun the simulations
          compression=snakemake.config.get("trajectory_compression", "integers"))  # noqa: F821

# the job ends here: skip the collector's passes over the whole heap at exit (about 0.3 s)
from woundheal.cli import end_of_process  # noqa: E402

end_of_process()
