"""Synthetic figure summaries with planted effects, in the layout of the pipeline's
``results/<figure>/summary.nc`` groups (swept parameters and ``replicate`` as dimensions, ``ts_*``
series over ``t``), so the claim checks can be tested without simulations.

``paper_world()`` plants the paper's findings (mixed mode fastest, PS slower on stiff substrates,
PS tractions inward, ...); ``paper_world(flip=True)`` reverses them. Numbers are invented.
"""
from __future__ import annotations

import itertools
import json

import numpy as np
import xarray as xr

KP = [0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 1000.0]
MODES = {"C": 0.0, "PS": 1000.0, "M": 4.0, "CS": -1.0}
T_MAX = 360.0
DT = 0.6
THETA_CENTRES = np.sort(np.where(np.arange(24) * 15.0 > 180.0, np.arange(24) * 15.0 - 360.0, np.arange(24) * 15.0))


def _kp_shape(k):
    """Closure time (min) of the default wound against k_p: minimum at k_p = 4."""
    if k < 0:          # curvature sensing: as fast as the mixed mode
        return 68.0
    return {0.0: 110.0, 0.5: 96.0, 1.0: 86.0, 2.0: 76.0, 4.0: 70.0, 8.0: 76.0, 16.0: 92.0, 1000.0: 150.0}[k]


def _tc(p, flip):
    k = p["k_p"]
    base = _kp_shape(k)
    if flip:   # the reversed world: crawling fastest, purse-string insensitive, M slowest
        base = {0.0: 60.0, 1000.0: 90.0}.get(k, 140.0 if k >= 0 else 160.0)
    t = base * (p["R"] / 15.0) * (1 - 0.1 * (p["AR"] - 1)) * (1 - 0.3 * (p["p0"] - 3.6)) * (1 - 0.01 * (p["v0"] - 10))
    if k >= 8 and not flip:
        t *= 1 + 0.03 * p["E_s"]
    if not p["t1"]:
        t = T_MAX * (0.5 if flip else 1.5)
    t *= (1 + 0.02 * (p["k_off"] < 25)) * (1 - 0.0003 * (p["gamma_ps"] - 300)) * (1 - 0.02 * (p["f_p"] - 2))
    if p["N"] < 100:   # S14 A: smaller tissues close faster, plateau from N = 100 (C07); rho: no effect (C08)
        t *= 0.8 if not flip else 1.3
    if flip and p["k_off"] != 25.0:
        t *= 1 + 0.002 * p["k_off"]
    return t


