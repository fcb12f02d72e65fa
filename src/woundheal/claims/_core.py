"""The claim registry, the result record and access to the figure summaries.

A check is a function of a :class:`Summaries` (the pipeline's figure summaries,
``{figure: {sweep: Dataset}}``) returning a :class:`Outcome` (or raising :class:`NotRun` with the
reason). :func:`evaluate` turns every check of the catalogue into a :class:`ClaimResult`.
"""
from __future__ import annotations

import json
import logging
import math
import re
import traceback
import warnings
from contextlib import contextmanager
from dataclasses import dataclass, field, asdict
from pathlib import Path
from typing import Callable, Iterable, Mapping

import numpy as np

from .catalogue import CATALOGUE

log = logging.getLogger("woundheal.claims")

PASS, FAIL, NOT_RUN = "PASS", "FAIL", "NOT RUN"
VERDICTS = (PASS, FAIL, NOT_RUN)
#: separates a sweep's name from the label of a sensitivity variant of it (``G__literal``)
VARIANT_SEP = "__"

META = {cid: dict(panel=panel, tier=tier, figure=fig, statement=st) for cid, panel, tier, fig, st in CATALOGUE}


class NotRun(Exception):
    """The claim cannot be checked on these summaries; the message is the reason."""


@dataclass
class ClaimResult:
    """One row of the report (``results/report/claims.csv``)."""
    id: str
    panel: str
    tier: int
    statement: str
    statistic: str
    threshold: str
    n: str
    p: float
    verdict: str
    note: str = ""
    figure: str = ""
    variant: str = ""          # "" for the primary evaluation, else the variant's label
    sweeps: str = ""           # the figure/sweep summaries the check read
    scores: str = ""           # JSON of the scored sub-tests and their numbers (see scores_json)

    def as_row(self) -> dict:
        return asdict(self)


@dataclass
class Part:
    """One sub-test of a claim. ``ok``: True/False, or None when it cannot be evaluated (``why``).
    Parts with ``required=False`` (the spec's soft checks, diagnostics, "report" items) are shown
    but do not decide the verdict."""
    name: str
    ok: bool | None
    text: str = ""
    p: float = float("nan")
    required: bool = True
    why: str = ""


@dataclass
class Outcome:
    parts: list[Part]
    threshold: str = ""
    n: str = ""
    note: str = ""
    p: float | None = None     # default: the largest p of the required parts (the binding one)

    @property
    def verdict(self) -> str:
        req = [q for q in self.parts if q.required]
        if any(q.ok is False for q in req):
            return FAIL
        if not req or any(q.ok is None for q in req):
            return NOT_RUN
        return PASS

    def statistic(self) -> str:
        out = []
        for q in self.parts:
            tag = "" if q.required else " (not scored)"
            mark = {True: "ok", False: "FAIL", None: "n/a"}[q.ok]
            body = q.text if q.ok is not None or not q.why else f"{q.text} {q.why}".strip()
            out.append(f"{q.name}{tag}: {body} [{mark}]")
        return "; ".join(out)

    def p_value(self) -> float:
        if self.p is not None:
            return float(self.p)
        ps = [q.p for q in self.parts if q.required and q.p is not None and np.isfinite(q.p)]
        return float(max(ps)) if ps else float("nan")


@dataclass
class Check:
    id: str
    func: Callable
    threshold: str


REGISTRY: dict[str, Check] = {}


def check(cid: str, threshold: str = ""):
    """Register ``func(summaries) -> Outcome`` as the check of claim ``cid``."""
    if cid not in META:
        raise KeyError(f"{cid} is not in the catalogue")

    def deco(func):
        if cid in REGISTRY:
            raise KeyError(f"{cid} registered twice")
        REGISTRY[cid] = Check(cid, func, threshold)
        func.claim_id = cid
        return func

    return deco


# ============================================================================ summaries
class Summaries:
    """Read access to the figure summaries, recording which sweeps a check used.

    ``data``: ``{figure: {sweep: Dataset}}`` (a missing figure = not built). ``variant``: label of
    a sensitivity variant: a sweep ``S`` is then read from ``S__<variant>`` where that exists."""

    def __init__(self, data: Mapping[str, Mapping], variant: str = ""):
        self.data = {f: dict(s) for f, s in data.items()}
        self.variant = variant
        self.used: list[str] = []
        self.substituted: list[str] = []

    def has(self, figure: str, sweep: str) -> bool:
        return sweep in self.data.get(figure, {})

    def sweep(self, figure: str, sweep: str):
        if figure not in self.data:
            raise NotRun(f"{figure} not built (no results/{figure}/summary.nc)")
        sweeps = self.data[figure]
        name = sweep
        if self.variant and f"{sweep}{VARIANT_SEP}{self.variant}" in sweeps:
            name = f"{sweep}{VARIANT_SEP}{self.variant}"
            self.substituted.append(f"{figure}/{name}")
        if name not in sweeps:
            raise NotRun(f"sweep {figure}/{sweep} not in the summary (sweeps: {', '.join(sweeps) or 'none'})")
        self.used.append(f"{figure}/{name}")
        return sweeps[name]

    def variants(self) -> list[str]:
        tags = set()
        for sweeps in self.data.values():
            for name in sweeps:
                if VARIANT_SEP in name:
                    tags.add(name.split(VARIANT_SEP, 1)[1])
        return sorted(tags)


