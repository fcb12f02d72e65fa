"""Helpers shared by the checks: selecting grid cells, replicate-level values with censoring, and
the spec's statistics (section 0: one-sided Mann-Whitney, Spearman trend, "argmin intermediate").
Every random resampling takes its generator from :func:`rng` (seeded by a string), so the report is
deterministic."""
from __future__ import annotations

import hashlib
import math

import numpy as np
from scipy import stats

from . import _core
from ._core import NotRun, Part, fmt

ALPHA = 0.05
#: the spec's mode labels (section 0) as k_p values, for sweeps swept over k_p
MODE_KP = {"C": 0.0, "PS": 1000.0, "M": 4.0}
TC = "closure_time_capped"


def rng(*key) -> np.random.Generator:
    h = hashlib.sha256(repr(key).encode()).digest()
    return np.random.default_rng(int.from_bytes(h[:8], "little"))


# ============================================================================ access
def var(ds, name: str):
    if name not in ds:
        raise NotRun(f"observable {name} not in {ds.attrs.get('figure', '?')}/{ds.attrs.get('sweep', '?')}")
    da = ds[name]
    if da.dtype.kind in "fc" and not np.isfinite(da.values).any():
        why = da.attrs.get("missing") or "all values NaN"
        raise NotRun(f"observable {name} missing in {ds.attrs.get('figure', '?')}/{ds.attrs.get('sweep', '?')}: {why}")
    return da


def dim_values(ds, dim: str) -> list:
    if dim not in ds.dims:
        raise NotRun(f"{ds.attrs.get('figure', '?')}/{ds.attrs.get('sweep', '?')} is not swept over {dim} "
                     f"(dims: {', '.join(d for d in ds.dims if d not in ('replicate', 't'))})")
    return ds[dim].values.tolist()


def _match(values, v):
    for x in values:
        if isinstance(x, str) or isinstance(v, str):
            if str(x) == str(v):
                return x
        elif math.isclose(float(x), float(v), rel_tol=1e-9, abs_tol=1e-12):
            return x
    return None


def sel(obj, **kw):
    """``obj.sel`` by value with a tolerance; NotRun naming the missing value."""
    out = {}
    for d, v in kw.items():
        vals = dim_values(obj, d) if hasattr(obj, "dims") and d in obj.dims else None
        if vals is None:
            raise NotRun(f"not swept over {d}")
        m = _match(vals, v)
        if m is None:
            raise NotRun(f"{d} = {v} not in the grid (values: {', '.join(str(x) for x in vals)})")
        out[d] = m
    cache = _core.SELECTIONS.cache
    if cache is None:
        return obj.sel(out)
    entry = cache.get(id(obj))
    if entry is None or entry[0] is not obj:
        entry = cache[id(obj)] = (obj, {})
    key = tuple((d, type(m).__name__, m) for d, m in out.items())
    if key not in entry[1]:
        entry[1][key] = obj.sel(out)
    return entry[1][key]


def mode_sel(ds, mode: str):
    """The cells of ``mode`` (C, PS, M, CS): by the ``mode`` dimension or by its k_p value."""
    if "mode" in ds.dims:
        return sel(ds, mode=mode)
    if "k_p" in ds.dims and mode in MODE_KP:
        return sel(ds, k_p=MODE_KP[mode])
    raise NotRun(f"mode {mode} not in {ds.attrs.get('figure', '?')}/{ds.attrs.get('sweep', '?')}")


def reps(da) -> np.ndarray:
    """Finite replicate-level values of a 1-d (replicate) DataArray."""
    v = np.asarray(da.values, dtype=float).ravel()
    return v[np.isfinite(v)]


def tc(ds) -> tuple[np.ndarray, int, int]:
    """Closure times (min) of the cell's replicates with censored runs counted as t_max
    (``closure_time_capped``), and the numbers censored and failed (failed runs are dropped)."""
    v = np.asarray(var(ds, TC).values, dtype=float).ravel()
    cens = int(np.nansum(np.asarray(ds["censored"].values, dtype=float))) if "censored" in ds else 0
    failed = int(np.nansum(np.asarray(ds["failed"].values, dtype=float))) if "failed" in ds else 0
    return v[np.isfinite(v)], cens, failed