def _cell(p, rep, rng, flip):
    t_c = _tc(p, flip) * (1 + 0.02 * rng.standard_normal())
    cens = t_c >= T_MAX
    tcap = min(t_c, T_MAX)
    k = p["k_p"]
    tt = np.arange(0, T_MAX + DT / 2, DT)
    area = np.where(tt <= tcap, np.exp(-np.log(100) * (tt / t_c) ** 1.5), np.nan)
    if k >= 1000 and not flip:
        # C25: a purse-string wound whose area falls linearly, so R_eff = R sqrt(1 - t/t_c) speeds
        # up as it shrinks (the reversed world keeps the curve above, which slows down)
        area = np.where(tt <= tcap, np.clip(1 - 0.99 * tt / t_c, 0, None), np.nan)
    if k == 0:
        cov = np.zeros_like(tt)
    elif k >= 1000 or k < 0:
        cov = np.where(tt > 0, 1.0, 0.0)
    else:
        cov = 1 - np.exp(-k * tt / 60.0)
    cov = np.where(tt <= tcap, cov, np.nan)
    se_scale = 1e4 / t_c * (p["R"] / 15.0) ** 2 / np.sqrt(p["E_s"])
    se = np.where(tt <= tcap, se_scale * (1 + (0.5 if k >= 1000 else 0.0) * (1 - np.nan_to_num(area))), np.nan)
    te = np.where(tt <= tcap, 100.0 + (0 if p["t1"] else 30.0) * (-1 if flip else 1) + rng.standard_normal(tt.size), np.nan)
    q = np.where(tt <= tcap, 3.8 + (0 if p["t1"] else 0.1) * (-1 if flip else 1), np.nan)
    sdq = np.where(tt <= tcap, 0.2 + (0 if p["t1"] else 0.05) * (-1 if flip else 1), np.nan)
    es = p["E_s"]
    sgn = -1 if flip else 1
    mu = {0.0: -30.0, 1000.0: 50.0}.get(k, 5.0) * np.sqrt(es) * sgn + rng.standard_normal()
    kp_rank = KP.index(k) if k in KP else 4
    v = dict(
        closure_time=np.nan if cens else t_c, closure_time_5pct=t_c * 0.9, censored=int(cens), closure_time_capped=tcap,
        failed=0, initial_wound_area=np.pi * p["R"] ** 2, t_end=tcap,
        edge_speed=12.0 + rng.standard_normal(), edge_speed_r2=0.95, closure_timescale=t_c / 3,
        coverage_15min=float(1 - np.exp(-k * 0.25)) if 0 < k < 1000 else float(k >= 1000),
        coverage_half_tc=0.9 if k > 0 else 0.0, coverage_08_tc=0.95 if k > 0 else 0.0,
        mean_strain_energy=se_scale * (1 + 0.01 * rng.standard_normal()),
        mean_traction_magnitude=120.0 * (1 + 0.1 * rng.standard_normal()),
        edge_traction_r_early=50.0 * sgn, edge_traction_r_late=-50.0 * sgn,
        edge_traction_r_positive_fraction={0.0: 0.97, 1000.0: 0.02}.get(k, 0.5) if not flip else 0.5,
        band_traction_r_mean=-20.0 * sgn, edge_traction_rms_ratio=0.8,
        traction_localisation_03=3.0, traction_localisation_06=3.0, traction_azimuthal_cv_03=0.5,
        traction_azimuthal_cv_06=0.5, traction_azimuthal_cv=0.5 - 0.001 * p["k_off"],
        mu_eff=mu, edge_traction_area_rho=-0.8 * sgn, edge_traction_area_p=1e-5,
        guidance=0.5 + 0.05 * kp_rank * sgn - 0.2 * (p["p0"] - 3.6) * sgn + 0.01 * rng.standard_normal(),
        t1_rate=20 + 10 * (p["p0"] - 3.6) * sgn - 3 * abs(np.log(max(k, 0) + 0.5) - np.log(4.5)) * sgn + 0.1 * rng.standard_normal(),
        t1_rate_per_cell=0.1, theta_circular_variance=(0.6 if k == 0 else 0.2 if k >= 1000 else 0.4) + 0.01 * rng.standard_normal(),
        theta_backward_fraction=0.05 if k >= 1000 else 0.2,
        correlation_length=50.0, correlation_length_1e=10.0, psi_below45_crawling=0.7, psi_below45_purse_string=0.6 if k >= 1000 else 0.3,
        circularity=0.95 if k >= 1000 else 0.8, circularity_min=0.92 if k >= 1000 else 0.7,
        roughness=0.01 if k >= 1000 else 0.05, negative_curvature_fraction_half=0.0 if k >= 1000 else 0.1,
        mean_shape_index=3.7 + 0.5 * max(p["p0"] - 3.7, 0), sd_shape_index=0.2, mean_tissue_energy=100.0,
        mean_adhesion_energy=0.0, leading_edge_cells_initial=9.0, leading_edge_fractional_loss=0.1,
    )
    # C13-C15: speeds fall with distance from the wound (the first 5-um bin empty, as in the
    # model), the fast band narrows and |v_theta| near the edge drops; C27: opposite sides
    # anti-correlated. Deterministic in the replicate (no draws: the other planted values keep
    # their random streams).
    for i in range(10):
        d = (i + 0.5) * 5.0
        prof = 20.0 * np.exp(-d / 15.0) if not flip else 2.0 + 0.3 * d
        v[f"speed_profile_vr_{i:02d}"] = np.nan if i == 0 else prof * (1 + 0.01 * rep)
        v[f"speed_profile_vt_{i:02d}"] = np.nan if i == 0 else 0.5 * prof * (1 + 0.01 * rep)
        v[f"speed_profile_n_{i:02d}"] = 0.0 if i == 0 else 100.0
    early, late = (20.0 + rep, 10.0 + rep) if not flip else (10.0 + rep, 20.0 + rep)
    v.update(band_width_early=early, band_width_late=late, near_vtheta_early=early / 4, near_vtheta_late=late / 4,
             near_ratio_early=early / 40, near_ratio_late=late / 40)
    for j in range(20):
        v[f"cvv_opposite_{j:02d}"] = (-0.15 if not flip else 0.05) * np.sin(np.pi * (j + 0.5) / 20) + 0.001 * rep
    v["cvv_opposite_min"] = min(v[f"cvv_opposite_{j:02d}"] for j in range(20))
    # theta density: a peak at 0, wider for crawling with a bump at +-pi
    w = 20.0 if k >= 1000 else 60.0
    dens = np.exp(-0.5 * (THETA_CENTRES / w) ** 2)
    if k == 0:
        dens += 0.3 * np.exp(-0.5 * ((np.abs(THETA_CENTRES) - 180.0) / 20.0) ** 2)
    dens /= dens.sum() * np.deg2rad(15.0)
    # (kappa, v_n) samples: PS proportional to curvature, C flat, M fast
    kap = rng.uniform(-0.2, 0.2, 400)
    vn = {0.0: 15.0 + 0 * kap, 1000.0: 20.0 + 100.0 * kap * sgn}.get(k, 30.0 - 20.0 * kap) + rng.standard_normal(400)
    stats = dict(n=400.0, sum_k=kap.sum(), sum_v=vn.sum(), sum_kk=kap @ kap, sum_kv=kap @ vn, sum_vv=vn @ vn,
                 n_neg=float((kap < -0.05).sum()), sum_v_neg=vn[kap < -0.05].sum(), n_pos=float((kap > 0.05).sum()),
                 sum_v_pos=vn[kap > 0.05].sum())
    for key, val in stats.items():
        v[f"vn_kappa_{key}"] = float(val)
    v["kappa_q25"], v["kappa_q75"] = float(np.percentile(kap, 25)), float(np.percentile(kap, 75))
    series = dict(ts_area_fraction=area, ts_purse_string_fraction=cov, ts_strain_energy=se, ts_tissue_energy=te,
                  ts_mean_shape_index=q, ts_sd_shape_index=sdq)
    return v, series, dens, tt


