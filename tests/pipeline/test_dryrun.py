"""`snakemake -n` of the full paper-scale DAG lists the runs the run table expects."""
import re

from woundheal.pipeline.batches import BATCH_PATTERN, DEFAULT_BATCH_RUNS, config_batches, config_simulation_batches
from woundheal.pipeline.grid import figure_names, run_table

from .conftest import snakemake, workdir_with_config


def job_stats(text):
    """{rule: count} from Snakemake's 'Job stats' table."""
    block = text[text.index("Job stats:"):]
    stats = {}
    for line in block.splitlines()[3:]:
        m = re.match(r"^(\S+)\s+(\d+)$", line.strip())
        if not m:
            break
        stats[m.group(1)] = int(m.group(2))
    return stats


def simulation_rules(stats):
    """{batch: count} of the simulation rules (one per batch, ``simulate_<batch>``)."""
    return {rule[len("simulate_"):]: count for rule, count in stats.items()
            if re.fullmatch(f"simulate_{BATCH_PATTERN}", rule)}


def test_paper_dag_dry_run(tmp_path, config):
    wd = workdir_with_config(tmp_path)
    r = snakemake(wd, "-n", timeout=600)
    stats = job_stats(r.stdout)
    table = run_table(config)
    sims = config_simulation_batches(config)
    jobs = simulation_rules(stats)
    n_runs = sum(len(reps) for b in jobs for _, reps in sims[b])
    print(f"\nsnakemake -n (paper scale): {stats.get('total')} jobs, {n_runs} simulation runs in "
          f"{sum(jobs.values())} simulation jobs, {stats.get('summarize_batch')} jobs of point summaries")
    # every batch is one job, and the jobs simulate every run once, at most batch_size each
    assert set(jobs) == set(sims) and set(jobs.values()) == {1}
    assert n_runs == table.n_replicates.sum() == 1650
    assert max(sum(map(len, (r for _, r in m))) for m in sims.values()) <= config.get("batch_size", DEFAULT_BATCH_RUNS)
    assert len(jobs) < 1650 / 15
    batches = config_batches(config)
    assert stats["summarize_batch"] == len(batches) < len(table) / 8
    assert sum(map(len, batches.values())) == len(table)
    # S6 and S11 copy their sweeps from other figures' summaries (grid.reused_sweeps)
    assert stats["summarize_copying_figure"] == 2
    assert stats["summarize_figure"] + stats["summarize_copying_figure"] == len(figure_names(config))
    assert "all" in stats and "run_index" in stats
    # simulations run before the jobs that wait on them (priority 1, every simulation job only)
    blocks = re.split(r"^(?=(?:local)?rule \S+:$)", r.stdout, flags=re.M)[1:]
    prio = [b for b in blocks if re.search(r"priority: 1\b", b)]
    assert len(prio) == len(jobs)
    assert all(re.search(r"rule simulate_" + BATCH_PATTERN, b) for b in prio)


def test_report_figures_key_is_accepted(tmp_path):
    """`--config report_figures=fig1` (workflow/rules/report.smk) passes the config schema and
    limits the report to that figure's summary."""
    wd = workdir_with_config(tmp_path)
    r = snakemake(wd, "-n", "--config", "report_figures=fig1", "--", "report", timeout=600)
    out = r.stdout + r.stderr
    assert "summarize_figure" in out and "claims_report" in out
    assert "results/fig3/summary.nc" not in out