def load_summaries(results: str | Path, figures: Iterable[str] | None = None) -> dict:
    """``{figure: {sweep: Dataset}}`` of every ``results/<figure>/summary.nc`` that exists."""
    from ..io.netcdf import read_summary

    results = Path(results)
    out = {}
    names = list(figures) if figures is not None else sorted(p.parent.name for p in results.glob("*/summary.nc"))
    for fig in names:
        path = results / fig / "summary.nc"
        if path.exists():
            out[fig] = read_summary(path)
    return out


# ============================================================================ machine-readable scores
#: "name = number" in a sub-test's text (e.g. "rho = 0.95, p = 9.7e-21, n = 40", "k_p* = 4 (mean t_c
#: 70 min; t(0) = 111, ...)"): the name is the text since the last separator before "=" ("<=" and
#: ">=" stay inside names)
_NUM = re.compile(r"((?:[^=,;:\[\]<>]|[<>]=?)+?)\s*(?<![<>])=\s*"
                  r"(nan|-?inf|[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?)(?![\w.])")
_CONNECTIVES = {"vs", "at", "of", "in", "over", "and", "or", "with", "to", "for"}
#: every number of a text (for texts without "name = number", e.g. "4 of 5 (need 4)")
_ANY = re.compile(r"(?<![\w.])(nan|[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?)(?![\w.])")


def text_numbers(text: str) -> dict:
    """``{name: value}`` of the "name = number" pairs in a sub-test's text, in order; a repeated
    name gets " #2", " #3" appended. Units and what follows a number are dropped."""
    out: dict = {}
    for m in _NUM.finditer(text or ""):
        key = m.group(1)
        # the name starts after an unclosed "(" ("120 min (5 of 5 censored at t_max = 120)") and is
        # at most its last two words, without a leading connective ("median M = 140 vs C = 230")
        depth, start = 0, 0
        for i, ch in enumerate(key):
            depth += (ch == "(") - (ch == ")")
            if depth < 0:
                depth = 0
            if ch == "(" and depth == 1:
                start = i + 1
        if depth == 0:
            start = 0 if "(" not in key or key.rstrip().endswith(")") else start
        words = key[start:].split()
        ops = [i for i, w in enumerate(words) if w in ("<=", ">=")]
        # "min over t >= 0.6 min = 1": the name keeps its condition ("t >= 0.6 min")
        words = words[max(ops[-1] - 1, 0):] if ops else words[-2:]
        while words and words[0] in _CONNECTIVES:
            words = words[1:]
        key = " ".join(words) or "value"
        name, k = key, 2
        while name in out:
            name, k = f"{key} #{k}", k + 1
        out[name] = float(m.group(2))
    return out


def text_all_numbers(text: str) -> list[float]:
    """Every number in a sub-test's text, in order."""
    return [float(x) for x in _ANY.findall(text or "")]


def _num(x):
    """A float for JSON: NaN and inf as strings (JSON has no NaN)."""
    x = float(x)
    return x if math.isfinite(x) else str(x)


def scores_json(outcome: Outcome | None, reason: str = "") -> str:
    """The ``scores`` column: JSON ``{"parts": [{"name", "ok", "required", "p", "values", "numbers"}],
    "p", "reason"}`` with ``ok`` true / false / null (n/a), ``values`` the named numbers of the
    sub-test's text (:func:`text_numbers`) and ``numbers`` all of them in order; NaN is "nan". A check that raised NotRun has no parts and its reason. For
    tests that pin statistics (tests/claims/expected_ci.yaml) and any other machine reader of
    ``claims.csv``; the human-readable ``statistic`` column is unchanged."""
    if outcome is None:
        return json.dumps({"parts": [], "p": "nan", "reason": reason})
    parts = [dict(name=q.name, ok=q.ok, required=q.required, p=_num(q.p),
                  values={k: _num(v) for k, v in text_numbers(q.text).items()},
                  numbers=[_num(v) for v in text_all_numbers(q.text)]) for q in outcome.parts]
    return json.dumps({"parts": parts, "p": _num(outcome.p_value()), "reason": reason})