DEFAULT = dict(k_p=4.0, R=15.0, AR=1.0, E_s=4.0, p0=3.6, v0=10.0, t1=True, k_off=25.0, gamma_ps=300.0, f_p=2.0,
               flower_eps=0.0, adhesion="constant", N=150.0, rho=0.6)


def make_sweep(figure, sweep, grid: dict, n_rep=5, flip=False, seed=0, t_max=T_MAX):
    dims = list(grid)
    rng = np.random.default_rng(seed)
    cells = {}
    tt = None
    for combo in itertools.product(*(grid[d] for d in dims)):
        p = dict(DEFAULT)
        for d, x in zip(dims, combo):
            if d == "mode":
                p["k_p"] = MODES[x]
            else:
                p[d] = x
        for r in range(n_rep):
            cells[(combo, r)] = _cell(p, r, rng, flip)
            tt = cells[(combo, r)][3]
    shape = [len(grid[d]) for d in dims] + [n_rep]
    first = next(iter(cells.values()))
    data = {}
    for name in first[0]:
        a = np.empty(shape)
        for (combo, r), c in cells.items():
            a[tuple(grid[d].index(x) for d, x in zip(dims, combo)) + (r,)] = c[0][name]
        data[name] = (dims + ["replicate"], a)
    for name in first[1]:
        a = np.empty(shape + [len(tt)])
        for (combo, r), c in cells.items():
            a[tuple(grid[d].index(x) for d, x in zip(dims, combo)) + (r,)] = c[1][name]
        data[name] = (dims + ["replicate", "t"], a)
    for i in range(24):   # theta counts per bin, 1000 samples a run
        a = np.empty(shape)
        for (combo, r), c in cells.items():
            a[tuple(grid[d].index(x) for d, x in zip(dims, combo)) + (r,)] = np.round(c[2][i] * 1000 * np.deg2rad(15.0))
        data[f"theta_count_{i:02d}"] = (dims + ["replicate"], a)
    rid = np.empty([len(grid[d]) for d in dims], dtype=object)
    for combo in itertools.product(*(grid[d] for d in dims)):
        rid[tuple(grid[d].index(x) for d, x in zip(dims, combo))] = f"r{figure}{sweep}{'_'.join(map(str, combo))}"
    data["run_id"] = (dims, rid.astype(str))
    coords = {d: grid[d] for d in dims}
    coords["replicate"] = list(range(n_rep))
    coords["t"] = tt
    ds = xr.Dataset(data, coords=coords)
    ds.attrs = dict(figure=figure, sweep=sweep, dims=",".join(dims), params=json.dumps({"t_max": t_max}))
    return ds


