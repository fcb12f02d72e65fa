"""Grid expansion, canonical parameter sets and deduplication across figures."""
import json

import pytest

from woundheal import Params
from woundheal.pipeline.grid import (expand_grid, figure_names, point_params, run_id,
                                     run_table, sweeps_of)


def test_paper_sweep_sizes(config):
    """Row counts follow the spec's grids (section 1 and its run-count estimate)."""
    fig3 = expand_grid(config, "fig3")
    ab = fig3[fig3.sweep == "AB"]
    assert len(ab) == 5 * 8 * 5 and ab.run_id.nunique() == 40
    s4 = expand_grid(config, "s4")
    assert len(s4[s4.sweep == "BC"]) == 2 * 6 * 3 * 6
    fig2 = expand_grid(config, "fig2")
    assert fig2[fig2.sweep == "AB"].run_id.nunique() == 6 * 8
    fig1 = expand_grid(config, "fig1")
    assert (fig1[fig1.sweep == "G"].groupby("run_id").size() == 10).all()


def test_default_point_shared_by_fig1_fig3_fig4(config):
    default = run_id({})
    for fig, sweep, point in (("fig1", "G", dict(k_p=4.0)), ("fig3", "AB", dict(E_s=4.0, k_p=4.0)),
                              ("fig4", "CDE", dict(p0=3.6, k_p=4.0))):
        t = expand_grid(config, fig)
        t = t[t.sweep == sweep]
        sel = t
        for k, v in point.items():
            sel = sel[sel[k].astype(float) == v]
        assert set(sel.run_id) == {default}, (fig, sel.run_id.unique())
    table = run_table(config)
    row = table[table.run_id == default]
    assert len(row) == 1
    row = row.iloc[0]
    assert row.n_replicates == 10  # the largest count asking for it (Fig 1G, C01/C02)
    users = row.users.split()
    assert {"fig1/G", "fig3/AB", "fig4/CDE", "s15/AD"} <= set(users)
    scene = json.loads(row.scene)  # the union of what its users need
    assert scene["output_geometry"] and scene["output_substrate"] and scene["substrate_every"] == 1


def test_run_table_has_one_row_per_distinct_parameter_set(config):
    table = run_table(config)
    assert table.run_id.is_unique and table.params.is_unique
    per_fig = sum(expand_grid(config, f).drop_duplicates(["run_id", "replicate"]).shape[0]
                  for f in figure_names(config))
    assert table.n_replicates.sum() < per_fig  # dedup saves runs
    print(f"\npaper scale: {len(table)} points, {table.n_replicates.sum()} runs "
          f"({per_fig} without deduplication)")


@pytest.mark.parametrize("params", [
    {}, {"k_p": 4}, {"k_p": "4"}, {"P0": 36.0}, {"shape": "ellipse", "AR": 1.0},
    {"shape": "flower", "flower_eps": 0.0}, {"AR": 3.0}, {"flower_eps": 0.1},
    {"output_geometry": True, "output_substrate": True, "substrate_every": 3},
    {"adhesion": "constant", "catch_f0": 9.0}, {"kappa_star": -0.1},
])
def test_equal_physics_equal_id(params):
    assert run_id(params) == run_id({})


def test_different_physics_different_id():
    ids = {run_id(p) for p in (
        {}, {"k_p": 0.0}, {"k_p": 1000.0}, {"E_s": 16.0}, {"shape": "ellipse", "AR": 4.0},
        {"shape": "flower"}, {"switching": "curvature"}, {"switching": "curvature", "kappa_star": 0.1},
        {"t1": False}, {"adhesion": "catch"})}
    assert len(ids) == 10
    assert all(i.startswith("r") and len(i) == 11 for i in ids)


def test_point_params_mode_p0_and_linked(config):
    sw = sweeps_of(config, "fig2")["AB"]
    assert point_params(config, sw, dict(R=30.0, k_p=0.0))["N"] == 250
    assert point_params(config, sw, dict(R=20.0, k_p=0.0))["N"] == 200
    assert "N" not in point_params(config, sw, dict(R=15.0, k_p=0.0))
    e = sweeps_of(config, "fig2")["E"]
    cs = point_params(config, e, dict(flower_eps=0.2, mode="CS"))
    assert cs["switching"] == "curvature" and cs["shape"] == "flower"
    c4 = sweeps_of(config, "fig4")["CDE"]
    assert Params.from_dict(point_params(config, c4, dict(p0=4.2, k_p=4.0))).P0 == pytest.approx(42.0)


def test_same_as_shares_runs(config):
    a = expand_grid(config, "s6")
    b = expand_grid(config, "fig3")
    assert set(a[a.sweep == "A"].run_id) == set(b[b.sweep == "AB"].run_id)


def test_scales_reduce_the_dag(config):
    paper = run_table(config)
    quick = run_table(dict(config, scale="quick"))
    tiny = run_table(dict(config, scale="tiny"))
    assert tiny.n_replicates.sum() < quick.n_replicates.sum() < paper.n_replicates.sum()
    q = json.loads(quick.params.iloc[0])
    assert q["t_max"] == config["scales"]["quick"]["held"]["t_max"]
    # the scale's held values never override a swept key (S14 sweeps N under tiny's N = 40)
    s14 = expand_grid(dict(config, scale="tiny"), "s14")
    ns = {json.loads(p).get("N", 150) for p in s14[s14.sweep == "A"].params}
    assert ns == {50, 250}
    print(f"\nruns: paper {paper.n_replicates.sum()}, quick {quick.n_replicates.sum()}, "
          f"tiny {tiny.n_replicates.sum()}")
