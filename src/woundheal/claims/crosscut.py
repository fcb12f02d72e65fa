"""Section 2.6 of the spec: cross-cutting claims (C81-C87)."""
from __future__ import annotations

import numpy as np

from ._core import FAIL, NOT_RUN, PASS, VARIANT_SEP, NotRun, Outcome, Part, check, fmt
from ._data import (TC, all_censored, k_of_n, argmin_intermediate, censored_why, constant, dim_values, m_fastest, mode_sel,
                    reps, sel, spearman, tc_trend_part, var, ALPHA)


@check("C81", "every run of every S11 sweep pooled (one point per run): Spearman rho(<SE>, t_c) < 0, p < 0.001; "
              "rho within each sweep reported")
def c81(s):
    if "s11" not in s.data:
        raise NotRun("s11 not built (no results/s11/summary.nc)")
    seen, xs, ys, per, grids = set(), [], [], [], []
    for name in [n for n in s.data["s11"] if VARIANT_SEP not in n]:
        g = s.sweep("s11", name)
        grids.append(g)
        if "run_id" not in g:
            raise NotRun(f"s11/{name} has no run_id")
        t = var(g, TC)
        e = var(g, "mean_strain_energy")
        rid = g["run_id"].broadcast_like(t)
        rep = g["replicate"].broadcast_like(t)
        tv, ev, rv, pv = (np.asarray(a.values).ravel() for a in (t, e, rid, rep))
        sx, sy = [], []
        for a, b, r, k in zip(tv, ev, rv, pv):
            if not (np.isfinite(a) and np.isfinite(b)):
                continue
            sx.append(b)
            sy.append(a)
            if (str(r), int(k)) not in seen:
                seen.add((str(r), int(k)))
                xs.append(b)
                ys.append(a)
        r_, p_ = spearman(sx, sy)
        per.append(f"{name}: {fmt(r_)}")
    rho, p = spearman(xs, ys)
    dead = bool(grids) and all_censored(*grids)
    flat = constant(ys) and not dead
    return Outcome([Part("pooled rho < 0, p < 0.001",
                         None if dead else (bool(rho < 0 and p < 0.001) if np.isfinite(rho) else (False if flat else None)),
                         f"rho = {fmt(rho)}, p = {fmt(p)}" + (" (t_c constant: no relation)" if flat else ""),
                         p=p, why=censored_why(*grids, what="rho") if dead else "(rho undefined)"),
                    Part("per sweep", True, "; ".join(per), required=False)],
                   n=f"{len(xs)} distinct runs", note="runs shared by several sweeps counted once (by run id and replicate)")


def _cells(s):
    """Every (claim, cell) of the robustness meta-check C82 with its argmin-intermediate verdict
    (None: every run of the cell censored, so undefined), and the grids that are not built."""
    out, missing = [], []

    def col(label, fig, sweep, over, where=None, pre=None):
        try:
            g = s.sweep(fig, sweep)
            if pre is not None:
                g = pre(g)
            vals = dim_values(g, over)
        except NotRun as e:
            missing.append(f"{label}: {e}")
            return
        for v in vals:
            if where is not None and not where(v):
                continue
            col_ = sel(g, **{over: v})
            if all_censored(col_):
                # no run of the column closed: its argmin is a tie at t_max, not a failing cell
                out.append((f"{label} {over}={v}", None))
                continue
            try:
                r = argmin_intermediate(col_, key=("C82", label, v))
                out.append((f"{label} {over}={v}", r["ok"]))
            except NotRun as e:
                missing.append(f"{label} {over}={v}: {e}")

    col("C31", "fig3", "AB", "E_s")
    col("C52", "fig2", "CD", "AR")
    col("C71", "fig4", "CDE", "p0")
    col("C75", "s8", "AB", "v0")
    col("C49", "fig2", "AB", "R", where=lambda r: float(r) >= 20)
    # mode comparisons (C56, C44): "M faster than C and PS" is the same balance claim
    try:
        g = s.sweep("fig2", "E")
        for e in dim_values(g, "flower_eps"):
            ok = m_fastest(sel(g, flower_eps=e))
            out.append((f"C56 eps={e}", ok))
    except NotRun as e:
        missing.append(f"C56: {e}")
    try:
        g = s.sweep("s4", "BC")
        for ad in dim_values(g, "adhesion"):
            for es in dim_values(g, "E_s"):
                ok = m_fastest(sel(sel(g, adhesion=ad), E_s=es))
                out.append((f"C44 {ad} E_s={es}", ok))
    except NotRun as e:
        missing.append(f"C44: {e}")
    return out, missing


@check("C82", "meta-check: \"argmin intermediate\" (or M fastest) holds in >= 90 % of the cells of C31, C52, C56, "
              "C71, C75, C49 (R >= 20) and C44 (both adhesion models)")
