"""Every claim check can be seen to PASS, to FAIL and to be NOT RUN (issue 16, item 4).

``CASES[cid]`` gives, per verdict, a function of the two synthetic worlds (``W`` = the paper's
effects planted, ``F`` = reversed; tests/claims/synthetic.py) that returns the summaries on which
the check must give that verdict. The case functions copy what they change, so the worlds are built
once. A verdict a check cannot give by construction is listed in ``IMPOSSIBLE`` with the reason
(e.g. C40 and C62 need observables the summaries do not carry, C12 and C39 read no summaries) and
the test asserts that too, so a change that makes it possible shows up here.
"""
import json

import numpy as np
import pytest
import xarray as xr

from woundheal import claims
from woundheal.claims import FAIL, NOT_RUN, PASS

from .synthetic import KP, T_MAX, make_sweep, paper_world


@pytest.fixture(scope="module")
def worlds():
    return paper_world(), paper_world(flip=True)


# ---------------------------------------------------------------- helpers (copy, never mutate)
def cp(d):
    return {f: dict(sw) for f, sw in d.items()}


def like(x, ref):
    """``x`` broadcast to the dims (and order) of ``ref``."""
    if not isinstance(x, xr.DataArray):
        x = xr.DataArray(x)
    return xr.broadcast(x, ref)[0].transpose(*ref.dims)


def put(d, fig, sweep, ds):
    d = cp(d)
    d.setdefault(fig, {})[sweep] = ds
    return d


def setv(d, fig, sweep, **fns):
    """Replace variables of d[fig][sweep]: ``name=f(ds) -> DataArray``."""
    g = d[fig][sweep].copy(deep=True)
    for name, fn in fns.items():
        g[name] = like(fn(g), g[name]) if name in g else fn(g)
    return put(d, fig, sweep, g)


def where(fig, sweep, cond, **values):
    """d[fig][sweep] with ``name`` set to ``value`` (number or f(ds)) where ``cond(ds)``."""
    def fn(d):
        g = d[fig][sweep].copy(deep=True)
        m = cond(g)
        for name, v in values.items():
            g[name] = g[name].where(~like(m, g[name]), like(v(g), g[name]) if callable(v) else v)
        return put(d, fig, sweep, g)
    return fn


def nan(fig, sweep, *names, cond=None):
    """``names`` all NaN (where ``cond``): the observable missing (NotRun naming it)."""
    return where(fig, sweep, cond or (lambda g: xr.ones_like(g["failed"], dtype=bool)),
                 **{n: np.nan for n in names})


def censor(fig, sweep, cond=None):
    """Every run (where ``cond``) censored at T_MAX: no run closed."""
    return where(fig, sweep, cond or (lambda g: xr.ones_like(g["failed"], dtype=bool)),
                 closure_time_capped=T_MAX, closure_time=np.nan, censored=1)


def censor_all(*figs):
    def fn(d):
        for f in figs:
            for name in list(d.get(f, {})):
                d = censor(f, name)(d)
        return d
    return fn


def seq(*fns):
    def fn(d):
        for f in fns:
            d = f(d)
        return d
    return fn


W = lambda w, f: w            # noqa: E731 - the planted world
Fl = lambda w, f: f           # noqa: E731 - the reversed world


def on_w(fn):
    return lambda w, f: fn(w)


def on_f(fn):
    return lambda w, f: fn(f)


def kp_is(k):
    return lambda g: g["k_p"] == k


def mode_is(m):
    return lambda g: g["mode"] == m


# ---------------------------------------------------------------- sweeps the paper world lacks
def s15(rel=0.2, r=0.95):
    g = make_sweep("s15", "AD", {}, seed=30)
    for law, (e, rr) in (("paper", (rel, r)), ("network", (0.5, 0.8))):
        g[f"traction_rel_rms_{law}"] = ("replicate", np.full(5, e))
        g[f"traction_r_min_{law}"] = ("replicate", np.full(5, rr))
    return g


