"""One run's scalar observables as a 0-d xarray Dataset, and stacking of many runs into a grid.

:func:`summarize` returns every scalar the figures and claims use, each a 0-d variable with
``units``, ``long_name`` and the ``figure`` it serves. The run's parameters are 0-d coordinates
under their own names (``k_p``, ``E_s``, ...), with ``seed`` and ``replicate`` (= seed), so that
summaries of a sweep concatenate along any swept parameter and ``replicate``
(:func:`stack_runs`, or ``xr.concat`` + ``set_index`` + ``unstack``).

Observables that need data the file lacks are NaN and carry a ``missing`` attribute naming the
reason (e.g. "substrate displacements not recorded"); <SE> then falls back to the recorded
``substrate_strain_energy`` series.
"""
from __future__ import annotations

import json
from functools import partial

import numpy as np
import xarray as xr

from . import adhesion, closure, geometry, kinematics, topology
from . import traction_obs as TO
from ._frames import frames, nanmean, time_window, trapezoid_mean

__all__ = ["summarize", "stack_runs", "params_coords"]

NO_GEOMETRY = "per-frame geometry not recorded (output_geometry was false)"


def params_coords(f) -> dict:
    """0-d coordinates of the run's parameters (bools kept as bool), plus seed/replicate."""
    from ..model.params import Params

    base = Params().to_dict()
    base.update({k: v for k, v in f.params.items() if k in base})
    coords = {k: ((), v) for k, v in base.items()}
    seed = int(f.seed) if f.seed is not None else -1
    coords["seed"] = ((), seed)
    coords["replicate"] = ((), seed)
    return coords


def _put(out: dict, name, value, units, long_name, figure="", miss=None, **attrs):
    """``out[name]`` = a 0-d variable with ``units``, ``long_name``, the ``figure`` it serves and,
    when the run cannot give it, ``missing`` (the reason)."""
    a = dict(units=units, long_name=long_name)
    if figure:
        a["figure"] = figure
    if miss:
        a["missing"] = miss
    a.update(attrs)
    out[name] = xr.DataArray(value, attrs=a)


def _frac_window_mean(t, y, tc, lo, hi):
    m = time_window(t, lo * tc, hi * tc)
    return nanmean(np.asarray(y, dtype=float)[m])


def _at(t, y, when):
    """Value at the frame nearest ``when`` (same units as t)."""
    if not np.isfinite(when) or len(t) == 0:
        return np.nan
    return float(np.asarray(y)[int(np.abs(np.asarray(t) - when).argmin())])


