"""The calibration study (paper-spec section 5): search the choices the paper leaves open (the
mobility of the conservative forces, the vertex spacing L_max, the wound T1 rule, the calibration
cell's protruding vertices) with f_p re-calibrated at every point by the paper's own single-cell
procedure (C03), scoring ONLY the anchor claims C01, C02, C03, C05, C24 and C25 on a seed range
of its own (disjoint from the figures' seeds).

Every other claim is validation and is never looked at here.

Also here: :func:`calibration_summary`, C03 on the figures' own seeds as the pseudo-figure
``methods`` that the claims report reads (the C03 search itself is part of the model,
:mod:`woundheal.model.calibration`, since ``f_p = calibrated`` is resolved by it).

Units: times in min, speeds in um/hr, forces in uN (f_p, as in Table 1).
"""
from __future__ import annotations

import itertools
import math

import numpy as np

from ..model.params import READING_FIELDS, Params

__all__ = ["ANCHORS", "run_point", "score_point", "MODES", "load_study", "point_token",
           "run_study_point", "choose", "study_table", "aggregate_study", "landscape_figure",
           "ship_table", "calibration_summary"]

#: the claims the calibration may look at (and nothing else); the report marks them
from ..claims.catalogue import CALIBRATION_CLAIMS as ANCHORS  # noqa: E402
#: k_p (1/hr) of crawling, mixed and purse-string
MODES = {"C": 0.0, "M": 4.0, "PS": 1000.0}


def _one(args):
    from .anchor_runs import anchor_run

    p, seed, mode, cache = args
    r = anchor_run(p, seed, tissue_cache=cache)
    r["mode"] = mode
    return r


def run_point(params: Params, seeds, pool=None, cache=None, t_max: float = 240.0):
    """Anchor runs of every mode (C, M, PS) and seed at ``params``; list of row dicts."""
    jobs = [(params.replace(k_p=kp, t_max=t_max), int(s), m, cache)
            for m, kp in MODES.items() for s in seeds]
    it = pool.map(_one, jobs) if pool is not None else map(_one, jobs)
    return list(it)


def _mw_less(a, b):
    """One-sided Mann-Whitney p for a < b, censored (NaN) runs ranked last (at +inf)."""
    from scipy.stats import mannwhitneyu

    a = np.where(np.isfinite(a), a, np.inf)
    b = np.where(np.isfinite(b), b, np.inf)
    if len(a) < 2 or len(b) < 2:
        return math.nan
    try:
        return float(mannwhitneyu(a, b, alternative="less").pvalue)
    except ValueError:
        return 1.0


def _median_tc(x, t_max):
    """Median closure time (min) with censored runs ranked last: +inf when half or more of the
    runs never closed (a censored median is not a closure time)."""
    return float(np.median(np.where(np.isfinite(x), x, np.inf)))