def reps_all(da) -> np.ndarray:
    """Replicate-level values of a 1-d (replicate) DataArray with NaN kept, so that two
    observables of the same runs stay aligned pair by pair (:func:`reps` drops them)."""
    return np.asarray(da.values, dtype=float).ravel()


def not_failed(ds) -> np.ndarray:
    """Boolean mask (flattened like ``reps_all``) of the runs that did not fail with a model error:
    per-replicate counts ("k of n replicates") are over these, failed runs being dropped and
    counted in the note like everywhere else, while a NaN of a run that did not fail is undefined."""
    if "failed" not in ds:
        return np.ones(int(np.prod([ds.sizes[d] for d in ds.dims if d != "t"])), dtype=bool)
    return ~(np.asarray(ds["failed"].values, dtype=float).ravel() == 1)


def all_failed(ds) -> bool:
    """True when every replicate of the cell(s) is a failed run (a model error, ``failed`` = 1)."""
    if "failed" not in ds:
        return False
    f = np.asarray(ds["failed"].values, dtype=float).ravel()
    return bool(f.size and np.all(f == 1))


def failed_levels(ds, dim: str) -> list:
    """The values of ``dim`` whose runs all failed (dropped from trends, named in the note)."""
    return [x for x in dim_values(ds, dim) if all_failed(sel(ds, **{dim: x}))]


def pairs(ds, dim: str, name: str, transform=None):
    """(x, y) replicate-level samples pooled over ``dim`` (every other dim already selected).
    Levels whose runs all failed are skipped (see :func:`failed_levels`)."""
    xs, ys = [], []
    for x in dim_values(ds, dim):
        cell = sel(ds, **{dim: x})
        if all_failed(cell):
            continue
        y = reps(var(cell, name))
        if transform is not None:
            y = transform(y)
        xs += [float(x)] * len(y)
        ys += list(y)
    return np.array(xs), np.array(ys)


def need_levels(values, k: int, what: str):
    if len(values) < k:
        raise NotRun(f"{what} has {len(values)} value(s) in this grid; the test needs at least {k}")


# ============================================================================ statistics
def mw_less(a, b) -> float:
    """One-sided Mann-Whitney p of a < b (NaN when either has < 2 values)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if len(a) < 2 or len(b) < 2:
        return float("nan")
    if np.all(a == a[0]) and np.all(b == a[0]):
        return 1.0
    return float(stats.mannwhitneyu(a, b, alternative="less").pvalue)


def mw_floor(na: int, nb: int) -> float:
    """The smallest one-sided Mann-Whitney p attainable with ``na`` and ``nb`` values (exact test,
    no ties): 1 / C(na + nb, na); 0.167 at 2/2, 0.05 at 3/3, 0.014 at 4/4, 0.004 at 5/5."""
    return 1.0 / math.comb(int(na) + int(nb), int(na)) if na > 0 and nb > 0 else 1.0


def wilcoxon_floor(n: int) -> float:
    """The smallest one-sided Wilcoxon signed-rank p attainable with ``n`` pairs: 2^-n (exact test)."""
    return 0.5 ** int(n)


def mw_power_why(na: int, nb: int, alpha: float = ALPHA) -> str:
    """Why a one-sided MW test at p < alpha cannot pass with ``na``/``nb`` replicates ("" when it
    can). No permutation test can give a p below 1 / C(na + nb, na), so a test whose floor is not
    below alpha is decided by the scale's replicate count, not by the model: it is n/a (NOT RUN
    with this reason), never FAIL. scipy's normal approximation, used with ties (e.g. runs
    censored at t_max), can print a smaller p at 3/3; that is an artefact and is not scored."""
    if min(na, nb) < 2:
        return "(fewer than 2 replicates)"
    f = mw_floor(na, nb)
    if f < alpha:
        return ""
    return (f"(n = {na}/{nb} replicates: the smallest one-sided Mann-Whitney p attainable is {fmt(f)}, "
            f"not < {alpha}, so this scale's replicate count cannot decide the test)")


def wilcoxon_power_why(n: int, alpha: float = ALPHA) -> str:
    """As :func:`mw_power_why` for a one-sided Wilcoxon signed-rank test over ``n`` pairs."""
    f = wilcoxon_floor(n)
    if n >= 2 and f < alpha:
        return ""
    return (f"(n = {n} pairs: the smallest one-sided Wilcoxon p attainable is {fmt(f)}, not < {alpha}, "
            f"so this scale's replicate count cannot decide the test)")


def mw_decision(a, b, alpha: float = ALPHA) -> bool | None:
    """MW a < b at p < alpha, or None when the replicate counts cannot decide it (:func:`mw_power_why`)."""
    p = mw_less(a, b)
    if not np.isfinite(p) or mw_power_why(len(a), len(b), alpha):
        return None
    return bool(p < alpha)


def _corr(test, x, y) -> tuple[float, float]:
    """(statistic, two-sided p) of ``test`` on the finite pairs; NaN when undefined (< 3 pairs or a
    constant variable)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if len(x) < 3 or np.all(x == x[0]) or np.all(y == y[0]):
        return float("nan"), float("nan")
    r = test(x, y)
    return float(r.statistic), float(r.pvalue)


