"""woundheal.pipeline.batches: which points one summary job summarizes."""
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from woundheal.pipeline.batches import (BATCH_PATTERN, DEFAULT_BATCH_POINTS, batch_of, config_batches,
                                        config_simulation_batches, own_points, simulation_batches,
                                        summary_batches)
from woundheal.pipeline.grid import expand_grid, figure_names, reused_sweeps, run_table

RIDS = [f"r{i:010x}" for i in range(40)]


@settings(max_examples=60, deadline=None)
@given(st.dictionaries(st.sampled_from(["f1", "f2", "f3", "f4"]),
                       st.lists(st.sampled_from(RIDS), max_size=30), max_size=4),
       st.integers(1, 9))
def test_a_partition_by_figure_set(points_by_figure, k):
    """Every point in exactly one batch; a batch's points are used by exactly the same figures;
    at most k per batch, near-equal sizes within a figure set; names from the members."""
    b = summary_batches(points_by_figure, k)
    flat = [r for rids in b.values() for r in rids]
    assert sorted(flat) == sorted({r for pts in points_by_figure.values() for r in pts})
    users = {r: frozenset(f for f, pts in points_by_figure.items() if r in pts) for r in flat}
    by_set = {}
    for name, rids in b.items():
        assert re.fullmatch(BATCH_PATTERN, name) and 1 <= len(rids) <= k
        assert len({users[r] for r in rids}) == 1
        by_set.setdefault(users[rids[0]], []).append(len(rids))
    for sizes in by_set.values():
        assert max(sizes) - min(sizes) <= 1
    assert summary_batches(dict(reversed(list(points_by_figure.items()))), k) == b  # order-free
    assert batch_of(b) == {r: n for n, rids in b.items() for r in rids}


@settings(max_examples=60, deadline=None)
@given(st.dictionaries(st.sampled_from(["f1", "f2", "f3"]),
                       st.lists(st.sampled_from(RIDS), max_size=20), max_size=3),
       st.lists(st.integers(0, 7), min_size=40, max_size=40), st.integers(1, 12))
def test_simulation_batches_partition_the_runs(points_by_figure, reps, k):
    """Every run (point, replicate) in exactly one batch, at most k runs each, near-equal sizes
    within a figure set; a batch's points are used by the same figures; a point's replicates in
    increasing order; order-free; names from the members."""
    n = dict(zip(RIDS, reps))
    b = simulation_batches(points_by_figure, n, k)
    runs = [(r, j) for members in b.values() for r, js in members for j in js]
    pts = {r for p in points_by_figure.values() for r in p}
    assert sorted(runs) == sorted((r, j) for r in pts for j in range(n[r]))
    users = {r: frozenset(f for f, p in points_by_figure.items() if r in p) for r in pts}
    by_set = {}
    for name, members in b.items():
        size = sum(len(js) for _, js in members)
        assert re.fullmatch(BATCH_PATTERN, name) and 1 <= size <= k
        assert len({users[r] for r, _ in members}) == 1
        assert all(js == sorted(js) for _, js in members) and len({r for r, _ in members}) == len(members)
        by_set.setdefault(users[members[0][0]], []).append(size)
    for sizes in by_set.values():
        assert max(sizes) - min(sizes) <= 1
    assert simulation_batches(dict(reversed(list(points_by_figure.items()))), n, k) == b


def test_bad_size_is_refused():
    for bad in (0, -1, 2.5):
        with pytest.raises(ValueError, match="summary_batch_size"):
            summary_batches({"f": RIDS}, bad)
        with pytest.raises(ValueError, match="batch_size"):
            simulation_batches({"f": RIDS}, dict.fromkeys(RIDS, 2), bad)


def test_the_paper_grid(config):
    """All 319 points in batches of at most 16; a figure reads only batches whose points it stacks
    itself (so `snakemake fig3` summarizes no point of another figure only)."""
    b = config_batches(config)
    assert sorted(r for rids in b.values() for r in rids) == sorted(run_table(config).run_id)
    assert max(map(len, b.values())) <= DEFAULT_BATCH_POINTS and len(b) < 319 / 8
    of = batch_of(b)
    for fig in figure_names(config):
        g = expand_grid(config, fig)
        own = set(g[~g.sweep.isin(list(reused_sweeps(config, fig)))].run_id)
        for name in {of[r] for r in own}:
            assert set(b[name]) <= own, (fig, name)
    assert config_batches(dict(config, summary_batch_size=1)).keys() == {
        n for n, rids in config_batches(dict(config, summary_batch_size=1)).items() if len(rids) == 1}


def test_the_paper_grid_simulations(config):
    """All 1,650 paper runs, once each, in jobs of at most batch_size (20) runs; a figure's own
    points are simulated only in batches of points it stacks itself."""
    b = config_simulation_batches(config)
    table = run_table(config)
    runs = [(r, k) for m in b.values() for r, ks in m for k in ks]
    assert sorted(runs) == sorted((r.run_id, k) for r in table.itertuples() for k in range(r.n_replicates))
    assert max(sum(len(ks) for _, ks in m) for m in b.values()) <= config["batch_size"] == 20
    assert len(b) < len(runs) / 15
    grids = {f: expand_grid(config, f) for f in figure_names(config)}
    own = own_points(grids, {f: reused_sweeps(config, f, grids) for f in grids})
    for fig, pts in own.items():
        for m in b.values():
            rids = {r for r, _ in m}
            assert rids <= set(pts) or not rids & set(pts), fig
