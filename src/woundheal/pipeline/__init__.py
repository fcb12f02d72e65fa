"""The pipeline's logic, under the Snakemake workflow (top-level ``Snakefile``,
``workflow/rules/*.smk``, ``workflow/scripts/*.py``): the rules and scripts only call these
modules, so everything here runs and is tested without Snakemake (docs/pipeline.md).

- :mod:`.grid`: figures, sweeps and points of a config; run identity (:func:`~.grid.run_id`) and
  seeds (:func:`~.grid.seed_for`); the run table the workflow's DAG is built from.
- :mod:`.configuration`: the config file read, checked against the schema and against the
  model's parameters (:func:`~.configuration.load_config`).
- :mod:`.runs`: the runs of one or more points simulated in one job (:func:`~.runs.run_batch`,
  :func:`~.runs.run_point`).
- :mod:`.batches`: which runs one simulation job simulates, which points one summary job
  summarizes.
- :mod:`.summaries`: per-point and per-figure summaries of the runs.
- :mod:`.render`: a figure's trajectory fields and its PNG/PDF.
- :mod:`.videos`: the videos' panels resolved to runs, and the render job of one video.
- :mod:`.cluster`: the jobs' resource requests on a cluster.
- :mod:`.joblog`: a job's log.

``python -m woundheal.pipeline count|table`` prints the pipeline's size or run table.
"""