def spearman(x, y) -> tuple[float, float]:
    return _corr(stats.spearmanr, x, y)


def pearson(x, y) -> tuple[float, float]:
    return _corr(stats.pearsonr, x, y)


def trend_part(name, x, y, sign: int, alpha: float = ALPHA, required=True) -> Part:
    """Spearman rho with the stated sign and p < alpha (spec section 0 "Trend")."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok_ = np.isfinite(x) & np.isfinite(y)
    if ok_.sum() < 3 or len(np.unique(x[ok_])) < 2:
        return Part(name, None, f"n = {int(ok_.sum())}", required=required,
                    why="(fewer than 3 values or one level: rho undefined)")
    if np.all(y[ok_] == y[ok_][0]):
        # measured values that do not vary: there is no trend (a defined FAIL). Closure times that are
        # constant because every run was censored never get here: tc_trend_part makes them NOT RUN.
        return Part(name, False, f"constant {fmt(y[ok_][0])} over n = {int(ok_.sum())} (no trend)",
                    required=required)
    rho, p = spearman(x, y)
    ok = bool(np.sign(rho) == sign and p < alpha)
    txt = f"rho = {fmt(rho)}, p = {fmt(p)}, n = {len(x)}"
    floor = spearman_floor(x[ok_])
    if not floor < alpha:
        return Part(name, None, txt, p=p, required=required,
                    why=f"(n = {int(ok_.sum())} values over {len(np.unique(x[ok_]))} levels: the smallest two-sided "
                        f"permutation p of a Spearman trend over this design is {fmt(floor)}, not < {alpha}, so this "
                        "scale's grid and replicate count cannot decide the trend)")
    return Part(name, ok, txt, p=p, required=required)


def spearman_floor(x) -> float:
    """The smallest two-sided permutation p of a Spearman trend over the design ``x`` (levels with
    replicates): the responses ordered exactly as x, which prod(b_i!) of the n! orderings achieve
    (b_i the replicates at level i), in either direction: 2 prod(b_i!) / n!, capped at 1 (0.33 for 2
    levels x 2 replicates, 0.1 for 2 x 3, 0.022 for 3 x 2, 0.0079 for 2 x 5)."""
    x = np.asarray(x, float)
    if len(x) < 3 or len(np.unique(x)) < 2:
        return 1.0
    _, b = np.unique(x, return_counts=True)
    log_p = math.log(2.0) + sum(math.lgamma(k + 1) for k in b) - math.lgamma(len(x) + 1)
    return min(1.0, math.exp(log_p))


def constant(y) -> bool:
    """True when the finite values of y are all equal (e.g. every run censored at t_max)."""
    y = np.asarray(y, float)
    y = y[np.isfinite(y)]
    return len(y) > 0 and bool(np.all(y == y[0]))


def mw_part(name, a, b, alpha: float = ALPHA, required=True, label=("a", "b")) -> Part:
    """One-sided MW a < b, p < alpha."""
    p = mw_less(a, b)
    txt = (f"median {label[0]} = {fmt(np.median(a)) if len(a) else 'nan'} vs {label[1]} = "
           f"{fmt(np.median(b)) if len(b) else 'nan'}, p = {fmt(p)}, n = {len(a)}/{len(b)}")
    why = mw_power_why(len(a), len(b), alpha)
    if not np.isfinite(p) or why:
        return Part(name, None, txt, required=required, why=why or "(fewer than 2 replicates)")
    return Part(name, bool(p < alpha), txt, p=p, required=required)


def frac_needed(n: int, k: int, of: int) -> int:
    """The spec's "k of ``of``" (e.g. 4 of 5 levels) carried over to n levels: ceil(n k/of)."""
    return int(math.ceil(n * k / of - 1e-9))