def summarize(trajectory, law: str = "paper", h_g: float | None = None, traction_stride: int = 1,
              traction: bool = True, coords: bool = True) -> xr.Dataset:
    """Every scalar observable of one run as a Dataset of 0-d variables, each with ``units``,
    ``long_name`` and the paper ``figure`` (or claim) it serves (every sweep figure: Fig 1G,
    2A-E, 3A-C/F, 4C-E, S4-S14 Figs; the variables and their units are listed in
    docs/observables.md). Times min, energies nN um, tractions Pa, rates per hr.

    ``law``: stress law of the traction observables ("paper", used by the figures, spec A27);
    ``h_g``: traction grid spacing (um; default the run's ``grid_spacing``);
    ``traction_stride``: use every n-th stored substrate frame for the traction reductions;
    ``traction=False`` skips the traction reductions (they become NaN);
    ``coords=False`` leaves out the parameters' 0-d coordinates (the pipeline keeps them in
    the ``params`` attribute).
    """
    f = frames(trajectory)
    out = {}
    missing = {}

    put = partial(_put, out)

    # ------------------------------------------------------------------ closure
    c = f.closure
    tc, win = c["tc"], c["window"]
    for k, v in closure.closure_times(f).data_vars.items():
        out[k] = v
    put("t_end", c["t_end"], "min", "last recorded time")
    put("area_ratio_final", float(f.area[-1] / f.area[0]) if f.n_frames else np.nan, "1",
        "A(t_end)/A(0): how far a censored run got", "Fig 1G")
    put("closure_timescale", float(closure.closure_timescale(f)), "min",
        "tau of A(t) = A(0) exp(-t/tau), fit over A in [0.05, 1] A(0)", "S12 Fig, C86")
    v_fit, r2 = (float(x) for x in closure.edge_speed_fit(f))
    put("edge_speed", v_fit, "um hr-1", "linear-fit closing speed of R_eff over A in [0.05, 1] A(0)", "C24")
    put("edge_speed_r2", r2, "1", "R^2 of the R_eff linear fit", "C24")
    cov = closure.purse_string_coverage(f).values
    put("coverage_15min", _at(f.time, cov, 15.0), "1", "purse-string coverage at t = 15 min", "Fig 1G inset, C05")
    put("coverage_half_tc", _at(f.time, cov, 0.5 * win), "1", "purse-string coverage at 0.5 t_c", "C05")
    put("coverage_08_tc", _at(f.time, cov, 0.8 * win), "1", "purse-string coverage at 0.8 t_c", "C05")
    put("coverage_mean", _frac_window_mean(f.time, cov, win, 0, 1), "1",
        "mean purse-string coverage over [0, t_c]", "Fig 1G inset")

    # ------------------------------------------------------------------ strain energy
    flag = " (window [0, t_end]: censored run)" if c["censored"] else ""
    if f.has_substrate or ("substrate_strain_energy" in f.ds
                           and np.isfinite(f.ds["substrate_strain_energy"].values).any()):
        src = "auto" if (f.has_substrate or law != "paper") else "recorded"
        if not f.has_substrate and law != "paper":
            put("mean_strain_energy", np.nan, "nN um", "<SE>", miss=TO.NO_SUBSTRATE)
        else:
            mse = TO.mean_strain_energy(f, law, h_g, src)
            put("mean_strain_energy", float(mse["value"]), "nN um",
                "time-averaged substrate strain energy <SE> over [0, t_c]" + flag,
                "Fig 2B, 2D, 3B, S8 B/D, S11 Fig", source=mse.attrs["source"],
                window_min=float(mse["window"]), censored=int(mse["censored"]))
    else:
        put("mean_strain_energy", np.nan, "nN um", "<SE>", miss=TO.NO_SUBSTRATE)

    # ------------------------------------------------------------------ tractions
    tnames = dict(
        mean_traction_magnitude=("Pa", "time mean over [0, t_c] of the mean |T| under the tissue" + flag, "S6 Fig, C85"),
        edge_traction_r_mean=("Pa", "time mean of the mean T_r under the wound-edge cells", "Fig 1F, C16"),
        edge_traction_r_early=("Pa", "mean T_r under the wound-edge cells, t in [0, 0.15] t_c", "C16"),
        edge_traction_r_late=("Pa", "mean T_r under the wound-edge cells, t in [0.6, 0.95] t_c", "C16"),
        edge_traction_r_positive_fraction=("1", "fraction of frames with mean edge T_r > 0", "C17, C18"),
        band_traction_r_mean=("Pa", "time mean of the mean T_r 10-30 um from the wound boundary", "C17"),
        edge_traction_rms_ratio=("1", "RMS(T_theta)/RMS(T_r) within 15 um of the wound, over time", "C19"),
        traction_localisation=("1", "time mean of mean |T| (d < 15 um) / mean |T| (30-45 um)", "C10"),
        traction_azimuthal_cv=("1", "time mean of the 24-sector CV of |T| within 15 um", "C10, C11"),
        traction_localisation_03=("1", "C10 localisation at 0.3 t_c", "C10"),
        traction_localisation_06=("1", "C10 localisation at 0.6 t_c", "C10"),
        traction_azimuthal_cv_03=("1", "C10 azimuthal CV at 0.3 t_c", "C10"),
        traction_azimuthal_cv_06=("1", "C10 azimuthal CV at 0.6 t_c", "C10"),
        mu_eff=("nN hr um-1", "effective friction <F_r / v_r> (|v_r| > 1 um/hr)", "Fig 3F, C35-C37"),
        mu_eff_ratio=("nN hr um-1", "<F_r> / <v_r> over the same frames", "Fig 3F"),
        mu_eff_n_frames=("1", "frames used for mu_eff", "Fig 3F"),
        mean_edge_force_r=("nN", "mean F_r under the wound-edge cells over the mu_eff frames", "Fig 3F"),
        traction_rel_rms_paper=("1", "S15 grid-vs-direct ||T_B - T_C||/||T_C||, paper's law, mean over 30/36/42 min", "S15 Fig, C09"),
        traction_r_min_paper=("1", "S15 smallest per-component Pearson r, paper's law", "S15 Fig, C09"),
        traction_rel_rms_network=("1", "S15 grid-vs-direct rel. RMS error, network law", "S15 Fig, C09"),
        traction_r_min_network=("1", "S15 smallest per-component Pearson r, network law", "S15 Fig, C09"),
    )
    tv = dict.fromkeys(tnames, np.nan)
    tmiss = None
    ser = None
    if not f.has_substrate:
        tmiss = TO.NO_SUBSTRATE
    elif not traction:
        tmiss = "traction reductions skipped (traction=False)"
    else:
        ser = TO.traction_series(f, law, h_g, traction_stride)
        t = ser["time"].values
        tv["mean_traction_magnitude"] = trapezoid_mean(t, ser["mean_abs_T"].values)
        er = ser["edge_T_r"].values
        tv["edge_traction_r_mean"] = nanmean(er)
        tv["edge_traction_r_early"] = _frac_window_mean(t, er, win, 0.0, 0.15)
        tv["edge_traction_r_late"] = _frac_window_mean(t, er, win, 0.6, 0.95)
        fin = np.isfinite(er)
        tv["edge_traction_r_positive_fraction"] = float(np.mean(er[fin] > 0)) if fin.any() else np.nan
        tv["band_traction_r_mean"] = nanmean(ser["band_T_r"].values)
        msr, mst = nanmean(ser["edge_band_ms_T_r"].values), nanmean(ser["edge_band_ms_T_theta"].values)
        tv["edge_traction_rms_ratio"] = float(np.sqrt(mst / msr)) if msr > 0 else np.nan
        tv["traction_localisation"] = nanmean(ser["localisation"].values)
        tv["traction_azimuthal_cv"] = nanmean(ser["azimuthal_cv"].values)
        for frac, sfx in ((0.3, "03"), (0.6, "06")):
            tv[f"traction_localisation_{sfx}"] = _at(t, ser["localisation"].values, frac * win)
            tv[f"traction_azimuthal_cv_{sfx}"] = _at(t, ser["azimuthal_cv"].values, frac * win)
        if f.has_geometry:
            mu = TO.effective_friction(f, law, h_g, traction_stride)
            tv["mu_eff"], tv["mu_eff_ratio"] = float(mu["mu_eff"]), float(mu["ratio"])
            tv["mu_eff_n_frames"], tv["mean_edge_force_r"] = int(mu["n_frames"]), float(mu["mean_F_r"])
            cmp = TO.traction_comparison(f, laws=("paper", "network"), h_g=h_g)
            for lw in ("paper", "network"):
                sub = cmp.sel(law=lw)
                tv[f"traction_rel_rms_{lw}"] = nanmean(sub["rel_rms"].values)
                rmin = np.fmin(sub["r_x"].values, sub["r_y"].values)
                tv[f"traction_r_min_{lw}"] = float(np.nanmin(rmin)) if np.isfinite(rmin).any() else np.nan
    for k, (u, ln, fig) in tnames.items():
        # every traction reduction is over grid points under (wound-edge) cells
        miss = tmiss or (NO_GEOMETRY if not f.has_geometry else None)
        put(k, tv[k], u, ln, fig, miss=miss, law=law)

    # ------------------------------------------------------------------ kinematics
    kin = dict(
        guidance=("1", "guidance G: fraction of cells within 30 um of the wound moving toward c_w(t)", "Fig 4C, C66, C67"),
        guidance_all=("1", "guidance over all cells not on the outer boundary", "Fig 4C"),
        theta_circular_variance=("1", "circular variance of theta (cells within 30 um)", "Fig 4B, C65"),
        theta_backward_fraction=("1", "fraction of theta samples with |theta| > 3 pi/4", "Fig 4B, C64"),
        correlation_length=("um", "first zero crossing of C_vv(r) over [0.1, 0.5] t_c", "S13 Fig, C26"),
        correlation_length_1e=("um", "distance where C_vv(r) falls to 1/e, over [0.1, 0.5] t_c", "S13 Fig, C26"),
    )
    kv = dict.fromkeys(kin, np.nan)
    if f.has_geometry:
        th = kinematics.theta_samples(f)["theta"].values
        kv["guidance"] = float(np.mean(np.abs(th) < np.pi / 2)) if th.size else np.nan
        kv["guidance_all"] = float(kinematics.guidance_all(f))
        kv["theta_circular_variance"] = float(kinematics.circular_variance(th))
        kv["theta_backward_fraction"] = float(np.mean(np.abs(th) > 0.75 * np.pi)) if th.size else np.nan
        cvv = kinematics.velocity_correlation(f, windows=[(0.1, 0.5)]).isel(window=0)
        kv["correlation_length"] = float(kinematics.correlation_length(cvv, 0.0))
        kv["correlation_length_1e"] = float(kinematics.correlation_length(cvv, float(np.exp(-1))))
    for k, (u, ln, fig) in kin.items():
        put(k, kv[k], u, ln, fig, miss=None if f.has_geometry else NO_GEOMETRY)

    # ------------------------------------------------------------------ topology
    if "t1_time" in f.ds:
        for k, v in topology.t1_rates(f).data_vars.items():
            if k == "t1_rate_near_wound_per_cell" and not f.has_geometry:
                v = v.copy()
                v.attrs["missing"] = NO_GEOMETRY
            out[k] = v
            out[k].attrs.setdefault("figure", "Fig 4D, C68-C70")
    if f.has_geometry:
        le = topology.leading_edge_loss(f)
        put("leading_edge_cells_initial", int(le["initial"]), "1", "leading-edge cells at t = 0", "S12 Fig, C86")
        put("leading_edge_fractional_loss", float(le["fractional_loss"]), "1",
            "fraction of initial leading-edge cells off the edge at A = 0.2 A(0)", "S12 Fig, C86",
            reached=int(le["reached"]), time_min=float(le["time"]))
    else:
        n0 = float(f.ds["n_wound_cells"].values[0]) if "n_wound_cells" in f.ds else np.nan
        put("leading_edge_cells_initial", n0, "1", "leading-edge cells at t = 0", "S12 Fig, C86")
        put("leading_edge_fractional_loss", np.nan, "1", "leading-edge fractional loss", "C86", miss=NO_GEOMETRY)

    # ------------------------------------------------------------------ geometry and energies
    shp = geometry.wound_shape(f)
    big = time_window(f.time, 0.0, win) & (f.area >= 0.1 * f.area[0])
    circ = shp["circularity"].values
    put("circularity", nanmean(circ[big]), "1", "time-mean wound circularity 4 pi A/P^2 (A >= 0.1 A0)", "C23")
    put("circularity_min", float(np.nanmin(circ[big])) if big.any() else np.nan, "1",
        "minimum circularity over frames with A >= 0.1 A0", "C23")
    gm = None if f.has_geometry else NO_GEOMETRY
    put("roughness", nanmean(shp["roughness"].values[big]), "1",
        "time-mean edge roughness P/P_hull - 1 (A >= 0.1 A0)", "C23, C63", miss=gm)
    put("aspect_ratio_initial", float(shp["aspect_ratio"].values[0]), "1",
        "second-moment aspect ratio of the wound at t = 0", "S5 Fig, C54", miss=gm)
    put("negative_curvature_fraction_half", _at(f.time, shp["negative_curvature_fraction"].values, 0.5 * win),
        "1", "fraction of perimeter with kappa < 0 at 0.5 t_c", "Fig 2G, C63", miss=gm)
    tw = time_window(f.time, 0.0, win)
    for name, var, u, ln, fig in (
            ("mean_shape_index", "mean_shape_index", "1", "time mean of the mean cell shape index", "S10 Fig B, C73, C78"),
            ("sd_shape_index", "sd_shape_index", "1", "time mean of the across-cell SD of q_i", "S10 Fig B, C78"),
            ("mean_tissue_energy", "tissue_energy", "nN um", "time mean of the tissue energy (A40)", "S10 Fig A, C77"),
            ("mean_adhesion_energy", "adhesion_energy", "nN um", "time mean of the focal-adhesion energy", "S10 Fig F, C80"),
            ("mean_purse_string_energy", "purse_string_energy", "nN um", "time mean of the purse-string energy", ""),
            ("mean_bound_fraction", "bound_fraction", "1", "time mean of the bound vertex fraction", "")):
        val = trapezoid_mean(f.time[tw], f.ds[var].values[tw]) if var in f.ds else np.nan
        put(name, val, u, ln + " over [0, t_c]", fig, miss=None if var in f.ds else f"{var} not recorded")

    # ------------------------------------------------------------------ adhesion orientation
    av = dict(crawling_below45=np.nan, purse_string_below45=np.nan, crawling_n=0, purse_string_n=0)
    if f.has_geometry and "vertex_bond_fx" in f.ds:
        av = adhesion.bond_angle_fractions(adhesion.bond_angles(f))
    put("psi_below45_crawling", float(av["crawling_below45"]), "1",
        "fraction of crawling leading-edge bonds with psi < 45 deg", "S3 Fig A, C20", miss=gm,
        n=int(av["crawling_n"]))
    put("psi_below45_purse_string", float(av["purse_string_below45"]), "1",
        "fraction of purse-string leading-edge bonds with psi < 45 deg", "S3 Fig B, C21, C22", miss=gm,
        n=int(av["purse_string_n"]))

    # ------------------------------------------------------------------ claim reductions
    # sufficient statistics and small distributions that let woundheal.claims pool samples over
    # replicates from the scalar summaries (C18, C58-C60, C64, C65; docs/claims.md)
    try:
        _claim_reductions(f, out, ser, None if f.has_geometry else NO_GEOMETRY)
    except Exception as e:  # noqa: BLE001 - these extras must never cost the run its summary
        for name in CLAIM_REDUCTIONS:
            out[name] = xr.DataArray(np.nan, attrs=dict(missing=f"{type(e).__name__}: {e}"))

    try:
        _pattern_reductions(f, out, None if f.has_geometry else NO_GEOMETRY)
    except Exception as e:  # noqa: BLE001 - as above
        for name in PATTERN_REDUCTIONS:
            out[name] = xr.DataArray(np.nan, attrs=dict(missing=f"{type(e).__name__}: {e}"))

    if coords:
        ds = xr.Dataset(out, coords=params_coords(f))
    else:
        # the same Dataset without coordinates, from the bare variables: a fifth of the cost of
        # aligning some 160 DataArrays (tests/observables/test_summary.py)
        ds = xr.Dataset({k: v.variable for k, v in out.items()})
    ds.attrs.update(params=json.dumps(f.params, sort_keys=True), seed=int(f.seed),
                    woundheal_version=str(f.ds.attrs.get("woundheal_version", "")),
                    stop_reason=str(f.ds.attrs.get("stop_reason", "")), traction_law=law,
                    traction_grid_spacing_um=float(TO._hg(f, h_g)),
                    description="scalar observables of one run (woundheal.observables.summarize)")
    return ds


