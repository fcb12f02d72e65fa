"""Seeds: deterministic (sha256, not hash()), common across grid cells (A46), independent of the
order in which figures, sweeps or jobs are processed."""
import json
import os
import random
import subprocess
import sys

from woundheal.pipeline.grid import expand_grid, run_id, run_table, seed_for


def test_seed_is_stable_across_processes_and_versions():
    # pinned: changing the derivation would silently change every published run
    assert seed_for({}, 0) == 1928672195
    code = ("from woundheal.pipeline.grid import run_id, seed_for; "
            "print(seed_for({'k_p': 0.0}, 3), run_id({'E_s': 16.0}))")
    outs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env=dict(os.environ, PYTHONHASHSEED=str(h))).stdout for h in (0, 1, 12345)}
    assert len(outs) == 1
    assert outs.pop().split() == [str(seed_for({"k_p": 0.0}, 3)), run_id({"E_s": 16.0})]


def test_common_random_numbers_across_cells():
    a = [seed_for({"k_p": 0.0}, k) for k in range(5)]
    b = [seed_for({"k_p": 1000.0, "E_s": 16.0}, k) for k in range(5)]
    assert a == b
    assert len({seed_for({}, k) for k in range(1000)}) == 1000
    ind = [seed_for({"k_p": 1000.0}, k, common=False) for k in range(5)]
    assert ind != a and ind == [seed_for({"k_p": 1000.0}, k, common=False) for k in range(5)]
    assert seed_for({}, 0, base=1) != seed_for({}, 0, base=2)


def test_seeds_and_ids_do_not_depend_on_order(config):
    ref = run_table(config).set_index("run_id")
    shuffled = dict(config)
    figs = list(config["figures"].items())
    random.Random(4).shuffle(figs)
    shuffled["figures"] = {}
    for name, fig in figs:
        sweeps = list(fig["sweeps"].items())[::-1]
        shuffled["figures"][name] = dict(fig, sweeps=dict(sweeps))
    other = run_table(shuffled).set_index("run_id")
    assert set(other.index) == set(ref.index)
    assert (other.loc[ref.index, "seeds"] == ref["seeds"]).all()
    assert (other.loc[ref.index, "n_replicates"] == ref["n_replicates"]).all()
    # one figure alone gives the same ids and seeds as inside the whole table
    t3 = expand_grid(config, "fig3")
    for rid, g in t3.groupby("run_id"):
        g = g.drop_duplicates("replicate")
        assert g.sort_values("replicate").seed.tolist() == \
            json.loads(ref.loc[rid, "seeds"])[:len(g)]
