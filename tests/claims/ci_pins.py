"""What tests/claims/expected_ci.yaml pins of a tier-1 claim, computed from its row of
``results/report/claims.csv`` (the ``scores`` JSON column, woundheal.claims._core.scores_json).
Shared by test_ci_verdicts.py (which checks) and regen_expected.py (which writes), so both read
a row the same way.

- ``decided_by``: the required sub-tests that decide the verdict: those that FAIL for a FAIL, those
  that cannot be evaluated for a NOT RUN, every required one for a PASS. A check that FAILs (or is
  NOT RUN) for another reason than the pinned one fails the test.
- ``stats``: numbers of those sub-tests (the named "x = number" values of their text, and the
  unnamed numbers by position, "#0", "#1", ...), each with the tolerance of :func:`tolerance`.
- ``note``: for a check that raised NotRun (no sub-tests), the start of its reason.
"""
from __future__ import annotations

import json
import math

#: the reason regen_expected.py writes where a verdict changed (test_ci_verdicts fails on it)
TODO = "TODO re-explain"
#: at most this many sub-tests and numbers per sub-test are pinned (the table stays readable)
MAX_PARTS, MAX_VALUES = 4, 4
NOTE_CHARS = 60


def scores(row: dict) -> dict:
    return json.loads(row.get("scores") or '{"parts": [], "p": "nan", "reason": ""}')


def decided_by(sc: dict, verdict: str) -> list[str]:
    req = [q for q in sc["parts"] if q["required"]]
    if verdict == "FAIL":
        return [q["name"] for q in req if q["ok"] is False]
    if verdict == "NOT RUN":
        return [q["name"] for q in req if q["ok"] is None]
    return [q["name"] for q in req]


def tolerance(name: str) -> dict:
    """(rel, abs) of a pinned number, by its name. Counts (n, #k of k) exactly; p-values loosely
    (they move by orders of magnitude for a small change in ranks, and only the side of 0.05
    matters, which decided_by pins); everything else 5 % (the report prints 3 digits)."""
    base = name.rsplit(" #", 1)[0].strip()
    if base in ("n",) or base.startswith("n ") or base.endswith(" n"):
        return {"rel": 0.0, "abs": 0.0}
    if base in ("p", "MW p", "p_boot", "p_boot(two-sided)") or base.endswith(" p") or base.startswith("p "):
        return {"rel": 0.5, "abs": 0.01}
    return {"rel": 0.05, "abs": 1e-3}


def _val(x) -> float:
    """A JSON number of the scores column as float ("nan" and "inf" are strings there)."""
    return float(x)


def _numbers(q: dict) -> dict:
    """The pinnable numbers of a sub-test: its named values ("rho", "p", ...) and, by position
    ("#0", "#1", ...), the numbers its text gives without a name (e.g. "mean 3.08 um/hr")."""
    named = {k: _val(v) for k, v in (q.get("values") or {}).items()}
    out = dict(list(named.items())[:MAX_VALUES])
    seen = list(named.values())
    for i, v in enumerate(q.get("numbers") or []):
        v = _val(v)
        if any(v == x or (math.isnan(v) and math.isnan(x)) for x in seen):
            seen.remove(next(x for x in seen if v == x or (math.isnan(v) and math.isnan(x))))
            continue
        if sum(k.startswith("#") for k in out) < MAX_VALUES:
            out[f"#{i}"] = v
    return out


def stats(sc: dict, names: list[str]) -> dict:
    """``{"<sub-test>: <number name>": {value, rel, abs}}`` for the first sub-tests in ``names``."""
    out = {}
    parts = {q["name"]: q for q in sc["parts"]}
    for name in names[:MAX_PARTS]:
        for k, v in _numbers(parts[name]).items():
            out[f"{name}: {k}"] = dict(value=v, **tolerance(k))
    return out


def pins(row: dict) -> dict:
    """Everything expected_ci.yaml pins of a row, except the hand-written reason."""
    sc = scores(row)
    names = decided_by(sc, row["verdict"])
    out = {"verdict": row["verdict"], "decided_by": names, "stats": stats(sc, names)}
    if not sc["parts"]:
        out["note"] = (row.get("note") or sc.get("reason") or "")[:NOTE_CHARS]
    return out


def value_of(sc: dict, key: str):
    """The current value of a pinned ``"<sub-test>: <number name>"`` (None when absent)."""
    for q in sc["parts"]:
        if key.startswith(q["name"] + ": "):
            nums = _numbers(q)
            k = key[len(q["name"]) + 2:]
            if k in nums:
                return nums[k]
    return None


def close(now: float, pin: dict) -> bool:
    want = float(pin["value"])
    if math.isnan(want) or math.isnan(now):
        return math.isnan(want) and math.isnan(now)
    return math.isclose(now, want, rel_tol=float(pin["rel"]), abs_tol=float(pin["abs"]))