N_THETA_BINS = 24
#: (kappa, v_n) sufficient statistics per run: pooled least squares over replicates is exact
VN_KAPPA_STATS = ("n", "sum_k", "sum_v", "sum_kk", "sum_kv", "sum_vv", "n_neg", "sum_v_neg", "n_pos", "sum_v_pos")
#: units of each statistic: kappa in 1/um, v_n in um/hr (kappa v_n in 1/hr)
VN_KAPPA_UNITS = dict(n="1", sum_k="um-1", sum_v="um hr-1", sum_kk="um-2", sum_kv="hr-1", sum_vv="um2 hr-2",
                      n_neg="1", sum_v_neg="um hr-1", n_pos="1", sum_v_pos="um hr-1")
THETA_CENTRES_DEG = np.sort(np.where(np.arange(N_THETA_BINS) * 15.0 > 180.0, np.arange(N_THETA_BINS) * 15.0 - 360.0,
                                     np.arange(N_THETA_BINS) * 15.0))
CLAIM_REDUCTIONS = (("edge_traction_area_rho", "edge_traction_area_p", "kappa_q25", "kappa_q75")
                    + tuple(f"vn_kappa_{k}" for k in VN_KAPPA_STATS)
                    + tuple(f"theta_count_{i:02d}" for i in range(N_THETA_BINS)))