def c82(s):
    cells, missing = _cells(s)
    if not cells:
        raise NotRun("no grid of the meta-check built: " + "; ".join(missing))
    # a cell whose runs were all censored is undefined: it stays in n (the 90 % is of every cell
    # of the built grids) and decides nothing by itself (k_of_n: 9 of 10 carried over to n)
    ok, count = k_of_n([c for _, c in cells], 9, 10)
    k = sum(c is True for _, c in cells)
    failed = [name for name, c in cells if c is False]
    und = [name for name, c in cells if c is None]
    parts = [Part("pass fraction >= 0.9", ok, f"{count} cells ({fmt(k / len(cells))}); failing: "
                  + (", ".join(failed[:12]) + (" ..." if len(failed) > 12 else "") if failed else "none")
                  + (f"; every run censored: {', '.join(und[:12])}" + (" ..." if len(und) > 12 else "") if und else ""),
                  why="(cells with every run censored could decide)")]
    if missing:
        parts.append(Part("grids missing", None, "; ".join(missing), required=False))
    return Outcome(parts, n=f"{len(cells)} cells",
                   note=("not every grid built: " + "; ".join(missing)) if missing else "")


@check("C83", "k_p = 4: Spearman rho(t_c, gamma_ps) < 0 over GPS and rho(t_c, f_p) < 0 over FP, p < 0.05 each")
def c83(s):
    parts = []
    for sweep, key in (("F_gamma_ps", "gamma_ps"), ("F_f_p", "f_p")):
        g = s.sweep("s2", sweep)
        if len(dim_values(g, key)) < 2:
            raise NotRun(f"{key} grid has one value")
        parts.append(tc_trend_part(key, g, key, -1))
    return Outcome(parts)


@check("C84", "k_p = 1000: Spearman rho(A(t), SE(t)) < 0 over A in [0.05, 1] A0")
def c84(s):
    g = mode_sel(s.sweep("s2", "E"), "PS")
    a = var(g, "ts_area_fraction").transpose("replicate", "t").values
    e = var(g, "ts_strain_energy").transpose("replicate", "t").values
    m = np.isfinite(a) & np.isfinite(e) & (a >= 0.05)
    rho, p = spearman(a[m], e[m])
    means = {}
    try:
        s2 = s.sweep("s2", "E")
        for k in ("C", "PS", "M"):
            means[k] = float(np.mean(reps(var(mode_sel(s2, k), "mean_strain_energy"))))
    except NotRun:
        pass
    return Outcome([Part("rho(A, SE) < 0", bool(rho < 0 and p < ALPHA) if np.isfinite(rho) else None,
                         f"rho = {fmt(rho)}, p = {fmt(p)}, n = {int(m.sum())} samples", p=p, why="(rho undefined)"),
                    Part("<SE> by mode", True, ", ".join(f"{k} {fmt(v)}" for k, v in means.items()) + " nN um", required=False)],
                   note="frames of the 0.6-min summary series pooled over replicates; the test threshold p < 0.05 is "
                        "section 0's trend rule")


@check("C85", "defaults: time- and space-mean |T| under the tissue finite, non-zero, of order 10-1000 Pa")
def c85(s):
    g = s.sweep("fig1", "CF")
    m = reps(var(g, "mean_traction_magnitude"))
    v = float(np.mean(m))
    return Outcome([Part("mean |T|", bool(10 <= v <= 1000), f"{fmt(v)} Pa (range {fmt(m.min())}-{fmt(m.max())})")],
                   n=str(len(m)))


@check("C86", "k_p = 4: initial leading-edge cells in [7, 11]; >= 1 replicate loses leading-edge cells before "
              "A = 0.2 A0; report loss fraction and tau")
def c86(s):
    g = s.sweep("fig1", "CF")
    n0 = reps(var(g, "leading_edge_cells_initial"))
    loss = np.asarray(var(g, "leading_edge_fractional_loss").values, float).ravel()
    tau = reps(var(g, "closure_timescale")) if "closure_timescale" in g else np.array([])
    fin = loss[np.isfinite(loss)]
    parts = [Part("initial count in [7, 11]", bool(7 <= np.mean(n0) <= 11), f"mean {fmt(np.mean(n0))} (range {fmt(n0.min())}-{fmt(n0.max())})"),
             Part("some replicate loses cells", bool(np.any(fin > 0)) if fin.size else None,
                  f"{int(np.sum(fin > 0))} of {fin.size} replicates; mean loss {fmt(np.mean(fin[fin > 0]) if np.any(fin > 0) else 0)}",
                  why="(A = 0.2 A0 never reached)"),
             Part("tau", True, f"mean {fmt(np.mean(tau)) if tau.size else 'nan'} min", required=False)]
    return Outcome(parts, n=str(len(n0)))


@check("C87", "no separate test: covered by C35-C37 with C17 (PASS if all four pass)")
def c87(s):
    from ._core import evaluate_one

    subs = {c: evaluate_one(c, s.data, s.variant) for c in ("C17", "C35", "C36", "C37")}
    v = [r.verdict for r in subs.values()]
    txt = ", ".join(f"{c} {r.verdict}" for c, r in subs.items())
    if FAIL in v:
        ok = False
    elif NOT_RUN in v:
        ok = None
    else:
        ok = True
    return Outcome([Part("C17, C35-C37", ok, txt, why="(some not run)")], n="-",
                   note="composite of the claims the spec names")