def s4d(sign=+1, tc_sign=+1):
    """S4 Fig D over k_off: |T| up and CV down with 1/k_off, ln A rougher with 1/k_off (sign +1),
    t_c rising with the duty ratio (tc_sign +1)."""
    g = make_sweep("s4", "D", {"k_off": [5.0, 25.0, 100.0, 250.0], "mode": ["C", "PS", "M"]}, seed=31)
    inv = 1.0 / g["k_off"]
    g["mean_traction_magnitude"] = like(100 + sign * 1000 * inv + 0.01 * g["replicate"], g["mean_traction_magnitude"])
    g["traction_azimuthal_cv"] = like(0.5 - sign * 10 * inv + 0.001 * g["replicate"], g["traction_azimuthal_cv"])
    wig = np.cos(np.pi * g["t"] / 0.6)      # alternates frame to frame: left by the 5-min detrend
    g["ts_area_fraction"] = like(g["ts_area_fraction"] * np.exp((0.5 + sign * 0.4) * 5 * inv * wig), g["ts_area_fraction"])
    duty = 500.0 / (500.0 + g["k_off"])
    tc = 100.0 * (1 + tc_sign * 2 * (duty - 0.5)) + 0.1 * g["replicate"]
    g["closure_time_capped"] = like(tc, g["closure_time_capped"])
    return g


def s3(**over):
    g = make_sweep("s3", "AE", {"mode": ["C", "PS", "M"]}, seed=32)
    for name, (mode, v) in over.items():
        g[name] = g[name].where(g["mode"] != mode, v)
    return g


def fig3_soft():
    return make_sweep("fig3", "AB", {"E_s": [0.1, 4.0], "k_p": [0.0, 4.0, 1000.0]}, seed=33)


def s7(flat=False):
    ks = [-0.05, 0.0, 0.05, 0.1, 0.2]
    b = make_sweep("s7", "B", {"kappa_star": ks}, seed=34)
    k = b["kappa_star"]
    t = (60 + 100 * k) if flat else (60 + 2000 * (k - 0.05) ** 2)
    b["closure_time_capped"] = like(t + 0.1 * b["replicate"], b["closure_time_capped"])
    return {"B": b, "B_modes": make_sweep("s7", "B_modes", {"mode": ["C", "PS", "M"]}, seed=35)}


def fig4_p0():
    return make_sweep("fig4", "CDE", {"p0": [2.6, 3.6, 4.6], "k_p": [0.0, 4.0, 1000.0]}, seed=36)


def s9(q_follows=True, p0s=(3.4, 3.6, 3.9, 4.2)):
    g = make_sweep("s9", "A", {"p0": list(p0s)}, seed=37)
    p0 = g["p0"]
    q = xr.where(p0 >= 3.9, p0 - 0.05, 3.7 + 0.1 * (p0 - 3.4)) if q_follows else 3.7 + 0 * p0
    g["mean_shape_index"] = like(q + 0.001 * g["replicate"], g["mean_shape_index"])
    g["t1_rate_per_cell"] = like(0.1 * np.exp(3 * (p0 - 3.4)), g["t1_rate_per_cell"])
    return g


def s8(flip=False):
    return {"AB": make_sweep("s8", "AB", {"v0": [0.0, 10.0, 20.0], "k_p": [0.0, 4.0, 1000.0]}, seed=38, flip=flip),
            "CD": make_sweep("s8", "CD", {"p0": [3.0, 3.6], "v0": [0.0, 10.0, 20.0]}, seed=39, flip=flip)}


def s2f():
    fp = make_sweep("s2", "F_f_p", {"f_p": [1.0, 2.0, 4.0]}, seed=41)
    fp["closure_time_capped"] = like(60 + 40 / fp["f_p"] + 0.1 * fp["replicate"], fp["closure_time_capped"])
    return {"F_gamma_ps": make_sweep("s2", "F_gamma_ps", {"gamma_ps": [150.0, 300.0, 600.0]}, seed=40), "F_f_p": fp}


def add(fig, sweeps):
    def fn(d):
        d = cp(d)
        d.setdefault(fig, {}).update(sweeps)
        return d
    return fn


def vn_slope(fig, sweep, mode, a):
    """Set the pooled OLS slope of v_n on kappa of ``mode`` to ``a`` (um^2/hr) per replicate."""
    def fn(d):
        g = d[fig][sweep].copy(deep=True)
        m = g["mode"] == mode
        n, sk, sv, skk = (g[f"vn_kappa_{k}"] for k in ("n", "sum_k", "sum_v", "sum_kk"))
        g["vn_kappa_sum_kv"] = g["vn_kappa_sum_kv"].where(~m, sk * sv / n + a * (skk - sk ** 2 / n))
        return put(d, fig, sweep, g)
    return fn