def paper_world(flip=False, n_rep=5):
    """``{figure: {sweep: Dataset}}`` for the tier-1 sweeps."""
    modes3 = ["C", "PS", "M"]
    kw = dict(flip=flip, n_rep=n_rep)
    d = {
        "fig1": dict(G=make_sweep("fig1", "G", {"k_p": [0.0, 4.0, 1000.0]}, flip=flip, n_rep=10, seed=1),
                     G_inset=make_sweep("fig1", "G_inset", {"k_p": KP}, seed=2, **kw),
                     CF=make_sweep("fig1", "CF", {}, seed=3, **kw)),
        "fig2": dict(AB=make_sweep("fig2", "AB", {"R": [10.0, 15.0, 20.0, 25.0, 30.0], "k_p": KP}, seed=4, **kw),
                     CD=make_sweep("fig2", "CD", {"AR": [1.0, 2.0, 4.0], "k_p": KP}, seed=5, **kw),
                     E=make_sweep("fig2", "E", {"flower_eps": [0.1, 0.2], "mode": ["C", "PS", "M", "CS"]}, seed=6, **kw),
                     FG=make_sweep("fig2", "FG", {"mode": ["C", "PS", "M", "CS"]}, seed=7, **kw)),
        "fig3": dict(AB=make_sweep("fig3", "AB", {"E_s": [0.5, 1.0, 4.0, 16.0], "k_p": KP}, seed=8, **kw),
                     F=make_sweep("fig3", "F", {"E_s": [0.5, 1.0, 4.0, 16.0], "mode": modes3}, seed=9, **kw)),
        "fig4": dict(CDE=make_sweep("fig4", "CDE", {"p0": [3.0, 3.6, 4.2], "k_p": KP}, seed=10, **kw),
                     AB=make_sweep("fig4", "AB", {"mode": modes3}, seed=11, **kw)),
        "s2": dict(AD=make_sweep("s2", "AD", {"mode": modes3}, seed=12, **kw),
                   E=make_sweep("s2", "E", {"mode": modes3}, seed=13, **kw)),
        "s4": dict(BC=make_sweep("s4", "BC", {"adhesion": ["catch", "constant"], "E_s": [1.0, 4.0, 16.0], "mode": modes3},
                                 seed=14, **kw)),
        "s10": dict(AF=make_sweep("s10", "AF", {"t1": [True, False]}, seed=15, **kw)),
    }
    d["s13"] = dict(AC=make_sweep("s13", "AC", {"mode": modes3}, seed=16, **kw))
    d["s14"] = dict(A=make_sweep("s14", "A", {"N": [50.0, 100.0, 150.0, 200.0]}, seed=17, **kw),
                    B=make_sweep("s14", "B", {"rho": [0.2, 0.6, 1.2]}, seed=18, **kw))
    speeds = np.array([15.0, 14.0, 16.0]) if not flip else np.array([3.0, 3.1, 3.2])
    d["methods"] = {"single_cell": xr.Dataset(
        dict(single_cell_speed=("replicate", speeds), single_cell_speed_along=("replicate", speeds)),
        coords=dict(replicate=[0, 1, 2]), attrs=dict(f_p_uN=2.0, figure="methods", sweep="single_cell"))}
    d["s11"] = {"fig2_AB": d["fig2"]["AB"], "fig3_AB": d["fig3"]["AB"], "fig4_CDE": d["fig4"]["CDE"]}
    return d