def _claim_reductions(f, out: dict, ser, gm):
    """Per-run reductions for the claim checks, added to ``out``; NaN with ``missing`` when the run
    cannot give them (``ser``: the traction series or None; ``gm``: why geometry is missing)."""
    put = partial(_put, out)

    # C18: Spearman rho(A(t), |edge T_r(t)|) over the substrate frames with A >= 0.05 A0
    rho = pv = np.nan
    miss = None
    if ser is None:
        miss = TO.NO_SUBSTRATE if not f.has_substrate else "traction reductions skipped"
    elif gm:
        miss = gm
    else:
        t = ser["time"].values
        er = np.abs(ser["edge_T_r"].values)
        area = np.interp(t, f.time, f.area)
        m = np.isfinite(er) & (area >= 0.05 * f.area[0])
        if m.sum() >= 3 and np.ptp(er[m]) > 0 and np.ptp(area[m]) > 0:
            # imported here, not per summary: scipy.stats is 0.5 s of a summary job's 2 s start-up,
            # and only runs that record the substrate reach this line
            from scipy import stats

            r = stats.spearmanr(area[m], er[m])
            rho, pv = float(r.statistic), float(r.pvalue)
    put("edge_traction_area_rho", rho, "1", "Spearman rho(A(t), |mean edge T_r(t)|), frames with A >= 0.05 A0",
        "C18", miss=miss)
    put("edge_traction_area_p", pv, "1", "two-sided p of edge_traction_area_rho", "C18", miss=miss)

    # C64, C65: theta counts in 24 bins centred on k 15 deg, one scalar per bin (pooled over
    # replicates by summing), ordered by centre from -165 deg to 180 deg
    counts = np.full(N_THETA_BINS, np.nan)
    if not gm:
        th = kinematics.theta_samples(f)["theta"].values
        th = th[np.isfinite(th)]
        dens = kinematics.theta_distribution(th, N_THETA_BINS)
        counts = np.round(dens.values * th.size * (2 * np.pi / N_THETA_BINS)) if th.size else np.zeros(N_THETA_BINS)
        centres = np.rad2deg(dens["theta"].values)
    else:
        centres = THETA_CENTRES_DEG
    for i in range(N_THETA_BINS):
        put(f"theta_count_{i:02d}", float(counts[i]), "1",
            f"theta samples in the 15-deg bin centred on {centres[i]:g} deg", "Fig 4B, C64, C65", miss=gm)

    # C58-C60: (kappa, v_n) sums over the wound-vertex samples of t <= 0.7 t_c
    vals = dict.fromkeys(VN_KAPPA_STATS, np.nan)
    q = (np.nan, np.nan)
    if not gm:
        ev = geometry.edge_velocity_curvature(f)
        k, v = ev["kappa"].values, ev["v_n"].values
        ok = np.isfinite(k) & np.isfinite(v)
        k, v = k[ok], v[ok]
        vals.update(n=float(k.size), sum_k=float(k.sum()), sum_v=float(v.sum()), sum_kk=float(k @ k),
                    sum_kv=float(k @ v), sum_vv=float(v @ v), n_neg=float((k < -0.05).sum()),
                    sum_v_neg=float(v[k < -0.05].sum()), n_pos=float((k > 0.05).sum()),
                    sum_v_pos=float(v[k > 0.05].sum()))
        if k.size:
            q = (float(np.percentile(k, 25)), float(np.percentile(k, 75)))
    for key in VN_KAPPA_STATS:
        put(f"vn_kappa_{key}", vals[key], VN_KAPPA_UNITS[key], f"(kappa, v_n) sample statistic {key} (t <= 0.7 t_c)",
            "Fig 2F, C58-C60", miss=gm)
    put("kappa_q25", q[0], "um-1", "25th percentile of the wound-vertex curvature samples", "C59", miss=gm)
    put("kappa_q75", q[1], "um-1", "75th percentile of the wound-vertex curvature samples", "C59", miss=gm)