def mu_blank(es=4.0, mode="PS"):
    def fn(d):
        g = d["fig3"]["F"].copy(deep=True)
        m = (g["E_s"] == es) & (g["mode"] == mode)
        g["mu_eff"] = g["mu_eff"].where(~m)
        g["mu_eff_n_frames"] = (g["mu_eff"] * 0 + 10).where(~m, 0)
        return put(d, "fig3", "F", g)
    return fn


def k_target_world(d):
    """Fig 2A with k_p*(R) falling from 16 at R = 10 to 1 at R = 30 (C47)."""
    g = d["fig2"]["AB"].copy(deep=True)
    ri = xr.DataArray(np.arange(g.sizes["R"]), dims="R", coords={"R": g["R"]})
    ki = xr.DataArray(np.arange(len(KP)), dims="k_p", coords={"k_p": g["k_p"]})
    t = 100 + 5 * (ki - (6 - ri)) ** 2 + 0.01 * g["replicate"]
    g["closure_time_capped"] = like(t, g["closure_time_capped"])
    return put(d, "fig2", "AB", g)


def se_inverse_tc(fig, sweep):
    return lambda d: setv(d, fig, sweep, mean_strain_energy=lambda g: 1e4 / g["closure_time_capped"])


# ---------------------------------------------------------------- the table
CASES = {
    "C01": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig1", "G"))),
    "C02": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(where("fig1", "G", lambda g: g["k_p"] >= 0,
                                                    closure_time_capped=100.0, censored=1))),
    "C03": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("methods", "single_cell", "single_cell_speed",
                                                  cond=lambda g: g["replicate"] >= 0))),
    "C04": dict(PASS=W, FAIL=on_w(where("fig1", "G_inset", kp_is(0.0), ts_purse_string_fraction=0.1)),
                NOT_RUN=on_w(lambda d: put(d, "fig1", "G_inset", d["fig1"]["G_inset"].sel(k_p=[4.0])))),
    "C05": dict(PASS=W, FAIL=on_w(where("fig1", "G", kp_is(4.0), coverage_15min=0.1)),
                NOT_RUN=on_w(nan("fig1", "G", "coverage_15min"))),
    "C06": dict(PASS=W, FAIL=on_w(where("fig1", "G", kp_is(4.0), ts_area_fraction=lambda g: np.exp(
                    -np.log(100) * g["t"] / g["closure_time_capped"]).where(g["t"] <= g["closure_time_capped"]))),
                NOT_RUN=on_w(where("fig1", "G", kp_is(4.0), ts_area_fraction=0.01))),
    "C07": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("s14", "A"))),
    "C08": dict(PASS=W, FAIL=on_w(lambda d: setv(d, "s14", "B", closure_time_capped=lambda g: g["closure_time_capped"] * (1 + g["rho"]))),
                NOT_RUN=on_w(censor("s14", "B"))),
    "C09": dict(PASS=on_w(add("s15", {"AD": s15()})), FAIL=on_w(add("s15", {"AD": s15(rel=0.5)})), NOT_RUN=W),
    "C10": dict(PASS=W, FAIL=on_w(where("fig1", "CF", lambda g: g["replicate"] >= 0, traction_localisation_03=1.0)),
                NOT_RUN=on_w(nan("fig1", "CF", "traction_localisation_03", cond=lambda g: g["replicate"] >= 0))),
    "C11": dict(PASS=on_w(add("s4", {"D": s4d()})), FAIL=on_w(add("s4", {"D": s4d(sign=-1)})), NOT_RUN=W),
    "C13": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(lambda d: setv(d, "fig1", "CF", **{
                    f"speed_profile_n_{i:02d}": (lambda g, i=i: g[f"speed_profile_n_{i:02d}"] * (i < 3))
                    for i in range(10)}))),
    "C14": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("fig1", "CF", "band_width_late", cond=lambda g: g["replicate"] >= 0))),
    "C15": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("fig1", "CF", "near_vtheta_late", cond=lambda g: g["replicate"] >= 0))),
    "C16": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("fig1", "CF", "edge_traction_r_late", cond=lambda g: g["replicate"] >= 3))),
    "C17": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("s2", "AD", "band_traction_r_mean"))),
    "C18": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("s2", "AD", "edge_traction_area_rho", cond=lambda g: g["replicate"] >= 3))),
    "C19": dict(PASS=W, FAIL=on_w(where("fig1", "CF", lambda g: g["replicate"] >= 0, edge_traction_rms_ratio=5.0)),
                NOT_RUN=on_w(nan("fig1", "CF", "edge_traction_rms_ratio", cond=lambda g: g["replicate"] >= 0))),
    "C20": dict(PASS=on_w(add("s3", {"AE": s3()})), FAIL=on_w(add("s3", {"AE": s3(psi_below45_crawling=("C", 0.3))})),
                NOT_RUN=W),
    "C21": dict(PASS=on_w(add("s3", {"AE": s3()})), FAIL=on_w(add("s3", {"AE": s3(psi_below45_purse_string=("M", 0.9))})),
                NOT_RUN=W),
    "C22": dict(PASS=on_w(add("s3", {"AE": s3()})), FAIL=on_w(add("s3", {"AE": s3(psi_below45_purse_string=("PS", 0.3))})),
                NOT_RUN=W),
    "C23": dict(PASS=on_w(add("s3", {"AE": s3()})), FAIL=on_w(add("s3", {"AE": s3(circularity_min=("PS", 0.5))})),
                NOT_RUN=W),
    "C24": dict(PASS=W, FAIL=on_w(where("fig1", "G", kp_is(0.0), edge_speed_r2=0.5)),
                NOT_RUN=on_w(nan("fig1", "G", "edge_speed"))),
    "C25": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("fig1", "G", "initial_wound_area"))),
    "C26": dict(PASS=W, FAIL=on_w(where("s13", "AC", mode_is("PS"), correlation_length=200.0)),
                NOT_RUN=on_w(nan("s13", "AC", "correlation_length", cond=mode_is("PS")))),
    "C27": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(lambda d: put(d, "s13", "AC", d["s13"]["AC"].drop_vars("cvv_opposite_00")))),
    "C28": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig3", "AB", kp_is(1000.0)))),
    "C29": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig3", "AB", kp_is(0.0)))),
    "C30": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig3", "AB", kp_is(4.0)))),
    "C31": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig3", "AB"))),
    "C32": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig3", "AB"))),
    "C33": dict(PASS=W, FAIL=on_w(lambda d: setv(d, "fig3", "AB", mean_strain_energy=lambda g: g["mean_strain_energy"] * g["E_s"] ** 2)),
                NOT_RUN=on_w(lambda d: put(d, "fig3", "AB", d["fig3"]["AB"].sel(E_s=[0.5])))),
    "C34": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig3", "AB"))),
    "C35": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(mu_blank())),
    "C36": dict(PASS=W, FAIL=on_w(where("fig3", "F", mode_is("M"), mu_eff=500.0)), NOT_RUN=on_w(mu_blank())),
    "C37": dict(PASS=W, FAIL=on_w(where("fig3", "F", mode_is("C"), mu_eff=lambda g: -30.0 / g["E_s"] - 0.01 * g["replicate"])),
                NOT_RUN=on_w(mu_blank())),
    "C38": dict(PASS=on_w(add("fig3", {"AB": fig3_soft()})),
                FAIL=on_w(seq(add("fig3", {"AB": fig3_soft()}), censor("fig3", "AB", lambda g: (g["E_s"] == 0.1) & (g["k_p"] == 0)))),
                NOT_RUN=W),
    "C41": dict(PASS=on_w(where("s4", "BC", lambda g: (g["adhesion"] == "catch") & (g["mode"] == "C") & (g["E_s"] == 4.0),
                                closure_time_capped=200.0)),
                FAIL=W, NOT_RUN=on_w(censor("s4", "BC"))),
    "C42": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("s4", "BC"))),
    "C43": dict(PASS=W, FAIL=on_w(where("s4", "BC", lambda g: (g["adhesion"] == "catch") & (g["mode"] == "M"),
                                        closure_time_capped=lambda g: 50.0 * g["E_s"])),
                NOT_RUN=on_w(censor("s4", "BC"))),
    "C44": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("s4", "BC"))),
    "C45": dict(PASS=on_w(add("s4", {"D": s4d()})), FAIL=on_w(add("s4", {"D": s4d(tc_sign=-1)})),
                NOT_RUN=on_w(seq(add("s4", {"D": s4d()}), censor("s4", "D")))),
    "C46": dict(PASS=W, FAIL=on_w(lambda d: setv(d, "fig2", "AB", closure_time_capped=lambda g: g["closure_time_capped"] * (30.0 / g["R"]) ** 2)),
                NOT_RUN=on_w(censor("fig2", "AB"))),
    "C47": dict(PASS=on_w(k_target_world), FAIL=W, NOT_RUN=on_w(censor("fig2", "AB"))),
    "C48": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig2", "AB", lambda g: g["R"] == 10.0))),
    "C49": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig2", "AB"))),
    "C50": dict(PASS=on_w(where("fig2", "AB", kp_is(0.0), mean_strain_energy=lambda g: g["mean_strain_energy"] * (g["R"] / 15) ** 2)),
                FAIL=W, NOT_RUN=on_w(lambda d: put(d, "fig2", "AB", d["fig2"]["AB"].sel(k_p=[0.5, 1.0])))),
    "C51": dict(PASS=W, FAIL=on_w(lambda d: setv(d, "fig2", "CD", closure_time_capped=lambda g: g["closure_time_capped"] * g["AR"] ** 2)),
                NOT_RUN=on_w(censor("fig2", "CD"))),
    "C52": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig2", "CD"))),
    "C53": dict(PASS=W, FAIL=on_w(lambda d: setv(d, "fig2", "CD", mean_strain_energy=lambda g: g["closure_time_capped"])),
                NOT_RUN=on_w(censor("fig2", "CD"))),
    "C54": dict(FAIL=on_w(where("fig2", "CD", lambda g: (g["AR"] == 4.0) & (g["k_p"] == 0.0), closure_time_capped=110.0)),
                NOT_RUN=W),
    "C55": dict(FAIL=on_w(where("fig2", "CD", lambda g: (g["AR"] == 4.0) & (g["k_p"] == 1000.0), closure_time_capped=300.0)),
                NOT_RUN=W),
    "C56": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig2", "E"))),
    "C57": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig2", "E"))),
    "C58": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("fig2", "FG", "vn_kappa_n", cond=mode_is("PS")))),
    "C59": dict(PASS=W, FAIL=on_w(vn_slope("fig2", "FG", "C", 200.0)), NOT_RUN=on_w(nan("fig2", "FG", "vn_kappa_n", cond=mode_is("C")))),
    "C60": dict(PASS=W, FAIL=on_w(where("fig2", "FG", mode_is("M"), vn_kappa_sum_v=lambda g: 0.1 * g["vn_kappa_sum_v"])),
                NOT_RUN=on_w(nan("fig2", "FG", "vn_kappa_n", cond=mode_is("M")))),
    "C61": dict(PASS=on_w(add("s7", s7())), FAIL=on_w(add("s7", s7(flat=True))), NOT_RUN=on_w(seq(add("s7", s7()), censor_all("s7")))),
    "C63": dict(PASS=W, FAIL=on_w(where("fig2", "FG", mode_is("PS"), negative_curvature_fraction_half=0.5)),
                NOT_RUN=on_w(nan("fig2", "FG", "negative_curvature_fraction_half"))),
    "C64": dict(PASS=W, FAIL=on_w(where("fig4", "AB", mode_is("PS"), theta_backward_fraction=0.5)),
                NOT_RUN=on_w(where("fig4", "AB", mode_is("PS"), **{f"theta_count_{i:02d}": 0.0 for i in range(24)}))),
    "C65": dict(PASS=W, FAIL=on_w(where("fig4", "AB", mode_is("C"), theta_circular_variance=0.1)),
                NOT_RUN=on_w(nan("fig4", "AB", "theta_circular_variance", cond=lambda g: (g["mode"] == "C") & (g["replicate"] > 0)))),
    "C66": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("fig4", "CDE", "guidance"))),
    "C67": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(lambda d: put(d, "fig4", "CDE", d["fig4"]["CDE"].sel(p0=[3.6])))),
    "C68": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(lambda d: put(d, "fig4", "CDE", d["fig4"]["CDE"].sel(p0=[3.6])))),
    "C69": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("fig4", "CDE", "t1_rate"))),
    "C70": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig4", "CDE"))),
    "C71": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor("fig4", "CDE"))),
    "C72": dict(PASS=on_w(add("fig4", {"CDE": fig4_p0()})),
                FAIL=on_w(seq(add("fig4", {"CDE": fig4_p0()}), where("fig4", "CDE", lambda g: g["p0"] == 4.6, closure_time_capped=300.0))),
                NOT_RUN=W),
    "C73": dict(PASS=on_w(add("s9", {"A": s9()})), FAIL=on_w(add("s9", {"A": s9(q_follows=False)})),
                NOT_RUN=on_w(add("s9", {"A": s9(p0s=(3.6,))}))),
    "C74": dict(PASS=on_w(add("s8", s8())),
                FAIL=on_w(seq(add("s8", s8()), where("s8", "AB", kp_is(4.0), closure_time_capped=lambda g: 60 + 5 * g["v0"]))),
                NOT_RUN=on_w(seq(add("s8", s8()), censor_all("s8")))),
    "C75": dict(PASS=on_w(add("s8", s8())), FAIL=on_w(add("s8", s8(flip=True))), NOT_RUN=on_w(seq(add("s8", s8()), censor_all("s8")))),
    "C76": dict(PASS=on_w(add("s8", s8())),
                FAIL=on_w(seq(add("s8", s8()), lambda d: setv(d, "s8", "AB", mean_strain_energy=lambda g: g["closure_time_capped"]))),
                NOT_RUN=on_w(seq(add("s8", s8()), censor_all("s8")))),
    "C77": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("s10", "AF", "ts_tissue_energy", cond=lambda g: g["t1"] == False))),  # noqa: E712
    "C78": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(nan("s10", "AF", "ts_mean_shape_index", cond=lambda g: g["t1"] == False))),  # noqa: E712
    "C79": dict(PASS=W, FAIL=on_w(seq(censor("s10", "AF", lambda g: g["t1"] == True),  # noqa: E712
                                      where("s10", "AF", lambda g: g["t1"] == False,   # noqa: E712
                                            closure_time_capped=100.0, censored=0))),
                NOT_RUN=on_w(censor("s10", "AF"))),
    "C81": dict(PASS=on_w(seq(*(se_inverse_tc("s11", n) for n in ("fig2_AB", "fig3_AB", "fig4_CDE")))), FAIL=W,
                NOT_RUN=on_w(censor_all("s11"))),
    "C82": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(censor_all("fig2", "fig3", "fig4", "s4", "s8"))),
    "C83": dict(PASS=on_w(add("s2", s2f())),
                FAIL=on_w(seq(add("s2", s2f()), lambda d: setv(d, "s2", "F_f_p", closure_time_capped=lambda g: g["closure_time_capped"] * g["f_p"]))),
                NOT_RUN=on_w(seq(add("s2", s2f()), censor("s2", "F_f_p")))),
    "C84": dict(PASS=W, FAIL=on_w(where("s2", "E", mode_is("PS"), ts_strain_energy=lambda g: g["ts_area_fraction"])),
                NOT_RUN=on_w(nan("s2", "E", "ts_strain_energy", cond=mode_is("PS")))),
    "C85": dict(PASS=W, FAIL=on_w(where("fig1", "CF", lambda g: g["replicate"] >= 0, mean_traction_magnitude=5000.0)),
                NOT_RUN=on_w(nan("fig1", "CF", "mean_traction_magnitude", cond=lambda g: g["replicate"] >= 0))),
    "C86": dict(PASS=W, FAIL=on_w(where("fig1", "CF", lambda g: g["replicate"] >= 0, leading_edge_cells_initial=3.0)),
                NOT_RUN=on_w(nan("fig1", "CF", "leading_edge_fractional_loss", cond=lambda g: g["replicate"] >= 0))),
    "C87": dict(PASS=W, FAIL=Fl, NOT_RUN=on_w(mu_blank())),
    # C12 and C39 read no summaries: their FAIL is tested by monkeypatching below
    "C12": dict(PASS=W),
    "C39": dict(PASS=W),
    "C40": dict(NOT_RUN=W),
    "C62": dict(NOT_RUN=W),
    "C80": dict(NOT_RUN=W),
}

