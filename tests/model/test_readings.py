"""The readings of the model (params.READINGS): the literal reading is Table 1 as printed and runs
exactly as before the calibrated reading existed; the mobility factor is the documented
rescaling of the conservative forces; f_p = calibrated is computed once per calibration input
and never reused across a change of input."""
import math

import numpy as np
import pytest

from woundheal import Params
from woundheal.model.params import F_P_CALIBRATE, READINGS, ParamError


def test_literal_reading_is_table_1():
    p = Params(reading="literal").resolved()
    assert (p.f_p, p.mobility, p.L_max, p.wound_t1, p.calibration_protrusion) == (
        2.0, 1.0, 1.5, "all", "front_half")
    assert p.internal()["mu"] == pytest.approx(20.0)   # nN hr/um (A01)
    assert p.internal()["f_p"] == pytest.approx(2000.0)


def test_explicit_fields_override_the_reading():
    p = Params(reading="literal", L_max=3.0, mobility=2.0).resolved()
    assert (p.L_max, p.mobility, p.wound_t1) == (3.0, 2.0, "all")
    q = Params(L_max=6.0)
    assert q.resolved_field("L_max") == 6.0 and q.resolved_field("mobility") == READINGS["calibrated"]["mobility"]


def test_reading_values_are_validated():
    with pytest.raises(ParamError, match="mobility"):
        Params(mobility=0.0)
    with pytest.raises(ParamError, match="wound_t1"):
        Params(wound_t1="sometimes")
    with pytest.raises(ParamError, match="reading"):
        Params(reading="creative")
    with pytest.raises(ParamError, match="L_min"):
        Params(reading="literal", L_min=1.0)   # 2 L_min > L_max = 1.5 of the reading
    Params(L_min=1.0)  # the calibrated reading's L_max allows it


def test_mobility_is_the_rescaling_of_friction_and_active_forces():
    """m x conservative mobility == friction mu/m with the active forces / m (v0 keeps its speed)."""
    m = 7.0
    a = Params(reading="literal", mobility=m, f_p=3.5).internal()
    b = Params(reading="literal", mu=7.2e4 / m, f_p=3.5 / m).internal()
    for k in ("mu", "mu_s", "f_p", "v0", "k_s", "gamma_ps"):
        assert a[k] == pytest.approx(b[k], rel=1e-14), k
    assert a["mu"] * a["v0"] == pytest.approx(20.0 / m * 10.0)


@pytest.mark.slow
def test_literal_reading_trajectory_unchanged():
    """The literal reading at mobility 1 is pinned: wound area at 15 min of the default wound, seed
    1. Commit 73308dc (before the readings existed) gave 603.56 on the tissues of the BLAS-summed
    build; the value below is that run on the machine-independent build of commit 7e877fa, at
    A07's 30 um substrate margin (the default then)."""
    import woundheal

    ds = woundheal.simulate(Params(reading="literal", t_max=15.0, output_geometry=False,
                                   substrate_margin=30.0), seed=1)
    assert float(ds["wound_area"].values[-1]) == 615.0041554443637


@pytest.mark.slow
def test_mobility_run_matches_the_rescaled_run():
    import woundheal

    kw = dict(reading="literal", t_max=4.0, output_geometry=False, L_max=20.0)
    a = woundheal.simulate(Params(mobility=10.0, f_p=10.0, **kw), seed=2)
    b = woundheal.simulate(Params(mu=7200.0, f_p=1.0, **kw), seed=2)
    np.testing.assert_allclose(a["wound_area"].values, b["wound_area"].values, rtol=1e-8)


def test_stability_check_knows_the_mobility():
    from woundheal.model.simulation import Simulation, SimulationError

    with pytest.raises(SimulationError, match="mobility = 500"):
        Simulation(Params(reading="literal", mobility=500.0, f_p=2.0), seed=0)