def score_point(rows, t_max: float = 240.0, speed: float = math.nan) -> dict:
    """The anchor claims' statistics and pass flags (paper-spec section 2.1-2.2 tests) from the
    rows of :func:`run_point`; ``speed`` is the calibrated single-cell speed (C03).
    Censored runs enter closure times as t_max (medians) or +inf (ranks)."""
    by = {m: [r for r in rows if r["mode"] == m] for m in MODES}
    tc = {m: np.array([r["t_c"] for r in by[m]], float) for m in MODES}
    err = sum(bool(r["error"]) for r in rows)
    out = dict(n_failed=err)
    for m in MODES:
        out[f"tc_{m}"] = _median_tc(tc[m], t_max)
        out[f"closed_{m}"] = int(np.isfinite(tc[m]).sum())
    p_mc = _mw_less(tc["M"], tc["C"])
    p_mps = _mw_less(tc["M"], tc["PS"])
    out.update(p_M_lt_C=p_mc, p_M_lt_PS=p_mps)
    out["C01"] = bool(p_mc < 0.05 and p_mps < 0.05)
    a42 = np.array([r["A42"] for r in by["M"]], float)
    open42 = float(np.mean(a42 > 0.01)) if a42.size else math.nan
    out["open42_M"] = open42
    out["C02"] = bool(45.0 <= out["tc_M"] <= 120.0 and open42 >= 0.8)
    out["C03"] = bool(10.0 <= speed <= 20.0)
    out["single_cell_speed"] = speed
    cov15 = np.nanmean([r["cov15"] for r in by["M"]])
    covh = np.nanmean([r["cov_half"] for r in by["M"]])
    cov8 = np.nanmean([r["cov_08"] for r in by["M"]])
    out.update(cov15_M=float(cov15), cov_half_M=float(covh), cov_08_M=float(cov8),
               cells15_M=float(np.nanmean([r["cells15"] for r in by["M"]])))
    out["C05"] = bool(0.4 <= cov15 <= 0.8 and covh >= 0.8 and cov8 >= 0.9)
    v = np.array([r["v_edge"] for r in by["C"]], float)
    r2 = np.array([r["v_r2"] for r in by["C"]], float)
    out.update(v_edge_C=float(np.nanmedian(v)), r2_C=float(np.nanmedian(r2)))
    out["C24"] = bool(out["r2_C"] >= 0.9 and 5.0 <= out["v_edge_C"] <= 30.0)
    rho = np.array([r["rho_ps"] for r in by["PS"]], float)
    out["rho_PS"] = float(np.nanmedian(rho))
    out["C25"] = bool(np.nanmedian(rho) < 0 and np.mean([r["p_ps"] < 0.05 for r in by["PS"]]) >= 0.5)
    out["n_pass"] = int(sum(out[c] for c in ANCHORS))
    # a continuous distance to the C01/C02 window for ranking points that pass equally many
    cap = {m: min(out[f"tc_{m}"], t_max) for m in MODES}
    out["gap"] = float(max(0.0, cap["M"] - 80.0) + max(0.0, 60.0 - cap["M"])
                       + max(0.0, cap["M"] - cap["C"] + 5.0) + max(0.0, cap["M"] - cap["PS"] + 5.0)
                       + (t_max if not math.isfinite(out["tc_M"]) else 0.0))
    return out


# ============================================================================ the pipeline study
def load_study(path, scale: str = "paper") -> dict:
    """The calibration study of ``config/calibration.yaml`` at ``scale`` (a scale's entries
    replace the top-level ones). Keys: grid (one mapping key -> values, or a list of them, each
    expanded as a full product), seeds, t_max, fp_seeds, points (token -> point)."""
    import yaml

    with open(path) as fh:
        d = yaml.safe_load(fh)
    st = dict(d)
    st.update((d.get("scales") or {}).get(scale, {}))
    for k in ("grid", "seeds", "t_max"):
        if k not in st:
            raise ValueError(f"{path}: calibration study needs '{k}'")
    grids = st["grid"] if isinstance(st["grid"], list) else [st["grid"]]
    pts = {}
    for grid in grids:
        for k in grid:
            if k not in READING_FIELDS or k == "f_p":
                raise ValueError(f"{path}: grid key {k!r} is not an open choice of the reading "
                                 f"({', '.join(x for x in READING_FIELDS if x != 'f_p')})")
        Params().replace(**{k: v[0] for k, v in grid.items()})  # validates values early
        keys = list(grid)
        for vals in itertools.product(*(grid[k] for k in keys)):
            pt = dict(zip(keys, vals))
            pts[point_token(pt)] = pt
    st["points"] = pts
    st["seeds"] = [int(s) for s in st["seeds"]]
    return st


def point_token(point: dict) -> str:
    """File-name token of a point, e.g. ``mobility-10_L_max-20_wound_t1-all``."""
    return "_".join(f"{k}-{v:g}" if isinstance(v, float) else f"{k}-{v}" for k, v in point.items())


def run_study_point(point: dict, study: dict, out, log=None, tissue_cache=None) -> dict:
    """Calibrate f_p at ``point`` and run the anchor runs on the study's seeds; writes the point,
    f_p, the score and every run's row as JSON to ``out`` (atomically)."""
    from ..io.atomic import write_json

    from ..model.calibration import calibrate_f_p

    pb = Params().replace(**point)
    fp, sp = calibrate_f_p(pb, seeds=tuple(study.get("fp_seeds", (0, 1, 2))),
                                  log=(lambda s: log.info(s)) if log else None)
    rows = run_point(pb.replace(f_p=fp), study["seeds"], None, tissue_cache, float(study["t_max"]))
    sc = score_point(rows, float(study["t_max"]), sp)
    res = dict(point=point, f_p=fp, score=sc, rows=rows)
    if log:
        log.info("%s: f_p %.4g uN, %s", point_token(point), fp,
                 ", ".join(f"{k} {sc[k]}" for k in ANCHORS))
    write_json(res, out)
    return res