#: verdicts a check cannot give by construction, and why (asserted in test_impossible_verdicts)
IMPOSSIBLE = {
    ("C12", NOT_RUN): "arithmetic and the default gamma_ps: no summary is read",
    ("C39", NOT_RUN): "formula check of adhesion.catch_bond_koff: no summary is read",
    ("C40", PASS): "realised k_off and bond tensions are not in the summaries: always NOT RUN",
    ("C40", FAIL): "as C40 PASS",
    ("C62", PASS): "per-cell CS curvature by mode not summarised, no circular CS sweep: always NOT RUN",
    ("C62", FAIL): "as C62 PASS",
    ("C54", PASS): "the required AR_w(t) part is not summarised (n/a): at best NOT RUN, FAIL on the t_c ratio",
    ("C55", PASS): "tip speeds and AR_w(t) not summarised (n/a): at best NOT RUN, FAIL on the MW part",
    ("C80", PASS): "descriptive (no direction in the paper): only reported, never scored",
    ("C80", FAIL): "as C80 PASS",
}

IDS = [f"C{i:02d}" for i in range(1, 88)]
ROWS = [(cid, v) for cid in IDS for v in (PASS, FAIL, NOT_RUN) if (cid, v) not in IMPOSSIBLE
        and not (cid in ("C12", "C39") and v == FAIL)]


