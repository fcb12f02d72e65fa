"""Rewrite tests/claims/expected_ci.yaml from a finished CI run (issue 16, item 5).

    python tests/claims/regen_expected.py /tmp/claims_ci            # the run directory
    python tests/claims/regen_expected.py /tmp/claims_ci --check    # only list what would change

Reads ``<run>/results/report/claims.csv`` (written by ``snakemake --config scale=ci ... report``,
e.g. by ``WOUNDHEAL_CLAIMS_CI_DIR=<run> pytest tests/claims/test_ci_verdicts.py``) and writes, for
every tier-1 claim, the verdict, the sub-tests that decide it and their pinned numbers with
tolerances (tests/claims/ci_pins.py). The hand-written ``reason`` is kept where the verdict did
not change; where it changed the reason becomes "TODO re-explain ..." with the old verdict and the
new statistic, and test_ci_verdicts.py fails until a human writes why. The header comment of the
file is kept.
"""
from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))          # ci_pins, next to this file (woundheal: the installed package)

import ci_pins  # noqa: E402
from woundheal import claims  # noqa: E402

TODO = ci_pins.TODO


def read_rows(run: Path) -> dict:
    path = run / "results" / "report" / "claims.csv"
    with open(path, newline="", encoding="utf-8") as fh:
        rows = {r["id"]: r for r in csv.DictReader(fh) if not r["variant"]}
    if rows and "scores" not in next(iter(rows.values())):
        raise SystemExit(f"{path} has no 'scores' column: re-run the report with this package")
    return rows


def header(text: str) -> str:
    lines = []
    for ln in text.splitlines():
        if ln.startswith("#") or not ln.strip():
            lines.append(ln)
        else:
            break
    return "\n".join(lines).rstrip() + "\n\n"


def regenerate(run: Path, path: Path) -> tuple[str, list[str]]:
    text = path.read_text() if path.exists() else ""
    old = yaml.safe_load(text) or {}
    rows = read_rows(run)
    tier1 = sorted(c for c, m in claims.META.items() if m["tier"] == 1)
    out, changes = {}, []
    for cid in tier1:
        row = rows[cid]
        new = ci_pins.pins(row)
        prev = old.get(cid, {})
        if prev.get("verdict") == new["verdict"] and prev.get("reason"):
            reason = prev["reason"]
        else:
            reason = (f"{TODO} (was {prev.get('verdict', 'absent')}, now {new['verdict']}): "
                      f"{(row['statistic'] or row['note'])[:300]}")
            changes.append(f"{cid}: {prev.get('verdict', 'absent')} -> {new['verdict']}")
        if prev.get("decided_by") not in (None, new["decided_by"]) and prev.get("verdict") == new["verdict"]:
            changes.append(f"{cid}: decided by {new['decided_by']} (was {prev.get('decided_by')})")
        out[cid] = {"verdict": new["verdict"], "reason": reason, "decided_by": new["decided_by"],
                    "stats": new["stats"], **({"note": new["note"]} if "note" in new else {})}
    return dump(header(text), out), changes


def dump(head: str, table: dict) -> str:
    """The file's text: ``head`` (comment lines), then one block per claim, a blank line between."""
    body = yaml.safe_dump(table, sort_keys=False, width=150, allow_unicode=True, default_flow_style=None)
    body = "\n".join(("\n" + ln) if ln and not ln[0].isspace() and ln[:1] == "C" else ln
                     for ln in body.splitlines()).lstrip("\n") + "\n"
    return head + body


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path, help="CI run directory (holds results/report/claims.csv)")
    ap.add_argument("--yaml", type=Path, default=HERE / "expected_ci.yaml")
    ap.add_argument("--check", action="store_true", help="print the changes, do not write")
    a = ap.parse_args(argv)
    text, changes = regenerate(a.run, a.yaml)
    for c in changes:
        print(c)
    if not a.check:
        a.yaml.write_text(text)
        print(f"wrote {a.yaml} ({len(changes)} change(s); reasons marked '{TODO}' need a human)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