#: C13 distance bins (5 um, d in [0, 50] um) and C27 separation bins (2 um over [2R, 2R + 40] um)
N_PROFILE_BINS = 10
N_OPPOSITE_BINS = 20
PATTERN_REDUCTIONS = (tuple(f"speed_profile_{q}_{i:02d}" for q in ("vr", "vt", "n") for i in range(N_PROFILE_BINS))
                      + ("band_width_early", "band_width_late", "near_vtheta_early", "near_vtheta_late",
                         "near_ratio_early", "near_ratio_late", "cvv_opposite_min")
                      + tuple(f"cvv_opposite_{j:02d}" for j in range(N_OPPOSITE_BINS)))


def _pattern_reductions(f, out: dict, gm):
    """Per-run reductions of the velocity kymographs and C_vv for C13-C15 and C27, added to
    ``out`` (spec 2.2): the early speed profile against distance from the wound boundary, the
    band width and near-edge speeds in the early [0.05, 0.3] and late [0.6, 0.9] t_c windows,
    and C_vv(r) at 0.3 t_c over r in [2R, 2R + 40] um. Censored runs use t_end for t_c."""
    put = partial(_put, out)

    win = f.closure["window"]
    prof = kinematics.speed_profile(f, 0.0, 0.15 * win) if not gm else None
    for i in range(N_PROFILE_BINS):
        d = (i + 0.5) * 5.0
        for q, var, u, ln in (("vr", "abs_v_r", "um hr-1", "bin-mean |v_r|"),
                              ("vt", "abs_v_theta", "um hr-1", "bin-mean |v_theta|"),
                              ("n", "n", "1", "cell-frame samples")):
            v = float(prof[var].values[i]) if prof is not None else np.nan
            put(f"speed_profile_{q}_{i:02d}", v, u, f"{ln}, t <= 0.15 t_c, d in [{d - 2.5:g}, {d + 2.5:g}) um "
                "from the wound boundary", "Fig 1D-E, C13", miss=gm, d_um=d)
    early, late = (0.05 * win, 0.3 * win), (0.6 * win, 0.9 * win)
    w = kinematics.radial_band_width(f) if not gm else None
    for tag, (lo, hi) in (("early", early), ("late", late)):
        wv = nanmean(w.values[time_window(f.time, lo, hi)]) if w is not None else np.nan
        put(f"band_width_{tag}", wv, "um", f"mean band width of high |v_r| over [{lo / win:g}, {hi / win:g}] t_c",
            "Fig 1D, C14", miss=gm)
        ne = kinematics.near_edge_speeds(f, lo, hi) if not gm else None
        put(f"near_vtheta_{tag}", float(ne["abs_v_theta"]) if ne is not None else np.nan, "um hr-1",
            f"mean |v_theta| within 10 um of the wound over [{lo / win:g}, {hi / win:g}] t_c", "Fig 1E, C15", miss=gm)
        put(f"near_ratio_{tag}", float(ne["ratio"]) if ne is not None else np.nan, "1",
            f"mean |v_theta| / mean |v_r| within 10 um over [{lo / win:g}, {hi / win:g}] t_c", "Fig 1E, C15", miss=gm)
    R = float(f.param("R", 15.0))
    vals = np.full(N_OPPOSITE_BINS, np.nan)
    if not gm:
        cvv = kinematics.velocity_correlation(f, targets=(0.3,), r_max=2 * R + 40.0).isel(t_over_tc=0)
        r = cvv["r"].values
        c = np.where(cvv["n_pairs"].values >= 20, cvv.values, np.nan)
        sel = (r >= 2 * R) & (r <= 2 * R + 40.0)
        vals[:min(N_OPPOSITE_BINS, int(sel.sum()))] = c[sel][:N_OPPOSITE_BINS]
    for j in range(N_OPPOSITE_BINS):
        put(f"cvv_opposite_{j:02d}", float(vals[j]), "1", f"C_vv at 0.3 t_c, r bin {j} of [2R, 2R + 40] um "
            "(2-um bins)", "S13 Fig, C27", miss=gm, r_um=2 * R + 2.0 * j + 1.0)
    put("cvv_opposite_min", float(np.nanmin(vals)) if np.isfinite(vals).any() else np.nan, "1",
        "minimum of C_vv(r) over r in [2R, 2R + 40] um at 0.3 t_c", "S13 Fig, C27", miss=gm)


def stack_runs(summaries, dims=("k_p",)) -> xr.Dataset:
    """Combine run summaries (units kept per variable) into one Dataset over the swept
    parameter ``dims`` and
    ``replicate`` (each summary must carry those as 0-d coordinates, as :func:`summarize`
    gives them), the grid that every sweep figure (Fig 1G, 2, 3, 4, S4-S14) plots. Missing grid
    cells become NaN."""
    parts = []
    for s in summaries:
        s = s.drop_vars("seed", errors="ignore")
        parts.append(s.expand_dims(list(dims) + ["replicate"]))
    return xr.combine_by_coords(parts, combine_attrs="drop_conflicts")

