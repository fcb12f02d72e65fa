"""grid.reused_sweeps: which ``same_as`` sweeps a figure summary copies from another figure's."""
import copy

import pytest

from woundheal.pipeline.grid import expand_grid, reused_sweeps


@pytest.fixture
def cfg(config):
    return copy.deepcopy(config)


def test_the_paper_config_copies_s6_and_s11(config):
    s11 = reused_sweeps(config, "s11")
    assert s11 == {name: tuple(sw["same_as"].split("/"))
                   for name, sw in config["figures"]["s11"]["sweeps"].items()}
    # s6 asks for substrate displacements, a scene switch: the points, and so the rows, are the same
    assert set(reused_sweeps(config, "s6")) == set(config["figures"]["s6"]["sweeps"])
    assert reused_sweeps(config, "fig2") == {}


def test_rows_must_match(cfg):
    """Another replicate count (or any change of the points) makes the sweep its own."""
    sw = cfg["figures"]["s11"]["sweeps"]
    sw["fig2_AB"] = dict(sw["fig2_AB"], replicates=3)
    got = reused_sweeps(cfg, "s11")
    assert "fig2_AB" not in got and "fig2_CD" in got
    g, ref = expand_grid(cfg, "s11"), expand_grid(cfg, "fig2")
    assert (g[g.sweep == "fig2_AB"].replicate.max() != ref[ref.sweep == "AB"].replicate.max())


def test_never_from_a_figure_that_copies_itself(cfg):
    """A figure with same_as sweeps is never read from, so figure summaries never wait on each
    other in a cycle."""
    cfg["figures"]["x"] = dict(title="x", sweeps=dict(S=dict(same_as="s11/fig2_AB")))
    with pytest.raises(Exception):
        expand_grid(cfg, "x")  # same_as of a same_as is refused by the grid anyway
    cfg["figures"]["x"] = dict(title="x", sweeps=dict(S=dict(same_as="fig2/AB")))
    cfg["figures"]["fig3"]["sweeps"]["Z"] = dict(same_as="fig2/CD")
    assert reused_sweeps(cfg, "x") == {"S": ("fig2", "AB")}
    assert "fig3_AB" not in reused_sweeps(cfg, "s11")