def argmin_intermediate(cell, dim: str = "k_p", name: str = TC, key=("",), n_boot: int = 1000) -> dict:
    """Spec section 0 "argmin intermediate" on one column (dims ``dim`` x replicate):
    the k_p minimising the replicate-mean closure time lies strictly between 0 and 1000, both MW
    tests t(k*) < t(0) and t(k*) < t(1000) pass, and the bootstrap probability (resampling
    replicates within each k_p, 1000 times, seeded by ``key``) that the argmin is intermediate is
    >= 0.8."""
    kps = [float(k) for k in dim_values(cell, dim)]
    if not (any(k == 0.0 for k in kps) and any(k == 1000.0 for k in kps) and any(0 < k < 1000 for k in kps)):
        raise NotRun(f"{dim} grid {kps} lacks 0, 1000 or an intermediate value")
    samples = [reps(var(sel(cell, **{dim: k}), name)) for k in kps]
    if any(len(s) < 2 for s in samples):
        raise NotRun("fewer than 2 replicates in some k_p cell")
    means = np.array([s.mean() for s in samples])
    i = int(np.argmin(means))
    kstar = kps[i]
    inter = 0.0 < kstar < 1000.0
    p0 = mw_less(samples[i], samples[kps.index(0.0)]) if inter else float("nan")
    p1 = mw_less(samples[i], samples[kps.index(1000.0)]) if inter else float("nan")
    g = rng("argmin", *key)
    boot_means = np.stack([s[g.integers(0, len(s), (n_boot, len(s)))].mean(axis=1) for s in samples], axis=1)
    inter_k = np.array([0.0 < k < 1000.0 for k in kps])
    boot = float(inter_k[np.argmin(boot_means, axis=1)].mean())
    ok = bool(inter and p0 < ALPHA and p1 < ALPHA and boot >= 0.8)
    n_min = min(len(s) for s in samples)
    if not ok and inter and boot >= 0.8 and mw_power_why(n_min, n_min):
        # intermediate and stable under resampling; only the MW tests fail, and no outcome at this
        # replicate count could pass them
        raise NotRun(mw_power_why(n_min, n_min).strip("()"))
    return dict(ok=ok, kstar=kstar, means=means, kps=kps, p0=p0, p1=p1, boot=boot,
                p=max(p0, p1) if inter else float("nan"),
                text=f"k_p* = {fmt(kstar)} (mean t_c {fmt(means[i])} min; t(0) = {fmt(means[kps.index(0.0)])}, "
                     f"t(1000) = {fmt(means[kps.index(1000.0)])}), MW p = {fmt(p0)}/{fmt(p1)}, "
                     f"P_boot(intermediate) = {fmt(boot)}")


def argmin_parts(ds, over: str, label: str, key: str, required=True) -> tuple[list[Part], list[bool]]:
    """"argmin intermediate" at each value of ``over`` (one Part per column)."""
    parts, oks = [], []
    for v in dim_values(ds, over):
        col = sel(ds, **{over: v})
        dead = [k for k in dim_values(col, "k_p") if all_failed(sel(col, k_p=k))] if "k_p" in col.dims else []
        if all_failed(col) or dead:
            parts.append(Part(f"{label} = {v}", None, f"every run failed at k_p = {', '.join(map(str, dead))}",
                              required=False, why="(model errors: column not scored)"))
            continue
        cens = censored_part(f"{label} = {v}", col, what="the argmin over k_p", required=required)
        if cens is not None:
            parts.append(cens)
            oks.append(None)
            continue
        try:
            r = argmin_intermediate(col, key=(key, over, v))
        except NotRun as e:
            # one column without the data must not hide a FAIL of the others (they are still scored)
            parts.append(Part(f"{label} = {v}", None, required=required, why=f"({e})"))
            oks.append(None)
            continue
        parts.append(Part(f"{label} = {v}", r["ok"], r["text"], p=r["p"], required=required))
        oks.append(r["ok"])
    return parts, oks


def join_notes(*notes) -> str:
    """The non-empty notes joined with "; "."""
    return "; ".join(n for n in notes if n)