def test_table_covers_every_claim_and_verdict():
    for cid in IDS:
        for v in (PASS, FAIL, NOT_RUN):
            have = v.replace(" ", "_") in CASES.get(cid, {}) or (cid, v) in IMPOSSIBLE or (cid in ("C12", "C39") and v == FAIL)
            assert have, f"{cid} has no synthetic {v} case"


@pytest.mark.parametrize("cid, want", ROWS, ids=[f"{c}-{v.replace(' ', '_')}" for c, v in ROWS])
def test_verdict_case(worlds, cid, want):
    data = CASES[cid][want.replace(" ", "_")](*worlds)
    r = claims.evaluate_one(cid, data)
    assert r.verdict == want, (r.statistic, r.note)
    assert "check raised" not in r.note, r.note
    parts = json.loads(r.scores)["parts"]
    if want == FAIL:
        # a *required* sub-test fails, and it is shown with its numbers
        assert any(q["required"] and q["ok"] is False for q in parts), r.statistic
        assert "[FAIL]" in r.statistic
    if want == NOT_RUN:
        assert r.note                           # with the reason
        assert not any(q["required"] and q["ok"] is False for q in parts), r.statistic
    if want == PASS:
        assert all(q["ok"] is True for q in parts if q["required"]) and parts, r.statistic


