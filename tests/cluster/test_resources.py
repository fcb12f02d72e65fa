"""The resource requests of workflow jobs (woundheal.cluster) cover what the benchmark files
measured (docs/cluster.md), grow with what drives the cost, and double on a retry. No SLURM."""
import json

import pytest

from woundheal import cluster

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
    runs = {"r0123456789": row()}

    class W:
        run_id = "r0123456789"

    assert cluster.simulate_mem(runs)(W, 1) == cluster.simulate_mem_mb(runs["r0123456789"])
    assert cluster.simulate_runtime(runs, 5)(W, 2) == cluster.simulate_runtime_min(runs["r0123456789"], 5, 2)
    assert cluster.summarize_mem(runs)(W, 1) == cluster.summarize_mem_mb(runs["r0123456789"])
    assert cluster.summarize_runtime(runs)(W, 1) == cluster.summarize_runtime_min(runs["r0123456789"])
