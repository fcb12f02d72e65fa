"""The resource requests of workflow jobs (woundheal.pipeline.cluster) cover what the benchmark files
measured (docs/cluster.md), grow with what drives the cost, and double on a retry. No SLURM."""
import json

import pytest

from woundheal.pipeline import cluster

# measured paper-scale jobs (results/benchmarks, 5 replicates of censored 6,000-step runs):
# scene, N, CPU s of the simulation job, its max_rss MB, summary max_rss MB (None: not measured)
MEASURED = [
    ({}, 150, 90.5, 259, None),
    ({"output_geometry": True}, 150, 138.8, 625, 761),
    ({"output_geometry": True, "output_substrate": True, "substrate_every": 1}, 150, 155.1, 1022, 2736),
    ({"output_substrate": True, "substrate_every": 10}, 250, 181.8, 333, None),
]


def row(params=None, scene=None, n_replicates=5):
    scene = {"frame_interval": 10, "output_geometry": False, "output_substrate": False,
             "strain_energy_every": 1, "substrate_every": 10, **(scene or {})}
    return {"params": json.dumps(params or {}), "scene": json.dumps(scene),
            "n_replicates": n_replicates}


@pytest.mark.parametrize("scene,n,cpu_s,rss,summary_rss", MEASURED)
def test_requests_cover_measurements(scene, n, cpu_s, rss, summary_rss):
    r = row({"N": n} if n != 150 else {}, scene)
    assert cluster.simulate_mem_mb(r) >= 1.3 * rss
    assert cluster.simulate_runtime_min(r, 5) * 60 >= 2 * cpu_s
    if summary_rss:
        r10 = dict(r, n_replicates=10)
        assert cluster.summarize_mem_mb(r10) >= 1.3 * summary_rss


def test_requests_grow_with_cost():
    base = row()
    assert cluster.simulate_mem_mb(row(scene={"output_geometry": True})) > cluster.simulate_mem_mb(base)
    assert cluster.simulate_runtime_min(row({"N": 250}), 5) > cluster.simulate_runtime_min(base, 5)
    assert cluster.simulate_runtime_min(base, 5) > cluster.simulate_runtime_min(base, 1)
    assert cluster.simulate_runtime_min(row({"t_max": 3.0, "N": 40}), 1) == 2  # floor: 2 min
    assert cluster.max_steps(base) == 6000


def test_retry_doubles():
    r = row(scene={"output_geometry": True})
    assert cluster.simulate_mem_mb(r, attempt=2) >= 2 * cluster.simulate_mem_mb(r) - 100
    assert cluster.simulate_runtime_min(r, 5, attempt=2) >= 2 * cluster.simulate_runtime_min(r, 5) - 1


def test_snakemake_callables():
    """The resource callables look the run up by the job's ``run_id`` wildcard and pass Snakemake's
    attempt on: two runs of different cost get different requests, a retry doubles them, an unknown
    run id is an error (not a default request), and the rules use them."""
    from pathlib import Path

    runs = {"rA": row(), "rB": row({"N": 250}, {"output_geometry": True, "output_substrate": True,
                                                "substrate_every": 1})}

    class W:
        def __init__(self, rid):
            self.run_id = rid

    class B:
        def __init__(self, batch):
            self.batch = batch

    a, b = W("rA"), W("rB")
    batches = {"bA": ["rA"], "bB": ["rB"], "bAB": ["rA", "rB"], "bX": ["r_not_in_the_table"]}
    for fn, (wa, wb, missing) in (
            (cluster.simulate_mem(runs), (a, b, W("r_not_in_the_table"))),
            (cluster.simulate_runtime(runs, 5), (a, b, W("r_not_in_the_table"))),
            (cluster.summarize_batch_mem(runs, batches), (B("bA"), B("bB"), B("bX"))),
            (cluster.summarize_batch_runtime(runs, batches), (B("bA"), B("bB"), B("bX")))):
        assert fn(wb, 1) > fn(wa, 1) >= 2                  # the heavier run (N = 250, geometry, substrate)
        assert fn(wa, 2) >= 2 * fn(wa, 1) - 100            # a retry asks for (about) twice as much
        with pytest.raises(KeyError):
            fn(missing, 1)
    # a batch: the largest point's memory (points one after another), the sum of their times
    assert cluster.summarize_batch_mem(runs, batches)(B("bAB"), 1) == cluster.summarize_mem_mb(runs["rB"])
    both = cluster.summarize_batch_runtime(runs, batches)(B("bAB"), 1)
    assert both >= cluster.summarize_batch_runtime(runs, batches)(B("bB"), 1)
    assert cluster.simulate_mem(runs)(b, 1) >= 1.3 * 1022   # covers the measured substrate-every-step job
    # a simulation batch (a rule per batch, no wildcards): the largest run's memory, one start-up
    # and every run's time
    pa, pb = (runs["rA"], 5), (runs["rB"], 3)
    mem, rt = cluster.simulate_batch_mem([pa, pb]), cluster.simulate_batch_runtime([pa, pb])
    assert mem(None, 1) == cluster.simulate_mem_mb(runs["rB"]) and mem(None, 2) >= 2 * mem(None, 1) - 100
    assert rt(None, 1) >= max(cluster.simulate_runtime_min(*pa), cluster.simulate_runtime_min(*pb))
    assert rt(None, 1) <= cluster.simulate_runtime_min(*pa) + cluster.simulate_runtime_min(*pb)
    assert rt(None, 2) >= 2 * rt(None, 1) - 1
    assert cluster.simulate_batch_runtime_min([(runs["rA"], 5)]) == cluster.simulate_runtime_min(runs["rA"], 5)
    rules = Path(__file__).resolve().parents[2] / "workflow" / "rules"
    text = "".join((rules / f).read_text() for f in ("simulate.smk", "summarize.smk", "videos.smk"))
    for name in ("simulate_batch_mem(", "simulate_batch_runtime(", "simulate_mem(", "simulate_runtime(",
                 "summarize_batch_mem(", "summarize_batch_runtime("):
        assert f"cluster.{name}" in text, name