@pytest.mark.slow
def test_no_gap_junction_rule_blocks_t1s_into_the_edge():
    """The authors' Evolver rule: no T1 of a junction with exactly one vertex on the wound, so no
    insertion of a cell into the edge; with every boundary T1 allowed a purse-string edge
    flickers through insertions."""
    from woundheal.model.simulation import Simulation
    from woundheal.model.topology import T1_WOUND_INSERTION

    kinds = {}
    for rule in ("all", "no_gap_junction"):
        # the calibrated reading otherwise (seed 1, 60 min: 68 removals and 66 insertions with
        # every boundary T1, 2 removals and none into the edge with the rule)
        sim = Simulation(Params(k_p=1000.0, t_max=60.0, wound_t1=rule), seed=1)
        sim.run()
        kinds[rule] = [e[1] for e in sim.t1_events]
    from woundheal.model.topology import T1_WOUND_REMOVAL

    assert kinds["all"].count(T1_WOUND_INSERTION) >= 5
    assert kinds["no_gap_junction"].count(T1_WOUND_INSERTION) == 0
    assert kinds["no_gap_junction"].count(T1_WOUND_REMOVAL) < kinds["all"].count(T1_WOUND_REMOVAL)


def test_f_p_calibration_is_cached_by_its_inputs(tmp_path, monkeypatch):
    from woundheal.model import calibration

    monkeypatch.setenv("WOUNDHEAL_CACHE", str(tmp_path))
    monkeypatch.setattr(calibration, "_shipped_table", lambda: {})
    calls = []

    def fake(params, target, seeds):
        calls.append(params)
        return 1.0 + 0.1 * params.E_s + 0.01 * params.resolved_field("mobility"), target

    monkeypatch.setattr(calibration, "calibrate_f_p", fake)
    p = Params(mobility=3.0)
    f1 = calibration.calibrated_f_p(p)
    assert len(calls) == 1 and calls[0].E_s == 4.0          # Table 1 values, not the run's
    assert calibration.calibrated_f_p(p) == f1 and len(calls) == 1       # cached on disk
    assert calibration.calibrated_f_p(p.replace(E_s=16.0, k_p=0.0)) == f1 and len(calls) == 1
    f2 = calibration.calibrated_f_p(p.replace(mobility=4.0))             # an input changed
    assert len(calls) == 2 and f2 != f1
    assert Params(mobility=3.0).replace(f_p="calibrated").resolved().f_p == f1
    assert len(list(tmp_path.glob("f_p/*.json"))) == 2


def test_default_reading_ships_its_calibration():
    """A fresh clone runs the default without calibrating first: its f_p is in the shipped table
    (regenerate with `python -m woundheal.studies.calibration ship` after changing READINGS)."""
    from woundheal.model import calibration

    table = calibration._shipped_table()
    for reading in ("calibrated",):
        key = calibration.f_p_key(Params(reading=reading))
        assert key in table, f"{reading}: f_p not shipped (key {key})"
        assert 10.0 <= table[key]["speed"] <= 20.0


def test_robust_calibration_counts_an_unstable_run_as_too_fast(monkeypatch):
    from woundheal.model import calibration
    from woundheal.model.simulation import SimulationError

    def fake_speed(params, seed, duration_min):
        if params.f_p > 6.0:
            raise SimulationError("a vertex moved too far")
        return dict(speed_along=2.0 * params.f_p)

    monkeypatch.setattr(calibration, "single_cell_speed", fake_speed)
    f, s = calibration.calibrate_f_p(Params(f_p=20.0), target=10.0, tol=0.01)
    assert f == pytest.approx(5.0, abs=0.01) and s == pytest.approx(10.0, abs=0.01)
    assert F_P_CALIBRATE < 0 and math.isfinite(f)


@pytest.mark.slow
def test_sub_iterations_are_the_mobility_factor_in_the_small_step_limit():
    """relax_substeps = n (mobility 1) and mobility = n advance the same dynamics: over 6 minutes
    of a purse-string wound their areas agree to a few percent (docs/model.md measures both)."""
    import woundheal

    kw = dict(reading="calibrated", k_p=1000.0, t_max=6.0, output_geometry=False)
    fp = Params().resolved().f_p
    a = woundheal.simulate(Params(mobility=4.0, f_p=fp, **kw), seed=3)
    b = woundheal.simulate(Params(mobility=1.0, relax_substeps=4, f_p=fp, **kw), seed=3)
    c = woundheal.simulate(Params(mobility=1.0, f_p=fp, **kw), seed=3)
    da = 1 - a["wound_area"].values[-1] / a["wound_area"].values[0]
    db = 1 - b["wound_area"].values[-1] / b["wound_area"].values[0]
    dc = 1 - c["wound_area"].values[-1] / c["wound_area"].values[0]
    assert abs(da - db) < 0.25 * da, (da, db)
    assert dc < 0.6 * da      # and both differ from no acceleration at all
