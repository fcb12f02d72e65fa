"""Issue 3, "Done when": every public observable's docstring names the paper figure (or the
claim) that uses it and its units, and every output carries ``units`` attributes."""
import re

import numpy as np
import pytest
import xarray as xr

import woundheal.observables as O

INFRASTRUCTURE = {"frames", "Frames", "open_trajectory"}
FIGURE = re.compile(r"\b(Fig(?:s)?\b|S\d+ Fig|C\d\d)")
UNIT = re.compile(r"(\bum\b|um\^2|um/hr|1/um|\bmin\b|\bhr\b|\bPa\b|\bnN\b|\brad\b|\bdeg\b|"
                  r"\(1\)|units 1|, 1\b|\b1;|\bunits\b)")
TRACTION = ("traction_field", "strain_energy_series", "mean_strain_energy", "traction_series",
            "effective_friction", "traction_kymograph", "direct_traction_field", "traction_comparison")

OBSERVABLES = sorted(set(O.__all__) - INFRASTRUCTURE)


@pytest.mark.parametrize("name", OBSERVABLES)
def test_docstring_names_figure_and_units(name):
    doc = getattr(O, name).__doc__ or ""
    assert FIGURE.search(doc), f"{name}: no paper figure or claim in the docstring"
    assert UNIT.search(doc), f"{name}: no units in the docstring"


@pytest.mark.parametrize("name", TRACTION)
def test_traction_docstrings_say_which_law_the_figures_use(name):
    """A27: where the paper's formula and the spring network disagree, the docstring says which
    one the figures use (the paper's), directly or through the module's sign/law paragraph."""
    doc = getattr(O, name).__doc__ or ""
    mod = O.traction_obs.__doc__
    assert "paper" in doc or "law" not in doc, name
    assert "cell" in (doc + mod) and "-h_s div sigma" in mod
    assert 'law="paper"' in mod and "figures use" in mod


def _calls(traj):
    th = O.theta_samples(traj)["theta"].values
    cvv = O.velocity_correlation(traj)
    return dict(
        wound_area=lambda: O.wound_area(traj),
        area_ratio=lambda: O.area_ratio(traj),
        closure_times=lambda: O.closure_times(traj),
        effective_radius=lambda: O.effective_radius(traj),
        edge_velocity=lambda: O.edge_velocity(traj, smooth=True),
        purse_string_coverage=lambda: O.purse_string_coverage(traj),
        purse_string_coverage_geometric=lambda: O.purse_string_coverage_geometric(traj),
        closure_timescale=lambda: O.closure_timescale(traj),
        edge_speed_fit=lambda: O.edge_speed_fit(traj),
        traction_field=lambda: O.traction_field(traj, 12.0),
        strain_energy_series=lambda: O.strain_energy_series(traj),
        mean_strain_energy=lambda: O.mean_strain_energy(traj),
        traction_series=lambda: O.traction_series(traj, stride=10),
        effective_friction=lambda: O.effective_friction(traj, stride=10),
        traction_kymograph=lambda: O.traction_kymograph(traj, stride=10),
        direct_traction_field=lambda: O.direct_traction_field(traj, 12.0),
        traction_comparison=lambda: O.traction_comparison(traj, times=(12.0,)),
        cell_centroids=lambda: O.cell_centroids(traj),
        cell_velocities=lambda: O.cell_velocities(traj),
        velocity_kymograph=lambda: O.velocity_kymograph(traj),
        speed_profile=lambda: O.speed_profile(traj, 0.0, 10.0),
        radial_band_width=lambda: O.radial_band_width(traj),
        near_edge_speeds=lambda: O.near_edge_speeds(traj, 0.0, 10.0),
        theta_samples=lambda: O.theta_samples(traj),
        theta_distribution=lambda: O.theta_distribution(th),
        guidance=lambda: O.guidance(traj),
        guidance_all=lambda: O.guidance_all(traj),
        circular_variance=lambda: O.circular_variance(th),
        velocity_correlation=lambda: cvv,
        correlation_length=lambda: O.correlation_length(cvv.isel(t_over_tc=1)),
        t1_log=lambda: O.t1_log(traj),
        t1_rates=lambda: O.t1_rates(traj),
        leading_edge_count=lambda: O.leading_edge_count(traj),
        leading_edge_loss=lambda: O.leading_edge_loss(traj),
        edge_velocity_curvature=lambda: O.edge_velocity_curvature(traj),
        cell_wound_curvature=lambda: O.cell_wound_curvature(traj),
        wound_shape=lambda: O.wound_shape(traj),
        shape_index=lambda: O.shape_index(traj),
        tissue_energy=lambda: O.tissue_energy(traj),
        energies=lambda: O.energies(traj),
        bond_angles=lambda: O.bond_angles(traj),
        bond_angle_histogram=lambda: O.bond_angle_histogram(O.bond_angles(traj)),
        bond_angle_fractions=lambda: O.bond_angle_fractions(O.bond_angles(traj)),
        summarize=lambda: O.summarize(traj, traction_stride=10),
    )


def _check_units(name, obj):
    if isinstance(obj, tuple):
        for o in obj:
            _check_units(name, o)
        return
    assert isinstance(obj, (xr.DataArray, xr.Dataset)), f"{name} returns {type(obj).__name__}"
    arrays = [obj] if isinstance(obj, xr.DataArray) else list(obj.data_vars.values())
    for a in arrays:
        assert "units" in a.attrs, f"{name}: {a.name} has no units"
        for c in a.dims:
            # categorical coordinates (law names, modes) have no units
            if c in a.coords and a.coords[c].dtype.kind in "iuf":
                assert "units" in a.coords[c].attrs, f"{name}: coordinate {c} of {a.name} has no units"


def test_every_output_carries_units(traj):
    calls = _calls(traj)
    # loop_curvature works on one loop's coordinates and returns plain arrays (kappa 1/um,
    # weights um); it is tested in test_geometry.py
    assert set(calls) | {"loop_curvature", "stack_runs"} == set(OBSERVABLES)
    for name, fn in calls.items():
        _check_units(name, fn())
    grid = O.stack_runs([O.summarize(traj, traction=False)], dims=("k_p",))
    assert all("units" in v.attrs for v in grid.data_vars.values())
    kap, w = O.loop_curvature(np.cos(np.linspace(0, 6, 50)), np.sin(np.linspace(0, 6, 50)))
    assert kap.shape == w.shape == (50,)