def choose(results: list[dict]) -> dict:
    """The chosen point: most anchor claims passed; ties broken by the distance of the mixed
    closure time to the C01/C02 window (``gap``, min), then by the mixed closure time's distance
    to 70 min."""
    return min(results, key=lambda r: (-r["score"]["n_pass"], r["score"]["gap"],
                                       abs(r["score"]["tc_M"] - 70.0)))


def study_table(results: list[dict]) -> "pandas.DataFrame":
    import pandas as pd

    recs = []
    for r in results:
        rec = dict(r["point"], f_p=r["f_p"])
        rec.update({k: v for k, v in r["score"].items()})
        recs.append(rec)
    return pd.DataFrame(recs)


def aggregate_study(files, out_csv, out_png, out_chosen) -> dict:
    """Table of every point (CSV), the score landscape (PNG) and the chosen point (JSON)."""
    import json

    from ..io.atomic import atomic_write, write_json

    results = [json.loads(open(f).read()) for f in files]
    df = study_table(results)
    atomic_write(out_csv, lambda t: df.to_csv(t, index=False))
    best = choose(results)
    chosen = dict(point=best["point"], f_p=best["f_p"], score=best["score"],
                  note="chosen on the anchor claims C01, C02, C03, C05, C24, C25 only "
                       "(calibration seeds, disjoint from the figures'); becomes "
                       "params.READINGS['calibrated']")
    write_json(chosen, out_chosen)
    fig = landscape_figure(df, best["point"])
    atomic_write(out_png, lambda t: fig.savefig(t, dpi=120))
    return chosen


