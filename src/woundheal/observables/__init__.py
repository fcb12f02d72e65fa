"""Observables: one trajectory file in, the numbers and fields the paper's figures plot out, as
xarray objects with dimensions, coordinates and ``units`` attributes (no plotting).

Families (one module each): :mod:`.closure` (A(t), t_c, R_eff, edge speed, PS coverage),
:mod:`.traction_obs` (grid tractions, SE(t), <SE>, mu_eff, traction kymographs, S15 comparison;
the grid method itself is :mod:`woundheal.model.traction`), :mod:`.kinematics` (velocity kymographs,
theta, guidance, C_vv), :mod:`.topology` (T1 rates, leading-edge cells), :mod:`.geometry`
(curvature, normal velocity, wound shape, shape index, tissue energy), :mod:`.adhesion` (bond
angles), :mod:`.summary` (:func:`summarize`, :func:`stack_runs`). Definitions, sign conventions
and the figure each serves: ``docs/observables.md``.

Every function accepts a trajectory path, an ``xarray.Dataset`` in the layout of
``docs/trajectory-format.md``, or the cached :class:`Frames` of one.
"""
from ._frames import Frames, frames, open_trajectory
from .adhesion import bond_angle_fractions, bond_angle_histogram, bond_angles
from .closure import (area_ratio, closure_timescale, closure_times, edge_speed_fit, edge_velocity,
                      effective_radius, purse_string_coverage, purse_string_coverage_geometric,
                      wound_area)
from .geometry import (cell_wound_curvature, edge_velocity_curvature, energies, loop_curvature,
                       shape_index, tissue_energy, wound_shape)
from .kinematics import (cell_centroids, cell_velocities, circular_variance, correlation_length,
                         guidance, guidance_all, near_edge_speeds, radial_band_width, speed_profile,
                         theta_distribution, theta_samples, velocity_correlation, velocity_kymograph)
from .summary import stack_runs, summarize
from .topology import leading_edge_count, leading_edge_loss, t1_log, t1_rates
from .traction_obs import (direct_traction_field, effective_friction, mean_strain_energy,
                           strain_energy_series, traction_comparison, traction_field,
                           traction_kymograph, traction_series)

__all__ = [
    "summarize", "stack_runs", "frames", "Frames", "open_trajectory",
    "wound_area", "area_ratio", "closure_times", "effective_radius", "edge_velocity",
    "purse_string_coverage", "purse_string_coverage_geometric", "closure_timescale", "edge_speed_fit",
    "traction_field", "strain_energy_series", "mean_strain_energy", "traction_series",
    "effective_friction", "traction_kymograph", "direct_traction_field", "traction_comparison",
    "cell_centroids", "cell_velocities", "velocity_kymograph", "theta_samples", "theta_distribution",
    "guidance", "guidance_all", "circular_variance", "velocity_correlation", "correlation_length",
    "speed_profile", "radial_band_width", "near_edge_speeds",
    "t1_log", "t1_rates", "leading_edge_count", "leading_edge_loss",
    "loop_curvature", "edge_velocity_curvature", "cell_wound_curvature", "wound_shape",
    "shape_index", "tissue_energy", "energies",
    "bond_angles", "bond_angle_histogram", "bond_angle_fractions",
]
