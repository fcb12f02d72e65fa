"""The comparison report: ``claims.csv`` (one row per claim, plus sensitivity-variant rows) and
``index.html`` (grouped by figure, thumbnails linking to ``results/<figure>/<figure>.png``, the
PASS / FAIL / NOT RUN counts per tier at the top). Both written atomically (temporary name, then
rename)."""
from __future__ import annotations

import csv
import html
import io
import math
import os
from datetime import datetime, timezone
from pathlib import Path
from typing import Iterable, Sequence

from ..atomic import atomic_write
from ._core import FAIL, NOT_RUN, PASS, VERDICTS, ClaimResult, counts, evaluate, load_summaries

COLUMNS = ("id", "panel", "tier", "statement", "statistic", "threshold", "n", "p", "verdict", "note",
           "figure", "variant", "sweeps")
FIGURE_ORDER = ("fig1", "fig2", "fig3", "fig4", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10",
                "s11", "s12", "s13", "s14", "s15", "methods")
COLOURS = {PASS: "#1a7f37", FAIL: "#cf222e", NOT_RUN: "#6e7781"}


def _atomic_write(path: Path, text: str) -> Path:
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def _p(x) -> str:
    try:
        x = float(x)
    except (TypeError, ValueError):
        return ""
    return "" if not math.isfinite(x) else f"{x:.3g}"


def to_csv(results: Sequence[ClaimResult]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in results:
        row = r.as_row()
        row["p"] = _p(row["p"])
        w.writerow(row)
    return buf.getvalue()


def _group_key(fig: str) -> tuple:
    return (FIGURE_ORDER.index(fig) if fig in FIGURE_ORDER else len(FIGURE_ORDER), fig)


def to_html(results: Sequence[ClaimResult], figures_dir: str | Path | None = None, link_prefix: str = "..",
            title: str = "woundheal: the paper's claims against the model", context: str = "") -> str:
    """The report page. ``link_prefix``: path from the page to ``results/`` (thumbnails link to
    ``<link_prefix>/<figure>/<figure>.png``); ``figures_dir``: the ``results/`` folder, used only to
    say which figures exist."""
    e = html.escape
    c = counts(results)
    out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title><style>",
           "body{font-family:sans-serif;margin:1.5em;max-width:1400px} table{border-collapse:collapse;width:100%}",
           "td,th{border:1px solid #d0d7de;padding:4px 6px;vertical-align:top;font-size:13px}",
           "th{background:#f6f8fa} .v{font-weight:bold;color:#fff;text-align:center;white-space:nowrap}",
           "tr.variant td{background:#fff8c5;font-style:italic} img.thumb{max-width:260px;border:1px solid #ccc}",
           ".stat{font-family:monospace;font-size:12px} h2{margin-top:1.6em}",
           "</style></head><body>", f"<h1>{e(title)}</h1>"]
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    out.append(f"<p>{e(context)} Generated {stamp}. Claims and tests: paper-spec.md section 2; how the checks "
               "work and where they deviate from the spec's tests: docs/claims.md. A FAIL means the model, as run "
               "here, does not reproduce the claim; the measured numbers are in the row.</p>")
    out.append("<h2>Headline</h2><table><tr><th>tier</th>" + "".join(f"<th>{v}</th>" for v in VERDICTS) + "<th>total</th></tr>")
    tot = dict.fromkeys(VERDICTS, 0)
    for tier, cc in c.items():
        out.append(f"<tr><td>tier {tier}</td>" + "".join(f"<td>{cc[v]}</td>" for v in VERDICTS) + f"<td>{sum(cc.values())}</td></tr>")
        for v in VERDICTS:
            tot[v] += cc[v]
    out.append("<tr><th>all</th>" + "".join(f"<th>{tot[v]}</th>" for v in VERDICTS) + f"<th>{sum(tot.values())}</th></tr></table>")
    n_var = sum(1 for r in results if r.variant)
    if n_var:
        out.append(f"<p>{n_var} sensitivity-variant row(s) (highlighted) follow the claims they re-evaluate; "
                   "they are not counted above.</p>")
    groups: dict[str, list[ClaimResult]] = {}
    for r in results:
        groups.setdefault(r.figure or "methods", []).append(r)
    out.append("<p>Figures: " + " ".join(f"<a href='#{e(g)}'>{e(g)}</a>" for g in sorted(groups, key=_group_key)) + "</p>")
    for g in sorted(groups, key=_group_key):
        rows = groups[g]
        out.append(f"<h2 id='{e(g)}'>{e(g)}</h2>")
        if g != "methods":
            png = f"{link_prefix}/{g}/{g}.png"
            exists = figures_dir is None or (Path(figures_dir) / g / f"{g}.png").exists()
            if exists:
                out.append(f"<p><a href='{e(png)}'><img class='thumb' src='{e(png)}' alt='{e(g)}'></a></p>")
            else:
                out.append(f"<p><i>{e(g)}: no figure drawn (results/{e(g)}/{e(g)}.png does not exist).</i></p>")
        out.append("<table><tr><th>id</th><th>tier</th><th>panel</th><th>statement</th><th>verdict</th>"
                   "<th>measured</th><th>threshold (spec test)</th><th>n</th><th>p</th><th>note</th></tr>")
        for r in rows:
            cls = " class='variant'" if r.variant else ""
            label = e(r.id) + (f"<br>sensitivity variant: {e(r.variant)}" if r.variant else "")
            out.append(f"<tr{cls}><td>{label}</td><td>{r.tier}</td><td>{e(r.panel)}</td><td>{e(r.statement)}</td>"
                       f"<td class='v' style='background:{COLOURS.get(r.verdict, '#888')}'>{e(r.verdict)}</td>"
                       f"<td class='stat'>{e(r.statistic)}</td><td>{e(r.threshold)}</td><td>{e(str(r.n))}</td>"
                       f"<td>{_p(r.p)}</td><td>{e(r.note)}</td></tr>")
        out.append("</table>")
    out.append("</body></html>")
    return "\n".join(out)


def write_report(results: Sequence[ClaimResult], out_dir: str | Path, figures_dir: str | Path | None = None,
                 link_prefix: str = "..", context: str = "") -> dict:
    """Write ``claims.csv`` and ``index.html`` to ``out_dir`` (atomically); returns their paths."""
    out_dir = Path(out_dir)
    return dict(csv=_atomic_write(out_dir / "claims.csv", to_csv(results)),
                html=_atomic_write(out_dir / "index.html", to_html(results, figures_dir, link_prefix, context=context)))


def build_report(results_dir: str | Path = "results", out_dir: str | Path | None = None,
                 figures: Iterable[str] | None = None, context: str = "") -> list[ClaimResult]:
    """Evaluate every claim on the figure summaries under ``results_dir`` (whichever exist, or
    ``figures``) and write the report to ``out_dir`` (default ``results_dir/report``)."""
    results_dir = Path(results_dir)
    out_dir = Path(out_dir) if out_dir is not None else results_dir / "report"
    data = load_summaries(results_dir, figures)
    rows = evaluate(data)
    prefix = os.path.relpath(results_dir, out_dir)
    write_report(rows, out_dir, figures_dir=results_dir, link_prefix=prefix,
                 context=context or f"Figure summaries read: {', '.join(sorted(data)) or 'none'}.")
    return rows