def landscape_figure(df, chosen: dict):
    """One panel per combination of the categorical choices present (wound_t1,
    calibration_protrusion, cable_ends): mobility x L_max, colour = anchor claims passed, text =
    median closure times of crawling / mixed / purse-string (min; inf = most runs censored); the
    chosen point outlined in red."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    cats = [c for c in ("wound_t1", "calibration_protrusion", "cable_ends") if c in df]
    groups = list(df.groupby(cats)) if cats else [((), df)]
    ncol = min(3, len(groups))
    nrow = int(math.ceil(len(groups) / ncol))
    ms = sorted(df["mobility"].unique()) if "mobility" in df else [1.0]
    ls = sorted(df["L_max"].unique()) if "L_max" in df else [1.5]
    fig, axes = plt.subplots(nrow, ncol, figsize=(1.0 + 0.85 * len(ms) * ncol, 0.6 + 1.25 * len(ls) * nrow),
                             squeeze=False, constrained_layout=True)
    im = None
    for ax, (key, g) in zip(axes.flat, groups):
        Z = np.full((len(ls), len(ms)), np.nan)
        for _, r in g.iterrows():
            i = ls.index(r.get("L_max", 1.5))
            j = ms.index(r.get("mobility", 1.0))
            Z[i, j] = r["n_pass"]
            ax.text(j, i, f"C {r['tc_C']:.0f}\nM {r['tc_M']:.0f}\nPS {r['tc_PS']:.0f}", ha="center",
                    va="center", fontsize=6.5)
            if all(r.get(k) == v for k, v in chosen.items()):
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, ec="red", lw=2.5))
        im = ax.imshow(Z, origin="lower", vmin=0, vmax=len(ANCHORS), cmap="viridis", alpha=0.75,
                       aspect="auto")
        ax.set_xticks(range(len(ms)), [f"{m:g}" for m in ms], fontsize=7)
        ax.set_yticks(range(len(ls)), [f"{x:g}" for x in ls], fontsize=7)
        ax.set_xlabel("mobility", fontsize=7)
        ax.set_ylabel("L_max (um)", fontsize=7)
        key = key if isinstance(key, tuple) else (key,)
        ax.set_title("\n".join(f"{c} = {k}" for c, k in zip(cats, key)), fontsize=7)
    for ax in list(axes.flat)[len(groups):]:
        ax.set_visible(False)
    fig.colorbar(im, ax=axes, label="anchor claims passed (of 6)", shrink=0.8)
    fig.suptitle("Calibration landscape (anchor claims only): median t_c in min; red = chosen",
                 fontsize=9)
    return fig


def ship_table(readings=("calibrated",), extra=({"adhesion": "catch"}, {"adhesion": "catch_printed"}),
               path=None, log=print) -> dict:
    """Compute the C03 f_p of each reading (and of the variants in ``extra``) and write the
    table shipped with the package (``woundheal/data/f_p_calibrated.json``), so that a fresh
    clone runs the defaults without calibrating first."""
    import json
    from pathlib import Path

    from ..io.atomic import write_json
    from ..model import calibration

    path = Path(path or Path(__file__).parents[1] / "data" / "f_p_calibrated.json")
    table = json.loads(path.read_text()) if path.exists() else {}
    for rd in readings:
        for ex in ({},) + tuple(extra):
            p = Params(reading=rd, **ex)
            e = calibration.compute_f_p_entry(p)
            key, fp, sp = e["key"], e["f_p"], e["speed"]
            table[key] = dict(e, reading=rd)
            if log:
                log(f"{rd} {ex}: f_p = {fp:.4f} uN ({sp:.2f} um/hr), key {key}")
    write_json(table, path)
    return table


# ---------------------------------------------------------------------------- C03 of the figures' seeds
def calibration_summary(seeds, params: Params | None = None, duration_min: float = 120.0,
                        out=None, log=None, variants=None):
    """C03 as a pipeline step: the single-cell speed (um/hr) of one isolated crawling cell per seed,
    as the sweep ``single_cell`` of the pseudo-figure ``methods`` (``results/methods/summary.nc``)
    that :mod:`woundheal.claims` reads. ``seeds``: one per replicate (from the config's base,
    :func:`woundheal.pipeline.grid.seed_for`). ``variants``: ``{label: overrides}``, each written as
    the sensitivity-variant sweep ``single_cell__<label>`` (default: the literal reading, so the
    report shows C03 of both readings). Returns ``{sweep: Dataset}``; writes it atomically to
    ``out`` when given."""
    base = params or Params()
    variants = {"literal": {"reading": "literal"}} if variants is None else variants
    summary = {"single_cell": _single_cell_sweep(seeds, base, duration_min, log, "single_cell")}
    for label, ov in variants.items():
        name = f"single_cell__{label}"
        summary[name] = _single_cell_sweep(seeds, base.replace(**ov), duration_min, log, name)
    if out is not None:
        from ..io.netcdf import write_summary

        write_summary(summary, out)
    return summary


def _single_cell_sweep(seeds, params, duration_min, log, name):
    import xarray as xr

    from ..model.calibration import single_cell_speed

    p = params.resolved()
    rows = []
    for i, seed in enumerate(seeds):
        r = single_cell_speed(p, int(seed), duration_min)
        rows.append((r["speed"], r["speed_along"]))
        if log is not None:
            log.info("%s %d/%d (seed %d): %.3f um/hr", name, i + 1, len(seeds), seed, r["speed"])
    a = np.array(rows, dtype=float).reshape(-1, 2)
    rep = np.arange(len(seeds))
    ds = xr.Dataset(
        dict(single_cell_speed=("replicate", a[:, 0], dict(units="um hr-1", long_name="centroid speed of an "
                                "isolated crawling cell with fixed polarity", figure="Methods, C03")),
             single_cell_speed_along=("replicate", a[:, 1], dict(units="um hr-1", long_name="its component "
                                      "along the polarity", figure="Methods, C03")),
             seed=("replicate", np.asarray(seeds, dtype=np.int64))),
        coords=dict(replicate=rep))
    ds.attrs.update(f_p_uN=float(p.f_p), duration_min=float(duration_min), transient_min=10.0,
                    figure="methods", sweep=name, reading=p.reading)
    return ds


if __name__ == "__main__":  # python -m woundheal.studies.calibration ship
    import sys

    if sys.argv[1:] == ["ship"]:
        ship_table()
    else:
        raise SystemExit("usage: python -m woundheal.studies.calibration ship")
