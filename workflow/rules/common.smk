# Configuration checks and the run table, built once at parse time (kept light: a dry run of the
# paper-scale DAG parses in a few seconds). Everything here is woundheal.pipeline (configuration:
# the config's checks; grid: its figures, points, run ids and seeds).
import json
import os

from snakemake.utils import validate

from woundheal.pipeline import batches, configuration, grid
from woundheal.figures import IMPLEMENTED
from woundheal.figures.fields import field_sweeps

# first the one-line message (key, value, allowed range or keys); Snakemake's validate prints the
# whole schema for an unknown key, and fills in the schema's defaults
try:
    configuration.validate_config(config, os.path.join(workflow.basedir, configuration.SCHEMA))
except grid.ConfigError as e:
    raise WorkflowError(f"config: {e}")
validate(config, schema="../schemas/config.schema.yaml")
try:
    configuration.check_config(config)
except grid.ConfigError as e:
    raise WorkflowError(f"config: {e}")

FIGURES = grid.figure_names(config)
GRIDS = {f: grid.expand_grid(config, f) for f in FIGURES}
RUNS = grid.run_table(config)
RUN = {r.run_id: r._asdict() for r in RUNS.itertuples(index=False)}
SEEDS = config["seeds"]
SERIES_DT = float(config.get("series_dt", 0.6))


wildcard_constraints:
    run_id=r"r[0-9a-f]{10}",
    batch=batches.BATCH_PATTERN,
    figure="|".join(FIGURES),


def run_files(run_id):
    n = RUN[run_id]["n_replicates"]
    return [f"results/runs/{run_id}/rep{k}.nc" for k in range(n)]


def figure_rows(figure):
    """The figure's table (JSON-safe records) for summarize_figure."""
    df = GRIDS[figure].drop(columns=["params", "scene"])
    return json.loads(df.to_json(orient="records"))


def figure_points(figure):
    return list(dict.fromkeys(GRIDS[figure]["run_id"]))


# sweeps that copy another figure's sweep (same rows): read from that figure's summary
REUSED = {f: grid.reused_sweeps(config, f, GRIDS) for f in FIGURES}
# the points each figure stacks itself (not those of the sweeps it copies)
OWN = batches.own_points(GRIDS, REUSED)

# simulations and point summaries in batches (woundheal.pipeline.batches) of points used by the
# same figures: at most batch_size runs per simulation job, summary_batch_size points per summary
SIM_BATCHES = batches.config_simulation_batches(
    config, GRIDS, own=OWN, n_replicates={r: row["n_replicates"] for r, row in RUN.items()})
SUMMARY_BATCHES = batches.config_batches(config, GRIDS, own=OWN)
BATCH_OF = batches.batch_of(SUMMARY_BATCHES)


def batch_file(batch):
    return f"results/summaries/{batch}.nc"


def figure_summary_inputs(figure):
    """The point-summary batches of the figure's own sweeps and the figure summaries it copies
    from."""
    files = dict.fromkeys(batch_file(BATCH_OF[r]) for r in OWN[figure])
    files.update(dict.fromkeys(f"results/{rf}/summary.nc" for rf, _ in REUSED[figure].values()))
    return list(files)


def figure_reuse(figure):
    return {s: [f"results/{rf}/summary.nc", rs] for s, (rf, rs) in REUSED[figure].items()}


def figure_targets(figure):
    """PNG + PDF for figures with a module, otherwise the summary only (see docs/pipeline.md)."""
    if figure in IMPLEMENTED:
        return [f"results/{figure}/{figure}.png", f"results/{figure}/{figure}.pdf"]
    return [f"results/{figure}/summary.nc"]