# ============================================================================ evaluation
def _result(cid: str, outcome: Outcome | None, reason: str, used, variant: str) -> ClaimResult:
    m = META[cid]
    thr = REGISTRY[cid].threshold if cid in REGISTRY else ""
    if outcome is None:
        return ClaimResult(cid, m["panel"], m["tier"], m["statement"], "", thr, "", float("nan"),
                           NOT_RUN, reason, m["figure"], variant, ",".join(dict.fromkeys(used)),
                           scores_json(None, reason))
    note = outcome.note
    if outcome.verdict == NOT_RUN:
        missing = [f"{q.name}: {q.why}" for q in outcome.parts if q.required and q.ok is None]
        note = "; ".join(missing + ([note] if note else [])) or "no scored sub-test"
    return ClaimResult(cid, m["panel"], m["tier"], m["statement"], outcome.statistic(),
                       outcome.threshold or thr, outcome.n, outcome.p_value(), outcome.verdict, note,
                       m["figure"], variant, ",".join(dict.fromkeys(used)), scores_json(outcome, note))


def evaluate_one(cid: str, data: Mapping, variant: str = "") -> ClaimResult:
    s = Summaries(data, variant)
    if cid not in REGISTRY:
        return _result(cid, None, "no check implemented", [], variant)
    try:
        with warnings.catch_warnings():
            # NaN cells (failed or censored runs, empty windows) are handled explicitly
            warnings.simplefilter("ignore", RuntimeWarning)
            out = REGISTRY[cid].func(s)
        if not isinstance(out, Outcome):
            raise TypeError(f"check {cid} returned {type(out).__name__}, not Outcome")
        res = _result(cid, out, "", s.used, variant)
    except NotRun as e:
        res = _result(cid, None, str(e), s.used, variant)
    except Exception as e:  # noqa: BLE001 - a bug in one check must not hide the others
        log.error("check %s raised:\n%s", cid, traceback.format_exc())
        res = _result(cid, None, f"check raised {type(e).__name__}: {e}", s.used, variant)
    res._substituted = list(s.substituted)  # type: ignore[attr-defined]
    return res


class _Selections:
    """While :func:`selection_cache` is active, ``cache`` is ``{id(obj): (obj, {selection:
    result})}`` (read by :func:`woundheal.claims._data.sel`); None otherwise."""

    cache: dict | None = None


SELECTIONS = _Selections()


@contextmanager
def selection_cache():
    """Inside the block, :func:`woundheal.claims._data.sel` returns the same object for the same
    selection of the same object. The checks select the same grid cells of the same summaries
    again and again (489 distinct of 5,420 selections in a paper-scale report) and an xarray
    selection costs per variable (about 170 in a summary), so this takes the report from 25 to
    about 12 s. Safe because no check modifies a Dataset it selected; the cache keeps each
    source object alive, so an id is never reused while the block lasts. Nested blocks share
    the outermost cache."""
    outer = SELECTIONS.cache
    if outer is None:
        SELECTIONS.cache = {}
    try:
        yield
    finally:
        if outer is None:
            SELECTIONS.cache = None


def evaluate(data: Mapping, ids: Iterable[str] | None = None, variants: bool = True) -> list[ClaimResult]:
    """Every claim of the catalogue (or ``ids``) on ``data`` = ``{figure: {sweep: Dataset}}``.

    With ``variants``, each claim is evaluated again for every sensitivity-variant label found
    in the summaries (sweeps named ``<sweep>__<label>``) whose sweeps it reads; those rows carry
    ``variant = label`` and follow the primary row."""
    ids = list(ids) if ids is not None else [c[0] for c in CATALOGUE]
    tags = Summaries(data).variants() if variants else []
    out = []
    with selection_cache():
        for cid in ids:
            out.append(evaluate_one(cid, data))
            for tag in tags:
                r = evaluate_one(cid, data, tag)
                if getattr(r, "_substituted", None):
                    out.append(r)
    return out


def counts(results: Iterable[ClaimResult]) -> dict:
    """``{tier: {PASS: n, FAIL: n, NOT RUN: n}}`` over the primary rows."""
    c: dict = {}
    for r in results:
        if r.variant:
            continue
        c.setdefault(r.tier, dict.fromkeys(VERDICTS, 0))[r.verdict] += 1
    return dict(sorted(c.items()))


def fmt(x, digits: int = 3) -> str:
    """A number for the report: 3 significant digits, NaN as 'nan'."""
    try:
        x = float(x)
    except (TypeError, ValueError):
        return str(x)
    if not math.isfinite(x):
        return "nan"
    return f"{x:.{digits}g}"