@pytest.mark.parametrize("cid, v", sorted(IMPOSSIBLE))
def test_impossible_verdicts(worlds, cid, v):
    """The documented impossibilities still hold on every case of the table (if one stops holding,
    add the case and drop the entry)."""
    assert CASES[cid], cid
    for fn in CASES[cid].values():
        assert claims.evaluate_one(cid, fn(*worlds)).verdict != v


def test_c12_fails_when_the_default_tension_is_not_300(monkeypatch):
    import types

    import woundheal.model.params as params

    monkeypatch.setattr(params, "Params", lambda: types.SimpleNamespace(gamma_ps=200.0))
    r = claims.evaluate_one("C12", {})
    assert r.verdict == FAIL and "Params().gamma_ps = 200 nN [FAIL]" in r.statistic, r.statistic


def test_c39_fails_with_the_printed_slip_sign(monkeypatch):
    """The formula as printed (both exponents negative, spec A21): the lifetime only rises, so there
    is no maximum at f* = 3.881 uN."""
    import woundheal.model.adhesion as adhesion

    real = adhesion.catch_bond_koff
    monkeypatch.setattr(adhesion, "catch_bond_koff", lambda f, k0, k1, f0, f1, printed: real(f, k0, k1, f0, f1, True))
    r = claims.evaluate_one("C39", {})
    assert r.verdict == FAIL and "lifetime maximum" in r.statistic and "[FAIL]" in r.statistic, r.statistic