def paired_part(name, lo, hi, labels=("on", "off")) -> Part:
    """The spec's paired test (C14, C15, C77, C78): hi > lo pair by pair, by a one-sided Wilcoxon
    p < 0.05 with >= 10 pairs, or all pairs in that direction with >= 5. Pairs with a NaN on either
    side are dropped. ``labels``: names of (lo, hi) in the text."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    ok = np.isfinite(lo) & np.isfinite(hi)
    d = hi[ok] - lo[ok]
    if len(d) < 2:
        return Part(name, None, why="(fewer than 2 pairs)")
    if len(d) < 5:
        # neither branch of the rule can pass below 5 pairs: the scale's replicate count decides
        return Part(name, None, f"{labels[1]} - {labels[0]}: mean {fmt(d.mean())}, {int(np.sum(d > 0))} of {len(d)} "
                    f"pairs > 0", why=f"(n = {len(d)} pairs: the test needs all of >= 5 pairs in the stated "
                    "direction or Wilcoxon p < 0.05 over >= 10, so this scale's replicate count cannot decide it)")
    p = float(stats.wilcoxon(d, alternative="greater").pvalue) if np.any(d != 0) else 1.0
    k = int(np.sum(d > 0))
    passed = (len(d) >= 10 and p < ALPHA) or (k == len(d) and len(d) >= 5)
    return Part(name, bool(passed), f"{labels[1]} - {labels[0]}: mean {fmt(d.mean())}, {k} of {len(d)} pairs > 0, "
                f"Wilcoxon p = {fmt(p)}", p=p)


def censor_note(*cells) -> str:
    n_c = n_f = n = 0
    for ds in cells:
        v, c, f = tc(ds)
        n += len(v) + f
        n_c += c
        n_f += f
    out = []
    if n_c:
        out.append(f"{n_c} of {n} runs censored (counted as t_max)")
    if n_f:
        out.append(f"{n_f} failed runs excluded")
    return "; ".join(out)


def t_max_of(ds) -> float:
    """The simulated time cap (min): the capped closure time of the censored runs (figure summaries
    do not keep the run parameters), else the ``params`` attribute of a run summary, else NaN."""
    import json

    if "censored" in ds and TC in ds:
        c = np.asarray(ds["censored"].values, float).ravel() > 0
        v = np.asarray(ds[TC].values, float).ravel()
        if c.any() and np.isfinite(v[c]).any():
            return float(np.nanmax(v[c]))
    try:
        return float(json.loads(ds.attrs.get("params", "{}")).get("t_max", float("nan")))
    except (TypeError, ValueError):
        return float("nan")


def censored_windows_note(ds) -> str:
    """:func:`censor_note`, adding that the t_c windows of censored runs are fractions of t_end."""
    return join_notes(censor_note(ds), "windows of censored runs are fractions of t_end" if tc(ds)[1] else "")


# ============================================================================ undefined parts
# The verdict rule (docs/claims.md, "How a check works"): a sub-test whose statistic is undefined
# because every run it compares was censored (or because a grid has one value) is NOT RUN with the
# reason. It never passes by default (an insensitivity or non-inferiority claim is not supported by
# runs that never closed) and never fails by default (a tie at t_max is not evidence of "no trend").
def censored_counts(*cells) -> tuple[int, int]:
    """(censored, runs) over the runs of ``cells`` that did not fail (failed runs are dropped)."""
    n_c = n = 0
    for ds in cells:
        v, c, _ = tc(ds)
        n += len(v)
        n_c += c
    return n_c, n


def all_censored(*cells) -> bool:
    """True when no run of ``cells`` closed: every run that did not fail is censored at t_max (and
    there is at least one), so their closure times are all tied at the cap and say nothing."""
    n_c, n = censored_counts(*cells)
    return n > 0 and n_c == n


def censored_why(*cells, what: str = "the statistic") -> str:
    """The reason text of :func:`censored_part`."""
    n_c, n = censored_counts(*cells)
    tm = max((t_max_of(c) for c in cells), default=float("nan"))
    return (f"(every run censored: {n_c} of {n} runs did not close by t_max = {fmt(tm)} min, so {what} "
            "of their closure times is undefined)")


def censored_part(name, *cells, what: str = "the statistic", required=True, text: str = "") -> Part | None:
    """The NOT RUN part for a sub-test on the closure times of ``cells`` when every run of them is
    censored (see the rule above); None when at least one run closed (then censored runs count as
    t_max, spec A32, and the sub-test is evaluated)."""
    if all_censored(*cells):
        return Part(name, None, text, required=required, why=censored_why(*cells, what=what))
    return None


def tc_trend_part(name, ds, dim: str, sign: int, transform_x=None, required=True) -> Part:
    """:func:`trend_part` of the closure times of ``ds`` pooled over ``dim``; NOT RUN when every run
    is censored (rho undefined: all t_c tied at t_max). ``transform_x``: e.g. the duty ratio of
    k_off (C45)."""
    def part():
        cells = [sel(ds, **{dim: x}) for x in dim_values(ds, dim)]
        cells = [c for c in cells if not all_failed(c)]
        cens = censored_part(name, *cells, what="rho", required=required)
        if cens is not None:
            return cens
        x, y = pairs(ds, dim, TC)
        if transform_x is not None:
            x = transform_x(x)
        return trend_part(name, x, y, sign, required=required)

    # a level without closure times is this trend's n/a, not a NotRun for the claim's other trends
    return guarded(name, part, required=required)


def obs_trend_part(name, ds, dim: str, obs: str, sign: int, required=True) -> Part:
    """:func:`trend_part` of observable ``obs`` pooled over ``dim``; n/a (not a NotRun for the
    claim) when a level lacks the observable."""
    return guarded(name, lambda: trend_part(name, *pairs(ds, dim, obs), sign, required=required), required=required)


def tc_mw_part(name, a, b, label=("a", "b"), required=True) -> Part:
    """:func:`mw_part` t_c(a) < t_c(b) on two cells; NOT RUN when no run of either closed (both
    samples tied at t_max). With one side closed the test is defined: censored runs count as t_max."""
    cens = censored_part(name, a, b, what="the comparison", required=required)
    if cens is not None:
        return cens
    return mw_part(name, tc(a)[0], tc(b)[0], label=label, required=required)


def combine(oks) -> bool | None:
    """One verdict from several sub-results: False if any is False (a defined failure is never
    hidden by an undefined neighbour), else None if any is None, else True."""
    oks = list(oks)
    if any(o is False for o in oks):
        return False
    if any(o is None for o in oks):
        return None
    return True


def k_of_n(oks, k: int, of: int) -> tuple[bool | None, str]:
    """The spec's "at least k of ``of``" (levels or replicates) over ``oks`` (True/False/None per
    item; None = undefined there). The number needed is :func:`frac_needed` of *all* items, so an
    undefined item neither shrinks n nor the number needed: PASS when the defined passes suffice,
    FAIL when they cannot suffice even if every undefined item passed, else undefined (None).
    Returns (ok, text)."""
    oks = list(oks)
    need = frac_needed(len(oks), k, of)
    yes = sum(o is True for o in oks)
    und = sum(o is None for o in oks)
    ok = True if yes >= need else (False if yes + und < need else None)
    return ok, f"{yes} of {len(oks)} (need {need}" + (f"; {und} undefined" if und else "") + ")"


def guarded(name, fn, required=True) -> Part:
    """``fn()`` (a Part), or an n/a Part with the reason when it raises :class:`NotRun`, so that one
    sub-test without data does not turn the other, defined sub-tests' FAIL into NOT RUN."""
    try:
        return fn()
    except NotRun as e:
        return Part(name, None, required=required, why=f"({e})")


def m_fastest(cell) -> bool | None:
    """Mean t_c(M) < t_c(C) and < t_c(PS) with one-sided MW p < 0.05 each (C44, C56, C82); each
    comparison is undefined when no run of its two modes closed, and a defined failing comparison
    decides (:func:`combine`)."""
    res = []
    for other in ("C", "PS"):
        try:
            a, b = mode_sel(cell, "M"), mode_sel(cell, other)
            if all_censored(a, b):
                res.append(None)
                continue
            x, y = tc(a)[0], tc(b)[0]
        except NotRun:
            res.append(None)      # no closure times for a mode here: undefined, the other still decides
            continue
        dec = mw_decision(x, y)
        res.append(None if dec is None else bool(np.mean(x) < np.mean(y) and dec))
    return combine(res)
